//! Largest Lyapunov exponents of the gyro (eq. 41) by Benettin renormalisation.

use dobc_core::lit;
use dobc_core::nalgebra::Vector2;
use dobc_validation::chaos::{BenettinSettings, gyro_controlled, gyro_open_loop, largest_lyapunov_exponent};

#[test]
fn gyro_open_loop_is_chaotic_and_controlled_gyro_is_not() {
    let settings = BenettinSettings::new(5e-3, 20.0, 200.0, 20).unwrap();
    let open = gyro_open_loop();
    let y0 = open.initial_state(Vector2::new(lit(0.001), lit(0.5)), lit(0.0));
    let est = largest_lyapunov_exponent(&open, 0.0, y0, &settings).unwrap();
    eprintln!(
        "gyro-open-loop: lambda_1 = {:.4} 1/s, running {:?}",
        est.exponent, est.running
    );
    assert!(est.exponent > 0.05, "{est:?}");

    let controlled = gyro_controlled().unwrap();
    let y0 = controlled.initial_state(Vector2::new(lit(0.001), lit(0.5)), lit(0.1));
    let est = largest_lyapunov_exponent(&controlled, 0.0, y0, &settings).unwrap();
    eprintln!(
        "controlled gyro: lambda_1 = {:.4} 1/s, running {:?}",
        est.exponent, est.running
    );
    assert!(est.exponent < -0.1, "{est:?}");
}

/// Step-size and horizon sensitivity of the open-loop estimate: halving h
/// or running five times longer moves λ₁ by little against its size. The
/// three estimates (measured 0.201, 0.22, 0.22 s⁻¹) must be positive and
/// lie within 25 % of their mean: a finite-time exponent over T = 200 s of
/// a flow whose orbits take ~3 s fluctuates by O(√(3/200)) ≈ 12 % of λ₁,
/// and twice that is the allowance; an h-dependent (integrator-made)
/// exponent would spread wider.
#[test]
fn open_loop_estimate_is_insensitive_to_step_and_horizon() {
    let open = gyro_open_loop();
    let mut estimates = Vec::new();
    for (h, t) in [(5e-3, 200.0), (2.5e-3, 200.0), (5e-3, 1000.0)] {
        let settings = BenettinSettings::new(h, 20.0, t, 20).unwrap();
        let y0 = open.initial_state(Vector2::new(lit(0.001), lit(0.5)), lit(0.0));
        let est = largest_lyapunov_exponent(&open, 0.0, y0, &settings).unwrap();
        eprintln!("h = {h}, T = {t}: lambda_1 = {:.4}", est.exponent);
        estimates.push(est.exponent);
    }
    assert!(estimates.iter().all(|e| *e > 0.1), "{estimates:?}");
    let mean = estimates.iter().sum::<f64>() / estimates.len() as f64;
    let spread = estimates.iter().map(|e| (e - mean).abs()).fold(0.0, f64::max);
    assert!(spread <= 0.25 * mean, "{estimates:?}: spread {spread} around {mean}");
}
