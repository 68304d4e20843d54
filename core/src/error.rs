//! Typed errors: every variant names the parameter or the condition that failed.

use alloc::string::String;
use alloc::vec::Vec;
use thiserror::Error;

/// A parameter given to a constructor broke its bound.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("invalid parameter `{name}` = {value}: must be {bound}")]
pub struct ParameterError {
    /// The parameter's name as the user wrote it (`eta`, `phi`, `c[1]`, …).
    pub name: String,
    /// The offending value.
    pub value: f64,
    /// The bound it broke, in words (`> 0`, `finite`, `>= 1/4`, …).
    pub bound: String,
}

impl ParameterError {
    /// Builds the error for parameter `name` with `value` that broke `bound`.
    pub fn new(name: impl Into<String>, value: f64, bound: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            value,
            bound: bound.into(),
        }
    }
}

/// Checks that `value` is finite and strictly positive.
pub fn require_positive(name: &str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(ParameterError::new(name, value, "finite and > 0"))
    }
}

/// Checks that `value` is finite and not negative.
pub fn require_non_negative(name: &str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() && value >= 0.0 {
        Ok(())
    } else {
        Err(ParameterError::new(name, value, "finite and >= 0"))
    }
}

/// Checks that `value` is finite.
pub fn require_finite(name: &str, value: f64) -> Result<(), ParameterError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(ParameterError::new(name, value, "finite"))
    }
}

/// A failure while evaluating the closed loop at some time and state.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum EvalError {
    /// The control gain |cᵀg1(x)| fell below the controller's threshold: the
    /// input has (almost) no authority over σ, and eq. (14) would divide by ~0.
    #[error("lost control authority at t = {t}: |c^T g1(x)| = {gain:e} < {threshold:e} at x = {x:?}")]
    LostControlAuthority {
        /// Time of the evaluation (an integrator stage time).
        t: f64,
        /// State at which it happened.
        x: Vec<f64>,
        /// The value of |cᵀg1(x)|.
        gain: f64,
        /// The controller's threshold.
        threshold: f64,
    },
    /// The observer gain λ(x) = l(x) g2(x) of eq. (13) is not positive.
    #[error("observer gain lambda(x) = l(x) g2(x) = {lambda:e} is not > 0 at t = {t}, x = {x:?}")]
    ObserverGainNotPositive {
        /// Time of the evaluation.
        t: f64,
        /// State at which it happened.
        x: Vec<f64>,
        /// The value of λ(x).
        lambda: f64,
    },
    /// The input gain matrix C G1(x) of a multi-input surface is (nearly)
    /// singular: its smallest singular value fell below the controller's
    /// threshold, and the multi-input controller would solve with a
    /// singular matrix (method §4.1). The matrix analogue of
    /// [`EvalError::LostControlAuthority`].
    #[error(
        "singular input gain at t = {t}: the smallest singular value of C G1(x) is {smallest_singular_value:e} < {threshold:e} at x = {x:?}"
    )]
    SingularInputGain {
        /// Time of the evaluation (an integrator stage time).
        t: f64,
        /// State at which it happened.
        x: Vec<f64>,
        /// The smallest singular value of C G1(x).
        smallest_singular_value: f64,
        /// The controller's threshold.
        threshold: f64,
    },
    /// The symmetric part of a vector observer's error-dynamics matrix
    /// L(x) G2(x) is not positive definite (method §4.1): the matrix
    /// analogue of [`EvalError::ObserverGainNotPositive`].
    #[error(
        "observer gain L(x) G2(x) is not positive definite at t = {t}, x = {x:?}: the smallest eigenvalue of its symmetric part is {smallest_eigenvalue:e}"
    )]
    ObserverGainNotPositiveDefinite {
        /// Time of the evaluation.
        t: f64,
        /// State at which it happened.
        x: Vec<f64>,
        /// The smallest eigenvalue of ½(L G2 + (L G2)ᵀ).
        smallest_eigenvalue: f64,
    },
    /// A model term (f, g1, g2, Δf, d, …) is not finite at this state.
    #[error("model term `{what}` is not finite at t = {t}, x = {x:?}")]
    NonFiniteModel {
        /// Which term.
        what: &'static str,
        /// Time of the evaluation.
        t: f64,
        /// State at which it happened.
        x: Vec<f64>,
    },
    /// A component (a user's plant, observer, surface, controller, …) could
    /// not be evaluated, for a reason of its own: the variant for code
    /// outside dobc, so that it never has to borrow one of the above.
    #[error("{component}: {message} at t = {t}, x = {x:?}")]
    Component {
        /// The component's name, as its author calls it (`my-eso`, …).
        component: String,
        /// What went wrong, in the component's words.
        message: String,
        /// Time of the evaluation.
        t: f64,
        /// State at which it happened.
        x: Vec<f64>,
    },
}

