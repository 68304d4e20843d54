//! The observer registry: one entry per `[observer] kind` a scenario file
//! can name (method §10.1), each defined in its own file of this folder.
//!
//! An entry ([`ObserverKind`]) holds what the scenario layer and the tools
//! need to know of the kind beyond its file format (the variant of
//! [`ObserverSpec`], whose serde name is the entry's [`ObserverKind::name`]):
//! the comments of its keys for `--dump-config`, its one-line summary and
//! legend label, whether `dobc compare` runs it by default, and its
//! **design rule** for `dobc compare` — how its gains derive from the
//! scenario's [`ObserverDesign`]. Every list of observers derives from
//! [`OBSERVER_KINDS`]: the dumped file's comments, compare's variants, the
//! CLI's default list and `--help`, and the names an unknown kind's error
//! lists. The typed builders are in the same files; [`spec_observer`]
//! routes every kind to the run-time dispatched [`SpecObserver`].
//!
//! To add an observer: a variant of [`ObserverSpec`], a file here with its
//! entry and builder, its line in [`OBSERVER_KINDS`] and its arm in
//! [`spec_observer`], and its variant in [`SpecObserver`].

mod eso;
mod exosystem;
mod harmonic;
mod ho_ndo;
mod ndo;
mod none;
mod sto;
mod ude;

use crate::spec_observer::SpecObserver;
use crate::{ObserverSpec, ScenarioError, ScenarioSpec};
use dobc_core::Scalar;
use serde::Serialize;

pub use exosystem::SUPPORTED_EXOSYSTEM_STATES;

/// One observer kind of the scenario files (see the module documentation).
#[derive(Debug, Clone, Copy)]
pub struct ObserverKind {
    /// The `kind` in the `[observer]` table: the serde name of its
    /// [`ObserverSpec`] variant, and its name in `dobc compare`.
    pub name: &'static str,
    /// Legend text in the figures.
    pub label: &'static str,
    /// One line on what it is (`dobc compare` output and `--help`).
    pub summary: &'static str,
    /// A note after its name in the dumped `kind` comment ("" for none).
    pub kind_note: &'static str,
    /// `(key, comment)` for each key of its `[observer]` table, written
    /// after `key = …` by `--dump-config`.
    pub keys: &'static [(&'static str, &'static str)],
    /// Whether `dobc compare` runs it when no observer is named.
    pub compared_by_default: bool,
    /// Its design rule: rewrites `spec.observer` to this kind with gains
    /// derived from the design, and returns them in words; `Err` (why) when
    /// the kind does not fit the scenario.
    pub design: fn(&mut ScenarioSpec, &ObserverDesign) -> Result<String, String>,
}

/// Every observer kind, in the order `dobc compare` and the dumped comments
/// list them.
pub const OBSERVER_KINDS: &[ObserverKind] = &[
    ndo::KIND,
    eso::KIND,
    harmonic::KIND,
    ho_ndo::KIND,
    sto::KIND,
    ude::KIND,
    none::KIND,
];

/// The entry named `name`, if any.
pub fn observer_kind(name: &str) -> Option<&'static ObserverKind> {
    OBSERVER_KINDS.iter().find(|k| k.name == name)
}

/// The number every observer's gains are derived from in `dobc compare`
/// (method §10.5).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ObserverDesign {
    /// λ: the NDO's error rate, and the slowest error pole of every linear
    /// observer (rad/s).
    pub lambda: f64,
}

impl ObserverDesign {
    /// The design of `spec`: λ = l·g2 of its NDO, with g2 = eₙ (both
    /// built-in plants have g = 1), or λ = 1 when it has none.
    pub fn of(spec: &ScenarioSpec) -> Self {
        let lambda = match &spec.observer {
            ObserverSpec::Ndo { l } => l.last().copied().unwrap_or(1.0),
            _ => 1.0,
        };
        Self { lambda }
    }
}

/// The run-time dispatched observer of `spec` (one arm per kind).
pub(crate) fn spec_observer<T: Scalar, const N: usize>(
    spec: &ObserverSpec,
) -> Result<SpecObserver<T, N>, ScenarioError> {
    match spec {
        ObserverSpec::None => Ok(SpecObserver::None(dobc_observers::NoObserver)),
        ObserverSpec::Ndo { l } => Ok(SpecObserver::Ndo(ndo::build(l)?)),
        ObserverSpec::Eso { bandwidth } => eso::build(*bandwidth),
        ObserverSpec::Sto { rate_bound } => sto::build(*rate_bound),
        ObserverSpec::Ude { time_constant } => ude::build(*time_constant),
        ObserverSpec::Harmonic { .. } | ObserverSpec::HoNdo { .. } => exosystem::build(spec),
    }
}

/// A constructor's error, under `observer.`.
fn err(e: dobc_core::ParameterError) -> ScenarioError {
    ScenarioError::parameter("observer", e)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn names_are_unique_and_keys_are_commented_once_per_kind() {
        let mut names: Vec<_> = OBSERVER_KINDS.iter().map(|k| k.name).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), OBSERVER_KINDS.len());
        for k in OBSERVER_KINDS {
            let mut keys: Vec<_> = k.keys.iter().map(|(key, _)| *key).collect();
            keys.sort_unstable();
            keys.dedup();
            assert_eq!(keys.len(), k.keys.len(), "{}", k.name);
        }
    }

    #[test]
    fn every_design_rule_writes_its_own_kind() {
        // On a scenario with a sinusoid (so that the harmonic rule fits).
        let base = crate::canonical("pendulum-tracking").unwrap();
        let design = ObserverDesign::of(&base);
        for k in OBSERVER_KINDS {
            let mut spec = base.clone();
            (k.design)(&mut spec, &design).unwrap();
            let table = toml::Value::try_from(&spec.observer).unwrap();
            assert_eq!(table.get("kind").and_then(|v| v.as_str()), Some(k.name));
            crate::validate(&spec).unwrap();
        }
    }
}
