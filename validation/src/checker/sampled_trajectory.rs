//! The sampled-data check: V along a run of the digital loop (method §11).
//!
//! # What is claimed
//!
//! In the sampled-data loop ([`dobc_core::DigitalLoop`]) u is computed at
//! t_k from x(t_k) and held over the sample [t_k, t_k + Ts). Within the
//! sample the loop is an ordinary smooth ODE (the plant with u held; the
//! observer's held ODE), so V(t) = ½σ(t)² + ½d̃(t)² along it — with
//! d̂(t) = z(t) + p(x(t)) interpolating the estimate between the samples —
//! is twice differentiable, and by Taylor's theorem
//!
//! ```text
//! V_{k+1} − V_k = Ts V̇(t_k⁺) + ∫₀^Ts (V̇(t_k + s) − V̇(t_k⁺)) ds
//!              ≤ Ts V̇(t_k⁺) + ½ Ts² L_k,          L_k = sup over the sample of |V̈|
//! ```
//!
//! At t_k⁺ the held u equals the continuous law's u at x(t_k), and the
//! observer's held rate equals its continuous rate, so V̇(t_k⁺) is the
//! continuous loop's V̇ at the sample's state: Theorem 1 gives V̇(t_k⁺) ≤ B_k
//! (B = −η σ s(σ), or the input-to-state form). Hence the sampled claim
//!
//! ```text
//! V_{k+1} − V_k ≤ Ts B_k + ½ Ts² L_k                      (S)
//! ```
//!
//! (S) alone is only a statement about one sample: it holds for any Ts.
//! What makes it a stability claim is where the second-order term is
//! spent. V falls wherever Ts η |σ_k| s(σ_k) > ½ Ts² L_k; with s = sign that
//! is everywhere outside a band |σ| ≲ Ts L/(2η), and since σ moves by
//! Ts σ̇ in a sample (mean value theorem), a sample that can end on the
//! other side of σ = 0 starts within Ts max|σ̇| of it. Hence the band claim
//!
//! ```text
//! V_{k+1} > V_k + max(Ts B_k, 0)   only where   |σ_k| ≤ 2 Ts M_k,   M_k = max |σ̇| over the sample   (B)
//! ```
//!
//! (where B_k > 0, the input-to-state case, V may rise by all of (S)), and
//! after the first crossing σ stays within |σ| ≤ Ts max|σ̇|: the
//! quasi-sliding band, O(Ts). A too-large Ts breaks (B): the loop then
//! moves so far in a sample that V rises away from the surface (the pole
//! swings up, far outside any band).
//!
//! # How it is checked
//!
//! - at every sample, V̇(t_k⁺) ≤ B_k exactly (dual numbers, as the pointwise
//!   check): a design outside Theorem 1 (κ < 1/4, η ≤ 0) fails here;
//! - between samples, (S) with L_k estimated as twice the larger of |V̈| at
//!   the two ends of the sample (V̈ as the central difference, over
//!   δ = 10⁻³ Ts, of the exact V̇ along the held flow), plus the rounding
//!   allowance of the continuous check (8 ε max R, R = Σ|∂V/∂sᵢ||sᵢ| + V).
//!   The estimate is sound while V̈ changes across a sample by less than
//!   its own size (Ts |V⃛| < |V̈|): the regime in which holding u is a
//!   second-order perturbation. A too-large Ts leaves that regime, and (S)
//!   then fails — the band argument no longer applies;
//! - (B) at every sample, M_k the larger |σ̇| at the two ends of the sample;
//! - with s = sign, after the first sign change of σ at the samples, the
//!   band max |σ_k| against Ts · max|σ̇| over both ends of every sample.
//!
//! The plant's own integration error over a sample (RK4 substeps) is not
//! in the allowance: it is O(h⁵) a substep, far below ½Ts²L for the
//! substeps the scenarios use. The claim is made for exact measurement, an
//! actuator that does not limit the law's u, and no delay; with them the
//! check evaluates the same V and bound and reports what it finds (a limit
//! that bites breaks V̇(t_k⁺) ≤ B_k).

