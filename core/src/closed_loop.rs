//! The closed loop: true plant, observer, controller and reference as one ODE.

use crate::{
    Controller, ControllerInput, DisturbanceObserver, EvalError, OdeState, Plant, Rate, Reference, Scalar, System,
    TruePlant, VectorFields,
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

/// The signals of the closed loop at one (t, state): what the run record
/// holds (method §8), and the parts of the truth, so that an estimate can be
/// scored against d or against the lumped disturbance D its error dynamics
/// see.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopOutput<T: Scalar, const N: usize> {
    /// x_d(t).
    pub x_ref: SVector<T, N>,
    /// Commanded u.
    pub u: T,
    /// The true disturbance d(t, x).
    pub d: T,
    /// The observer's estimate d̂ (None without observer).
    pub d_hat: Option<T>,
    /// The rate λ(x) of the observer's first-order error dynamics, where it
    /// has them (the NDO's eq. 13; see [`crate::Estimate`]).
    pub error_gain: Option<T>,
    /// σ (None without a sliding-mode controller).
    pub sigma: Option<T>,
    /// The modelling error Δf(x) of the truth (eq. 20).
    pub delta_f: SVector<T, N>,
    /// The input uncertainty's term g1(x) Δu(x, t) of the truth (eq. 20).
    pub g1_delta_u: SVector<T, N>,
    /// The lumped disturbance D = d + g2ᵀ(Δf + g1Δu)/(g2ᵀg2) (see
    /// [`crate::TrueRate::lumped`]).
    pub d_lumped: T,
}

/// Plant, observer, controller and reference wired as one continuous-time
/// system. At every evaluation (every integrator stage):
///
/// 1. what does not depend on u: the nominal terms f, g1, g2 at x, the
///    reference x_d, ẋ_d, and the truth's d, Δf, Δu
///    ([`TruePlant::exogenous`]);
/// 2. the observer's estimate d̂, λ;
/// 3. the controller's u, σ and adaptive rates;
/// 4. the true ẋ (nominal + Δf + g1 Δu + g2 d) and the observer's ż for the
///    commanded u.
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

    // The per-stage kernel: inlined into the integrator's stages, which
    // measurably cuts the composed loop's cost (see the closed_loop bench).
    #[inline(always)]
    fn rate(&self, t: T, s: &Self::State) -> Result<Rate<Self::State, Self::Output>, EvalError> {
        let x = &s.x;
        let terms = self.plant.nominal().terms(x);
        // Everything that does not depend on u first: the reference and the
        // truth's d, Δf, Δu (their transcendental functions run together,
        // ahead of the checks below).
        let reference = self.reference.at(t);
        let exogenous = self.plant.exogenous(t, x);
        // A component's error is passed on as it is, unless the model terms
        // behind it are not finite. That is diagnosed on the cold path only,
        // from copies: the hot path keeps the terms and x in registers.
        let estimate = match self.observer.estimate(t, x, &terms, &s.observer) {
            Ok(e) => e,
            Err(e) => return Err(name_the_terms(e, terms.clone(), t, *x)),
        };
        let input = ControllerInput {
            t,
            x,
            reference: &reference,
            terms: &terms,
            estimate,
        };
        let action = match self.controller.control(&input, &s.controller) {
            Ok(a) => a,
            Err(e) => return Err(name_the_terms(e, terms.clone(), t, *x)),
        };
        let truth = self.plant.apply(&terms, &exogenous, action.u);
        // One test for all: a NaN or an infinity in u or any ẋᵢ makes their
        // sum non-finite (a sum of finite values that overflows is checked
        // term by term on the cold path and passes).
        let probe = truth.x_dot.iter().fold(action.u, |acc, v| acc + *v);
        if !probe.is_finite() {
            non_finite_signal(terms.clone(), action.u, truth.x_dot, t, *x)?;
        }
        let observer = match self.observer.derivative(t, x, &terms, &s.observer, action.u) {
            Ok(z) => z,
            Err(e) => return Err(name_the_terms(e, terms.clone(), t, *x)),
        };
        Ok(Rate {
            derivative: LoopState {
                x: truth.x_dot,
                observer,
                controller: action.state_rate,
            },
            output: LoopOutput {
                x_ref: reference.state,
                u: action.u,
                d: truth.disturbance,
                d_hat: estimate.map(|e| e.d_hat),
                error_gain: estimate.and_then(|e| e.error_gain),
                sigma: action.sigma,
                delta_f: truth.model_error,
                g1_delta_u: truth.input_term,
                d_lumped: truth.lumped,
            },
        })
    }
}

/// `e`, or the non-finite model terms behind it when f, g1 or g2 is not
/// finite (the cold path of [`ClosedLoop`]'s evaluation; its arguments are
/// values, so that the hot path need not keep them in memory).
#[cold]
#[inline(never)]
fn name_the_terms<T: Scalar, const N: usize, F: VectorFields<T, N>>(
    e: EvalError,
    terms: F,
    t: T,
    x: SVector<T, N>,
) -> EvalError {
    if terms.is_finite() {
        e
    } else {
        EvalError::non_finite_model("f, g1, g2", t, &x)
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
