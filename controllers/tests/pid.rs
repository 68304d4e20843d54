//! The PID baseline (method §10.7): the closed form of PI control of
//! ẋ = u + d, the back-calculation integrator's closed form under
//! saturation against the unbounded windup without it, and the errors.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;

use common::{Chain, at, run};
use dobc_controllers::{AntiWindup, PidController};
use dobc_core::nalgebra::{Vector1, Vector2};
use dobc_core::{
    ClosedLoop, CompanionTerms, ConstantReference, Controller, EvalError, ReferencePoint, ToScalar, Truth,
};
use dobc_observers::NoObserver;
use dobc_plants::ConstantDisturbance;

#[test]
fn pi_on_a_first_order_plant_meets_the_critically_damped_closed_form() {
    // ẋ = u + d, d = 0.4, x_d = 0.5: with w = I + d, (e, w)' = [[−Kp, 1],
    // [−Ki, 0]](e, w), a double pole at −ω for Kp = 2ω, Ki = ω².
    let omega: f64 = 2.0;
    let d = 0.4;
    let pid = PidController::new(2.0 * omega, omega * omega, 0.0).unwrap();
    let lp = ClosedLoop::new(
        Truth::new(Chain, ConstantDisturbance::new(d).unwrap()),
        NoObserver,
        pid,
        ConstantReference::new(Vector1::new(0.5)).unwrap(),
    );
    let rows = run(&lp, Vector1::new(0.0), 10.0, 1e-3);
    let e0 = -0.5;
    let de0 = -2.0 * omega * e0 + d; // ė(0) = −Kp e0 + I(0) + d, I(0) = 0
    let c = de0 + omega * e0;
    let e = |t: f64| (e0 + c * t) * (-omega * t).exp();
    let de = |t: f64| (c - omega * (e0 + c * t)) * (-omega * t).exp();
    let (mut worst_e, mut worst_i) = (0.0_f64, 0.0_f64);
    for r in &rows {
        worst_e = worst_e.max((r.e[0] - e(r.t)).abs());
        // I = w − d = ė + Kp e − d.
        let i = de(r.t) + 2.0 * omega * e(r.t) - d;
        worst_i = worst_i.max((r.controller[0] - i).abs());
    }
    println!("max |e - closed form| = {worst_e:e}, max |I - closed form| = {worst_i:e}");
    // RK4's global error, O(h⁴) times the solution's fifth derivatives
    // (ω⁵ = 32 times its size): ~3e-11 at h = 1e-3; 1e-9 leaves a factor 30.
    assert!(worst_e < 1e-9 && worst_i < 1e-9, "{worst_e} {worst_i}");
    // The integral term ends at −d: no steady error against a constant d.
    assert!((rows.last().unwrap().controller[0] + d).abs() < 1e-6);
}

/// I(t) of the controller alone at a fixed (x, x_d), advanced by
/// `sampled_update` (one RK4 step of the held ODE per period).
fn integrator_under_saturation(pid: &PidController<f64>, steps: usize, period: f64) -> Vec<f64> {
    let x = Vector1::new(0.0);
    let reference = ReferencePoint {
        state: Vector1::new(1.0),
        rate: Vector1::zeros(),
    };
    at(x, reference, CompanionTerms::new(x, 0.0, 1.0, 1.0), |input| {
        let mut state = Controller::<f64, 1>::initial_state(pid, 0.0, &x, &reference);
        let mut out = vec![state[0]];
        for _ in 0..steps {
            let action = pid.control(input, &state).unwrap();
            assert_eq!(action.u, 1.0, "saturated throughout");
            state = pid.sampled_update(input, &state, &action.state_rate, period).unwrap();
            out.push(state[0]);
        }
        out
    })
}

