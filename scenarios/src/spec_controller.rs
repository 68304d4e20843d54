//! Run-time dispatched types for the controllers a scenario file names
//! (method §7): open loop, eq. (14) on the linear, integral and
//! nonsingular terminal surfaces, the super-twisting controller and the
//! adaptive controller of eq. (25) with or without the Δu bound estimator
//! (eq. 28), chosen at run time.
//!
//! Were each its own closed loop, the runner would compile one per plant ×
//! observer × controller; a run-time dispatched enum is one match per
//! evaluation instead. Each arm calls the typed controller, and the state
//! is the typed controller's own, so the numbers, the diagnostics' names
//! and values, and the state's components (what the claims of
//! dobc-validation read) are the typed controller's, bit for bit. The
//! builders are in `controllers/`, one file per kind.
//!
//! The controllers come in four enums by the size of their state, so
//! that a loop moves only its own kind's state: [`SpecController`] (no
//! state: open loop, eq. 14 on the linear, the terminal and the fixed-time
//! surface, LQR, twisting, quasi-continuous),
//! [`SpecStatefulController`] (one component: eq. 14 on the integral
//! surface, super-twisting, PID), [`SpecAdaptive10`] (eq. 25 with 10 nodes: 21
//! or 23 components) and [`SpecAdaptive25`] (25 nodes: 51 or 53). One enum
//! of all of them would carry the largest state through every integrator
//! stage of every run: measured with callgrind on `pendulum-spec` of the
//! instructions bench (`scenarios/benches/instructions.rs`), 17.2 M
//! instructions with one enum against 10.4 M with three. The static laws
//! have an enum of their own because a state enum in the loop, even one
//! whose variant is `()`, costs every stage its matches and copies:
//! pendulum-tracking's data-driven path took 1 918.9 instructions per RK4
//! step with the static and the one-component kinds in one enum, 1 813.9
//! with them apart (docs/performance.md).

use dobc_controllers::{
    AdaptiveSmcController, ErrorBoundLaw, FixedTimeSurface, InputBoundEstimator, InputBoundLaw, IntegralSurface,
    LinearSurface, LqrController, NoBoundEstimator, NonsingularTerminalSurface, PidController,
    QuasiContinuousController, ReachingLaw, SmcController, SquaredStates, SuperTwistingController, TwistingController,
    WeightLaw,
};
use dobc_core::nalgebra::{SMatrix, SVector, Vector1};
use dobc_core::{
    ControlAction, Controller, ControllerInput, EvalError, OdeState, ReferencePoint, Scalar, VectorFields, ZeroInput,
    to_f64,
};

use core::marker::PhantomData;

use crate::adaptive::SpecApproximator;
use crate::build::N;

/// The Δu bound estimator of eq. (28) with ψ = squared states (p = n).
pub type SpecBoundEstimator<T> = InputBoundEstimator<SquaredStates, InputBoundLaw<T, N>, N>;

/// The adaptive controller of eq. (25) with K nodes and bound estimator `B`.
pub type SpecAdaptive<T, const K: usize, B> = AdaptiveSmcController<
    LinearSurface<T, N>,
    ReachingLaw<T>,
    T,
    SpecApproximator<T, K>,
    WeightLaw<T, K>,
    ErrorBoundLaw<T>,
    B,
    K,
>;

/// Its state: Ŵ, ε̂, ρ̂ (`B`: `()` without the bound estimator) and the
/// linear surface's `()`.
pub type SpecAdaptiveState<T, const K: usize, B> = (SMatrix<T, K, N>, Vector1<T>, B, ());

/// A typed controller's state, held in the state enum `S` of a run-time
/// dispatched controller.
trait Slot<S>: Sized {
    /// Into the run-time state.
    fn pack(self) -> S;
    /// The typed state, when `s` holds this type.
    fn view(s: &S) -> Option<&Self>;
}

/// The typed state of `_c` in `s`, or the error of a state that another
/// controller kind made (impossible within one run: its states all come
/// from its one controller).
#[inline]
fn typed<'s, T: Scalar, const M: usize, C: Controller<T, M>, F: VectorFields<T, M>, S>(
    _c: &C,
    input: &ControllerInput<'_, T, M, F>,
    s: &'s S,
) -> Result<&'s C::State, EvalError>
where
    C::State: Slot<S>,
{
    Slot::view(s).ok_or_else(|| EvalError::Component {
        component: "scenario controller".into(),
        message: "the state is another controller kind's".into(),
        t: to_f64(input.t),
        x: input.x.iter().map(|v| to_f64(*v)).collect(),
    })
}

