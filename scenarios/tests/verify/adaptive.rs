//! `verify_adaptive_scenario` (Theorem 2, eq. 29) along the canonical
//! adaptive runs: the paper's claim and the corrected one.

use dobc_scenarios::verify::{VerifyOptions, verify_adaptive_scenario};
use dobc_scenarios::{ControllerSpec, SwitchingSpec, canonical};

/// Item 4 of the issue: Theorem 2 on the real Δf of pendulum-adaptive, a
/// measurement. W* is the ridge least-squares fit over the run's widened
/// bounding box, ε* its largest residual there, ρ* = [0.3, 0.2]
/// (|Δu| ≤ 0.3 x1² + 0.2 x2² holds exactly). The asserted outcome is the
/// measured one (see the printout): the bound holds at every state outside
/// the layer (340 states, all in the reaching phase t < 0.5 s, margin
/// ≥ 0.46), inside the layer nothing is claimed. The first 3 s of the 30 s
/// run keep the test fast in debug (`dobc verify pendulum-adaptive` runs all
/// 30 s: the same 340 claimed states).
#[test]
fn theorem2_along_the_pendulum_adaptive_run() {
    let spec = canonical("pendulum-adaptive").unwrap();
    let options = VerifyOptions {
        t_end: Some(3.0),
        ..Default::default()
    };
    let r = verify_adaptive_scenario(&spec, &options).unwrap();
    eprintln!("{r}");
    assert_eq!(r.rho_star, vec![0.3, 0.2]);
    assert!(r.paper.ended_by.is_none() && r.paper.steps == 3_000, "{r}");
    // Assumption 1 along the run with the fitted constants.
    assert!(r.run_residual <= r.epsilon_star, "{r}");
    // Non-vacuous: the claim is tested on the reaching phase.
    assert!(r.paper.outside_layer >= 100, "{r}");
    assert!(r.paper.holds() && r.corrected.holds(), "{r}");
    let worst = r.paper.worst_outside.as_ref().unwrap().margin;
    assert!(worst > 0.1, "measured worst margin 0.46; got {worst}");
}

/// The same measurement on gyro-adaptive (first 3 s): W* fitted to
/// β sin x1, no Δu. Outside the layer both bounds hold; inside it the
/// paper's formula is exceeded at more states than the corrected one (the
/// observer p = 10 x2 sees Δf = β sin x1), measured over the whole 20 s run
/// as 455 against 0 of 19814 (`dobc verify gyro-adaptive`).
#[test]
fn theorem2_along_the_gyro_adaptive_run() {
    let spec = canonical("gyro-adaptive").unwrap();
    let options = VerifyOptions {
        t_end: Some(3.0),
        ..Default::default()
    };
    let r = verify_adaptive_scenario(&spec, &options).unwrap();
    eprintln!("{r}");
    assert!(r.rho_star.is_empty());
    assert!(r.run_residual <= r.epsilon_star, "{r}");
    assert!(r.paper.outside_layer >= 50, "{r}");
    assert!(r.paper.holds() && r.corrected.holds(), "{r}");
    assert!(r.paper.inside_exceeded >= r.corrected.inside_exceeded, "{r}");
}

/// With s = sign the paper's claim is tested at every state of the
/// pendulum-adaptive run (no layer exempts any), sliding motion included,
/// and it holds there: the cross term −d̃ l(Δf + g1Δu) of method §5 that
/// refutes it pointwise near σ = 0 is dominated along this run (measured:
/// 3001 of 3001 states claimed, none exceeded, worst margin 2.3e-3).
#[test]
fn with_sign_switching_the_claim_is_tested_everywhere_along_the_run() {
    let mut spec = canonical("pendulum-adaptive").unwrap();
    if let ControllerSpec::Adaptive { switching, .. } = &mut spec.controller {
        *switching = SwitchingSpec::Sign;
    }
    let options = VerifyOptions {
        t_end: Some(3.0),
        ..Default::default()
    };
    let r = verify_adaptive_scenario(&spec, &options).unwrap();
    assert_eq!(r.paper.outside_layer, 3001, "{r}");
    assert!(r.paper.holds() && r.corrected.holds(), "{r}");
}

/// The Theorem 2 check builds its loop with the runner's checks: a
/// non-finite d̂(0) is refused naming `d_hat0`, and the arm (3 states, no
/// 2-state Δf) naming `plant.kind`.
#[test]
fn the_theorem2_check_refuses_what_the_runner_refuses() {
    use dobc_scenarios::ScenarioError;
    use dobc_scenarios::verify::VerifyError;
    let key_of = |e: VerifyError| match e {
        VerifyError::Scenario(ScenarioError::Invalid { key, .. }) => key,
        other => panic!("expected an invalid scenario value, got {other}"),
    };
    let mut spec = canonical("pendulum-adaptive").unwrap();
    spec.d_hat0 = f64::NAN;
    let e = verify_adaptive_scenario(&spec, &VerifyOptions::default()).unwrap_err();
    assert_eq!(key_of(e), "d_hat0");
    let mut arm = canonical("arm-tracking").unwrap();
    arm.controller = canonical("pendulum-adaptive").unwrap().controller;
    arm.truth.model_error = dobc_scenarios::ModelErrorSpec::None;
    let e = verify_adaptive_scenario(&arm, &VerifyOptions::default()).unwrap_err();
    assert_eq!(key_of(e), "plant.kind");
}
