//! # dobc-reproduce
//!
//! Reproduces M. Chen and W.-H. Chen (2010): runs every canonical scenario
//! ([method §7](dobc_core::method#7-canonical-scenarios),
//! [`dobc_scenarios::CANONICAL_NAMES`]) at full resolution and writes, into
//! one folder,
//!
//! * `NAME.csv` per scenario — the run record of
//!   [method §8](dobc_core::method#8-the-run-record-csv-contract), as
//!   `dobc run` writes it;
//! * the figures of [`figures::FIGURES`] as SVG, PNG and PDF, all three from
//!   one vector figure in one style (dobc-figures) — the paper's
//!   Figures 1–14 re-drawn from our runs, then the beyond-the-paper ones;
//! * `summary.md` and `summary.json` — per scenario the [`Metrics`]
//!   (settling time, IAE, ISE, max |u|, total variation of u, RMS d̃, final
//!   |e|, defined in [`dobc_study::metrics`]) and the [`checks`]: ranges read off the
//!   paper's figures or derived from the design, the paper's claims (one is
//!   not reproduced, and the headline says so), and info rows that are
//!   shown, not counted.
//!
//! The metrics are accumulated while the rows stream past ([`MetricsSink`]),
//! next to the CSV writer ([`Tee`]), and so is what the figures draw
//! ([`Trace`], a min–max envelope per time slice): memory does not grow with
//! the horizon. Scenarios run in parallel (rayon), and so do the figures;
//! every output file is deterministic (timings are only printed, never
//! written).
//!
//! A scenario that ends in an error is a result, not a failure of
//! `reproduce`: the no-observer stress case is *expected* to fail — the pole
//! falls, control authority is lost at |x1| ≈ π/2 — and its check passes
//! only when that is how it ended.
//!
//! ```no_run
//! let report = dobc_reproduce::reproduce(&dobc_reproduce::Options::new("out"))?;
//! assert!(report.all_checks_pass);
//! # Ok::<(), dobc_reproduce::ReproduceError>(())
//! ```

pub mod checks;
pub mod figures;
mod summary;
pub mod tradeoff;

pub use checks::{Check, ExpectedOutcome};
pub use dobc_study::Outcome;
pub use figures::FIGURES;
pub use summary::{docs_excerpt, markdown, write_summary};

use dobc_study::{Metrics, MetricsSink, Tee, Trace};

use dobc_core::{EvalError, SimError};
use dobc_io::{CsvSink, RunStatus, StagingDir};
use dobc_scenarios::{ScenarioError, ScenarioSpec, all_canonical};
use rayon::prelude::*;
use serde::Serialize;
use std::collections::HashMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};
use thiserror::Error;

/// What to reproduce, and where.
#[derive(Debug, Clone)]
pub struct Options {
    /// Output folder (created if missing).
    pub out: PathBuf,
    /// Shorten every scenario to this horizon (s), for quick tries and
    /// tests; the paper checks are then not meaningful.
    pub t_end: Option<f64>,
    /// The scenarios to run (default: every canonical one).
    pub scenarios: Vec<ScenarioSpec>,
}

impl Options {
    /// Every canonical scenario, full horizon, into `out`.
    pub fn new(out: impl Into<PathBuf>) -> Self {
        Self {
            out: out.into(),
            t_end: None,
            scenarios: all_canonical(),
        }
    }
}

/// Why `reproduce` could not do its job (a scenario that fails as a run is
/// not such an error: it is reported in its [`ScenarioReport`]).
#[derive(Debug, Error)]
pub enum ReproduceError {
    /// A file or folder could not be written.
    #[error("cannot write {}: {source}", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// The cause.
        source: std::io::Error,
    },
    /// A scenario is invalid (it could not be built).
    #[error("scenario `{name}`: {source}")]
    Scenario {
        /// Its name.
        name: String,
        /// The cause.
        source: ScenarioError,
    },
    /// The checks of a scenario (or of a pair: `name` is then "a vs b")
    /// could not be measured: a constant of a bound is not in the scenario
    /// in the form the bound is derived for, or the Lyapunov estimate failed.
    #[error("checks of `{name}`: {source}")]
    Check {
        /// The scenario (or the pair).
        name: String,
        /// The cause.
        source: checks::CheckError,
    },
    /// The summary could not be serialised.
    #[error("cannot serialise the summary: {0}")]
    Json(#[from] serde_json::Error),
}