#[test]
fn back_calculation_bounds_the_integrator_under_saturation() {
    // ε = 1, Kp = 2, Ki = 1, u_max = 1, T_t = 0.5: v = 2 + I > 1 throughout,
    // İ = Ki ε + (u_max − Kp ε − I)/T_t, so I(t) = I∞ (1 − e^{−t/T_t}) with
    // I∞ = u_max + (Ki T_t − Kp) ε = −0.5 (method §10.7).
    let (kp, ki, u_max, tt) = (2.0, 1.0, 1.0, 0.5);
    let pid = PidController::new(kp, ki, 0.0)
        .unwrap()
        .with_limit(u_max, AntiWindup::BackCalculation { tracking_time: tt })
        .unwrap();
    let period = 1e-3;
    let i = integrator_under_saturation(&pid, 10_000, period);
    let i_inf = u_max + (ki * tt - kp);
    let worst = i
        .iter()
        .enumerate()
        .map(|(k, v)| (v - i_inf * (1.0 - (-(k as f64) * period / tt).exp())).abs())
        .fold(0.0, f64::max);
    println!(
        "back-calculation: I(10) = {}, max |I - closed form| = {worst:e}",
        i.last().unwrap()
    );
    // RK4 on a linear ODE: local error (h/T_t)⁵/120 of I's size per step,
    // 2.7e-16 at h/T_t = 2e-3; 1e-12 over 10 000 steps with rounding.
    assert!(worst < 1e-12, "{worst}");
    assert!(i.iter().all(|v| v.abs() <= i_inf.abs() + 1e-12));
    // Without anti-windup the same saturation integrates ε for ever:
    // I(t) = Ki ε t, 10 after 10 s (RK4 is exact on a constant rate).
    let windup = PidController::new(kp, ki, 0.0)
        .unwrap()
        .with_limit(u_max, AntiWindup::None)
        .unwrap();
    let w = integrator_under_saturation(&windup, 10_000, period);
    assert!((w.last().unwrap() - 10.0).abs() < 1e-9, "{}", w.last().unwrap());
}

#[test]
fn bad_parameters_and_a_missing_derivative_are_named() {
    assert_eq!(PidController::new(-1.0, 0.0, 0.0).unwrap_err().name, "kp");
    assert_eq!(PidController::new(1.0, f64::NAN, 0.0).unwrap_err().name, "ki");
    assert_eq!(PidController::new(1.0, 0.0, -0.1).unwrap_err().name, "kd");
    let pid = PidController::<f64>::new(1.0, 1.0, 0.5).unwrap();
    assert_eq!(pid.with_limit(0.0, AntiWindup::None).unwrap_err().name, "u_max");
    let bad = AntiWindup::BackCalculation { tracking_time: 0.0 };
    assert_eq!(pid.with_limit(1.0, bad).unwrap_err().name, "tracking_time");
    // N = 1 has no x2 for the derivative term.
    let one = ReferencePoint {
        state: Vector1::new(1.0),
        rate: Vector1::zeros(),
    };
    let x = Vector1::new(0.0);
    let err = at(x, one, CompanionTerms::new(x, 0.0, 1.0, 1.0), |input| {
        pid.control(input, &Vector1::zeros()).unwrap_err()
    });
    assert!(
        matches!(&err, EvalError::Component { component, .. } if component == "pid"),
        "{err}"
    );
    // With N = 2 the derivative term is Kd (ẋ_d1 − x2).
    let x2 = Vector2::new(0.0, 0.3);
    let two = ReferencePoint {
        state: Vector2::new(1.0, 0.0),
        rate: Vector2::new(0.1, 0.0),
    };
    let u = at(x2, two, CompanionTerms::new(x2, 0.0, 1.0, 1.0), |input| {
        pid.control(input, &Vector1::new(0.2)).unwrap().u
    });
    assert!((u - (1.0 + 0.2 + 0.5 * (0.1 - 0.3))).abs() < 1e-15, "{u}");
    let pid32 = pid
        .with_limit(2.0, AntiWindup::BackCalculation { tracking_time: 0.1 })
        .unwrap()
        .to_scalar::<f32>()
        .unwrap();
    assert_eq!(pid32.limit(), Some(2.0_f32));
}
