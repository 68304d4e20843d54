//! The classical fixed-step Runge–Kutta method of order 4.

use crate::state::offset;
use crate::{EvalError, OdeState, Scalar, System, lit};

/// Classical RK4: for `ẏ = F(t, y)` and step `h`,
///
/// ```text
/// k1 = F(t, y)
/// k2 = F(t + h/2, y + h/2 k1)
/// k3 = F(t + h/2, y + h/2 k2)
/// k4 = F(t + h,   y + h k3)
/// y⁺ = y + h/6 (k1 + 2 k2 + 2 k3 + k4)
/// ```
///
/// The system (controller, observer, adaptive laws included) is evaluated at
/// all four stages: the continuous-time closed loop of [method §7](crate::method#7-canonical-scenarios). A step works on
/// stack values only; nothing is allocated.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Rk4;

impl Rk4 {
    /// One step of size `h` from `(t, y)`.
    ///
    /// Returns the new state and the signals of the first stage (the output at
    /// `(t, y)` itself). A stage that cannot be evaluated ends the step with
    /// that stage's error.
    pub fn step<T: Scalar, S: System<T>>(
        &self,
        system: &S,
        t: T,
        y: &S::State,
        h: T,
    ) -> Result<(S::State, S::Output), EvalError> {
        let first = system.rate(t, y)?;
        let next = self.step_from(system, t, y, &first.derivative, h)?;
        Ok((next, first.output))
    }

    /// One step of size `h` from `(t, y)` whose first stage `k1 = F(t, y)`
    /// the caller has already evaluated (to record its signals).
    #[inline(always)]
    pub fn step_from<T: Scalar, S: System<T>>(
        &self,
        system: &S,
        t: T,
        y: &S::State,
        k1: &S::State,
        h: T,
    ) -> Result<S::State, EvalError> {
        let end = system.time_terms(t + h);
        self.step_from_to(system, t, y, k1, h, &end)
    }

    /// [`Rk4::step_from`] with the terms of t alone at the step's end,
    /// `end = system.time_terms(t + h)`, evaluated by the caller (who can
    /// hand them on to the next step's first stage, at the same time). The
    /// two stages at t + h/2 share one [`System::time_terms`]; so every
    /// step evaluates them twice (at t + h/2 and t + h) instead of at each
    /// of its four stages.
    #[inline(always)]
    pub fn step_from_to<T: Scalar, S: System<T>>(
        &self,
        system: &S,
        t: T,
        y: &S::State,
        k1: &S::State,
        h: T,
        end: &S::TimeTerms,
    ) -> Result<S::State, EvalError> {
        let half = h * lit::<T>(0.5);
        let mid_t = t + half;
        let mid = system.time_terms(mid_t);
        let k2 = system.rate_at(mid_t, &mid, &offset(y, half, k1))?.derivative;
        let k3 = system.rate_at(mid_t, &mid, &offset(y, half, &k2))?.derivative;
        let k4 = system.rate_at(t + h, end, &offset(y, h, &k3))?.derivative;
        Ok(combine(y, h, k1, &k2, &k3, &k4))
    }
}

/// One classical RK4 step of size `h` from `(t, y)` for a vector field given
/// as a closure: the step a component uses to advance its own ODE over a
/// sample with its inputs held (the provided
/// [`crate::DisturbanceObserver::sampled_update`] and
/// [`crate::Controller::sampled_update`]). `k1` is `rate(t, y)`, already
/// evaluated by the caller or not (`None`).
pub fn rk4_step_with<T: Scalar, S: OdeState<T>>(
    t: T,
    h: T,
    y: &S,
    k1: Option<&S>,
    rate: impl Fn(T, &S) -> Result<S, EvalError>,
) -> Result<S, EvalError> {
    let half = h * lit::<T>(0.5);
    let first;
    let k1 = match k1 {
        Some(k) => k,
        None => {
            first = rate(t, y)?;
            &first
        }
    };
    let k2 = rate(t + half, &offset(y, half, k1))?;
    let k3 = rate(t + half, &offset(y, half, &k2))?;
    let k4 = rate(t + h, &offset(y, h, &k3))?;
    Ok(combine(y, h, k1, &k2, &k3, &k4))
}

/// y + h/6 (k1 + 2 k2 + 2 k3 + k4), in the order the records are made
/// with: y + (h/6) k1 + (h/3) k2 + (h/3) k3 + (h/6) k4.
#[inline(always)]
fn combine<T: Scalar, S: OdeState<T>>(y: &S, h: T, k1: &S, k2: &S, k3: &S, k4: &S) -> S {
    let sixth = h / lit::<T>(6.0);
    let third = h / lit::<T>(3.0);
    let mut next = y.clone();
    next.add_scaled(sixth, k1);
    next.add_scaled(third, k2);
    next.add_scaled(third, k3);
    next.add_scaled(sixth, k4);
    next
}
