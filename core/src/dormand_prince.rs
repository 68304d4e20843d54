//! The adaptive Dormand–Prince 5(4) method with error control.

use crate::state::offset;
use crate::step_control::{AcceptedStep, AdaptiveStepper, StepControl};
use crate::{EvalError, OdeState, ParameterError, Rate, Scalar, SimError, System, ToScalar, lit, to_f64};
// The f64 float functions through simba: std's with `std`, libm's without.
use nalgebra::ComplexField;

/// Settings of the Dormand–Prince 5(4) integrator.
///
/// A step is accepted when the embedded 4th-order error estimate `err`
/// satisfies `max_i |err_i| / (atol + rtol·max(|y_i|, |y⁺_i|)) ≤ 1`
/// ([`OdeState::error_ratio`]); the solution carried on is the 5th-order one
/// (local extrapolation). The next step is `h · clamp(0.9·r^(−1/5), 0.2, 5)`.
/// First-same-as-last: the last stage of an accepted step is the first of
/// the next, so an accepted step costs six evaluations.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DormandPrince45<T> {
    control: StepControl<T>,
}

impl<T: Scalar> DormandPrince45<T> {
    /// Creates the settings; every value must be finite and > 0, with
    /// `h_min ≤ h_initial ≤ h_max`.
    pub fn new(atol: T, rtol: T, h_initial: T, h_min: T, h_max: T) -> Result<Self, ParameterError> {
        Ok(Self {
            control: StepControl::new(atol, rtol, h_initial, h_min, h_max)?,
        })
    }

    /// The absolute tolerance.
    pub fn atol(&self) -> T {
        self.control.atol()
    }

    /// The relative tolerance.
    pub fn rtol(&self) -> T {
        self.control.rtol()
    }

    /// The tolerances and step bounds.
    pub fn control(&self) -> &StepControl<T> {
        &self.control
    }

    /// Starts a stepper from these settings.
    pub fn stepper<S: System<T>>(&self) -> DormandPrinceStepper<T, S> {
        DormandPrinceStepper {
            control: self.control,
            h: self.control.h_initial(),
            first: None,
            rejected: 0,
            evaluations: 0,
        }
    }
}

impl<T: Scalar> ToScalar for DormandPrince45<T> {
    type With<U: Scalar> = DormandPrince45<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<DormandPrince45<U>, ParameterError> {
        Ok(DormandPrince45 {
            control: self.control.to_scalar()?,
        })
    }
}

/// The running state of a Dormand–Prince integration: the proposed next step
/// size, the cached first stage (FSAL) and the counters.
#[derive(Debug, Clone)]
pub struct DormandPrinceStepper<T: Scalar, S: System<T>> {
    control: StepControl<T>,
    h: T,
    first: Option<Rate<S::State, S::Output>>,
    rejected: usize,
    evaluations: usize,
}

impl<T: Scalar, S: System<T>> DormandPrinceStepper<T, S> {
    /// Number of rejected trial steps so far.
    pub fn rejected(&self) -> usize {
        self.rejected
    }

    /// Advances from `(t, y)` by one accepted step that does not pass `t_max`
    /// ([`AdaptiveStepper::advance`]).
    pub fn advance(
        &mut self,
        system: &S,
        t: T,
        y: &S::State,
        t_max: T,
    ) -> Result<AcceptedStep<T, S::State, S::Output>, SimError> {
        let first = match self.first.take() {
            Some(rate) => rate,
            None => {
                self.evaluations += 1;
                system.rate(t, y)?
            }
        };
        let s = &self.control;
        loop {
            let remaining = t_max - t;
            let mut h = self.h.min(s.h_max());
            let last = h >= remaining;
            if last {
                h = remaining;
            }
            self.evaluations += 6;
            let (y_next, k7, err) = trial(system, t, y, &first.derivative, h)?;
            let ratio = S::State::error_ratio(&err, y, &y_next, s.atol(), s.rtol());
            let ratio_f = to_f64(ratio);
            if !ratio_f.is_finite() {
                return Err(SimError::NonFiniteState { t: to_f64(t + h) });
            }
            let factor = if ratio_f == 0.0 {
                5.0
            } else {
                (0.9 * ComplexField::powf(ratio_f, -0.2)).clamp(0.2, 5.0)
            };
            if ratio_f <= 1.0 {
                let t_next = if last { t_max } else { t + h };
                if !last {
                    self.h = h * lit::<T>(factor);
                }
                self.first = Some(k7);
                return Ok(AcceptedStep {
                    t: t_next,
                    state: y_next,
                    output_at_start: first.output,
                    h,
                });
            }
            self.rejected += 1;
            self.h = h * lit::<T>(factor);
            if self.h < s.h_min() {
                return Err(SimError::StepSizeTooSmall {
                    t: to_f64(t),
                    h: to_f64(self.h),
                    h_min: to_f64(s.h_min()),
                });
            }
        }
    }
}

