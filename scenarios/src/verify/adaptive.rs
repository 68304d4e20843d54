//! Verifying an adaptive scenario (Theorem 2, eq. 29) along its run: what
//! `dobc verify pendulum-adaptive` and `dobc verify gyro-adaptive` print.
//!
//! 1. The scenario is simulated once (RK4 on dual numbers, the scenario's
//!    step) to find the region it visits.
//! 2. W* is the least-squares fit of Ŵᵀφ to the scenario's Δf over that
//!    region widened by a quarter of its span plus 0.05 (41 × 41 grid,
//!    [`fit_w_star`]), ε* its largest residual there; the largest residual
//!    at the visited states is reported too (Assumption 1 along the run).
//! 3. ρ* from the truth's Δu = a cos t x1² + b sin t x2²: ρ* = [|a|, |b|]
//!    with ψ = [x1², x2²] (Assumption 2 holds exactly).
//! 4. The claim is evaluated pointwise at every step ([`measure_run`]), twice:
//!    as the paper states it (bound −η σ s(σ), plus |d̃||ḋ| for a
//!    time-varying d) — the verdict — and in the corrected form with the
//!    observer coupling |d̃| |l(Δf + g1Δu)| (see [`dobc_validation::theorem2`]).

use super::theorem1::{VerifyError, VerifyOptions};
use crate::run::{AdaptiveController, PaperVisitor, with_paper_loop};
use crate::{
    BasisKind, ControllerSpec, DisturbanceTerm, InputUncertaintySpec, IntegratorSpec, MatrixSpec, N, NodesSpec,
    ScenarioSpec, SpecModelError, SwitchingSpec,
};
use dobc_approximators::{GaussianRbf, RbfLayout};
use dobc_controllers::ReachingLaw;
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{
    Approximator, ClosedLoop, Controller, DisturbanceObserver, LoopOutput, LoopState, ModelError, OdeState, Reference,
    Rk4, RunSettings, System, TruePlant,
};
use dobc_validation::strategies::Region;
use dobc_validation::theorem2::{
    AdaptiveGains, ObserverCoupling, RunMeasurement, Theorem2, Theorem2Constants, fit_w_star, fit_w_star_ridge,
    measure_run,
};
use dobc_validation::{DEFAULT_RTOL, DisturbanceClass, Dual64, LyapunovFunction};

/// The outcome of verifying an adaptive scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct AdaptiveVerifyReport {
    /// Scenario name.
    pub name: String,
    /// The claim as the paper states it (the verdict).
    pub claim: String,
    /// The corrected claim.
    pub corrected_claim: String,
    /// The fit region.
    pub fit_region: Region<N>,
    /// Grid points of the fit.
    pub fit_points: usize,
    /// ε*, the largest residual on the fit grid.
    pub epsilon_star: f64,
    /// Where.
    pub epsilon_at: SVector<f64, N>,
    /// The largest residual ‖Δf − W*ᵀφ‖ at the states the run visits.
    pub run_residual: f64,
    /// ‖W*‖_F.
    pub w_star_norm: f64,
    /// ‖W*‖_F and ε* of the plain least-squares fit ([`fit_w_star`]), for
    /// comparison (not used in V: its norm is huge, see [`fit_w_star_ridge`]).
    pub plain_fit: (f64, f64),
    /// ρ* (empty without Δu).
    pub rho_star: Vec<f64>,
    /// The paper's claim along the run.
    pub paper: RunMeasurement<N>,
    /// The corrected claim along the run.
    pub corrected: RunMeasurement<N>,
}

impl AdaptiveVerifyReport {
    /// The verdict: the paper's claim held at every step where it is
    /// claimed (|σ| ≥ φ) and the run completed.
    pub fn holds(&self) -> bool {
        self.paper.holds()
    }
}

