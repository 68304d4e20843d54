//! One sample: its run, and its row of `sweep.csv`.
//!
//! The columns are `sample`, one per varied key (named by its path), then
//! `outcome` (`completed` | `failed` | `invalid`), `error_class`, `t_last`
//! (s), `steps` (rows the run evaluated), the [`super::METRICS`] columns,
//! and `error` (the message, quoted when it holds a comma). Numbers are in
//! Rust's shortest round-trip `{:e}` form, as in the run record; an empty
//! field is a value the sample does not have.

use super::{METRICS, SweepDefinition, SweepPlan, VaryRange};
use crate::compare::ScenarioRun;
use crate::metrics::MetricsSink;
use crate::run::{LoopRun, LoopRunEnd};
use crate::tee::Tee;
use dobc_core::{EvalError, SimError};
use dobc_io::RowSink;
use serde::{Deserialize, Serialize};
use std::fmt::Write as _;

/// How a sample ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SampleOutcome {
    /// The run reached t_end.
    Completed,
    /// The run ended in an error (its class says which).
    Failed,
    /// The drawn values do not make a valid scenario (e.g. a combination of
    /// gains outside their bounds); nothing ran.
    Invalid,
}

impl SampleOutcome {
    /// The word in `sweep.csv`.
    pub fn word(self) -> &'static str {
        match self {
            SampleOutcome::Completed => "completed",
            SampleOutcome::Failed => "failed",
            SampleOutcome::Invalid => "invalid",
        }
    }

    fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "completed" => SampleOutcome::Completed,
            "failed" => SampleOutcome::Failed,
            "invalid" => SampleOutcome::Invalid,
            _ => return None,
        })
    }
}

/// The class of a run's error, as written in `sweep.csv`'s `error_class`:
/// `lost-control-authority`, `observer-gain-not-positive`,
/// `singular-input-gain`, `observer-gain-not-positive-definite` (the
/// multi-input loop's, method §4.1),
/// `non-finite-model`, `component`, `non-finite-state`,
/// `step-size-too-small`, `parameter`, `step-limit` (the sample's share of
/// `--max-steps`), `record`.
pub fn error_class(e: &SimError) -> &'static str {
    match e {
        SimError::Eval(EvalError::LostControlAuthority { .. }) => "lost-control-authority",
        SimError::Eval(EvalError::ObserverGainNotPositive { .. }) => "observer-gain-not-positive",
        SimError::Eval(EvalError::SingularInputGain { .. }) => "singular-input-gain",
        SimError::Eval(EvalError::ObserverGainNotPositiveDefinite { .. }) => "observer-gain-not-positive-definite",
        SimError::Eval(EvalError::NonFiniteModel { .. }) => "non-finite-model",
        SimError::Eval(EvalError::Component { .. }) => "component",
        SimError::NonFiniteState { .. } => "non-finite-state",
        SimError::StepSizeTooSmall { .. } => "step-size-too-small",
        SimError::Parameter(_) => "parameter",
        SimError::Record(io) if io.get_ref().is_some_and(|e| e.is::<StepLimit>()) => "step-limit",
        SimError::Record(_) => "record",
    }
}

/// The error a sample's run stops with past its step cap.
#[derive(Debug)]
struct StepLimit(u64);

impl std::fmt::Display for StepLimit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "more than {} integration steps (the sample's share of --max-steps)",
            self.0
        )
    }
}

impl std::error::Error for StepLimit {}

/// Counts rows and stops the run past `cap` steps (cap + 1 rows: the
/// initial one and one per step).
struct StepCap {
    cap: u64,
    rows: u64,
}

impl RowSink for StepCap {
    fn columns(&mut self, _names: &[String]) -> std::io::Result<()> {
        Ok(())
    }

    fn row(&mut self, _values: &[Option<f64>]) -> std::io::Result<()> {
        self.rows += 1;
        if self.rows > self.cap.saturating_add(1) {
            return Err(std::io::Error::other(StepLimit(self.cap)));
        }
        Ok(())
    }
}

/// One row of `sweep.csv`.
#[derive(Debug, Clone, PartialEq)]
pub struct SampleRow {
    /// The sample index.
    pub index: u64,
    /// The drawn values, one per varied key.
    pub values: Vec<f64>,
    /// How it ended.
    pub outcome: SampleOutcome,
    /// The error's class ([`error_class`]; `invalid-value` for an invalid
    /// sample).
    pub error_class: Option<String>,
    /// Time of the last evaluated state (s).
    pub t_last: Option<f64>,
    /// Rows the run evaluated (the initial state and one per step).
    pub steps: Option<u64>,
    /// The [`METRICS`] values, in order (up to the failure, for a failed
    /// run; its settling time is left out).
    pub metrics: Vec<Option<f64>>,
    /// The error message.
    pub error: Option<String>,
}

impl SampleRow {
    /// Runs sample `index` of `plan` and scores it.
    pub fn run(plan: &SweepPlan, index: u64) -> Self {
        let values = plan.values(index);
        let cap = plan.definition().sample_step_cap;
        match plan.spec_with(&values) {
            Ok(spec) => Self::score(index, values, Ok(&ScenarioRun(&spec)), cap),
            Err(e) => Self::score(index, values, Err(e.to_string()), cap),
        }
    }

