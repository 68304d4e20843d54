//! Searching a region for a counterexample to a claim with proptest, and
//! the proptest configuration used by the tests.

use crate::checker::claim::LyapunovFunction;
use crate::checker::pointwise::{LoopPoint, PointError, PointReport, Violation, check_point};
use dobc_core::{ClosedLoop, Controller, DisturbanceObserver, LoopState, Reference, TruePlant};
use num_dual::Dual64;
use proptest::strategy::Strategy;
use proptest::test_runner::{Config, RngSeed, TestCaseError, TestError, TestRunner};
use std::cell::{Cell, RefCell};

/// A proptest configuration for CI: `default_cases` cases unless the
/// `PROPTEST_CASES` environment variable says otherwise (proptest's own
/// `Config::with_cases` would ignore it). Nothing is persisted
/// (`failure_persistence: None`): proptest's default looks for a
/// `lib.rs`/`main.rs` above the test's source and, from a `tests/` file of
/// a downstream crate, finds none and warns on every run. A failure still
/// prints its shrunk input; pin it as a plain `#[test]`.
pub fn ci_config(default_cases: u32) -> Config {
    let cases = std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.trim().parse::<u32>().ok())
        .unwrap_or(default_cases);
    Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    }
}

/// A reproducible configuration (fixed seed, nothing persisted), for
/// command-line reports that must print the same counterexample every time.
pub fn deterministic_config(cases: u32, seed: u64) -> Config {
    Config {
        cases,
        rng_seed: RngSeed::Fixed(seed),
        failure_persistence: None,
        ..Config::default()
    }
}

/// How a claim failed at a point.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure<const N: usize> {
    /// The bound does not hold there.
    Violation {
        /// What failed.
        violation: Violation,
        /// The evaluation.
        report: Box<PointReport<N>>,
    },
    /// The loop cannot be evaluated there (λ ≤ 0, lost control authority…):
    /// the claim's hypotheses fail inside the region it was stated for.
    Unevaluable(PointError),
}

impl<const N: usize> std::fmt::Display for Failure<N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Failure::Violation { violation, report } => {
                let s = &report.signals;
                write!(f, "{violation}; V = {:.6e}", report.v)?;
                if let Some(sigma) = s.sigma {
                    write!(f, ", sigma = {:.6e}", sigma.value)?;
                }
                write!(f, ", d~ = {:.6e}", s.d_tilde().value)?;
                if let Some(l) = s.error_gain {
                    write!(f, ", lambda = {l:.6e}")?;
                }
                Ok(())
            }
            Failure::Unevaluable(e) => write!(f, "the closed loop cannot be evaluated: {e}"),
        }
    }
}

/// A (shrunk) point where a claim fails.
#[derive(Debug, Clone, PartialEq)]
pub struct Counterexample<const N: usize> {
    /// The point, as proptest shrank it.
    pub point: LoopPoint<N>,
    /// What fails there.
    pub failure: Failure<N>,
}

impl<const N: usize> std::fmt::Display for Counterexample<N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let p = &self.point;
        write!(
            f,
            "counterexample at t = {}, x = {:?}, d~ = {:e} * sigma + {:e}: {}",
            p.t,
            p.x.as_slice(),
            p.d_tilde_per_sigma,
            p.d_tilde_offset,
            self.failure
        )
    }
}

/// A search that found nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchPassed<const N: usize> {
    /// Points the search evaluated (counted as they were checked, not
    /// copied from the configuration: a strategy that rejected its inputs
    /// or a runner that stopped early shows here).
    pub cases: u32,
    /// The smallest margin (B − V̇) / (tolerance + |B|) seen, with its point:
    /// how close the search came to a violation, relative to the bound.
    pub tightest: Option<(f64, LoopPoint<N>)>,
}

/// A search that did not pass.
#[derive(Debug, Clone, PartialEq)]
pub enum SearchFailed<const N: usize> {
    /// A counterexample, shrunk.
    Counterexample(Box<Counterexample<N>>),
    /// proptest gave up (for example, too many rejected inputs).
    Aborted(String),
}

impl<const N: usize> std::fmt::Display for SearchFailed<N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SearchFailed::Counterexample(c) => c.fmt(f),
            SearchFailed::Aborted(r) => write!(f, "search aborted: {r}"),
        }
    }
}

