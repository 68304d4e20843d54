//! Gao's discrete reaching law in the sampled-data loop: the double
//! integrator sampled at the law's period follows
//! s(k+1) = (1 − qT)s(k) − εT sign s(k) and settles on the 2-cycle
//! ±εT/(2 − qT) (method §11.7).
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;

use common::Chain;
use dobc_controllers::{GaoController, GaoReaching};
use dobc_core::nalgebra::Vector2;
use dobc_core::{
    ClosedLoop, ConstantReference, DigitalLoop, DigitalOutput, RunSettings, SampledSettings, Truth, simulate_sampled,
};
use dobc_observers::NoObserver;
use dobc_plants::ConstantDisturbance;

/// s(k) = c e1 + e2 at every sample of a run of `law` on the double
/// integrator with d = 0, sampled at the law's period, from x(0) = `x0` to
/// `t_end` (RK4 substeps of period/10: exact for the held u, whose
/// solution is a quadratic in t).
fn s_at_samples(law: GaoReaching<f64>, x0: Vector2<f64>, t_end: f64) -> Vec<f64> {
    let truth = Truth::new(Chain, ConstantDisturbance::new(0.0).unwrap());
    let lp = ClosedLoop::new(truth, NoObserver, GaoController::new(law), ConstantReference::origin());
    let digital = DigitalLoop::new(lp);
    let period = law.period();
    let settings = SampledSettings::new(RunSettings::rk4(t_end, period / 10.0).unwrap(), period).unwrap();
    let mut s = Vec::new();
    let mut rec = |_t: f64, _state: &_, out: &DigitalOutput<f64, 2>| {
        let e = out.x_measured - out.signals.x_ref;
        s.push(law.s(e[0], e[1]));
        Ok(())
    };
    simulate_sampled(&digital, digital.initial_state(x0, 0.0), &settings, &mut rec).unwrap();
    s
}

#[test]
fn the_sampled_double_integrator_follows_the_reaching_law_and_settles_on_its_band() {
    let (c, q, eps, period) = (2.0, 10.0, 1.0, 0.01);
    let law = GaoReaching::new(c, q, eps, period).unwrap();
    let band = law.band();
    for x0 in [
        Vector2::new(1.0, 0.0),
        Vector2::new(-0.5, 2.0),
        Vector2::new(0.02, -0.03),
    ] {
        let s = s_at_samples(law, x0, 4.0);
        // The recursion holds at every sample: RK4 integrates the held
        // quadratic exactly, rounding only (|s| ≤ 2.1, 1e-12 absolute).
        for w in s.windows(2) {
            let next = (1.0 - q * period) * w[0] - eps * period * w[0].signum();
            assert!((w[1] - next).abs() < 1e-12, "{x0:?}: s {} → {}, law {next}", w[0], w[1]);
        }
        // Once |s| ≤ εT it stays there (the first crossing of s = 0).
        let inside = s
            .iter()
            .position(|v| v.abs() <= eps * period)
            .expect("never reached the band");
        assert!(s[inside..].iter().all(|v| v.abs() <= eps * period * (1.0 + 1e-12)));
        // The 2-cycle: the last samples alternate at ±εT/(2 − qT). From
        // |s| ≤ εT its distance shrinks by (1 − qT)² = 0.81 each two samples:
        // after 300 samples inside, below 0.81^150 · εT ≈ 2e-16 plus rounding.
        assert!(s.len() - inside > 300, "{x0:?}: reached the band at sample {inside}");
        for w in s[s.len() - 10..].windows(2) {
            assert!(
                (w[0].abs() - band).abs() < 1e-12,
                "{x0:?}: |s| = {} vs band {band}",
                w[0].abs()
            );
            assert!(w[0] * w[1] < 0.0, "{x0:?}: no 2-cycle");
        }
        println!(
            "x0 = {x0:?}: inside εT from sample {inside}, |s| at the end {:.6e}, band {band:.6e}",
            s[s.len() - 1].abs()
        );
    }
}

#[test]
fn a_law_without_1_minus_qt_positive_is_refused_naming_q() {
    // qT = 1: s(k+1) = −εT sign s(k) regardless of s, and qT > 1 flips
    // and grows; both refused before a run.
    for q in [100.0, 250.0] {
        let err = GaoReaching::new(2.0, q, 1.0, 0.01).unwrap_err();
        assert_eq!(err.name, "q");
    }
}
