//! The twisting and quasi-continuous controllers (method §10.8) on the
//! double integrator with a bounded disturbance: inside their gain
//! conditions σ and σ̇ reach 0 in finite time and stay in the O(h²), O(h)
//! band of a discretised 2-sliding mode; outside them they do not converge.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;

use common::{Chain, Row, run};
use dobc_controllers::{QuasiContinuous, QuasiContinuousController, SecondOrderLaw, Twisting, TwistingController};
use dobc_core::nalgebra::Vector2;
use dobc_core::{ClosedLoop, ConstantReference, Controller, SinusoidalReference, ToScalar, Truth};
use dobc_observers::NoObserver;
use dobc_plants::{ConstantDisturbance, Sinusoid, Sum};

/// d = 0.3 + 0.5 sin t: |d| ≤ C = 0.8; without observer σ̈ = v + d.
const C: f64 = 0.8;

fn bounded_run<K: Controller<f64, 2, State = ()>>(controller: K, h: f64) -> Vec<Row<2, ()>> {
    let d = Sum(
        ConstantDisturbance::new(0.3).unwrap(),
        Sinusoid::new(0.5, 1.0, 0.0).unwrap(),
    );
    let lp = ClosedLoop::new(
        Truth::new(Chain, d),
        NoObserver,
        controller,
        SinusoidalReference::new(0.2, 1.0, 0.0, 0.0).unwrap(),
    );
    // σ(0) = 0.5, σ̇(0) = 0.2 − x_d2(0) = 0.
    run(&lp, Vector2::new(0.5, 0.2), 10.0, h)
}

/// max |σ|, max |σ̇| over t ≥ `from`, and the first t after which
/// |σ| ≤ `band` for good.
fn band_after(rows: &[Row<2, ()>], from: f64, band: f64) -> (f64, f64, f64) {
    let late = rows.iter().filter(|r| r.t >= from);
    let (s, ds) = late.fold((0.0_f64, 0.0_f64), |(s, ds), r| {
        (s.max(r.e[0].abs()), ds.max(r.e[1].abs()))
    });
    let last_out = rows.iter().rposition(|r| r.e[0].abs() > band).unwrap_or(0);
    (s, ds, rows[(last_out + 1).min(rows.len() - 1)].t)
}

/// Checks the band of a 2-sliding mode discretised with step h (Levant
/// 1993, 2005: |σ| = O(h²), |σ̇| = O(h)) over three step sizes, and
/// returns the time |σ| ≤ 1e-3 is reached for good at each.
fn check_band<K: Controller<f64, 2, State = ()> + Copy>(name: &str, controller: K) -> Vec<f64> {
    let hs = [2e-3, 1e-3, 5e-4];
    let mut bands = Vec::new();
    let mut reached = Vec::new();
    for h in hs {
        let (s, ds, t) = band_after(&bounded_run(controller, h), 5.0, 1e-3);
        println!(
            "{name} h = {h}: max |sigma| = {s:.3e} ({:.2} h^2), max |sigma_dot| = {ds:.3e} ({:.2} h), |sigma| <= 1e-3 from t = {t}",
            s / (h * h),
            ds / h
        );
        // The constants measured are 1.3–1.8 (σ) and 1.9–2.2 (σ̇): 4 and 5
        // leave a factor 2.2 or more.
        assert!(s <= 4.0 * h * h && ds <= 5.0 * h, "{name} h = {h}: {s} {ds}");
        bands.push((s, ds));
        reached.push(t);
    }
    // Halving h divides the band of σ by 4 and that of σ̇ by 2 (the
    // homogeneity degrees of σ and σ̇); measured 3.8–4.1 and 1.8–2.1.
    for w in bands.windows(2) {
        let (rs, rds) = (w[0].0 / w[1].0, w[0].1 / w[1].1);
        assert!(
            (3.0..5.3).contains(&rs) && (1.5..2.7).contains(&rds),
            "{name}: ratios {rs} {rds}"
        );
    }
    reached
}