/// A failure of a simulation run.
#[derive(Debug, Error)]
pub enum SimError {
    /// The closed loop could not be evaluated.
    #[error(transparent)]
    Eval(#[from] EvalError),
    /// The integrated state stopped being finite.
    #[error("the state is not finite after the step to t = {t}")]
    NonFiniteState {
        /// Time at the end of the failed step.
        t: f64,
    },
    /// The adaptive integrator needed a step below its minimum.
    #[error("step size {h:e} fell below the minimum {h_min:e} at t = {t}")]
    StepSizeTooSmall {
        /// Time where it happened.
        t: f64,
        /// The step size it wanted.
        h: f64,
        /// The configured minimum.
        h_min: f64,
    },
    /// A bad run setting (horizon, step, record interval).
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// The recorder failed (for example, a disk write). Only with the
    /// `std` feature, as the recorder-driven runs: code that builds without
    /// it matches `SimError` with a wildcard arm.
    #[cfg(feature = "std")]
    #[error("recorder failed: {0}")]
    Record(#[from] std::io::Error),
}

// The constructors below take `x` by reference, as components hold it, and
// copy it into a cold function taking it by value: the copy happens on the
// error path only, so the state of an integrator stage never has to be kept
// in memory for the error's sake (its address does not escape). Each cold
// function builds its whole variant, so that the inlined wrappers leave as
// little code as possible in the callers' error blocks (CHANGELOG.md has
// what a shared conversion helper cost).
impl EvalError {
    /// [`EvalError::LostControlAuthority`] at `(t, x)` (kept off the hot path).
    #[inline(always)]
    pub fn lost_control_authority<T: crate::Scalar, const N: usize>(
        t: T,
        x: &nalgebra::SVector<T, N>,
        gain: T,
        threshold: T,
    ) -> Self {
        lost_control_authority(t, *x, gain, threshold)
    }

    /// [`EvalError::ObserverGainNotPositive`] at `(t, x)` (kept off the hot path).
    #[inline(always)]
    pub fn observer_gain_not_positive<T: crate::Scalar, const N: usize>(
        t: T,
        x: &nalgebra::SVector<T, N>,
        lambda: T,
    ) -> Self {
        observer_gain_not_positive(t, *x, lambda)
    }

    /// [`EvalError::SingularInputGain`] at `(t, x)` (kept off the hot path).
    #[inline(always)]
    pub fn singular_input_gain<T: crate::Scalar, const N: usize>(
        t: T,
        x: &nalgebra::SVector<T, N>,
        smallest_singular_value: T,
        threshold: T,
    ) -> Self {
        singular_input_gain(t, *x, smallest_singular_value, threshold)
    }

    /// [`EvalError::ObserverGainNotPositiveDefinite`] at `(t, x)` (kept off
    /// the hot path).
    #[inline(always)]
    pub fn observer_gain_not_positive_definite<T: crate::Scalar, const N: usize>(
        t: T,
        x: &nalgebra::SVector<T, N>,
        smallest_eigenvalue: T,
    ) -> Self {
        observer_gain_not_positive_definite(t, *x, smallest_eigenvalue)
    }

    /// [`EvalError::Component`]: `component` failed with `message` at
    /// `(t, x)` (kept off the hot path).
    ///
    /// ```
    /// use dobc_core::EvalError;
    /// use dobc_core::nalgebra::Vector2;
    /// let e = EvalError::component("my-eso", "bandwidth makes the gain overflow", 0.5, &Vector2::new(1.0, 0.0));
    /// assert_eq!(
    ///     e.to_string(),
    ///     "my-eso: bandwidth makes the gain overflow at t = 0.5, x = [1.0, 0.0]"
    /// );
    /// ```
    #[inline(always)]
    pub fn component<T: crate::Scalar, const N: usize>(
        component: impl Into<String>,
        message: impl Into<String>,
        t: T,
        x: &nalgebra::SVector<T, N>,
    ) -> Self {
        component_failed(component.into(), message.into(), t, *x)
    }

    /// [`EvalError::NonFiniteModel`] for term `what` at `(t, x)` (kept off the hot path).
    #[inline(always)]
    pub fn non_finite_model<T: crate::Scalar, const N: usize>(
        what: &'static str,
        t: T,
        x: &nalgebra::SVector<T, N>,
    ) -> Self {
        non_finite_model(what, t, *x)
    }
}

#[cold]
#[inline(never)]
fn lost_control_authority<T: crate::Scalar, const N: usize>(
    t: T,
    x: nalgebra::SVector<T, N>,
    gain: T,
    threshold: T,
) -> EvalError {
    EvalError::LostControlAuthority {
        t: crate::to_f64(t),
        x: crate::vec_to_f64(&x),
        gain: crate::to_f64(gain),
        threshold: crate::to_f64(threshold),
    }
}

#[cold]
#[inline(never)]
fn observer_gain_not_positive<T: crate::Scalar, const N: usize>(
    t: T,
    x: nalgebra::SVector<T, N>,
    lambda: T,
) -> EvalError {
    EvalError::ObserverGainNotPositive {
        t: crate::to_f64(t),
        x: crate::vec_to_f64(&x),
        lambda: crate::to_f64(lambda),
    }
}

#[cold]
#[inline(never)]
fn singular_input_gain<T: crate::Scalar, const N: usize>(
    t: T,
    x: nalgebra::SVector<T, N>,
    smallest_singular_value: T,
    threshold: T,
) -> EvalError {
    EvalError::SingularInputGain {
        t: crate::to_f64(t),
        x: crate::vec_to_f64(&x),
        smallest_singular_value: crate::to_f64(smallest_singular_value),
        threshold: crate::to_f64(threshold),
    }
}

#[cold]
#[inline(never)]
fn observer_gain_not_positive_definite<T: crate::Scalar, const N: usize>(
    t: T,
    x: nalgebra::SVector<T, N>,
    smallest_eigenvalue: T,
) -> EvalError {
    EvalError::ObserverGainNotPositiveDefinite {
        t: crate::to_f64(t),
        x: crate::vec_to_f64(&x),
        smallest_eigenvalue: crate::to_f64(smallest_eigenvalue),
    }
}

#[cold]
#[inline(never)]
fn component_failed<T: crate::Scalar, const N: usize>(
    component: String,
    message: String,
    t: T,
    x: nalgebra::SVector<T, N>,
) -> EvalError {
    EvalError::Component {
        component,
        message,
        t: crate::to_f64(t),
        x: crate::vec_to_f64(&x),
    }
}

#[cold]
#[inline(never)]
fn non_finite_model<T: crate::Scalar, const N: usize>(
    what: &'static str,
    t: T,
    x: nalgebra::SVector<T, N>,
) -> EvalError {
    EvalError::NonFiniteModel {
        what,
        t: crate::to_f64(t),
        x: crate::vec_to_f64(&x),
    }
}