fn fmt_measurement(f: &mut std::fmt::Formatter<'_>, label: &str, m: &RunMeasurement<N>) -> std::fmt::Result {
    writeln!(f, "{label}:")?;
    writeln!(
        f,
        "  states evaluated: {} (V {:.6e} -> {:.6e})",
        m.steps + 1,
        m.v_start,
        m.v_end
    )?;
    if let Some((t, e)) = &m.ended_by {
        writeln!(f, "  the run ended at t = {t}: {e}")?;
    }
    writeln!(
        f,
        "  outside the layer (claimed): {} states, bound exceeded at {} ({:.3} %)",
        m.outside_layer,
        m.outside_exceeded,
        100.0 * m.outside_fraction()
    )?;
    if let Some(w) = &m.worst_outside {
        writeln!(
            f,
            "  worst margin B - dV/dt (claimed) = {:.3e} at t = {}, x = {:?}, sigma = {:.3e}, d~ = {:.3e} (dV/dt = {:.3e}, B = {:.3e})",
            w.margin,
            w.report.signals.t,
            w.report.signals.x.as_slice(),
            w.report.signals.sigma.map_or(f64::NAN, |s| s.value),
            w.report.signals.d_tilde().value,
            w.report.v_dot,
            w.report.bound.value().unwrap_or(f64::NAN)
        )?;
    }
    writeln!(
        f,
        "  inside the layer (not claimed): {} states, formula exceeded at {} ({:.3} %)",
        m.inside_layer,
        m.inside_exceeded,
        100.0 * m.inside_fraction()
    )?;
    if let Some(w) = &m.worst_inside {
        writeln!(
            f,
            "  worst margin of the formula inside the layer = {:.3e} at t = {}, x = {:?}",
            w.margin,
            w.report.signals.t,
            w.report.signals.x.as_slice()
        )?;
    }
    match &m.largest_rise {
        Some(r) => writeln!(
            f,
            "  largest rise of V between steps: {:.3e} at t = {} (x = {:?}, sigma = {:.3e}, V = {:.3e}, {} the layer); rises: {} steps outside, {} inside",
            r.rise,
            r.t,
            r.x.as_slice(),
            r.sigma,
            r.v,
            if r.inside_layer { "inside" } else { "outside" },
            m.rises.0,
            m.rises.1
        ),
        None => writeln!(f, "  largest rise of V between steps: none"),
    }
}

impl std::fmt::Display for AdaptiveVerifyReport {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "scenario: {}", self.name)?;
        writeln!(f, "claim:    {}", self.claim)?;
        let g = &self.fit_region;
        writeln!(
            f,
            "W*:       ridge least-squares fit (mu = {RIDGE:e} tr(A^T A)/K) over x in {:?} .. {:?} ({} grid points): |W*|_F = {:.4e}, eps* = {:.4e} (at x = {:?}); largest residual at the visited states {:.4e}",
            g.lower.as_slice(),
            g.upper.as_slice(),
            self.fit_points,
            self.w_star_norm,
            self.epsilon_star,
            self.epsilon_at.as_slice(),
            self.run_residual
        )?;
        writeln!(
            f,
            "          (plain least squares: |W*|_F = {:.4e}, eps* = {:.4e}; not used, its norm swamps V)",
            self.plain_fit.0, self.plain_fit.1
        )?;
        writeln!(f, "rho*:     {:?} (|Du| <= rho*^T [x1^2, x2^2])", self.rho_star)?;
        fmt_measurement(f, "Theorem 2 as stated", &self.paper)?;
        writeln!(f, "corrected claim: {}", self.corrected_claim)?;
        fmt_measurement(f, "corrected claim", &self.corrected)?;
        if self.paper.holds() && self.paper.inside_exceeded > self.corrected.inside_exceeded {
            writeln!(
                f,
                "note: the paper's formula is exceeded at {} in-layer states where the corrected one is exceeded at {}: \
                 the observer coupling -d~ l(Df + g1 Du) (docs/method.md section 5, open point) shows there, where nothing is claimed. \
                 With s = sign the bound is claimed there too, and the pointwise search refutes it near sigma = 0 (tests/theorem2.rs).",
                self.paper.inside_exceeded, self.corrected.inside_exceeded
            )?;
        }
        if !self.paper.holds() {
            if self.corrected.holds() {
                writeln!(
                    f,
                    "why it fails: the observer also sees l(Df + g1 Du), so d~' = d' - lambda d~ - l(Df + g1 Du) \
                     (docs/method.md section 5, open point); the cross term -d~ l(Df + g1 Du) is missing from the paper's bound. \
                     With it (the corrected input-to-state bound) the claim holds along this run."
                )?;
            } else {
                writeln!(
                    f,
                    "why it fails: the bound is exceeded even with the observer coupling added; see the worst margins \
                     above (eps* is a fit over a grid: compare it with the residual at the visited states)."
                )?;
            }
        }
        Ok(())
    }
}

