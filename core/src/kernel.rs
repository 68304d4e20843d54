//! The loop kernel: one evaluation of the loop's wiring, nominal terms →
//! observer estimate → controller → truth → [`LoopOutput`] (method §7, §11).
//!
//! The continuous loop ([`crate::ClosedLoop`]) calls it at every
//! integrator stage, the digital loop ([`crate::DigitalLoop`]) once a
//! sample, and the sampled-data check of `dobc-validation` along the held
//! flow within a sample. What differs between them is passed in, not
//! written again: which x the observer and controller see (the true x, or
//! the measured one), and how the commanded u becomes the applied u (as it
//! is; through an actuator and a delay; a value held over the sample). How
//! the observer and controller states advance (a derivative, or a
//! `sampled_update`) stays with the caller.
//!
//! The kernel is on the continuous loop's hot path: it is inlined into
//! every integrator stage, its checks are comparisons, and the diagnosis of
//! an error runs on a cold path from copies, so that the stage state stays
//! in registers (see [`crate::EvalError`]'s constructors).

use crate::{
    ControlAction, Controller, ControllerInput, DisturbanceObserver, Estimate, EvalError, Plant, Reference,
    ReferencePoint, Scalar, TruePlant, TrueRate, VectorFields,
};
use nalgebra::SVector;

/// The signals of the closed loop at one (t, state): what the run record
/// holds (method §8), and the parts of the truth, so that an estimate can be
/// scored against d or against the lumped disturbance D its error dynamics
/// see.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopOutput<T: Scalar, const N: usize> {
    /// x_d(t).
    pub x_ref: SVector<T, N>,
    /// The applied u (the commanded u in the continuous loop).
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

/// What a stage of the loop needs of t alone: the time, the reference
/// x_d(t), ẋ_d(t), and the disturbance d(t) when it does not depend on x
/// ([`TruePlant::disturbance_at_time`]). Evaluated once per stage time and
/// shared by the stages at that time: RK4's two stages at t + h/2, and a
/// step's last stage with the next step's first ([`crate::System::rate_at`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StageTime<T: Scalar, const N: usize> {
    /// The time.
    pub t: T,
    /// x_d and ẋ_d at t.
    pub reference: ReferencePoint<T, N>,
    /// d(t) when d depends on t alone, else `None` (then each stage
    /// evaluates d at its own x).
    pub disturbance: Option<T>,
}

impl<T: Scalar, const N: usize> StageTime<T, N> {
    /// The terms of t alone of the loop of `plant` and `reference`, at `t`.
    #[inline(always)]
    pub fn new<P: TruePlant<T, N>, R: Reference<T, N>>(plant: &P, reference: &R, t: T) -> Self {
        Self {
            t,
            reference: reference.at(t),
            disturbance: plant.disturbance_at_time(t),
        }
    }
}

/// Where one stage is evaluated: the time (with its terms of t alone),
/// the x the observer and controller see, the true x where it differs, and
/// the observer's and controller's states.
#[derive(Debug, Clone, Copy)]
pub struct StagePoint<'a, T: Scalar, const N: usize, OS, CS> {
    /// The time of the evaluation (an integrator stage time, or t_k) and
    /// what the stage needs of it alone.
    pub time: &'a StageTime<T, N>,
    /// The x the observer and the controller see: the true x in the
    /// continuous loop, the measured x_m in the digital one.
    pub seen: &'a SVector<T, N>,
    /// The true x, where it is not `seen` (a noisy or quantised
    /// measurement); `None` when the two are the same, and then the nominal
    /// terms at `seen` serve the truth too.
    pub truth_at: Option<&'a SVector<T, N>>,
    /// The observer's state.
    pub observer: &'a OS,
    /// The controller's state.
    pub controller: &'a CS,
}

/// What one stage evaluated: everything a loop needs to advance its
/// states and to write its row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stage<T: Scalar, const N: usize, F, CS, A> {
    /// The nominal terms f, g1, g2 at the seen x.
    pub terms: F,
    /// x_d and ẋ_d at t.
    pub reference: ReferencePoint<T, N>,
    /// The observer's estimate at the seen x.
    pub estimate: Option<Estimate<T>>,
    /// The controller's u (the command), σ and state rate.
    pub action: ControlAction<T, CS>,
    /// The u applied to the truth.
    pub applied: T,
    /// What the caller's actuation kept besides the applied u (the
    /// digital loop: the actuator's output, the memory of its rate limit).
    pub actuation: A,
    /// The true plant's rate at the true x for the applied u.
    pub truth: TrueRate<T, N>,
}

