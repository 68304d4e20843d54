//! Turning a [`ScenarioSpec`] into a typed closed loop and running it.

use crate::build::{N, SpecDisturbance, SpecInputUncertainty, SpecModelError, SpecReference, vector};
use crate::spec_controller::{BuiltController, SpecController};
use crate::spec_observer::SpecObserver;
use crate::spec_plant::SpecPlant;
use crate::summary::Summary;
use crate::{ScenarioError, controllers, observers, spec::*};
use dobc_core::nalgebra::SVector;
use dobc_core::{
    ClosedLoop, Controller, DigitalLoop, DigitalOutput, DigitalState, DisturbanceObserver, Dop853, DormandPrince45,
    GaussianNoise, Integrator, LoopOutput, LoopState, Plant, Recorder, Reference, RunSettings, SampledSettings,
    SampledState, Scalar, TruePlant, Truth, lit, simulate, simulate_sampled, to_f64,
};
use dobc_io::{RowSink, column_names, diagnostic_names, fill_row, push_sampled, sampled_column_names};
use dobc_observers::LinearGain;
use dobc_plants::{Gyro, GyroParameters, InvertedPendulum, PendulumParameters};

/// The truth of a scenario: a built-in plant with the spec's Δf, Δu and d
/// (eqs. 1, 20).
pub type SpecTruth<T> = Truth<SpecPlant<T>, SpecDisturbance<T>, SpecModelError<T>, SpecInputUncertainty<T>>;

/// The closed loop a scenario builds in scalar type `T` for any observer
/// but the NDO: plant, observer and controller are chosen at run time
/// ([`SpecPlant`], [`SpecObserver`], and `C`: [`SpecController`],
/// [`SpecAdaptive10`](crate::SpecAdaptive10) or
/// [`SpecAdaptive25`](crate::SpecAdaptive25)). With the NDO the observer is
/// the typed [`dobc_observers::Ndo`] instead (the paper's loops, kept free of
/// the observer's dispatch). So the runner compiles six loops per scalar
/// type (two observer types × one per controller enum, by state size), not
/// one per combination.
pub type SpecLoop<T, C = SpecController<T>> = ClosedLoop<N, SpecTruth<T>, SpecObserver<T>, C, SpecReference<T>>;

/// The closed loop a scenario builds, handed to a visitor. It is a
/// [`SpecLoop`] (or, with the NDO, the same loop with the typed NDO) of one of the three controller enums; the visitor stays generic over the parts so that it can
/// rebuild the loop with a typed component (the verifiers put in the
/// typed controller whose claim they check).
pub trait LoopVisitor<T: Scalar> {
    /// What the visit returns.
    type Output;

    /// Receives the closed loop, its initial state and the run settings.
    fn visit<P, O, C, R>(
        self,
        closed_loop: ClosedLoop<N, P, O, C, R>,
        initial: LoopState<T, N, O::State, C::State>,
        settings: RunSettings<T>,
    ) -> Self::Output
    where
        P: TruePlant<T, N>,
        O: DisturbanceObserver<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>;
}

/// Builds the scenario's closed loop in scalar type `T` and hands it to
/// `visitor`. Every value is checked first; a bad one is an error naming its
/// key.
pub fn with_closed_loop<T: Scalar, V: LoopVisitor<T>>(
    spec: &ScenarioSpec,
    visitor: V,
) -> Result<V::Output, ScenarioError> {
    let settings = settings::<T>(spec)?;
    crate::sampled_parts::<T>(spec)?;
    let x0 = vector::<T>("x0", &spec.x0)?;
    if !spec.d_hat0.is_finite() {
        return Err(ScenarioError::invalid(
            "d_hat0",
            format!("{} is not finite", spec.d_hat0),
        ));
    }
    let parts = Parts {
        spec,
        x0,
        settings,
        visitor,
    };
    match spec.plant {
        PlantSpec::Pendulum {
            gravity,
            cart_mass,
            pole_mass,
            half_length,
        } => {
            let p = PendulumParameters {
                gravity: lit(gravity),
                cart_mass: lit(cart_mass),
                pole_mass: lit(pole_mass),
                half_length: lit(half_length),
            };
            parts.with_plant(SpecPlant::Pendulum(
                InvertedPendulum::new(p).map_err(|e| ScenarioError::parameter("plant", e))?,
            ))
        }
        PlantSpec::Gyro { alpha_sq, c1, c2 } => {
            let p = GyroParameters {
                alpha_sq: lit(alpha_sq),
                c1: lit(c1),
                c2: lit(c2),
            };
            parts.with_plant(SpecPlant::Gyro(
                Gyro::new(p).map_err(|e| ScenarioError::parameter("plant", e))?,
            ))
        }
    }
}

