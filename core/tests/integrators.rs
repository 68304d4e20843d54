//! Integrator accuracy on ODEs with known solutions.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::nalgebra::{Vector1, Vector2};
use dobc_core::{Dop853, DormandPrince45, EvalError, Integrator, Rate, RunSettings, System, simulate};

/// ẏ = y cos t, y(0) = 1, solution y = exp(sin t).
struct ExpSin;

impl System<f64> for ExpSin {
    type State = Vector1<f64>;
    type Output = ();
    type TimeTerms = ();
    fn time_terms(&self, _t: f64) {}
    fn rate(&self, t: f64, y: &Vector1<f64>) -> Result<Rate<Vector1<f64>, ()>, EvalError> {
        Ok(Rate {
            derivative: y * t.cos(),
            output: (),
        })
    }
}

/// Harmonic oscillator ÿ = −ω² y, solution cos(ωt), −ω sin(ωt).
struct Oscillator {
    omega: f64,
}

impl System<f64> for Oscillator {
    type State = Vector2<f64>;
    type Output = ();
    type TimeTerms = ();
    fn time_terms(&self, _t: f64) {}
    fn rate(&self, _t: f64, y: &Vector2<f64>) -> Result<Rate<Vector2<f64>, ()>, EvalError> {
        Ok(Rate {
            derivative: Vector2::new(y[1], -self.omega * self.omega * y[0]),
            output: (),
        })
    }
}

fn rk4_error(h: f64) -> f64 {
    let settings = RunSettings::rk4(2.0, h).unwrap();
    let end = simulate(&ExpSin, Vector1::new(1.0), &settings, &mut dobc_core::Discard).unwrap();
    (end.state[0] - 2.0f64.sin().exp()).abs()
}

#[test]
fn rk4_is_fourth_order() {
    let errors: Vec<f64> = [0.1, 0.05, 0.025, 0.0125].iter().map(|&h| rk4_error(h)).collect();
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!(
            (14.0..18.5).contains(&ratio),
            "error ratio {ratio} when h halves (errors {errors:?})"
        );
    }
}

#[test]
fn rk4_lands_on_t_end_with_a_short_last_step() {
    let settings = RunSettings::rk4(1.05, 0.1).unwrap();
    let mut times = Vec::new();
    let end = simulate(
        &ExpSin,
        Vector1::new(1.0),
        &settings,
        &mut |t: f64, _: &Vector1<f64>, _: &()| {
            times.push(t);
            Ok(())
        },
    )
    .unwrap();
    assert_eq!(end.steps, 11);
    assert_eq!(*times.last().unwrap(), 1.05);
    assert_eq!(times.len(), 12);
    assert!((end.state[0] - 1.05f64.sin().exp()).abs() < 1e-6);
}

fn dp45_error(tol: f64) -> (f64, usize) {
    let dp = DormandPrince45::new(tol, tol, 1e-3, 1e-12, 1.0).unwrap();
    let settings = RunSettings {
        t0: 0.0,
        t_end: 10.0,
        integrator: Integrator::DormandPrince45(dp),
        record_every: 1,
    };
    let sys = Oscillator { omega: 2.0 };
    let end = simulate(&sys, Vector2::new(1.0, 0.0), &settings, &mut dobc_core::Discard).unwrap();
    let exact = Vector2::new((20.0f64).cos(), -2.0 * (20.0f64).sin());
    ((end.state - exact).amax(), end.steps)
}

#[test]
fn dormand_prince_meets_its_tolerance() {
    // Local error per step is held below tol; over ~ten oscillation periods the
    // global error stays within a small multiple of the tolerance.
    for tol in [1e-6, 1e-8, 1e-10] {
        let (err, steps) = dp45_error(tol);
        assert!(err < 20.0 * tol, "tol {tol}: global error {err:e} after {steps} steps");
    }
    // And tightening the tolerance 100x must buy accuracy.
    let (coarse, n_coarse) = dp45_error(1e-6);
    let (fine, n_fine) = dp45_error(1e-8);
    assert!(fine < coarse / 20.0, "{coarse:e} -> {fine:e}");
    assert!(n_fine > n_coarse);
}

/// DOP853 with its step pinned to `h` (h_min = h_initial = h_max and a
/// tolerance no step can miss): the fixed-step 8th-order method.
fn dop853_fixed_error(h: f64) -> f64 {
    let dp = Dop853::new(1e6, 1e6, h, h, h).unwrap();
    let settings = RunSettings {
        t0: 0.0,
        t_end: 8.0,
        integrator: Integrator::Dop853(dp),
        record_every: 1,
    };
    let sys = Oscillator { omega: 2.0 };
    let end = simulate(&sys, Vector2::new(1.0, 0.0), &settings, &mut dobc_core::Discard).unwrap();
    let exact = Vector2::new((16.0f64).cos(), -2.0 * (16.0f64).sin());
    (end.state - exact).amax()
}

#[test]
fn dop853_is_eighth_order() {
    // Halving h divides the global error by 2^8 = 256 (up to higher-order
    // terms): the tableau is right to every digit that matters.
    let errors: Vec<f64> = [0.4, 0.2, 0.1].iter().map(|&h| dop853_fixed_error(h)).collect();
    eprintln!("DOP853 fixed-step errors {errors:?}");
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!(
            (200.0..320.0).contains(&ratio),
            "error ratio {ratio} when h halves (errors {errors:?})"
        );
    }
}

fn dop853_error(tol: f64) -> (f64, usize, usize) {
    let dp = Dop853::new(tol, tol, 1e-3, 1e-12, 1.0).unwrap();
    let settings = RunSettings {
        t0: 0.0,
        t_end: 10.0,
        integrator: Integrator::Dop853(dp),
        record_every: 1,
    };
    let sys = Oscillator { omega: 2.0 };
    let end = simulate(&sys, Vector2::new(1.0, 0.0), &settings, &mut dobc_core::Discard).unwrap();
    let exact = Vector2::new((20.0f64).cos(), -2.0 * (20.0f64).sin());
    ((end.state - exact).amax(), end.steps, end.evaluations)
}

