//! The off-line LQR design reached through the facade, on a plant a user
//! writes down: a mass–spring–damper ẍ = (−k x − c ẋ + u)/m.

#![allow(clippy::unwrap_used)] // a test fails loudly by design

use dobc::core::nalgebra::{Matrix2, Vector2};
use dobc::design::lqr;

#[test]
fn a_users_mass_spring_damper_gets_a_stabilising_lqr_gain() {
    let (m, k, c) = (2.0, 3.0, 0.5);
    let a = Matrix2::new(0.0, 1.0, -k / m, -c / m);
    let b = Vector2::new(0.0, 1.0 / m);
    let d = lqr(&a, &b, &Matrix2::identity(), 1.0).unwrap();
    // The Riccati residual: entries of order 1, a few hundred roundings of
    // 2.2e-16 at most (the bound of design/tests/lqr.rs).
    assert!(d.residual < 1e-12, "{}", d.residual);
    // The closed loop A − b Kᵀ is stable: both eigenvalues in the open left
    // half plane, and its trace is tr A − bᵀK exactly (−c/m − K₂/m).
    assert!(d.closed_loop.iter().all(|(re, _)| *re < 0.0), "{:?}", d.closed_loop);
    let trace: f64 = d.closed_loop.iter().map(|(re, _)| re).sum();
    assert!((trace - (-c / m - d.gain[1] / m)).abs() < 1e-12, "{trace}");
}