use crate::checker::claim::{Bound, LyapunovFunction};
use crate::checker::out_of_line::OutOfLine;
use crate::checker::pointwise::{PointError, PointReport, evaluate_with_rate, require_real};
use crate::checker::trajectory::{Chattering, WorstMargin, rounding_scale};
use dobc_core::nalgebra::SVector;
use dobc_core::{
    Controller, DigitalLoop, DigitalState, DisturbanceObserver, EvalError, Held, LoopOutput, LoopState, ParameterError,
    Plant, Rate, Reference, Rk4, SampledState, SampledSystem, StagePoint, StageTime, System, TruePlant, VectorFields,
    evaluate_stage, require_positive,
};
use num_dual::Dual64;

/// Horizon, sample period and plant substep of a sampled-data check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledTrajectorySettings {
    /// End time (from 0).
    pub t_end: f64,
    /// Sample period Ts.
    pub period: f64,
    /// The plant's RK4 step between samples (⌈Ts/dt⌉ substeps a sample, as
    /// [`dobc_core::simulate_sampled`] takes).
    pub dt: f64,
    /// Relative tolerance of the pointwise check at each sample.
    pub rtol: f64,
}

impl SampledTrajectorySettings {
    /// From 0 to `t_end`, sample period `period`, plant step `dt` (all
    /// finite, > 0; period ≤ t_end; at most `RunSettings::MAX_STEPS` samples).
    pub fn new(t_end: f64, period: f64, dt: f64) -> Result<Self, ParameterError> {
        require_positive("t_end", t_end)?;
        require_positive("period", period)?;
        require_positive("dt", dt)?;
        if period > t_end {
            return Err(ParameterError::new("period", period, format!("<= t_end = {t_end}")));
        }
        let samples = (t_end / period).ceil();
        if samples > dobc_core::RunSettings::<f64>::MAX_STEPS as f64 {
            return Err(ParameterError::new(
                "period",
                period,
                format!("such that t_end / period = {samples:e} stays <= RunSettings::MAX_STEPS"),
            ));
        }
        Ok(Self {
            t_end,
            period,
            dt,
            rtol: crate::checker::pointwise::DEFAULT_RTOL,
        })
    }
}

/// Where (S) was tightest: V's change over a sample against its allowance.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledRise<const N: usize> {
    /// The sample's time t_k.
    pub t: f64,
    /// The plant state there.
    pub x: SVector<f64, N>,
    /// V_k.
    pub v: f64,
    /// V_{k+1} − V_k.
    pub change: f64,
    /// Ts B_k (what Theorem 1 allows to first order).
    pub first_order: f64,
    /// ½ Ts² L_k, the sampling's second-order allowance.
    pub second_order: f64,
    /// The rounding allowance.
    pub tolerance: f64,
    /// σ_k.
    pub sigma: f64,
    /// 2 Ts M_k: the band within which V may spend the second-order term.
    pub band: f64,
}

impl<const N: usize> SampledRise<N> {
    /// (V_{k+1} − V_k − Ts B_k) / (½Ts²L_k + tolerance): above 1, (S) fails.
    pub fn ratio(&self) -> f64 {
        (self.change - self.first_order) / (self.second_order + self.tolerance)
    }
}

/// The outcome of a sampled-data check.
#[derive(Debug, Clone, PartialEq)]
pub struct SampledTrajectoryReport<const N: usize> {
    /// Samples taken.
    pub samples: usize,
    /// Ts.
    pub period: f64,
    /// V at the first sample.
    pub v_start: f64,
    /// V at the last evaluated sample.
    pub v_end: f64,
    /// The sample where (S) was tightest (largest ratio).
    pub tightest: Option<SampledRise<N>>,
    /// Samples where (S) failed.
    pub rise_violations: usize,
    /// The first of them.
    pub first_rise_violation: Option<SampledRise<N>>,
    /// The largest rise of V over one sample.
    pub largest_rise: f64,
    /// The worst margin B − V̇(t_k⁺) at the samples.
    pub worst_margin: Option<WorstMargin<N>>,
    /// Samples where V̇(t_k⁺) ≤ B_k failed.
    pub point_violations: usize,
    /// Samples where V rose beyond max(Ts B_k, 0) outside the band
    /// |σ_k| ≤ 2 Ts M_k (claim B).
    pub band_violations: usize,
    /// The first of them.
    pub first_band_violation: Option<SampledRise<N>>,
    /// The quasi-sliding band, for a claim with s = sign: after the first
    /// sign change of σ at the samples, max |σ_k| against Ts · max |σ̇|.
    pub band: Option<Chattering>,
    /// The error that ended the run early, with its time.
    pub ended_by: Option<(f64, PointError)>,
    /// Componentwise smallest plant state at the samples.
    pub x_min: SVector<f64, N>,
    /// Componentwise largest plant state at the samples.
    pub x_max: SVector<f64, N>,
    /// The largest |d̃| at the samples.
    pub max_abs_d_tilde: f64,
}

