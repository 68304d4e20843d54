//! `dobc compare`: one scenario run with several observers (and, through the
//! same kind of registry, several controllers), scored side by side.
//!
//! A study is a grid of **variants**: each [`Variant`] has a name and a
//! function that rewrites one section of a [`ScenarioSpec`] — its observer
//! ([`OBSERVERS`]) or its controller ([`CONTROLLERS`]) — with gains derived
//! from the scenario's [`Design`]. [`compare`] runs every (controller,
//! observer) pair of [`CompareOptions`], and writes into one folder
//!
//! * `NAME-OBSERVER.csv` per run (`NAME-CONTROLLER-OBSERVER.csv` when
//!   controllers were named), the run record as `dobc run` writes it;
//! * `compare.md` and `compare.json`: per run the gains used and the
//!   metrics of [`crate::metrics`] — RMS and max |d̃| for t > 5 s, IAE of
//!   e = x1 − x1d, total variation and max of u, max |e| for t ≥ 10 s — and
//!   the cost per RK4 step;
//! * `compare-d-tilde`, `compare-e` and, with controllers named,
//!   `compare-u` (SVG, PNG, PDF): d̃(t) beside |d̃| on a log axis, e(t)
//!   and u(t) of every run, in one panel per controller (or per observer)
//!   when there are more than five runs (the module `figures`).
//!
//! **d̃ is scored against the lumped disturbance** D = d + g2ᵀ(Δf + g1Δu)/|g2|²
//! (the record's `d_lumped`, [`EstimateTarget::Lumped`]), not against d:
//! every observer here integrates the nominal model, so Δf and g1Δu enter
//! its error dynamics exactly as d does and no observer of the disturbance
//! channel can tell them apart. Where the truth has no Δf and no Δu (the
//! pendulum scenarios but the adaptive one) D = d and the two scores agree;
//! on the gyro D = d + β sin x1.
//!
//! # Comparable bandwidth
//!
//! The gains of every observer are derived from one number, the bandwidth
//! λ of the scenario's own NDO (λ = l·g2, [`Design::of`]; 1 when the
//! scenario has no NDO), so that the slowest error pole of every linear
//! observer sits at −λ:
//!
//! (each rule is its kind's entry in the observer registry,
//! [`dobc_scenarios::OBSERVER_KINDS`])
//!
//! | variant | gains |
//! |---|---|
//! | `ndo` | p = λ xₙ (the scenario's own l, if it has an NDO): d̃/D = s/(s + λ) |
//! | `eso` | ω0 = λ: both poles at −λ, d̃/D = s(s + 2λ)/(s + λ)² |
//! | `harmonic` | the constant and the distinct frequencies ω of the scenario's sinusoid and gyro-forcing terms, poles −λ, −2λ, …, −mλ |
//! | `ho-ndo` | degree 1 (ramps), poles −λ, −2λ |
//! | `sto` | L = 2 Σ (|a| ω for each sinusoid or gyro forcing, |slope| for each ramp), at least λ²: twice the bound of the disturbance's explicit time rate (its state-dependent rate is not known in advance) |
//! | `ude` | 1/T = λ: the filter 1/(T s + 1) at the NDO's rate, d̃/D = T s/(T s + 1) |
//! | `none` | no observer |
//!
//! Distinct poles −kλ rather than a repeated −λ: for m = 3 a triple pole at
//! −1 leaves t²e^{−t} terms that are still large at t = 5 s (RMS d̃ ≈ 8×
//! below the NDO's on pendulum-tracking, against ≈ 220× for −1, −2, −3).
//!
//! The cost per step (`ns_per_step`) is the wall-clock time of the fastest of
//! three runs of the scenario without recording, divided by its steps: it
//! depends on the machine and its load, and is the only value in
//! `compare.json` that does.

use super::figures::{draw, grid_run};
use super::study::{CompareError, CompareRow, io, rows_markdown, score_run};
use super::units::Units;
use crate::metrics::EstimateTarget;
use crate::run::{LoopRun, LoopRunEnd};
use dobc_io::RowSink;
use dobc_scenarios::{ScenarioError, ScenarioSpec};
use serde::Serialize;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::path::PathBuf;

/// The number every variant's gains are derived from (the observer
/// registry's design, [`dobc_scenarios::ObserverDesign`]).
pub use dobc_scenarios::ObserverDesign as Design;

/// A named rewrite of one section of a scenario.
#[derive(Debug, Clone, Copy)]
pub struct Variant {
    /// The name used on the command line and in file names.
    pub name: &'static str,
    /// Legend text in the figures.
    pub label: &'static str,
    /// One line on what it is.
    pub summary: &'static str,
    /// Rewrites the spec for the design; returns the gains it chose, in words.
    pub apply: fn(&mut ScenarioSpec, &Design) -> Result<String, String>,
}

