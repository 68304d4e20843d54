//! The controller interface: u from the state, the reference and the estimate.

use crate::{AffineTerms, Estimate, EvalError, OdeState, ReferencePoint, Scalar, VectorFields};
use alloc::string::String;
use alloc::vec::Vec;
use nalgebra::SVector;

/// Everything a controller may read at one evaluation.
///
/// `F` is the form in which the plant gives its vector fields
/// ([`AffineTerms`] or [`crate::CompanionTerms`]).
#[derive(Debug, Clone, Copy)]
pub struct ControllerInput<'a, T: Scalar, const N: usize, F = AffineTerms<T, N>> {
    /// Time of the evaluation (an integrator stage time).
    pub t: T,
    /// Measured state x.
    pub x: &'a SVector<T, N>,
    /// The reference x_d and ẋ_d at t.
    pub reference: &'a ReferencePoint<T, N>,
    /// Nominal f(x), g1(x), g2(x).
    pub terms: &'a F,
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
    /// Time derivative of the controller's own state (adaptive estimates,
    /// the integral of an integral surface, the super-twisting integrator).
    pub state_rate: S,
}

/// A controller, possibly with state integrated with the plant.
///
/// Implementations: eq. (14) with any sliding surface and switching law,
/// eq. (25), the super-twisting controller (`dobc-controllers`), and
/// [`ZeroInput`]; the consumer is [`crate::ClosedLoop`].
pub trait Controller<T: Scalar, const N: usize> {
    /// Internal state (adaptive estimates, surface state); `()` for a static
    /// law.
    type State: OdeState<T>;

    /// The state at the start of a run, from the time, the initial plant
    /// state and the reference there (method §7: adaptive states start at 0;
    /// an integral surface starts at σ = 0).
    fn initial_state(&self, t0: T, x0: &SVector<T, N>, reference: &ReferencePoint<T, N>) -> Self::State;

    /// u, σ and the state's rate at one (t, x, state).
    fn control<F: VectorFields<T, N>>(
        &self,
        input: &ControllerInput<'_, T, N, F>,
        state: &Self::State,
    ) -> Result<ControlAction<T, Self::State>, EvalError>;

    /// The controller state one sample later in a sampled-data loop
    /// (method §11): `state` at the sample, whose rate there was `rate`
    /// (the [`ControlAction::state_rate`] of this sample's
    /// [`Controller::control`]), advanced over a sample of length `period`
    /// with the sample's `input` held (t, measured x, reference, estimate),
    /// as a digital implementation of the adaptive laws computes it.
    ///
    /// Provided: one classical RK4 step of the state's own ODE
    /// ṡ = `control(input, s).state_rate` with the input held. For laws
    /// whose rate does not depend on their own state (the paper's
    /// eqs. 26–28 without leakage or projection) this is exactly
    /// s + period · rate, the forward-Euler update; with σ-modification or
    /// projection it is the held ODE to O(period⁵).
    fn sampled_update<F: VectorFields<T, N>>(
        &self,
        input: &ControllerInput<'_, T, N, F>,
        state: &Self::State,
        rate: &Self::State,
        period: T,
    ) -> Result<Self::State, EvalError> {
        if state.dim() == 0 {
            return Ok(state.clone());
        }
        crate::rk4::rk4_step_with(input.t, period, state, Some(rate), |_, s| {
            Ok(self.control(input, s)?.state_rate)
        })
    }

    /// Names of extra record columns (e.g. `W_hat_norm`), after the truth's.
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

    fn initial_state(&self, _t0: T, _x0: &SVector<T, N>, _reference: &ReferencePoint<T, N>) {}

    #[inline]
    fn control<F: VectorFields<T, N>>(
        &self,
        _input: &ControllerInput<'_, T, N, F>,
        _state: &(),
    ) -> Result<ControlAction<T, ()>, EvalError> {
        Ok(ControlAction {
            u: T::zero(),
            sigma: None,
            state_rate: (),
        })
    }
}
