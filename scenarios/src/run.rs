//! Turning a [`ScenarioSpec`] into a typed closed loop and running it.

use crate::build::{N, SpecDisturbance, SpecInputUncertainty, SpecModelError, SpecReference, vector};
use crate::spec_controller::{BuiltController, SpecBaselineController, SpecController};
use crate::spec_observer::SpecObserver;
use crate::spec_plant::SpecPlant;
use crate::summary::Summary;
use crate::{ScenarioError, controllers, observers, spec::*};
use dobc_core::nalgebra::SVector;
use dobc_core::{
    ClosedLoop, Controller, DigitalLoop, DigitalOutput, DigitalState, DisturbanceObserver, Dop853, DormandPrince45,
    GaussianNoise, Integrator, LoopOutput, LoopState, ModelError, NoModelError, Plant, Recorder, Reference,
    RunSettings, SampledSettings, SampledState, Scalar, TruePlant, Truth, lit, simulate, simulate_sampled, to_f64,
};
use dobc_io::{RowSink, column_names, diagnostic_names, fill_row, push_sampled, sampled_column_names};
use dobc_observers::LinearGain;
use dobc_plants::{ArmParameters, Gyro, GyroParameters, InvertedPendulum, PendulumParameters, SingleLinkArm};

/// The truth of a scenario: a built-in plant with the spec's Δf, Δu and d
/// (eqs. 1, 20). For the paper's two plants `P` is [`SpecPlant`] and `Df`
/// [`SpecModelError`]; for the arm (3 states) `P` is
/// [`SingleLinkArm`] and `Df` is [`NoModelError`] (the pendulum's and the
/// gyro's Δf are 2-state models).
pub type SpecTruth<T, P = SpecPlant<T>, Df = SpecModelError<T>> =
    Truth<P, SpecDisturbance<T>, Df, SpecInputUncertainty<T>>;

/// The closed loop a scenario builds in scalar type `T` for any observer
/// but the NDO: plant, observer and controller are chosen at run time
/// ([`SpecPlant`], [`SpecObserver`], and `C`: [`SpecController`],
/// [`SpecBaselineController`](crate::SpecBaselineController),
/// [`SpecStatefulController`](crate::SpecStatefulController),
/// [`SpecAdaptive10`](crate::SpecAdaptive10) or
/// [`SpecAdaptive25`](crate::SpecAdaptive25)). With the NDO the observer is
/// the typed [`dobc_observers::Ndo`] instead (the paper's loops, kept free of
/// the observer's dispatch), but with the laws compared against the
/// paper's ([`SpecBaselineController`](crate::SpecBaselineController),
/// always with `SpecObserver`). So the runner compiles nine loops per
/// scalar type (two observer types × four controller enums, and one for
/// the compared laws), not one per combination. (The arm's loops, of 3 states, are
/// `ClosedLoop<3, SpecTruth<T, SingleLinkArm<T>, NoModelError>, _,
/// SpecChainController<T, 3>, SpecReference<T, 3>>`, with the typed NDO or
/// [`SpecObserver<T, 3>`]: two more per scalar type.)
pub type SpecLoop<T, C = SpecController<T>> = ClosedLoop<N, SpecTruth<T>, SpecObserver<T>, C, SpecReference<T>>;

/// The closed loop a scenario builds, handed to a visitor. For the paper's
/// two plants it is a [`SpecLoop`] (or, with the NDO, the same loop with
/// the typed NDO) of one of the three controller enums, at state size 2;
/// for the arm a loop of state size 3 (see [`SpecLoop`]). The visitor
/// stays generic over the state size and the parts, so that it can rebuild
/// the loop with a typed component (the verifiers put in the typed
/// controller whose claim they check).
pub trait LoopVisitor<T: Scalar> {
    /// What the visit returns.
    type Output;

    /// Receives the closed loop of `NS` states, its initial state and the
    /// run settings.
    fn visit<const NS: usize, P, O, C, R>(
        self,
        closed_loop: ClosedLoop<NS, P, O, C, R>,
        initial: LoopState<T, NS, O::State, C::State>,
        settings: RunSettings<T>,
    ) -> Self::Output
    where
        P: TruePlant<T, NS>,
        O: DisturbanceObserver<T, NS>,
        C: Controller<T, NS>,
        R: Reference<T, NS>;
}

