//! The disturbance-observer interface (SPEC §3).

use crate::{AffineTerms, EvalError, OdeState, Scalar};
use nalgebra::SVector;

/// What an observer tells the controller at one (t, x, observer state).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate<T> {
    /// The disturbance estimate d̂ (eq. 12).
    pub d_hat: T,
    /// The observer gain λ(x) = l(x) g2(x) > 0 (eq. 13), used by the κ term
    /// of eq. (14).
    pub lambda: T,
}

/// A disturbance observer: a stateful component whose state is integrated
/// with the plant (SPEC §7), never stepped by itself.
///
/// It sees the state x, the *nominal* model terms and the *commanded* u.
pub trait DisturbanceObserver<T: Scalar, const N: usize> {
    /// The observer's internal state (for the NDO, the auxiliary z of eq. 9).
    type State: OdeState<T>;

    /// The state that makes the initial estimate equal `d_hat0` at `x0`
    /// (for the NDO, z(0) = d̂(0) − p(x(0))).
    fn initial_state(&self, x0: &SVector<T, N>, d_hat0: T) -> Self::State;

    /// The estimate at `(t, x)`, or `None` for "no observer" (d̂ ≡ 0 and
    /// no κ term in eq. 14). An observer gain λ(x) ≤ 0 is an error.
    fn estimate(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &AffineTerms<T, N>,
        state: &Self::State,
    ) -> Result<Option<Estimate<T>>, EvalError>;

    /// The time derivative of the observer state for input `u`.
    fn derivative(&self, t: T, x: &SVector<T, N>, terms: &AffineTerms<T, N>, state: &Self::State, u: T) -> Self::State;
}