/// The observer variants, by name: one per entry of the observer registry
/// [`dobc_scenarios::OBSERVER_KINDS`], whose design rule is the variant's
/// rewrite. To add one, add a registry entry.
pub const OBSERVERS: &[Variant] = &{
    const KINDS: &[dobc_scenarios::ObserverKind] = dobc_scenarios::OBSERVER_KINDS;
    let mut out = [KEEP_OBSERVER; KINDS.len()];
    let mut i = 0;
    while i < KINDS.len() {
        out[i] = Variant {
            name: KINDS[i].name,
            label: KINDS[i].label,
            summary: KINDS[i].summary,
            apply: KINDS[i].design,
        };
        i += 1;
    }
    out
};

/// The controller variants, by name: `scenario` keeps the scenario's own
/// controller, then one per design rule of the controller registry
/// [`dobc_scenarios::CONTROLLER_KINDS`] (its entries' variants, in
/// registry order), whose rule is the variant's rewrite. Every rule reads
/// the scenario's surface coefficients c, reaching gain η, κ, layer width φ
/// and authority threshold when it has an eq. (14) or eq. (25) controller
/// (otherwise c = [1, 1], η = 1, κ = 1/4, φ = 0.05; [`SmcDesign`]):
///
/// | variant | controller |
/// |---|---|
/// | `smc-sign` | eq. (14), σ = cᵀe, η sign σ |
/// | `smc-sat` | eq. (14), η sat(σ/φ) (eq. 40) |
/// | `smc-tanh` | eq. (14), η tanh(σ/φ) |
/// | `smc-power-rate` | eq. (14), η\|σ\|^{1/2} sign σ (Gao & Hung 1993) |
/// | `smc-exponential` | eq. (14), η sat(σ/φ) + 2σ (Gao & Hung 1993) |
/// | `sta` | super-twisting (Levant 1993) on σ = cᵀe, k1 = 3, k2 = 4 (the gains `dobc verify pendulum-tracking-sta` checks) |
/// | `ntsm` | eq. (14) on the nonsingular terminal surface (Feng, Yu & Man 2002), β = 2, p/q = 5/3, η sign s |
/// | `ism` | eq. (14) on the integral surface (Utkin & Shi 1996) over c, nominal poles at −2, η sat(σ/φ) |
///
/// To add one, add a design rule to its kind's registry entry.
pub const CONTROLLERS: &[Variant] = &{
    const KINDS: &[dobc_scenarios::ControllerKind] = dobc_scenarios::CONTROLLER_KINDS;
    // `scenario` and every entry's variants.
    const COUNT: usize = {
        let mut n = 1;
        let mut i = 0;
        while i < KINDS.len() {
            n += KINDS[i].variants.len();
            i += 1;
        }
        n
    };
    let mut out = [KEEP_CONTROLLER; COUNT];
    let mut at = 1;
    let mut i = 0;
    while i < KINDS.len() {
        let variants = KINDS[i].variants;
        let mut j = 0;
        while j < variants.len() {
            out[at] = Variant {
                name: variants[j].name,
                label: variants[j].label,
                summary: variants[j].summary,
                apply: variants[j].design,
            };
            at += 1;
            j += 1;
        }
        i += 1;
    }
    out
};

/// The sliding-mode design the controller variants share (the controller
/// registry's, [`dobc_scenarios::SmcDesign`]).
pub use dobc_scenarios::SmcDesign;

/// The controller kept as the scenario has it (the variant `scenario`, and
/// the one run when no controller is named).
const KEEP_CONTROLLER: Variant = Variant {
    name: "scenario",
    label: "scenario's controller",
    summary: "the scenario's own controller",
    apply: keep_controller,
};

/// The observer kept as the scenario has it (when only controllers are
/// named).
const KEEP_OBSERVER: Variant = Variant {
    name: "scenario",
    label: "scenario's observer",
    summary: "the scenario's own observer",
    apply: keep_observer,
};

fn keep_observer(spec: &mut ScenarioSpec, _d: &Design) -> Result<String, String> {
    Ok(format!("{:?}", spec.observer))
}

fn keep_controller(_spec: &mut ScenarioSpec, _d: &Design) -> Result<String, String> {
    Ok("as in the scenario".into())
}

/// What to compare, and where.
#[derive(Debug, Clone)]
pub struct CompareOptions {
    /// The scenario (its observer and controller sections are rewritten).
    pub scenario: ScenarioSpec,
    /// Observer variant names ([`OBSERVERS`]); empty with controllers
    /// named: the scenario's own observer, and file names
    /// `NAME-CONTROLLER.csv` without an observer part.
    pub observers: Vec<String>,
    /// Controller variant names ([`CONTROLLERS`]); empty: the scenario's
    /// own controller, and file names without a controller part.
    pub controllers: Vec<String>,
    /// Output folder (created if missing).
    pub out: PathBuf,
}

