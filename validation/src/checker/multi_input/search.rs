//! Searching a region of a multi-input loop for a counterexample to a claim
//! with proptest (the counterpart of [`crate::checker::search::find_counterexample`], on the
//! same search loop).

use crate::checker::multi_input::claim::MultiInputLyapunovFunction;
use crate::checker::multi_input::pointwise::{MultiInputLoopPoint, MultiInputPointReport, check_multi_input_point};
use crate::checker::pointwise::{PointError, Violation};
use crate::checker::search::{Searched, run_search};
use dobc_core::{LoopState, MultiInputController, MultiInputLoop, MultiInputObserver, MultiInputTruePlant, Reference};
use num_dual::Dual64;
use proptest::strategy::Strategy;
use proptest::test_runner::Config;

/// How a multi-input claim failed at a point.
#[derive(Debug, Clone, PartialEq)]
pub enum MultiInputFailure<const N: usize, const M: usize, const P: usize> {
    /// The bound does not hold there.
    Violation {
        /// What failed.
        violation: Violation,
        /// The evaluation.
        report: Box<MultiInputPointReport<N, M, P>>,
    },
    /// The loop cannot be evaluated there (C G1 singular, Λₛ not positive
    /// definite…): the claim's hypotheses fail inside its region.
    Unevaluable(PointError),
}

impl<const N: usize, const M: usize, const P: usize> std::fmt::Display for MultiInputFailure<N, M, P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MultiInputFailure::Violation { violation, report } => {
                let s = &report.signals;
                write!(f, "{violation}; V = {:.6e}", report.v)?;
                if let Some(sigma) = s.sigma {
                    write!(f, ", sigma = {:?}", sigma.value.as_slice())?;
                }
                write!(f, ", d~ = {:?}", s.d_tilde().value.as_slice())
            }
            MultiInputFailure::Unevaluable(e) => write!(f, "the closed loop cannot be evaluated: {e}"),
        }
    }
}

/// A (shrunk) point where a multi-input claim fails.
#[derive(Debug, Clone, PartialEq)]
pub struct MultiInputCounterexample<const N: usize, const M: usize, const P: usize> {
    /// The point, as proptest shrank it.
    pub point: MultiInputLoopPoint<N, M, P>,
    /// What fails there.
    pub failure: MultiInputFailure<N, M, P>,
}

impl<const N: usize, const M: usize, const P: usize> std::fmt::Display for MultiInputCounterexample<N, M, P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let p = &self.point;
        write!(
            f,
            "counterexample at t = {}, x = {:?}, d~ = A sigma + b with A = {:?} (column-major), b = {:?}: {}",
            p.t,
            p.x.as_slice(),
            p.d_tilde_per_sigma.as_slice(),
            p.d_tilde_offset.as_slice(),
            self.failure
        )
    }
}

/// A multi-input search that found nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct MultiInputSearchPassed<const N: usize, const M: usize, const P: usize> {
    /// Points the search evaluated (counted as they were checked).
    pub cases: u32,
    /// The smallest margin (B − V̇) / (tolerance + |B|) seen, with its point.
    pub tightest: Option<(f64, MultiInputLoopPoint<N, M, P>)>,
}

/// A multi-input search that did not pass.
#[derive(Debug, Clone, PartialEq)]
pub enum MultiInputSearchFailed<const N: usize, const M: usize, const P: usize> {
    /// A counterexample, shrunk.
    Counterexample(Box<MultiInputCounterexample<N, M, P>>),
    /// proptest gave up.
    Aborted(String),
}

impl<const N: usize, const M: usize, const P: usize> std::fmt::Display for MultiInputSearchFailed<N, M, P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MultiInputSearchFailed::Counterexample(c) => c.fmt(f),
            MultiInputSearchFailed::Aborted(r) => write!(f, "search aborted: {r}"),
        }
    }
}

/// Checks one point and classifies the outcome.
pub fn multi_input_point_failure<const N: usize, const M: usize, const P: usize, Q, O, C, R, V>(
    lp: &MultiInputLoop<N, M, P, Q, O, C, R>,
    claim: &V,
    point: &MultiInputLoopPoint<N, M, P>,
    rtol: f64,
) -> Result<MultiInputPointReport<N, M, P>, MultiInputFailure<N, M, P>>
where
    Q: MultiInputTruePlant<Dual64, N, M, P>,
    O: MultiInputObserver<Dual64, N, M, P>,
    C: MultiInputController<Dual64, N, M, P>,
    R: Reference<Dual64, N>,
    V: MultiInputLyapunovFunction<Dual64, LoopState<Dual64, N, O::State, C::State>, N, M, P>,
{
    match check_multi_input_point(lp, claim, point, rtol) {
        Ok(report) => match report.violation() {
            Some(violation) => Err(MultiInputFailure::Violation {
                violation,
                report: Box::new(report),
            }),
            None => Ok(report),
        },
        Err(e) => Err(MultiInputFailure::Unevaluable(e)),
    }
}

/// Searches the points of `strategy` for a violation of `claim` by the
/// multi-input loop `lp` (on [`Dual64`]) with proptest, shrinking the first
/// failure. A point where the loop cannot be evaluated is a failure, never
/// skipped.
pub fn find_multi_input_counterexample<const N: usize, const M: usize, const P: usize, Q, O, C, R, V, G>(
    lp: &MultiInputLoop<N, M, P, Q, O, C, R>,
    claim: &V,
    strategy: &G,
    config: Config,
    rtol: f64,
) -> Result<MultiInputSearchPassed<N, M, P>, MultiInputSearchFailed<N, M, P>>
where
    Q: MultiInputTruePlant<Dual64, N, M, P>,
    O: MultiInputObserver<Dual64, N, M, P>,
    C: MultiInputController<Dual64, N, M, P>,
    R: Reference<Dual64, N>,
    V: MultiInputLyapunovFunction<Dual64, LoopState<Dual64, N, O::State, C::State>, N, M, P>,
    G: Strategy<Value = MultiInputLoopPoint<N, M, P>>,
{
    let relative = |r: &MultiInputPointReport<N, M, P>| {
        r.margin()
            .map(|m| m / (r.tolerance + r.bound.value().map_or(0.0, f64::abs)))
    };
    let evaluate = |point: &MultiInputLoopPoint<N, M, P>| multi_input_point_failure(lp, claim, point, rtol);
    match run_search(strategy, config, evaluate, relative) {
        Ok((cases, tightest)) => Ok(MultiInputSearchPassed { cases, tightest }),
        Err(Searched::Failed(point, failure)) => Err(MultiInputSearchFailed::Counterexample(Box::new(
            MultiInputCounterexample { point, failure },
        ))),
        Err(Searched::Aborted(reason)) => Err(MultiInputSearchFailed::Aborted(reason)),
    }
}
