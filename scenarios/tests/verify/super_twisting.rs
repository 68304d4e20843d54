//! `verify_super_twisting_scenario` (Moreno & Osorio's quadratic V,
//! method §10): the scenario's gains hold, and gains below the condition
//! are refuted with a shrunk counterexample.

use dobc_scenarios::canonical;
use dobc_scenarios::verify::{VerifyOptions, verify_super_twisting_scenario};
use dobc_validation::Failure;

#[test]
fn the_scenario_gains_meet_the_condition_and_hold() {
    let spec = canonical("pendulum-tracking-sta").unwrap();
    let report = verify_super_twisting_scenario::<2>(&spec, &VerifyOptions::default()).unwrap();
    println!("{report}");
    assert!(report.claim.conditions_hold());
    assert!(
        report.run_perturbation > 0.1,
        "the NDO leaves a perturbation: {}",
        report.run_perturbation
    );
    assert_eq!(report.trajectory.point_violations, 0);
    assert_eq!(report.trajectory.steps, 30_000);
    assert!(report.trajectory.v_end < 1e-3 * report.trajectory.v_start);
    assert!(report.counterexample.is_none());
    assert!(report.holds());
    // Without observer the perturbation is g ḋ, and the same gains hold.
    let spec = canonical("pendulum-tracking-sta-no-ndo").unwrap();
    let report = verify_super_twisting_scenario::<2>(&spec, &VerifyOptions::default()).unwrap();
    assert!(report.holds(), "{report}");
}

#[test]
fn gains_below_the_condition_are_refuted_with_a_shrunk_counterexample() {
    let spec = canonical("pendulum-tracking-sta").unwrap();
    let options = VerifyOptions {
        k2: Some(0.5),
        ..VerifyOptions::default()
    };
    let report = verify_super_twisting_scenario::<2>(&spec, &options).unwrap();
    println!("{report}");
    assert!(!report.claim.conditions_hold());
    assert!(!report.holds());
    let c = report.counterexample.expect("a counterexample");
    let Failure::Violation { report: at, .. } = &c.failure else {
        panic!("{c}")
    };
    // Inside the claimed class, and V rises there.
    assert!(report.claim.perturbation(&at.signals).abs() <= report.claim.delta2());
    assert!(at.v_dot > 0.0, "{c}");
    // Shrunk: proptest drives the coordinates it can to simple values.
    let p = c.at.point;
    let simple = |v: f64| v == 0.0 || v == p.t.trunc();
    assert!(
        simple(p.x[0]) || simple(p.x[1]) || p.d_tilde_offset == 0.0,
        "not shrunk: {c}"
    );
}
