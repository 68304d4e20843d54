//! The trajectory check: V along a simulated run ([method §9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)).
//!
//! The run is the scenario's own fixed-step RK4 (the states `dobc run`
//! records). Between consecutive steps V may not rise by more than
//!
//! ```text
//! tol_n = 4 · |V(y_{n+1}) − V(ŷ_{n+1})| · 16/15  +  8 ε_mach · max(R_n, R_{n+1})  (+ chattering allowance)
//! R = Σᵢ |∂V/∂sᵢ| |sᵢ| + V
//! ```
//!
//! where ŷ_{n+1} is the same step taken as two half steps. For RK4 the
//! local error of the full step is 16/15 (ŷ − y) to leading order
//! (Richardson), so the first term is the change of V that the integrator's
//! own local error can explain, with a safety factor 4. The second is
//! rounding: each stored component sᵢ carries an error up to ε|sᵢ|, which
//! moves V by |∂V/∂sᵢ| ε|sᵢ| (the gradient from one dual evaluation per
//! component). Near an equilibrium with a constant d this term dominates:
//! d̃ = d − d̂ is a difference of O(1) numbers, so V = ½d̃² cannot be
//! resolved below ε |d| |d̃|, whatever the integrator. For an input-to-state claim V may also rise by what
//! the bound allows, h · max(B_n, B_{n+1}, 0) + h |B_{n+1} − B_n|.
//!
//! With s = sign the right-hand side is discontinuous on σ = 0: an RK4 step
//! whose stages straddle the surface has an O(h) error in σ, and V chatters.
//! In steps near the surface (σ changes sign, or min |σ| ≤ h M_n with
//! M_n = |σ̇_n| + |σ̇_{n+1}|) the allowance (h M_n)² is added (V's σ part is
//! ½σ² with |σ| ≤ h M_n there). After the first sign change the checker also
//! bounds the chattering band: max |σ| ≤ h · max_n |σ̇_n|.
//!
//! At every step the pointwise check runs too, giving the worst V̇-bound
//! margin along the run.

use crate::checker::claim::{Bound, LyapunovFunction};
use crate::checker::out_of_line::OutOfLine;
use crate::checker::pointwise::{PointError, PointReport, evaluate_with_rate, require_real};
use crate::checker::tangent::Tangent;
use dobc_core::nalgebra::SVector;
use dobc_core::{LoopOutput, OdeState, ParameterError, Rk4, System, require_positive};
use num_dual::Dual64;

/// Step and horizon of a trajectory check.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrajectorySettings {
    /// Start time.
    pub t0: f64,
    /// End time.
    pub t_end: f64,
    /// RK4 step h.
    pub h: f64,
    /// Relative tolerance of the pointwise check at each step.
    pub rtol: f64,
}

impl TrajectorySettings {
    /// RK4 with step `h` from 0 to `t_end` (both finite, > 0).
    pub fn rk4(t_end: f64, h: f64) -> Result<Self, ParameterError> {
        require_positive("t_end", t_end)?;
        require_positive("h", h)?;
        if h > t_end {
            return Err(ParameterError::new("h", h, format!("<= t_end = {t_end}")));
        }
        let steps = (t_end / h).round();
        if steps.is_nan() || steps > dobc_core::RunSettings::<f64>::MAX_STEPS as f64 {
            return Err(ParameterError::new(
                "h",
                h,
                format!("such that t_end / h = {steps:e} steps stays <= RunSettings::MAX_STEPS"),
            ));
        }
        Ok(Self {
            t0: 0.0,
            t_end,
            h,
            rtol: crate::checker::pointwise::DEFAULT_RTOL,
        })
    }
}

/// Where V rose most between two steps.
#[derive(Debug, Clone, PartialEq)]
pub struct Rise<const N: usize> {
    /// Time of the step's start.
    pub t: f64,
    /// Plant state at the step's start.
    pub x: SVector<f64, N>,
    /// V at the step's start.
    pub v: f64,
    /// V_{n+1} − V_n.
    pub rise: f64,
    /// What the claim allows (h·max(B, 0) for an input-to-state bound, else 0).
    pub allowance: f64,
    /// The integrator tolerance of this step.
    pub tolerance: f64,
}

impl<const N: usize> Rise<N> {
    /// The rise beyond the allowance, relative to the tolerance (> 1 fails).
    pub fn ratio(&self) -> f64 {
        (self.rise - self.allowance) / self.tolerance
    }
}

/// The worst V̇-bound margin seen at the steps of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct WorstMargin<const N: usize> {
    /// B − V̇ there (negative: violated).
    pub margin: f64,
    /// The evaluation.
    pub report: PointReport<N>,
}

