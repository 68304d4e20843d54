//! `dobc verify NAME` (or `--config FILE.toml`): check a scenario's
//! Lyapunov claim along its run and pointwise around it (`dobc_scenarios::verify`
//! on dobc-validation's checker,
//! method §9). Adaptive scenarios check Theorem 2 (eq. 29) along the run,
//! as stated and in the corrected form.
//!
//! Exit codes: 0 the claim holds, 1 it does not (a counterexample or a rise
//! of V is printed), 3 no claim applies, 2 a bad flag, scenario or file.

use crate::exit::Failure;
use crate::limits::{DEFAULT_MAX_STEPS_VERIFY, check_steps};
use crate::outln;
use crate::output::Out;
use dobc_scenarios::verify::{
    RunCheck, VerifyError, VerifyOptions, VerifyReport, verify_adaptive_scenario, verify_scenario,
    verify_super_twisting_scenario,
};
use dobc_scenarios::{ControllerSpec, ScenarioSpec};
use dobc_validation::{Failure as SearchFailure, SampledTrajectoryReport, SearchFailed, TrajectoryReport};
use std::path::PathBuf;

const AFTER_HELP: &str = "\
Prints the largest rise of V between steps, the worst margin of the dV/dt
bound along the run, and the pointwise search around it (exact dV/dt from
dual numbers at --cases points), then a verdict: the claim HOLDS (exit 0)
or FAILS (exit 1, with a shrunk counterexample). A scenario without a
sliding-mode controller makes no claim (exit 3).

A sampled-data scenario (--sample-period, or a [sampling] table) is
checked as the digital loop it is: V may rise by at most Ts^2 L/2 a sample
(L the sup of |d2V/dt2| over the sample) beyond Ts times the continuous
bound, and sigma stays in the band Ts max|dsigma/dt| (method 11).
--u-max and --u-rate-max are kept (where they bite, the claim fails);
noise, quantisation and delay make no claim (exit 3).

Examples:
  dobc verify pendulum-constant-disturbance                # holds
  dobc verify pendulum-sign --sample-period 1e-3           # the sampled-data claim
  dobc verify pendulum-constant-disturbance --kappa 0.1    # fails: kappa < 1/4
  dobc run pendulum-sat --dump-config > mine.toml && dobc verify --config mine.toml";

/// Arguments of `dobc verify`.
#[derive(Debug, clap::Args)]
#[command(after_help = AFTER_HELP, after_long_help = format!("{AFTER_HELP}\n\n{}", crate::exit::EXIT_CODES))]
pub struct VerifyArgs {
    /// Scenario name (see `dobc list`); or give --config FILE.toml.
    #[arg(conflicts_with = "config")]
    name: Option<String>,
    /// Verify the scenario described in this TOML file (see `dobc run --dump-config`).
    #[arg(long, value_name = "FILE.toml")]
    config: Option<PathBuf>,
    /// Build the controller with this kappa; below 1/4 it lies outside Theorem 1
    /// (SmcGains::outside_theorem) and the claim should fail.
    #[arg(long, allow_hyphen_values = true, value_parser = crate::number)]
    kappa: Option<f64>,
    /// Build the controller with this eta; eta <= 0 lies outside Theorem 1.
    #[arg(long, allow_hyphen_values = true, value_parser = crate::number)]
    eta: Option<f64>,
    /// Build the super-twisting controller with this k1.
    #[arg(long, allow_hyphen_values = true, value_parser = crate::number)]
    k1: Option<f64>,
    /// Build the super-twisting controller with this k2; below
    /// delta2 + 2 delta2^2/k1^2 (printed) the claim should fail.
    #[arg(long, allow_hyphen_values = true, value_parser = crate::number)]
    k2: Option<f64>,
    /// Override the horizon (s).
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = crate::number)]
    t_end: Option<f64>,
    /// Points of the pointwise search around the run (>= 1; Theorem 1 scenarios).
    #[arg(long, value_name = "N", default_value = "512", allow_hyphen_values = true, value_parser = crate::count_at_least_one)]
    cases: u64,
    /// Seed of the pointwise search.
    #[arg(long, default_value_t = 20100101)]
    seed: u64,
    #[command(flatten)]
    sampling: crate::sampling::VerifySamplingArgs,
    /// Refuse runs of more integration steps than this.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_MAX_STEPS_VERIFY, allow_hyphen_values = true, value_parser = crate::count_at_least_one)]
    max_steps: u64,
}

fn verify_error(e: VerifyError) -> Failure {
    match e {
        e @ VerifyError::NotApplicable { .. } => Failure::NoClaim(e.to_string()),
        e => Failure::Usage(e.to_string()),
    }
}

