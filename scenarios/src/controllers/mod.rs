//! The controller registry: one entry per `[controller] kind` a scenario
//! file can name (method §7, §10.2–10.4, §10.6–10.8), each defined in its own file of
//! this folder.
//!
//! An entry ([`ControllerKind`]) holds what the scenario layer and the
//! tools need to know of the kind beyond its file format (the variant of
//! [`ControllerSpec`], whose serde name is the entry's
//! [`ControllerKind::name`]): its label and one-line summary, the note
//! after its name in the dumped `kind` comment, the comments of its keys
//! for `--dump-config` (those of its sub-tables too, by dotted path), and
//! its **design rules** for `dobc compare` ([`ControllerVariant`]: the
//! variants of the kind that compare can run, each rewriting
//! `spec.controller` from the scenario's [`SmcDesign`]). Every list of
//! controllers derives from [`CONTROLLER_KINDS`]: the dumped file's
//! comments, compare's controller variants (`scenario`, then every entry's
//! variants in registry order), the CLI's `--controllers` help, and the
//! names an unknown kind's error lists (serde's list of the variants, which
//! a test checks against the registry). `dobc compare` runs no controller
//! variant unless one is named (its default is the scenario's own
//! controller), so an entry has no "compared by default" flag.
//!
//! **The surfaces are controller kinds.** The file format has no surface
//! key of its own: the linear surface σ = cᵀe (eq. 2) is `smc` (eq. 14) and
//! the base of `sta` and `adaptive`, the integral surface is `ism`, the
//! nonsingular terminal surface is `ntsm`, the fixed-time surface is
//! `fixed-time` (the second-order laws `twisting` and `qc-smc` act on
//! σ = x1 − x_d1 itself). So the surface registry is this one. The switching laws have theirs, [`crate::SWITCHING_KINDS`].
//!
//! The typed builders are in the same files; [`spec_controller`] routes
//! every kind to a run-time dispatched controller ([`BuiltController`]
//! says which of the three enums).
//!
//! To add a controller: **one file here** (its entry: keys, design rules;
//! its builder) and **its line in [`CONTROLLER_KINDS`]**. What remains
//! outside the file, and why:
//! - its variant of [`ControllerSpec`]: serde reads the file through the
//!   tagged enum (a test checks the enum's names against the registry's);
//! - its arm in [`spec_controller`] (and in [`chain_controller`] when it
//!   is defined for every state size): the builders are generic over the
//!   scalar and the state size, so a `const` entry cannot hold one as a
//!   function pointer;
//! - its variant (and its state's) in one of the enums of
//!   `spec_controller.rs` (and in [`SpecChainController`] when it is defined
//!   for every state size): the run-time dispatch, one enum per size of the
//!   controller's state;
//! - for a kind built on eq. (14), its arm in `smc::Eq14::of`;
//! - a kind whose builder needs the plant (the LQR's gain is designed on
//!   its linearisation) gets it as [`spec_controller`]'s `plant`.
//!

mod adaptive;
mod design;
mod fixed_time;
mod ism;
mod lqr;
mod ntsm;
mod open_loop;
mod pid;
mod qc_smc;
mod smc;
mod sta;
mod twisting;

use crate::spec_controller::{
    BuiltController, SpecBaselineController, SpecChainController, SpecController, SpecStatefulController,
};
use crate::spec_plant::SpecPlant;
use crate::{ControllerSpec, ObserverDesign, ScenarioError, ScenarioSpec};
use dobc_core::Scalar;

pub use design::SmcDesign;
pub(crate) use smc::{gains as smc_gains, linear as smc};

/// One controller kind of the scenario files (see the module
/// documentation).
#[derive(Debug, Clone, Copy)]
pub struct ControllerKind {
    /// The `kind` in the `[controller]` table: the serde name of its
    /// [`ControllerSpec`] variant.
    pub name: &'static str,
    /// Its name in prose and legends.
    pub label: &'static str,
    /// One line on what it is.
    pub summary: &'static str,
    /// A note after its name in the dumped `kind` comment ("" for none).
    pub kind_note: &'static str,
    /// `(key, comment)` for each key of its `[controller]` table, written
    /// after `key = …` by `--dump-config`; a key of a sub-table by its
    /// dotted path below `controller` (`weight_law.leakage`). A key shared
    /// by several kinds has one comment (a test checks). The switching
    /// law's keys are its own registry's.
    pub keys: &'static [(&'static str, &'static str)],
    /// Its variants in `dobc compare` (none: compare does not run it).
    pub variants: &'static [ControllerVariant],
}

/// One controller variant of `dobc compare`: a design rule of its kind.
#[derive(Debug, Clone, Copy)]
pub struct ControllerVariant {
    /// The name on the command line and in file names.
    pub name: &'static str,
    /// Legend text in the figures.
    pub label: &'static str,
    /// One line on what it is (`dobc compare` output).
    pub summary: &'static str,
    /// Its design rule: rewrites `spec.controller` to this kind with gains
    /// derived from the scenario's [`SmcDesign`] (the observer design is
    /// not used; the signature is the one every compare variant shares),
    /// and returns them in words; `Err` (why) when it does not fit the
    /// scenario.
    pub design: fn(&mut ScenarioSpec, &ObserverDesign) -> Result<String, String>,
}