impl<T: Scalar, const N: usize, F, CS, A> Stage<T, N, F, CS, A> {
    /// The controller's input at this stage for the seen `x` (the one the
    /// stage was evaluated at), as a `sampled_update` needs it again.
    #[inline(always)]
    pub fn input<'a>(&'a self, t: T, x: &'a SVector<T, N>) -> ControllerInput<'a, T, N, F> {
        ControllerInput {
            t,
            x,
            reference: &self.reference,
            terms: &self.terms,
            estimate: self.estimate,
        }
    }

    /// The stage's signals (the row of the record).
    #[inline(always)]
    pub fn output(&self) -> LoopOutput<T, N> {
        LoopOutput {
            x_ref: self.reference.state,
            u: self.applied,
            d: self.truth.disturbance,
            d_hat: self.estimate.map(|e| e.d_hat),
            error_gain: self.estimate.and_then(|e| e.error_gain),
            sigma: self.action.sigma,
            delta_f: self.truth.model_error,
            g1_delta_u: self.truth.input_term,
            d_lumped: self.truth.lumped,
        }
    }
}

/// The nominal terms of plant `P`.
pub type TermsOf<T, const N: usize, P> = <<P as TruePlant<T, N>>::Nominal as Plant<T, N>>::Terms;

/// The [`Stage`] of plant `P` and controller `C`, with actuation `A`.
pub type StageOf<T, const N: usize, P, C, A> = Stage<T, N, TermsOf<T, N, P>, <C as Controller<T, N>>::State, A>;

/// Evaluates one stage of the loop of `plant`, `observer` and `controller`
/// at `point` (whose [`StageTime`] carries the reference's x_d, ẋ_d):
///
/// 1. what does not depend on u: the nominal terms f, g1, g2 at the seen
///    x, and the truth's d, Δf, Δu at the true x
///    ([`TruePlant::exogenous_given`]), with x_d, ẋ_d and a d of t alone
///    taken from `point.time`;
/// 2. the observer's estimate d̂, λ at the seen x;
/// 3. the controller's u, σ and state rate at the seen x;
/// 4. `actuate(u)`: the applied u and whatever the caller keeps from
///    actuating (an error from it is passed on as it is);
/// 5. the true ẋ (nominal + Δf + g1 Δu + g2 d) at the true x for the
///    applied u.
///
/// An observer's or controller's error is passed on as it is, unless the
/// nominal terms behind it are not finite; then the error says so
/// ([`EvalError::NonFiniteModel`] of `f, g1, g2`). The kernel checks
/// nothing else: which signal must be finite where is the caller's to say
/// (the continuous loop checks u and ẋ together, the digital loop the
/// command before its actuator).
#[inline(always)]
pub fn evaluate_stage<T, const N: usize, P, O, C, A>(
    plant: &P,
    observer: &O,
    controller: &C,
    point: StagePoint<'_, T, N, O::State, C::State>,
    actuate: impl FnOnce(T) -> Result<(T, A), EvalError>,
) -> Result<StageOf<T, N, P, C, A>, EvalError>
where
    T: Scalar,
    P: TruePlant<T, N>,
    O: DisturbanceObserver<T, N>,
    C: Controller<T, N>,
{
    let StagePoint {
        time,
        seen: x,
        truth_at,
        ..
    } = point;
    let t = time.t;
    let terms = plant.nominal().terms(x);
    // Everything that does not depend on u first: the truth's d, Δf, Δu
    // (their transcendental functions run together, ahead of the checks
    // below); the reference and a d of t alone come evaluated.
    let reference = time.reference;
    let exogenous = plant.exogenous_given(time.disturbance, t, truth_at.unwrap_or(x));
    // The diagnosis of an error runs on the cold path only, from copies:
    // the hot path keeps the terms and x in registers.
    let estimate = match observer.estimate(t, x, &terms, point.observer) {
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
    let action = match controller.control(&input, point.controller) {
        Ok(a) => a,
        Err(e) => return Err(name_the_terms(e, terms.clone(), t, *x)),
    };
    let (applied, actuation) = actuate(action.u)?;
    let truth = match truth_at {
        None => plant.apply(&terms, &exogenous, applied),
        Some(x_true) => plant.apply(&plant.nominal().terms(x_true), &exogenous, applied),
    };
    Ok(Stage {
        terms,
        reference,
        estimate,
        action,
        applied,
        actuation,
        truth,
    })
}

/// `e`, or the non-finite model terms behind it when f, g1 or g2 is not
/// finite (the cold path of a stage's evaluation; its arguments are
/// values, so that the hot path need not keep them in memory).
#[cold]
#[inline(never)]
pub(crate) fn name_the_terms<T: Scalar, const N: usize, F: VectorFields<T, N>>(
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
