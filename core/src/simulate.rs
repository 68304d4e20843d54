//! Running a system over a horizon and handing each step to a recorder.

use alloc::format;

#[cfg(feature = "std")]
use crate::step_control::Stepper;
use crate::{Dop853, DormandPrince45, ParameterError, Scalar, error::require_positive, to_f64};
#[cfg(feature = "std")]
use crate::{Rk4, SimError, System};

/// Which integrator a run uses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Integrator<T> {
    /// Fixed-step RK4 with step `h` ([method §7](crate::method#7-canonical-scenarios): h = 1e-3).
    Rk4 {
        /// Step size.
        h: T,
    },
    /// Adaptive Dormand–Prince 5(4).
    DormandPrince45(DormandPrince45<T>),
    /// Adaptive Dormand–Prince 8(5,3) (DOP853).
    Dop853(Dop853<T>),
}

/// Horizon, integrator and record interval of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSettings<T> {
    /// Start time.
    pub t0: T,
    /// End time (> t0).
    pub t_end: T,
    /// The integrator.
    pub integrator: Integrator<T>,
    /// Record every K-th step (K ≥ 1); the last step is always recorded.
    pub record_every: usize,
}

impl<T: Scalar> RunSettings<T> {
    /// The most integration steps a run may take: 10¹², far beyond any run
    /// this library is meant for (about a day at 10⁷ steps/s) and well below
    /// 2⁵³, so that step times t0 + n·h stay exact in n. [`Self::validate`]
    /// refuses an RK4 horizon needing more, and an adaptive run that reaches
    /// it ends with an error. Commands set much lower limits of their own
    /// (`dobc run --max-steps`). On a 32-bit target (a microcontroller) it
    /// is `usize::MAX`, about 4.3 · 10⁹.
    pub const MAX_STEPS: usize = {
        const WANTED: u64 = 1_000_000_000_000;
        if WANTED > usize::MAX as u64 {
            usize::MAX
        } else {
            WANTED as usize
        }
    };

    /// Fixed-step RK4 from 0 to `t_end` with step `h`, recording every step.
    pub fn rk4(t_end: T, h: T) -> Result<Self, ParameterError> {
        let s = Self {
            t0: T::zero(),
            t_end,
            integrator: Integrator::Rk4 { h },
            record_every: 1,
        };
        s.validate()?;
        Ok(s)
    }

    /// Checks the horizon, step and record interval.
    pub fn validate(&self) -> Result<(), ParameterError> {
        crate::error::require_finite("t0", to_f64(self.t0))?;
        let span = to_f64(self.t_end) - to_f64(self.t0);
        if !(span.is_finite() && span > 0.0) {
            return Err(ParameterError::new(
                "t_end",
                to_f64(self.t_end),
                format!("finite and > t0 = {}", to_f64(self.t0)),
            ));
        }
        if let Integrator::Rk4 { h } = self.integrator {
            require_positive("dt", to_f64(h))?;
            if to_f64(h) > span {
                return Err(ParameterError::new("dt", to_f64(h), format!("<= t_end - t0 = {span}")));
            }
            let steps = nalgebra::ComplexField::ceil(span / to_f64(h));
            if steps.is_nan() || steps > Self::MAX_STEPS as f64 {
                return Err(ParameterError::new(
                    "dt",
                    to_f64(h),
                    format!(
                        "large enough that (t_end - t0) / dt = {steps:e} steps stays <= RunSettings::MAX_STEPS = {:e}",
                        Self::MAX_STEPS as f64
                    ),
                ));
            }
        }
        if self.record_every == 0 {
            return Err(ParameterError::new("record_every", 0.0, ">= 1"));
        }
        Ok(())
    }
}