impl<T: Scalar, S: System<T>> AdaptiveStepper<T, S> for DormandPrinceStepper<T, S> {
    fn advance(
        &mut self,
        system: &S,
        t: T,
        y: &S::State,
        t_max: T,
    ) -> Result<AcceptedStep<T, S::State, S::Output>, SimError> {
        DormandPrinceStepper::advance(self, system, t, y, t_max)
    }

    fn evaluations(&self) -> usize {
        self.evaluations
    }

    fn rejected(&self) -> usize {
        self.rejected
    }
}

/// One trial step with the Butcher tableau of Dormand & Prince (1980).
///
/// Returns the 5th-order solution, the rate at it (the next step's first
/// stage), and the error estimate with weights `b − b̂` (5th minus embedded
/// 4th order).
#[allow(clippy::type_complexity)]
fn trial<T: Scalar, S: System<T>>(
    system: &S,
    t: T,
    y: &S::State,
    k1: &S::State,
    h: T,
) -> Result<(S::State, Rate<S::State, S::Output>, S::State), EvalError> {
    let c = |v: f64| lit::<T>(v) * h;
    let y2 = offset(y, c(1.0 / 5.0), k1);
    let k2 = system.rate(t + c(1.0 / 5.0), &y2)?.derivative;

    let mut y3 = offset(y, c(3.0 / 40.0), k1);
    y3.add_scaled(c(9.0 / 40.0), &k2);
    let k3 = system.rate(t + c(3.0 / 10.0), &y3)?.derivative;

    let mut y4 = offset(y, c(44.0 / 45.0), k1);
    y4.add_scaled(c(-56.0 / 15.0), &k2);
    y4.add_scaled(c(32.0 / 9.0), &k3);
    let k4 = system.rate(t + c(4.0 / 5.0), &y4)?.derivative;

    let mut y5 = offset(y, c(19372.0 / 6561.0), k1);
    y5.add_scaled(c(-25360.0 / 2187.0), &k2);
    y5.add_scaled(c(64448.0 / 6561.0), &k3);
    y5.add_scaled(c(-212.0 / 729.0), &k4);
    let k5 = system.rate(t + c(8.0 / 9.0), &y5)?.derivative;

    let mut y6 = offset(y, c(9017.0 / 3168.0), k1);
    y6.add_scaled(c(-355.0 / 33.0), &k2);
    y6.add_scaled(c(46732.0 / 5247.0), &k3);
    y6.add_scaled(c(49.0 / 176.0), &k4);
    y6.add_scaled(c(-5103.0 / 18656.0), &k5);
    let k6 = system.rate(t + h, &y6)?.derivative;

    let mut y7 = offset(y, c(35.0 / 384.0), k1);
    y7.add_scaled(c(500.0 / 1113.0), &k3);
    y7.add_scaled(c(125.0 / 192.0), &k4);
    y7.add_scaled(c(-2187.0 / 6784.0), &k5);
    y7.add_scaled(c(11.0 / 84.0), &k6);
    let last = system.rate(t + h, &y7)?;

    let mut err = k1.zeroed();
    err.add_scaled(c(71.0 / 57600.0), k1);
    err.add_scaled(c(-71.0 / 16695.0), &k3);
    err.add_scaled(c(71.0 / 1920.0), &k4);
    err.add_scaled(c(-17253.0 / 339200.0), &k5);
    err.add_scaled(c(22.0 / 525.0), &k6);
    err.add_scaled(c(-1.0 / 40.0), &last.derivative);
    Ok((y7, last, err))
}