fn io_err(path: &Path) -> impl FnOnce(std::io::Error) -> ReproduceError + '_ {
    move |source| ReproduceError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// One scenario's results.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ScenarioReport {
    /// Scenario name.
    pub name: String,
    /// What it is.
    pub description: String,
    /// Horizon it was run to (s).
    pub t_end: f64,
    /// The record's file name in the output folder.
    pub csv: String,
    /// The paper's figures drawn from it.
    pub paper_figures: Vec<u8>,
    /// How it was expected to end.
    pub expected_outcome: ExpectedOutcome,
    /// How it ended.
    pub outcome: Outcome,
    /// Whether the outcome is the expected one.
    pub outcome_as_expected: bool,
    /// The metrics (up to the failure, for a failed run).
    pub metrics: Metrics,
    /// The checks against the paper's figures.
    pub checks: Vec<Check>,
    /// Outcome as expected and every check passes.
    pub pass: bool,
}

/// A check across two scenarios.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ComparisonReport {
    /// The scenarios compared.
    pub scenarios: [String; 2],
    /// The check.
    pub check: Check,
}

/// What became of one figure.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "status", rename_all = "kebab-case")]
pub enum FigureStatus {
    /// Drawn: the three file names.
    Rendered {
        /// The SVG file.
        svg: String,
        /// The PNG file.
        png: String,
        /// The PDF file.
        pdf: String,
    },
    /// Not drawn, for `reason` (a scenario it needs is not registered).
    Skipped {
        /// Why.
        reason: String,
    },
    /// Drawing failed.
    Failed {
        /// The error.
        error: String,
    },
}

/// One figure's entry in the report.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FigureReport {
    /// File stem.
    pub file: String,
    /// The paper's figure number (`None`: beyond the paper).
    pub paper_figure: Option<u8>,
    /// Caption.
    pub caption: String,
    /// What became of it.
    pub status: FigureStatus,
}

/// Everything `reproduce` did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Report {
    /// The horizon override, if any (then the checks are not meaningful).
    pub t_end_override: Option<f64>,
    /// Per scenario, in the order run.
    pub scenarios: Vec<ScenarioReport>,
    /// Checks across scenarios.
    pub comparisons: Vec<ComparisonReport>,
    /// Per figure, in [`FIGURES`] order.
    pub figures: Vec<FigureReport>,
    /// Every run ended as expected and no range check failed (info rows
    /// and the paper's claims aside: a claim that fails is reported in
    /// [`Report::not_reproduced`], not as a failure).
    pub all_checks_pass: bool,
    /// The paper's claims our runs contradict, one line each.
    pub not_reproduced: Vec<String>,
    /// No figure failed to draw (skipped ones aside).
    pub all_figures_drawn: bool,
}

impl Report {
    /// The figures skipped, with their reasons.
    pub fn skipped_figures(&self) -> Vec<(&str, &str)> {
        self.figures
            .iter()
            .filter_map(|f| match &f.status {
                FigureStatus::Skipped { reason } => Some((f.file.as_str(), reason.as_str())),
                _ => None,
            })
            .collect()
    }
}

/// The first clause of a run error ("lost control authority at t = …: …"
/// → "lost control authority"), for the note by a figure's end marker.
fn short_reason(error: &str) -> String {
    error.split(" at t = ").next().unwrap_or(error).to_string()
}

