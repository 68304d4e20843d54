//! The closed loop: true plant, observer, controller and reference as one ODE.

use crate::kernel::{StagePoint, StageTime, evaluate_stage, name_the_terms};
use crate::{
    Controller, DisturbanceObserver, EvalError, LoopOutput, OdeState, Rate, Reference, Scalar, System, TruePlant,
    VectorFields,
};
use crate::{ParameterError, ToScalar};
use nalgebra::SVector;

/// The state of the whole closed loop: plant state, observer state and the
/// controller's adaptive state, integrated together (method §7).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopState<T: Scalar, const N: usize, O, C> {
    /// Plant state x.
    pub x: SVector<T, N>,
    /// Observer state (z for the NDO).
    pub observer: O,
    /// Controller state (adaptive estimates).
    pub controller: C,
}

impl<T: Scalar, const N: usize, O: OdeState<T>, C: OdeState<T>> OdeState<T> for LoopState<T, N, O, C> {
    #[inline]
    fn add_scaled(&mut self, a: T, other: &Self) {
        self.x.add_scaled(a, &other.x);
        self.observer.add_scaled(a, &other.observer);
        self.controller.add_scaled(a, &other.controller);
    }
    #[inline]
    fn zeroed(&self) -> Self {
        Self {
            x: SVector::zeros(),
            observer: self.observer.zeroed(),
            controller: self.controller.zeroed(),
        }
    }
    fn error_ratio(err: &Self, y0: &Self, y1: &Self, atol: T, rtol: T) -> T {
        let a = SVector::<T, N>::error_ratio(&err.x, &y0.x, &y1.x, atol, rtol);
        let b = O::error_ratio(&err.observer, &y0.observer, &y1.observer, atol, rtol);
        let c = C::error_ratio(&err.controller, &y0.controller, &y1.controller, atol, rtol);
        a.max(b).max(c)
    }
    #[inline]
    fn is_finite(&self) -> bool {
        self.x.is_finite() && self.observer.is_finite() && self.controller.is_finite()
    }
    #[inline]
    fn dim(&self) -> usize {
        N + self.observer.dim() + self.controller.dim()
    }
    fn for_each_component(&self, f: &mut dyn FnMut(T)) {
        self.x.for_each_component(f);
        self.observer.for_each_component(f);
        self.controller.for_each_component(f);
    }
    fn component_mut(&mut self, index: usize) -> Option<&mut T> {
        let o = self.observer.dim();
        if index < N {
            self.x.component_mut(index)
        } else if index < N + o {
            self.observer.component_mut(index - N)
        } else {
            self.controller.component_mut(index - N - o)
        }
    }
}

/// Plant, observer, controller and reference wired as one continuous-time
/// system. At every evaluation (every integrator stage) the loop kernel
/// ([`crate::evaluate_stage`]) evaluates the nominal terms, the reference
/// and the truth's exogenous part, the observer's estimate d̂, λ, the
/// controller's u, σ and adaptive rates, and the true ẋ for the commanded
/// u, all at the true x; then the observer's ż for that u.
///
/// Every check (λ > 0, control authority, a finite u and ẋ) is one or two
/// comparisons on the hot path; the diagnosis of what failed runs only on
/// the error path.
///
/// The simulator owns the [`LoopState`]; this value never changes.
///
/// `N` is the plant's state dimension.
#[derive(Debug, Clone, Copy)]
pub struct ClosedLoop<const N: usize, P, O, C, R> {
    /// The simulated truth (its nominal model is what O and C see).
    pub plant: P,
    /// The disturbance observer.
    pub observer: O,
    /// The controller.
    pub controller: C,
    /// The reference trajectory.
    pub reference: R,
}

impl<const N: usize, P, O, C, R> ClosedLoop<N, P, O, C, R> {
    /// Wires the four parts.
    pub fn new(plant: P, observer: O, controller: C, reference: R) -> Self {
        Self {
            plant,
            observer,
            controller,
            reference,
        }
    }