/// Receives the steps of a run (argmin's `Observe`, for runs).
///
/// [`Recorder::observe`] sees every step (for metrics at full resolution);
/// [`Recorder::record`] only the rows due by [`RunSettings::record_every`]
/// and the last one. Both get the time, the state and the signals there.
///
/// Needs the `std` feature (a recorder writes through `std::io`).
#[cfg(feature = "std")]
pub trait Recorder<T, S, O> {
    /// Records one row.
    fn record(&mut self, t: T, state: &S, output: &O) -> std::io::Result<()>;

    /// Sees every evaluated step, recorded or not, before `record`.
    fn observe(&mut self, _t: T, _state: &S, _output: &O) {}
}

#[cfg(feature = "std")]
impl<T, S, O, F: FnMut(T, &S, &O) -> std::io::Result<()>> Recorder<T, S, O> for F {
    #[inline]
    fn record(&mut self, t: T, state: &S, output: &O) -> std::io::Result<()> {
        self(t, state, output)
    }
}

/// A recorder that keeps nothing.
#[cfg(feature = "std")]
#[derive(Debug, Clone, Copy, Default)]
pub struct Discard;

#[cfg(feature = "std")]
impl<T, S, O> Recorder<T, S, O> for Discard {
    #[inline]
    fn record(&mut self, _t: T, _state: &S, _output: &O) -> std::io::Result<()> {
        Ok(())
    }
}

/// A recorder that calls `f(t, state, output)` on every evaluated step
/// ([`Recorder::observe`]) and records no rows: watching a signal without
/// writing a [`Recorder`] with an empty `record`. Write the closure's
/// reference arguments as `&_` or `&Type` (not a bare `_`), so that it
/// accepts the borrow of every step.
///
/// ```
/// use dobc_core::nalgebra::Vector2;
/// use dobc_core::{Recorder, watch};
/// let mut max_u = 0.0_f64;
/// let mut w = watch(|_t: f64, _x: &Vector2<f64>, u: &f64| max_u = max_u.max(u.abs()));
/// w.observe(0.0, &Vector2::zeros(), &-2.5);
/// w.record(0.0, &Vector2::zeros(), &-2.5)?; // keeps nothing
/// drop(w);
/// assert_eq!(max_u, 2.5);
/// # Ok::<(), std::io::Error>(())
/// ```
///
/// Needs the `std` feature.
#[cfg(feature = "std")]
pub fn watch<F>(f: F) -> Watcher<F> {
    Watcher(f)
}

/// The recorder [`watch`] returns: the closure it calls on every step.
#[cfg(feature = "std")]
#[derive(Debug, Clone, Copy)]
pub struct Watcher<F>(pub F);

#[cfg(feature = "std")]
impl<T, S, O, F: FnMut(T, &S, &O)> Recorder<T, S, O> for Watcher<F> {
    #[inline]
    fn record(&mut self, _t: T, _state: &S, _output: &O) -> std::io::Result<()> {
        Ok(())
    }

    #[inline]
    fn observe(&mut self, t: T, state: &S, output: &O) {
        (self.0)(t, state, output)
    }
}

/// Where a completed run ended.
#[derive(Debug, Clone, PartialEq)]
pub struct RunEnd<T, S, O> {
    /// Final time (t_end).
    pub t: T,
    /// Final state.
    pub state: S,
    /// Signals at the final state.
    pub output: O,
    /// Accepted integration steps.
    pub steps: usize,
    /// Right-hand-side evaluations (every stage, accepted or rejected, and
    /// the final evaluation at t_end for the last row).
    pub evaluations: usize,
    /// Rows handed to the recorder.
    pub rows: usize,
}

/// Row bookkeeping shared by the drivers: every K-th step is recorded (a
/// countdown, not a division per step). The time and state of the most
/// recent unrecorded step are kept, not its signals: when a run ends in an
/// error, that step's row is evaluated again (the systems are pure, so the
/// signals are the same) and written, so the record always ends at the last
/// state the run could evaluate. `P` is what else a driver needs to evaluate
/// a row again (the sampled loop's sample period; nothing for the others).
#[cfg(feature = "std")]
pub(crate) struct Rows<'r, T, S, R, P = ()> {
    recorder: &'r mut R,
    every: usize,
    /// Steps to skip before the next recorded one (0: the next is due).
    until_due: usize,
    rows: usize,
    unrecorded: Option<(T, S, P)>,
}

