//! The design check of C G1's invertibility over a region (method §4.1).

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_controllers::MultiInputSurface;
use dobc_core::SingleInput;
use dobc_core::nalgebra::{Vector1, Vector2, Vector4};
use dobc_plants::{InvertedPendulum, TwoLinkArm};

#[test]
fn the_two_link_arm_keeps_its_authority_everywhere() {
    // C = [diag(λ), I] picks G1's lower block: C G1 = H(q)⁻¹, whose smallest
    // singular value is 1 / λmax(H). H depends on q2 alone and λmax is
    // largest at q2 = 0, where H = [[2.666, 0.833], [0.833, 0.333]]:
    // trace 2.999, det 0.193889 (method §6.2), λmax = (2.999 +
    // √(2.999² − 4 · 0.193889)) / 2 = 2.932892, so σ_min = 0.340960 (0.34096045).
    let surface = MultiInputSurface::<f64, 4, 2>::mechanical(Vector2::new(2.0, 2.0)).unwrap();
    let grid = (-20..=20)
        .flat_map(|i| (-20..=20).map(move |j| Vector4::new(f64::from(i) * 0.15, f64::from(j) * 0.15, 0.3, -0.2)));
    let (value, at) = surface
        .check_invertible_over(&TwoLinkArm::slotine_li(), grid, 1e-2)
        .unwrap();
    let expected = 2.0 / (2.999 + (2.999f64 * 2.999 - 4.0 * 0.193889).sqrt());
    // The Jacobi iteration's stopping rule (1e-15 of the Gram matrix's
    // size) and the roundings of the two evaluations: 1e-12.
    assert!((value - expected).abs() < 1e-12, "{value} vs {expected}");
    assert!(at[1].abs() < 1e-12, "smallest at q2 = {}", at[1]);
}

#[test]
fn the_pendulum_loses_its_authority_near_a_right_angle() {
    // |cᵀg1| ≈ 1.364 |cos x1| (method §6): below 1e-2 within 7.3e-3 rad of
    // π/2; the grid's point nearest it is x1 = 1.57 (100 · 0.0157).
    let surface = MultiInputSurface::<f64, 2, 1>::mechanical(Vector1::new(1.0)).unwrap();
    let grid = (0..=100).map(|i| Vector2::new(f64::from(i) * 0.0157, 0.0));
    let e = surface
        .check_invertible_over(&SingleInput(InvertedPendulum::<f64>::paper()), grid, 1e-2)
        .unwrap_err();
    assert_eq!(e.name, "C");
    assert!(e.value < 1e-2 && e.bound.contains("x = [1.56"), "{e}");
    let none: Vec<Vector2<f64>> = Vec::new();
    let e = surface
        .check_invertible_over(&SingleInput(InvertedPendulum::<f64>::paper()), none, 1e-2)
        .unwrap_err();
    assert_eq!(e.name, "states");
}