/// A visitor of the loops of the paper's two plants only (state size 2):
/// what needs a 2-state piece of the spec, such as its Δf
/// ([`SpecModelError`]; the Theorem 2 check of `verify`), visits through
/// [`with_paper_loop`]. Every [`LoopVisitor`] is one.
#[cfg_attr(not(feature = "verify"), allow(dead_code))]
pub(crate) trait PaperVisitor<T: Scalar> {
    /// What the visit returns.
    type Output;

    /// The controllers the loop is built for: [`EveryController`], or
    /// fewer, so that the visit is not compiled for loops it refuses.
    type Controllers: ControllerSet;

    /// Receives the closed loop, its initial state and the run settings.
    fn visit_paper<P, O, C, R>(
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

impl<T: Scalar, V: LoopVisitor<T>> PaperVisitor<T> for V {
    type Output = V::Output;
    type Controllers = EveryController;

    fn visit_paper<P, O, C, R>(
        self,
        closed_loop: ClosedLoop<N, P, O, C, R>,
        initial: LoopState<T, N, O::State, C::State>,
        settings: RunSettings<T>,
    ) -> Self::Output
    where
        P: TruePlant<T, N>,
        O: DisturbanceObserver<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        self.visit(closed_loop, initial, settings)
    }
}

/// [`with_closed_loop`] for a [`PaperVisitor`]: the pendulum's and the
/// gyro's loops, with the same checks; another plant is an error naming
/// `plant.kind`.
#[cfg_attr(not(feature = "verify"), allow(dead_code))]
pub(crate) fn with_paper_loop<T: Scalar, V: PaperVisitor<T>>(
    spec: &ScenarioSpec,
    visitor: V,
    what: &str,
) -> Result<V::Output, ScenarioError> {
    let settings = checked_settings::<T>(spec)?;
    match plant::<T>(spec)? {
        BuiltPlant::Paper(plant) => Parts::new(spec, settings, visitor)?.with_paper_plant(plant),
        BuiltPlant::Arm(_) => Err(ScenarioError::invalid(
            "plant.kind",
            format!(
                "\"{}\" has {} states; {what} is for the 2-state plants (pendulum, gyro)",
                spec.plant.kind(),
                spec.plant.state_size()
            ),
        )),
    }
}

/// Builds the scenario's closed loop in scalar type `T`, at its plant's
/// state size ([`PlantSpec::state_size`]: 2 for the pendulum and the gyro,
/// 3 for the arm), and hands it to `visitor`. Every value is checked first;
/// a bad one is an error naming its key (a vector of the wrong length
/// names it too: `x0`, `observer.l`, `controller.c`, …).
pub fn with_closed_loop<T: Scalar, V: LoopVisitor<T>>(
    spec: &ScenarioSpec,
    visitor: V,
) -> Result<V::Output, ScenarioError> {
    let settings = checked_settings::<T>(spec)?;
    match plant::<T>(spec)? {
        BuiltPlant::Paper(plant) => Parts::new(spec, settings, visitor)?.with_paper_plant(plant),
        BuiltPlant::Arm(plant) => Parts::<_, _, 3>::new(spec, settings, visitor)?.with_chain_plant(plant),
    }
}

/// The checks every loop's build starts with, in this order: the run
/// settings (returned), the sampling, and d̂(0).
fn checked_settings<T: Scalar>(spec: &ScenarioSpec) -> Result<RunSettings<T>, ScenarioError> {
    let settings = settings::<T>(spec)?;
    crate::sampled_parts::<T>(spec)?;
    if !spec.d_hat0.is_finite() {
        return Err(ScenarioError::invalid(
            "d_hat0",
            format!("{} is not finite", spec.d_hat0),
        ));
    }
    Ok(settings)
}

/// A built-in plant of the spec, by state size.
enum BuiltPlant<T: Scalar> {
    /// The pendulum or the gyro (2 states).
    Paper(SpecPlant<T>),
    /// The arm (3 states).
    Arm(SingleLinkArm<T>),
}

/// The spec's plant when it is one of the paper's 2-state plants
/// (`None` for another), its parameters checked (an error under `plant`).
pub(crate) fn paper_plant<T: Scalar>(spec: &ScenarioSpec) -> Result<Option<SpecPlant<T>>, ScenarioError> {
    Ok(match plant::<T>(spec)? {
        BuiltPlant::Paper(p) => Some(p),
        BuiltPlant::Arm(_) => None,
    })
}

/// The spec's plant, its parameters checked (an error under `plant`).
fn plant<T: Scalar>(spec: &ScenarioSpec) -> Result<BuiltPlant<T>, ScenarioError> {
    let plant_error = |e| ScenarioError::parameter("plant", e);
    Ok(match spec.plant {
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
            BuiltPlant::Paper(SpecPlant::Pendulum(InvertedPendulum::new(p).map_err(plant_error)?))
        }
        PlantSpec::Gyro { alpha_sq, c1, c2 } => {
            let p = GyroParameters {
                alpha_sq: lit(alpha_sq),
                c1: lit(c1),
                c2: lit(c2),
            };
            BuiltPlant::Paper(SpecPlant::Gyro(Gyro::new(p).map_err(plant_error)?))
        }
        PlantSpec::Arm {
            rotor_inertia,
            link_mass,
            load_mass,
            link_length,
            load_radius,
            viscous_friction,
            inductance,
            resistance,
            back_emf,
            torque_constant,
            gravity,
        } => {
            let p = ArmParameters {
                rotor_inertia: lit(rotor_inertia),
                link_mass: lit(link_mass),
                load_mass: lit(load_mass),
                link_length: lit(link_length),
                load_radius: lit(load_radius),
                viscous_friction: lit(viscous_friction),
                inductance: lit(inductance),
                resistance: lit(resistance),
                back_emf: lit(back_emf),
                torque_constant: lit(torque_constant),
                gravity: lit(gravity),
            };
            BuiltPlant::Arm(SingleLinkArm::new(p).map_err(plant_error)?)
        }
    })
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

/// The pieces carried down from the checks to the loop of `NS` states.
pub(crate) struct Parts<'a, T: Scalar, V, const NS: usize> {
    spec: &'a ScenarioSpec,
    x0: SVector<T, NS>,
    settings: RunSettings<T>,
    visitor: V,
}

