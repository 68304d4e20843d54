//! Verifying a canonical scenario's stability claim: the run, and a
//! pointwise search around it (what `dobc verify NAME` prints).

use crate::{
    ControllerSpec, DisturbanceTerm, InputUncertaintySpec, IntegratorSpec, LoopVisitor, ModelErrorSpec, ScenarioError,
    ScenarioSpec, with_closed_loop,
};
use dobc_controllers::{LinearSurface, ReachingLaw, SmcController, SmcGains};
use dobc_core::nalgebra::SVector;
use dobc_core::{
    ClosedLoop, Controller, DigitalLoop, DisturbanceObserver, LoopState, ParameterError, Reference, RunSettings,
    ToScalar, TruePlant, lit,
};
use dobc_validation::strategies::{Region, vector_from_slice};
use dobc_validation::{
    DisturbanceClass, Dual64, LoopVerifyError, LoopVerifySettings, PointError, SampledTrajectoryReport,
    SampledTrajectorySettings, SearchFailed, SearchPassed, Theorem1, TrajectoryReport, check_sampled_trajectory,
    search_around, verify_dual_loop,
};
use thiserror::Error;

/// Changes to a scenario's design for a verification run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VerifyOptions {
    /// Replace κ (values below 1/4 build the controller with
    /// [`SmcGains::outside_theorem`]).
    pub kappa: Option<f64>,
    /// Replace η (values ≤ 0 likewise).
    pub eta: Option<f64>,
    /// Replace the horizon.
    pub t_end: Option<f64>,
    /// Replace the super-twisting gain k1.
    pub k1: Option<f64>,
    /// Replace the super-twisting gain k2.
    pub k2: Option<f64>,
    /// Points of the pointwise search.
    pub cases: u32,
    /// Seed of the pointwise search (reports are reproducible).
    pub seed: u64,
}

impl Default for VerifyOptions {
    fn default() -> Self {
        Self {
            kappa: None,
            eta: None,
            t_end: None,
            k1: None,
            k2: None,
            cases: 512,
            seed: 20100101,
        }
    }
}

