//! The pointwise check on the multi-input loop: V̇ = ∇V · F at one state,
//! exact to rounding, against the claimed bound, as the single-input
//! [`crate::checker::pointwise::check_state`] does it ([method §9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)): the loop instantiated on
//! [`Dual64`] is evaluated at (t, s) for F, then at (t + ε, s + ε F(s)),
//! where every signal's dual part is its total time derivative.

use crate::checker::claim::Bound;
use crate::checker::multi_input::claim::{MultiInputLyapunovFunction, MultiInputPointSignals, VectorJet};
use crate::checker::pointwise::{
    PointError, TermSums, Violation, along_flow, flat, head, require_real, tolerance_of, violation_of,
};
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{
    LoopState, MultiInputController, MultiInputLoop, MultiInputObserver, MultiInputOutput, MultiInputTruePlant,
    OdeState, Reference, System,
};
use num_dual::Dual64;

/// The pointwise evaluation of a multi-input claim at one state (the
/// counterpart of [`crate::checker::pointwise::PointReport`]).
#[derive(Debug, Clone, PartialEq)]
pub struct MultiInputPointReport<const N: usize, const M: usize, const P: usize> {
    /// The loop's signals there, with their rates.
    pub signals: MultiInputPointSignals<N, M, P>,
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

impl<const N: usize, const M: usize, const P: usize> MultiInputPointReport<N, M, P> {
    /// B − V̇ (≥ 0 where the bound holds), if a bound is claimed here.
    pub fn margin(&self) -> Option<f64> {
        self.bound.value().map(|b| b - self.v_dot)
    }

    /// The violation at this point, if any (the single-input rule).
    pub fn violation(&self) -> Option<Violation> {
        violation_of(&self.bound, self.v_dot, self.tolerance)
    }
}

fn jets<const K: usize>(v: &SVector<Dual64, K>) -> VectorJet<K> {
    VectorJet {
        value: v.map(|x| x.re),
        rate: v.map(|x| x.eps),
    }
}

/// Evaluates `claim` at the real state `(t, state)` of a multi-input loop
/// instantiated on [`Dual64`]: V, V̇ = ∇V·F (exact), B and the tolerance.
/// Any loop state type works (the plant state is its first N components).
pub fn check_multi_input_state<L, S, V, const N: usize, const M: usize, const P: usize>(
    lp: &L,
    claim: &V,
    t: f64,
    state: &S,
    rtol: f64,
) -> Result<MultiInputPointReport<N, M, P>, PointError>
where
    L: System<Dual64, State = S, Output = MultiInputOutput<Dual64, N, M, P>>,
    S: OdeState<Dual64>,
    V: MultiInputLyapunovFunction<Dual64, S, N, M, P>,
{
    require_real(state)?;
    let rate = lp.rate(Dual64::new(t, 0.0), state)?;
    let (t_moved, moved, along) = along_flow(lp, t, state, &rate.derivative)?;
    let mut sums = TermSums::default();
    claim.terms(t_moved, &moved, &along.output, &mut |term| sums.add(term))?;
    let TermSums { v, v_dot, scale } = sums;
    let o = &along.output;
    let signals = MultiInputPointSignals {
        t,
        x: head(state),
        x_dot: head(&rate.derivative),
        x_ref: o.x_ref.map(|c| c.re),
        u: o.u.map(|c| c.re),
        d: jets(&o.d),
        d_hat: o.d_hat.as_ref().map(jets),
        sigma: o.sigma.as_ref().map(jets),
        state: flat(state),
    };
    let bound = claim.bound(&signals);
    let tolerance = tolerance_of(rtol, scale, &bound);
    Ok(MultiInputPointReport {
        signals,
        v,
        v_dot,
        scale,
        bound,
        tolerance,
    })
}

/// A sampled point of a multi-input loop: time, plant state, and the
/// observer error given relative to σ, d̃ = A σ + b with
/// A = `d_tilde_per_sigma` (P×M) and b = `d_tilde_offset` (the counterpart
/// of [`crate::checker::pointwise::LoopPoint`]: the matrix Theorem 1 is tight only near
/// d̃ = ½ Λₛ⁻¹ Γᵀ σ, a point proportional to σ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputLoopPoint<const N: usize, const M: usize, const P: usize> {
    /// Time t.
    pub t: f64,
    /// Plant state x.
    pub x: SVector<f64, N>,
    /// A, d̃ per unit σ.
    pub d_tilde_per_sigma: SMatrix<f64, P, M>,
    /// b, the d̃ offset.
    pub d_tilde_offset: SVector<f64, P>,
}

/// The loop state of `point`: the observer state chosen through
/// [`MultiInputLoop::initial_state`] so that d̂ = d(t, x) − d̃ (for the
/// vector NDO, z = d̂ − L x); the controller state is its initial state.
/// Without a sliding-mode controller σ is taken as 0 (d̃ = b).
pub fn multi_input_state_at<const N: usize, const M: usize, const P: usize, Q, O, C, R>(
    lp: &MultiInputLoop<N, M, P, Q, O, C, R>,
    point: &MultiInputLoopPoint<N, M, P>,
) -> Result<LoopState<Dual64, N, O::State, C::State>, PointError>
where
    Q: MultiInputTruePlant<Dual64, N, M, P>,
    O: MultiInputObserver<Dual64, N, M, P>,
    C: MultiInputController<Dual64, N, M, P>,
    R: Reference<Dual64, N>,
{
    let x = point.x.map(|v| Dual64::new(v, 0.0));
    let probe = lp.initial_state(x, SVector::zeros());
    let r = lp.rate(Dual64::new(point.t, 0.0), &probe)?;
    let sigma = r.output.sigma.map_or(SVector::<f64, M>::zeros(), |s| s.map(|v| v.re));
    let d_tilde = point.d_tilde_per_sigma * sigma + point.d_tilde_offset;
    Ok(lp.initial_state(x, r.output.d - d_tilde.map(|v| Dual64::new(v, 0.0))))
}

/// Evaluates `claim` at a sampled [`MultiInputLoopPoint`] of `lp`.
pub fn check_multi_input_point<const N: usize, const M: usize, const P: usize, Q, O, C, R, V>(
    lp: &MultiInputLoop<N, M, P, Q, O, C, R>,
    claim: &V,
    point: &MultiInputLoopPoint<N, M, P>,
    rtol: f64,
) -> Result<MultiInputPointReport<N, M, P>, PointError>
where
    Q: MultiInputTruePlant<Dual64, N, M, P>,
    O: MultiInputObserver<Dual64, N, M, P>,
    C: MultiInputController<Dual64, N, M, P>,
    R: Reference<Dual64, N>,
    V: MultiInputLyapunovFunction<Dual64, LoopState<Dual64, N, O::State, C::State>, N, M, P>,
{
    let state = multi_input_state_at(lp, point)?;
    check_multi_input_state(lp, claim, point.t, &state, rtol)
}
