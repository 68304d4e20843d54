//! `dobc verify` for a super-twisting scenario: Moreno & Osorio's quadratic
//! Lyapunov function along the run and at points searched around it, with
//! the perturbation bound δ2 the run itself needs.

use super::theorem1::{VerifyError, VerifyOptions};
use crate::{
    ControllerSpec, InputUncertaintySpec, IntegratorSpec, LoopVisitor, ModelErrorSpec, ScenarioSpec, with_closed_loop,
};
use dobc_controllers::{LinearSurface, SuperTwistingController, SuperTwistingGains};
use dobc_core::nalgebra::{SVector, Vector1};
use dobc_core::{
    ClosedLoop, Controller, DisturbanceObserver, LoopOutput, LoopState, Plant, Reference, RunSettings, TruePlant,
    VectorFields, lit, simulate_rk4,
};
use dobc_validation::strategies::{Region, interval, loop_points, to_vector, vector_from_slice};
use dobc_validation::super_twisting::SuperTwistingClaim;
use dobc_validation::{
    DEFAULT_RTOL, Dual64, Failure, LoopPoint, LyapunovFunction, OutOfLine, PointReport, TrajectoryReport,
    TrajectorySettings, check_state, check_trajectory, deterministic_config, state_at,
};
use proptest::strategy::Strategy;
use proptest::test_runner::{TestCaseError, TestError, TestRunner};
use std::cell::RefCell;

/// A searched point of a super-twisting loop: a [`LoopPoint`] (t, x, d̃)
/// and the controller's integrator v.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuperTwistingPoint<const NS: usize = 2> {
    /// t, x and d̃.
    pub point: LoopPoint<NS>,
    /// v.
    pub v: f64,
}

/// A shrunk point where the super-twisting claim fails.
#[derive(Debug, Clone, PartialEq)]
pub struct SuperTwistingCounterexample<const NS: usize = 2> {
    /// The point.
    pub at: SuperTwistingPoint<NS>,
    /// What fails there.
    pub failure: Failure<NS>,
}

impl<const NS: usize> std::fmt::Display for SuperTwistingCounterexample<NS> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let p = &self.at.point;
        write!(
            f,
            "counterexample at t = {}, x = {:?}, d~ = {:e}, v = {:e}: {}",
            p.t,
            p.x.as_slice(),
            p.d_tilde_offset,
            self.at.v,
            self.failure
        )?;
        if let Failure::Violation { report, .. } = &self.failure {
            if let Some(s) = report.signals.sigma {
                write!(
                    f,
                    " (d/dt(g d~) = {:.6e}, sigma rate {:.6e})",
                    report.signals.d_tilde().rate,
                    s.rate
                )?;
            }
        }
        Ok(())
    }
}

/// What `dobc verify` reports for a super-twisting scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct SuperTwistingVerifyReport<const NS: usize = 2> {
    /// Scenario name.
    pub name: String,
    /// The claim checked.
    pub claim: SuperTwistingClaim,
    /// The largest |d/dt(g d̃)| along the run (δ2 is 1.25 times it).
    pub run_perturbation: f64,
    /// V along the run.
    pub trajectory: TrajectoryReport<NS>,
    /// The region searched (x, t, d̃) and the range of v, ±`v_range`.
    pub region: Region<NS>,
    /// The range of v searched.
    pub v_range: f64,
    /// Points searched.
    pub cases: u32,
    /// The tightest relative margin seen in the search, with its point.
    pub tightest: Option<(f64, SuperTwistingPoint<NS>)>,
    /// Points where |d/dt(g d̃)| > δ2 (not claimed there).
    pub unclaimed: u32,
    /// A shrunk counterexample, if the search found one.
    pub counterexample: Option<SuperTwistingCounterexample<NS>>,
}

impl<const NS: usize> SuperTwistingVerifyReport<NS> {
    /// True when the run completed, V never rose between steps beyond the
    /// integrator's tolerance, the bound held at every step of the run
    /// (V̇ ≤ −γV^{1/2}, exact) and at every searched point.
    ///
    /// The trajectory checker's chattering band (|σ| ≤ h max|σ̇| after the
    /// first sign change) is a property of first-order sliding and is only
    /// reported here: the super-twisting trajectory crosses σ = 0 again and
    /// again while it converges (it twists around the origin of (σ, σ̇)).
    pub fn holds(&self) -> bool {
        let t = &self.trajectory;
        t.rise_violations == 0 && t.point_violations == 0 && t.ended_by.is_none() && self.counterexample.is_none()
    }
}

