//! The quadrotor's attitude (method §6.3): decoupled axes at hover.

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::MultiInputPlant;
use dobc_core::nalgebra::{SVector, Vector3};
use dobc_plants::{QuadrotorAttitude, QuadrotorParameters};

#[test]
fn the_axes_are_decoupled_at_hover() {
    let quad = QuadrotorAttitude::<f64>::luukkonen();
    let [ixx, iyy, izz] = quad.parameters().inertia;
    // At hover (any small attitude, rates zero) the drift is zero and a
    // torque on one axis accelerates that axis alone, by τ / I.
    let hover = SVector::<f64, 6>::from_column_slice(&[0.05, -0.02, 0.3, 0.0, 0.0, 0.0]);
    let terms = quad.terms(&hover);
    assert_eq!(terms.f, SVector::<f64, 6>::zeros());
    for (axis, inertia) in [ixx, iyy, izz].into_iter().enumerate() {
        let mut tau = Vector3::zeros();
        tau[axis] = 1e-3;
        let x_dot = terms.field(&tau, &Vector3::zeros());
        for i in 0..6 {
            let expected = if i == axis + 3 { 1e-3 / inertia } else { 0.0 };
            assert_eq!(x_dot[i], expected, "axis {axis}, component {i}");
        }
    }
    // With one rate nonzero the gyroscopic terms (products of two rates)
    // still vanish: the linearisation at hover is the three double
    // integrators φ̈ = τφ/Ixx, θ̈ = τθ/Iyy, ψ̈ = τψ/Izz.
    for axis in 3..6 {
        let mut x = hover;
        x[axis] = 0.4;
        let f = quad.terms(&x).f;
        assert!(f.fixed_rows::<3>(3).iter().all(|v| *v == 0.0), "{f}");
    }
    // Ixx = Iyy: yaw is not driven by roll and pitch rates, while roll is
    // by pitch and yaw rates, at (Iyy − Izz)/Ixx θ̇ ψ̇.
    let x = SVector::<f64, 6>::from_column_slice(&[0.0, 0.0, 0.0, 0.3, 0.2, 0.1]);
    let f = quad.terms(&x).f;
    assert_eq!(f[5], 0.0);
    assert_eq!(f[3], (iyy - izz) / ixx * 0.2 * 0.1);
}

#[test]
fn thrust_differences_give_the_roll_and_pitch_torques() {
    let quad = QuadrotorAttitude::<f64>::luukkonen();
    // Hover thrust m g / 4 per rotor, rotor 4 raised by 0.1 N: τφ = l · 0.1.
    let hover = 0.468 * 9.81 / 4.0;
    let (roll, pitch) = quad.roll_pitch_torques([hover, hover, hover, hover + 0.1]);
    assert!((roll - 0.225 * 0.1).abs() < 1e-15);
    assert_eq!(pitch, 0.0);
    let mut p = QuadrotorParameters::<f64>::luukkonen();
    p.inertia[2] = -1.0;
    assert_eq!(QuadrotorAttitude::new(p).unwrap_err().name, "Izz");
}

/// The attitude held at φ = 0.1, θ = −0.05, ψ = 0.2 rad through a step
/// wind-gust torque from t = 1 s, with or without the vector NDO; the
/// attitude error and d − d̂ after 5 s.
fn hold(with_observer: bool) -> (f64, f64) {
    use dobc_controllers::{MultiInputSmc, MultiInputSmcGains, Saturation};
    use dobc_core::{ConstantReference, MultiInputLoop, MultiInputTruth, Rk4};
    use dobc_observers::{NoObserver, VectorNdo};
    use dobc_plants::FnVectorDisturbance;

    let quad = QuadrotorAttitude::<f64>::luukkonen();
    let [ixx, iyy, izz] = quad.parameters().inertia;
    let gust = |t: f64, _x: &SVector<f64, 6>| {
        if t >= 1.0 {
            Vector3::new(0.02, -0.01, 0.005)
        } else {
            Vector3::zeros()
        }
    };
    let truth = MultiInputTruth::new(quad, FnVectorDisturbance(gust));
    let sat = Saturation::new(0.05).unwrap();
    // η = 1 rad/s² per channel, below what the gust gives σ̇: d/I =
    // (4.1, 2.1, 0.57) rad/s².
    let smc = MultiInputSmc::mechanical(
        Vector3::new(4.0, 4.0, 4.0),
        [sat, sat, sat],
        MultiInputSmcGains::new(Vector3::new(1.0, 1.0, 1.0)).unwrap(),
    )
    .unwrap();
    let target = SVector::<f64, 6>::from_column_slice(&[0.1, -0.05, 0.2, 0.0, 0.0, 0.0]);
    let reference = ConstantReference::new(target).unwrap();
    let h = 1e-3;
    let x0 = SVector::<f64, 6>::zeros();
    if with_observer {
        // p = L x with L = 20 diag(Ixx, Iyy, Izz) on the rates: Λ = L G2 = 20 I.
        let mut l = dobc_core::nalgebra::SMatrix::<f64, 3, 6>::zeros();
        for (j, inertia) in [ixx, iyy, izz].into_iter().enumerate() {
            l[(j, j + 3)] = 20.0 * inertia;
        }
        let lp = MultiInputLoop::new(truth, VectorNdo::new(l).unwrap(), smc, reference);
        let mut s = lp.initial_state(x0, Vector3::zeros());
        let mut out = None;
        for n in 0..5000 {
            let (next, o) = Rk4.step(&lp, f64::from(n) * h, &s, h).unwrap();
            (s, out) = (next, Some(o));
        }
        let o = out.unwrap();
        (
            (s.x - target).fixed_rows::<3>(0).amax(),
            (o.d - o.d_hat.unwrap()).amax(),
        )
    } else {
        let lp = MultiInputLoop::new(truth, NoObserver, smc, reference);
        let mut s = lp.initial_state(x0, Vector3::zeros());
        for n in 0..5000 {
            s = Rk4.step(&lp, f64::from(n) * h, &s, h).unwrap().0;
        }
        ((s.x - target).fixed_rows::<3>(0).amax(), f64::NAN)
    }
}

#[test]
fn the_observer_holds_the_attitude_through_a_gust() {
    let (error, d_error) = hold(true);
    // With d̂ → d the loop keeps |σⱼ| ≤ φ = 0.05, so each angle within
    // φ/λ = 0.0125 rad of its target (method §2 per channel), and at rest
    // σ → 0; d̃ decays as e^{−20 t} after the step at 1 s, 4 s before.
    assert!(error < 1e-3, "attitude error {error:e} rad");
    assert!(d_error < 1e-6, "|d - d_hat| = {d_error:e} N m");
    // Without the observer the gust outweighs η: the error leaves the band.
    let (error, _) = hold(false);
    assert!(error > 0.0125, "attitude error {error:e} rad without the observer");
}