/// The whole study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompareReport {
    /// The scenario's name.
    pub scenario: String,
    /// What d̃ is measured against (`d_lumped`: see the module documentation).
    pub d_tilde_against: &'static str,
    /// The design the gains were derived from.
    pub design: Design,
    /// One row per run, controllers outer, observers inner, in the order named.
    pub rows: Vec<CompareRow>,
}

fn resolve(kind: &'static str, registry: &'static [Variant], names: &[String]) -> Result<Vec<Variant>, CompareError> {
    names
        .iter()
        .map(|n| {
            registry
                .iter()
                .find(|v| v.name == n.as_str())
                .copied()
                .ok_or_else(|| CompareError::UnknownVariant {
                    kind,
                    name: n.clone(),
                    known: registry.iter().map(|v| v.name).collect::<Vec<_>>().join(", "),
                })
        })
        .collect()
}

/// Runs the study of `options` and writes its files; see the module
/// documentation.
pub fn compare(options: &CompareOptions) -> Result<CompareReport, CompareError> {
    let base = &options.scenario;
    let named_controllers = !options.controllers.is_empty();
    let named_observers = !options.observers.is_empty() || !named_controllers;
    let observers = if named_observers {
        resolve("observer", OBSERVERS, &options.observers)?
    } else {
        vec![KEEP_OBSERVER]
    };
    if observers.is_empty() {
        return Err(CompareError::NoVariants("observer"));
    }
    let controllers = if named_controllers {
        resolve("controller", CONTROLLERS, &options.controllers)?
    } else {
        vec![CONTROLLERS[0]]
    };
    let design = Design::of(base);
    let out = &options.out;
    std::fs::create_dir_all(out).map_err(io(out))?;
    let mut rows = Vec::new();
    let mut traces = HashMap::new();
    let mut keys = Vec::new();
    for (ci, c) in controllers.iter().enumerate() {
        for (oi, o) in observers.iter().enumerate() {
            let mut spec = base.clone();
            let fit = |kind: &'static str, name: &'static str| {
                move |message| CompareError::DoesNotFit {
                    kind,
                    name: name.to_string(),
                    scenario: base.name.clone(),
                    message,
                }
            };
            let controller_gains = (c.apply)(&mut spec, &design).map_err(fit("controller", c.name))?;
            let observer_gains = (o.apply)(&mut spec, &design).map_err(fit("observer", o.name))?;
            let (variant, stem) = match (named_controllers, named_observers) {
                (true, true) => (
                    format!("{}/{}", c.name, o.name),
                    format!("{}-{}-{}", base.name, c.name, o.name),
                ),
                (true, false) => (c.name.to_string(), format!("{}-{}", base.name, c.name)),
                _ => (o.name.to_string(), format!("{}-{}", base.name, o.name)),
            };
            spec.name = stem.clone();
            dobc_scenarios::validate(&spec).map_err(|source| CompareError::Scenario {
                variant: variant.clone(),
                scenario: base.name.clone(),
                source,
            })?;
            let csv = format!("{stem}.csv");
            let run = ScenarioRun(&spec);
            let scored = score_run(&run, spec.t_end, &out.join(&csv), EstimateTarget::Lumped, &variant)?;
            keys.push(grid_run(
                stem.clone(),
                (ci, c.label),
                (oi, o.label),
                (named_controllers, named_observers),
                !matches!(spec.observer, dobc_scenarios::ObserverSpec::None),
            ));
            let row = CompareRow::of(o.name.to_string(), observer_gains, csv, &scored, &run);
            rows.push(CompareRow {
                controller: named_controllers.then(|| c.name.to_string()),
                controller_gains: named_controllers.then_some(controller_gains),
                ..row
            });
            traces.insert(stem, scored.trace);
        }
    }
    let report = CompareReport {
        scenario: base.name.clone(),
        d_tilde_against: "d_lumped",
        design,
        rows,
    };
    draw(&keys, &traces, out, named_controllers, &Units::of(&base.plant))?;
    let md = out.join("compare.md");
    std::fs::write(&md, markdown(&report, base)).map_err(io(&md))?;
    let json = out.join("compare.json");
    std::fs::write(&json, serde_json::to_string_pretty(&report)? + "\n").map_err(io(&json))?;
    Ok(report)
}