impl<const NS: usize> std::fmt::Display for SuperTwistingVerifyReport<NS> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let c = &self.claim;
        let (k1, k2) = c.gains();
        let t = &self.trajectory;
        writeln!(f, "scenario: {}", self.name)?;
        writeln!(
            f,
            "claim:    {}",
            <SuperTwistingClaim as LyapunovFunction<Dual64, LoopState<Dual64, NS, (), (Vector1<Dual64>, ())>, NS>>::describe(c)
        )?;
        writeln!(
            f,
            "design:   k1 = {k1}, k2 = {k2}; the run needs |d/dt(g d~)| <= {:.4} (delta2 = 1.25 x that = {:.4}); \
             condition k2 > delta2 + 2 delta2^2/k1^2 = {:.4}: {}",
            self.run_perturbation,
            c.delta2(),
            SuperTwistingClaim::required_k2(k1, c.delta2()),
            if c.conditions_hold() { "met" } else { "NOT met" }
        )?;
        writeln!(
            f,
            "run:      {} RK4 steps, V {:.6e} -> {:.6e}",
            t.steps, t.v_start, t.v_end
        )?;
        if let Some((time, e)) = &t.ended_by {
            writeln!(f, "          the run ended at t = {time}: {e}")?;
        }
        if let Some(w) = &t.worst_margin {
            writeln!(
                f,
                "worst dV/dt-bound margin along the run: B - dV/dt = {:.3e} at t = {} (dV/dt = {:.3e}, B = {:.3e})",
                w.margin,
                w.report.signals.t,
                w.report.v_dot,
                w.report.bound.value().unwrap_or(f64::NAN)
            )?;
        }
        writeln!(f, "pointwise violations along the run: {}", t.point_violations)?;
        writeln!(
            f,
            "rises of V between steps beyond the integrator tolerance: {}",
            t.rise_violations
        )?;
        if let Some(c) = &t.chattering {
            writeln!(
                f,
                "first sign change of sigma at t = {}; max |sigma| after it = {:.3e} (reported: the first-order band h max|dsigma/dt| = {:.3e} does not apply)",
                c.t_reach, c.band, c.bound
            )?;
        }
        let g = &self.region;
        writeln!(
            f,
            "pointwise search region: x in {:?} .. {:?}, t in [0, {}], |d~| <= {:.3}, |v| <= {:.3}",
            g.lower.as_slice(),
            g.upper.as_slice(),
            g.t_max,
            g.d_tilde_offset,
            self.v_range
        )?;
        match &self.counterexample {
            None => {
                write!(
                    f,
                    "pointwise search: {} points ({} outside |d/dt(g d~)| <= delta2, not claimed), no counterexample",
                    self.cases, self.unclaimed
                )?;
                if let Some((m, p)) = &self.tightest {
                    write!(
                        f,
                        "; tightest relative margin {m:.3e} at t = {}, x = {:?}",
                        p.point.t,
                        p.point.x.as_slice()
                    )?;
                }
                writeln!(f)
            }
            Some(c) => writeln!(f, "pointwise search: {c}"),
        }
    }
}

struct Visit<'a, const A: usize> {
    name: &'a str,
    c: &'a [f64],
    k1: f64,
    k2: f64,
    min_gain: f64,
    d_hat0: f64,
    h: f64,
    options: VerifyOptions,
}

