//! The disturbance-observer interface (method §3).

use crate::{EvalError, OdeState, Scalar, VectorFields};
use alloc::string::String;
use alloc::vec::Vec;
use nalgebra::SVector;

/// What an observer tells the controller at one (t, x, observer state).
///
/// Every observer gives d̂. Only an observer whose estimation error obeys
/// first-order dynamics with a known rate,
///
/// ```text
/// d̃̇ = −λ(x) d̃ + (rate of change of what it estimates),   λ(x) > 0,
/// ```
///
/// also gives that rate as [`Estimate::error_gain`]: the NDO's λ(x) = l(x) g2(x)
/// of eq. (13). The κ damping term κ ρ |g|² σ / λ of eq. (14) is defined
/// against this rate (it completes the square against −λ d̃² in V̇, method §4)
/// and is added only when the observer gives one. Observers with
/// higher-order error dynamics (an extended state observer, an exosystem
/// observer, a super-twisting estimator) give `error_gain: None`: eq. (14) then
/// runs without the κ term, and Theorem 1 with V = ½σ² + ½d̃² is not claimed
/// for them — what holds is the input-to-state bound of σ in d̃ (method §10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate<T> {
    /// The disturbance estimate d̂ (eq. 12 for the NDO).
    pub d_hat: T,
    /// The rate λ(x) > 0 of first-order error dynamics d̃̇ = −λ(x) d̃ (eq. 13),
    /// where the observer has them.
    pub error_gain: Option<T>,
}

impl<T> Estimate<T> {
    /// An estimate with first-order error dynamics of rate `error_gain`.
    #[inline]
    pub fn with_error_gain(d_hat: T, error_gain: T) -> Self {
        Self {
            d_hat,
            error_gain: Some(error_gain),
        }
    }

    /// An estimate whose error dynamics have no single rate (no κ term).
    #[inline]
    pub fn without_error_gain(d_hat: T) -> Self {
        Self {
            d_hat,
            error_gain: None,
        }
    }
}

/// A disturbance observer: a stateful component whose state is integrated
/// with the plant (method §7), never stepped by itself.
///
/// It sees the state x, the *nominal* vector fields (in the form the plant
/// gives them, any [`VectorFields`]) and the *commanded* u.
///
/// Implementations: the NDO of eqs. (9)–(12), the extended state, exosystem
/// (harmonic, polynomial) and super-twisting observers, and "no observer" in
/// `dobc-observers`; the consumer is [`crate::ClosedLoop`], generic over
/// this trait.
pub trait DisturbanceObserver<T: Scalar, const N: usize> {
    /// The observer's internal state (for the NDO, the auxiliary z of eq. 9).
    type State: OdeState<T>;

    /// The state that makes the initial estimate equal `d_hat0` at `x0`
    /// (for the NDO, z(0) = d̂(0) − p(x(0))).
    fn initial_state(&self, x0: &SVector<T, N>, d_hat0: T) -> Self::State;

    /// The estimate at `(t, x)`, or `None` for "no observer" (d̂ ≡ 0, no κ
    /// term in eq. 14, an empty `d_hat` column in the record).
    fn estimate<F: VectorFields<T, N>>(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &F,
        state: &Self::State,
    ) -> Result<Option<Estimate<T>>, EvalError>;

    /// The time derivative of the observer state for the commanded input `u`.
    fn derivative<F: VectorFields<T, N>>(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &F,
        state: &Self::State,
        u: T,
    ) -> Result<Self::State, EvalError>;

    /// The observer state one sample later in a sampled-data loop
    /// (method §11): `state` at the sample time `t`, advanced over a sample
    /// of length `period` with the measured `x` (and its `terms`) and the
    /// applied `u` held, as a digital implementation computes it.
    ///
    /// Provided: one classical RK4 step of the observer's own ODE
    /// ż = [`DisturbanceObserver::derivative`]`(t', x, terms, z, u)` over
    /// [t, t + period], t' running and x, u held. Its error on that held
    /// ODE is O(period⁵) a sample, far below the O(period²) a sample of
    /// holding x itself, so the discrete observer is within O(period) of
    /// the continuous one (first order, as any zero-order hold); it is
    /// stable while period × (the fastest rate of ż in z) < 2.78, RK4's
    /// limit on the negative real axis. An observer whose held ODE has a
    /// closed-form solution overrides this (the NDO: the exact exponential
    /// of its linear part).
    fn sampled_update<F: VectorFields<T, N>>(
        &self,
        t: T,
        period: T,
        x: &SVector<T, N>,
        terms: &F,
        state: &Self::State,
        u: T,
    ) -> Result<Self::State, EvalError> {
        crate::rk4::rk4_step_with(t, period, state, None, |s, z| self.derivative(s, x, terms, z, u))
    }

    /// Names of extra record columns (observer internals), after the truth's.
    fn diagnostic_names(&self) -> Vec<String> {
        Vec::new()
    }

    /// Values of the extra columns for `state`, in the order of the names.
    fn diagnostics(&self, _state: &Self::State, _out: &mut dyn FnMut(T)) {}
}