impl<'a, T: Scalar, V, const NS: usize> Parts<'a, T, V, NS> {
    /// Reads x(0), naming `x0` when it does not have `NS` entries.
    fn new(spec: &'a ScenarioSpec, settings: RunSettings<T>, visitor: V) -> Result<Self, ScenarioError> {
        Ok(Self {
            spec,
            x0: vector::<T, NS>("x0", &spec.x0)?,
            settings,
            visitor,
        })
    }

    /// The truth of `plant` with the spec's d and Δu, and Δf `model_error`.
    fn truth<P, Df>(&self, plant: P, model_error: Df) -> Result<SpecTruth<T, P, Df>, ScenarioError> {
        let truth = &self.spec.truth;
        Ok(Truth::new(plant, SpecDisturbance::<T>::new(&truth.disturbance)?)
            .with_model_error(model_error)
            .with_input_uncertainty(SpecInputUncertainty::<T>::new(&truth.input_uncertainty)?))
    }
}

impl<T: Scalar, V: LoopVisitor<T>, const NS: usize> Parts<'_, T, V, NS> {
    /// A plant of any state size (the arm): the observers of
    /// [`SpecObserver`] (the NDO typed) and the controllers of
    /// [`SpecChainController`]; Δf must be none (the spec's Δf kinds are
    /// the 2-state plants').
    fn with_chain_plant<P: Plant<T, NS>>(self, plant: P) -> Result<V::Output, ScenarioError> {
        let kind = self.spec.plant.kind();
        let model_error = match &self.spec.truth.model_error {
            ModelErrorSpec::None => NoModelError,
            other => {
                let name = match other {
                    ModelErrorSpec::Pendulum { .. } => "pendulum",
                    _ => "gyro",
                };
                return Err(ScenarioError::invalid(
                    "truth.model_error.kind",
                    format!("\"{name}\" is the {name}'s Delta f, of 2 states; the {kind} plant has {NS}: use \"none\""),
                ));
            }
        };
        let truth = self.truth(plant, model_error)?;
        let observer = observers::spec_observer::<T, NS>(&self.spec.observer)?;
        let reference = SpecReference::<T, NS>::new(&self.spec.reference)?;
        let controller = controllers::chain_controller::<T, NS>(&self.spec.controller, kind)?;
        match observer {
            SpecObserver::Ndo(ndo) => {
                check_observer_gain(ndo.gain(), &self.x0, truth.nominal())?;
                Ok(self.finish(ClosedLoop::new(truth, ndo, controller, reference)))
            }
            other => Ok(self.finish(ClosedLoop::new(truth, other, controller, reference))),
        }
    }

    fn finish<P, Df, O, C>(self, lp: ClosedLoop<NS, SpecTruth<T, P, Df>, O, C, SpecReference<T, NS>>) -> V::Output
    where
        P: Plant<T, NS>,
        Df: ModelError<T, NS>,
        O: DisturbanceObserver<T, NS>,
        C: Controller<T, NS>,
    {
        let initial = lp.initial_state(self.x0, lit(self.spec.d_hat0));
        self.visitor.visit(lp, initial, self.settings)
    }
}