/// The ridge parameter of the W* fit, relative to tr(AᵀA)/K.
const RIDGE: f64 = 1e-6;

struct Design {
    name: String,
    eta: f64,
    switching: ReachingLaw<f64>,
    class: DisturbanceClass,
    model_error: SpecModelError<f64>,
    rbf: GaussianRbf<f64, N, 10>,
    gamma: SMatrix<f64, 10, 10>,
    k: f64,
    lambda: SMatrix<f64, 2, 2>,
    rho_star: Option<SVector<f64, 2>>,
    h: f64,
    steps: usize,
}

struct Visit {
    design: Design,
}

/// The fit of the node layout `spec` (Gaussian, diagonal, K = 10 only).
fn rbf_of(name: &str, approximator: &crate::ApproximatorSpec) -> Result<GaussianRbf<f64, N, 10>, VerifyError> {
    let not_applicable = |reason: String| VerifyError::NotApplicable {
        name: name.into(),
        reason,
    };
    match (&approximator.basis, &approximator.nodes) {
        (
            BasisKind::Gaussian,
            NodesSpec::Diagonal {
                count: 10,
                from,
                to,
                width,
            },
        ) => Ok(GaussianRbf::new(RbfLayout::diagonal(*from, *to, *width)?)),
        _ => Err(not_applicable(
            "the Theorem 2 check supports the Gaussian network with 10 diagonal nodes (the design of docs/method.md section 7) only".into(),
        )),
    }
}

fn matrix<const D: usize>(key: &str, spec: &MatrixSpec) -> Result<SMatrix<f64, D, D>, VerifyError> {
    let bad = |got: usize| {
        VerifyError::Parameter(dobc_core::ParameterError::new(
            key,
            got as f64,
            format!("{D} values per axis"),
        ))
    };
    Ok(match spec {
        MatrixSpec::ScaledIdentity { scale } => SMatrix::identity() * *scale,
        MatrixSpec::Diagonal { values } => {
            if values.len() != D {
                return Err(bad(values.len()));
            }
            SMatrix::from_diagonal(&SVector::from_fn(|i, _| values[i]))
        }
        MatrixSpec::Full { rows } => {
            if rows.len() != D || rows.iter().any(|r| r.len() != D) {
                return Err(bad(rows.len()));
            }
            SMatrix::from_fn(|i, j| rows[i][j])
        }
    })
}

type Measured = (String, String, RunMeasurement<N>, RunMeasurement<N>);

fn measure_both<L, S, const P: usize>(
    lp: &L,
    y0: &S,
    d: &Design,
    constants: Theorem2Constants<10, N, P>,
    lambda: SMatrix<f64, P, P>,
) -> Result<Measured, VerifyError>
where
    L: System<Dual64, State = S, Output = LoopOutput<Dual64, N>>,
    S: OdeState<Dual64>,
    Theorem2<ReachingLaw<f64>, 10, N, P>: LyapunovFunction<Dual64, S, N>,
{
    let gains = AdaptiveGains {
        gamma: d.gamma,
        k: d.k,
        lambda,
    };
    let paper = Theorem2::new(
        d.eta,
        d.switching,
        d.class,
        ObserverCoupling::Ignored,
        constants,
        &gains,
    )?;
    let corrected = Theorem2::new(
        d.eta,
        d.switching,
        d.class,
        ObserverCoupling::Bounded,
        constants,
        &gains,
    )?;
    let mp = measure_run(lp, &paper, y0.clone(), d.h, d.steps, DEFAULT_RTOL)?;
    let mc = measure_run(lp, &corrected, y0.clone(), d.h, d.steps, DEFAULT_RTOL)?;
    Ok((
        LyapunovFunction::<Dual64, S, N>::describe(&paper),
        LyapunovFunction::<Dual64, S, N>::describe(&corrected),
        mp,
        mc,
    ))
}

