//! Bounds on work and record size, checked before anything runs.
//!
//! A horizon or step typed wrong (`--t-end 1e12`, `--dt 1e-300`) would run
//! for days and fill the disk. Every command estimates its work first and
//! refuses, naming the estimate and the flag that raises the limit, when it
//! is above:
//!
//! * `--max-steps` integration steps (default [`DEFAULT_MAX_STEPS_RUN`] for
//!   `run`, [`DEFAULT_MAX_STEPS_VERIFY`] for `verify` whose steps cost about
//!   five times more, [`DEFAULT_MAX_STEPS_REPRODUCE`] per scenario for
//!   `reproduce`, which keeps each run's rows in memory for the figures);
//! * `--max-record-gb` for the record `run` writes (default
//!   [`DEFAULT_MAX_RECORD_GB`]); above [`WARN_RECORD_BYTES`] (1 GB) a warning
//!   with the `--record-every` that would bring it under 1 GB is printed
//!   before the run starts.
//!
//! The adaptive integrator's step count is known only while it runs: its
//! estimate is the fewest steps it can take (`t_end / h_max`), and `run`
//! stops it with an error once it exceeds `--max-steps`.

use crate::exit::Failure;
use dobc_scenarios::{ControllerSpec, IntegratorSpec, ScenarioSpec};

/// Default `--max-steps` of `dobc run`: 10⁸ steps, about three minutes of a
/// pendulum run in a release build (1.7 µs a step with its record, measured
/// on the 2-core development machine), 10⁵ s at the paper's h = 1e-3.
pub const DEFAULT_MAX_STEPS_RUN: u64 = 100_000_000;
/// Default `--max-steps` of `dobc verify`: 10⁷ steps (a step of the dual-
/// number run with its Richardson check costs about 10 µs in release).
#[cfg_attr(not(feature = "verify"), allow(dead_code))] // used by `dobc verify` only
pub const DEFAULT_MAX_STEPS_VERIFY: u64 = 10_000_000;
/// Default `--max-steps` of `dobc reproduce`, per scenario: 10⁶ steps
/// (1000 s at h = 1e-3); `reproduce` keeps the rows of every run for the
/// figures.
pub const DEFAULT_MAX_STEPS_REPRODUCE: u64 = 1_000_000;
/// Default `--max-record-gb` of `dobc run`.
pub const DEFAULT_MAX_RECORD_GB: f64 = 20.0;
/// Records above this size are announced with a warning before the run.
pub const WARN_RECORD_BYTES: f64 = 1e9;
/// Bytes per CSV field, comma included, as measured on the canonical
/// records (192 bytes per 14-column row of pendulum-sat, 315 per 18-column
/// row of pendulum-adaptive).
const BYTES_PER_FIELD: f64 = 16.0;

/// The integration steps a spec needs: exact for RK4, the fewest possible
/// for the adaptive integrator. Bad values give 0 (they are refused by the
/// validation that follows, with their own message).
pub fn estimated_steps(spec: &ScenarioSpec) -> f64 {
    let h = match spec.integrator {
        IntegratorSpec::Rk4 { dt } => dt,
        IntegratorSpec::DormandPrince45 { h_max, .. } | IntegratorSpec::Dop853 { h_max, .. } => h_max,
    };
    let steps = (spec.t_end / h).ceil();
    if steps.is_finite() && steps > 0.0 { steps } else { 0.0 }
}

/// The columns of the spec's record: those of
/// [`dobc_scenarios::column_names`] (method §8's contract columns and the
/// truth's parts), then the adaptive estimates.
pub fn estimated_columns(spec: &ScenarioSpec) -> usize {
    let n = spec.x0.len().max(1);
    let base = dobc_scenarios::column_names(n, &[]).len();
    match &spec.controller {
        ControllerSpec::Adaptive { bound_estimator, .. } => base + 2 + if bound_estimator.is_some() { n } else { 0 },
        _ => base,
    }
}

/// Refuses more than `max_steps` steps, naming the estimate and `flag`.
pub fn check_steps(spec: &ScenarioSpec, max_steps: u64, flag: &str) -> Result<f64, Failure> {
    let steps = estimated_steps(spec);
    if steps > max_steps as f64 {
        return Err(Failure::Usage(format!(
            "`{}`: t_end = {} s needs {} integration steps{}, above the limit of {max_steps}; \
             shorten the horizon or raise the limit with {flag} N",
            spec.name,
            spec.t_end,
            format_count(steps),
            match spec.integrator {
                IntegratorSpec::Rk4 { dt } => format!(" at dt = {dt:e} s"),
                IntegratorSpec::DormandPrince45 { h_max, .. } | IntegratorSpec::Dop853 { h_max, .. } => {
                    format!(" at least (h_max = {h_max:e} s)")
                }
            },
        )));
    }
    Ok(steps)
}

