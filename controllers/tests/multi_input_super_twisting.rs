//! The super-twisting controller per channel (method §4.1) on the
//! two-link arm (method §6.2) with the vector NDO: σ reaches a
//! neighbourhood of 0 of the discretised algorithm's size, O(h²).

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_controllers::{MultiInputSuperTwisting, MultiInputSurface};
use dobc_core::nalgebra::{SMatrix, Vector2, Vector4};
use dobc_core::{FnReference, MultiInputLoop, MultiInputTruth, Rk4, ToScalar};
use dobc_observers::VectorNdo;
use dobc_plants::{ConstantVectorDisturbance, TwoLinkArm};

fn sinusoids(t: f64) -> (Vector4<f64>, Vector4<f64>) {
    let (s, c) = t.sin_cos();
    (
        Vector4::new(0.5 * s, 0.3 * c, 0.5 * c, -0.3 * s),
        Vector4::new(0.5 * c, -0.3 * s, -0.5 * s, -0.3 * c),
    )
}

/// The largest |σⱼ| over t ∈ [3, 5] s of a run at step `h`.
fn late_sigma(h: f64) -> f64 {
    let controller = MultiInputSuperTwisting::new(
        MultiInputSurface::mechanical(Vector2::new(2.0, 2.0)).unwrap(),
        Vector2::new(5.0, 5.0),
        Vector2::new(10.0, 10.0),
    )
    .unwrap();
    let lp = MultiInputLoop::new(
        MultiInputTruth::new(
            TwoLinkArm::slotine_li(),
            ConstantVectorDisturbance::new(Vector2::new(0.5, -0.3)).unwrap(),
        ),
        VectorNdo::new(SMatrix::<f64, 2, 4>::new(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 5.0)).unwrap(),
        controller,
        FnReference(sinusoids),
    );
    let mut s = lp.initial_state(Vector4::new(0.3, -0.2, 0.0, 0.0), Vector2::zeros());
    let steps = (5.0 / h).round() as u32;
    let mut worst: f64 = 0.0;
    for n in 0..steps {
        let t = f64::from(n) * h;
        let (next, out) = Rk4.step(&lp, t, &s, h).unwrap();
        if t >= 3.0 {
            worst = worst.max(out.sigma.unwrap().amax());
        }
        s = next;
    }
    worst
}

#[test]
fn sigma_settles_to_the_discretisation_s_size() {
    let coarse = late_sigma(2e-3);
    let fine = late_sigma(1e-3);
    // Each channel is the super-twisting algorithm, whose accuracy under
    // a step h is |σ| = O(h²) (Levant 1993; 2003, "Higher-order sliding
    // modes, differentiation and output-feedback control"): halving h
    // divides the late |σ| by about 4 (measured: 8.93e-6 at 2 ms, 2.38e-6
    // at 1 ms, ratio 3.76); [2.5, 6] allows the higher-order terms.
    let ratio = coarse / fine;
    assert!(
        (2.5..6.0).contains(&ratio),
        "{coarse:e} at 2 ms, {fine:e} at 1 ms: ratio {ratio}"
    );
    assert!(fine < 1e-5, "{fine:e}");
}

#[test]
fn gains_are_checked_by_name_and_convert() {
    let surface = MultiInputSurface::<f64, 4, 2>::mechanical(Vector2::new(2.0, 2.0)).unwrap();
    let e = MultiInputSuperTwisting::new(surface, Vector2::new(1.0, 1.0), Vector2::new(1.0, 0.0)).unwrap_err();
    assert_eq!(e.name, "k2[1]");
    let c = MultiInputSuperTwisting::new(surface, Vector2::new(1.0, 2.0), Vector2::new(3.0, 4.0)).unwrap();
    let c32 = c.to_scalar::<f32>().unwrap();
    assert_eq!(c32.gains().1, &Vector2::new(3.0f32, 4.0));
}