impl<const N: usize> SampledTrajectoryReport<N> {
    /// True when (S) and V̇(t_k⁺) ≤ B_k held at every sample, σ stayed in its
    /// band and the run completed.
    pub fn holds(&self) -> bool {
        self.rise_violations == 0
            && self.point_violations == 0
            && self.band_violations == 0
            && self.ended_by.is_none()
            && self.band.is_none_or(|b| b.band <= b.bound)
    }
}

/// The loop within one sample, as an ordinary [`System`] whose state is
/// the closed-loop state: the true plant with u held, the observer's held
/// ODE (measured x and u of the sample), the controller state held; its
/// signals are σ, d̂ (= z + p(x)) and d at the current state.
struct WithinSample<'a, P, O, C, R, const N: usize> {
    digital: &'a DigitalLoop<Dual64, N, P, O, C, R>,
    u: Dual64,
    x_measured: SVector<Dual64, N>,
}

impl<P, O, C, R, const N: usize> System<Dual64> for WithinSample<'_, P, O, C, R, N>
where
    P: TruePlant<Dual64, N>,
    O: DisturbanceObserver<Dual64, N>,
    C: Controller<Dual64, N>,
    R: Reference<Dual64, N>,
{
    type State = LoopState<Dual64, N, O::State, C::State>;
    type Output = LoopOutput<Dual64, N>;
    type TimeTerms = StageTime<Dual64, N>;

    fn time_terms(&self, t: Dual64) -> StageTime<Dual64, N> {
        let lp = &self.digital.closed_loop;
        StageTime::new(&lp.plant, &lp.reference, t)
    }

    fn rate(&self, t: Dual64, s: &Self::State) -> Result<Rate<Self::State, Self::Output>, EvalError> {
        self.rate_at(t, &self.time_terms(t), s)
    }

    fn rate_at(
        &self,
        t: Dual64,
        time: &StageTime<Dual64, N>,
        s: &Self::State,
    ) -> Result<Rate<Self::State, Self::Output>, EvalError> {
        let lp = &self.digital.closed_loop;
        // The loop's stage at the current state (the estimate, σ and the
        // truth there), with the sample's u held in place of the command.
        let point = StagePoint {
            time,
            seen: &s.x,
            truth_at: None,
            observer: &s.observer,
            controller: &s.controller,
        };
        let stage = evaluate_stage(&lp.plant, &lp.observer, &lp.controller, point, |_| Ok((self.u, ())))?;
        let held_terms = lp.plant.nominal().terms(&self.x_measured);
        let observer = lp
            .observer
            .derivative(t, &self.x_measured, &held_terms, &s.observer, self.u)?;
        if !held_terms.is_finite() {
            return Err(EvalError::non_finite_model("f, g1, g2", t, &self.x_measured));
        }
        Ok(Rate {
            derivative: LoopState {
                x: stage.truth.x_dot,
                observer,
                controller: dobc_core::OdeState::zeroed(&s.controller),
            },
            output: stage.output(),
        })
    }
}

/// V̇ exactly at (t, s) along the held flow, and V̈ there as the central
/// difference of V̇ over ±δ.
fn v_dot_and_v_ddot<L, S, V, const N: usize>(
    system: &L,
    claim: &V,
    t: f64,
    s: &S,
    delta: f64,
    rtol: f64,
) -> Result<(PointReport<N>, f64), PointError>
where
    L: System<Dual64, State = S, Output = LoopOutput<Dual64, N>>,
    S: dobc_core::OdeState<Dual64>,
    V: LyapunovFunction<Dual64, S, N>,
{
    let at = |t: f64, s: &S| -> Result<PointReport<N>, PointError> {
        let rate = system.rate(Dual64::from(t), s)?;
        evaluate_with_rate(system, claim, t, s, &rate, rtol)
    };
    let here = at(t, s)?;
    let td = Dual64::from(t);
    let stepped = OutOfLine(system);
    let (ahead, _) = Rk4.step(&stepped, td, s, Dual64::from(delta))?;
    let (behind, _) = Rk4.step(&stepped, td, s, Dual64::from(-delta))?;
    let v_ddot = (at(t + delta, &ahead)?.v_dot - at(t - delta, &behind)?.v_dot) / (2.0 * delta);
    Ok((here, v_ddot))
}