/// Checks one point and classifies the outcome.
pub fn point_failure<const N: usize, P, O, C, R, V>(
    lp: &ClosedLoop<N, P, O, C, R>,
    claim: &V,
    point: &LoopPoint<N>,
    rtol: f64,
) -> Result<PointReport<N>, Failure<N>>
where
    P: TruePlant<Dual64, N>,
    O: DisturbanceObserver<Dual64, N>,
    C: Controller<Dual64, N>,
    R: Reference<Dual64, N>,
    V: LyapunovFunction<Dual64, LoopState<Dual64, N, O::State, C::State>, N>,
{
    match check_point(lp, claim, point, rtol) {
        Ok(report) => match report.violation() {
            Some(violation) => Err(Failure::Violation {
                violation,
                report: Box::new(report),
            }),
            None => Ok(report),
        },
        Err(e) => Err(Failure::Unevaluable(e)),
    }
}

/// Searches the points of `strategy` for a violation of `claim` by `lp`
/// (instantiated on [`Dual64`]), with proptest: random points, then
/// shrinking of the first failure to a small counterexample.
///
/// A point where the loop cannot be evaluated counts as a failure, never as
/// a point to skip: a checker that discarded them would pass vacuously on a
/// design whose observer gain λ(x) is negative.
pub fn find_counterexample<const N: usize, P, O, C, R, V, G>(
    lp: &ClosedLoop<N, P, O, C, R>,
    claim: &V,
    strategy: &G,
    config: Config,
    rtol: f64,
) -> Result<SearchPassed<N>, SearchFailed<N>>
where
    P: TruePlant<Dual64, N>,
    O: DisturbanceObserver<Dual64, N>,
    C: Controller<Dual64, N>,
    R: Reference<Dual64, N>,
    V: LyapunovFunction<Dual64, LoopState<Dual64, N, O::State, C::State>, N>,
    G: Strategy<Value = LoopPoint<N>>,
{
    let relative = |r: &PointReport<N>| {
        r.margin()
            .map(|m| m / (r.tolerance + r.bound.value().map_or(0.0, f64::abs)))
    };
    match run_search(
        strategy,
        config,
        |point| point_failure(lp, claim, point, rtol),
        relative,
    ) {
        Ok((cases, tightest)) => Ok(SearchPassed { cases, tightest }),
        Err(Searched::Failed(point, failure)) => Err(SearchFailed::Counterexample(Box::new(Counterexample {
            point,
            failure,
        }))),
        Err(Searched::Aborted(reason)) => Err(SearchFailed::Aborted(reason)),
    }
}

/// What [`run_search`] found when it passed: the cases evaluated and the
/// smallest relative margin with its point.
pub(crate) type Passed<Pt> = (u32, Option<(f64, Pt)>);

/// How [`run_search`] ended when it did not pass.
pub(crate) enum Searched<Pt, F> {
    /// The shrunk point and its failure, re-evaluated.
    Failed(Pt, F),
    /// proptest gave up, or the shrunk point did not fail again.
    Aborted(String),
}

/// The search of any closed loop's points (single- or multi-input): random
/// points of `strategy`, each evaluated by `evaluate` (a report, or a
/// failure); the first failure shrunk by proptest and re-evaluated. Returns
/// the cases evaluated and the smallest `relative(report)` with its point.
pub(crate) fn run_search<Pt, Rep, F, G>(
    strategy: &G,
    config: Config,
    evaluate: impl Fn(&Pt) -> Result<Rep, F>,
    relative: impl Fn(&Rep) -> Option<f64>,
) -> Result<Passed<Pt>, Searched<Pt, F>>
where
    Pt: Clone + std::fmt::Debug,
    F: std::fmt::Display,
    G: Strategy<Value = Pt>,
{
    let mut runner = TestRunner::new(config);
    let tightest: RefCell<Option<(f64, Pt)>> = RefCell::new(None);
    let evaluated = Cell::new(0u32);
    let result = runner.run(strategy, |point| match evaluate(&point) {
        Ok(report) => {
            evaluated.set(evaluated.get().saturating_add(1));
            if let Some(rel) = relative(&report) {
                let mut t = tightest.borrow_mut();
                if t.as_ref().is_none_or(|(best, _)| rel < *best) {
                    *t = Some((rel, point));
                }
            }
            Ok(())
        }
        Err(failure) => Err(TestCaseError::fail(failure.to_string())),
    });
    match result {
        Ok(()) => Ok((evaluated.get(), tightest.into_inner())),
        Err(TestError::Fail(_, point)) => match evaluate(&point) {
            Err(f) => Err(Searched::Failed(point, f)),
            // The shrunk point failed inside the runner; evaluation is
            // deterministic, so it fails again. Should it not, say so.
            Ok(_) => Err(Searched::Aborted(format!(
                "the shrunk point {point:?} failed in the search but not when re-evaluated"
            ))),
        },
        Err(TestError::Abort(reason)) => Err(Searched::Aborted(reason.to_string())),
    }
}
