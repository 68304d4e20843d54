//! The multi-input loop kernel: one evaluation of the multi-input loop's
//! wiring, nominal terms → observer estimate → controller → truth
//! (method §4.1), the analogue of [`crate::evaluate_stage`] and the one
//! place it is written.

use super::{
    MultiInputAction, MultiInputController, MultiInputControllerInput, MultiInputEstimate, MultiInputObserver,
    MultiInputPlant, MultiInputTerms, MultiInputTruePlant, MultiInputTrueRate,
};
use crate::{EvalError, Reference, ReferencePoint, Scalar};
use nalgebra::SVector;

/// What a stage needs of t alone: t, x_d(t), ẋ_d(t) and d(t) when it does
/// not depend on x (the analogue of [`crate::StageTime`]), evaluated once
/// per stage time and shared by the stages at that time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputStageTime<T: Scalar, const N: usize, const P: usize> {
    /// The time.
    pub t: T,
    /// x_d and ẋ_d at t.
    pub reference: ReferencePoint<T, N>,
    /// d(t) when d depends on t alone, else `None`.
    pub disturbance: Option<SVector<T, P>>,
}

impl<T: Scalar, const N: usize, const P: usize> MultiInputStageTime<T, N, P> {
    /// The terms of t alone of the loop of `plant` and `reference` at `t`.
    #[inline(always)]
    pub fn new<Q: MultiInputTruePlant<T, N, M, P>, R: Reference<T, N>, const M: usize>(
        plant: &Q,
        reference: &R,
        t: T,
    ) -> Self {
        Self {
            t,
            reference: reference.at(t),
            disturbance: plant.disturbance_at_time(t),
        }
    }
}

/// The signals of the multi-input loop at one (t, state): the analogue of
/// [`crate::LoopOutput`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputOutput<T: Scalar, const N: usize, const M: usize, const P: usize> {
    /// x_d(t).
    pub x_ref: SVector<T, N>,
    /// The applied u.
    pub u: SVector<T, M>,
    /// The true disturbance d(t, x).
    pub d: SVector<T, P>,
    /// The observer's estimate d̂ (None without observer).
    pub d_hat: Option<SVector<T, P>>,
    /// σ (None without a sliding-mode controller).
    pub sigma: Option<SVector<T, M>>,
    /// The modelling error Δf(x) of the truth.
    pub delta_f: SVector<T, N>,
    /// The input uncertainty's term G1(x) Δu(x, t).
    pub g1_delta_u: SVector<T, N>,
}

/// What one stage evaluated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputStage<T: Scalar, const N: usize, const M: usize, const P: usize, CS, A> {
    /// The nominal terms f, G1, G2 at the seen x.
    pub terms: MultiInputTerms<T, N, M, P>,
    /// x_d and ẋ_d at t.
    pub reference: ReferencePoint<T, N>,
    /// The observer's estimate at the seen x.
    pub estimate: Option<MultiInputEstimate<T, P>>,
    /// The controller's u, σ and state rate.
    pub action: MultiInputAction<T, M, CS>,
    /// The u applied to the truth.
    pub applied: SVector<T, M>,
    /// What the caller's actuation kept besides the applied u.
    pub actuation: A,
    /// The true plant's rate at the true x for the applied u.
    pub truth: MultiInputTrueRate<T, N, P>,
}

impl<T: Scalar, const N: usize, const M: usize, const P: usize, CS, A> MultiInputStage<T, N, M, P, CS, A> {
    /// The stage's signals.
    #[inline(always)]
    pub fn output(&self) -> MultiInputOutput<T, N, M, P> {
        MultiInputOutput {
            x_ref: self.reference.state,
            u: self.applied,
            d: self.truth.disturbance,
            d_hat: self.estimate.map(|e| e.d_hat),
            sigma: self.action.sigma,
            delta_f: self.truth.model_error,
            g1_delta_u: self.truth.input_term,
        }
    }
}