/// Runs `dobc verify`.
pub fn main(args: &VerifyArgs, out: &mut Out) -> Result<(), Failure> {
    let mut spec = crate::load_spec(args.name.as_deref(), args.config.as_deref(), "verify")?;
    let cases = u32::try_from(args.cases)
        .map_err(|_| Failure::Usage(format!("--cases {}: must be <= {}", args.cases, u32::MAX)))?;
    if let Some(t_end) = args.t_end {
        spec.t_end = t_end;
    }
    args.sampling.apply(&mut spec)?;
    if spec.sampling.is_some() && matches!(spec.controller, ControllerSpec::Adaptive { .. }) {
        return Err(Failure::NoClaim(format!(
            "no stability claim to verify for `{}` in the sampled-data loop: the sampled-data check \
             (method 11) covers Theorem 1's controller (eq. 14); Theorem 2's adaptive loop is checked \
             in continuous time (drop --sample-period / [sampling])",
            spec.name
        )));
    }
    // The work bound first (it names its override flag; a bad horizon
    // estimates to 0 steps and is named by the validation).
    // (--kappa/--eta are not part of the spec: the verifier builds that
    // design itself, outside Theorem 1 if asked.)
    check_steps(&spec, args.max_steps, "--max-steps")?;
    dobc_scenarios::validate(&spec).map_err(|e| Failure::Usage(e.to_string()))?;
    let options = VerifyOptions {
        kappa: args.kappa,
        eta: args.eta,
        t_end: args.t_end,
        k1: args.k1,
        k2: args.k2,
        cases,
        seed: args.seed,
    };
    let holds = if matches!(spec.controller, ControllerSpec::Sta { .. }) {
        // Moreno & Osorio's quadratic V, with the run's perturbation bound.
        match spec.plant.state_size() {
            3 => super_twisting::<3>(&spec, &options, out)?,
            _ => super_twisting::<2>(&spec, &options, out)?,
        }
    } else if matches!(spec.controller, ControllerSpec::Adaptive { .. }) {
        // --kappa/--eta rebuild eq. (14) outside Theorem 1; Theorem 2's
        // design has a claim, so a flag that cannot apply to it is a usage
        // error (exit 2), not "no claim" (exit 3). Its gains outside the
        // theorem are refused, with their key, when the scenario is read.
        if args.kappa.is_some() || args.eta.is_some() {
            return Err(Failure::Usage(format!(
                "--kappa/--eta: `{}` runs Theorem 2's adaptive controller (eq. 25); the flags rebuild                  Theorem 1's controller (eq. 14) only. Set its gains in the scenario file                  ([controller] eta, kappa, weight_law.gamma, error_law.k, bound_estimator.lambda)",
                spec.name
            )));
        }
        // Theorem 2 (eq. 29) along the run; the verdict is the paper's claim.
        let report = verify_adaptive_scenario(&spec, &options).map_err(verify_error)?;
        out.text(format_args!("{report}"));
        report.holds()
    } else {
        match spec.plant.state_size() {
            3 => theorem1::<3>(&spec, &options, out)?,
            _ => theorem1::<2>(&spec, &options, out)?,
        }
    };
    verdict(out, holds)
}

/// Theorem 1 at the plant's state size `NS` (a size the runner does not
/// build is the library's [`VerifyError::StateSize`], a usage error).
fn theorem1<const NS: usize>(spec: &ScenarioSpec, options: &VerifyOptions, out: &mut Out) -> Result<bool, Failure> {
    let report = verify_scenario::<NS>(spec, options).map_err(verify_error)?;
    print_report(out, &report);
    Ok(report.holds())
}

/// The super-twisting claim at the plant's state size `NS`.
fn super_twisting<const NS: usize>(
    spec: &ScenarioSpec,
    options: &VerifyOptions,
    out: &mut Out,
) -> Result<bool, Failure> {
    let report = verify_super_twisting_scenario::<NS>(spec, options).map_err(verify_error)?;
    out.text(format_args!("{report}"));
    Ok(report.holds())
}

fn verdict(out: &mut Out, holds: bool) -> Result<(), Failure> {
    if holds {
        outln!(out, "verdict: the claim HOLDS");
        Ok(())
    } else {
        outln!(out, "verdict: the claim FAILS");
        Err(Failure::Failed(String::new()))
    }
}

fn print_report<const NS: usize>(out: &mut Out, r: &VerifyReport<NS>) {
    outln!(out, "scenario: {}", r.name);
    outln!(out, "claim:    {}", r.claim);
    outln!(out, "design:   {}", r.design);
    match &r.trajectory {
        RunCheck::Continuous(t) => print_continuous(out, t),
        RunCheck::Sampled(t) => print_sampled(out, t),
    }
    print_search(out, r);
}

