//! `dobc verify NAME`: check a scenario's Lyapunov claim along its run and
//! pointwise around it (dobc-validation, SPEC §9). Adaptive scenarios check
//! Theorem 2 (eq. 29) along the run, as stated and in the corrected form.
//!
//! Exit codes: 0 the claim holds, 1 it does not (a counterexample or a rise
//! of V is printed), 2 no claim applies or the scenario cannot be built.

use dobc_scenarios::{CANONICAL_NAMES, ControllerSpec, VARIANT_NAMES, canonical};
use dobc_validation::{
    Failure, SearchFailed, VerifyError, VerifyOptions, VerifyReport, verify_adaptive_scenario, verify_scenario,
    verify_super_twisting_scenario,
};
use std::process::ExitCode;

/// Arguments of `dobc verify`.
#[derive(Debug, clap::Args)]
pub struct VerifyArgs {
    /// Scenario name (see `dobc list`).
    name: String,
    /// Build the controller with this κ; below 1/4 it lies outside Theorem 1
    /// (SmcGains::outside_theorem) and the claim should fail.
    #[arg(long, allow_negative_numbers = true)]
    kappa: Option<f64>,
    /// Build the controller with this η; η <= 0 lies outside Theorem 1.
    #[arg(long, allow_negative_numbers = true)]
    eta: Option<f64>,
    /// Build the super-twisting controller with this k1.
    #[arg(long, allow_negative_numbers = true)]
    k1: Option<f64>,
    /// Build the super-twisting controller with this k2; below
    /// delta2 + 2 delta2^2/k1^2 (printed) the claim should fail.
    #[arg(long, allow_negative_numbers = true)]
    k2: Option<f64>,
    /// Override the horizon (s).
    #[arg(long)]
    t_end: Option<f64>,
    /// Points of the pointwise search around the run.
    #[arg(long, default_value_t = 512)]
    cases: u32,
    /// Seed of the pointwise search.
    #[arg(long, default_value_t = 20100101)]
    seed: u64,
}

/// Runs `dobc verify`.
pub fn main(args: &VerifyArgs) -> ExitCode {
    let Some(spec) = canonical(&args.name) else {
        eprintln!(
            "error: unknown scenario `{}`; known: {}, {}",
            args.name,
            CANONICAL_NAMES.join(", "),
            VARIANT_NAMES.join(", ")
        );
        return ExitCode::from(2);
    };
    let options = VerifyOptions {
        kappa: args.kappa,
        eta: args.eta,
        t_end: args.t_end,
        k1: args.k1,
        k2: args.k2,
        cases: args.cases,
        seed: args.seed,
    };
    if matches!(spec.controller, ControllerSpec::Sta { .. }) {
        // Moreno & Osorio's quadratic V, with the run's perturbation bound.
        return match verify_super_twisting_scenario(&spec, &options) {
            Ok(report) => {
                print!("{report}");
                verdict(report.holds())
            }
            Err(e @ VerifyError::NotApplicable { .. }) => {
                eprintln!("{e}");
                ExitCode::from(2)
            }
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::from(2)
            }
        };
    }
    if matches!(spec.controller, ControllerSpec::Adaptive { .. }) {
        // Theorem 2 (eq. 29) along the run; the verdict is the paper's claim.
        return match verify_adaptive_scenario(&spec, &options) {
            Ok(report) => {
                print!("{report}");
                verdict(report.holds())
            }
            Err(e @ VerifyError::NotApplicable { .. }) => {
                eprintln!("{e}");
                ExitCode::from(2)
            }
            Err(e) => {
                eprintln!("error: {e}");
                ExitCode::from(2)
            }
        };
    }
    match verify_scenario(&spec, &options) {
        Ok(report) => {
            print_report(&report);
            verdict(report.holds())
        }
        Err(e @ VerifyError::NotApplicable { .. }) => {
            eprintln!("{e}");
            ExitCode::from(2)
        }
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(2)
        }
    }
}

fn verdict(holds: bool) -> ExitCode {
    if holds {
        println!("verdict: the claim HOLDS");
        ExitCode::SUCCESS
    } else {
        println!("verdict: the claim FAILS");
        ExitCode::FAILURE
    }
}

fn print_report(r: &VerifyReport) {
    let t = &r.trajectory;
    println!("scenario: {}", r.name);
    println!("claim:    {}", r.claim);
    println!("design:   {}", r.design);
    println!(
        "run:      {} RK4 steps, V {:.6e} -> {:.6e}",
        t.steps, t.v_start, t.v_end
    );
    if let Some((time, e)) = &t.ended_by {
        println!("          the run ended at t = {time}: {e}");
    }
    match &t.largest_rise {
        Some(rise) => println!(
            "largest rise of V: {:.3e} at t = {} (x = {:?}, V = {:.3e}); allowed {:.3e} + integrator tolerance {:.3e} (ratio {:.3})",
            rise.rise,
            rise.t,
            rise.x.as_slice(),
            rise.v,
            rise.allowance,
            rise.tolerance,
            rise.ratio()
        ),
        None => println!("largest rise of V: none (V never rose between steps)"),
    }
    println!("rise violations: {}", t.rise_violations);
    if let Some(w) = &t.worst_margin {
        println!(
            "worst dV/dt-bound margin along the run: B - dV/dt = {:.3e} at t = {} (dV/dt = {:.3e}, B = {:.3e}, x = {:?})",
            w.margin,
            w.report.signals.t,
            w.report.v_dot,
            w.report.bound.value().unwrap_or(f64::NAN),
            w.report.signals.x.as_slice()
        );
    }
    println!("pointwise violations along the run: {}", t.point_violations);
    if let Some(c) = &t.chattering {
        println!(
            "chattering on sigma = 0 after t = {}: max |sigma| = {:.3e} (bound h max|dsigma/dt| = {:.3e})",
            c.t_reach, c.band, c.bound
        );
    }
    let g = &r.region;
    println!(
        "pointwise search region: x in {:?} .. {:?}, t in [0, {}], d~ = a sigma + b, |a| <= {}, |b| <= {:.3}",
        g.lower.as_slice(),
        g.upper.as_slice(),
        g.t_max,
        g.d_tilde_per_sigma,
        g.d_tilde_offset
    );
    match &r.search {
        Ok(p) => {
            print!("pointwise search: {} points, no counterexample", p.cases);
            if let Some((m, pt)) = &p.tightest {
                print!(
                    "; tightest relative margin {:.3e} at t = {}, x = {:?}",
                    m,
                    pt.t,
                    pt.x.as_slice()
                );
            }
            println!();
        }
        Err(SearchFailed::Counterexample(c)) => {
            println!("pointwise search: {c}");
            if let Failure::Violation { report, .. } = &c.failure {
                println!(
                    "  at that point: V = {:.6e}, dV/dt = {:.6e}, bound = {:?}, u = {:.6e}",
                    report.v, report.v_dot, report.bound, report.signals.u
                );
            }
        }
        Err(e) => println!("pointwise search: {e}"),
    }
}