fn settings<T: Scalar>(spec: &ScenarioSpec) -> Result<RunSettings<T>, ScenarioError> {
    let integrator = match spec.integrator {
        IntegratorSpec::Rk4 { dt } => Integrator::Rk4 { h: lit(dt) },
        IntegratorSpec::DormandPrince45 {
            atol,
            rtol,
            h_initial,
            h_min,
            h_max,
        } => Integrator::DormandPrince45(
            DormandPrince45::new(lit(atol), lit(rtol), lit(h_initial), lit(h_min), lit(h_max))
                .map_err(|e| ScenarioError::parameter("integrator", e))?,
        ),
        IntegratorSpec::Dop853 {
            atol,
            rtol,
            h_initial,
            h_min,
            h_max,
        } => Integrator::Dop853(
            Dop853::new(lit(atol), lit(rtol), lit(h_initial), lit(h_min), lit(h_max))
                .map_err(|e| ScenarioError::parameter("integrator", e))?,
        ),
    };
    let s = RunSettings {
        t0: T::zero(),
        t_end: lit(spec.t_end),
        integrator,
        record_every: 1,
    };
    s.validate().map_err(|e| match e.name.as_str() {
        "t_end" => ScenarioError::invalid("t_end", format!("{} must be {}", e.value, e.bound)),
        _ => ScenarioError::parameter("integrator", e),
    })?;
    Ok(s)
}

/// The pieces carried down from the checks to the loop.
struct Parts<'a, T: Scalar, V> {
    spec: &'a ScenarioSpec,
    x0: SVector<T, N>,
    settings: RunSettings<T>,
    visitor: V,
}

impl<T: Scalar, V: LoopVisitor<T>> Parts<'_, T, V> {
    fn with_plant(self, plant: SpecPlant<T>) -> Result<V::Output, ScenarioError> {
        let truth = &self.spec.truth;
        let truth = Truth::new(plant, SpecDisturbance::<T>::new(&truth.disturbance)?)
            .with_model_error(SpecModelError::<T>::new(&truth.model_error)?)
            .with_input_uncertainty(SpecInputUncertainty::<T>::new(&truth.input_uncertainty)?);
        let observer = observers::spec_observer::<T>(&self.spec.observer)?;
        let reference = SpecReference::<T>::new(&self.spec.reference)?;
        let controller = controllers::spec_controller::<T>(&self.spec.controller)?;
        // The NDO keeps its own loop type: through `SpecObserver` its
        // dispatch costs the data-driven path 271 instructions per RK4 step
        // (docs/performance.md); six loops per scalar instead of three.
        match observer {
            SpecObserver::Ndo(ndo) => {
                check_observer_gain(ndo.gain(), &self.x0, truth.nominal())?;
                Ok(self.with_controller(truth, ndo, controller, reference))
            }
            other => Ok(self.with_controller(truth, other, controller, reference)),
        }
    }

    /// One closed loop per controller enum (see spec_controller.rs).
    fn with_controller<O: DisturbanceObserver<T, N>>(
        self,
        truth: SpecTruth<T>,
        observer: O,
        controller: BuiltController<T>,
        reference: SpecReference<T>,
    ) -> V::Output {
        match controller {
            BuiltController::Small(c) => self.finish(ClosedLoop::new(truth, observer, c, reference)),
            BuiltController::Adaptive10(c) => self.finish(ClosedLoop::new(truth, observer, c, reference)),
            BuiltController::Adaptive25(c) => self.finish(ClosedLoop::new(truth, observer, c, reference)),
        }
    }

    fn finish<O: DisturbanceObserver<T, N>, C: Controller<T, N>>(
        self,
        lp: ClosedLoop<N, SpecTruth<T>, O, C, SpecReference<T>>,
    ) -> V::Output {
        let initial = lp.initial_state(self.x0, lit(self.spec.d_hat0));
        self.visitor.visit(lp, initial, self.settings)
    }
}