impl<T: Scalar, V: PaperVisitor<T>> Parts<'_, T, V, N> {
    /// The paper's pendulum or gyro: every observer and controller kind.
    fn with_paper_plant(self, plant: SpecPlant<T>) -> Result<V::Output, ScenarioError> {
        let truth = self.truth(plant, SpecModelError::<T>::new(&self.spec.truth.model_error)?)?;
        let observer = observers::spec_observer::<T, N>(&self.spec.observer)?;
        let reference = SpecReference::<T>::new(&self.spec.reference)?;
        // SpecPlant is Copy: `truth` holds its own.
        let controller = controllers::spec_controller::<T>(&self.spec.controller, &plant)?;
        if let SpecObserver::Ndo(ndo) = &observer {
            check_observer_gain(ndo.gain(), &self.x0, truth.nominal())?;
        }
        // The laws compared against the paper's run with the run-time
        // observer, the NDO's too: one loop type for them, not two (the
        // build; their cost per step is no contract).
        let controller = match controller {
            BuiltController::Baseline(c) => return V::Controllers::with_baseline(self, truth, observer, c, reference),
            other => other,
        };
        // The NDO keeps its own loop type with the paper's laws: through
        // `SpecObserver` its dispatch costs the data-driven path 271
        // instructions per RK4 step (docs/performance.md); nine loops per
        // scalar instead of five.
        match observer {
            SpecObserver::Ndo(ndo) => V::Controllers::with_controller(self, truth, ndo, controller, reference),
            other => V::Controllers::with_controller(self, truth, other, controller, reference),
        }
    }

    fn finish_paper<O, C>(self, lp: ClosedLoop<N, SpecTruth<T>, O, C, SpecReference<T>>) -> V::Output
    where
        O: DisturbanceObserver<T, N>,
        C: Controller<T, N>,
    {
        let initial = lp.initial_state(self.x0, lit(self.spec.d_hat0));
        self.visitor.visit_paper(lp, initial, self.settings)
    }
}

/// The controller enums a [`PaperVisitor`]'s loops are built with (see
/// spec_controller.rs): one closed loop per enum in the set, and a
/// controller outside it is an error naming `controller.kind`.
pub(crate) trait ControllerSet {
    /// Builds the loop of `controller` and hands it to the visitor (a
    /// [`BuiltController::Baseline`] goes through
    /// [`ControllerSet::with_baseline`] instead).
    fn with_controller<T: Scalar, V: PaperVisitor<T>, O: DisturbanceObserver<T, N>>(
        parts: Parts<'_, T, V, N>,
        truth: SpecTruth<T>,
        observer: O,
        controller: BuiltController<T>,
        reference: SpecReference<T>,
    ) -> Result<V::Output, ScenarioError>;

    /// Builds the loop of a law compared against the paper's, always with
    /// the run-time observer, and hands it to the visitor.
    fn with_baseline<T: Scalar, V: PaperVisitor<T>>(
        parts: Parts<'_, T, V, N>,
        truth: SpecTruth<T>,
        observer: SpecObserver<T>,
        controller: SpecBaselineController<T>,
        reference: SpecReference<T>,
    ) -> Result<V::Output, ScenarioError>;
}

