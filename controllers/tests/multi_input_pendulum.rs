//! The m = p = 1 specialisation of the multi-input layer (method §4.1):
//! the pendulum of eq. (39) under the vector NDO and the multi-input SMC
//! through `MultiInputLoop`, against the single-input `ClosedLoop` of the
//! same design (the NDO with p = k x2, eq. 14 on σ = x1 + x2 − …).
//!
//! The multi-input code evaluates every sum from its first product and
//! the κ term for P = 1 in eq. (14)'s order (see `MultiInputSmc`), so the
//! two loops compute the same floating-point numbers: the states and u
//! are compared bit for bit at every step (their bit patterns), σ, d̂ and
//! d with `==`.

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_controllers::{LinearSurface, MultiInputSmc, MultiInputSmcGains, Saturation, Sign, SmcController, SmcGains};
use dobc_core::nalgebra::{SMatrix, SVector, Vector1, Vector2};
use dobc_core::{
    ClosedLoop, Disturbance, EvalError, LoopState, MultiInputLoop, MultiInputTruth, Reference, Rk4, SingleInput,
    SinusoidalReference, SwitchingLaw, System, Truth,
};
use dobc_observers::{LinearGain, Ndo, VectorNdo};
use dobc_plants::{InvertedPendulum, SineOfStateProduct, Sinusoid};

/// Runs both loops for `steps` RK4 steps of 1 ms from x(0) = [0.2, 0.1],
/// d̂(0) = −1, and asserts they agree at every step; returns the final x.
fn run_both<D, W, R>(disturbance: D, switching: W, reference: R, steps: u32) -> Vector2<f64>
where
    D: Disturbance<f64, 2> + Copy,
    W: SwitchingLaw<f64> + Copy,
    R: Reference<f64, 2> + Copy,
{
    let k = 3.0;
    let single = ClosedLoop::new(
        Truth::new(InvertedPendulum::<f64>::paper(), disturbance),
        Ndo::new(LinearGain::on_last_state(k).unwrap()),
        SmcController::new(
            LinearSurface::new(Vector2::new(1.0, 1.0)).unwrap(),
            switching,
            SmcGains::new(2.0).unwrap(),
        ),
        reference,
    );
    let multi = MultiInputLoop::new(
        MultiInputTruth::new(SingleInput(InvertedPendulum::<f64>::paper()), SingleInput(disturbance)),
        VectorNdo::new(SMatrix::<f64, 1, 2>::new(0.0, k)).unwrap(),
        MultiInputSmc::mechanical(
            Vector1::new(1.0),
            [switching],
            MultiInputSmcGains::new(Vector1::new(2.0)).unwrap(),
        )
        .unwrap(),
        reference,
    );
    let x0 = Vector2::new(0.2, 0.1);
    let mut a = single.initial_state(x0, -1.0);
    let mut b = multi.initial_state(x0, Vector1::new(-1.0));
    assert_eq!(a.observer, b.observer);
    let h = 1e-3;
    for n in 0..steps {
        let t = f64::from(n) * h;
        let (next_a, out_a) = Rk4.step(&single, t, &a, h).unwrap();
        let (next_b, out_b) = Rk4.step(&multi, t, &b, h).unwrap();
        assert_eq!(out_a.u.to_bits(), out_b.u[0].to_bits(), "u at t = {t}");
        assert_eq!(out_a.sigma, out_b.sigma.map(|s| s[0]), "sigma at t = {t}");
        assert_eq!(out_a.d_hat, out_b.d_hat.map(|d| d[0]), "d_hat at t = {t}");
        assert_eq!(out_a.d, out_b.d[0], "d at t = {t}");
        assert_eq!(
            bits(next_a.x.as_slice()),
            bits(next_b.x.as_slice()),
            "x at t = {}",
            t + h
        );
        assert_eq!(
            bits(next_a.observer.as_slice()),
            bits(next_b.observer.as_slice()),
            "z at t = {}",
            t + h
        );
        (a, b) = (next_a, next_b);
    }
    a.x
}

/// The bit patterns of `v`: equal bit patterns are the same numbers, signs
/// of zero included.
fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

#[test]
fn the_pendulum_through_the_multi_input_path_is_the_single_input_run() {
    let regulate = SinusoidalReference::new(0.0, 1.0, 0.0, 0.0).unwrap();
    let track = SinusoidalReference::new(0.1, 1.0, 0.0, 0.0).unwrap();
    // d of the state (evaluated at every stage), sat switching, regulation.
    let x = run_both(
        SineOfStateProduct::new(0.2).unwrap(),
        Saturation::new(0.05).unwrap(),
        regulate,
        10_000,
    );
    // The runs did control the pendulum: after 10 s the state is inside
    // the boundary layer's band (|σ| ≤ φ = 0.05 keeps |x1| ≤ φ + e^{−t}|x1(t0)|, method §2).
    assert!(x.amax() < 0.06, "{x}");
    // d of t alone (shared between the stages at one time), sign switching, tracking.
    let x = run_both(Sinusoid::new(0.5, 2.0, 0.0).unwrap(), Sign, track, 10_000);
    assert!((x[0] - 0.1 * 10f64.sin()).abs() < 0.01, "{x}");
}

#[test]
fn a_singular_input_gain_is_an_error_naming_t_x_and_the_singular_value() {
    // At x1 = π/2 the pendulum's g1 vanishes: C G1 = 0, smallest singular
    // value 0 (|cᵀg1| ≈ 1.364 |cos x1| of method §6 is 1.364 · 6.1e-17).
    let multi = MultiInputLoop::new(
        MultiInputTruth::new(
            SingleInput(InvertedPendulum::<f64>::paper()),
            SingleInput(Sinusoid::new(0.0, 1.0, 0.0).unwrap()),
        ),
        VectorNdo::new(SMatrix::<f64, 1, 2>::new(0.0, 3.0)).unwrap(),
        MultiInputSmc::mechanical(
            Vector1::new(1.0),
            [Sign],
            MultiInputSmcGains::new(Vector1::new(2.0)).unwrap(),
        )
        .unwrap(),
        SinusoidalReference::new(0.0, 1.0, 0.0, 0.0).unwrap(),
    );
    let s: LoopState<f64, 2, SVector<f64, 1>, ()> =
        multi.initial_state(Vector2::new(core::f64::consts::FRAC_PI_2, 0.0), Vector1::new(0.0));
    match multi.rate(0.25, &s) {
        Err(EvalError::SingularInputGain {
            t,
            x,
            smallest_singular_value,
            threshold,
        }) => {
            assert_eq!(t, 0.25);
            assert_eq!(x, vec![core::f64::consts::FRAC_PI_2, 0.0]);
            assert!(smallest_singular_value < 1e-15, "{smallest_singular_value}");
            assert_eq!(threshold, 1e-2);
        }
        other => panic!("expected SingularInputGain, got {other:?}"),
    }
    // The surface's shape is checked by name.
    let e = MultiInputSmc::<f64, 3, 1, Sign>::mechanical(
        Vector1::new(1.0),
        [Sign],
        MultiInputSmcGains::new(Vector1::new(1.0)).unwrap(),
    )
    .unwrap_err();
    assert_eq!(e.name, "N");
    let e = MultiInputSmc::<f64, 2, 1, Sign>::mechanical(
        Vector1::new(-1.0),
        [Sign],
        MultiInputSmcGains::new(Vector1::new(1.0)).unwrap(),
    )
    .unwrap_err();
    assert_eq!(e.name, "lambda[0]");
}