/// Runs the digital loop `digital` (on [`Dual64`], real states) from `y0`
/// and checks the sampled claim (S) of `claim` along it (module
/// documentation).
pub fn check_sampled_trajectory<P, O, C, R, V, const N: usize>(
    digital: &DigitalLoop<Dual64, N, P, O, C, R>,
    claim: &V,
    y0: SampledState<SVector<Dual64, N>, DigitalState<Dual64, O::State, C::State>>,
    settings: &SampledTrajectorySettings,
) -> Result<SampledTrajectoryReport<N>, PointError>
where
    P: TruePlant<Dual64, N>,
    O: DisturbanceObserver<Dual64, N>,
    C: Controller<Dual64, N>,
    R: Reference<Dual64, N>,
    V: LyapunovFunction<Dual64, LoopState<Dual64, N, O::State, C::State>, N>,
{
    require_real(&y0.continuous)?;
    let ts = settings.period;
    let ratio = settings.t_end / ts;
    let n_samples = if (ratio - ratio.round()).abs() < 1e-9 {
        ratio.round()
    } else {
        ratio.ceil()
    } as usize;
    let time = |k: usize| if k == n_samples { settings.t_end } else { ts * k as f64 };
    let eps = f64::EPSILON;
    let chatter = claim.discontinuous_switching();
    let mut report = SampledTrajectoryReport {
        samples: 0,
        period: ts,
        v_start: f64::NAN,
        v_end: f64::NAN,
        tightest: None,
        rise_violations: 0,
        first_rise_violation: None,
        largest_rise: 0.0,
        worst_margin: None,
        point_violations: 0,
        band_violations: 0,
        first_band_violation: None,
        band: None,
        ended_by: None,
        x_min: SVector::from_element(f64::INFINITY),
        x_max: SVector::from_element(f64::NEG_INFINITY),
        max_abs_d_tilde: 0.0,
    };
    // What the previous sample left to check once V_{k+1} is known:
    // (t_k, x_k, V_k, Ts B_k, ½Ts²L_k, R_k, σ_k, 2 Ts M_k).
    #[allow(clippy::type_complexity)]
    let mut open: Option<(f64, SVector<f64, N>, f64, Option<f64>, f64, f64, f64, f64)> = None;
    let mut t_reach: Option<f64> = None;
    let (mut band, mut max_sigma_rate) = (0.0f64, 0.0f64);
    let mut last_sigma: Option<f64> = None;
    let mut state = y0;
    for k in 0..=n_samples {
        let t = time(k);
        let span = if k == n_samples { ts } else { time(k + 1) - t };
        let td = Dual64::from(t);
        let sample = match digital.sample(td, Dual64::from(span), &state.continuous, &state.discrete) {
            Ok(s) => s,
            Err(e) => {
                report.ended_by = Some((t, e.into()));
                break;
            }
        };
        let within = WithinSample {
            digital,
            u: sample.hold,
            x_measured: sample.output.x_measured,
        };
        let s_k = LoopState {
            x: state.continuous,
            observer: state.discrete.observer.clone(),
            controller: state.discrete.controller.clone(),
        };
        let delta = 1e-3 * ts;
        let start = v_dot_and_v_ddot(&within, claim, t, &s_k, delta, settings.rtol)
            .and_then(|(p, a)| Ok((p, a, rounding_scale(&within, claim, t, &s_k, 0.0)?)));
        let (point, v_ddot_start, rounding) = match start {
            Ok(x) => x,
            Err(e) => {
                report.ended_by = Some((t, e));
                break;
            }
        };
        let v = point.v;
        let rounding = rounding + v.abs();
        if k == 0 {
            report.v_start = v;
        }
        report.v_end = v;
        report.samples = k;
        // (S) for the sample that ended here.
        if let Some((t0, x0, v0, first, second, r0, sigma0, band0)) = open.take()
            && let Some(first) = first
        {
            let rise = SampledRise {
                t: t0,
                x: x0,
                v: v0,
                change: v - v0,
                first_order: first,
                second_order: second,
                tolerance: 8.0 * eps * r0.max(rounding) + f64::MIN_POSITIVE,
                sigma: sigma0,
                band: band0,
            };
            // (B): outside the band, only the first-order allowance (all of
            // (S) where the claim itself allows a rise).
            let allowed = if first > 0.0 { first + second } else { 0.0 };
            if sigma0.abs() > band0 && rise.change > allowed + rise.tolerance {
                report.band_violations += 1;
                if report.first_band_violation.is_none() {
                    report.first_band_violation = Some(rise.clone());
                }
            }
            report.largest_rise = report.largest_rise.max(rise.change);
            if report.tightest.as_ref().is_none_or(|r| rise.ratio() > r.ratio()) {
                report.tightest = Some(rise.clone());
            }
            if rise.ratio() > 1.0 {
                report.rise_violations += 1;
                if report.first_rise_violation.is_none() {
                    report.first_rise_violation = Some(rise);
                }
            }
        }
        // The pointwise claim at the sample.
        if let Some(m) = point.margin()
            && report.worst_margin.as_ref().is_none_or(|w| m < w.margin)
        {
            report.worst_margin = Some(WorstMargin {
                margin: m,
                report: point.clone(),
            });
        }
        if point.violation().is_some() {
            report.point_violations += 1;
        }
        report.x_min = report.x_min.inf(&point.signals.x);
        report.x_max = report.x_max.sup(&point.signals.x);
        report.max_abs_d_tilde = report.max_abs_d_tilde.max(point.signals.d_tilde().value.abs());
        if chatter && let Some(sigma) = point.signals.sigma {
            if t_reach.is_none() && last_sigma.is_some_and(|s| s * sigma.value <= 0.0) {
                t_reach = Some(t);
            }
            if t_reach.is_some() {
                band = band.max(sigma.value.abs());
                max_sigma_rate = max_sigma_rate.max(sigma.rate.abs());
            }
            last_sigma = Some(sigma.value);
        }
        if k == n_samples {
            break;
        }
        // The sample's interval: the plant as the driver integrates it.
        let t_next = time(k + 1);
        let held = Held {
            system: digital,
            hold: &sample.hold,
        };
        let m = (span / settings.dt - 1e-9).ceil().max(1.0) as usize;
        let sub = Dual64::from(span / m as f64);
        let mut x = state.continuous;
        let mut failed = None;
        for j in 0..m {
            let s = td + sub * j as f64;
            let s_next = if j + 1 == m { Dual64::from(t_next) } else { s + sub };
            match Rk4.step(&OutOfLine(&held), s, &x, s_next - s) {
                Ok((next, ())) => x = next,
                Err(e) => {
                    failed = Some(e);
                    break;
                }
            }
        }
        if let Some(e) = failed {
            report.ended_by = Some((t, e.into()));
            break;
        }
        let s_end = LoopState {
            x,
            observer: sample.next.observer.clone(),
            controller: state.discrete.controller.clone(),
        };
        let (end_point, v_ddot_end) = match v_dot_and_v_ddot(&within, claim, t_next, &s_end, delta, settings.rtol) {
            Ok(x) => x,
            Err(e) => {
                report.ended_by = Some((t_next, e));
                break;
            }
        };
        let rate_at = |p: &PointReport<N>| p.signals.sigma.map_or(0.0, |s| s.rate.abs());
        let m_k = rate_at(&point).max(rate_at(&end_point));
        if chatter && t_reach.is_some() {
            max_sigma_rate = max_sigma_rate.max(rate_at(&end_point));
        }
        let sigma_k = point.signals.sigma.map_or(0.0, |s| s.value);
        let l = 2.0 * v_ddot_start.abs().max(v_ddot_end.abs());
        let first = match point.bound {
            Bound::Decrease(b) | Bound::InputToState(b) => Some(span * b),
            Bound::NotClaimed => None,
        };
        open = Some((
            t,
            point.signals.x,
            v,
            first,
            0.5 * span * span * l,
            rounding,
            sigma_k,
            2.0 * span * m_k,
        ));
        state = SampledState {
            continuous: x,
            discrete: sample.next,
        };
    }
    if let Some(t_reach) = t_reach {
        report.band = Some(Chattering {
            t_reach,
            band,
            bound: ts * max_sigma_rate,
        });
    }
    Ok(report)
}