/// Runs one scenario into its CSV, its metrics and its trace.
///
/// `out` is the staging folder: the record and its `NAME.status.json`
/// (see [`dobc_io::RunStatus`]) are moved into place with the rest.
fn run_one(spec: &ScenarioSpec, out: &Path) -> Result<(ScenarioReport, Trace), ReproduceError> {
    dobc_io::check_record_name(&spec.name).map_err(|e| ReproduceError::Scenario {
        name: spec.name.clone(),
        source: e.into(),
    })?;
    let csv = format!("{}.csv", spec.name);
    let path = out.join(&csv);
    let file = File::create(&path).map_err(io_err(&path))?;
    let mut sink = Tee {
        a: CsvSink::new(BufWriter::new(file)),
        b: Tee {
            a: MetricsSink::new(),
            b: figures::trace_for(spec),
        },
    };
    let result = dobc_scenarios::run(spec, 1, &mut sink);
    let Tee {
        a: csv_sink,
        b: Tee {
            a: metrics,
            b: mut trace,
        },
    } = sink;
    csv_sink
        .finish()
        .and_then(|f| f.get_ref().sync_all())
        .map_err(io_err(&path))?;
    let mut metrics = metrics.metrics();
    let outcome = match result {
        Ok(summary) => {
            RunStatus::new(
                &csv,
                &summary.name,
                spec.t_end,
                summary.t_final,
                summary.steps,
                summary.steps,
                None,
            )
            .write(&path)
            .map_err(io_err(&path))?;
            Outcome::Completed
        }
        Err(ScenarioError::Run(f)) => {
            RunStatus::new(
                &csv,
                &f.summary.name,
                spec.t_end,
                f.summary.t_final,
                f.summary.steps,
                f.summary.steps,
                Some(f.error.to_string()),
            )
            .write(&path)
            .map_err(io_err(&path))?;
            metrics.settling_time = None;
            let error = f.error.to_string();
            trace.end_early(f.summary.t_final, short_reason(&error));
            let lost_authority_at_x1 = match &f.error {
                SimError::Eval(EvalError::LostControlAuthority { x, .. }) => x.first().copied(),
                _ => None,
            };
            Outcome::Failed {
                t: f.summary.t_final,
                error,
                lost_authority_at_x1,
            }
        }
        Err(source) => {
            let _ = std::fs::remove_file(&path);
            return Err(ReproduceError::Scenario {
                name: spec.name.clone(),
                source,
            });
        }
    };
    let expected_outcome = checks::expected_outcome(&spec.name);
    let outcome_as_expected = match (expected_outcome, &outcome) {
        (ExpectedOutcome::Completes, Outcome::Completed) => true,
        (
            ExpectedOutcome::PoleFalls,
            Outcome::Failed {
                lost_authority_at_x1: Some(x1),
                ..
            },
        ) => checks::pole_fell(*x1),
        _ => false,
    };
    let checks = checks::checks_for(spec, &metrics).map_err(|source| ReproduceError::Check {
        name: spec.name.clone(),
        source,
    })?;
    let pass = outcome_as_expected && !checks.iter().any(Check::fails);
    let mut paper_figures: Vec<u8> = FIGURES
        .iter()
        .filter(|f| f.series.iter().any(|s| s.scenario == spec.name.as_str()))
        .filter_map(|f| f.paper_figure)
        .collect();
    paper_figures.dedup();
    Ok((
        ScenarioReport {
            name: spec.name.clone(),
            description: spec.description.clone(),
            t_end: spec.t_end,
            csv,
            paper_figures,
            expected_outcome,
            outcome,
            outcome_as_expected,
            metrics,
            checks,
            pass,
        },
        trace,
    ))
}