fn print_sampled<const NS: usize>(out: &mut Out, t: &SampledTrajectoryReport<NS>) {
    outln!(
        out,
        "run:      sampled-data loop, {} samples of Ts = {} s, V {:.6e} -> {:.6e}",
        t.samples,
        t.period,
        t.v_start,
        t.v_end
    );
    outln!(
        out,
        "claim along the run (method 11): V(k+1) - V(k) <= Ts B(k) + Ts^2 L(k) / 2, L = sup |d2V/dt2| over the sample"
    );
    if let Some((time, e)) = &t.ended_by {
        outln!(out, "          the run ended at t = {time}: {e}");
    }
    outln!(out, "largest rise of V over a sample: {:.3e}", t.largest_rise);
    if let Some(r) = &t.tightest {
        outln!(
            out,
            "tightest sample: t = {} (x = {:?}): V change {:.3e} against Ts B = {:.3e} + Ts^2 L/2 = {:.3e} (+ rounding {:.1e}; ratio {:.3})",
            r.t,
            r.x.as_slice(),
            r.change,
            r.first_order,
            r.second_order,
            r.tolerance,
            r.ratio()
        );
    }
    outln!(out, "sample violations: {}", t.rise_violations);
    outln!(
        out,
        "V rising outside the band |sigma| <= 2 Ts max|dsigma/dt| (beyond max(Ts B, 0)): {} samples",
        t.band_violations
    );
    if let Some(r) = &t.first_band_violation {
        outln!(
            out,
            "  first at t = {} (x = {:?}): V change {:.3e} at |sigma| = {:.3e} > band {:.3e}",
            r.t,
            r.x.as_slice(),
            r.change,
            r.sigma.abs(),
            r.band
        );
    }
    if let Some(w) = &t.worst_margin {
        outln!(
            out,
            "worst dV/dt-bound margin at the samples: B - dV/dt = {:.3e} at t = {} (dV/dt = {:.3e}, B = {:.3e}, x = {:?})",
            w.margin,
            w.report.signals.t,
            w.report.v_dot,
            w.report.bound.value().unwrap_or(f64::NAN),
            w.report.signals.x.as_slice()
        );
    }
    outln!(out, "pointwise violations at the samples: {}", t.point_violations);
    if let Some(b) = &t.band {
        outln!(
            out,
            "quasi-sliding band after t = {}: max |sigma| = {:.3e} (bound Ts max|dsigma/dt| = {:.3e})",
            b.t_reach,
            b.band,
            b.bound
        );
    }
}

fn print_continuous<const NS: usize>(out: &mut Out, t: &TrajectoryReport<NS>) {
    outln!(
        out,
        "run:      {} RK4 steps, V {:.6e} -> {:.6e}",
        t.steps,
        t.v_start,
        t.v_end
    );
    if let Some((time, e)) = &t.ended_by {
        outln!(out, "          the run ended at t = {time}: {e}");
    }
    match &t.largest_rise {
        Some(rise) => outln!(
            out,
            "largest rise of V: {:.3e} at t = {} (x = {:?}, V = {:.3e}); allowed {:.3e} + integrator tolerance {:.3e} (ratio {:.3})",
            rise.rise,
            rise.t,
            rise.x.as_slice(),
            rise.v,
            rise.allowance,
            rise.tolerance,
            rise.ratio()
        ),
        None => outln!(out, "largest rise of V: none (V never rose between steps)"),
    }
    outln!(out, "rise violations: {}", t.rise_violations);
    if let Some(w) = &t.worst_margin {
        outln!(
            out,
            "worst dV/dt-bound margin along the run: B - dV/dt = {:.3e} at t = {} (dV/dt = {:.3e}, B = {:.3e}, x = {:?})",
            w.margin,
            w.report.signals.t,
            w.report.v_dot,
            w.report.bound.value().unwrap_or(f64::NAN),
            w.report.signals.x.as_slice()
        );
    }
    outln!(out, "pointwise violations along the run: {}", t.point_violations);
    if let Some(c) = &t.chattering {
        outln!(
            out,
            "chattering on sigma = 0 after t = {}: max |sigma| = {:.3e} (bound h max|dsigma/dt| = {:.3e})",
            c.t_reach,
            c.band,
            c.bound
        );
    }
}

fn print_search<const NS: usize>(out: &mut Out, r: &VerifyReport<NS>) {
    let g = &r.region;
    outln!(
        out,
        "pointwise search region: x in {:?} .. {:?}, t in [0, {}], d~ = a sigma + b, |a| <= {}, |b| <= {:.3}",
        g.lower.as_slice(),
        g.upper.as_slice(),
        g.t_max,
        g.d_tilde_per_sigma,
        g.d_tilde_offset
    );
    match &r.search {
        Ok(p) => {
            out.text(format_args!("pointwise search: {} points, no counterexample", p.cases));
            if let Some((m, pt)) = &p.tightest {
                out.text(format_args!(
                    "; tightest relative margin {:.3e} at t = {}, x = {:?}",
                    m,
                    pt.t,
                    pt.x.as_slice()
                ));
            }
            outln!(out, "");
        }
        Err(SearchFailed::Counterexample(c)) => {
            outln!(out, "pointwise search: {c}");
            if let SearchFailure::Violation { report, .. } = &c.failure {
                outln!(
                    out,
                    "  at that point: V = {:.6e}, dV/dt = {:.6e}, bound = {:?}, u = {:.6e}",
                    report.v,
                    report.v_dot,
                    report.bound,
                    report.signals.u
                );
            }
        }
        Err(e) => outln!(out, "pointwise search: {e}"),
    }
}