/// Hands `f` the plant state at every RK4 step of the run (steps 0 …
/// `d.steps`, or up to the first step that cannot be evaluated), keeping none.
fn visit_states<L, OS, CS>(
    lp: &L,
    initial: &LoopState<Dual64, N, OS, CS>,
    d: &Design,
    mut f: impl FnMut(&SVector<f64, N>),
) where
    L: System<Dual64, State = LoopState<Dual64, N, OS, CS>>,
    LoopState<Dual64, N, OS, CS>: Clone,
{
    let mut y = initial.clone();
    for n in 0..=d.steps {
        f(&y.x.map(|v| v.re));
        if n == d.steps {
            break;
        }
        match Rk4.step(lp, Dual64::from(d.h * n as f64), &y, Dual64::from(d.h)) {
            Ok((next, _)) => y = next,
            Err(_) => break,
        }
    }
}

impl PaperVisitor<Dual64> for Visit {
    type Output = Result<AdaptiveVerifyReport, VerifyError>;
    type Controllers = AdaptiveController;

    fn visit_paper<P, O, C, R>(
        self,
        lp: ClosedLoop<N, P, O, C, R>,
        initial: LoopState<Dual64, N, O::State, C::State>,
        _settings: RunSettings<Dual64>,
    ) -> Self::Output
    where
        P: TruePlant<Dual64, N>,
        O: DisturbanceObserver<Dual64, N>,
        C: Controller<Dual64, N>,
        R: Reference<Dual64, N>,
    {
        let d = &self.design;
        // Pass 1: the bounding box of the visited states (streamed: memory
        // does not grow with t_end).
        let mut lo = SVector::<f64, N>::from_element(f64::INFINITY);
        let mut hi = SVector::<f64, N>::from_element(f64::NEG_INFINITY);
        visit_states(&lp, &initial, d, |x| {
            lo = lo.inf(x);
            hi = hi.sup(x);
        });
        let pad = (hi - lo) * 0.25 + SVector::<f64, N>::from_element(0.05);
        let fit_region = Region::new(lo - pad, hi + pad)?;
        let per_axis = 41;
        let (w_plain, eps_plain, _) = fit_w_star(&d.rbf, |x| d.model_error.value(x), &fit_region, per_axis)?;
        let (w_star, epsilon_star, epsilon_at) =
            fit_w_star_ridge(&d.rbf, |x| d.model_error.value(x), &fit_region, per_axis, RIDGE)?;
        // Pass 2 (the same states again): the fit's residual along the run.
        let mut run_residual = 0.0f64;
        visit_states(&lp, &initial, d, |x| {
            run_residual = run_residual.max((d.model_error.value(x) - d.rbf.output(&w_star, x)).norm());
        });
        let (claim, corrected_claim, paper, corrected, rho_star) = match d.rho_star {
            Some(rho) => {
                let constants = Theorem2Constants {
                    w_star,
                    epsilon_star,
                    rho_star: rho,
                };
                let (a, b, c, e) = measure_both::<_, _, 2>(&lp, &initial, d, constants, d.lambda)?;
                (a, b, c, e, rho.iter().copied().collect())
            }
            None => {
                let constants = Theorem2Constants {
                    w_star,
                    epsilon_star,
                    rho_star: SVector::<f64, 0>::zeros(),
                };
                let (a, b, c, e) = measure_both::<_, _, 0>(&lp, &initial, d, constants, SMatrix::zeros())?;
                (a, b, c, e, Vec::new())
            }
        };
        Ok(AdaptiveVerifyReport {
            name: d.name.clone(),
            claim,
            corrected_claim,
            fit_region,
            fit_points: per_axis * per_axis,
            epsilon_star,
            epsilon_at,
            run_residual,
            w_star_norm: w_star.norm(),
            plain_fit: (w_plain.norm(), eps_plain),
            rho_star,
            paper,
            corrected,
        })
    }
}

