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
    /// The part of the vector field that depends on t alone (for the
    /// closed loop: the reference x_d(t), ẋ_d(t) and a disturbance d(t)
    /// that does not depend on x; see [`crate::StageTime`]), evaluated once
    /// per stage time and shared by the stages at that time. `()` for a
    /// system that has none.
    type TimeTerms: Clone;

    /// Evaluates the vector field (and the signals) at `(t, state)`.
    fn rate(&self, t: T, state: &Self::State) -> Result<Rate<Self::State, Self::Output>, EvalError>;

    /// The terms that depend on t alone, at `t`.
    fn time_terms(&self, t: T) -> Self::TimeTerms;

    /// [`System::rate`] at `(t, state)` with the terms of t alone already
    /// evaluated: `time` is `self.time_terms(t)` for the same `t`. The
    /// result must equal `self.rate(t, state)` bit for bit; the integrators
    /// rely on it when they share `time` between the stages at one time
    /// ([`crate::Rk4`]: the two stages at t + h/2, and the last stage of a
    /// step with the first of the next). The provided method ignores
    /// `time` and calls `rate`.
    #[inline(always)]
    fn rate_at(
        &self,
        t: T,
        time: &Self::TimeTerms,
        state: &Self::State,
    ) -> Result<Rate<Self::State, Self::Output>, EvalError> {
        let _ = time;
        self.rate(t, state)
    }
}

impl<T: Scalar, S: System<T> + ?Sized> System<T> for &S {
    type State = S::State;
    type Output = S::Output;
    type TimeTerms = S::TimeTerms;
    #[inline]
    fn rate(&self, t: T, state: &Self::State) -> Result<Rate<Self::State, Self::Output>, EvalError> {
        (**self).rate(t, state)
    }
    #[inline]
    fn time_terms(&self, t: T) -> Self::TimeTerms {
        (**self).time_terms(t)
    }
    #[inline(always)]
    fn rate_at(
        &self,
        t: T,
        time: &Self::TimeTerms,
        state: &Self::State,
    ) -> Result<Rate<Self::State, Self::Output>, EvalError> {
        (**self).rate_at(t, time, state)
    }
}
