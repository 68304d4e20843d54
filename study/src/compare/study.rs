//! The study on any loop: variants run one after another, each scored by
//! the streaming metrics while its record is written, then the overlay
//! figures and `compare.md` / `compare.json`.
//!
//! [`Study`] compares the user's own loops ([`LoopRun`], e.g. a
//! [`crate::TypedLoop`] of any state size); the scenario client
//! ([`super::compare`]) runs the built-in scenarios' variants through the
//! same [`score_run`], [`draw`] and [`rows_markdown`].

use super::figures::{FIGURE_CURVES, FigureRun, draw};
use super::units::Units;
use crate::metrics::{EstimateTarget, Metrics, MetricsSink};
use crate::run::LoopRun;
use crate::trace::Trace;
use crate::{Outcome, Tee, num};
use dobc_core::{EvalError, SimError};
use dobc_io::{CsvSink, RowSink};
use dobc_scenarios::ScenarioError;
use serde::Serialize;
use std::collections::HashMap;
use std::fmt::Write as _;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use std::time::Instant;
use thiserror::Error;

/// Why a study could not be done (a run that fails is a result, reported
/// in its [`CompareRow`], not such an error).
#[derive(Debug, Error)]
pub enum CompareError {
    /// A variant name that no registry holds.
    #[error("unknown {kind} `{name}`; known: {known}")]
    UnknownVariant {
        /// `observer` or `controller`.
        kind: &'static str,
        /// The name given.
        name: String,
        /// The names known.
        known: String,
    },
    /// An empty list of variants.
    #[error("no {0} named: give at least one")]
    NoVariants(&'static str),
    /// A variant that does not fit the scenario.
    #[error("{kind} `{name}` does not fit scenario `{scenario}`: {message}")]
    DoesNotFit {
        /// `observer` or `controller`.
        kind: &'static str,
        /// The variant.
        name: String,
        /// The scenario.
        scenario: String,
        /// Why.
        message: String,
    },
    /// A variant made the scenario invalid.
    #[error("{variant} on scenario `{scenario}`: {source}")]
    Scenario {
        /// The run (`OBSERVER` or `CONTROLLER/OBSERVER`).
        variant: String,
        /// The scenario.
        scenario: String,
        /// The cause.
        source: ScenarioError,
    },
    /// A loop could not be run at all (not a run that fails, which is a
    /// result).
    #[error("{variant}: {message}")]
    Run {
        /// The run.
        variant: String,
        /// Why, in words.
        message: String,
    },
    /// A file or folder could not be written.
    #[error("cannot write {}: {source}", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A figure could not be drawn.
    #[error("figure {file}: {message}")]
    Figure {
        /// The figure.
        file: String,
        /// The renderer's message.
        message: String,
    },
    /// The JSON could not be serialised.
    #[error("cannot serialise compare.json: {0}")]
    Json(#[from] serde_json::Error),
}

impl From<super::figures::FigureFailed> for CompareError {
    fn from(f: super::figures::FigureFailed) -> Self {
        CompareError::Figure {
            file: f.file,
            message: f.message,
        }
    }
}

pub(crate) fn io(path: &Path) -> impl FnOnce(std::io::Error) -> CompareError + '_ {
    move |source| CompareError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// One run of the study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CompareRow {
    /// The observer variant.
    pub observer: String,
    /// The controller variant (absent when none was named).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub controller: Option<String>,
    /// The controller's gains, in words (absent when none was named).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub controller_gains: Option<String>,
    /// The observer's gains, in words.
    pub observer_gains: String,
    /// The record's file name.
    pub csv: String,
    /// How the run ended.
    pub outcome: Outcome,
    /// RMS of d̃ = D − d̂ over t > 5 s (`None` without observer).
    pub rms_d_tilde: Option<f64>,
    /// max |d̃| over t ≥ 5 s.
    pub max_abs_d_tilde: Option<f64>,
    /// ∫|e| dt, e = x1 − x1d.
    pub iae: f64,
    /// Total variation of u.
    pub tv_u: f64,
    /// max |u|.
    pub max_abs_u: f64,
    /// The reaching time: the first recorded t at which σ = 0, σ changes
    /// sign or |σ| ≤ [`REACH_BAND`] (`None` if it never does, or without σ).
    pub reach_time: Option<f64>,
    /// |e| at the last row, e = x1 − x1d.
    pub final_abs_e: f64,
    /// max |e| over t ≥ 10 s.
    pub max_abs_e_late: Option<f64>,
    /// Wall-clock ns per RK4 step of an unrecorded run (machine-dependent).
    pub ns_per_step: f64,
}

/// What one scored run gives: how it ended, its metrics, its reaching
/// time, whether it has an estimate, and what the figures draw of it.
#[derive(Debug)]
pub(crate) struct Scored {
    pub(crate) outcome: Outcome,
    pub(crate) metrics: Metrics,
    pub(crate) reach_time: Option<f64>,
    pub(crate) estimates: bool,
    pub(crate) trace: Trace,
}

/// Runs `run` once, writing its record to `path` while the metrics (d̃
/// against `against`), the reaching time and the figures' trace are kept.
pub(crate) fn score_run(
    run: &dyn LoopRun,
    t_end: f64,
    path: &Path,
    against: EstimateTarget,
    variant: &str,
) -> Result<Scored, CompareError> {
    let file = File::create(path).map_err(io(path))?;
    let mut sink = Tee {
        a: CsvSink::new(BufWriter::new(file)),
        b: Tee {
            a: MetricsSink::against(against),
            b: Tee {
                a: Trace::new(t_end, &FIGURE_CURVES),
                b: ReachTime::default(),
            },
        },
    };
    let result = run.run(&mut sink);
    let Tee {
        a: csv_sink,
        b: Tee {
            a: metrics,
            b: Tee { a: mut trace, b: reach },
        },
    } = sink;
    csv_sink.finish().map_err(io(path))?;
    let end = result.map_err(|message| CompareError::Run {
        variant: variant.to_string(),
        message,
    })?;
    if let Some(error) = &end.error {
        // The figures mark where it stopped, and why, in a few words.
        trace.end_early(end.t_final, crate::sweep::error_class(error).replace('-', " "));
    }
    let outcome = match end.error {
        None => Outcome::Completed,
        Some(error) => Outcome::Failed {
            t: end.t_final,
            error: error.to_string(),
            lost_authority_at_x1: match &error {
                SimError::Eval(EvalError::LostControlAuthority { x, .. }) => x.first().copied(),
                _ => None,
            },
        },
    };
    Ok(Scored {
        outcome,
        metrics: metrics.metrics(),
        reach_time: reach.time,
        estimates: reach.estimates,
        trace,
    })
}

impl CompareRow {
    /// The row of a scored run (`ns_per_step` timed here).
    pub(crate) fn of(
        observer: String,
        observer_gains: String,
        csv: String,
        scored: &Scored,
        run: &dyn LoopRun,
    ) -> Self {
        let m = &scored.metrics;
        CompareRow {
            observer,
            controller: None,
            controller_gains: None,
            observer_gains,
            csv,
            outcome: scored.outcome.clone(),
            rms_d_tilde: m.rms_d_tilde_late,
            max_abs_d_tilde: m.max_abs_d_tilde_late,
            iae: m.iae,
            tv_u: m.total_variation_u,
            max_abs_u: m.max_abs_u,
            reach_time: scored.reach_time,
            final_abs_e: m.final_abs_e,
            max_abs_e_late: m.max_abs_e_steady,
            ns_per_step: time_per_step(run),
        }
    }
}

/// Nanoseconds per step of the fastest of three unrecorded runs of `run`
/// (NaN when it cannot run).
pub(crate) fn time_per_step(run: &dyn LoopRun) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let start = Instant::now();
        let steps = match run.run(&mut ()) {
            Ok(end) => end.steps,
            Err(_) => return f64::NAN,
        };
        let ns = start.elapsed().as_secs_f64() * 1e9 / steps.max(1) as f64;
        best = best.min(ns);
    }
    best
}