/// The record's estimated size in bytes, recording every `record_every`-th
/// of `steps` steps (and the last).
pub fn estimated_record_bytes(spec: &ScenarioSpec, steps: f64, record_every: usize) -> f64 {
    let rows = (steps / record_every as f64).floor() + 2.0;
    rows * estimated_columns(spec) as f64 * BYTES_PER_FIELD
}

/// The smallest `--record-every` that keeps the record under `bytes`.
pub fn record_every_for(spec: &ScenarioSpec, steps: f64, bytes: f64) -> u64 {
    let per_row = estimated_columns(spec) as f64 * BYTES_PER_FIELD;
    let rows = (bytes / per_row).max(1.0);
    (steps / rows).ceil().max(1.0) as u64
}

/// Refuses a record above `max_gb`, and returns a warning for one above 1 GB.
pub fn check_record(
    spec: &ScenarioSpec,
    steps: f64,
    record_every: usize,
    max_gb: f64,
) -> Result<Option<String>, Failure> {
    if !(max_gb.is_finite() && max_gb > 0.0) {
        return Err(Failure::Usage(format!(
            "--max-record-gb {max_gb}: must be finite and > 0"
        )));
    }
    let bytes = estimated_record_bytes(spec, steps, record_every);
    let hint = format!(
        "--record-every {} keeps it under 1 GB",
        record_every_for(spec, steps, WARN_RECORD_BYTES)
    );
    if bytes > max_gb * 1e9 {
        return Err(Failure::Usage(format!(
            "`{}`: the record would be about {:.1} GB ({} rows of {} columns), above the limit of {max_gb} GB; \
             {hint}, or raise the limit with --max-record-gb GB",
            spec.name,
            bytes / 1e9,
            format_count((steps / record_every as f64).floor() + 2.0),
            estimated_columns(spec)
        )));
    }
    Ok((bytes > WARN_RECORD_BYTES).then(|| {
        format!(
            "warning: `{}`: the record will be about {:.1} GB ({} rows); {hint}",
            spec.name,
            bytes / 1e9,
            format_count((steps / record_every as f64).floor() + 2.0)
        )
    }))
}

/// `1.2e9` as `1200000000`, large ones in scientific form.
fn format_count(x: f64) -> String {
    if x < 1e15 {
        format!("{x:.0}")
    } else {
        format!("{x:.3e}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn estimates_match_the_canonical_records() {
        let Some(spec) = dobc_scenarios::canonical("pendulum-sat") else {
            panic!("pendulum-sat is canonical")
        };
        assert_eq!(estimated_steps(&spec), 30000.0);
        assert_eq!(estimated_columns(&spec), 14);
        // The record is 5.75 MB; the estimate is within 20 %.
        let bytes = estimated_record_bytes(&spec, 30000.0, 1);
        assert!((bytes / 5.75e6 - 1.0).abs() < 0.2, "{bytes}");
        let Some(adaptive) = dobc_scenarios::canonical("pendulum-adaptive") else {
            panic!("pendulum-adaptive is canonical")
        };
        assert_eq!(estimated_columns(&adaptive), 18);
        // The record is 9.46 MB.
        let bytes = estimated_record_bytes(&adaptive, 30000.0, 1);
        assert!((bytes / 9.46e6 - 1.0).abs() < 0.2, "{bytes}");
    }

    #[test]
    fn limits_name_the_estimate_and_the_flag() {
        let Some(mut spec) = dobc_scenarios::canonical("pendulum-sat") else {
            panic!("pendulum-sat is canonical")
        };
        spec.t_end = 1e12;
        let e = check_steps(&spec, DEFAULT_MAX_STEPS_RUN, "--max-steps")
            .err()
            .map(|e| e.message().to_string());
        let e = e.unwrap_or_default();
        assert!(e.contains("1.000e15") && e.contains("--max-steps"), "{e}");
        spec.t_end = 3e4; // 3e7 steps: ~6.7 GB
        let w = check_record(&spec, 3e7, 1, DEFAULT_MAX_RECORD_GB);
        assert!(matches!(&w, Ok(Some(m)) if m.contains("--record-every")), "{w:?}");
        let e = check_record(&spec, 3e7, 1, 1.0).err().map(|e| e.message().to_string());
        assert!(e.unwrap_or_default().contains("--max-record-gb"));
        assert!(matches!(check_record(&spec, 3e7, 100, DEFAULT_MAX_RECORD_GB), Ok(None)));
    }
}
