//! What the steppers share: the tolerances and step bounds of the adaptive
//! ones, the accepted step they hand back, and the stepper interface the
//! simulation driver runs.

use crate::error::require_positive;
use crate::{ParameterError, Scalar, SimError, System, ToScalar, cast, to_f64};

/// Tolerances and step bounds of an adaptive integrator.
///
/// A step is accepted when its scaled error
/// `max_i |err_i| / (atol + rtol · max(|y_i|, |y⁺_i|))` ([`crate::OdeState::error_ratio`])
/// is at most 1; steps stay within `[h_min, h_max]` (a step below `h_min` is
/// an error, [`SimError::StepSizeTooSmall`]); the first try is `h_initial`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepControl<T> {
    atol: T,
    rtol: T,
    h_initial: T,
    h_min: T,
    h_max: T,
}

impl<T: Scalar> StepControl<T> {
    /// Checks and keeps the settings: every value finite and > 0, with
    /// `h_min ≤ h_initial ≤ h_max`.
    pub fn new(atol: T, rtol: T, h_initial: T, h_min: T, h_max: T) -> Result<Self, ParameterError> {
        require_positive("atol", to_f64(atol))?;
        require_positive("rtol", to_f64(rtol))?;
        require_positive("h_initial", to_f64(h_initial))?;
        require_positive("h_min", to_f64(h_min))?;
        require_positive("h_max", to_f64(h_max))?;
        if h_min > h_initial {
            return Err(ParameterError::new(
                "h_min",
                to_f64(h_min),
                alloc::format!("<= h_initial = {}", to_f64(h_initial)),
            ));
        }
        if h_initial > h_max {
            return Err(ParameterError::new(
                "h_initial",
                to_f64(h_initial),
                alloc::format!("<= h_max = {}", to_f64(h_max)),
            ));
        }
        Ok(Self {
            atol,
            rtol,
            h_initial,
            h_min,
            h_max,
        })
    }

    /// The absolute tolerance.
    pub fn atol(&self) -> T {
        self.atol
    }
    /// The relative tolerance.
    pub fn rtol(&self) -> T {
        self.rtol
    }
    /// The first step tried.
    pub fn h_initial(&self) -> T {
        self.h_initial
    }
    /// The smallest step allowed.
    pub fn h_min(&self) -> T {
        self.h_min
    }
    /// The largest step allowed.
    pub fn h_max(&self) -> T {
        self.h_max
    }
}

impl<T: Scalar> ToScalar for StepControl<T> {
    type With<U: Scalar> = StepControl<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<StepControl<U>, ParameterError> {
        StepControl::new(
            cast(self.atol),
            cast(self.rtol),
            cast(self.h_initial),
            cast(self.h_min),
            cast(self.h_max),
        )
    }
}

/// One accepted step of an adaptive integrator.
#[derive(Debug, Clone)]
pub struct AcceptedStep<T, S, O> {
    /// Time at the end of the step.
    pub t: T,
    /// State at the end of the step.
    pub state: S,
    /// Signals at the start of the step.
    pub output_at_start: O,
    /// Step size used.
    pub h: T,
}

/// A running integration that advances a [`System`] by accepted steps and
/// counts its work: what [`crate::simulate_with`] drives. The embedded
/// Runge–Kutta steppers ([`crate::EmbeddedStepper`]: Dormand–Prince 5(4),
/// DOP853) implement it, and so can a user's own method.
///
/// A step's first stage is the evaluation at the step's own (t, y); its
/// signals are the row recorded there (`output_at_start`).
///
/// ```
/// use dobc_core::{AcceptedStep, Discard, EvalError, Rate, RunSettings, SimError, Stepper, System, simulate_with};
/// use dobc_core::nalgebra::Vector1;
///
/// /// Explicit Euler with a fixed step (first order).
/// struct Euler { h: f64, evaluations: usize }
/// impl<S: System<f64>> Stepper<f64, S> for Euler {
///     fn advance(&mut self, system: &S, t: f64, y: &S::State, t_max: f64)
///         -> Result<AcceptedStep<f64, S::State, S::Output>, SimError> {
///         use dobc_core::OdeState;
///         let h = self.h.min(t_max - t);
///         let k1 = system.rate(t, y)?;
///         self.evaluations += 1;
///         let mut next = y.clone();
///         next.add_scaled(h, &k1.derivative);
///         let t_next = if h == t_max - t { t_max } else { t + h };
///         Ok(AcceptedStep { t: t_next, state: next, output_at_start: k1.output, h })
///     }
///     fn evaluations(&self) -> usize { self.evaluations }
/// }
///
/// struct Decay;
/// impl System<f64> for Decay {
///     type State = Vector1<f64>;
///     type Output = ();
///     type TimeTerms = ();
///     fn time_terms(&self, _t: f64) {}
///     fn rate(&self, _t: f64, y: &Vector1<f64>) -> Result<Rate<Vector1<f64>, ()>, EvalError> {
///         Ok(Rate { derivative: -y, output: () })
///     }
/// }
/// let settings = RunSettings::rk4(1.0, 1e-3).unwrap(); // horizon and record interval
/// let end = simulate_with(&Decay, Vector1::new(1.0), &settings, Euler { h: 1e-4, evaluations: 0 }, &mut Discard)
///     .unwrap();
/// // Euler's global error is about h t e^{-t} / 2 = 1.8e-5 at t = 1.
/// assert!((end.state[0] - (-1.0f64).exp()).abs() < 2e-5);
/// ```
pub trait Stepper<T: Scalar, S: System<T>> {
    /// Advances from `(t, y)` by one accepted step that does not pass
    /// `t_max`, ending exactly at `t_max` when it reaches it. The caller
    /// passes back the `state` and `t` it was given; a cached first stage
    /// is valid only for that pair.
    fn advance(
        &mut self,
        system: &S,
        t: T,
        y: &S::State,
        t_max: T,
    ) -> Result<AcceptedStep<T, S::State, S::Output>, SimError>;

    /// Right-hand-side evaluations so far (accepted and rejected trials).
    fn evaluations(&self) -> usize;
}