/// Verifies Theorem 2 for an adaptive scenario along its run (see the
/// module documentation): the verdict is the paper's claim; the corrected
/// claim is reported beside it. Designs outside the paper's laws (leakage,
/// dead zone, projection), other node layouts, Δu without the bound
/// estimator and the adaptive integrator are [`VerifyError::NotApplicable`].
pub fn verify_adaptive_scenario(
    spec: &ScenarioSpec,
    options: &VerifyOptions,
) -> Result<AdaptiveVerifyReport, VerifyError> {
    let not_applicable = |reason: &str| VerifyError::NotApplicable {
        name: spec.name.clone(),
        reason: reason.into(),
    };
    let ControllerSpec::Adaptive {
        eta,
        switching,
        approximator,
        weight_law,
        error_law,
        bound_estimator,
        ..
    } = &spec.controller
    else {
        return Err(not_applicable("it has no adaptive controller (eq. 25)"));
    };
    if options.kappa.is_some() || options.eta.is_some() {
        return Err(not_applicable("--kappa/--eta apply to Theorem 1 designs only"));
    }
    let modified = weight_law.max_norm.is_some()
        || weight_law.leakage.is_some()
        || weight_law.dead_zone.is_some()
        || error_law.leakage.is_some()
        || error_law.dead_zone.is_some()
        || bound_estimator
            .as_ref()
            .is_some_and(|b| b.leakage.is_some() || b.dead_zone.is_some());
    if modified {
        return Err(not_applicable(
            "its adaptive laws use projection, leakage or a dead zone; eq. 29's claim is for the paper's laws (26)-(28)",
        ));
    }
    let h = match spec.integrator {
        IntegratorSpec::Rk4 { dt } => dt,
        IntegratorSpec::DormandPrince45 { .. } | IntegratorSpec::Dop853 { .. } => {
            return Err(not_applicable(
                "it uses the adaptive integrator; the run check is for fixed-step RK4",
            ));
        }
    };
    let rho_star = match (&spec.truth.input_uncertainty, bound_estimator) {
        (InputUncertaintySpec::Quadratic { a, b }, Some(_)) => Some(SVector::<f64, 2>::new(a.abs(), b.abs())),
        (InputUncertaintySpec::None, Some(_)) => Some(SVector::zeros()),
        (InputUncertaintySpec::None, None) => None,
        (InputUncertaintySpec::Quadratic { .. }, None) => {
            return Err(not_applicable(
                "its truth has an input uncertainty but the controller no bound estimator (eq. 28)",
            ));
        }
    };
    let lambda = match bound_estimator {
        Some(b) => matrix::<2>("controller.bound_estimator.lambda", &b.lambda)?,
        None => SMatrix::identity(),
    };
    let class = if spec
        .truth
        .disturbance
        .iter()
        .all(|d| matches!(d, DisturbanceTerm::Constant { .. }))
    {
        DisturbanceClass::Constant
    } else {
        DisturbanceClass::TimeVarying
    };
    let sw = match switching {
        SwitchingSpec::Sign => ReachingLaw::Sign,
        SwitchingSpec::Saturation { phi } => ReachingLaw::Saturation(dobc_controllers::Saturation::new(*phi)?),
        SwitchingSpec::Tanh { .. } | SwitchingSpec::PowerRate { .. } | SwitchingSpec::Exponential { .. } => {
            return Err(VerifyError::NotApplicable {
                name: spec.name.clone(),
                reason: "Theorem 2's claim (eq. 29) is stated for s = sign or sat(sigma/phi)".into(),
            });
        }
    };
    let t_end = options.t_end.unwrap_or(spec.t_end);
    let steps = (t_end / h).round().max(1.0);
    if steps.is_nan() || steps > RunSettings::<f64>::MAX_STEPS as f64 {
        return Err(VerifyError::Parameter(dobc_core::ParameterError::new(
            "t_end",
            t_end,
            format!("such that t_end / dt = {steps:e} steps stays <= RunSettings::MAX_STEPS"),
        )));
    }
    let mut build = spec.clone();
    build.t_end = t_end;
    let design = Design {
        name: spec.name.clone(),
        eta: *eta,
        switching: sw,
        class,
        model_error: SpecModelError::new(&spec.truth.model_error)?,
        rbf: rbf_of(&spec.name, approximator)?,
        gamma: matrix::<10>("controller.weight_law.gamma", &weight_law.gamma)?,
        k: error_law.k,
        lambda,
        rho_star,
        h,
        // A whole number <= MAX_STEPS (checked above): exact.
        steps: steps as usize,
    };
    with_paper_loop::<Dual64, _>(&build, Visit { design }, "the Theorem 2 check (eq. 29)")?
}