impl<const A: usize> LoopVisitor<Dual64> for Visit<'_, A> {
    type Output = Result<SuperTwistingVerifyReport<A>, VerifyError>;

    fn visit<const NS: usize, P, O, C, R>(
        self,
        closed_loop: ClosedLoop<NS, P, O, C, R>,
        initial: LoopState<Dual64, NS, O::State, C::State>,
        settings: RunSettings<Dual64>,
    ) -> Self::Output
    where
        P: TruePlant<Dual64, NS>,
        O: DisturbanceObserver<Dual64, NS>,
        C: Controller<Dual64, NS>,
        R: Reference<Dual64, NS>,
    {
        let name = self.name;
        super::as_asked::<NS, A, _, _>(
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

impl<const A: usize> Visit<'_, A> {
    /// The check on the loop's plant, observer and reference with the
    /// controller whose claim it checks (the loop's own is put aside in
    /// `visit`): compiled once per plant, observer and reference, not once
    /// per controller enum as well, and called, not inlined into each.
    #[inline(never)]
    fn verify<const NS: usize, P, O, R>(
        self,
        plant: P,
        observer: O,
        reference: R,
        x0: SVector<Dual64, NS>,
        settings: RunSettings<Dual64>,
    ) -> Result<SuperTwistingVerifyReport<NS>, VerifyError>
    where
        P: TruePlant<Dual64, NS>,
        O: DisturbanceObserver<Dual64, NS>,
        R: Reference<Dual64, NS>,
    {
        let c = vector_from_slice::<NS>("controller.c", self.c)?;
        let surface = LinearSurface::new(to_vector::<Dual64, NS>(&c))?;
        let gains = SuperTwistingGains::new(lit(self.k1), lit(self.k2))?.with_min_gain(lit(self.min_gain))?;
        let lp = ClosedLoop::new(plant, observer, SuperTwistingController::new(surface, gains), reference);
        let y0 = lp.initial_state(x0, lit(self.d_hat0));
        // g = cᵀg2, constant for the built-in plants (g2 = e_n).
        let g = lp.plant.nominal().terms(&x0).dot_g2(&to_vector(&c)).re;
        let t_end = settings.t_end.re;

        // Pass 1: the perturbation ϱ = d/dt(g d̃) and the range of v along the run.
        let probe = SuperTwistingClaim::new(self.k1, self.k2, g, 0.0)?;
        let mut states = Vec::new();
        let mut keep =
            |t: Dual64, s: &LoopState<Dual64, NS, O::State, (Vector1<Dual64>, ())>, _: &LoopOutput<Dual64, NS>| {
                states.push((t.re, s.clone()));
                Ok(())
            };
        // The settings' errors first (t_end, dt), as a run's would be.
        RunSettings::<Dual64>::rk4(lit(t_end), lit(self.h))?;
        // A run that fails still has its states up to the failure; the
        // trajectory check below reports the failure itself.
        // Out of line: the rate is one call per stage, not the loop inlined
        // into each of every integrator's stages; and RK4 only, without the
        // adaptive drivers `simulate` would compile for every loop type
        // (binary size; the same arithmetic).
        let _ = simulate_rk4(&OutOfLine(&lp), y0.clone(), lit(t_end), lit(self.h), &mut keep);
        let (mut rho_max, mut v_max) = (0.0_f64, 0.0_f64);
        for (t, s) in &states {
            let r = check_state(&lp, &probe, *t, s, DEFAULT_RTOL)?;
            rho_max = rho_max.max(probe.perturbation(&r.signals).abs());
            v_max = v_max.max(s.controller.0[0].re.abs());
        }
        let claim = SuperTwistingClaim::new(self.k1, self.k2, g, 1.25 * rho_max)?;

        // Pass 2: V along the run, exact V̇ at every step.
        let trajectory = check_trajectory(&lp, &claim, y0, &TrajectorySettings::rk4(t_end, self.h)?)?;

        // Pass 3: points around the run.
        let span = trajectory.x_max - trajectory.x_min;
        let pad = span * 0.25 + SVector::<f64, NS>::from_element(0.05);
        let region = Region::new(trajectory.x_min - pad, trajectory.x_max + pad)?
            .with_time(t_end)?
            .with_observer_error(0.0, 1.25 * trajectory.max_abs_d_tilde + 0.1)?;
        let v_range = 1.25 * v_max + 0.5;
        let strategy =
            (loop_points(&region), interval(-v_range, v_range)).prop_map(|(point, v)| SuperTwistingPoint { point, v });
        let evaluate = |at: &SuperTwistingPoint<NS>| -> Result<PointReport<NS>, Failure<NS>> {
            let mut s = state_at(&lp, &at.point).map_err(Failure::Unevaluable)?;
            s.controller.0[0] = Dual64::new(at.v, 0.0);
            let report = check_state(&lp, &claim, at.point.t, &s, DEFAULT_RTOL).map_err(Failure::Unevaluable)?;
            match report.violation() {
                Some(violation) => Err(Failure::Violation {
                    violation,
                    report: Box::new(report),
                }),
                None => Ok(report),
            }
        };
        let cases = self.options.cases;
        let mut runner = TestRunner::new(deterministic_config(cases, self.options.seed));
        let tightest: RefCell<Option<(f64, SuperTwistingPoint<NS>)>> = RefCell::new(None);
        let unclaimed = RefCell::new(0u32);
        let result = runner.run(&strategy, |at| match evaluate(&at) {
            Ok(report) => {
                match report.margin() {
                    Some(m) => {
                        let rel = m / (report.tolerance + report.bound.value().map_or(0.0, f64::abs));
                        let mut t = tightest.borrow_mut();
                        if t.as_ref().is_none_or(|(best, _)| rel < *best) {
                            *t = Some((rel, at));
                        }
                    }
                    None => *unclaimed.borrow_mut() += 1,
                }
                Ok(())
            }
            Err(failure) => Err(TestCaseError::fail(failure.to_string())),
        });
        let counterexample = match result {
            Ok(()) => None,
            Err(TestError::Fail(_, at)) => match evaluate(&at) {
                Err(failure) => Some(SuperTwistingCounterexample { at, failure }),
                Ok(_) => None,
            },
            Err(TestError::Abort(reason)) => {
                return Err(VerifyError::NotApplicable {
                    name: self.name.to_string(),
                    reason: format!("the pointwise search was aborted: {reason}"),
                });
            }
        };
        Ok(SuperTwistingVerifyReport {
            name: self.name.to_string(),
            claim,
            run_perturbation: rho_max,
            trajectory,
            region,
            v_range,
            cases,
            tightest: tightest.into_inner(),
            unclaimed: unclaimed.into_inner(),
            counterexample,
        })
    }
}

/// Verifies Moreno & Osorio's claim for a super-twisting scenario
/// (`[controller] kind = "sta"`): the run's largest |d/dt(g d̃)| sets
/// δ2 (× 1.25), then V̇ ≤ −γV^{1/2} is checked exactly at every RK4 step of
/// the run and at `options.cases` points (t, x, d̃, v) around it, with a
/// shrunk counterexample where it fails. `options.k1`, `options.k2` replace
/// the scenario's gains (k2 below δ2 + 2δ2²/k1² should fail).
///
/// Scenarios with Δf or Δu, or with the adaptive integrator, are
/// [`VerifyError::NotApplicable`].
///
/// `NS` is the plant's state size, as for [`super::verify_scenario`].
pub fn verify_super_twisting_scenario<const NS: usize>(
    spec: &ScenarioSpec,
    options: &VerifyOptions,
) -> Result<SuperTwistingVerifyReport<NS>, VerifyError> {
    super::check_state_size::<NS>(spec)?;
    let not_applicable = |reason: &str| VerifyError::NotApplicable {
        name: spec.name.clone(),
        reason: reason.into(),
    };
    let ControllerSpec::Sta { c, k1, k2, min_gain } = &spec.controller else {
        return Err(not_applicable("it has no super-twisting controller"));
    };
    if spec.truth.model_error != ModelErrorSpec::None || spec.truth.input_uncertainty != InputUncertaintySpec::None {
        return Err(not_applicable(
            "its truth has a modelling error or input uncertainty, which the super-twisting claim does not cover",
        ));
    }
    let IntegratorSpec::Rk4 { dt } = spec.integrator else {
        return Err(not_applicable(
            "it uses the adaptive integrator; the trajectory check is for fixed-step RK4",
        ));
    };
    // c's length and entries are checked here, before the run; the visit
    // converts it at the loop's state size.
    vector_from_slice::<NS>("controller.c", c)?;
    let mut build = spec.clone();
    if let Some(t_end) = options.t_end {
        build.t_end = t_end;
    }
    with_closed_loop::<Dual64, _>(
        &build,
        Visit::<NS> {
            name: &spec.name,
            c,
            k1: options.k1.unwrap_or(*k1),
            k2: options.k2.unwrap_or(*k2),
            min_gain: *min_gain,
            d_hat0: spec.d_hat0,
            h: dt,
            options: *options,
        },
    )?
}
