//! One embedded explicit Runge–Kutta stepper with error control, driven by
//! a [`Tableau`]: Dormand–Prince 5(4) ([`crate::DormandPrince45`]) and
//! DOP853 ([`crate::Dop853`]) are two tableaus of it.

use crate::state::offset;
use crate::step_control::{AcceptedStep, StepControl, Stepper};
use crate::{EvalError, OdeState, Rate, Scalar, SimError, System, lit, to_f64};
// The f64 float functions through simba: std's with `std`, libm's without.
use nalgebra::ComplexField;

/// Nonzero coefficients of one linear combination, as (stage index from 0,
/// coefficient) in the order they are summed. Zeros are left out, so that
/// no zero is added (a floating-point `x + 0·k` is not free, and changes
/// the sign of an exact zero).
pub type Weights = &'static [(usize, f64)];

/// How a step's carried solution y⁺ is formed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Solution {
    /// y⁺ is the last stage's argument (its row of `a` holds the weights
    /// b): first same as last, the rate at y⁺ is the last stage, and the
    /// next step's first stage (Dormand–Prince 5(4)).
    LastStage,
    /// y⁺ = y + h (Σ bᵢkᵢ), the sum formed first and then scaled by h; the
    /// rate at y⁺ is evaluated once the step is accepted, one evaluation
    /// more (DOP853).
    Weights(Weights),
}

/// How a step's error is estimated and measured against the tolerances.
///
/// Each error vector is measured by [`OdeState::error_ratio`] (the largest
/// |eᵢ| / (atol + rtol·max(|yᵢ|, |y⁺ᵢ|))); the step is accepted when the
/// resulting `err` ≤ 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ErrorEstimate {
    /// One embedded solution: e = h Σ (bᵢ − b̂ᵢ) kᵢ, err = its ratio
    /// (Dormand–Prince 5(4): b̂ of order 4).
    Embedded(Weights),
    /// Hairer's combined estimate of DOP853 (Hairer, Nørsett & Wanner,
    /// Solving ODEs I, §II.10): two error vectors, e₅ = h Σ `e5`ᵢ kᵢ (the
    /// 5th-order embedded difference) and e₃ = h (Σ bᵢkᵢ − Σ b̃ᵢkᵢ) with
    /// b̃ of order 3 (`e3` holds −b̃ᵢ, added to the solution's sum Σ bᵢkᵢ),
    /// combined as
    ///
    /// ```text
    /// err = ‖e₅‖² / √(‖e₅‖² + 0.01 ‖e₃‖²)
    /// ```
    ///
    /// (with dobc's max norm in place of Hairer's RMS norm). For small h,
    /// e₅ = O(h⁶) and e₃ = O(h⁴), so ‖e₅‖ ≪ ‖e₃‖ and err ≈ 10 ‖e₅‖²/‖e₃‖
    /// = O(h⁸), the size of a 7th-order method's local error (hence the
    /// step exponent −1/8), without trusting e₅ alone where e₃ is small.
    Hairer53 {
        /// The weights of e₅ (bᵢ − b̂ᵢ).
        e5: Weights,
        /// The weights −b̃ᵢ added to Σ bᵢkᵢ for e₃.
        e3: Weights,
    },
}

/// How the next step size follows from `err`: h · clamp(`safety` ·
/// err^`exponent`, `min_factor`, `max_factor`), `max_factor` at err = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepRule {
    /// The safety factor (0.9).
    pub safety: f64,
    /// −1/(q + 1) for an error estimate of order q (−1/5 for 5(4), −1/8
    /// for DOP853).
    pub exponent: f64,
    /// The smallest factor.
    pub min_factor: f64,
    /// The largest factor.
    pub max_factor: f64,
    /// Whether a step accepted right after a rejection keeps h from
    /// growing (factor ≤ 1; Hairer's DOP853).
    pub no_growth_after_rejection: bool,
}

