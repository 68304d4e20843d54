//! The multi-input controller interface (method §4.1).

use super::{MultiInputEstimate, MultiInputTerms};
use crate::{EvalError, OdeState, ReferencePoint, Scalar};
use nalgebra::SVector;

/// Everything a multi-input controller may read at one evaluation.
#[derive(Debug, Clone, Copy)]
pub struct MultiInputControllerInput<'a, T: Scalar, const N: usize, const M: usize, const P: usize> {
    /// Time of the evaluation.
    pub t: T,
    /// Measured state x.
    pub x: &'a SVector<T, N>,
    /// x_d and ẋ_d at t.
    pub reference: &'a ReferencePoint<T, N>,
    /// Nominal f(x), G1(x), G2(x).
    pub terms: &'a MultiInputTerms<T, N, M, P>,
    /// The observer's estimate (None without observer).
    pub estimate: Option<MultiInputEstimate<T, P>>,
}

/// What a multi-input controller produces at one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputAction<T: Scalar, const M: usize, S> {
    /// The commanded u ∈ Rᴹ.
    pub u: SVector<T, M>,
    /// σ ∈ Rᴹ, when the controller has one.
    pub sigma: Option<SVector<T, M>>,
    /// Time derivative of the controller's own state.
    pub state_rate: S,
}

/// A multi-input controller, possibly with state integrated with the plant
/// (the analogue of [`crate::Controller`]).
pub trait MultiInputController<T: Scalar, const N: usize, const M: usize, const P: usize> {
    /// Internal state; `()` for a static law.
    type State: OdeState<T>;

    /// The state at the start of a run.
    fn initial_state(&self, t0: T, x0: &SVector<T, N>, reference: &ReferencePoint<T, N>) -> Self::State;

    /// u, σ and the state's rate at one (t, x, state).
    fn control(
        &self,
        input: &MultiInputControllerInput<'_, T, N, M, P>,
        state: &Self::State,
    ) -> Result<MultiInputAction<T, M, Self::State>, EvalError>;
}
