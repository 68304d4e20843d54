//! The adaptive integrator and RK4 give the same closed loop.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_scenarios::{IntegratorSpec, ScenarioSpec, canonical, run};

#[test]
fn dormand_prince_and_rk4_agree_on_pendulum_sat() {
    let rk4 = ScenarioSpec {
        t_end: 5.0,
        ..canonical("pendulum-sat").unwrap()
    };
    let dp = ScenarioSpec {
        integrator: IntegratorSpec::DormandPrince45 {
            atol: 1e-11,
            rtol: 1e-11,
            h_initial: 1e-4,
            h_min: 1e-12,
            h_max: 0.1,
        },
        ..rk4.clone()
    };
    let a = run(&rk4, 1, &mut ()).unwrap();
    let b = run(&dp, 1, &mut ()).unwrap();
    assert_eq!(b.t_final, 5.0);
    assert!(b.steps < a.steps, "adaptive steps {} vs fixed {}", b.steps, a.steps);
    for (x, y) in a.x_final.iter().zip(&b.x_final) {
        assert!((x - y).abs() < 1e-8, "RK4 {x} vs DP45 {y}");
    }
}
