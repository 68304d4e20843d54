//! A multi-input claim along an RK4 run: the exact pointwise check
//! ([`check_multi_input_state`]) at every step of the run, which RK4 on
//! [`Dual64`] advances with zero dual parts (the states stay real).

use crate::checker::multi_input::claim::MultiInputLyapunovFunction;
use crate::checker::multi_input::pointwise::{MultiInputPointReport, check_multi_input_state};
use crate::checker::pointwise::PointError;
use dobc_core::{EvalError, MultiInputOutput, OdeState, ParameterError, Rk4, System, require_positive};
use num_dual::Dual64;
use thiserror::Error;

/// What a passed multi-input trajectory check found.
#[derive(Debug, Clone, PartialEq)]
pub struct MultiInputTrajectoryReport {
    /// Steps checked (the states at t0, t0 + h, …, before the last step).
    pub steps: usize,
    /// The smallest B − V̇ over the steps where a bound is claimed, with
    /// its time: how close the run came to the bound.
    pub tightest: Option<(f64, f64)>,
    /// V at the start and at the end of the run.
    pub v_start_end: (f64, f64),
}

/// Why a multi-input trajectory check failed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MultiInputTrajectoryError<const N: usize, const M: usize, const P: usize> {
    /// The bound fails at a step of the run.
    #[error("at t = {t}: {}", report.violation().map_or_else(String::new, |v| v.to_string()))]
    Violated {
        /// The step's time.
        t: f64,
        /// The evaluation there.
        report: Box<MultiInputPointReport<N, M, P>>,
    },
    /// The loop or the claim cannot be evaluated at a step.
    #[error("at t = {t}: {error}")]
    Point {
        /// The step's time.
        t: f64,
        /// Why.
        error: PointError,
    },
    /// An RK4 stage cannot be evaluated.
    #[error(transparent)]
    Step(#[from] EvalError),
    /// A setting is out of its bounds (h ≤ 0).
    #[error(transparent)]
    Parameter(#[from] ParameterError),
}

/// Runs `lp` (on [`Dual64`]) from the real state `s0` at `t0` with `steps`
/// RK4 steps of size `h` (finite, > 0) and checks `claim` exactly at each
/// step's state; the first violation is an error naming its time.
pub fn check_multi_input_trajectory<L, S, V, const N: usize, const M: usize, const P: usize>(
    lp: &L,
    claim: &V,
    s0: &S,
    t0: f64,
    h: f64,
    steps: usize,
    rtol: f64,
) -> Result<MultiInputTrajectoryReport, MultiInputTrajectoryError<N, M, P>>
where
    L: System<Dual64, State = S, Output = MultiInputOutput<Dual64, N, M, P>>,
    S: OdeState<Dual64>,
    V: MultiInputLyapunovFunction<Dual64, S, N, M, P>,
{
    require_positive("h", h)?;
    let mut s = s0.clone();
    let mut tightest: Option<(f64, f64)> = None;
    let mut v_start = f64::NAN;
    let mut v_end = f64::NAN;
    for k in 0..steps {
        let t = t0 + h * k as f64;
        let report = check_multi_input_state(lp, claim, t, &s, rtol)
            .map_err(|error| MultiInputTrajectoryError::Point { t, error })?;
        if report.violation().is_some() {
            return Err(MultiInputTrajectoryError::Violated {
                t,
                report: Box::new(report),
            });
        }
        if let Some(m) = report.margin() {
            if tightest.is_none_or(|(w, _)| m < w) {
                tightest = Some((m, t));
            }
        }
        if k == 0 {
            v_start = report.v;
        }
        v_end = report.v;
        s = Rk4.step(lp, Dual64::new(t, 0.0), &s, Dual64::new(h, 0.0))?.0;
    }
    Ok(MultiInputTrajectoryReport {
        steps,
        tightest,
        v_start_end: (v_start, v_end),
    })
}
