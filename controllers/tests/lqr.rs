//! The LQR baseline at run time (method §10.6): on the double integrator
//! with the closed-form gain K = [1, √3], its tracking error is the LQR's
//! closed loop ë + √3ė + e = 0; the feedforward's d̂ term; the errors.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;

use common::{Chain, at, run};
use dobc_controllers::LqrController;
use dobc_core::nalgebra::{Vector1, Vector2};
use dobc_core::{
    ClosedLoop, CompanionTerms, Controller, ControllerInput, Estimate, Reference, ReferencePoint, SinusoidalReference,
    ToScalar, Truth,
};
use dobc_observers::NoObserver;
use dobc_plants::ConstantDisturbance;

/// The gain dobc-design computes for the double integrator with Q = I,
/// R = 1 (checked against it there to 1e-12).
fn k() -> Vector2<f64> {
    Vector2::new(1.0, 3f64.sqrt())
}

#[test]
fn tracking_error_follows_the_closed_loop_in_closed_form() {
    let reference = SinusoidalReference::new(0.5, 2.0, 0.0, 0.0).unwrap();
    let lqr = LqrController::new(k())
        .unwrap()
        .with_feedforward(Vector2::zeros(), 1.0)
        .unwrap();
    let lp = ClosedLoop::new(
        Truth::new(Chain, ConstantDisturbance::new(0.0).unwrap()),
        NoObserver,
        lqr,
        reference,
    );
    let x0 = Vector2::new(0.3, -0.2);
    let r0: ReferencePoint<f64, 2> = reference.at(0.0);
    let (e0, de0) = (x0[0] - r0.state[0], x0[1] - r0.state[1]);
    let rows = run(&lp, x0, 10.0, 1e-3);
    // ë + √3 ė + e = 0: roots −√3/2 ± i/2.
    let a = 3f64.sqrt() / 2.0;
    let closed = |t: f64| (-a * t).exp() * (e0 * (t / 2.0).cos() + 2.0 * (de0 + a * e0) * (t / 2.0).sin());
    let worst = rows.iter().map(|r| (r.e[0] - closed(r.t)).abs()).fold(0.0, f64::max);
    println!("max |e - closed form| = {worst:e}");
    // RK4's global error is O(h⁴) times the solution's fifth derivatives
    // (the reference's are 0.5·2⁵ = 16): about 16·1e-12 over the run at
    // h = 1e-3; 1e-9 leaves a factor 60.
    assert!(worst < 1e-9, "{worst}");
    assert!(rows.iter().all(|r| r.sigma.is_none()));
}

#[test]
fn feedforward_cancels_the_estimate_through_the_channel_gain() {
    let lqr = LqrController::new(k())
        .unwrap()
        .at_operating_point(Vector2::new(0.1, 0.0), 0.5)
        .unwrap()
        .with_feedforward(Vector2::new(-2.0, 0.5), 4.0)
        .unwrap();
    let x = Vector2::new(0.3, -0.1);
    let reference = ReferencePoint {
        state: Vector2::new(0.2, 0.05),
        rate: Vector2::new(0.05, -0.7),
    };
    let e = x - reference.state;
    let off = reference.state - Vector2::new(0.1, 0.0);
    let expected = 0.5 - k().dot(&e) + (-0.7 - (-2.0 * off[0] + 0.5 * off[1])) / 4.0;
    let plain = LqrController::new(k()).unwrap();
    at(x, reference, CompanionTerms::new(x, 0.0, 4.0, 1.5), |input| {
        let u0 = lqr.control(input, &()).unwrap().u;
        assert!((u0 - expected).abs() < 1e-15, "{u0} vs {expected}");
        let with = ControllerInput {
            estimate: Some(Estimate::with_error_gain(0.8, 1.0)),
            ..*input
        };
        let u1 = lqr.control(&with, &()).unwrap().u;
        assert!((u1 - (u0 - 1.5 * 0.8 / 4.0)).abs() < 1e-15);
        // Without feedforward the estimate is not used.
        assert_eq!(plain.control(&with, &()).unwrap().u, -k().dot(&e));
    });
    // f32, every bound checked again.
    let lqr32 = lqr.to_scalar::<f32>().unwrap();
    assert_eq!(lqr32.feedforward().unwrap().1, 4.0_f32);
}

#[test]
fn bad_parameters_name_their_key() {
    assert_eq!(LqrController::new(Vector1::new(f64::NAN)).unwrap_err().name, "gain[0]");
    let c = LqrController::new(k()).unwrap();
    assert_eq!(
        c.at_operating_point(Vector2::new(0.0, f64::INFINITY), 0.0)
            .unwrap_err()
            .name,
        "operating_state[1]"
    );
    assert_eq!(
        c.at_operating_point(Vector2::zeros(), f64::NAN).unwrap_err().name,
        "operating_input"
    );
    assert_eq!(c.with_feedforward(Vector2::zeros(), 0.0).unwrap_err().name, "b_last");
    assert_eq!(
        c.with_feedforward(Vector2::new(f64::NAN, 0.0), 1.0).unwrap_err().name,
        "a_last[0]"
    );
}
