//! An ODE system as the integrators see it.

use crate::{EvalError, OdeState, Scalar};

/// The value of a system's vector field at one (t, state), together with the
/// signals computed on the way (for the closed loop: u, d, d̂, σ).
///
/// Returning the signals with the derivative means a recorder gets the
/// controller's output at a recorded state without a second evaluation: the
/// first stage of every step is exactly that evaluation.
#[derive(Debug, Clone, PartialEq)]
pub struct Rate<S, O> {
    /// The time derivative of the state.
    pub derivative: S,
    /// Signals evaluated at the same (t, state).
    pub output: O,
}

/// A continuous-time system `ẏ = F(t, y)`.
///
/// Following Drake's `LeafSystem`, a system is an immutable description: it
/// computes the derivative from (t, state) without changing itself, so an
/// integrator may evaluate trial stages freely. The state is a value the
/// simulator owns.
pub trait System<T: Scalar> {
    /// The state integrated.
    type State: OdeState<T>;
    /// Signals evaluated alongside the derivative.
    type Output: Clone;

    /// Evaluates the vector field (and the signals) at `(t, state)`.
    fn rate(&self, t: T, state: &Self::State) -> Result<Rate<Self::State, Self::Output>, EvalError>;
}

impl<T: Scalar, S: System<T> + ?Sized> System<T> for &S {
    type State = S::State;
    type Output = S::Output;
    #[inline]
    fn rate(&self, t: T, state: &Self::State) -> Result<Rate<Self::State, Self::Output>, EvalError> {
        (**self).rate(t, state)
    }
}