/// Defines the state enum `$state` of a run-time dispatched controller
/// over the typed states `$sty` (variant `$sv`), with its `OdeState`
/// implementation and the typed states' [`Slot`]s, each arm calling the
/// typed state's.
macro_rules! dispatched_state {
    (
        $(#[$smeta:meta])* $state:ident { $($(#[$svmeta:meta])* $sv:ident($sty:ty)),+ $(,)? }
    ) => {
        $(#[$smeta])*
        #[derive(Debug, Clone, PartialEq)]
        pub enum $state<T: Scalar> {
            $($(#[$svmeta])* $sv($sty)),+
        }

        $(
            impl<T: Scalar> Slot<$state<T>> for $sty {
                #[inline]
                fn pack(self) -> $state<T> {
                    $state::$sv(self)
                }
                #[inline]
                #[allow(unreachable_patterns)] // a state enum of one variant
                fn view(s: &$state<T>) -> Option<&Self> {
                    match s {
                        $state::$sv(v) => Some(v),
                        _ => None,
                    }
                }
            }
        )+

        impl<T: Scalar> OdeState<T> for $state<T> {
            #[inline(always)]
            #[allow(unreachable_patterns)] // a state enum of one variant
            fn add_scaled(&mut self, a: T, other: &Self) {
                match (self, other) {
                    $(($state::$sv(s), $state::$sv(o)) => s.add_scaled(a, o),)+
                    // The states of one run all come from its one
                    // controller (its initial state and its rates), so
                    // their variants agree.
                    _ => unreachable!("controller states of two kinds in one run"),
                }
            }

            // A static law's state is `()`, packed like the others.
            #[allow(clippy::unit_arg)]
            #[inline]
            fn zeroed(&self) -> Self {
                match self {
                    $($state::$sv(s) => OdeState::<T>::zeroed(s).pack(),)+
                }
            }

            #[allow(unreachable_patterns)] // a state enum of one variant
            fn error_ratio(err: &Self, y0: &Self, y1: &Self, atol: T, rtol: T) -> T {
                match (err, y0, y1) {
                    $(($state::$sv(e), $state::$sv(a), $state::$sv(b)) => OdeState::error_ratio(e, a, b, atol, rtol),)+
                    // As in add_scaled: the three come from one controller.
                    _ => unreachable!("controller states of two kinds in one run"),
                }
            }

            #[inline]
            fn is_finite(&self) -> bool {
                match self {
                    $($state::$sv(s) => OdeState::<T>::is_finite(s),)+
                }
            }

            #[inline]
            fn dim(&self) -> usize {
                match self {
                    $($state::$sv(s) => OdeState::<T>::dim(s),)+
                }
            }

            fn for_each_component(&self, f: &mut dyn FnMut(T)) {
                match self {
                    $($state::$sv(s) => OdeState::<T>::for_each_component(s, f),)+
                }
            }

            fn component_mut(&mut self, index: usize) -> Option<&mut T> {
                match self {
                    $($state::$sv(s) => OdeState::<T>::component_mut(s, index),)+
                }
            }
        }

    };
}

/// Defines a run-time dispatched controller enum `$name` over the typed
/// controllers `$ty` (variant `$v`) for the state size `$n`, with the state
/// enum `$state` (made by `dispatched_state!`), and its `Controller`
/// implementation, each arm calling the typed one. `[$($g)*]` are the
/// generics after `T` (`, const N: usize` for every state size, empty for
/// one), `[$($a)*]` their arguments.
macro_rules! dispatched_controller {
    (
        [$($g:tt)*] [$($a:tt)*] $n:tt;
        $(#[$meta:meta])* $name:ident { $($(#[$vmeta:meta])* $v:ident($ty:ty)),+ $(,)? }
        state $state:ident
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone)]
        pub enum $name<T: Scalar $($g)*> {
            $($(#[$vmeta])* $v($ty)),+
        }

        impl<T: Scalar $($g)*> Controller<T, $n> for $name<T $($a)*> {
            type State = $state<T>;

            // A static law's state is `()`, packed like the others.
            #[allow(clippy::unit_arg)]
            fn initial_state(&self, t0: T, x0: &SVector<T, $n>, reference: &ReferencePoint<T, $n>) -> Self::State {
                match self {
                    $($name::$v(c) => c.initial_state(t0, x0, reference).pack(),)+
                }
            }

            // Inlined into the loop's evaluation, as the typed controller's
            // is (one match added per evaluation; measured with callgrind).
            #[allow(clippy::unit_arg)]
            #[inline(always)]
            fn control<F: VectorFields<T, $n>>(
                &self,
                input: &ControllerInput<'_, T, $n, F>,
                state: &Self::State,
            ) -> Result<ControlAction<T, Self::State>, EvalError> {
                match self {
                    $($name::$v(c) => {
                        let a = c.control(input, typed(c, input, state)?)?;
                        Ok(ControlAction {
                            u: a.u,
                            sigma: a.sigma,
                            state_rate: a.state_rate.pack(),
                        })
                    })+
                }
            }

            fn sampled_update<F: VectorFields<T, $n>>(
                &self,
                input: &ControllerInput<'_, T, $n, F>,
                state: &Self::State,
                rate: &Self::State,
                period: T,
            ) -> Result<Self::State, EvalError> {
                match self {
                    $($name::$v(c) => {
                        let s = typed(c, input, state)?;
                        let r = typed(c, input, rate)?;
                        c.sampled_update(input, s, r, period).map(Slot::pack)
                    })+
                }
            }

            fn diagnostic_names(&self) -> Vec<String> {
                match self {
                    $($name::$v(c) => Controller::<T, $n>::diagnostic_names(c),)+
                }
            }

            fn diagnostics(&self, state: &Self::State, out: &mut dyn FnMut(T)) {
                match self {
                    $($name::$v(c) => {
                        if let Some(s) = Slot::view(state) {
                            Controller::<T, $n>::diagnostics(c, s, out);
                        }
                    })+
                }
            }
        }
    };
}

dispatched_state! {
    /// The state of a [`SpecController`] or a [`SpecChainController`]: the
    /// typed controller's own state, one variant per state type.
    SpecControllerState {
        /// A static law (open loop, eq. 14 on the linear or terminal surface).
        Static(()),
        /// The integral surface's ∫σ, or the PID's integral term I (one
        /// state type, one variant).
        Integral(Vector1<T>),
        /// The super-twisting integrator (and the linear surface's `()`).
        SuperTwisting((Vector1<T>, ())),
    }
}

/// The state of a [`SpecController`]: none. The static laws' `()`, as a
/// marker of no size for the scalar type, so that the loop moves no state
/// and matches no variant for it at a stage.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SpecStaticState<T>(PhantomData<T>);

impl<T: Scalar> Slot<SpecStaticState<T>> for () {
    #[inline]
    fn pack(self) -> SpecStaticState<T> {
        SpecStaticState(PhantomData)
    }
    #[inline]
    fn view(_s: &SpecStaticState<T>) -> Option<&Self> {
        Some(&())
    }
}

/// No components, as `()`.
impl<T: Scalar> OdeState<T> for SpecStaticState<T> {
    #[inline]
    fn add_scaled(&mut self, _a: T, _other: &Self) {}
    #[inline]
    fn zeroed(&self) -> Self {
        *self
    }
    #[inline]
    fn error_ratio(_: &Self, _: &Self, _: &Self, _: T, _: T) -> T {
        T::zero()
    }
    #[inline]
    fn is_finite(&self) -> bool {
        true
    }
    #[inline]
    fn dim(&self) -> usize {
        0
    }
    fn for_each_component(&self, _f: &mut dyn FnMut(T)) {}
}

dispatched_controller! {
    [] [] N;
    /// A static control law a scenario file names for the paper's 2-state
    /// plants (no state of its own), dispatched at run time (see the module
    /// documentation).
    SpecController {
        /// u ≡ 0.
        OpenLoop(ZeroInput),
        /// Eq. (14) on the linear surface σ = cᵀe.
        Smc(SmcController<LinearSurface<T, N>, ReachingLaw<T>, T>),
        /// Eq. (14) on the nonsingular terminal surface.
        Ntsm(SmcController<NonsingularTerminalSurface<T>, ReachingLaw<T>, T>),
    }
    state SpecStaticState
}

dispatched_controller! {
    [] [] N;
    /// The static laws a scenario compares the paper's against, for its
    /// 2-state plants: the LQR baseline, the second-order families and the
    /// fixed-time surface, dispatched at run time. An enum (and a loop
    /// type) of their own: in [`SpecController`] their arms made every
    /// stage of the paper's static laws dearer (1 809.9 → 1 960.9
    /// instructions per RK4 step on pendulum-tracking; docs/performance.md).
    SpecBaselineController {
        /// The LQR baseline (method §10.6).
        Lqr(LqrController<T, N>),
        /// The twisting controller (method §10.8).
        Twisting(TwistingController<T>),
        /// Quasi-continuous 2-sliding control (method §10.8).
        QcSmc(QuasiContinuousController<T>),
        /// Eq. (14) on the fixed-time surface (method §10.2).
        FixedTime(SmcController<FixedTimeSurface<T>, ReachingLaw<T>, T>),
    }
    state SpecStaticState
}

dispatched_controller! {
    [] [] N;
    /// A controller with one state component a scenario file names for
    /// the paper's 2-state plants, dispatched at run time (see the module
    /// documentation).
    SpecStatefulController {
        /// Eq. (14) on the integral surface.
        Ism(SmcController<IntegralSurface<T, N>, ReachingLaw<T>, T>),
        /// The super-twisting controller on the linear surface.
        Sta(SuperTwistingController<LinearSurface<T, N>, T>),
        /// The PID baseline (method §10.7).
        Pid(PidController<T>),
    }
    state SpecControllerState
}

dispatched_controller! {
    [, const M: usize] [, M] M;
    /// A controller a scenario file names for a plant of any state size M
    /// (the arm's 3): the kinds of [`SpecController`] defined for every
    /// chain of integrators, dispatched at run time. The nonsingular
    /// terminal surface σ = e1 + e2^{p/q}/β is a second-order design and
    /// is not among them.
    SpecChainController {
        /// u ≡ 0.
        OpenLoop(ZeroInput),
        /// Eq. (14) on the linear surface σ = cᵀe.
        Smc(SmcController<LinearSurface<T, M>, ReachingLaw<T>, T>),
        /// Eq. (14) on the integral surface.
        Ism(SmcController<IntegralSurface<T, M>, ReachingLaw<T>, T>),
        /// The super-twisting controller on the linear surface.
        Sta(SuperTwistingController<LinearSurface<T, M>, T>),
    }
    state SpecControllerState
}

dispatched_state! {
    /// The state of a [`SpecAdaptive10`]: Ŵ, ε̂ and, with the bound
    /// estimator, ρ̂.
    SpecAdaptive10State {
        /// Without ρ̂.
        Plain(SpecAdaptiveState<T, 10, ()>),
        /// With ρ̂ (eq. 28).
        Bounded(SpecAdaptiveState<T, 10, SVector<T, N>>),
    }
}

dispatched_controller! {
    [] [] N;
    /// The adaptive controller of eq. (25) with 10 nodes, with or without
    /// the bound estimator of eq. (28), dispatched at run time.
    SpecAdaptive10 {
        /// No bound estimator.
        Plain(SpecAdaptive<T, 10, NoBoundEstimator>),
        /// With the bound estimator of eq. (28).
        Bounded(SpecAdaptive<T, 10, SpecBoundEstimator<T>>),
    }
    state SpecAdaptive10State
}

dispatched_state! {
    /// The state of a [`SpecAdaptive25`]: Ŵ, ε̂ and, with the bound
    /// estimator, ρ̂.
    SpecAdaptive25State {
        /// Without ρ̂.
        Plain(SpecAdaptiveState<T, 25, ()>),
        /// With ρ̂ (eq. 28).
        Bounded(SpecAdaptiveState<T, 25, SVector<T, N>>),
    }
}

dispatched_controller! {
    [] [] N;
    /// The adaptive controller of eq. (25) with 25 nodes, with or without
    /// the bound estimator of eq. (28), dispatched at run time.
    SpecAdaptive25 {
        /// No bound estimator.
        Plain(SpecAdaptive<T, 25, NoBoundEstimator>),
        /// With the bound estimator of eq. (28).
        Bounded(SpecAdaptive<T, 25, SpecBoundEstimator<T>>),
    }
    state SpecAdaptive25State
}

/// The controller of a scenario file, built: one of the four run-time
/// dispatched enums (see the module documentation). The runner builds one
/// closed loop per variant.
#[derive(Debug, Clone)]
pub enum BuiltController<T: Scalar> {
    /// No state: open loop, eq. (14) on the linear or terminal surface.
    Static(SpecController<T>),
    /// No state, the laws compared against the paper's: LQR, twisting,
    /// quasi-continuous, eq. (14) on the fixed-time surface.
    Baseline(SpecBaselineController<T>),
    /// One state component: eq. (14) on the integral surface,
    /// super-twisting, PID.
    Stateful(SpecStatefulController<T>),
    /// Eq. (25), 10 nodes.
    Adaptive10(SpecAdaptive10<T>),
    /// Eq. (25), 25 nodes.
    Adaptive25(SpecAdaptive25<T>),
}