    /// The initial loop state at t = 0 for plant state `x0` and initial
    /// estimate `d_hat0` ([`ClosedLoop::initial_state_at`] with t0 = 0).
    pub fn initial_state<T: Scalar>(&self, x0: SVector<T, N>, d_hat0: T) -> LoopState<T, N, O::State, C::State>
    where
        O: DisturbanceObserver<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        self.initial_state_at(T::zero(), x0, d_hat0)
    }

    /// The initial loop state at `t0` for plant state `x0` and initial
    /// estimate `d_hat0`: the observer state from
    /// [`DisturbanceObserver::initial_state`] and the controller's from
    /// [`Controller::initial_state`] (given the reference at t0).
    pub fn initial_state_at<T: Scalar>(
        &self,
        t0: T,
        x0: SVector<T, N>,
        d_hat0: T,
    ) -> LoopState<T, N, O::State, C::State>
    where
        O: DisturbanceObserver<T, N>,
        C: Controller<T, N>,
        R: Reference<T, N>,
    {
        let reference = self.reference.at(t0);
        LoopState {
            x: x0,
            observer: self.observer.initial_state(&x0, d_hat0),
            controller: self.controller.initial_state(t0, &x0, &reference),
        }
    }
}

/// A closed loop converts to another scalar type when its four parts do:
/// build it once in `f64`, then check it on dual numbers or run it in `f32`.
impl<const N: usize, P: ToScalar, O: ToScalar, C: ToScalar, R: ToScalar> ToScalar for ClosedLoop<N, P, O, C, R> {
    type With<U: Scalar> = ClosedLoop<N, P::With<U>, O::With<U>, C::With<U>, R::With<U>>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        Ok(ClosedLoop {
            plant: self.plant.to_scalar()?,
            observer: self.observer.to_scalar()?,
            controller: self.controller.to_scalar()?,
            reference: self.reference.to_scalar()?,
        })
    }
}

impl<T, const N: usize, P, O, C, R> System<T> for ClosedLoop<N, P, O, C, R>
where
    T: Scalar,
    P: TruePlant<T, N>,
    O: DisturbanceObserver<T, N>,
    C: Controller<T, N>,
    R: Reference<T, N>,
{
    type State = LoopState<T, N, O::State, C::State>;
    type Output = LoopOutput<T, N>;
    type TimeTerms = StageTime<T, N>;

    #[inline(always)]
    fn rate(&self, t: T, s: &Self::State) -> Result<Rate<Self::State, Self::Output>, EvalError> {
        self.rate_at(t, &self.time_terms(t), s)
    }

    /// x_d(t), ẋ_d(t), and d(t) when it depends on t alone.
    #[inline(always)]
    fn time_terms(&self, t: T) -> StageTime<T, N> {
        StageTime::new(&self.plant, &self.reference, t)
    }

    // The per-stage evaluation: inlined into the integrator's stages, which
    // measurably cuts the composed loop's cost (see the closed_loop bench).
    #[inline(always)]
    fn rate_at(
        &self,
        t: T,
        time: &StageTime<T, N>,
        s: &Self::State,
    ) -> Result<Rate<Self::State, Self::Output>, EvalError> {
        let x = &s.x;
        let point = StagePoint {
            time,
            seen: x,
            truth_at: None,
            observer: &s.observer,
            controller: &s.controller,
        };
        let stage = evaluate_stage(&self.plant, &self.observer, &self.controller, point, |u| Ok((u, ())))?;
        let u = stage.applied;
        // One test for all: a NaN or an infinity in u or any ẋᵢ makes their
        // sum non-finite (a sum of finite values that overflows is checked
        // term by term on the cold path and passes).
        let probe = stage.truth.x_dot.iter().fold(u, |acc, v| acc + *v);
        if !probe.is_finite() {
            non_finite_signal(stage.terms.clone(), u, stage.truth.x_dot, t, *x)?;
        }
        let observer = match self.observer.derivative(t, x, &stage.terms, &s.observer, u) {
            Ok(z) => z,
            Err(e) => return Err(name_the_terms(e, stage.terms.clone(), t, *x)),
        };
        let output = stage.output();
        Ok(Rate {
            derivative: LoopState {
                x: stage.truth.x_dot,
                observer,
                controller: stage.action.state_rate,
            },
            output,
        })
    }
}

/// Names what is not finite when the sum of u and ẋ is not: the model
/// terms, u or the true ẋ, in that order. Passes when each is finite and
/// only their sum overflowed.
#[cold]
#[inline(never)]
fn non_finite_signal<T: Scalar, const N: usize, F: VectorFields<T, N>>(
    terms: F,
    u: T,
    x_dot: SVector<T, N>,
    t: T,
    x: SVector<T, N>,
) -> Result<(), EvalError> {
    let what = if !terms.is_finite() {
        "f, g1, g2"
    } else if !u.is_finite() {
        "u"
    } else if !x_dot.iter().all(|v| v.is_finite()) {
        "true x_dot"
    } else {
        return Ok(());
    };
    Err(EvalError::non_finite_model(what, t, &x))
}