/// The error of a law outside a visitor's [`ControllerSet`].
fn outside_the_set(what: &str) -> ScenarioError {
    ScenarioError::invalid("controller.kind", format!("the check is for {what}"))
}

/// Every controller enum: what a [`LoopVisitor`] is built for.
pub(crate) struct EveryController;

impl ControllerSet for EveryController {
    fn with_controller<T: Scalar, V: PaperVisitor<T>, O: DisturbanceObserver<T, N>>(
        parts: Parts<'_, T, V, N>,
        truth: SpecTruth<T>,
        observer: O,
        controller: BuiltController<T>,
        reference: SpecReference<T>,
    ) -> Result<V::Output, ScenarioError> {
        Ok(match controller {
            BuiltController::Static(c) => parts.finish_paper(ClosedLoop::new(truth, observer, c, reference)),
            BuiltController::Stateful(c) => parts.finish_paper(ClosedLoop::new(truth, observer, c, reference)),
            BuiltController::Adaptive10(c) => parts.finish_paper(ClosedLoop::new(truth, observer, c, reference)),
            BuiltController::Adaptive25(c) => parts.finish_paper(ClosedLoop::new(truth, observer, c, reference)),
            // Not reached: `with_paper_plant` hands these to `with_baseline`
            // (here they would compile a loop per observer type).
            BuiltController::Baseline(_) => return Err(outside_the_set("the laws of the paper's loops")),
        })
    }

    fn with_baseline<T: Scalar, V: PaperVisitor<T>>(
        parts: Parts<'_, T, V, N>,
        truth: SpecTruth<T>,
        observer: SpecObserver<T>,
        controller: SpecBaselineController<T>,
        reference: SpecReference<T>,
    ) -> Result<V::Output, ScenarioError> {
        Ok(parts.finish_paper(ClosedLoop::new(truth, observer, controller, reference)))
    }
}

/// Eq. (25)'s controllers only (the Theorem 2 check): the loops of the
/// other controllers are not compiled for the visit.
#[cfg_attr(not(feature = "verify"), allow(dead_code))]
pub(crate) struct AdaptiveController;

impl ControllerSet for AdaptiveController {
    fn with_controller<T: Scalar, V: PaperVisitor<T>, O: DisturbanceObserver<T, N>>(
        parts: Parts<'_, T, V, N>,
        truth: SpecTruth<T>,
        observer: O,
        controller: BuiltController<T>,
        reference: SpecReference<T>,
    ) -> Result<V::Output, ScenarioError> {
        match controller {
            BuiltController::Adaptive10(c) => Ok(parts.finish_paper(ClosedLoop::new(truth, observer, c, reference))),
            BuiltController::Adaptive25(c) => Ok(parts.finish_paper(ClosedLoop::new(truth, observer, c, reference))),
            BuiltController::Static(_) | BuiltController::Baseline(_) | BuiltController::Stateful(_) => {
                Err(outside_the_set("eq. (25)'s controller: use \"adaptive\""))
            }
        }
    }

    fn with_baseline<T: Scalar, V: PaperVisitor<T>>(
        _parts: Parts<'_, T, V, N>,
        _truth: SpecTruth<T>,
        _observer: SpecObserver<T>,
        _controller: SpecBaselineController<T>,
        _reference: SpecReference<T>,
    ) -> Result<V::Output, ScenarioError> {
        Err(outside_the_set("eq. (25)'s controller: use \"adaptive\""))
    }
}