/// The chattering band of σ after the first sign change (s = sign only).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chattering {
    /// Time of the first sign change of σ.
    pub t_reach: f64,
    /// max |σ| after it.
    pub band: f64,
    /// The bound h · max |σ̇| over the same steps.
    pub bound: f64,
}

/// The outcome of a trajectory check.
#[derive(Debug, Clone, PartialEq)]
pub struct TrajectoryReport<const N: usize> {
    /// Steps taken.
    pub steps: usize,
    /// V at the start and at the end.
    pub v_start: f64,
    /// V at the last evaluated state.
    pub v_end: f64,
    /// The step where V rose most beyond its allowance, relative to the
    /// tolerance (None if V never rose).
    pub largest_rise: Option<Rise<N>>,
    /// Steps whose rise exceeded the tolerance.
    pub rise_violations: usize,
    /// The first of them.
    pub first_rise_violation: Option<Rise<N>>,
    /// The worst pointwise V̇-bound margin along the run.
    pub worst_margin: Option<WorstMargin<N>>,
    /// Steps where the pointwise check failed.
    pub point_violations: usize,
    /// The chattering band, for a claim with discontinuous switching.
    pub chattering: Option<Chattering>,
    /// The error that ended the run early, with its time.
    pub ended_by: Option<(f64, PointError)>,
    /// Componentwise smallest plant state visited.
    pub x_min: SVector<f64, N>,
    /// Componentwise largest plant state visited.
    pub x_max: SVector<f64, N>,
    /// The largest |d̃| visited.
    pub max_abs_d_tilde: f64,
}

impl<const N: usize> TrajectoryReport<N> {
    /// True when V never rose beyond its tolerance, the bound held at every
    /// step, the chattering stayed in its band and the run completed.
    pub fn holds(&self) -> bool {
        self.rise_violations == 0
            && self.point_violations == 0
            && self.ended_by.is_none()
            && self.chattering.is_none_or(|c| c.band <= c.bound)
    }
}

/// Folds one evaluated state into the report: margin, violation, extent.
fn account<const N: usize>(report: &mut TrajectoryReport<N>, point: &PointReport<N>) {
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
}

fn value_of<L, S, V, const N: usize>(
    lp: &L,
    claim: &V,
    t: f64,
    y: &S,
) -> Result<(f64, dobc_core::Rate<S, LoopOutput<Dual64, N>>), PointError>
where
    L: System<Dual64, State = S, Output = LoopOutput<Dual64, N>>,
    S: OdeState<Dual64>,
    V: LyapunovFunction<Dual64, S, N>,
{
    let t = Dual64::new(t, 0.0);
    let r = lp.rate(t, y)?;
    let mut v = 0.0;
    claim.terms(t, y, &r.output, &mut |term| v += term.re)?;
    Ok((v, r))
}

/// The rounding scale R = Σᵢ |∂V/∂sᵢ| |sᵢ| + V at a real state (module
/// documentation), one dual evaluation per component.
pub(crate) fn rounding_scale<L, S, V, const N: usize>(
    lp: &L,
    claim: &V,
    t: f64,
    y: &S,
    v: f64,
) -> Result<f64, PointError>
where
    L: System<Dual64, State = S, Output = LoopOutput<Dual64, N>>,
    S: OdeState<Dual64>,
    V: LyapunovFunction<Dual64, S, N>,
{
    let mut magnitudes = Vec::with_capacity(y.dim());
    y.for_each_component(&mut |c| magnitudes.push(c.re.abs()));
    let t = Dual64::new(t, 0.0);
    let mut total = v.abs();
    for (i, m) in magnitudes.iter().enumerate() {
        let mut probe = y.clone();
        let mut k = 0;
        // Without component access the scale is V alone (documented).
        if !probe.seed_tangent(&mut || {
            k += 1;
            if k - 1 == i { 1.0 } else { 0.0 }
        }) {
            return Ok(total);
        }
        let r = lp.rate(t, &probe)?;
        let mut grad = 0.0;
        claim.terms(t, &probe, &r.output, &mut |term| grad += term.eps)?;
        total += grad.abs() * m;
    }
    Ok(total)
}

