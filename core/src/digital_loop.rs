//! The closed loop as it runs on a digital controller: sampled measurement,
//! observer and controller evaluated once a sample, u held in between
//! through an actuator with limits (method §11).

use crate::kernel::{StagePoint, StageTime, evaluate_stage, name_the_terms};
use crate::{
    Actuator, ClosedLoop, Controller, DisturbanceObserver, EvalError, GaussianNoise, LoopOutput, Measurement,
    ParameterError, Plant, Reference, Sample, SampledState, SampledSystem, Scalar, ToScalar, TruePlant, VectorFields,
};
use nalgebra::SVector;

/// What the digital controller keeps from one sample to the next.
#[derive(Debug, Clone, PartialEq)]
pub struct DigitalState<T, OS, CS> {
    /// The observer state (z for the NDO), advanced once a sample by
    /// [`DisturbanceObserver::sampled_update`].
    pub observer: OS,
    /// The controller state (adaptive estimates), advanced once a sample by
    /// [`Controller::sampled_update`].
    pub controller: CS,
    /// The actuator's last output (the memory of its rate limit; 0 at the
    /// start: the actuator starts at rest).
    pub last_output: T,
    /// With one sample of delay, the output computed at the last sample,
    /// applied at this one (0 at the start).
    pub queued: T,
    /// The measurement noise source.
    pub noise: GaussianNoise,
}

/// The signals of one sample (its row of the record).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DigitalOutput<T: Scalar, const N: usize> {
    /// The contract signals: x_ref(t_k); u the value held over
    /// [t_k, t_{k+1}); d, Δf, g1Δu and D the truth's at the true x(t_k);
    /// d̂, λ and σ as the controller computed them, from the measured x.
    pub signals: LoopOutput<T, N>,
    /// The controller's command u_c at t_k, before the actuator.
    pub u_command: T,
    /// The measured x at t_k.
    pub x_measured: SVector<T, N>,
}

/// A [`ClosedLoop`] run as a digital controller with sample period Ts
/// (method §11). At each sample t_k:
///
/// 1. the state is measured: x_m = [`Measurement::measure`]`(x(t_k))`;
/// 2. the observer's estimate d̂_k at x_m, the reference at t_k and the
///    controller's command u_c (eq. 14 or 25) at x_m;
/// 3. the actuator's output u_k = [`Actuator::apply`]`(u_c)`; the held u
///    over [t_k, t_{k+1}) is u_k, or u_{k−1} with one sample of delay;
/// 4. observer and controller states advance to t_{k+1} by their
///    [`DisturbanceObserver::sampled_update`] (measured x and held u) and
///    [`Controller::sampled_update`] (the sample's input held).
///
/// Between samples the true plant (eq. 20) is integrated with the held u.
/// The observer is given the applied u: the limits and the delay are the
/// controller's own, so it knows what the actuator does, and the clipped
/// part of a command is not mistaken for a disturbance.
#[derive(Debug, Clone, Copy)]
pub struct DigitalLoop<T, const N: usize, P, O, C, R> {
    /// The continuous-time loop whose parts are sampled.
    pub closed_loop: ClosedLoop<N, P, O, C, R>,
    /// The actuator's limits.
    pub actuator: Actuator<T>,
    /// Noise and quantisation of the measured x.
    pub measurement: Measurement<T>,
    /// One sample of delay between measurement and actuation.
    pub delay: bool,
    /// The seed of the measurement noise.
    pub seed: u64,
}

impl<T: Scalar, const N: usize, P, O, C, R> DigitalLoop<T, N, P, O, C, R> {
    /// `closed_loop` with an ideal actuator, exact measurement, no delay.
    pub fn new(closed_loop: ClosedLoop<N, P, O, C, R>) -> Self {
        Self {
            closed_loop,
            actuator: Actuator::ideal(),
            measurement: Measurement::exact(),
            delay: false,
            seed: 0,
        }
    }

    /// With actuator limits.
    pub fn with_actuator(self, actuator: Actuator<T>) -> Self {
        Self { actuator, ..self }
    }

    /// With measurement noise (seeded) and quantisation.
    pub fn with_measurement(self, measurement: Measurement<T>, seed: u64) -> Self {
        Self {
            measurement,
            seed,
            ..self
        }
    }

    /// With (`true`) or without one sample of delay.
    pub fn with_delay(self, delay: bool) -> Self {
        Self { delay, ..self }
    }