/// What a [`Study`] is called and where it writes.
#[derive(Debug, Clone, PartialEq)]
pub struct StudySettings {
    /// The study's name: records are `NAME-VARIANT.csv`.
    pub name: String,
    /// One line on what the loops are (the top of `compare.md`).
    pub description: String,
    /// Horizon (s) the figures' time axis is decimated over.
    pub t_end: f64,
    /// What d̃ is measured against ([`EstimateTarget::Lumped`]: the
    /// record's `d_lumped`, as `dobc compare` does).
    pub against: EstimateTarget,
    /// Output folder for the records, `compare.md` / `.json` and the
    /// figures; `None`: nothing is written (the records go to a temporary
    /// folder that is removed).
    pub out: Option<PathBuf>,
    /// The units the figures' axes name ([`Units::default`]: none).
    pub units: Units,
}

impl StudySettings {
    /// A study `name` over `[0, t_end]`, d̃ against `d_lumped`, writing
    /// nothing.
    pub fn new(name: impl Into<String>, t_end: f64) -> Self {
        Self {
            name: name.into(),
            description: String::new(),
            t_end,
            against: EstimateTarget::Lumped,
            out: None,
            units: Units::default(),
        }
    }

    /// Names the units of x1, d and u on the figures' axes.
    pub fn units(mut self, units: Units) -> Self {
        self.units = units;
        self
    }