/// Why a scenario could not be verified at all.
#[derive(Debug, Error)]
pub enum VerifyError {
    /// The scenario does not build.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A bad value.
    #[error(transparent)]
    Parameter(#[from] ParameterError),
    /// No claim of this crate applies to the scenario.
    #[error("no stability claim to verify for `{name}`: {reason}")]
    NotApplicable {
        /// Scenario.
        name: String,
        /// Why.
        reason: String,
    },
    /// The initial state cannot be evaluated.
    #[error(transparent)]
    Point(#[from] PointError),
    /// A design check or fit failed (the W* fit of Theorem 2).
    #[error(transparent)]
    Design(#[from] dobc_validation::design::DesignError),
    /// The report was asked for at another state size than the scenario's
    /// plant has (`verify_scenario::<NS>`: 2 for the pendulum and the gyro,
    /// 3 for the arm; [`crate::PlantSpec::state_size`]).
    #[error("`{name}`: its plant has {has} states, and its report was asked for at {asked}")]
    StateSize {
        /// Scenario.
        name: String,
        /// The state size asked for.
        asked: usize,
        /// The plant's.
        has: usize,
    },
}

impl From<LoopVerifyError> for VerifyError {
    fn from(e: LoopVerifyError) -> Self {
        match e {
            LoopVerifyError::Parameter(e) => VerifyError::Parameter(e),
            LoopVerifyError::Point(e) => VerifyError::Point(e),
        }
    }
}

/// V along the scenario's run: the continuous-time loop's check, or the
/// sampled-data loop's (method §11).
#[derive(Debug, Clone, PartialEq)]
pub enum RunCheck<const NS: usize = 2> {
    /// The continuous-time loop ([`dobc_validation::check_trajectory`]).
    Continuous(TrajectoryReport<NS>),
    /// The sampled-data loop ([`check_sampled_trajectory`]).
    Sampled(SampledTrajectoryReport<NS>),
}

impl<const NS: usize> RunCheck<NS> {
    /// True when the claim held along the run.
    pub fn holds(&self) -> bool {
        match self {
            RunCheck::Continuous(r) => r.holds(),
            RunCheck::Sampled(r) => r.holds(),
        }
    }
}

/// The outcome of verifying a scenario of `NS` states.
#[derive(Debug, Clone, PartialEq)]
pub struct VerifyReport<const NS: usize = 2> {
    /// Scenario name.
    pub name: String,
    /// The claim checked.
    pub claim: String,
    /// The design checked (gains, and whether they lie inside Theorem 1).
    pub design: String,
    /// V along the scenario's run.
    pub trajectory: RunCheck<NS>,
    /// The region searched pointwise (the run's bounding box, widened).
    pub region: Region<NS>,
    /// The pointwise search.
    pub search: Result<SearchPassed<NS>, SearchFailed<NS>>,
}

impl<const NS: usize> VerifyReport<NS> {
    /// True when the claim held along the run and at every searched point.
    pub fn holds(&self) -> bool {
        self.trajectory.holds() && self.search.is_ok()
    }
}

struct Visit<'a, const NS: usize> {
    name: &'a str,
    c: &'a [f64],
    eta: f64,
    kappa: f64,
    switching: ReachingLaw<f64>,
    min_gain: f64,
    class: DisturbanceClass,
    d_hat0: f64,
    h: f64,
    sampling: Option<crate::SampledParts<Dual64>>,
    options: VerifyOptions,
}

impl<const NS: usize> LoopVisitor<Dual64> for Visit<'_, NS> {
    type Output = Result<VerifyReport<NS>, VerifyError>;

    fn visit<const M: usize, P, O, C, R>(
        self,
        closed_loop: ClosedLoop<M, P, O, C, R>,
        initial: LoopState<Dual64, M, O::State, C::State>,
        settings: RunSettings<Dual64>,
    ) -> Self::Output
    where
        P: TruePlant<Dual64, M>,
        O: DisturbanceObserver<Dual64, M>,
        C: Controller<Dual64, M>,
        R: Reference<Dual64, M>,
    {
        let name = self.name;
        super::as_asked::<M, NS, _, _>(
            name,
            self.verify(
                closed_loop.plant,
                closed_loop.observer,
                closed_loop.reference,
                initial.x,
                settings,
            )?,
        )
    }
}

impl<const NS: usize> Visit<'_, NS> {
    /// The check on the loop's plant, observer and reference with the
    /// controller whose claim it checks (the loop's own is put aside in
    /// `visit`): compiled once per plant, observer and reference, not once
    /// per controller enum as well, and called, not inlined into each.
    #[inline(never)]
    fn verify<const M: usize, P, O, R>(
        self,
        plant: P,
        observer: O,
        reference: R,
        x0: SVector<Dual64, M>,
        settings: RunSettings<Dual64>,
    ) -> Result<VerifyReport<M>, VerifyError>
    where
        P: TruePlant<Dual64, M>,
        O: DisturbanceObserver<Dual64, M>,
        R: Reference<Dual64, M>,
    {
        let inside = self.eta > 0.0 && self.kappa >= 0.25;
        let gains = if inside {
            SmcGains::new(lit(self.eta))?.with_kappa(lit(self.kappa))?
        } else {
            SmcGains::outside_theorem(lit(self.eta), lit(self.kappa))?
        }
        .with_min_gain(lit(self.min_gain))?;
        let controller = SmcController::new(
            LinearSurface::new(vector_from_slice::<M>("controller.c", self.c)?.map(lit::<Dual64>))?,
            self.switching.to_scalar::<Dual64>()?,
            gains,
        );
        let lp = ClosedLoop::new(plant, observer, controller, reference);
        let claim = Theorem1::new(self.eta, self.switching, self.class)?;
        let t_end = settings.t_end.re;
        // The digital loop owns the parts (without sampling it is not run).
        let mut digital = DigitalLoop::new(lp);
        if let Some(parts) = &self.sampling {
            digital = digital
                .with_actuator(parts.actuator)
                .with_measurement(parts.measurement, parts.seed)
                .with_delay(parts.delay);
        }
        let lp = &digital.closed_loop;
        let (cases, seed) = (self.options.cases, self.options.seed);
        let (trajectory, region, search) = match self.sampling {
            None => {
                let y0 = lp.initial_state(x0, lit(self.d_hat0));
                let settings = LoopVerifySettings::rk4(t_end, self.h)?.with_search(cases, seed)?;
                let r = verify_dual_loop(lp, &claim, y0, &settings)?;
                (RunCheck::Continuous(r.trajectory), r.region, r.search)
            }
            Some(parts) => {
                let y0 = digital.initial_state(x0, lit(self.d_hat0));
                let settings = SampledTrajectorySettings::new(t_end, parts.period.re, self.h)?;
                let r = check_sampled_trajectory(&digital, &claim, y0, &settings)?;
                let (x_min, x_max, max_abs_d_tilde) = (r.x_min, r.x_max, r.max_abs_d_tilde);
                let (region, search) = search_around(lp, &claim, x_min, x_max, max_abs_d_tilde, t_end, cases, seed)?;
                (RunCheck::Sampled(r), region, search)
            }
        };
        let design = format!(
            "eta = {}, kappa = {}, s = {}{}",
            self.eta,
            self.kappa,
            describe_law(&self.switching),
            if inside {
                ""
            } else {
                " (outside Theorem 1: built with SmcGains::outside_theorem)"
            }
        );
        Ok(VerifyReport {
            name: self.name.to_string(),
            claim: <Theorem1<ReachingLaw<f64>> as dobc_validation::LyapunovFunction<
                Dual64,
                LoopState<Dual64, M, O::State, ()>,
                M,
            >>::describe(&claim),
            design,
            trajectory,
            region,
            search,
        })
    }
}