    /// The state at t = 0 for plant state `x0` and initial estimate `d_hat0`
    /// (the observer and controller states of
    /// [`ClosedLoop::initial_state`], the actuator at rest).
    pub fn initial_state(
        &self,
        x0: SVector<T, N>,
        d_hat0: T,
    ) -> SampledState<SVector<T, N>, DigitalState<T, O::State, C::State>>
    where
        O: DisturbanceObserver<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        let s = self.closed_loop.initial_state(x0, d_hat0);
        SampledState {
            continuous: s.x,
            discrete: DigitalState {
                observer: s.observer,
                controller: s.controller,
                last_output: T::zero(),
                queued: T::zero(),
                noise: GaussianNoise::new(self.seed),
            },
        }
    }
}

impl<T, const N: usize, P, O, C, R> SampledSystem<T> for DigitalLoop<T, N, P, O, C, R>
where
    T: Scalar,
    P: TruePlant<T, N>,
    O: DisturbanceObserver<T, N>,
    C: Controller<T, N>,
    R: Reference<T, N>,
{
    type Continuous = SVector<T, N>;
    type Discrete = DigitalState<T, O::State, C::State>;
    type Hold = T;
    type Output = DigitalOutput<T, N>;

    fn sample(
        &self,
        t: T,
        period: T,
        x: &SVector<T, N>,
        q: &Self::Discrete,
    ) -> Result<crate::SampleOf<T, Self>, EvalError> {
        let lp = &self.closed_loop;
        let mut noise = q.noise.clone();
        let x_m = self.measurement.measure(x, &mut noise);
        let time = StageTime::new(&lp.plant, &lp.reference, t);
        let point = StagePoint {
            time: &time,
            seen: &x_m,
            // Exact measurement gives x_m = x, and the terms at x_m serve
            // the truth.
            truth_at: if self.measurement.is_exact() { None } else { Some(x) },
            observer: &q.observer,
            controller: &q.controller,
        };
        // The actuator's output u_k, and the held u: u_k, or u_{k−1} with
        // one sample of delay.
        let actuate = |u: T| {
            if !u.is_finite() {
                return Err(EvalError::non_finite_model("u", t, &x_m));
            }
            let limited = self.actuator.apply(u, q.last_output, period);
            Ok((if self.delay { q.queued } else { limited }, limited))
        };
        let stage = evaluate_stage(&lp.plant, &lp.observer, &lp.controller, point, actuate)?;
        let named = |e: EvalError| name_the_terms(e, stage.terms.clone(), t, x_m);
        let observer = lp
            .observer
            .sampled_update(t, period, &x_m, &stage.terms, &q.observer, stage.applied)
            .map_err(named)?;
        let controller = lp
            .controller
            .sampled_update(&stage.input(t, &x_m), &q.controller, &stage.action.state_rate, period)
            .map_err(named)?;
        Ok(Sample {
            hold: stage.applied,
            next: DigitalState {
                observer,
                controller,
                last_output: stage.actuation,
                queued: stage.actuation,
                noise,
            },
            output: DigitalOutput {
                signals: stage.output(),
                u_command: stage.action.u,
                x_measured: x_m,
            },
        })
    }

    #[inline(always)]
    fn rate(&self, t: T, x: &SVector<T, N>, u: &T) -> Result<SVector<T, N>, EvalError> {
        let plant = &self.closed_loop.plant;
        let terms = plant.nominal().terms(x);
        let x_dot = plant.rate(t, x, &terms, *u).x_dot;
        if !x_dot.iter().all(|v| v.is_finite()) {
            let what = if terms.is_finite() { "true x_dot" } else { "f, g1, g2" };
            return Err(EvalError::non_finite_model(what, t, x));
        }
        Ok(x_dot)
    }
}

impl<T: Scalar, const N: usize, P: ToScalar, O: ToScalar, C: ToScalar, R: ToScalar> ToScalar
    for DigitalLoop<T, N, P, O, C, R>
{
    type With<U: Scalar> = DigitalLoop<U, N, P::With<U>, O::With<U>, C::With<U>, R::With<U>>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        Ok(DigitalLoop {
            closed_loop: self.closed_loop.to_scalar()?,
            actuator: self.actuator.to_scalar()?,
            measurement: self.measurement.to_scalar()?,
            delay: self.delay,
            seed: self.seed,
        })
    }
}