    /// Writes into `out`.
    pub fn out(mut self, out: impl Into<PathBuf>) -> Self {
        self.out = Some(out.into());
        self
    }
}

/// A variant: its name, legend text and how its loop is built.
type Build<'a> = Box<dyn Fn() -> Result<Box<dyn LoopRun + 'a>, String> + 'a>;

/// A comparison of the user's loops, one variant each:
///
/// ```ignore
/// let rows = Study::new(StudySettings::new("third-order", 20.0))
///     .variant("ndo", build_ndo_loop)
///     .variant("harmonic", build_harmonic_loop)
///     .compare()?;
/// ```
///
/// Each build function returns a [`LoopRun`] (e.g. a [`crate::TypedLoop`]
/// of any state size), or an error in words; the variants run in the order
/// given. [`Study::compare`] returns the rows `dobc compare` prints (RMS d̃
/// and max |d̃| over t > 5 s, IAE, TV(u), max |u|, reach time, final |e|,
/// ns/step) and, with [`StudySettings::out`], writes the records, the
/// overlay figures and `compare.md` / `compare.json`.
pub struct Study<'a> {
    settings: StudySettings,
    variants: Vec<(String, Build<'a>)>,
}

/// The report of a [`Study`] (`compare.json`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StudyReport {
    /// The study's name.
    pub study: String,
    /// What d̃ is measured against.
    pub d_tilde_against: &'static str,
    /// One row per variant, in the order given.
    pub rows: Vec<CompareRow>,
}

impl<'a> Study<'a> {
    /// A study without variants.
    pub fn new(settings: StudySettings) -> Self {
        Self {
            settings,
            variants: Vec::new(),
        }
    }