/// Every controller kind, in the order `dobc compare` lists their
/// variants.
pub const CONTROLLER_KINDS: &[ControllerKind] = &[
    open_loop::KIND,
    smc::KIND,
    sta::KIND,
    ntsm::KIND,
    ism::KIND,
    adaptive::KIND,
    twisting::KIND,
    qc_smc::KIND,
    fixed_time::KIND,
    pid::KIND,
    lqr::KIND,
];

/// The entry named `name`, if any.
pub fn controller_kind(name: &str) -> Option<&'static ControllerKind> {
    CONTROLLER_KINDS.iter().find(|k| k.name == name)
}

/// The keys of eq. (14) shared by the kinds built on it, and the surface
/// coefficients shared by the kinds on the linear surface.
const C: (&str, &str) = ("c", "sliding surface sigma = c . e (eq. 2), Hurwitz, last entry 1");
const ETA: (&str, &str) = ("eta", "switching gain eta > 0 (units of the input)");
const KAPPA: (&str, &str) = ("kappa", "observer-error gain kappa >= 1/4 (Theorem 1)");
const MIN_GAIN: (&str, &str) = ("min_gain", "|c . g1(x)| below this is lost control authority");

/// The run-time dispatched controller of `spec` for the paper's 2-state
/// plant `plant` (one arm per kind; the LQR's gain is designed on the
/// plant's linearisation).
pub(crate) fn spec_controller<T: Scalar>(
    spec: &ControllerSpec,
    plant: &SpecPlant<T>,
) -> Result<BuiltController<T>, ScenarioError> {
    Ok(match spec {
        ControllerSpec::OpenLoop => BuiltController::Static(SpecController::OpenLoop(open_loop::build())),
        ControllerSpec::Smc { .. } => BuiltController::Static(SpecController::Smc(smc::build(spec)?)),
        ControllerSpec::Ntsm { .. } => BuiltController::Static(SpecController::Ntsm(ntsm::build(spec)?)),
        ControllerSpec::Ism { .. } => BuiltController::Stateful(SpecStatefulController::Ism(ism::build(spec)?)),
        ControllerSpec::Sta { .. } => BuiltController::Stateful(SpecStatefulController::Sta(sta::build(spec)?)),
        ControllerSpec::Adaptive { .. } => return adaptive::build(spec),
        ControllerSpec::Pid { .. } => BuiltController::Stateful(SpecStatefulController::Pid(pid::build(spec)?)),
        ControllerSpec::Lqr { .. } => BuiltController::Baseline(SpecBaselineController::Lqr(lqr::build(spec, plant)?)),
        ControllerSpec::Twisting { .. } => {
            BuiltController::Baseline(SpecBaselineController::Twisting(twisting::build(spec)?))
        }
        ControllerSpec::QcSmc { .. } => BuiltController::Baseline(SpecBaselineController::QcSmc(qc_smc::build(spec)?)),
        ControllerSpec::FixedTime { .. } => {
            BuiltController::Baseline(SpecBaselineController::FixedTime(fixed_time::build(spec)?))
        }
    })
}

/// The run-time dispatched controller of `spec` for a plant of `M` states
/// named `plant` (the kinds of [`SpecChainController`]; the others are an
/// error naming `controller.kind` and why).
pub(crate) fn chain_controller<T: Scalar, const M: usize>(
    spec: &ControllerSpec,
    plant: &str,
) -> Result<SpecChainController<T, M>, ScenarioError> {
    let refuse = |why: String| Err(ScenarioError::invalid("controller.kind", why));
    Ok(match spec {
        ControllerSpec::OpenLoop => SpecChainController::OpenLoop(open_loop::build()),
        ControllerSpec::Smc { .. } => SpecChainController::Smc(smc::build(spec)?),
        ControllerSpec::Ism { .. } => SpecChainController::Ism(ism::build(spec)?),
        ControllerSpec::Sta { .. } => SpecChainController::Sta(sta::build(spec)?),
        ControllerSpec::Ntsm { .. } => {
            return refuse(format!(
                "\"ntsm\": the nonsingular terminal surface sigma = e1 + e2^(p/q)/beta is a second-order \
                 design, and the {plant} plant has {M} states (use \"smc\", \"ism\" or \"sta\")"
            ));
        }
        ControllerSpec::Adaptive { .. } => {
            return refuse(format!(
                "\"adaptive\": the scenario runner compiles eq. (25) for the 2-state plants (pendulum, gyro) \
                 only, and the {plant} plant has {M} states (compose AdaptiveSmcController in Rust for it)"
            ));
        }
        ControllerSpec::Twisting { .. } | ControllerSpec::QcSmc { .. } | ControllerSpec::FixedTime { .. } => {
            return refuse(format!(
                "\"{}\": a second-order sliding design (on sigma = x1 - x_d1 or e2 + phi(e1)), and the {plant} \
                 plant has {M} states (use \"smc\", \"ism\" or \"sta\")",
                kind_name(spec)
            ));
        }
        ControllerSpec::Pid { .. } | ControllerSpec::Lqr { .. } => {
            return refuse(format!(
                "\"{}\": the scenario runner compiles the baselines for the 2-state plants (pendulum, gyro) only, \
                 and the {plant} plant has {M} states (compose PidController or LqrController in Rust for it)",
                kind_name(spec)
            ));
        }
    })
}

