//! The pointwise check: V̇ = ∇V · F at one closed-loop state, exact to
//! rounding, against the claimed bound ([method §9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)).
//!
//! The closed loop is instantiated on [`Dual64`]. At a real state s (all dual
//! parts zero) the loop is evaluated once for F(t, s), then once more at
//! (t + ε, s + ε F(s)): every signal's dual part is then its total time
//! derivative along the flow, and V̇ = d/dε V(t + ε, s + ε F(s)) with no
//! hand-written gradient and no integration error.
//!
//! The tolerance is relative to Σₖ |V̇ₖ| + |B|, the size of the terms. It
//! presumes the rounding of the state itself is negligible at that scale,
//! which fails only within about 1e7 ulps of an equilibrium offset by an
//! O(1) constant (d̃ = d − d̂ with d = 1.5 cannot be resolved below
//! ε·1.5): sample regions away from such points, or use the trajectory
//! check, whose tolerance includes the state's rounding.

use crate::checker::claim::{Bound, ClaimError, Jet, LyapunovFunction, PointSignals};
use dobc_core::nalgebra::SVector;
use dobc_core::{
    ClosedLoop, Controller, DisturbanceObserver, EvalError, LoopOutput, LoopState, OdeState, Rate, Reference, System,
    TruePlant,
};
use num_dual::Dual64;
use thiserror::Error;

/// The default relative tolerance of the pointwise comparison: V̇ and B are
/// computed exactly up to rounding (≈ 1e-16 of the terms), so 1e-9 of the
/// size of the terms leaves seven digits of room and still refutes any real
/// violation of that relative size.
pub const DEFAULT_RTOL: f64 = 1e-9;

/// Why a point could not be checked.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum PointError {
    /// The closed loop cannot be evaluated there (λ(x) ≤ 0, lost control
    /// authority, a non-finite term). For a claim made over a region this is
    /// a counterexample to the claim's hypotheses, not a point to skip.
    #[error(transparent)]
    Eval(#[from] EvalError),
    /// The claim does not apply to this loop.
    #[error(transparent)]
    Claim(#[from] ClaimError),
    /// The state handed to the checker carries dual parts (it must be real).
    #[error("state component {index} has a non-zero dual part {eps:e}; the checker needs a real state")]
    NotReal {
        /// Component index (plant state first).
        index: usize,
        /// Its dual part.
        eps: f64,
    },
}

/// How a claim failed at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Violation {
    /// V̇ > B + tolerance.
    BoundExceeded {
        /// V̇.
        v_dot: f64,
        /// B.
        bound: f64,
        /// V̇ − B.
        excess: f64,
        /// The tolerance it exceeded.
        tolerance: f64,
    },
    /// The claim promises a decrease ([`Bound::Decrease`]) but V̇ > 0 (for
    /// example, η ≤ 0 makes B = −η σ s(σ) positive).
    NotDecreasing {
        /// V̇.
        v_dot: f64,
        /// B.
        bound: f64,
        /// The tolerance it exceeded.
        tolerance: f64,
    },
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Violation::BoundExceeded {
                v_dot,
                bound,
                excess,
                tolerance,
            } => write!(
                f,
                "dV/dt = {v_dot:.6e} exceeds the bound B = {bound:.6e} by {excess:.3e} (tolerance {tolerance:.1e})"
            ),
            Violation::NotDecreasing {
                v_dot,
                bound,
                tolerance,
            } => write!(
                f,
                "dV/dt = {v_dot:.6e} > 0 where the claim promises a decrease (B = {bound:.6e}, tolerance {tolerance:.1e})"
            ),
        }
    }
}

/// The pointwise evaluation of a claim at one state.
#[derive(Debug, Clone, PartialEq)]
pub struct PointReport<const N: usize> {
    /// The loop's signals there, with their rates.
    pub signals: PointSignals<N>,
    /// V.
    pub v: f64,
    /// V̇ = ∇V · F (exact to rounding).
    pub v_dot: f64,
    /// Σₖ |V̇ₖ| over the terms of V: the size against which rounding is judged.
    pub scale: f64,
    /// The claimed bound.
    pub bound: Bound,
    /// The tolerance of the comparison: rtol · (scale + |B|).
    pub tolerance: f64,
}

impl<const N: usize> PointReport<N> {
    /// B − V̇ (≥ 0 where the bound holds), if a bound is claimed here.
    pub fn margin(&self) -> Option<f64> {
        self.bound.value().map(|b| b - self.v_dot)
    }

    /// The violation at this point, if any.
    pub fn violation(&self) -> Option<Violation> {
        violation_of(&self.bound, self.v_dot, self.tolerance)
    }
}