/// Simulates `lp` (on [`Dual64`], real states) from `y0` with fixed-step
/// RK4 and checks `claim` along the run (see the module documentation for
/// the tolerances and why).
pub fn check_trajectory<L, S, V, const N: usize>(
    lp: &L,
    claim: &V,
    y0: S,
    settings: &TrajectorySettings,
) -> Result<TrajectoryReport<N>, PointError>
where
    L: System<Dual64, State = S, Output = LoopOutput<Dual64, N>>,
    S: OdeState<Dual64>,
    V: LyapunovFunction<Dual64, S, N>,
{
    require_real(&y0)?;
    let h = settings.h;
    let n_steps = ((settings.t_end - settings.t0) / h).round().max(1.0) as usize;
    let eps = f64::EPSILON;
    let time = |n: usize| settings.t0 + h * n as f64;
    let dh = Dual64::new(h, 0.0);
    let half = Dual64::new(0.5 * h, 0.0);
    let chatter = claim.discontinuous_switching();

    let (mut v, mut rate) = value_of(lp, claim, settings.t0, &y0)?;
    let mut y = y0;
    let mut report = TrajectoryReport {
        steps: 0,
        v_start: v,
        v_end: v,
        largest_rise: None,
        rise_violations: 0,
        first_rise_violation: None,
        worst_margin: None,
        point_violations: 0,
        chattering: None,
        ended_by: None,
        x_min: SVector::<f64, N>::from_element(f64::INFINITY),
        x_max: SVector::<f64, N>::from_element(f64::NEG_INFINITY),
        max_abs_d_tilde: 0.0,
    };
    let mut point = evaluate_with_rate(lp, claim, settings.t0, &y, &rate, settings.rtol)?;
    let mut rounding = rounding_scale(lp, claim, settings.t0, &y, v)?;
    let mut t_reach: Option<f64> = None;
    let (mut band, mut max_sigma_rate) = (0.0f64, 0.0f64);

    for n in 0..n_steps {
        let t = time(n);
        account(&mut report, &point);
        let td = Dual64::new(t, 0.0);
        let stepped = OutOfLine(lp);
        let step = Rk4.step_from(&stepped, td, &y, &rate.derivative, dh).and_then(|full| {
            let h1 = Rk4.step_from(&stepped, td, &y, &rate.derivative, half)?;
            let (h2, _) = Rk4.step(&stepped, td + half, &h1, half)?;
            Ok((full, h2))
        });
        let (full, halves) = match step {
            Ok(s) => s,
            Err(e) => {
                report.ended_by = Some((t, e.into()));
                return Ok(report);
            }
        };
        let t_next = time(n + 1);
        let next = value_of(lp, claim, t_next, &full)
            .and_then(|(v1, r1)| Ok((v1, r1, value_of(lp, claim, t_next, &halves)?.0)))
            .and_then(|(v1, r1, vh)| {
                let p1 = evaluate_with_rate(lp, claim, t_next, &full, &r1, settings.rtol)?;
                let round1 = rounding_scale(lp, claim, t_next, &full, v1)?;
                Ok((v1, r1, vh, p1, round1))
            });
        let (v1, r1, v_halves, p1, rounding1) = match next {
            Ok(x) => x,
            Err(e) => {
                report.ended_by = Some((t_next, e));
                return Ok(report);
            }
        };

        // Tolerance of this step (module documentation).
        let mut tolerance =
            4.0 * (v1 - v_halves).abs() * 16.0 / 15.0 + 8.0 * eps * rounding.max(rounding1) + f64::MIN_POSITIVE;
        let (b0, b1) = (point.bound, p1.bound);
        let allowance = match (b0, b1) {
            (Bound::InputToState(a), Bound::InputToState(b)) => h * a.max(b).max(0.0) + h * (b - a).abs(),
            _ => 0.0,
        };
        let (s0, s1) = (point.signals.sigma, p1.signals.sigma);
        if chatter && let (Some(s0), Some(s1)) = (s0, s1) {
            let m = s0.rate.abs() + s1.rate.abs();
            if s0.value * s1.value <= 0.0 || s0.value.abs().min(s1.value.abs()) <= h * m {
                tolerance += (h * m).powi(2);
            }
            if t_reach.is_none() && s0.value * s1.value <= 0.0 {
                t_reach = Some(t_next);
            }
            if t_reach.is_some() {
                band = band.max(s1.value.abs());
                max_sigma_rate = max_sigma_rate.max(s1.rate.abs()).max(s0.rate.abs());
            }
        }
        let rise = Rise {
            t,
            x: point.signals.x,
            v,
            rise: v1 - v,
            allowance,
            tolerance,
        };
        if rise.rise > 0.0 && report.largest_rise.as_ref().is_none_or(|r| rise.ratio() > r.ratio()) {
            report.largest_rise = Some(rise.clone());
        }
        if rise.ratio() > 1.0 {
            report.rise_violations += 1;
            if report.first_rise_violation.is_none() {
                report.first_rise_violation = Some(rise);
            }
        }
        y = full;
        v = v1;
        rate = r1;
        point = p1;
        rounding = rounding1;
        report.steps = n + 1;
        report.v_end = v;
    }
    account(&mut report, &point);
    if let Some(t_reach) = t_reach {
        report.chattering = Some(Chattering {
            t_reach,
            band,
            bound: h * max_sigma_rate,
        });
    }
    Ok(report)
}