#[cfg(feature = "std")]
impl<'r, T: Copy, S: Clone, R, P> Rows<'r, T, S, R, P> {
    /// Rows for `recorder`, recording every `every`-th step from the first.
    pub(crate) fn new(recorder: &'r mut R, every: usize) -> Self {
        Self {
            recorder,
            // The settings' `validate` refuses 0; 1 keeps the countdown
            // defined whatever a caller passes.
            every: every.max(1),
            until_due: 0,
            rows: 0,
            unrecorded: None,
        }
    }

    /// Rows written so far.
    pub(crate) fn count(&self) -> usize {
        self.rows
    }

    /// Hands one evaluated step to the recorder: `observe` always, `record`
    /// when the step is due (otherwise `again` is kept with its time and
    /// state, for [`Rows::fail`]).
    #[inline]
    pub(crate) fn push<O>(&mut self, t: T, state: &S, output: &O, again: P) -> std::io::Result<()>
    where
        R: Recorder<T, S, O>,
    {
        self.recorder.observe(t, state, output);
        if self.until_due == 0 {
            self.until_due = self.every - 1;
            self.unrecorded = None;
            self.rows += 1;
            self.recorder.record(t, state, output)
        } else {
            self.until_due -= 1;
            self.unrecorded = Some((t, state.clone(), again));
            Ok(())
        }
    }

    /// Writes the last row of a completed run, due or not.
    pub(crate) fn finish<O>(&mut self, t: T, state: &S, output: &O) -> std::io::Result<()>
    where
        R: Recorder<T, S, O>,
    {
        self.unrecorded = None;
        self.recorder.observe(t, state, output);
        self.rows += 1;
        self.recorder.record(t, state, output)
    }

    /// Ends a failed run: writes the row of the last evaluated step if it was
    /// not recorded (its signals from `output_at`), then returns `err`.
    pub(crate) fn fail<O, V>(
        &mut self,
        err: SimError,
        output_at: impl FnOnce(T, &S, P) -> Option<O>,
    ) -> Result<V, SimError>
    where
        R: Recorder<T, S, O>,
    {
        if let Some((t, s, again)) = self.unrecorded.take() {
            if let Some(o) = output_at(t, &s, again) {
                self.rows += 1;
                self.recorder.record(t, &s, &o)?;
            }
        }
        Err(err)
    }
}

/// Simulates `system` from `y0` over `settings`, handing rows to `recorder`.
///
/// Each step's first stage is the evaluation at the step's own (t, y), so the
/// signals recorded there are the controller's output at the recorded state
/// ([method §8](crate::method#8-the-run-record-csv-contract)) at no extra cost. With RK4 the times are `t0 + n·h` (not an
/// accumulated sum), and the last step ends exactly at `t_end`. A run that
/// fails writes its record up to the last state it could evaluate, then
/// returns the error. When `record_every` skipped that state's row, its
/// signals are evaluated again from the state (a [`System`] is a function
/// of (t, state) alone), not kept from every step.
///
/// Needs the `std` feature (the [`Recorder`] writes through `std::io`).
#[cfg(feature = "std")]
pub fn simulate<T, S, R>(
    system: &S,
    y0: S::State,
    settings: &RunSettings<T>,
    recorder: &mut R,
) -> Result<RunEnd<T, S::State, S::Output>, SimError>
where
    T: Scalar,
    S: System<T>,
    R: Recorder<T, S::State, S::Output>,
{
    settings.validate()?;
    let mut rows = Rows::new(recorder, settings.record_every);
    let driven = match settings.integrator {
        Integrator::Rk4 { h } => run_rk4(system, y0, settings, h, &mut rows)?,
        Integrator::DormandPrince45(dp) => run_stepper(system, y0, settings, dp.stepper::<S>(), &mut rows)?,
        Integrator::Dop853(dp) => run_stepper(system, y0, settings, dp.stepper::<S>(), &mut rows)?,
    };
    finish_run(system, driven, rows)
}

