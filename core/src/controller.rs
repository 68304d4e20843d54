//! The controller interface: u from the state, the reference and the estimate.

use crate::{AffineTerms, Estimate, EvalError, OdeState, ReferencePoint, Scalar};
use nalgebra::SVector;

/// Everything a controller may read at one evaluation.
#[derive(Debug, Clone, Copy)]
pub struct ControllerInput<'a, T: Scalar, const N: usize> {
    /// Time of the evaluation (an integrator stage time).
    pub t: T,
    /// Measured state x.
    pub x: &'a SVector<T, N>,
    /// The reference x_d and ẋ_d at t.
    pub reference: &'a ReferencePoint<T, N>,
    /// Nominal f(x), g1(x), g2(x).
    pub terms: &'a AffineTerms<T, N>,
    /// The observer's estimate (None without observer).
    pub estimate: Option<Estimate<T>>,
}

/// What a controller produces at one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ControlAction<T, S> {
    /// The commanded input u.
    pub u: T,
    /// The sliding variable σ, when the controller has one.
    pub sigma: Option<T>,
    /// Time derivative of the controller's own state (adaptive estimates).
    pub state_rate: S,
}

/// A controller, possibly with adaptive state integrated with the plant.
pub trait Controller<T: Scalar, const N: usize> {
    /// Internal state (adaptive estimates); `()` for a static law.
    type State: OdeState<T>;

    /// The state at t = 0 (SPEC §7: adaptive states start at 0).
    fn initial_state(&self) -> Self::State;

    /// u, σ and the adaptive rates at one (t, x, state).
    fn control(
        &self,
        input: &ControllerInput<'_, T, N>,
        state: &Self::State,
    ) -> Result<ControlAction<T, Self::State>, EvalError>;

    /// Names of extra record columns (e.g. `W_hat_norm`), after SPEC §8's.
    fn diagnostic_names(&self) -> Vec<String> {
        Vec::new()
    }

    /// Values of the extra columns for `state`, in the order of the names.
    fn diagnostics(&self, _state: &Self::State, _out: &mut dyn FnMut(T)) {}
}

/// u ≡ 0 (open loop), with no sliding variable.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ZeroInput;

impl<T: Scalar, const N: usize> Controller<T, N> for ZeroInput {
    type State = ();

    fn initial_state(&self) {}

    #[inline]
    fn control(&self, _input: &ControllerInput<'_, T, N>, _state: &()) -> Result<ControlAction<T, ()>, EvalError> {
        Ok(ControlAction {
            u: T::zero(),
            sigma: None,
            state_rate: (),
        })
    }
}