/// The violation of `bound` by V̇ = `v_dot` at `tolerance`, if any: V̇ > B +
/// tolerance, or V̇ > tolerance where a decrease is claimed. The one
/// comparison of the single-input and the multi-input checks.
pub(crate) fn violation_of(bound: &Bound, v_dot: f64, tolerance: f64) -> Option<Violation> {
    let b = bound.value()?;
    if v_dot > b + tolerance {
        return Some(Violation::BoundExceeded {
            v_dot,
            bound: b,
            excess: v_dot - b,
            tolerance,
        });
    }
    if matches!(bound, Bound::Decrease(_)) && v_dot > tolerance {
        return Some(Violation::NotDecreasing {
            v_dot,
            bound: b,
            tolerance,
        });
    }
    None
}

fn real(v: f64) -> Dual64 {
    Dual64::new(v, 0.0)
}

fn jet(v: Dual64) -> Jet {
    Jet {
        value: v.re,
        rate: v.eps,
    }
}

fn vec_re<const N: usize>(v: &SVector<Dual64, N>) -> SVector<f64, N> {
    v.map(|x| x.re)
}

/// Checks that every component of `state` is real (zero dual part).
pub fn require_real<S: OdeState<Dual64>>(state: &S) -> Result<(), PointError> {
    let mut bad = None;
    let mut index = 0;
    state.for_each_component(&mut |v| {
        if bad.is_none() && v.eps != 0.0 {
            bad = Some(PointError::NotReal { index, eps: v.eps });
        }
        index += 1;
    });
    bad.map_or(Ok(()), Err)
}

/// Evaluates `claim` at `(t, state)` when the loop's rate there is already
/// known (the trajectory checker reuses its first RK4 stage).
pub fn evaluate_with_rate<L, S, V, const N: usize>(
    lp: &L,
    claim: &V,
    t: f64,
    state: &S,
    rate: &Rate<S, LoopOutput<Dual64, N>>,
    rtol: f64,
) -> Result<PointReport<N>, PointError>
where
    L: System<Dual64, State = S, Output = LoopOutput<Dual64, N>>,
    S: OdeState<Dual64>,
    V: LyapunovFunction<Dual64, S, N>,
{
    let (t_moved, moved, along) = along_flow(lp, t, state, &rate.derivative)?;
    let mut sums = TermSums::default();
    claim.terms(t_moved, &moved, &along.output, &mut |term| sums.add(term))?;
    let TermSums { v, v_dot, scale } = sums;
    let o = &along.output;
    let signals = PointSignals {
        t,
        x: head(state),
        x_dot: head(&rate.derivative),
        x_ref: vec_re(&o.x_ref),
        u: o.u.re,
        d: jet(o.d),
        d_lumped: jet(o.d_lumped),
        d_hat: o.d_hat.map(jet),
        error_gain: o.error_gain.map(|l| l.re),
        sigma: o.sigma.map(jet),
        state: flat(state),
    };
    let bound = claim.bound(&signals);
    let tolerance = tolerance_of(rtol, scale, &bound);
    Ok(PointReport {
        signals,
        v,
        v_dot,
        scale,
        bound,
        tolerance,
    })
}

/// The loop evaluated at (t + ε, s + ε F(s)), F = `derivative`: the dual
/// part of every signal is then its total time derivative along the flow.
/// Returns t + ε, the moved state and the loop's rate there (any loop
/// output: single- or multi-input).
#[allow(clippy::type_complexity)]
pub(crate) fn along_flow<L, S, O>(
    lp: &L,
    t: f64,
    state: &S,
    derivative: &S,
) -> Result<(Dual64, S, Rate<S, O>), EvalError>
where
    L: System<Dual64, State = S, Output = O>,
    S: OdeState<Dual64>,
{
    let mut moved = state.clone();
    moved.add_scaled(Dual64::new(0.0, 1.0), derivative);
    let t_moved = Dual64::new(t, 1.0);
    let along = lp.rate(t_moved, &moved)?;
    Ok((t_moved, moved, along))
}

/// V = Σ Vₖ, V̇ = Σ V̇ₖ and the scale Σ |V̇ₖ| of the terms of a claim
/// evaluated along the flow.
#[derive(Default)]
pub(crate) struct TermSums {
    /// V.
    pub(crate) v: f64,
    /// V̇.
    pub(crate) v_dot: f64,
    /// Σ |V̇ₖ|.
    pub(crate) scale: f64,
}

impl TermSums {
    /// Adds one term Vₖ (value and rate in its dual parts).
    pub(crate) fn add(&mut self, term: Dual64) {
        self.v += term.re;
        self.v_dot += term.eps;
        self.scale += term.eps.abs();
    }
}