impl StepRule {
    /// The factor for `err` (finite, ≥ 0).
    #[inline]
    fn factor(&self, err: f64) -> f64 {
        if err == 0.0 {
            self.max_factor
        } else {
            (self.safety * ComplexField::powf(err, self.exponent)).clamp(self.min_factor, self.max_factor)
        }
    }
}

/// The Butcher tableau of an embedded explicit Runge–Kutta pair of `S`
/// stages, with its error estimate and step-size rule.
///
/// Stage i (from 0) is kᵢ = F(t + cᵢ h, y + h Σⱼ aᵢⱼ kⱼ), the terms
/// summed in the order of `a[i]`, each as y += (aᵢⱼ h) kⱼ; stage 0 is the
/// rate at (t, y) (c₀ = 0, `a[0]` empty).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tableau<const S: usize> {
    /// The method's name (`dormand-prince-45`, `dop853`).
    pub name: &'static str,
    /// The nodes cᵢ (c₀ = 0; a node of exactly 1 is the step's end t + h).
    pub c: [f64; S],
    /// The rows aᵢ of the tableau, nonzero entries only.
    pub a: [Weights; S],
    /// How y⁺ is formed.
    pub solution: Solution,
    /// How the error is estimated.
    pub error: ErrorEstimate,
    /// How the next step size is chosen.
    pub step: StepRule,
}

/// One trial step: y⁺, the rate at y⁺ when the tableau has it (first same
/// as last), and err.
type Trial<S, O> = (S, Option<Rate<S, O>>, f64);

/// The most stages a [`Tableau`] of [`EmbeddedStepper`] may have (DOP853
/// has 12). A tableau of more is refused when the stepper is compiled
/// (`EmbeddedStepper::new`), not at run time.
pub const MAX_STAGES: usize = 16;

impl<const S: usize> Tableau<S> {
    /// Rate evaluations of one trial step (the stages after the first).
    pub const fn trial_evaluations(&self) -> usize {
        S - 1
    }

    /// The tableau with its stage count as a length, not a type parameter.
    fn stages(&self) -> Stages<'_> {
        Stages {
            c: &self.c,
            a: &self.a,
            solution: self.solution,
            error: self.error,
            step: self.step,
        }
    }
}

/// A [`Tableau`] of any stage count, as the stepper's core reads it: one
/// compiled stepper per system serves every tableau (Dormand–Prince 5(4)
/// and DOP853 alike), and its stage loop runs over a length, so that the
/// compiler does not unroll the loop, with the whole system's rate inlined,
/// once per stage (docs/performance.md#size-and-rebuild-what-was-tried-measured).
#[derive(Debug, Clone, Copy)]
struct Stages<'a> {
    c: &'a [f64],
    a: &'a [Weights],
    solution: Solution,
    error: ErrorEstimate,
    step: StepRule,
}

