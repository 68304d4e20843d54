//! The multi-input disturbance-observer interface (method §4.1).

use super::MultiInputTerms;
use crate::{EvalError, OdeState, Scalar};
use nalgebra::{SMatrix, SVector};

/// What a multi-input observer tells the controller at one evaluation:
/// d̂ ∈ Rᴾ and, for an observer with first-order error dynamics
/// d̃̇ = −Λ(x) d̃ (the vector NDO: Λ = L(x) G2(x)), the matrix Λ(x),
/// against which the controller's κ term is defined (method §4.1). The
/// matrix analogue of [`crate::Estimate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputEstimate<T: Scalar, const P: usize> {
    /// The disturbance estimate d̂.
    pub d_hat: SVector<T, P>,
    /// Λ(x) of the error dynamics d̃̇ = −Λ(x) d̃, where the observer has
    /// them; its symmetric part is positive definite (the observer checks
    /// it at every evaluation).
    pub error_gain: Option<SMatrix<T, P, P>>,
}

/// A multi-input disturbance observer: a stateful component whose state is
/// integrated with the plant, seeing x, the nominal terms and the
/// commanded u ∈ Rᴹ (the analogue of [`crate::DisturbanceObserver`]).
pub trait MultiInputObserver<T: Scalar, const N: usize, const M: usize, const P: usize> {
    /// The observer's state (the vector NDO: z ∈ Rᴾ).
    type State: OdeState<T>;

    /// The state that makes the initial estimate `d_hat0` at `x0`.
    fn initial_state(&self, x0: &SVector<T, N>, d_hat0: &SVector<T, P>) -> Self::State;

    /// The estimate at (t, x), or `None` for no observer (d̂ ≡ 0, no κ term).
    fn estimate(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &MultiInputTerms<T, N, M, P>,
        state: &Self::State,
    ) -> Result<Option<MultiInputEstimate<T, P>>, EvalError>;

    /// The time derivative of the observer state for the commanded `u`.
    fn derivative(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &MultiInputTerms<T, N, M, P>,
        state: &Self::State,
        u: &SVector<T, M>,
    ) -> Result<Self::State, EvalError>;
}
