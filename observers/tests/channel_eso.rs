//! The ESO per channel (method §4.1, §10.1): the closed-form error of each
//! channel for a constant G2, convergence on the two-link arm (method §6.2)
//! under a constant disturbance torque, and its refusals.

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::nalgebra::{Matrix2, SMatrix, Vector2, Vector4};
use dobc_core::{EvalError, MultiInputObserver, MultiInputPlant, MultiInputTerms, Rate, Rk4, System};
use dobc_observers::ChannelEso;
use dobc_plants::TwoLinkArm;

/// Two carts with coupled disturbance inputs: q̈ = u + B d, B constant
/// (N = 4, M = P = 2).
struct Carts(Matrix2<f64>);

impl MultiInputPlant<f64, 4, 2, 2> for Carts {
    fn terms(&self, x: &Vector4<f64>) -> MultiInputTerms<f64, 4, 2, 2> {
        let lower = |m: &Matrix2<f64>| SMatrix::<f64, 4, 2>::from_fn(|i, j| if i >= 2 { m[(i - 2, j)] } else { 0.0 });
        MultiInputTerms {
            f: Vector4::new(x[2], x[3], 0.0, 0.0),
            g1: lower(&Matrix2::identity()),
            g2: lower(&self.0),
        }
    }
}

/// A plant and the ESO integrated together under a constant d and a
/// state feedback u(x).
struct Run<Q> {
    plant: Q,
    eso: ChannelEso<f64, 2>,
    d: Vector2<f64>,
    feedback: fn(&Vector4<f64>) -> Vector2<f64>,
}

impl<Q: MultiInputPlant<f64, 4, 2, 2>> System<f64> for Run<Q> {
    type State = (Vector4<f64>, SMatrix<f64, 2, 2>);
    type Output = ();
    type TimeTerms = ();
    fn time_terms(&self, _t: f64) {}
    fn rate(&self, t: f64, s: &Self::State) -> Result<Rate<Self::State, ()>, EvalError> {
        let (x, z) = s;
        let terms = self.plant.terms(x);
        let u = (self.feedback)(x);
        let z_dot = self.eso.derivative(t, x, &terms, z, &u)?;
        Ok(Rate {
            derivative: (terms.field(&u, &self.d), z_dot),
            output: (),
        })
    }
}

fn run<Q: MultiInputPlant<f64, 4, 2, 2>>(
    r: &Run<Q>,
    x0: Vector4<f64>,
    h: f64,
    steps: usize,
) -> Vec<(Vector4<f64>, SMatrix<f64, 2, 2>)> {
    let mut s = (x0, r.eso.initial_state(&x0, &Vector2::zeros()));
    let mut out = vec![s];
    for n in 0..steps {
        s = Rk4.step(r, n as f64 * h, &s, h).unwrap().0;
        out.push(s);
    }
    out
}

#[test]
fn each_channel_has_the_scalar_esos_error_for_a_constant_g2() {
    // e₁ = v − z₁, e₂ = B (d − z₂): per channel ė = [[−2ω, 1], [−ω², 0]] e,
    // e(t) = e^{−ωt} [[1 − ωt, t], [−ω² t, 1 + ωt]] e(0).
    let b = Matrix2::new(1.0, 0.5, 0.2, 1.0);
    let omega = Vector2::new(3.0, 5.0);
    let r = Run {
        plant: Carts(b),
        eso: ChannelEso::new(omega).unwrap(),
        d: Vector2::new(0.5, -0.3),
        feedback: |x| Vector2::new(-x[0] - x[2], -2.0 * x[1] - x[3]),
    };
    let x0 = Vector4::new(0.3, -0.2, 0.1, 0.4);
    let (h, steps) = (1e-3, 3000);
    let states = run(&r, x0, h, steps);
    // At t = 0: e₁ = 0 (z₁ = v), e₂ = B d.
    let e2_0 = b * r.d;
    let mut worst = 0.0f64;
    for (n, (x, z)) in states.iter().enumerate() {
        let t = n as f64 * h;
        let e1 = Vector2::new(x[2] - z[(0, 0)], x[3] - z[(1, 0)]);
        let e2 = b * (r.d - z.column(1));
        for j in 0..2 {
            let w = omega[j];
            let k = (-w * t).exp();
            let expected = (k * t * e2_0[j], k * (1.0 + w * t) * e2_0[j]);
            worst = worst.max((e1[j] - expected.0).abs()).max((e2[j] - expected.1).abs());
        }
    }
    // RK4's global error of a linear system, O((ω h)⁴) ≈ 6e-10 relative at
    // ω = 5, h = 1 ms, times |e₂(0)| ≈ 0.5: 1e-8 leaves room.
    assert!(worst < 1e-8, "{worst:e}");
    println!("worst deviation from the closed form: {worst:.3e}");
}

