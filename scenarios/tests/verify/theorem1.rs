//! `verify_scenario` (Theorem 1, eqs. 18-19) on a canonical scenario.

use dobc_scenarios::canonical;
use dobc_scenarios::verify::{VerifyOptions, verify_scenario};
use dobc_validation::{Failure, SearchFailed, Violation};

/// The failure is V̇ above the bound (not an unevaluable point).
fn exceeds_bound<const N: usize>(f: &Failure<N>) -> bool {
    matches!(
        f,
        Failure::Violation {
            violation: Violation::BoundExceeded { .. },
            ..
        }
    )
}

/// `verify_scenario` on the canonical run: the claim holds along the run and
/// at every point searched around it.
#[test]
fn canonical_constant_disturbance_scenario_verifies() {
    let spec = canonical("pendulum-constant-disturbance").unwrap();
    let options = VerifyOptions {
        t_end: Some(10.0),
        cases: 128,
        ..VerifyOptions::default()
    };
    let r = verify_scenario::<2>(&spec, &options).unwrap();
    assert!(r.holds(), "{r:?}");
    let broken = VerifyOptions {
        kappa: Some(0.1),
        ..options
    };
    let r = verify_scenario::<2>(&spec, &broken).unwrap();
    assert!(!r.holds());
    // κ < 1/4 breaks the completing-the-square step (18)→(19): the search
    // must find V̇ above the bound, not abort or stop at an unevaluable point.
    match &r.search {
        Err(SearchFailed::Counterexample(c)) => {
            eprintln!("kappa = 0.1: {c}");
            assert!(exceeds_bound(&c.failure), "{c}");
        }
        other => panic!("expected a counterexample, got {other:?}"),
    }
}