    /// Adds the variant `name`, whose loop `build` makes.
    pub fn variant<L: LoopRun + 'a>(
        mut self,
        name: impl Into<String>,
        build: impl Fn() -> Result<L, String> + 'a,
    ) -> Self {
        let build: Build<'a> = Box::new(move || build().map(|l| Box::new(l) as Box<dyn LoopRun + 'a>));
        self.variants.push((name.into(), build));
        self
    }

    /// Runs every variant and scores it; see [`Study`].
    pub fn compare(&self) -> Result<StudyReport, CompareError> {
        if self.variants.is_empty() {
            return Err(CompareError::NoVariants("variant"));
        }
        let st = &self.settings;
        let scratch;
        let out: &Path = match &st.out {
            Some(out) => out,
            None => {
                scratch = std::env::temp_dir().join(format!("dobc-study-{}-{}", st.name, std::process::id()));
                &scratch
            }
        };
        std::fs::create_dir_all(out).map_err(io(out))?;
        let mut rows = Vec::new();
        let mut traces = HashMap::new();
        let mut keys = Vec::new();
        for (name, build) in &self.variants {
            let run = build().map_err(|message| CompareError::Run {
                variant: name.clone(),
                message,
            })?;
            let stem = format!("{}-{name}", st.name);
            let csv = format!("{stem}.csv");
            let scored = score_run(run.as_ref(), st.t_end, &out.join(&csv), st.against, name)?;
            rows.push(CompareRow::of(name.clone(), String::new(), csv, &scored, run.as_ref()));
            keys.push(FigureRun {
                stem: stem.clone(),
                outer: None,
                inner: (keys.len(), name.clone()),
                estimates: scored.estimates,
            });
            traces.insert(stem, scored.trace);
        }
        let report = StudyReport {
            study: st.name.clone(),
            d_tilde_against: st.against.column(),
            rows,
        };
        if st.out.is_none() {
            // Nothing was asked for: the scratch records go.
            let _ = std::fs::remove_dir_all(out);
            return Ok(report);
        }
        draw(&keys, &traces, out, false, &self.settings.units).map_err(CompareError::from)?;
        let mut md = String::new();
        let _ = writeln!(md, "# dobc study: {}\n", st.name);
        if !st.description.is_empty() {
            let _ = writeln!(md, "{}\n", st.description);
        }
        let _ = writeln!(
            md,
            "d~ = D - d_hat is measured against `{}` over t > 5 s; IAE of e = x1 - x1d over the run; max |e| over \
             t >= 10 s; ns/step: fastest of three unrecorded runs, machine-dependent.\n",
            report.d_tilde_against
        );
        md.push_str(&rows_markdown(&report.rows));
        let path = out.join("compare.md");
        std::fs::write(&path, md).map_err(io(&path))?;
        let json = out.join("compare.json");
        std::fs::write(&json, serde_json::to_string_pretty(&report)? + "\n").map_err(io(&json))?;
        Ok(report)
    }
}

/// The tables of `compare.md` (the runs, then the controllers when any
/// row names one, then the failures), after a client's header.
pub fn rows_markdown(rows: &[CompareRow]) -> String {
    let mut s = runs_table(rows, true);
    if rows.iter().any(|row| row.controller.is_some()) {
        // Writing to a String cannot fail: the result is ignored.
        let _ = writeln!(
            s,
            "\n## Controllers\n\nReach time: the first t at which sigma = 0, changes sign or |sigma| <= {REACH_BAND:e} \
             (0 for the integral surface, which starts on sigma = 0). TV(u) = sum |u(t_k) - u(t_k-1)| over the RK4 steps \
             (the chattering index). final |e| at the last row.\n"
        );
        s.push_str(&controllers_table(rows));
    }
    for row in rows {
        if let Outcome::Failed { error, .. } = &row.outcome {
            let who = match &row.controller {
                Some(c) => format!("{c} / {}", row.observer),
                None => row.observer.clone(),
            };
            let _ = writeln!(s, "\n- {who}: {error}");
        }
    }
    s
}

fn outcome_cell(outcome: &Outcome) -> String {
    match outcome {
        Outcome::Completed => "completed".to_string(),
        Outcome::Failed { t, .. } => format!("failed at t = {t:.3} s"),
    }
}