/// Where one stage is evaluated: the time with its terms of t alone, the
/// x the observer and controller see, the true x where it differs, and
/// the observer's and controller's states (the analogue of
/// [`crate::StagePoint`]).
#[derive(Debug, Clone, Copy)]
pub struct MultiInputStagePoint<'a, T: Scalar, const N: usize, const P: usize, OS, CS> {
    /// The time and what the stage needs of it alone.
    pub time: &'a MultiInputStageTime<T, N, P>,
    /// The x the observer and the controller see.
    pub seen: &'a SVector<T, N>,
    /// The true x, where it is not `seen`.
    pub truth_at: Option<&'a SVector<T, N>>,
    /// The observer's state.
    pub observer: &'a OS,
    /// The controller's state.
    pub controller: &'a CS,
}

/// Evaluates one stage of the multi-input loop, in the order of
/// [`crate::evaluate_stage`]:
///
/// 1. the nominal f, G1, G2 at the seen x; the truth's d, Δf, Δu at the
///    true x (a d of t alone from `point.time`);
/// 2. the observer's d̂ and Λ at the seen x;
/// 3. the controller's u, σ and state rate;
/// 4. `actuate(u)`: the applied u;
/// 5. the true ẋ at the true x for the applied u.
///
/// An observer's or controller's error is passed on as it is, unless the
/// nominal terms are not finite: then it is [`EvalError::NonFiniteModel`]
/// of `f, G1, G2`.
#[inline(always)]
#[allow(clippy::type_complexity)]
pub fn evaluate_multi_input_stage<T, const N: usize, const M: usize, const P: usize, Q, O, C, A>(
    plant: &Q,
    observer: &O,
    controller: &C,
    point: MultiInputStagePoint<'_, T, N, P, O::State, C::State>,
    actuate: impl FnOnce(SVector<T, M>) -> Result<(SVector<T, M>, A), EvalError>,
) -> Result<MultiInputStage<T, N, M, P, C::State, A>, EvalError>
where
    T: Scalar,
    Q: MultiInputTruePlant<T, N, M, P>,
    O: MultiInputObserver<T, N, M, P>,
    C: MultiInputController<T, N, M, P>,
{
    let MultiInputStagePoint {
        time,
        seen: x,
        truth_at,
        ..
    } = point;
    let t = time.t;
    let terms = plant.nominal().terms(x);
    let reference = time.reference;
    let exogenous = plant.exogenous_given(time.disturbance, t, truth_at.unwrap_or(x));
    let estimate = match observer.estimate(t, x, &terms, point.observer) {
        Ok(e) => e,
        Err(e) => return Err(name_the_terms(e, &terms, t, x)),
    };
    let input = MultiInputControllerInput {
        t,
        x,
        reference: &reference,
        terms: &terms,
        estimate,
    };
    let action = match controller.control(&input, point.controller) {
        Ok(a) => a,
        Err(e) => return Err(name_the_terms(e, &terms, t, x)),
    };
    let (applied, actuation) = actuate(action.u)?;
    let truth = match truth_at {
        None => plant.apply(&terms, &exogenous, &applied),
        Some(x_true) => plant.apply(&plant.nominal().terms(x_true), &exogenous, &applied),
    };
    Ok(MultiInputStage {
        terms,
        reference,
        estimate,
        action,
        applied,
        actuation,
        truth,
    })
}

/// `e`, or the non-finite model terms behind it.
#[cold]
#[inline(never)]
pub(crate) fn name_the_terms<T: Scalar, const N: usize, const M: usize, const P: usize>(
    e: EvalError,
    terms: &MultiInputTerms<T, N, M, P>,
    t: T,
    x: &SVector<T, N>,
) -> EvalError {
    if terms.is_finite() {
        e
    } else {
        EvalError::non_finite_model("f, G1, G2", t, x)
    }
}