    /// Runs the loop of sample `index` (drawn `values`; `Err`: the values
    /// make no valid loop, in words) and scores it, stopping it past
    /// `step_cap` steps.
    pub fn score(index: u64, values: Vec<f64>, run: Result<&dyn LoopRun, String>, step_cap: u64) -> Self {
        let invalid = |values: Vec<f64>, e: String| SampleRow {
            index,
            values,
            outcome: SampleOutcome::Invalid,
            error_class: Some("invalid-value".into()),
            t_last: None,
            steps: None,
            metrics: vec![None; METRICS.len()],
            error: Some(e),
        };
        let run = match run {
            Ok(r) => r,
            Err(e) => return invalid(values, e),
        };
        let mut sink = Tee {
            a: MetricsSink::new(),
            b: StepCap { cap: step_cap, rows: 0 },
        };
        let result = run.run(&mut sink);
        let m = sink.a.metrics();
        let metrics = |settled: bool| {
            METRICS
                .iter()
                .map(|c| {
                    if !settled && c.name == "settling_time" {
                        None
                    } else {
                        (c.get)(&m)
                    }
                })
                .collect()
        };
        match result {
            Ok(LoopRunEnd {
                steps,
                t_final,
                error: None,
            }) => SampleRow {
                index,
                values,
                outcome: SampleOutcome::Completed,
                error_class: None,
                t_last: Some(t_final),
                steps: Some(steps as u64),
                metrics: metrics(true),
                error: None,
            },
            Ok(LoopRunEnd {
                steps,
                t_final,
                error: Some(error),
            }) => SampleRow {
                index,
                values,
                outcome: SampleOutcome::Failed,
                error_class: Some(error_class(&error).into()),
                t_last: Some(t_final),
                steps: Some(steps as u64),
                metrics: metrics(false),
                error: Some(error.to_string()),
            },
            Err(e) => invalid(values, e),
        }
    }

    /// The header line of `sweep.csv` (without the newline).
    pub fn header(definition: &SweepDefinition) -> String {
        Self::header_for(&definition.vary)
    }

    /// The header line of a `sweep.csv` varying `vary` (without the
    /// newline).
    pub fn header_for(vary: &[VaryRange]) -> String {
        let mut cols = vec!["sample".to_string()];
        cols.extend(vary.iter().map(|r| quote(&r.key)));
        cols.extend(["outcome", "error_class", "t_last", "steps"].map(String::from));
        cols.extend(METRICS.iter().map(|m| m.name.to_string()));
        cols.push("error".into());
        cols.join(",")
    }

    /// The row as a line of `sweep.csv`, newline included.
    pub fn to_line(&self) -> String {
        let mut s = String::with_capacity(256);
        let num = |s: &mut String, v: Option<f64>| {
            s.push(',');
            if let Some(v) = v {
                let _ = write!(s, "{v:e}");
            }
        };
        let _ = write!(s, "{}", self.index);
        for v in &self.values {
            num(&mut s, Some(*v));
        }
        s.push(',');
        s.push_str(self.outcome.word());
        s.push(',');
        s.push_str(&quote(self.error_class.as_deref().unwrap_or("")));
        num(&mut s, self.t_last);
        s.push(',');
        if let Some(n) = self.steps {
            let _ = write!(s, "{n}");
        }
        for v in &self.metrics {
            num(&mut s, *v);
        }
        s.push(',');
        s.push_str(&quote(self.error.as_deref().unwrap_or("")));
        s.push('\n');
        s
    }

    /// Reads a row of a `sweep.csv` with `keys` varied keys.
    pub fn from_record(record: &csv::StringRecord, keys: usize) -> Result<Self, String> {
        let want = 1 + keys + 4 + METRICS.len() + 1;
        if record.len() != want {
            return Err(format!("{} fields, expected {want}", record.len()));
        }
        let field = |i: usize| record.get(i).unwrap_or("");
        let opt = |i: usize| -> Result<Option<f64>, String> {
            let f = field(i);
            if f.is_empty() {
                Ok(None)
            } else {
                f.parse::<f64>()
                    .map(Some)
                    .map_err(|_| format!("field {} `{f}` is not a number", i + 1))
            }
        };
        let index = field(0)
            .parse::<u64>()
            .map_err(|_| format!("sample `{}` is not a whole number", field(0)))?;
        let mut values = Vec::with_capacity(keys);
        for i in 1..=keys {
            values.push(opt(i)?.ok_or_else(|| format!("field {} (a drawn value) is empty", i + 1))?);
        }
        let at = 1 + keys;
        let outcome = SampleOutcome::parse(field(at))
            .ok_or_else(|| format!("outcome `{}` is not one of completed, failed, invalid", field(at)))?;
        let text = |i: usize| (!field(i).is_empty()).then(|| field(i).to_string());
        let steps = match field(at + 3) {
            "" => None,
            s => Some(
                s.parse::<u64>()
                    .map_err(|_| format!("steps `{s}` is not a whole number"))?,
            ),
        };
        let metrics = (0..METRICS.len()).map(|j| opt(at + 4 + j)).collect::<Result<_, _>>()?;
        Ok(SampleRow {
            index,
            values,
            outcome,
            error_class: text(at + 1),
            t_last: opt(at + 2)?,
            steps,
            metrics,
            error: text(want - 1),
        })
    }
}

/// A CSV field: as it is, or in double quotes (inner quotes doubled) when it
/// holds a comma, a quote or a line break.
fn quote(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_row_reads_back_to_itself() -> Result<(), String> {
        let row = SampleRow {
            index: 12,
            values: vec![-0.3, 1e-7],
            outcome: SampleOutcome::Failed,
            error_class: Some("lost-control-authority".into()),
            t_last: Some(2.089),
            steps: Some(2090),
            metrics: (0..METRICS.len())
                .map(|i| (i % 3 != 0).then_some(i as f64 * 0.1))
                .collect(),
            error: Some("lost control authority at t = 2.09: x = [1.5, \"2\"]".into()),
        };
        let line = row.to_line();
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .from_reader(line.as_bytes());
        let rec = reader.records().next().ok_or("no record")?.map_err(|e| e.to_string())?;
        assert_eq!(SampleRow::from_record(&rec, 2)?, row);
        Ok(())
    }
}
