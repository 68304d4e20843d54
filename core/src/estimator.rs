//! The state-estimator interface for output feedback: x̂ from the measured
//! output y = x1 and the commanded input
//! ([method §10.9](crate::method#109-state-estimators-for-output-feedback)).

use crate::{EvalError, OdeState, Scalar, offset};
use nalgebra::SVector;

/// What a state estimator reads at one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EstimatorInput<T> {
    /// Time of the evaluation.
    pub t: T,
    /// The measured output y = x1 (with whatever noise the measurement
    /// carries).
    pub y: T,
    /// The commanded input u (an estimator without a model ignores it).
    pub u: T,
}

/// A state estimator: from the measured output y = x1 (and u) alone, an
/// estimate x̂ of the whole companion-form state
/// ([method §10.9](crate::method#109-state-estimators-for-output-feedback)).
///
/// Its state is an ODE driven by y and u: integrated with the plant in a
/// continuous loop ([`StateEstimator::rate`]) or advanced once per sample
/// in a sampled-data one ([`StateEstimator::sampled_update`]).
/// Implementations in `dobc-observers`: Levant's arbitrary-order robust
/// exact differentiator and Khalil's high-gain observer. It is usable on
/// its own; the loops do not feed it yet.
pub trait StateEstimator<T: Scalar, const N: usize> {
    /// The estimator's internal state.
    type State: OdeState<T>;

    /// The state at the start of a run, from the first measurement:
    /// x̂(t0) = (y0, 0, …, 0).
    fn initial_state(&self, t0: T, y0: T) -> Self::State;

    /// x̂ for `state`.
    fn estimate(&self, state: &Self::State) -> SVector<T, N>;

    /// The state's rate at `input`.
    fn rate(&self, input: &EstimatorInput<T>, state: &Self::State) -> Result<Self::State, EvalError>;

    /// The state one sample of length `period` later, with `input` held.
    ///
    /// Provided: forward Euler, `state + period · rate` (Levant's
    /// differentiator replaces it with Livne & Levant's discretisation, which
    /// keeps its accuracy orders).
    fn sampled_update(
        &self,
        input: &EstimatorInput<T>,
        state: &Self::State,
        period: T,
    ) -> Result<Self::State, EvalError> {
        let rate = self.rate(input, state)?;
        Ok(offset(state, period, &rate))
    }
}