/// `compare.md`.
pub fn markdown(r: &CompareReport, scenario: &ScenarioSpec) -> String {
    let mut s = String::new();
    // Writing to a String cannot fail: the results are ignored below.
    let _ = writeln!(s, "# dobc compare: {}\n", r.scenario);
    let _ = writeln!(s, "{}\n", scenario.description);
    let _ = writeln!(
        s,
        "Observer gains matched to the bandwidth lambda = {} of the scenario's NDO (the slowest error pole \
         of every linear observer at -lambda; see `dobc_study::compare`). d~ = D - d_hat is measured \
         against the lumped disturbance D (`d_lumped`: d plus the Delta f and g1 Delta u the observer cannot \
         tell apart from d) over t > 5 s; IAE of e = x1 - x1d over the run; max |e| over t >= 10 s; \
         ns/step: fastest of three unrecorded runs, machine-dependent.\n",
        r.design.lambda
    );
    s.push_str(&rows_markdown(&r.rows));
    s
}

/// A scenario as a [`LoopRun`]: `dobc_scenarios::run`, recording every step.
#[derive(Debug, Clone, Copy)]
pub struct ScenarioRun<'a>(pub &'a ScenarioSpec);

impl LoopRun for ScenarioRun<'_> {
    fn states(&self) -> usize {
        self.0.x0.len()
    }

    fn column_names(&self) -> Vec<String> {
        /// Keeps the column names.
        struct Names(Vec<String>);
        impl RowSink for Names {
            fn columns(&mut self, names: &[String]) -> std::io::Result<()> {
                self.0 = names.to_vec();
                // Stops the run: only the names are wanted.
                Err(std::io::Error::other("names only"))
            }
            fn row(&mut self, _values: &[Option<f64>]) -> std::io::Result<()> {
                Ok(())
            }
        }
        let mut names = Names(Vec::new());
        let _ = dobc_scenarios::run(self.0, 1, &mut names);
        names.0
    }

    fn run(&self, sink: &mut dyn RowSink) -> Result<LoopRunEnd, String> {
        match dobc_scenarios::run(self.0, 1, sink) {
            Ok(summary) => Ok(LoopRunEnd {
                steps: summary.steps,
                t_final: summary.t_final,
                error: None,
            }),
            Err(ScenarioError::Run(f)) => Ok(LoopRunEnd {
                steps: f.summary.steps,
                t_final: f.summary.t_final,
                error: Some(f.error),
            }),
            Err(e) => Err(e.to_string()),
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn variants_have_unique_names() {
        for reg in [OBSERVERS, CONTROLLERS] {
            let mut names: Vec<_> = reg.iter().map(|v| v.name).collect();
            names.sort_unstable();
            names.dedup();
            assert_eq!(names.len(), reg.len());
        }
    }

    #[test]
    fn observers_are_the_registry() {
        let names: Vec<_> = OBSERVERS.iter().map(|v| v.name).collect();
        let kinds: Vec<_> = dobc_scenarios::OBSERVER_KINDS.iter().map(|k| k.name).collect();
        assert_eq!(names, kinds);
        assert!(names.contains(&"ude"));
    }

    #[test]
    fn controllers_are_the_registrys_design_rules() {
        let names: Vec<_> = CONTROLLERS.iter().map(|v| v.name).collect();
        let mut rules = vec!["scenario"];
        rules.extend(
            dobc_scenarios::CONTROLLER_KINDS
                .iter()
                .flat_map(|k| k.variants)
                .map(|v| v.name),
        );
        assert_eq!(names, rules);
        // The list `dobc compare --help` has always shown, in its order,
        // then the kinds of issue 23 (second-order families, baselines).
        assert_eq!(
            names,
            [
                "scenario",
                "smc-sign",
                "smc-sat",
                "smc-tanh",
                "smc-power-rate",
                "smc-exponential",
                "sta",
                "ntsm",
                "ism",
                "twisting",
                "qc-smc",
                "fixed-time",
                "pid",
                "lqr"
            ]
        );
        let err = resolve("controller", CONTROLLERS, &["h-infinity".to_string()]).unwrap_err();
        let CompareError::UnknownVariant { known, .. } = &err else {
            panic!("{err}")
        };
        assert_eq!(known.split(", ").collect::<Vec<_>>(), names);
    }

    #[test]
    fn an_unknown_observer_names_every_registered_kind() {
        let err = resolve("observer", OBSERVERS, &["nope".to_string()]).unwrap_err();
        let CompareError::UnknownVariant { known, .. } = &err else {
            panic!("{err}")
        };
        let listed: Vec<_> = known.split(", ").collect();
        let kinds: Vec<_> = dobc_scenarios::OBSERVER_KINDS.iter().map(|k| k.name).collect();
        assert_eq!(listed, kinds);
    }
}