impl Stages<'_> {
    /// One trial step of size `h` from `(t, y)` with first stage `k1`,
    /// measured against `control`'s tolerances; `k` holds the stages
    /// (k₀ … k_{s−1}, each written before it is read).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)] // the step's inputs, and the stage storage
    fn trial<T: Scalar, Sys: System<T>>(
        &self,
        system: &Sys,
        t: T,
        y: &Sys::State,
        k1: &Sys::State,
        h: T,
        control: &StepControl<T>,
        k: &mut [Sys::State; MAX_STAGES],
    ) -> Result<Trial<Sys::State, Sys::Output>, EvalError> {
        let stages = self.c.len();
        k[0] = k1.clone();
        let mut last = None;
        let mut y_last = None;
        for i in 1..stages {
            let mut yi = y.clone();
            for &(j, a) in self.a[i] {
                yi.add_scaled(lit::<T>(a) * h, &k[j]);
            }
            let ti = if self.c[i] == 1.0 {
                t + h
            } else {
                t + lit::<T>(self.c[i]) * h
            };
            if i + 1 == stages && self.solution == Solution::LastStage {
                let rate = system.rate(ti, &yi)?;
                k[i] = rate.derivative.clone();
                last = Some(rate);
                y_last = Some(yi);
            } else {
                k[i] = system.rate(ti, &yi)?.derivative;
            }
        }
        // Σ bᵢkᵢ, for a solution or an error estimate that needs it.
        let weighted = |b: Weights, k: &[Sys::State; MAX_STAGES]| {
            let mut sum = k1.zeroed();
            for &(j, w) in b {
                sum.add_scaled(lit::<T>(w), &k[j]);
            }
            sum
        };
        let (y_next, slope) = match (self.solution, y_last) {
            (Solution::Weights(b), _) => {
                let slope = weighted(b, k);
                (offset(y, h, &slope), Some(slope))
            }
            (Solution::LastStage, Some(y_next)) => (y_next, None),
            // A tableau of one stage has no last stage apart from the
            // first: its solution is y itself.
            (Solution::LastStage, None) => (y.clone(), None),
        };
        let embedded = |e: Weights, k: &[Sys::State; MAX_STAGES]| {
            let mut err = k1.zeroed();
            for &(j, w) in e {
                err.add_scaled(lit::<T>(w) * h, &k[j]);
            }
            to_f64(Sys::State::error_ratio(
                &err,
                y,
                &y_next,
                control.atol(),
                control.rtol(),
            ))
        };
        let err = match self.error {
            ErrorEstimate::Embedded(e) => embedded(e, k),
            ErrorEstimate::Hairer53 { e5, e3 } => {
                let r5 = embedded(e5, k);
                let mut e3_sum = match slope {
                    Some(s) => s,
                    None => weighted(self.a[stages - 1], k),
                };
                for &(j, w) in e3 {
                    e3_sum.add_scaled(lit::<T>(w), &k[j]);
                }
                let e3_vec = offset(&e3_sum.zeroed(), h, &e3_sum);
                let r3 = to_f64(Sys::State::error_ratio(
                    &e3_vec,
                    y,
                    &y_next,
                    control.atol(),
                    control.rtol(),
                ));
                let deno = ComplexField::sqrt(r5 * r5 + 0.01 * r3 * r3);
                if deno > 0.0 { r5 * r5 / deno } else { 0.0 }
            }
        };
        Ok((y_next, last, err))
    }
}

/// The running state of an embedded Runge–Kutta integration with tableau
/// `tableau`: the proposed next step size, the cached first stage and the
/// evaluation count. Built by [`crate::DormandPrince45::stepper`],
/// [`crate::Dop853::stepper`], or [`EmbeddedStepper::new`] for a tableau
/// of one's own (of at most [`MAX_STAGES`] stages).
#[derive(Clone)]
pub struct EmbeddedStepper<T: Scalar, Sys: System<T>, const S: usize> {
    tableau: &'static Tableau<S>,
    core: StepperCore<T, Sys>,
}

impl<T: Scalar, Sys: System<T>, const S: usize> EmbeddedStepper<T, Sys, S> {
    /// A stepper for `tableau` with the tolerances and step bounds of
    /// `control`, starting from its `h_initial`. A tableau of no stage or
    /// of more than [`MAX_STAGES`] does not compile.
    pub fn new(tableau: &'static Tableau<S>, control: StepControl<T>) -> Self {
        const { assert!(S >= 1 && S <= MAX_STAGES, "a tableau has 1 to MAX_STAGES (16) stages") };
        Self {
            tableau,
            core: StepperCore {
                control,
                h: control.h_initial(),
                first: None,
                stages: None,
                evaluations: 0,
                after_rejection: false,
            },
        }
    }
}

/// The tableau's name, the proposed step size, the evaluations so far.
impl<T: Scalar, Sys: System<T>, const S: usize> core::fmt::Debug for EmbeddedStepper<T, Sys, S> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("EmbeddedStepper")
            .field("tableau", &self.tableau.name)
            .field("h", &to_f64(self.core.h))
            .field("evaluations", &self.core.evaluations)
            .field("after_rejection", &self.core.after_rejection)
            .finish_non_exhaustive()
    }
}

