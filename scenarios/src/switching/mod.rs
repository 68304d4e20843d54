//! The switching-law registry: one entry per `[controller.switching] kind`
//! a scenario file can name (the s(σ) of eq. 14 and the reaching laws of
//! Gao & Hung 1993; [method §10.3](dobc_core::method#103-reaching-laws)),
//! each defined in its own file of this folder with its builder to
//! [`dobc_controllers::ReachingLaw`].
//!
//! An entry ([`SwitchingKind`]) holds what the scenario layer needs to know
//! of the law beyond its file format (the variant of [`SwitchingSpec`],
//! whose serde name is the entry's [`SwitchingKind::name`]): its one-line
//! summary, the note after its name in the dumped `kind` comment, and the
//! comments of its keys for `--dump-config`. Every list of switching laws
//! derives from [`SWITCHING_KINDS`]: the dumped file's comments and the
//! names an unknown kind's error lists (serde's list of the variants, which
//! a test checks against the registry). No `--help` text lists them, and
//! `dobc compare` names its laws through the `smc-…` controller variants
//! of the controller registry ([`crate::CONTROLLER_KINDS`]).
//!
//! To add a switching law: **one file here** (its entry and builder) and
//! **its line in [`SWITCHING_KINDS`]**. What remains outside the file, and
//! why:
//! - its variant of [`dobc_controllers::ReachingLaw`] (dobc-controllers):
//!   the law itself, dispatched by one branch per evaluation;
//! - its variant of [`SwitchingSpec`]: serde reads the file through the
//!   tagged enum (a test checks the enum's names against the registry's);
//! - its arm in [`switching`]: the builders are generic over the scalar,
//!   so a `const` entry cannot hold one as a function pointer.
//!

mod exponential;
mod power_rate;
mod saturation;
mod sign;
mod tanh;

use crate::{ScenarioError, SwitchingSpec};
use dobc_controllers::ReachingLaw;
use dobc_core::Scalar;

/// One switching law of the scenario files (see the module documentation).
#[derive(Debug, Clone, Copy)]
pub struct SwitchingKind {
    /// The `kind` in the `[controller.switching]` table: the serde name of
    /// its [`SwitchingSpec`] variant.
    pub name: &'static str,
    /// One line on what it is.
    pub summary: &'static str,
    /// A note after its name in the dumped `kind` comment ("" for none).
    pub kind_note: &'static str,
    /// `(key, comment)` for each key of its table, written after `key = …`
    /// by `--dump-config`; a key shared by several laws has one comment
    /// (a test checks).
    pub keys: &'static [(&'static str, &'static str)],
}

/// Every switching law, in the order of [`SwitchingSpec`].
pub const SWITCHING_KINDS: &[SwitchingKind] = &[
    sign::KIND,
    saturation::KIND,
    tanh::KIND,
    power_rate::KIND,
    exponential::KIND,
];

/// The entry named `name`, if any.
pub fn switching_kind(name: &str) -> Option<&'static SwitchingKind> {
    SWITCHING_KINDS.iter().find(|k| k.name == name)
}

/// The boundary-layer width φ, shared by the laws that have one.
const PHI: (&str, &str) = (
    "phi",
    "boundary-layer width phi > 0 of sat(sigma/phi) or tanh(sigma/phi) (units of sigma)",
);

/// The switching or reaching law of `spec` (one arm per kind), naming
/// `key` (the table it was read from, e.g. `controller.switching`) on a
/// bad value.
pub fn switching<T: Scalar>(key: &str, spec: &SwitchingSpec) -> Result<ReachingLaw<T>, ScenarioError> {
    let err = |e| ScenarioError::parameter(key, e);
    match *spec {
        SwitchingSpec::Sign => Ok(sign::build()),
        SwitchingSpec::Saturation { phi } => saturation::build(phi).map_err(err),
        SwitchingSpec::Tanh { phi } => tanh::build(phi).map_err(err),
        SwitchingSpec::PowerRate { alpha } => power_rate::build(alpha).map_err(err),
        SwitchingSpec::Exponential { k, phi } => exponential::build(k, phi).map_err(err),
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn names_are_unique_and_keys_are_commented_once() {
        let mut names: Vec<_> = SWITCHING_KINDS.iter().map(|k| k.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), SWITCHING_KINDS.len());
        // The dumped comment of a key is the first entry's that has it: a
        // key shared by several laws must carry the same comment in each.
        for k in SWITCHING_KINDS {
            for (key, comment) in k.keys {
                let first = SWITCHING_KINDS.iter().flat_map(|k| k.keys).find(|(k, _)| k == key);
                assert_eq!(first.map(|(_, c)| c), Some(comment), "{}.{key}", k.name);
            }
            let mut keys: Vec<_> = k.keys.iter().map(|(key, _)| *key).collect();
            keys.sort_unstable();
            keys.dedup();
            assert_eq!(keys.len(), k.keys.len(), "{}", k.name);
        }
    }

    /// One spec of every law, with values inside their bounds.
    fn one_of_each() -> Vec<SwitchingSpec> {
        vec![
            SwitchingSpec::Sign,
            SwitchingSpec::Saturation { phi: 0.05 },
            SwitchingSpec::Tanh { phi: 0.05 },
            SwitchingSpec::PowerRate { alpha: 0.5 },
            SwitchingSpec::Exponential { k: 2.0, phi: None },
            SwitchingSpec::Exponential {
                k: 2.0,
                phi: Some(0.05),
            },
        ]
    }

    #[test]
    fn every_law_round_trips_through_a_scenario_file_and_builds() {
        let mut seen = Vec::new();
        for sw in one_of_each() {
            let table = toml::Value::try_from(&sw).unwrap();
            let name = table.get("kind").and_then(|v| v.as_str()).unwrap().to_string();
            assert!(switching_kind(&name).is_some(), "{name}");
            // Every key the file writes for it is one its entry comments.
            let kind = switching_kind(&name).unwrap();
            for key in table.as_table().unwrap().keys().filter(|k| *k != "kind") {
                assert!(kind.keys.iter().any(|(k, _)| k == key), "{name}.{key}");
            }
            let mut spec = crate::canonical("pendulum-sat").unwrap();
            let crate::ControllerSpec::Smc { switching: s, .. } = &mut spec.controller else {
                panic!("pendulum-sat has eq. (14)")
            };
            *s = sw.clone();
            let text = crate::to_toml(&spec).unwrap();
            assert_eq!(crate::from_toml(&text).unwrap(), spec, "{name}");
            switching::<f64>("controller.switching", &sw).unwrap();
            seen.push(name);
        }
        seen.dedup();
        let registry: Vec<_> = SWITCHING_KINDS.iter().map(|k| k.name.to_string()).collect();
        assert_eq!(seen, registry);
    }

    #[test]
    fn a_bad_value_names_the_table_it_was_read_from() {
        let e = switching::<f64>("controller.switching", &SwitchingSpec::PowerRate { alpha: 1.5 }).unwrap_err();
        let ScenarioError::Invalid { key, .. } = &e else {
            panic!("{e}")
        };
        assert!(key.starts_with("controller.switching."), "{e}");
    }
}