/// The NDO needs λ(x) = l(x) g2(x) > 0 (eq. 13); a gain that breaks it at the
/// initial state is refused before the run, naming `observer.l` (elsewhere
/// the loop reports it where it happens).
fn check_observer_gain<T: Scalar, const NS: usize, P: Plant<T, NS>>(
    gain: &LinearGain<T, NS>,
    x0: &SVector<T, NS>,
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
    fn fill<T: Scalar, const NS: usize>(
        &mut self,
        t: T,
        x: &SVector<T, NS>,
        o: &LoopOutput<T, NS>,
        observer: &O::State,
        controller: &C::State,
    ) where
        O: DisturbanceObserver<T, NS>,
        C: Controller<T, NS>,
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

    /// Keeps the summary figures of one evaluated row (inlined into the
    /// loop's step, as the typed recorders are).
    #[inline(always)]
    fn account<T: Scalar, const NS: usize>(&mut self, t: T, x: &SVector<T, NS>, o: &LoopOutput<T, NS>) {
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

impl<T: Scalar, const NS: usize, O: DisturbanceObserver<T, NS>, C: Controller<T, NS>>
    Recorder<T, LoopState<T, NS, O::State, C::State>, LoopOutput<T, NS>> for RowRecorder<'_, O, C>
{
    fn record(&mut self, t: T, s: &LoopState<T, NS, O::State, C::State>, o: &LoopOutput<T, NS>) -> std::io::Result<()> {
        self.fill(t, &s.x, o, &s.observer, &s.controller);
        self.sink.row(&self.values)
    }

    fn observe(&mut self, t: T, s: &LoopState<T, NS, O::State, C::State>, o: &LoopOutput<T, NS>) {
        self.account(t, &s.x, o);
    }
}

/// The state of a sampled-data run of the scenario loop.
type DigitalRunState<T, const NS: usize, O, C> = SampledState<
    SVector<T, NS>,
    DigitalState<T, <O as DisturbanceObserver<T, NS>>::State, <C as Controller<T, NS>>::State>,
>;

/// One row per sample (method §11): the contract columns, the truth's, the
/// components', then [`sampled_column_names`].
impl<T: Scalar, const NS: usize, O: DisturbanceObserver<T, NS>, C: Controller<T, NS>>
    Recorder<T, DigitalRunState<T, NS, O, C>, DigitalOutput<T, NS>> for RowRecorder<'_, O, C>
{
    fn record(&mut self, t: T, s: &DigitalRunState<T, NS, O, C>, o: &DigitalOutput<T, NS>) -> std::io::Result<()> {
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

    fn observe(&mut self, t: T, s: &DigitalRunState<T, NS, O, C>, o: &DigitalOutput<T, NS>) {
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

    fn visit<const NS: usize, P, O, C, R>(
        self,
        lp: ClosedLoop<NS, P, O, C, R>,
        initial: LoopState<T, NS, O::State, C::State>,
        mut settings: RunSettings<T>,
    ) -> Self::Output
    where
        P: TruePlant<T, NS>,
        O: DisturbanceObserver<T, NS>,
        C: Controller<T, NS>,
        R: Reference<T, NS>,
    {
        settings.record_every = self.record_every;
        let sampled = crate::sampled_parts::<T>(self.spec)?;
        let summary = Summary {
            name: self.spec.name.clone(),
            steps: 0,
            t_final: 0.0,
            x_final: Vec::with_capacity(NS),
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
        let mut extra = diagnostic_names::<T, NS, _, _>(&lp.observer, &lp.controller);
        if sampled.is_some() {
            extra.extend(sampled_column_names(NS));
        }
        let names = column_names(NS, &extra);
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

/// Runs `spec` in f64, streaming every `record_every`-th row (and the
/// last) to `sink`.
///
/// Not generic on purpose: the scenario loops are compiled once, in this
/// crate, and every caller links them. (A generic `run` was compiled again,
/// with all its loop types, in each crate that called it: the CLI, the
/// studies and the reproduction each carried their own copy.) In another
/// scalar type: [`run_in`].
pub fn run(spec: &ScenarioSpec, record_every: usize, sink: &mut dyn RowSink) -> Result<Summary, ScenarioError> {
    run_in::<f64>(spec, record_every, sink)
}

/// [`run`] in scalar type `T` (e.g. `f32`, as a microcontroller would run
/// the loop). Generic, so a crate that calls it compiles the loops in `T`
/// itself.
pub fn run_in<T: Scalar>(
    spec: &ScenarioSpec,
    record_every: usize,
    sink: &mut dyn RowSink,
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
        fn visit<const NS: usize, P, O, C, R>(
            self,
            _closed_loop: ClosedLoop<NS, P, O, C, R>,
            _initial: LoopState<f64, NS, O::State, C::State>,
            _settings: RunSettings<f64>,
        ) where
            P: TruePlant<f64, NS>,
            O: DisturbanceObserver<f64, NS>,
            C: Controller<f64, NS>,
            R: Reference<f64, NS>,
        {
        }
    }
    with_closed_loop::<f64, _>(spec, Check)
}