/// Runs the scenarios of `options`, writes their records, the figures and
/// the summary into `options.out`, and returns the report.
///
/// Everything is written into a hidden staging folder inside `options.out`
/// ([`StagingDir`]) and moved into place at the end: first the old
/// `summary.md` / `summary.json` are removed, then the records and figures
/// are renamed into place, then the new summary. An interruption before
/// that leaves the earlier outputs untouched; one while moving leaves no
/// summary, so no summary ever describes records it did not see.
pub fn reproduce(options: &Options) -> Result<Report, ReproduceError> {
    let target = &options.out;
    std::fs::create_dir_all(target).map_err(io_err(target))?;
    let staging = StagingDir::create(target).map_err(io_err(target))?;
    let out = staging.path();
    let specs: Vec<ScenarioSpec> = options
        .scenarios
        .iter()
        .map(|s| ScenarioSpec {
            t_end: options.t_end.unwrap_or(s.t_end),
            ..s.clone()
        })
        .collect();
    let runs = specs
        .par_iter()
        .map(|s| run_one(s, out))
        .collect::<Result<Vec<_>, _>>()?;
    let mut scenarios = Vec::with_capacity(runs.len());
    let mut traces = HashMap::new();
    for (report, trace) in runs {
        traces.insert(report.name.clone(), trace);
        scenarios.push(report);
    }
    let by_name: HashMap<&str, &ScenarioReport> = scenarios.iter().map(|s| (s.name.as_str(), s)).collect();
    let comparisons: Vec<ComparisonReport> = checks::comparisons(&specs)
        .map_err(|e| ReproduceError::Check {
            name: "pendulum-sat vs pendulum-sign".to_string(),
            source: e.into(),
        })?
        .into_iter()
        .filter_map(|c| {
            let a = by_name.get(c.scenarios[0])?;
            let b = by_name.get(c.scenarios[1])?;
            Some(ComparisonReport {
                scenarios: c.scenarios.map(String::from),
                check: c.check(&a.metrics, &b.metrics),
            })
        })
        .collect();
    let figures: Vec<FigureReport> = FIGURES
        .par_iter()
        .map(|f| {
            let missing = f.scenarios().into_iter().find(|s| !traces.contains_key(*s));
            let status = match missing {
                Some(s) => FigureStatus::Skipped {
                    reason: format!("scenario `{s}` not available"),
                },
                None => match dobc_study::render(f, &traces, out) {
                    Ok(_) => FigureStatus::Rendered {
                        svg: format!("{}.svg", f.file),
                        png: format!("{}.png", f.file),
                        pdf: format!("{}.pdf", f.file),
                    },
                    Err(error) => FigureStatus::Failed { error },
                },
            };
            FigureReport {
                file: f.file.to_string(),
                paper_figure: f.paper_figure,
                caption: f.caption.to_string(),
                status,
            }
        })
        .collect();
    let all_checks_pass = scenarios.iter().all(|s| s.pass) && !comparisons.iter().any(|c| c.check.fails());
    let not_reproduced = scenarios
        .iter()
        .flat_map(|s| s.checks.iter().map(move |c| (s.name.clone(), c)))
        .chain(comparisons.iter().map(|c| (c.scenarios.join(" vs "), &c.check)))
        .filter(|(_, c)| c.verdict == checks::Verdict::NotReproduced)
        .map(|(who, c)| {
            format!(
                "{who}: {} — {} measured, the claim needs {}",
                c.expected,
                dobc_study::num(c.value),
                c.bound
            )
        })
        .chain(checks::REFUTED_ELSEWHERE.iter().map(|s| (*s).to_string()))
        .collect();
    let all_figures_drawn = !figures.iter().any(|f| matches!(f.status, FigureStatus::Failed { .. }));
    let report = Report {
        t_end_override: options.t_end,
        scenarios,
        comparisons,
        figures,
        all_checks_pass,
        not_reproduced,
        all_figures_drawn,
    };
    write_summary(&report, out)?;
    let summary = ["summary.json", "summary.md"];
    staging.commit(&summary, &summary).map_err(io_err(target))?;
    Ok(report)
}