/// The runs table of `compare.md`: one row per run, with d̃, e and u
/// metrics. `with_timing` adds the ns/step column, the one
/// machine-dependent cell; without it the table is bit-reproducible (what
/// `docs/observers.md` shows and its test compares).
pub fn runs_table(rows: &[CompareRow], with_timing: bool) -> String {
    let mut s = String::new();
    // Writing to a String cannot fail: the results are ignored below.
    let ndo_rms = rows
        .iter()
        .find(|row| row.observer == "ndo" && row.controller.is_none())
        .and_then(|row| row.rms_d_tilde);
    let timing_head = if with_timing { " ns/step |" } else { "" };
    let _ = writeln!(
        s,
        "| run | gains | RMS d̃ (t > 5 s) | NDO's / this | max \\|d̃\\| (t ≥ 5 s) | IAE | TV(u) | max \\|u\\| | max \\|e\\| (t ≥ 10 s) |{timing_head} outcome |"
    );
    let _ = writeln!(
        s,
        "|---|---|---|---|---|---|---|---|---|{}---|",
        if with_timing { "---|" } else { "" }
    );
    for row in rows {
        let name = match &row.controller {
            Some(c) => format!("{c} / {}", row.observer),
            None => row.observer.clone(),
        };
        let ratio = match (ndo_rms, row.rms_d_tilde) {
            (Some(a), Some(b)) if b > 0.0 => num(Some(a / b)),
            _ => "—".into(),
        };
        let timing = if with_timing {
            format!(" {:.0} |", row.ns_per_step)
        } else {
            String::new()
        };
        let _ = writeln!(
            s,
            "| {name} | {} | {} | {ratio} | {} | {} | {} | {} | {} |{timing} {} |",
            row.observer_gains,
            num(row.rms_d_tilde),
            num(row.max_abs_d_tilde),
            num(Some(row.iae)),
            num(Some(row.tv_u)),
            num(Some(row.max_abs_u)),
            num(row.max_abs_e_late),
            outcome_cell(&row.outcome),
        );
    }
    s
}

/// The controllers table of `compare.md`: reach time, IAE, TV(u), max |u|
/// and final |e| per run (no machine-dependent cell; what
/// `docs/controllers.md` shows and its test compares).
pub fn controllers_table(rows: &[CompareRow]) -> String {
    let mut s = String::new();
    // Writing to a String cannot fail: the results are ignored below.
    let _ = writeln!(
        s,
        "| controller | observer | gains | reach time (s) | IAE | TV(u) | max \\|u\\| | final \\|e\\| | outcome |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|");
    for row in rows {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} |",
            row.controller.as_deref().unwrap_or("scenario"),
            row.observer,
            row.controller_gains.as_deref().unwrap_or("-"),
            num(row.reach_time),
            num(Some(row.iae)),
            num(Some(row.tv_u)),
            num(Some(row.max_abs_u)),
            num(Some(row.final_abs_e)),
            outcome_cell(&row.outcome),
        );
    }
    s
}

/// The band on |σ| that counts as reaching the surface in
/// [`CompareRow::reach_time`] (besides σ = 0 or a sign change).
pub const REACH_BAND: f64 = 1e-3;

/// A [`RowSink`] that finds the reaching time in the `sigma` column, and
/// whether the run has an estimate d̂ (its first row has a `d_hat`).
#[derive(Debug, Default)]
struct ReachTime {
    columns: Option<(usize, usize)>,
    d_hat: Option<usize>,
    rows: usize,
    previous: Option<f64>,
    time: Option<f64>,
    estimates: bool,
}

impl RowSink for ReachTime {
    fn columns(&mut self, names: &[String]) -> std::io::Result<()> {
        let t = names.iter().position(|n| n == "t");
        let sigma = names.iter().position(|n| n == "sigma");
        self.columns = t.zip(sigma);
        self.d_hat = names.iter().position(|n| n == "d_hat");
        Ok(())
    }
    fn row(&mut self, values: &[Option<f64>]) -> std::io::Result<()> {
        if self.rows == 0 {
            self.estimates = self.d_hat.is_some_and(|i| values.get(i).copied().flatten().is_some());
        }
        self.rows += 1;
        let (Some((it, is)), None) = (self.columns, self.time) else {
            return Ok(());
        };
        let (Some(t), Some(sigma)) = (values[it], values[is]) else {
            return Ok(());
        };
        let crossed = self.previous.is_some_and(|p| p * sigma <= 0.0);
        if sigma.abs() <= REACH_BAND || crossed {
            self.time = Some(t);
        }
        self.previous = Some(sigma);
        Ok(())
    }
}
