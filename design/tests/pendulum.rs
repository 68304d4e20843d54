//! The LQR baseline on the paper's pendulum (method §10.6): the exact
//! linearisation at the upright equilibrium against its closed form, and
//! the designed gain stabilising the nonlinear pendulum with V = xᵀPx
//! decreasing along the run.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_controllers::LqrController;
use dobc_core::nalgebra::{Matrix2, Vector2};
use dobc_core::{ClosedLoop, ConstantReference, LoopOutput, LoopState, RunSettings, Truth, simulate};
use dobc_design::{linearise, lqr};
use dobc_observers::NoObserver;
use dobc_plants::{InvertedPendulum, ZeroDisturbance};

#[test]
fn the_pendulum_linearisation_is_its_closed_form() {
    // At x = 0: den = l (4/3 − m/(M + m)), A = [[0, 1], [g/den, 0]],
    // b = [0, 1/((M + m) den)] (eq. 39), and 0 is an equilibrium (r = 0).
    let lin = linearise(&InvertedPendulum::<f64>::paper(), &Vector2::zeros(), 0.0).unwrap();
    let den = 0.5 * (4.0 / 3.0 - 0.1 / 1.1);
    let a = Matrix2::new(0.0, 1.0, 9.8 / den, 0.0);
    let b = Vector2::new(0.0, 1.0 / (1.1 * den));
    println!("A = {}, b = {}", lin.a, lin.b);
    // Dual numbers give the derivative to rounding: 1e-14 of entries ~16.
    assert!(
        (lin.a - a).amax() < 1e-13 && (lin.b - b).amax() < 1e-15,
        "{} {}",
        lin.a,
        lin.b
    );
    assert_eq!(lin.residual, Vector2::zeros());
    // Away from 0 the residual is the drift: f2(0.1, 0) ≠ 0.
    let off = linearise(&InvertedPendulum::<f64>::paper(), &Vector2::new(0.1, 0.0), 0.0).unwrap();
    assert!(off.residual[1] > 0.0 && off.residual[0] == 0.0);
}

#[test]
fn the_designed_gain_stabilises_the_nonlinear_pendulum() {
    let plant = InvertedPendulum::<f64>::paper();
    let lin = linearise(&plant, &Vector2::zeros(), 0.0).unwrap();
    let design = lqr(&lin.a, &lin.b, &Matrix2::identity(), 1.0).unwrap();
    println!("K = {}, poles {:?}", design.gain, design.closed_loop);
    assert!(design.residual < 1e-10, "{}", design.residual);
    let lp = ClosedLoop::new(
        Truth::new(plant, ZeroDisturbance),
        NoObserver,
        LqrController::new(design.gain).unwrap(),
        ConstantReference::origin(),
    );
    let p = design.riccati;
    let mut v = Vec::new();
    let mut rec = |_t: f64, s: &LoopState<f64, 2, (), ()>, _o: &LoopOutput<f64, 2>| {
        v.push((s.x.transpose() * p * s.x)[(0, 0)]);
        Ok(())
    };
    let x0 = Vector2::new(0.1, 0.0);
    simulate(
        &lp,
        lp.initial_state(x0, 0.0),
        &RunSettings::rk4(10.0, 1e-3).unwrap(),
        &mut rec,
    )
    .unwrap();
    // V̇ = −xᵀ(Q + KᵀRK)x + O(|x|³) < 0 near 0: V falls at every step (to
    // rounding) and ends below 1e-12 of its start (the slowest pole's
    // e^{2 Re λ t} at t = 10 s is far smaller).
    assert!(v.windows(2).all(|w| w[1] <= w[0] * (1.0 + 1e-12)), "V rose");
    let (first, last) = (v[0], *v.last().unwrap());
    println!("V(0) = {first:e}, V(10) = {last:e}");
    assert!(last < 1e-12 * first, "{last} vs {first}");
}