#[test]
fn twisting_converges_in_finite_time_inside_its_gain_condition() {
    let gains = Twisting::new(3.0, 1.5).unwrap();
    assert!(gains.meets_condition(C, 1.0, 1.0));
    let reached = check_band("twisting", TwistingController::new(gains));
    // From σ0 = 0.5, σ̇0 = 0 the half-turn bound gives 7.59 s to reach 0;
    // the 1e-3 band is reached before it, at every h.
    let bound = gains.convergence_time_bound(C, 0.5).unwrap();
    println!("twisting: bound {bound:.3} s, reached {reached:?}");
    assert!((bound - 7.59).abs() < 0.01, "{bound}");
    assert!(reached.iter().all(|t| *t > 0.0 && *t < bound));
    // f32, every bound checked again.
    let g32 = TwistingController::new(gains).to_scalar::<f32>().unwrap();
    assert_eq!(g32.law().r1(), 3.0_f32);
}

#[test]
fn quasi_continuous_converges_in_finite_time_inside_its_gain_condition() {
    let gains = QuasiContinuous::new(10.0).unwrap();
    assert!(gains.meets_condition(C, 1.0));
    let qc = QuasiContinuousController::new(gains);
    let reached = check_band("qc", qc);
    // Finite-time: the band is reached at the same time at every h (to the
    // step), measured 1.50 s from σ0 = 0.5.
    assert!(
        reached.iter().all(|t| (t - reached[0]).abs() < 0.01 && *t < 5.0),
        "{reached:?}"
    );
    // The law at its 0/0 point and its bound |v| ≤ α.
    assert_eq!(qc.law().v(0.0, 0.0), 0.0);
    for (s, ds) in [(1e-300, 0.0), (0.0, -1e-300), (4.0, -2.0), (-1e-8, 3.0), (2.0, 1e9)] {
        assert!(qc.law().v(s, ds).abs() <= 10.0, "{s} {ds}");
    }
    // On σ̇ = −|σ|^{1/2} sign σ the numerator vanishes.
    assert_eq!(qc.law().v(4.0, -2.0), 0.0);
    let q32 = qc.to_scalar::<f32>().unwrap();
    assert_eq!(q32.law().alpha(), 10.0_f32);
}

fn constant_run<K: Controller<f64, 2, State = ()>>(controller: K, d: f64) -> Vec<Row<2, ()>> {
    let lp = ClosedLoop::new(
        Truth::new(Chain, ConstantDisturbance::new(d).unwrap()),
        NoObserver,
        controller,
        ConstantReference::origin(),
    );
    run(&lp, Vector2::new(1.0, 0.0), 10.0, 1e-3)
}

#[test]
fn twisting_outside_its_condition_stalls() {
    // d = 1.5 > r1 − r2 = 1: at σ > 0 the law cannot make σ̇ negative for
    // long (σ̈ = −r1 ± r2 + d straddles 0), so σ slides along σ̇ = 0 and
    // stays near σ0 = 1 (method §10.8).
    let gains = Twisting::new(2.0, 1.0).unwrap();
    assert!(!gains.meets_condition(1.5, 1.0, 1.0));
    assert_eq!(gains.convergence_time_bound(1.5, 1.0), None);
    let rows = constant_run(TwistingController::new(gains), 1.5);
    let min = rows.iter().map(|r| r.e[0]).fold(f64::INFINITY, f64::min);
    println!("twisting outside: min sigma = {min}");
    // Sliding on σ̇ = 0 within O(h): σ moves by O(h²) per switch.
    assert!(min > 0.99, "{min}");
}

#[test]
fn quasi_continuous_outside_its_condition_diverges() {
    // α = 1 < d = 1.5: σ̈ = v + d ≥ d − α = 0.5 everywhere, so
    // σ(t) ≥ σ0 + 0.25 t², 26 at t = 10 s.
    let gains = QuasiContinuous::new(1.0).unwrap();
    assert!(!gains.meets_condition(1.5, 1.0));
    let rows = constant_run(QuasiContinuousController::new(gains), 1.5);
    let last = rows.last().unwrap();
    println!("qc outside: sigma(10) = {}", last.e[0]);
    assert!(rows.iter().all(|r| r.e[0] >= 1.0 + 0.25 * r.t * r.t - 1e-9));
    assert!(last.e[0] >= 26.0 - 1e-9);
}

#[test]
fn bad_gains_name_their_key() {
    assert_eq!(Twisting::new(1.0, 0.0).unwrap_err().name, "r2");
    assert_eq!(Twisting::new(1.0, 1.0).unwrap_err().name, "r1");
    assert_eq!(QuasiContinuous::new(-1.0).unwrap_err().name, "alpha");
    assert_eq!(
        TwistingController::new(Twisting::new(2.0, 1.0).unwrap())
            .with_min_gain(0.0)
            .unwrap_err()
            .name,
        "min_gain"
    );
}