/// Verifies Theorem 1's claim for `spec` (`options.cases` ≥ 1): simulates it (fixed-step RK4 on
/// dual numbers), checks V along the run, then searches the run's widened
/// bounding box pointwise. A scenario with a `[sampling]` table is checked
/// as the sampled-data loop it is ([`check_sampled_trajectory`]: exact
/// measurement and no delay only; actuator limits are kept, and fail the
/// claim where they bite). A constant disturbance is checked against
/// eq. (19), a time-varying one against the input-to-state form.
///
/// Scenarios without a sliding-mode controller, or with Δf or Δu (Theorem 2's
/// setting: adaptive scenarios go to [`super::verify_adaptive_scenario`]),
/// are [`VerifyError::NotApplicable`].
///
/// `NS` is the plant's state size ([`crate::PlantSpec::state_size`]: 2 for
/// the pendulum and the gyro, 3 for the arm); another is
/// [`VerifyError::StateSize`].
pub fn verify_scenario<const NS: usize>(
    spec: &ScenarioSpec,
    options: &VerifyOptions,
) -> Result<VerifyReport<NS>, VerifyError> {
    super::check_state_size::<NS>(spec)?;
    if options.cases == 0 {
        // Zero points would search nothing, and "no counterexample" among
        // them would read as the claim holding.
        return Err(VerifyError::Parameter(ParameterError::new(
            "cases",
            0.0,
            ">= 1 (0 points would search nothing)",
        )));
    }
    let not_applicable = |reason: &str| VerifyError::NotApplicable {
        name: spec.name.clone(),
        reason: reason.into(),
    };
    let ControllerSpec::Smc {
        c,
        eta,
        kappa,
        switching,
        min_gain,
    } = &spec.controller
    else {
        return Err(not_applicable(match spec.controller {
            ControllerSpec::OpenLoop => "it has no sliding-mode controller (open loop), so no Lyapunov claim is made",
            _ => {
                "Theorem 1's check is implemented for eq. (14) on the linear surface (kind = \"smc\"); \
                  the integral, terminal and fixed-time surfaces, twisting, quasi-continuous control and \
                  the PID and LQR baselines are not checked by `dobc verify`"
            }
        }));
    };
    if spec.truth.model_error != ModelErrorSpec::None || spec.truth.input_uncertainty != InputUncertaintySpec::None {
        return Err(not_applicable(
            "its truth has a modelling error or input uncertainty: that is Theorem 2's setting (eq. 29), \
             whose claim needs the adaptive controller (see verify_adaptive_scenario)",
        ));
    }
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
    let sampling = crate::sampled_parts::<Dual64>(spec)?;
    if let Some(parts) = &sampling {
        if !parts.measurement.is_exact() {
            return Err(not_applicable(
                "its sampled-data loop measures x with noise or quantisation; the sampled-data claim \
                 (method 11) is derived for the exact state (run it with `dobc run` to see what the noise does)",
            ));
        }
        if parts.delay {
            return Err(not_applicable(
                "its sampled-data loop applies u one sample late; the sampled-data claim (method 11) \
                 is derived for u computed from the state it acts on",
            ));
        }
    }
    let h = match spec.integrator {
        IntegratorSpec::Rk4 { dt } => dt,
        IntegratorSpec::DormandPrince45 { .. } | IntegratorSpec::Dop853 { .. } => {
            return Err(not_applicable(
                "it uses the adaptive integrator; the trajectory check is for fixed-step RK4",
            ));
        }
    };
    let eta_used = options.eta.unwrap_or(*eta);
    let kappa_used = options.kappa.unwrap_or(*kappa);
    let sw: ReachingLaw<f64> = crate::reaching_law("controller.switching", switching)?;
    vector_from_slice::<NS>("controller.c", c)?;
    // The scenario builder checks the theorem's gains; the design under test
    // is built by the visitor, so hand the builder admissible ones.
    let mut build = spec.clone();
    if let ControllerSpec::Smc { eta, kappa, .. } = &mut build.controller {
        *eta = 1.0;
        *kappa = 0.25;
    }
    if let Some(t_end) = options.t_end {
        build.t_end = t_end;
    }
    with_closed_loop::<Dual64, _>(
        &build,
        Visit::<NS> {
            name: &spec.name,
            c,
            eta: eta_used,
            kappa: kappa_used,
            switching: sw,
            min_gain: *min_gain,
            class,
            d_hat0: spec.d_hat0,
            h,
            sampling,
            options: *options,
        },
    )?
}

/// The switching or reaching law in words, for the report.
pub(crate) fn describe_law(law: &ReachingLaw<f64>) -> String {
    match law {
        ReachingLaw::Sign => "sign".to_string(),
        ReachingLaw::Saturation(s) => format!("sat(sigma/{})", s.phi()),
        ReachingLaw::Tanh(s) => format!("tanh(sigma/{})", s.phi()),
        ReachingLaw::PowerRate(s) => format!("power rate |sigma|^{} sign(sigma)", s.alpha()),
        ReachingLaw::ExponentialSign(s) => format!("exponential s(sigma) + {} sigma, s = sign", s.k()),
        ReachingLaw::ExponentialSaturation(s) => format!(
            "exponential s(sigma) + {} sigma, s = sat(sigma/{})",
            s.k(),
            s.inner().phi()
        ),
    }
}
