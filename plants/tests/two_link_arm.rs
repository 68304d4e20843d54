//! The planar two-link arm (method §6.2): H(q) symmetric positive
//! definite, energy conserved with u = d = 0, and the multi-input fields.

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::nalgebra::{SVector, Vector2, Vector4};
use dobc_core::{EvalError, MultiInputPlant, Rate, Rk4, System};
use dobc_plants::{TwoLinkArm, TwoLinkParameters};
use proptest::prelude::*;

proptest! {
    /// H(q) is symmetric with positive leading minors at every q (it
    /// depends on q2 alone): H11 > 0 and det H > 0.
    #[test]
    fn the_inertia_matrix_is_symmetric_positive_definite(q2 in -10.0f64..10.0) {
        let h = TwoLinkArm::<f64>::slotine_li().inertia_matrix(q2);
        prop_assert_eq!(h[(0, 1)], h[(1, 0)]);
        prop_assert!(h[(0, 0)] > 0.0);
        // By hand for these parameters: H11 = 1.666 + cos q2, H22 = 0.333,
        // H12 = 0.333 + 0.5 cos q2, so det H = 0.443889 − 0.25 cos² q2 ≥ 0.193889.
        let det = h[(0, 0)] * h[(1, 1)] - h[(0, 1)] * h[(1, 0)];
        prop_assert!(det > 0.1938, "det H = {} at q2 = {}", det, q2);
    }

    /// G1 = G2 = [0; H⁻¹]: H times the lower block is the identity.
    #[test]
    fn the_input_matrix_is_the_inverse_inertia(q1 in -3.0f64..3.0, q2 in -3.0f64..3.0, w1 in -2.0f64..2.0, w2 in -2.0f64..2.0) {
        let arm = TwoLinkArm::<f64>::slotine_li();
        let x = Vector4::new(q1, q2, w1, w2);
        let terms = arm.terms(&x);
        let h = arm.inertia_matrix(q2);
        let lower = terms.g1.fixed_rows::<2>(2).into_owned();
        // A 2×2 inverse of entries ≤ 3 with det ≥ 0.19: a few ulp, 1e-13.
        prop_assert!((h * lower - dobc_core::nalgebra::Matrix2::identity()).amax() < 1e-13);
        prop_assert_eq!(terms.g1, terms.g2);
        prop_assert!(terms.g1.fixed_rows::<2>(0).iter().all(|v| *v == 0.0));
        prop_assert_eq!(terms.f[0], w1);
        // ẋ's lower block solves H q̈ = u − C q̇ − g.
        let u = Vector2::new(0.7, -0.4);
        let acc = terms.field(&u, &Vector2::zeros()).fixed_rows::<2>(2).into_owned();
        prop_assert!((h * acc - (u - arm.bias_torques(&x))).amax() < 1e-12);
    }
}

/// The unforced arm.
struct Free(TwoLinkArm<f64>);

impl System<f64> for Free {
    type State = SVector<f64, 4>;
    type Output = ();
    type TimeTerms = ();
    fn time_terms(&self, _t: f64) {}
    fn rate(&self, _t: f64, x: &SVector<f64, 4>) -> Result<Rate<SVector<f64, 4>, ()>, EvalError> {
        Ok(Rate {
            derivative: self.0.terms(x).field(&Vector2::zeros(), &Vector2::zeros()),
            output: (),
        })
    }
}

/// The largest |E(t) − E(0)| over 2 s of RK4 at step `h`.
fn energy_drift(h: f64) -> f64 {
    let arm = Free(TwoLinkArm::slotine_li());
    let mut x = Vector4::new(0.5, -0.3, 0.0, 1.0);
    let e0 = arm.0.energy(&x);
    let steps = (2.0 / h).round() as u32;
    let mut worst: f64 = 0.0;
    for n in 0..steps {
        x = Rk4.step(&arm, f64::from(n) * h, &x, h).unwrap().0;
        worst = worst.max((arm.0.energy(&x) - e0).abs());
    }
    worst
}

#[test]
fn energy_is_conserved_to_rk4_order() {
    let coarse = energy_drift(4e-3);
    let fine = energy_drift(2e-3);
    // RK4's global error is O(h⁴): halving h divides the drift by 2⁴ = 16
    // while it dominates the rounding (measured: 1.07e-6 J at 4 ms,
    // 7.05e-8 J at 2 ms, ratio 15.2, against a rounding of ~1e-13 J);
    // [10, 24] allows the higher-order terms at these steps.
    let ratio = coarse / fine;
    assert!(
        (10.0..24.0).contains(&ratio),
        "drift {coarse:e} at h = 4 ms, {fine:e} at 2 ms: ratio {ratio}"
    );
    // And it is small against the energy swapped, ~10 J (m g l).
    assert!(fine < 1e-6, "{fine:e}");
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let mut p = TwoLinkParameters::<f64>::slotine_li();
    p.centres_of_mass[1] = 1.5;
    assert_eq!(TwoLinkArm::new(p).unwrap_err().name, "lc2");
    let mut p = TwoLinkParameters::<f64>::slotine_li();
    p.masses[0] = 0.0;
    assert_eq!(TwoLinkArm::new(p).unwrap_err().name, "m1");
    assert!(TwoLinkArm::new(TwoLinkParameters::<f64>::slotine_li()).is_ok());
}