/// [`simulate`] with [`RunSettings::rk4`]`(t_end, h)`: fixed-step RK4 from
/// 0 to `t_end`, every step recorded; the same rows, end and errors
/// (`t_end`, `dt`). What it does not compile is the adaptive drivers,
/// which [`simulate`] carries once per system type whatever the settings:
/// a caller that only ever runs RK4 (a check on dual numbers, say) keeps
/// its binary free of them.
///
/// Needs the `std` feature (the [`Recorder`] writes through `std::io`).
#[cfg(feature = "std")]
pub fn simulate_rk4<T, S, R>(
    system: &S,
    y0: S::State,
    t_end: T,
    h: T,
    recorder: &mut R,
) -> Result<RunEnd<T, S::State, S::Output>, SimError>
where
    T: Scalar,
    S: System<T>,
    R: Recorder<T, S::State, S::Output>,
{
    let settings = RunSettings::rk4(t_end, h)?;
    let mut rows = Rows::new(recorder, settings.record_every);
    let driven = run_rk4(system, y0, &settings, h, &mut rows)?;
    finish_run(system, driven, rows)
}

/// Simulates `system` from `y0` as [`simulate`] does, advanced by the
/// caller's `stepper` (a method of one's own, or an [`crate::EmbeddedStepper`]
/// with a tableau of one's own) in place of the settings' integrator:
/// `settings` gives the horizon and the record interval (its `integrator`
/// is checked, as [`RunSettings::validate`] does, but not used). Each row
/// holds the signals of a step's first stage (the stepper's
/// `output_at_start`); [`RunEnd::evaluations`] is the stepper's count and
/// the final evaluation at t_end. The example is at [`Stepper`].
///
/// Needs the `std` feature (the [`Recorder`] writes through `std::io`).
#[cfg(feature = "std")]
pub fn simulate_with<T, S, A, R>(
    system: &S,
    y0: S::State,
    settings: &RunSettings<T>,
    stepper: A,
    recorder: &mut R,
) -> Result<RunEnd<T, S::State, S::Output>, SimError>
where
    T: Scalar,
    S: System<T>,
    A: Stepper<T, S>,
    R: Recorder<T, S::State, S::Output>,
{
    settings.validate()?;
    let mut rows = Rows::new(recorder, settings.record_every);
    let driven = run_stepper(system, y0, settings, stepper, &mut rows)?;
    finish_run(system, driven, rows)
}

/// The last row of a driven run: the evaluation at its end.
#[cfg(feature = "std")]
fn finish_run<T, S, R>(
    system: &S,
    (t, y, steps, evaluations): Driven<T, S::State>,
    mut rows: Rows<'_, T, S::State, R>,
) -> Result<RunEnd<T, S::State, S::Output>, SimError>
where
    T: Scalar,
    S: System<T>,
    R: Recorder<T, S::State, S::Output>,
{
    match system.rate(t, &y) {
        Ok(last) => {
            rows.finish(t, &y, &last.output)?;
            Ok(RunEnd {
                t,
                state: y,
                output: last.output,
                steps,
                evaluations: evaluations + 1,
                rows: rows.count(),
            })
        }
        Err(e) => rows.fail(e.into(), output_of(system)),
    }
}

/// The signals of `system` at a step evaluated before (for [`Rows::fail`]).
#[cfg(feature = "std")]
fn output_of<T: Scalar, S: System<T>>(system: &S) -> impl FnOnce(T, &S::State, ()) -> Option<S::Output> + '_ {
    move |t, y, ()| system.rate(t, y).ok().map(|r| r.output)
}

