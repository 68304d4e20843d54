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

/// `system`'s rate at `(t, y)` for a stage of [`Tableau::trial`] and for
/// [`EmbeddedStepper::advance`]'s first and last evaluations. In `f64`
/// (the runs) the closed loop stays inlined into every stage: called out
/// of line, `dobc run pendulum-sat` with DOP853 or Dormand–Prince 5(4)
/// executed 7–8 % more instructions (callgrind, whole process, measured).
/// In any other scalar (dual numbers: the verifiers) it is
/// called out of line ([`rate_out_of_line`]), one copy per system type
/// instead of one inlined into each of a trial's 6 (Dormand–Prince 5(4))
/// or 11 (DOP853) stages in every stepper copy: the `dobc` binary is
/// smaller for it (docs/performance.md#binary-size, measured). The type
/// test is on constants and folds away; the arithmetic, so every result,
/// is the same either way.
#[inline(always)]
fn rate_of<T: Scalar, Sys: System<T>>(
    system: &Sys,
    t: T,
    y: &Sys::State,
) -> Result<Rate<Sys::State, Sys::Output>, EvalError> {
    if core::any::TypeId::of::<T>() == core::any::TypeId::of::<f64>() {
        system.rate(t, y)
    } else {
        rate_out_of_line(system, t, y)
    }
}

/// `system`'s rate at `(t, y)`, never inlined (see [`rate_of`]).
#[inline(never)]
fn rate_out_of_line<T: Scalar, Sys: System<T>>(
    system: &Sys,
    t: T,
    y: &Sys::State,
) -> Result<Rate<Sys::State, Sys::Output>, EvalError> {
    system.rate(t, y)
}

/// One trial step: y⁺, the rate at y⁺ when the tableau has it (first same
/// as last), and err.
type Trial<S, O> = (S, Option<Rate<S, O>>, f64);

impl<const S: usize> Tableau<S> {
    /// Rate evaluations of one trial step (the stages after the first).
    pub const fn trial_evaluations(&self) -> usize {
        S - 1
    }

    /// One trial step of size `h` from `(t, y)` with first stage `k1`,
    /// measured against `control`'s tolerances.
    #[inline(always)]
    fn trial<T: Scalar, Sys: System<T>>(
        &self,
        system: &Sys,
        t: T,
        y: &Sys::State,
        k1: &Sys::State,
        h: T,
        control: &StepControl<T>,
    ) -> Result<Trial<Sys::State, Sys::Output>, EvalError> {
        // The stages; every entry is written before it is read (stage i
        // reads k₀ … k_{i−1} only), the initial copies only give the array
        // its shape.
        let mut k: [Sys::State; S] = core::array::from_fn(|_| k1.clone());
        let mut last = None;
        let mut y_last = None;
        for i in 1..S {
            let mut yi = y.clone();
            for &(j, a) in self.a[i] {
                yi.add_scaled(lit::<T>(a) * h, &k[j]);
            }
            let ti = if self.c[i] == 1.0 {
                t + h
            } else {
                t + lit::<T>(self.c[i]) * h
            };
            if i + 1 == S && self.solution == Solution::LastStage {
                let rate = rate_of(system, ti, &yi)?;
                k[i] = rate.derivative.clone();
                last = Some(rate);
                y_last = Some(yi);
            } else {
                k[i] = rate_of(system, ti, &yi)?.derivative;
            }
        }
        // Σ bᵢkᵢ, for a solution or an error estimate that needs it.
        let weighted = |b: Weights| {
            let mut sum = k1.zeroed();
            for &(j, w) in b {
                sum.add_scaled(lit::<T>(w), &k[j]);
            }
            sum
        };
        let (y_next, slope) = match (self.solution, y_last) {
            (Solution::Weights(b), _) => {
                let slope = weighted(b);
                (offset(y, h, &slope), Some(slope))
            }
            (Solution::LastStage, Some(y_next)) => (y_next, None),
            // A tableau of one stage has no last stage apart from the
            // first: its solution is y itself.
            (Solution::LastStage, None) => (y.clone(), None),
        };
        let embedded = |e: Weights| {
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
            ErrorEstimate::Embedded(e) => embedded(e),
            ErrorEstimate::Hairer53 { e5, e3 } => {
                let r5 = embedded(e5);
                let mut e3_sum = match slope {
                    Some(s) => s,
                    None => weighted(self.a[S - 1]),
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
/// of one's own.
#[derive(Debug, Clone)]
pub struct EmbeddedStepper<T: Scalar, Sys: System<T>, const S: usize> {
    tableau: &'static Tableau<S>,
    control: StepControl<T>,
    h: T,
    first: Option<Rate<Sys::State, Sys::Output>>,
    evaluations: usize,
    after_rejection: bool,
}

impl<T: Scalar, Sys: System<T>, const S: usize> EmbeddedStepper<T, Sys, S> {
    /// A stepper for `tableau` with the tolerances and step bounds of
    /// `control`, starting from its `h_initial`.
    pub fn new(tableau: &'static Tableau<S>, control: StepControl<T>) -> Self {
        Self {
            tableau,
            control,
            h: control.h_initial(),
            first: None,
            evaluations: 0,
            after_rejection: false,
        }
    }
}

impl<T: Scalar, Sys: System<T>, const S: usize> Stepper<T, Sys> for EmbeddedStepper<T, Sys, S> {
    fn advance(
        &mut self,
        system: &Sys,
        t: T,
        y: &Sys::State,
        t_max: T,
    ) -> Result<AcceptedStep<T, Sys::State, Sys::Output>, SimError> {
        let first = match self.first.take() {
            Some(rate) => rate,
            None => {
                self.evaluations += 1;
                rate_of(system, t, y)?
            }
        };
        let c = self.control;
        let tab = self.tableau;
        loop {
            let remaining = t_max - t;
            let mut h = self.h.min(c.h_max());
            let last = h >= remaining;
            if last {
                h = remaining;
            }
            self.evaluations += tab.trial_evaluations();
            let (y_next, rate_at_end, err) = tab.trial(system, t, y, &first.derivative, h, &c)?;
            if !err.is_finite() {
                return Err(SimError::NonFiniteState { t: to_f64(t + h) });
            }
            if err <= 1.0 {
                let t_next = if last { t_max } else { t + h };
                let next_first = match rate_at_end {
                    Some(rate) => rate,
                    None => {
                        self.evaluations += 1;
                        rate_of(system, t_next, &y_next)?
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

    fn evaluations(&self) -> usize {
        self.evaluations
    }
}