#[test]
fn dop853_meets_its_tolerance_with_fewer_evaluations_than_dp45() {
    for tol in [1e-6, 1e-9, 1e-12] {
        let (err, steps, evals) = dop853_error(tol);
        assert!(err < 20.0 * tol, "tol {tol}: global error {err:e} after {steps} steps");
        // Twelve evaluations per accepted step, eleven per rejected one,
        // one for the first stage and one for the last row.
        assert!(
            evals >= 12 * steps + 2 && evals <= 12 * steps + 2 + 11 * steps,
            "{evals} for {steps}"
        );
    }
    let dp = DormandPrince45::new(1e-10, 1e-10, 1e-3, 1e-12, 1.0).unwrap();
    let settings = RunSettings {
        t0: 0.0,
        t_end: 10.0,
        integrator: Integrator::DormandPrince45(dp),
        record_every: 1,
    };
    let dp45 = simulate(
        &Oscillator { omega: 2.0 },
        Vector2::new(1.0, 0.0),
        &settings,
        &mut dobc_core::Discard,
    )
    .unwrap();
    let (_, _, dop853_evals) = dop853_error(1e-10);
    assert!(
        dop853_evals * 2 < dp45.evaluations,
        "DOP853 {dop853_evals} evaluations vs DP45 {}",
        dp45.evaluations
    );
}

#[test]
fn dormand_prince_rejects_bad_settings() {
    let e = DormandPrince45::new(0.0, 1e-6, 1e-3, 1e-9, 1.0).unwrap_err();
    assert_eq!(e.name, "atol");
    let e = DormandPrince45::new(1e-6, 1e-6, 1e-3, 1e-2, 1.0).unwrap_err();
    assert_eq!(e.name, "h_min");
}

#[test]
fn bad_run_settings_are_rejected() {
    assert_eq!(RunSettings::rk4(1.0, 0.0).unwrap_err().name, "dt");
    assert_eq!(RunSettings::rk4(-1.0, 0.1).unwrap_err().name, "t_end");
    assert_eq!(RunSettings::rk4(1.0, 2.0).unwrap_err().name, "dt");
}

#[test]
fn record_every_keeps_the_last_row() {
    let mut settings = RunSettings::rk4(1.0, 0.1).unwrap();
    settings.record_every = 3;
    let mut times = Vec::new();
    simulate(
        &ExpSin,
        Vector1::new(1.0),
        &settings,
        &mut |t: f64, _: &Vector1<f64>, _: &()| {
            times.push(t);
            Ok(())
        },
    )
    .unwrap();
    // steps 0, 3, 6, 9 and the final t = 1.0
    let expected = [0.0, 0.30000000000000004, 0.6000000000000001, 0.9, 1.0];
    assert_eq!(times.len(), expected.len(), "{times:?}");
    for (a, b) in times.iter().zip(expected) {
        assert!((a - b).abs() < 1e-15);
    }
}

/// ẏ = y cos t with the signal 2y, failing at the stage times in `fails`.
struct FailingExpSin {
    fails: (f64, f64),
}

impl System<f64> for FailingExpSin {
    type State = Vector1<f64>;
    type Output = f64;
    type TimeTerms = ();
    fn time_terms(&self, _t: f64) {}
    fn rate(&self, t: f64, y: &Vector1<f64>) -> Result<Rate<Vector1<f64>, f64>, EvalError> {
        if t > self.fails.0 && t < self.fails.1 {
            return Err(EvalError::component("test", "refuses this time", t, y));
        }
        Ok(Rate {
            derivative: y * t.cos(),
            output: 2.0 * y[0],
        })
    }
}

/// The rows (t, y, signal) of a run over [0, 1] with h = 0.1, and its end.
fn rows_of(system: &FailingExpSin, every: usize) -> (Vec<(f64, f64, f64)>, bool) {
    let mut settings = RunSettings::rk4(1.0, 0.1).unwrap();
    settings.record_every = every;
    let mut rows = Vec::new();
    let end = simulate(
        system,
        Vector1::new(1.0),
        &settings,
        &mut |t: f64, y: &Vector1<f64>, s: &f64| {
            rows.push((t, y[0], *s));
            Ok(())
        },
    );
    (rows, end.is_ok())
}

#[test]
fn a_failed_run_ends_its_record_at_the_last_evaluated_step_whatever_the_interval() {
    let full = rows_of(&FailingExpSin { fails: (2.0, 3.0) }, 1).0;
    // Step 7's first stage (t = 0.7) fails, and step 6's second stage
    // (t = 0.65): either way the last evaluated step is step 6 (t = 0.6).
    for fails in [(0.69, 0.71), (0.64, 0.66)] {
        let system = FailingExpSin { fails };
        let (rows, ok) = rows_of(&system, 4);
        assert!(!ok, "{fails:?} should fail");
        // Steps 0 and 4 are due; step 6 is not, and is written at the end
        // with the signals it had (evaluated again from its state).
        let times: Vec<f64> = rows.iter().map(|r| r.0).collect();
        assert_eq!(times.len(), 3, "{fails:?}: {times:?}");
        assert_eq!(rows[2], full[6], "{fails:?}");
        assert_eq!(rows[..2], [full[0], full[4]], "{fails:?}");
        // When the failing step's row was due itself, nothing is repeated.
        let (rows, _) = rows_of(&system, 2);
        assert_eq!(rows, [full[0], full[2], full[4], full[6]], "{fails:?}");
    }
}