/// What an [`EmbeddedStepper`] carries from step to step, whatever its
/// tableau: it is compiled once per system and scalar type, not once per
/// tableau.
#[derive(Clone)]
struct StepperCore<T: Scalar, Sys: System<T>> {
    control: StepControl<T>,
    h: T,
    first: Option<Rate<Sys::State, Sys::Output>>,
    /// The stages kᵢ of a trial step, allocated on the stepper's first step
    /// (a copy of the state each; every trial writes the ones it reads).
    stages: Option<[Sys::State; MAX_STAGES]>,
    evaluations: usize,
    after_rejection: bool,
}

impl<T: Scalar, Sys: System<T>> StepperCore<T, Sys> {
    /// One accepted step of `tab` from `(t, y)`, not past `t_max`. Not
    /// inlined: the stepper of every tableau calls this one copy.
    #[inline(never)]
    fn advance(
        &mut self,
        tab: &Stages<'_>,
        system: &Sys,
        t: T,
        y: &Sys::State,
        t_max: T,
    ) -> Result<AcceptedStep<T, Sys::State, Sys::Output>, SimError> {
        let first = match self.first.take() {
            Some(rate) => rate,
            None => {
                self.evaluations += 1;
                rate_out_of_line(system, t, y)?
            }
        };
        let c = self.control;
        let k = self
            .stages
            .get_or_insert_with(|| core::array::from_fn(|_| first.derivative.clone()));
        loop {
            let remaining = t_max - t;
            let mut h = self.h.min(c.h_max());
            let last = h >= remaining;
            if last {
                h = remaining;
            }
            self.evaluations += tab.c.len() - 1;
            let (y_next, rate_at_end, err) = tab.trial(system, t, y, &first.derivative, h, &c, k)?;
            if !err.is_finite() {
                return Err(SimError::NonFiniteState { t: to_f64(t + h) });
            }
            if err <= 1.0 {
                let t_next = if last { t_max } else { t + h };
                let next_first = match rate_at_end {
                    Some(rate) => rate,
                    None => {
                        self.evaluations += 1;
                        rate_out_of_line(system, t_next, &y_next)?
                    }
                };
                if !last {
                    let mut factor = tab.step.factor(err);
                    if tab.step.no_growth_after_rejection && self.after_rejection {
                        factor = factor.min(1.0);
                    }
                    self.h = h * lit::<T>(factor);
                }
                self.after_rejection = false;
                self.first = Some(next_first);
                return Ok(AcceptedStep {
                    t: t_next,
                    state: y_next,
                    output_at_start: first.output,
                    h,
                });
            }
            self.after_rejection = true;
            self.h = h * lit::<T>(tab.step.factor(err));
            if self.h < c.h_min() {
                return Err(SimError::StepSizeTooSmall {
                    t: to_f64(t),
                    h: to_f64(self.h),
                    h_min: to_f64(c.h_min()),
                });
            }
        }
    }
}

/// The rate outside the stage loop (a run's first, and DOP853's at each
/// accepted y⁺), called rather than inlined: the stage loop keeps the one
/// inlined copy of the system's rate, and the stepper is that much smaller
/// to compile (one call per step at most, against 11 inlined stages).
#[inline(never)]
fn rate_out_of_line<T: Scalar, Sys: System<T>>(
    system: &Sys,
    t: T,
    y: &Sys::State,
) -> Result<Rate<Sys::State, Sys::Output>, EvalError> {
    system.rate(t, y)
}

impl<T: Scalar, Sys: System<T>, const S: usize> Stepper<T, Sys> for EmbeddedStepper<T, Sys, S> {
    fn advance(
        &mut self,
        system: &Sys,
        t: T,
        y: &Sys::State,
        t_max: T,
    ) -> Result<AcceptedStep<T, Sys::State, Sys::Output>, SimError> {
        self.core.advance(&self.tableau.stages(), system, t, y, t_max)
    }

    fn evaluations(&self) -> usize {
        self.core.evaluations
    }
}
