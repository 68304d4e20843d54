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