/// The `kind` of `spec` in the scenario file (its serde tag).
fn kind_name(spec: &ControllerSpec) -> String {
    toml::Value::try_from(spec)
        .ok()
        .and_then(|t| t.get("kind").and_then(|k| k.as_str()).map(String::from))
        .unwrap_or_default()
}

/// A constructor's error, under `controller.`.
fn err(e: dobc_core::ParameterError) -> ScenarioError {
    ScenarioError::parameter("controller", e)
}

/// The error of a builder handed another kind's spec (the dispatch in
/// [`spec_controller`] hands each its own).
fn other_kind(kind: &str) -> ScenarioError {
    ScenarioError::invalid("controller.kind", format!("not the {kind} controller"))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn names_are_unique_and_keys_are_commented_once() {
        let mut names: Vec<_> = CONTROLLER_KINDS.iter().map(|k| k.name).collect();
        let variants: Vec<_> = CONTROLLER_KINDS
            .iter()
            .flat_map(|k| k.variants)
            .map(|v| v.name)
            .collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), CONTROLLER_KINDS.len());
        let mut unique = variants.clone();
        unique.sort_unstable();
        unique.dedup();
        assert_eq!(unique.len(), variants.len(), "{variants:?}");
        assert!(
            !variants.contains(&"scenario"),
            "compare's own name for the kept controller"
        );
        // The dumped comment of a key is the first entry's that has it: a
        // key shared by several kinds must carry the same comment in each.
        for k in CONTROLLER_KINDS {
            for (key, comment) in k.keys {
                let first = CONTROLLER_KINDS.iter().flat_map(|k| k.keys).find(|(k, _)| k == key);
                assert_eq!(first.map(|(_, c)| c), Some(comment), "{}.{key}", k.name);
            }
            let mut keys: Vec<_> = k.keys.iter().map(|(key, _)| *key).collect();
            keys.sort_unstable();
            keys.dedup();
            assert_eq!(keys.len(), k.keys.len(), "{}", k.name);
        }
    }

    /// The dotted paths of the plain values below `table` (`kind` and the
    /// switching law's table excluded).
    fn value_keys(table: &toml::Table, prefix: &str, out: &mut Vec<String>) {
        for (key, value) in table {
            let path = if prefix.is_empty() {
                key.clone()
            } else {
                format!("{prefix}.{key}")
            };
            match value {
                toml::Value::Table(inner) if key != "switching" => value_keys(inner, &path, out),
                toml::Value::Table(_) => {}
                _ if key == "kind" || key == "basis" => {}
                _ => out.push(path),
            }
        }
    }

    #[test]
    fn every_kind_round_trips_through_a_scenario_file_and_validates() {
        // One scenario of every kind: the canonical ones, and (for a kind
        // no canonical scenario uses) a compare variant's rewrite.
        let mut seen = Vec::new();
        let mut specs: Vec<ScenarioSpec> = crate::CANONICAL_NAMES
            .iter()
            .map(|n| crate::canonical(n).unwrap())
            .collect();
        let base = crate::canonical("pendulum-tracking").unwrap();
        for v in CONTROLLER_KINDS.iter().flat_map(|k| k.variants) {
            let mut spec = base.clone();
            (v.design)(&mut spec, &ObserverDesign::of(&base)).unwrap();
            specs.push(spec);
        }
        for spec in specs {
            let table = toml::Value::try_from(&spec.controller).unwrap();
            let name = table.get("kind").and_then(|v| v.as_str()).unwrap().to_string();
            let kind = controller_kind(&name).unwrap();
            // Every key the file writes for it is one its entry comments.
            let mut keys = Vec::new();
            value_keys(table.as_table().unwrap(), "", &mut keys);
            for key in keys {
                assert!(kind.keys.iter().any(|(k, _)| *k == key), "{name}: {key}");
            }
            let text = crate::to_toml(&spec).unwrap();
            assert_eq!(crate::from_toml(&text).unwrap(), spec, "{name}");
            crate::validate(&spec).unwrap();
            seen.push(name);
        }
        for k in CONTROLLER_KINDS {
            assert!(seen.iter().any(|n| n == k.name), "{}: no scenario of this kind", k.name);
        }
    }

    #[test]
    fn every_design_rule_writes_its_own_kind() {
        let base = crate::canonical("pendulum-tracking").unwrap();
        let design = ObserverDesign::of(&base);
        for k in CONTROLLER_KINDS {
            for v in k.variants {
                let mut spec = base.clone();
                (v.design)(&mut spec, &design).unwrap();
                let table = toml::Value::try_from(&spec.controller).unwrap();
                assert_eq!(table.get("kind").and_then(|v| v.as_str()), Some(k.name), "{}", v.name);
                crate::validate(&spec).unwrap();
            }
        }
    }
}