/// The comparison's tolerance rtol · (scale + |B|) (plus the smallest
/// positive f64, so that 0 ≤ 0 passes).
pub(crate) fn tolerance_of(rtol: f64, scale: f64, bound: &Bound) -> f64 {
    rtol * (scale + bound.value().map_or(0.0, f64::abs)) + f64::MIN_POSITIVE
}

/// Every component's value, in order.
pub(crate) fn flat<S: OdeState<Dual64>>(s: &S) -> Vec<f64> {
    let mut out = Vec::with_capacity(s.dim());
    s.for_each_component(&mut |v| out.push(v.re));
    out
}

/// The first N components of a state: the plant state, which
/// [`OdeState::for_each_component`] visits first in a [`LoopState`].
pub(crate) fn head<S: OdeState<Dual64>, const N: usize>(s: &S) -> SVector<f64, N> {
    let mut out = SVector::<f64, N>::from_element(f64::NAN);
    let mut k = 0;
    s.for_each_component(&mut |v| {
        if k < N {
            out[k] = v.re;
        }
        k += 1;
    });
    out
}

/// Evaluates `claim` at the real state `(t, state)` of a loop instantiated on
/// [`Dual64`]: V, V̇ = ∇V·F (exact), B, and the tolerance.
///
/// Any closed-loop state type works, including one with adaptive estimates
/// (Theorem 2): sample it with your own strategy and pass it here.
pub fn check_state<L, S, V, const N: usize>(
    lp: &L,
    claim: &V,
    t: f64,
    state: &S,
    rtol: f64,
) -> Result<PointReport<N>, PointError>
where
    L: System<Dual64, State = S, Output = LoopOutput<Dual64, N>>,
    S: OdeState<Dual64>,
    V: LyapunovFunction<Dual64, S, N>,
{
    require_real(state)?;
    let rate = lp.rate(real(t), state)?;
    evaluate_with_rate(lp, claim, t, state, &rate, rtol)
}

/// A sampled closed-loop point of a [`ClosedLoop`] with an observer state and
/// no adaptive state: time, plant state, and the observer error given
/// relative to σ, d̃ = `d_tilde_per_sigma` · σ + `d_tilde_offset`.
///
/// Giving d̃ relative to σ lets a search reach the ratio where the
/// completing-the-square term of eq. (18) matters (κ < 1/4 fails only near
/// d̃ = |cᵀg2| σ / (2λ)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopPoint<const N: usize> {
    /// Time t.
    pub t: f64,
    /// Plant state x.
    pub x: SVector<f64, N>,
    /// d̃ per unit σ.
    pub d_tilde_per_sigma: f64,
    /// d̃ offset.
    pub d_tilde_offset: f64,
}

/// The loop state of `point`: z chosen through
/// [`ClosedLoop::initial_state`] so that d̂ = d(t, x) − d̃ (for the NDO,
/// z = d̂ − p(x)); the controller state is its initial state. Without an
/// observer d̃ = d, whatever the point says.
pub fn state_at<const N: usize, P, O, C, R>(
    lp: &ClosedLoop<N, P, O, C, R>,
    point: &LoopPoint<N>,
) -> Result<LoopState<Dual64, N, O::State, C::State>, PointError>
where
    P: TruePlant<Dual64, N>,
    O: DisturbanceObserver<Dual64, N>,
    C: Controller<Dual64, N>,
    R: Reference<Dual64, N>,
{
    let x = point.x.map(real);
    let probe = lp.initial_state(x, real(0.0));
    let r = lp.rate(real(point.t), &probe)?;
    let sigma = r.output.sigma.map_or(0.0, |s| s.re);
    let d_tilde = point.d_tilde_per_sigma * sigma + point.d_tilde_offset;
    Ok(lp.initial_state(x, r.output.d - real(d_tilde)))
}

/// Evaluates `claim` at a sampled [`LoopPoint`] of `lp`.
pub fn check_point<const N: usize, P, O, C, R, V>(
    lp: &ClosedLoop<N, P, O, C, R>,
    claim: &V,
    point: &LoopPoint<N>,
    rtol: f64,
) -> Result<PointReport<N>, PointError>
where
    P: TruePlant<Dual64, N>,
    O: DisturbanceObserver<Dual64, N>,
    C: Controller<Dual64, N>,
    R: Reference<Dual64, N>,
    V: LyapunovFunction<Dual64, LoopState<Dual64, N, O::State, C::State>, N>,
{
    let state = state_at(lp, point)?;
    check_state(lp, claim, point.t, &state, rtol)
}