/// Where a driver stopped: time, state, accepted steps, evaluations.
#[cfg(feature = "std")]
type Driven<T, S> = (T, S, usize, usize);

#[cfg(feature = "std")]
fn run_rk4<T, S, R>(
    system: &S,
    y0: S::State,
    settings: &RunSettings<T>,
    h: T,
    rows: &mut Rows<'_, T, S::State, R>,
) -> Result<Driven<T, S::State>, SimError>
where
    T: Scalar,
    S: System<T>,
    R: Recorder<T, S::State, S::Output>,
{
    use crate::OdeState;
    let span = settings.t_end - settings.t0;
    // Whole steps, unless the horizon is not a multiple of h (within 1e-9 h),
    // in which case one shorter last step ends the run at t_end.
    let ratio = to_f64(span) / to_f64(h);
    let n_steps = if (ratio - ratio.round()).abs() < 1e-9 {
        ratio.round() as usize
    } else {
        ratio.ceil() as usize
    };
    let time = |n: usize| {
        if n == n_steps {
            settings.t_end
        } else {
            settings.t0 + h * crate::lit::<T>(n as f64)
        }
    };
    let mut y = y0;
    // The terms of t alone at the step's first stage: those of the step
    // before's last stage when the two times are the same number (always,
    // when t_{n+1} − t_n is exact; see `Rk4::step_from_to`), else new. (A
    // dual number compares by its value: a time with derivative parts of
    // its own, which no driver here makes, would keep t + h's.)
    let mut at_t = system.time_terms(time(0));
    for n in 0..n_steps {
        let t = time(n);
        let first = match system.rate_at(t, &at_t, &y) {
            Ok(r) => r,
            Err(e) => return rows.fail(e.into(), output_of(system)),
        };
        rows.push(t, &y, &first.output, ())?;
        let t_next = time(n + 1);
        let h = t_next - t;
        let end_t = t + h;
        let end = system.time_terms(end_t);
        let next = match Rk4.step_from_to(system, t, &y, &first.derivative, h, &end) {
            Ok(next) => next,
            Err(e) => return rows.fail(e.into(), output_of(system)),
        };
        if !next.is_finite() {
            return rows.fail(SimError::NonFiniteState { t: to_f64(t_next) }, output_of(system));
        }
        y = next;
        at_t = if end_t == t_next {
            end
        } else {
            system.time_terms(t_next)
        };
    }
    Ok((settings.t_end, y, n_steps, 4 * n_steps))
}

#[cfg(feature = "std")]
fn run_stepper<T, S, R, A>(
    system: &S,
    y0: S::State,
    settings: &RunSettings<T>,
    mut stepper: A,
    rows: &mut Rows<'_, T, S::State, R>,
) -> Result<Driven<T, S::State>, SimError>
where
    T: Scalar,
    S: System<T>,
    R: Recorder<T, S::State, S::Output>,
    A: Stepper<T, S>,
{
    use crate::OdeState;
    let mut t = settings.t0;
    let mut y = y0;
    let mut n = 0;
    while t < settings.t_end {
        if n >= RunSettings::<T>::MAX_STEPS {
            let err = SimError::Parameter(ParameterError::new(
                "steps",
                n as f64,
                format!("<= RunSettings::MAX_STEPS = {}", RunSettings::<T>::MAX_STEPS),
            ));
            return rows.fail(err, output_of(system));
        }
        let step = match stepper.advance(system, t, &y, settings.t_end) {
            Ok(s) => s,
            Err(e) => return rows.fail(e, output_of(system)),
        };
        rows.push(t, &y, &step.output_at_start, ())?;
        if !step.state.is_finite() {
            return rows.fail(SimError::NonFiniteState { t: to_f64(step.t) }, output_of(system));
        }
        t = step.t;
        y = step.state;
        n += 1;
    }
    Ok((t, y, n, stepper.evaluations()))
}