/// The NDO needs λ(x) = l(x) g2(x) > 0 (eq. 13); a gain that breaks it at the
/// initial state is refused before the run, naming `observer.l` (elsewhere
/// the loop reports it where it happens).
fn check_observer_gain<T: Scalar, P: Plant<T, N>>(
    gain: &LinearGain<T, N>,
    x0: &SVector<T, N>,
    plant: &P,
) -> Result<(), ScenarioError> {
    use dobc_observers::ObserverGain;
    let lambda = to_f64(gain.lambda(x0, &plant.terms(x0)));
    if lambda.is_finite() && lambda > 0.0 {
        Ok(())
    } else {
        Err(ScenarioError::invalid(
            "observer.l",
            format!(
                "{:?} gives lambda(x0) = l . g2(x0) = {lambda}, which must be finite and > 0 (eq. 13)",
                gain.coefficients().iter().map(|v| to_f64(*v)).collect::<Vec<_>>()
            ),
        ))
    }
}

/// Streams rows to a [`RowSink`] and keeps the [`Summary`] figures.
///
/// The sink is a trait object: one row per recorded step goes through one
/// indirect call, and the closed loops are compiled once per scalar type
/// instead of once per sink type (the build cost of the runner grows with
/// plants × observers × controllers; the sinks no longer multiply it).
struct RowRecorder<'a, O, C> {
    observer: &'a O,
    controller: &'a C,
    sink: &'a mut dyn RowSink,
    values: Vec<Option<f64>>,
    summary: Summary,
}

impl<O, C> RowRecorder<'_, O, C> {
    /// Fills the row's values up to the component diagnostics.
    fn fill<T: Scalar>(
        &mut self,
        t: T,
        x: &SVector<T, N>,
        o: &LoopOutput<T, N>,
        observer: &O::State,
        controller: &C::State,
    ) where
        O: DisturbanceObserver<T, N>,
        C: Controller<T, N>,
    {
        fill_row(
            &mut self.values,
            t,
            x,
            o,
            self.observer,
            observer,
            self.controller,
            controller,
        );
    }

    /// Keeps the summary figures of one evaluated row.
    fn account<T: Scalar>(&mut self, t: T, x: &SVector<T, N>, o: &LoopOutput<T, N>) {
        let sm = &mut self.summary;
        sm.steps += 1;
        sm.t_final = to_f64(t);
        // The last x by copy into the buffer, sized on the first step: no
        // allocation and no iterator chain per step.
        match <&mut [f64; N]>::try_from(sm.x_final.as_mut_slice()) {
            Ok(last) => *last = std::array::from_fn(|i| to_f64(x[i])),
            Err(_) => {
                sm.x_final.clear();
                sm.x_final.extend(x.iter().map(|x| to_f64(*x)));
            }
        }
        sm.final_error = to_f64((x - o.x_ref).norm());
        // One compare: |u| is never below 0 and a NaN one is skipped, as
        // `f64::max` skips it.
        let u = to_f64(o.u).abs();
        if u > sm.max_abs_u {
            sm.max_abs_u = u;
        }
    }
}

impl<T: Scalar, O: DisturbanceObserver<T, N>, C: Controller<T, N>>
    Recorder<T, LoopState<T, N, O::State, C::State>, LoopOutput<T, N>> for RowRecorder<'_, O, C>
{
    fn record(&mut self, t: T, s: &LoopState<T, N, O::State, C::State>, o: &LoopOutput<T, N>) -> std::io::Result<()> {
        self.fill(t, &s.x, o, &s.observer, &s.controller);
        self.sink.row(&self.values)
    }

    fn observe(&mut self, t: T, s: &LoopState<T, N, O::State, C::State>, o: &LoopOutput<T, N>) {
        self.account(t, &s.x, o);
    }
}

/// The state of a sampled-data run of the scenario loop.
type DigitalRunState<T, O, C> = SampledState<
    SVector<T, N>,
    DigitalState<T, <O as DisturbanceObserver<T, N>>::State, <C as Controller<T, N>>::State>,
>;

/// One row per sample (method §11): the contract columns, the truth's, the
/// components', then [`sampled_column_names`].
impl<T: Scalar, O: DisturbanceObserver<T, N>, C: Controller<T, N>>
    Recorder<T, DigitalRunState<T, O, C>, DigitalOutput<T, N>> for RowRecorder<'_, O, C>
{
    fn record(&mut self, t: T, s: &DigitalRunState<T, O, C>, o: &DigitalOutput<T, N>) -> std::io::Result<()> {
        self.fill(
            t,
            &s.continuous,
            &o.signals,
            &s.discrete.observer,
            &s.discrete.controller,
        );
        push_sampled(&mut self.values, o);
        self.sink.row(&self.values)
    }

    fn observe(&mut self, t: T, s: &DigitalRunState<T, O, C>, o: &DigitalOutput<T, N>) {
        self.account(t, &s.continuous, &o.signals);
    }
}

