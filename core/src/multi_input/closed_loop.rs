//! The multi-input closed loop as one ODE (method §4.1).

use super::kernel::name_the_terms;
use super::{
    MultiInputController, MultiInputObserver, MultiInputOutput, MultiInputStagePoint, MultiInputStageTime,
    MultiInputTruePlant, evaluate_multi_input_stage,
};
use crate::{EvalError, LoopState, ParameterError, Rate, Reference, Scalar, System, ToScalar};
use nalgebra::SVector;

/// Multi-input plant, observer, controller and reference wired as one
/// continuous-time [`System`], the analogue of [`crate::ClosedLoop`]: at
/// every integrator stage [`evaluate_multi_input_stage`] evaluates the
/// loop at the true x, then the observer's ż for the commanded u. Its
/// state is a [`LoopState`] (x, observer state, controller state), so
/// [`crate::simulate`] and [`crate::Rk4`] drive it as they drive the
/// single-input loop.
///
/// `N` states, `M` inputs, `P` disturbance channels.
#[derive(Debug, Clone, Copy)]
pub struct MultiInputLoop<const N: usize, const M: usize, const P: usize, Q, O, C, R> {
    /// The simulated truth.
    pub plant: Q,
    /// The disturbance observer.
    pub observer: O,
    /// The controller.
    pub controller: C,
    /// The reference trajectory.
    pub reference: R,
}

impl<const N: usize, const M: usize, const P: usize, Q, O, C, R> MultiInputLoop<N, M, P, Q, O, C, R> {
    /// Wires the four parts.
    pub fn new(plant: Q, observer: O, controller: C, reference: R) -> Self {
        Self {
            plant,
            observer,
            controller,
            reference,
        }
    }

    /// The initial loop state at t = 0 for plant state `x0` and initial
    /// estimate `d_hat0`.
    pub fn initial_state<T: Scalar>(
        &self,
        x0: SVector<T, N>,
        d_hat0: SVector<T, P>,
    ) -> LoopState<T, N, O::State, C::State>
    where
        O: MultiInputObserver<T, N, M, P>,
        C: MultiInputController<T, N, M, P>,
        R: Reference<T, N>,
    {
        let reference = self.reference.at(T::zero());
        LoopState {
            x: x0,
            observer: self.observer.initial_state(&x0, &d_hat0),
            controller: self.controller.initial_state(T::zero(), &x0, &reference),
        }
    }
}

impl<const N: usize, const M: usize, const P: usize, Q: ToScalar, O: ToScalar, C: ToScalar, R: ToScalar> ToScalar
    for MultiInputLoop<N, M, P, Q, O, C, R>
{
    type With<U: Scalar> = MultiInputLoop<N, M, P, Q::With<U>, O::With<U>, C::With<U>, R::With<U>>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        Ok(MultiInputLoop {
            plant: self.plant.to_scalar()?,
            observer: self.observer.to_scalar()?,
            controller: self.controller.to_scalar()?,
            reference: self.reference.to_scalar()?,
        })
    }
}

impl<T, const N: usize, const M: usize, const P: usize, Q, O, C, R> System<T> for MultiInputLoop<N, M, P, Q, O, C, R>
where
    T: Scalar,
    Q: MultiInputTruePlant<T, N, M, P>,
    O: MultiInputObserver<T, N, M, P>,
    C: MultiInputController<T, N, M, P>,
    R: Reference<T, N>,
{
    type State = LoopState<T, N, O::State, C::State>;
    type Output = MultiInputOutput<T, N, M, P>;
    type TimeTerms = MultiInputStageTime<T, N, P>;

    #[inline(always)]
    fn rate(&self, t: T, s: &Self::State) -> Result<Rate<Self::State, Self::Output>, EvalError> {
        self.rate_at(t, &self.time_terms(t), s)
    }

    /// x_d(t), ẋ_d(t), and d(t) when it depends on t alone.
    #[inline(always)]
    fn time_terms(&self, t: T) -> MultiInputStageTime<T, N, P> {
        MultiInputStageTime::new(&self.plant, &self.reference, t)
    }

    #[inline(always)]
    fn rate_at(
        &self,
        t: T,
        time: &MultiInputStageTime<T, N, P>,
        s: &Self::State,
    ) -> Result<Rate<Self::State, Self::Output>, EvalError> {
        let x = &s.x;
        let point = MultiInputStagePoint {
            time,
            seen: x,
            truth_at: None,
            observer: &s.observer,
            controller: &s.controller,
        };
        let stage = evaluate_multi_input_stage(&self.plant, &self.observer, &self.controller, point, |u| Ok((u, ())))?;
        let u = stage.applied;
        // One test for all, as the single-input loop: a NaN or an infinity
        // in u or ẋ makes the sum non-finite.
        let probe = stage
            .truth
            .x_dot
            .iter()
            .chain(u.iter())
            .fold(T::zero(), |acc, v| acc + *v);
        if !probe.is_finite() {
            non_finite_signal(&stage.terms, &u, &stage.truth.x_dot, t, x)?;
        }
        let observer = match self.observer.derivative(t, x, &stage.terms, &s.observer, &u) {
            Ok(z) => z,
            Err(e) => return Err(name_the_terms(e, &stage.terms, t, x)),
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

/// Names what is not finite when the probe sum of u and ẋ is not.
#[cold]
#[inline(never)]
fn non_finite_signal<T: Scalar, const N: usize, const M: usize, const P: usize>(
    terms: &super::MultiInputTerms<T, N, M, P>,
    u: &SVector<T, M>,
    x_dot: &SVector<T, N>,
    t: T,
    x: &SVector<T, N>,
) -> Result<(), EvalError> {
    let what = if !terms.is_finite() {
        "f, G1, G2"
    } else if !u.iter().all(|v| v.is_finite()) {
        "u"
    } else if !x_dot.iter().all(|v| v.is_finite()) {
        "true x_dot"
    } else {
        return Ok(());
    };
    Err(EvalError::non_finite_model(what, t, x))
}