#[test]
fn the_estimate_converges_on_the_two_link_arm_under_a_constant_torque() {
    // Computed torque u = C q̇ + g + H (−4 q − 4 q̇) brings the arm from
    // q = (0.8, −0.6) to rest near q = 0 (the disturbance moves the rest
    // point): G2_v = H⁻¹(q) changes along the way.
    let arm = TwoLinkArm::<f64>::slotine_li();
    let r = Run {
        plant: arm,
        eso: ChannelEso::new(Vector2::new(20.0, 20.0)).unwrap(),
        d: Vector2::new(0.5, -0.3),
        feedback: |x| {
            let arm = TwoLinkArm::<f64>::slotine_li();
            let h = arm.inertia_matrix(x[1]);
            arm.bias_torques(x) + h * Vector2::new(-4.0 * x[0] - 4.0 * x[2], -4.0 * x[1] - 4.0 * x[3])
        },
    };
    let states = run(&r, Vector4::new(0.8, -0.6, 0.0, 0.0), 1e-3, 5000);
    let d_tilde = |k: usize| (r.d - states[k].1.column(1)).norm();
    let (start, at_1s, end) = (d_tilde(0), d_tilde(1000), d_tilde(5000));
    // With a constant G2_v, e^{−ω t}(1 + ω t) at ω = 20 is 4e-8 after 1 s
    // and 1e-41 after 5 s; the coupling Ġ2_v G2_v⁻¹ e₂ of a moving arm
    // (|q̇| ≤ 1 rad/s here) slows it, and the bounds below allow the rate
    // to halve (e^{−10}(1 + 10) = 5e-4 after 1 s, e^{−50} after 5 s) and
    // then leave the RK4 and rounding floor.
    assert!(at_1s < 5e-4 * start, "{start:e} -> {at_1s:e}");
    assert!(end < 1e-9, "{end:e}");
    println!("|d~|: {start:.3e} at 0 s, {at_1s:.3e} at 1 s, {end:.3e} at 5 s");
}

#[test]
fn bad_gains_and_a_singular_channel_are_named() {
    assert_eq!(
        ChannelEso::new(Vector2::new(1.0, 0.0)).unwrap_err().name,
        "bandwidth[1]"
    );
    let e = ChannelEso::with_gains(Vector2::new(2.0, 2.0), Vector2::new(-1.0, 1.0)).unwrap_err();
    assert_eq!((e.name.as_str(), e.value), ("beta2[0]", -1.0));
    let eso = ChannelEso::new(Vector2::new(3.0, 3.0)).unwrap();
    assert_eq!(eso.gains(), (&Vector2::new(6.0, 6.0), &Vector2::new(9.0, 9.0)));
    // B with equal rows: the two channels see one disturbance direction.
    let plant = Carts(Matrix2::new(1.0, 1.0, 1.0, 1.0));
    let x = Vector4::new(0.0, 0.0, 0.1, 0.0);
    let z = MultiInputObserver::<f64, 4, 2, 2>::initial_state(&eso, &x, &Vector2::zeros());
    let err = eso
        .derivative(0.0, &x, &plant.terms(&x), &z, &Vector2::zeros())
        .unwrap_err();
    assert!(
        matches!(&err, EvalError::Component { component, .. } if component == "channel eso"),
        "{err}"
    );
}