struct RunVisitor<'a> {
    spec: &'a ScenarioSpec,
    record_every: usize,
    sink: &'a mut dyn RowSink,
}

impl<T: Scalar> LoopVisitor<T> for RunVisitor<'_> {
    type Output = Result<Summary, ScenarioError>;

    fn visit<P, O, C, R>(
        self,
        lp: ClosedLoop<N, P, O, C, R>,
        initial: LoopState<T, N, O::State, C::State>,
        mut settings: RunSettings<T>,
    ) -> Self::Output
    where
        P: TruePlant<T, N>,
        O: DisturbanceObserver<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        settings.record_every = self.record_every;
        let sampled = crate::sampled_parts::<T>(self.spec)?;
        let summary = Summary {
            name: self.spec.name.clone(),
            steps: 0,
            t_final: 0.0,
            x_final: Vec::with_capacity(N),
            final_error: f64::NAN,
            max_abs_u: 0.0,
            evaluations: None,
            elapsed: std::time::Duration::ZERO,
        };
        // The digital loop owns the parts (without sampling it is not run).
        let mut digital = DigitalLoop::new(lp);
        if let Some(parts) = &sampled {
            digital = digital
                .with_actuator(parts.actuator)
                .with_measurement(parts.measurement, parts.seed)
                .with_delay(parts.delay);
        }
        let lp = &digital.closed_loop;
        let mut extra = diagnostic_names::<T, N, _, _>(&lp.observer, &lp.controller);
        if sampled.is_some() {
            extra.extend(sampled_column_names(N));
        }
        let names = column_names(N, &extra);
        if let Err(e) = self.sink.columns(&names) {
            return Err(ScenarioError::run(e.into(), summary));
        }
        let mut rec = RowRecorder {
            observer: &lp.observer,
            controller: &lp.controller,
            sink: self.sink,
            values: Vec::with_capacity(names.len()),
            summary,
        };
        let start = std::time::Instant::now();
        let result = match sampled {
            None => simulate(lp, initial, &settings, &mut rec).map(|end| end.evaluations),
            Some(parts) => {
                let y0 = SampledState {
                    continuous: initial.x,
                    discrete: DigitalState {
                        observer: initial.observer,
                        controller: initial.controller,
                        last_output: T::zero(),
                        queued: T::zero(),
                        noise: GaussianNoise::new(parts.seed),
                    },
                };
                let sampled_settings = SampledSettings {
                    run: settings,
                    period: parts.period,
                };
                simulate_sampled(&digital, y0, &sampled_settings, &mut rec).map(|end| end.evaluations)
            }
        };
        rec.summary.elapsed = start.elapsed();
        match result {
            Ok(evaluations) => {
                rec.summary.evaluations = Some(evaluations);
                Ok(rec.summary)
            }
            Err(error) => Err(ScenarioError::run(error, rec.summary)),
        }
    }
}

/// Runs `spec` in scalar type `T`, streaming every `record_every`-th row
/// (and the last) to `sink`.
pub fn run<T: Scalar, K: RowSink>(
    spec: &ScenarioSpec,
    record_every: usize,
    sink: &mut K,
) -> Result<Summary, ScenarioError> {
    if record_every == 0 {
        return Err(ScenarioError::invalid("record_every", "0 must be >= 1"));
    }
    with_closed_loop::<T, _>(
        spec,
        RunVisitor {
            spec,
            record_every,
            sink,
        },
    )?
}

/// Checks every value of `spec` as [`run`] would (building the closed loop),
/// without running it.
pub fn validate(spec: &ScenarioSpec) -> Result<(), ScenarioError> {
    struct Check;
    impl LoopVisitor<f64> for Check {
        type Output = ();
        fn visit<P, O, C, R>(
            self,
            _closed_loop: ClosedLoop<N, P, O, C, R>,
            _initial: LoopState<f64, N, O::State, C::State>,
            _settings: RunSettings<f64>,
        ) where
            P: TruePlant<f64, N>,
            O: DisturbanceObserver<f64, N>,
            C: Controller<f64, N>,
            R: Reference<f64, N>,
        {
        }
    }
    with_closed_loop::<f64, _>(spec, Check)
}
