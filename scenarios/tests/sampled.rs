//! The sampled-data loop (method §11) as the scenario runner builds it.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;
use common::Rows;

use dobc_scenarios::{SamplingSpec, ScenarioError, ScenarioSpec, canonical, from_toml, run, to_toml};

fn sampled(name: &str, sampling: SamplingSpec, t_end: f64) -> ScenarioSpec {
    ScenarioSpec {
        t_end,
        sampling: Some(sampling),
        ..canonical(name).unwrap()
    }
}

fn rows(spec: &ScenarioSpec) -> Rows {
    let mut rows = Rows::default();
    run(spec, 1, &mut rows).unwrap();
    rows
}

/// max |σ| over the rows with t ≥ t_from.
fn band(rows: &Rows, t_from: f64) -> f64 {
    let t = rows.column("t");
    let sigma = rows.column("sigma");
    t.iter()
        .zip(&sigma)
        .filter(|(t, _)| **t >= t_from)
        .map(|(_, s)| s.abs())
        .fold(0.0, f64::max)
}

#[test]
fn sign_law_at_1_khz_chatters_in_the_record_and_stays_near_zero() {
    let r = rows(&canonical("pendulum-sign-sampled").unwrap());
    assert_eq!(r.rows.len(), 30001, "one row per sample, and t_end");
    let (t, u, x1) = (r.column("t"), r.column("u"), r.column("x1"));
    assert_eq!(t[1], 1e-3);
    let late: Vec<usize> = (0..t.len()).filter(|&i| t[i] >= 10.0).collect();
    let changes = late.windows(2).filter(|w| u[w[0]] * u[w[1]] < 0.0).count();
    // After the transient u switches sign at (almost) every sample.
    assert!(
        changes as f64 > 0.9 * late.len() as f64,
        "{changes} sign changes in {} samples",
        late.len()
    );
    let max_x1 = late.iter().map(|&i| x1[i].abs()).fold(0.0, f64::max);
    // docs/sampled-data.md states |x1| ≤ 9.9e-5 rad (measured 9.933e-5): the band is
    // fixed by the sample period (Ts = 10⁻³), not by integration error (RK4
    // with one substep a sample, error O(Ts⁴) ≈ 10⁻¹² per unit time), so the
    // bound is the stated figure rounded up in its last digit: 1.0e-4.
    assert!(max_x1 <= 1.0e-4, "max |x1| = {max_x1:e}");
    // The columns the sampled record adds, and x_meas = x without noise.
    assert!(r.names.ends_with(&["u_cmd".into(), "x1_meas".into(), "x2_meas".into()]));
    assert_eq!(r.column("x1_meas"), x1);
    assert_eq!(r.column("u_cmd"), u);
}

#[test]
fn the_quasi_sliding_band_scales_with_the_sample_period() {
    // Theory (method §11): once σ has crossed zero, σ moves by Ts σ̇ a
    // sample with σ̇ ≈ −η sign σ (+ small terms), so it chatters with steps
    // |Δσ| ≈ Ts η and stays within |σ| ≤ Ts max|σ̇|: first order in Ts.
    let measure = |ts: f64| {
        let r = rows(&sampled("pendulum-sign", SamplingSpec::with_period(ts), 12.0));
        let (t, sigma) = (r.column("t"), r.column("sigma"));
        let late: Vec<f64> = t
            .iter()
            .zip(&sigma)
            .filter(|(t, _)| **t >= 10.0)
            .map(|(_, s)| *s)
            .collect();
        let mut steps: Vec<f64> = late.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
        steps.sort_by(f64::total_cmp);
        (band(&r, 10.0), steps[steps.len() / 2])
    };
    let (band_coarse, step_coarse) = measure(1e-3);
    let (band_fine, step_fine) = measure(1e-4);
    // The band shrinks in proportion to Ts (a ratio near 10 — not 1 or 100);
    // where the chattering pattern slips the band is between 0.5 and 1 Ts η.
    let ratio = band_coarse / band_fine;
    assert!(
        (5.0..20.0).contains(&ratio),
        "band {band_coarse:e} at 1e-3, {band_fine:e} at 1e-4: ratio {ratio}"
    );
    // docs/sampled-data.md states |σ| ≤ 6.1e-4 at Ts = 10⁻³ and 8.4e-5 at 10⁻⁴
    // (measured 6.133e-4, 8.444e-5): the bounds are those figures rounded
    // up in their last digit (the band is set by Ts, the integration error
    // is orders of magnitude smaller, see above).
    assert!(
        band_coarse <= 6.2e-4 && band_fine <= 8.5e-5,
        "{band_coarse:e}, {band_fine:e}"
    );
    // The step of σ a sample is Ts η (η = 1) to within 10 %, at both periods.
    for (step, ts) in [(step_coarse, 1e-3), (step_fine, 1e-4)] {
        assert!(
            (step / ts - 1.0).abs() < 0.1,
            "median |dsigma| = {step:e} at Ts = {ts:e}"
        );
    }
}

#[test]
fn the_sampled_loop_converges_to_the_continuous_one_as_ts_shrinks() {
    // sat law (smooth): x1(t = 5 s) of the sampled loop against the
    // continuous-time loop; the zero-order hold is a first-order method.
    let cont = rows(&ScenarioSpec {
        t_end: 5.0,
        ..canonical("pendulum-sat").unwrap()
    });
    let at_end = |r: &Rows| (r.last("x1"), r.last("d_hat"));
    let (x_c, d_c) = at_end(&cont);
    let err = |ts: f64| {
        let (x, d) = at_end(&rows(&sampled("pendulum-sat", SamplingSpec::with_period(ts), 5.0)));
        ((x - x_c).abs(), (d - d_c).abs())
    };
    let (e1, e2) = (err(4e-3), err(2e-3));
    let (rx, rd) = (e1.0 / e2.0, e1.1 / e2.1);
    assert!(
        (1.7..2.3).contains(&rx) && (1.7..2.3).contains(&rd),
        "{e1:?} {e2:?}: {rx} {rd}"
    );
}

#[test]
fn actuator_limits_hold_and_the_command_is_recorded() {
    let s = SamplingSpec {
        u_max: Some(1.2),
        u_rate_max: Some(100.0),
        ..SamplingSpec::with_period(1e-3)
    };
    // From x(0) = [0.1, 0] the law asks for 1.218 N at most (without the
    // limits): both limits bite and the pole is still held. (From the
    // canonical [0.2, 0.1] it needs 2.66 N, and about 2.7 N just to hold
    // the pole at 0.23 rad: with |u| <= 2.5 it falls, as it physically must.)
    let spec = ScenarioSpec {
        x0: vec![0.1, 0.0],
        ..sampled("pendulum-sat", s, 10.0)
    };
    let r = rows(&spec);
    let (u, u_cmd) = (r.column("u"), r.column("u_cmd"));
    assert!(u.iter().all(|u| u.abs() <= 1.2));
    assert!(u_cmd.iter().any(|u| u.abs() > 1.2), "the limit never bites");
    // Rate: |Δu| ≤ 100 · 1e-3 a sample (rounding aside), and from rest at t = 0.
    assert!(u[0].abs() <= 0.1 + 1e-12, "{}", u[0]);
    let worst = u.windows(2).map(|w| (w[1] - w[0]).abs()).fold(0.0, f64::max);
    assert!(worst <= 0.1 + 1e-12, "{worst}");
    assert!(r.last("x1").abs() < 1e-4, "still regulated: {}", r.last("x1"));
}

#[test]
fn one_sample_of_delay_applies_the_previous_command() {
    let s = SamplingSpec {
        delay_samples: 1,
        ..SamplingSpec::with_period(1e-3)
    };
    let r = rows(&sampled("pendulum-sat", s, 2.0));
    let (u, u_cmd) = (r.column("u"), r.column("u_cmd"));
    assert_eq!(u[0], 0.0, "the actuator starts at rest");
    assert!((1..u.len()).all(|k| u[k] == u_cmd[k - 1]));
}

#[test]
fn noise_is_seeded_portable_and_of_its_size() {
    let noisy = |seed: u64| {
        rows(&sampled(
            "pendulum-sat",
            SamplingSpec {
                noise_std: 1e-3,
                quantum: None,
                seed,
                ..SamplingSpec::with_period(1e-3)
            },
            3.0,
        ))
    };
    let (a, b, c) = (noisy(5), noisy(5), noisy(6));
    assert_eq!(a.rows, b.rows, "the same seed gives the same run");
    assert_ne!(a.rows, c.rows);
    let (x2, m2) = (a.column("x2"), a.column("x2_meas"));
    let n = x2.len() as f64;
    let std = (x2.iter().zip(&m2).map(|(x, m)| (m - x).powi(2)).sum::<f64>() / n).sqrt();
    assert!((std / 1e-3 - 1.0).abs() < 0.05, "{std:e}");
    // The first noisy measurement is pinned: a change of generator changes
    // every noisy record and must be deliberate.
    assert_eq!(m2[0].to_bits(), (0.1f64 + 1e-3 * first_normal_after_one(5)).to_bits());
}

/// The second N(0, 1) sample of seed `seed` (x1's noise comes first).
fn first_normal_after_one(seed: u64) -> f64 {
    let mut g = dobc_core::GaussianNoise::new(seed);
    g.next_standard_normal();
    g.next_standard_normal()
}

#[test]
fn quantisation_rounds_the_measurement() {
    let s = SamplingSpec {
        quantum: Some(1e-3),
        ..SamplingSpec::with_period(1e-3)
    };
    let r = rows(&sampled("pendulum-sat", s, 10.0));
    for m in r.column("x1_meas").iter().chain(&r.column("x2_meas")) {
        let k = m / 1e-3;
        assert!((k - k.round()).abs() < 1e-9, "{m}");
    }
    // Still regulated, to within the quantum.
    assert!(r.last("x1").abs() < 2e-3, "{}", r.last("x1"));
}

#[test]
fn the_adaptive_loop_runs_sampled() {
    let r = rows(&sampled("pendulum-adaptive", SamplingSpec::with_period(1e-3), 10.0));
    assert!(r.last("x1").abs() < 1e-3, "{}", r.last("x1"));
    assert!(r.names.contains(&"W_hat_norm".to_string()));
}

#[test]
fn bad_values_name_the_key_and_the_bound() {
    let check = |s: SamplingSpec, key: &str, bound: &str| {
        let spec = sampled("pendulum-sat", s, 1.0);
        match run(&spec, 1, &mut ()) {
            Err(ScenarioError::Invalid { key: k, message }) => {
                assert_eq!(k, key, "{message}");
                assert!(message.contains(bound), "{message}");
            }
            other => panic!("{other:?}"),
        }
        assert!(dobc_scenarios::validate(&spec).is_err());
    };
    let p = SamplingSpec::with_period;
    check(p(-1e-3), "sampling.period", "finite and > 0");
    check(p(2.0), "sampling.period", "<= t_end = 1");
    check(
        SamplingSpec {
            u_max: Some(0.0),
            ..p(1e-3)
        },
        "sampling.u_max",
        "finite and > 0",
    );
    check(
        SamplingSpec {
            u_rate_max: Some(f64::INFINITY),
            ..p(1e-3)
        },
        "sampling.u_rate_max",
        "finite and > 0",
    );
    check(
        SamplingSpec {
            noise_std: -1.0,
            ..p(1e-3)
        },
        "sampling.noise_std",
        ">= 0",
    );
    check(
        SamplingSpec {
            quantum: Some(0.0),
            ..p(1e-3)
        },
        "sampling.quantum",
        "> 0",
    );
    check(
        SamplingSpec {
            delay_samples: 2,
            ..p(1e-3)
        },
        "sampling.delay_samples",
        "0 or 1",
    );
    check(
        SamplingSpec {
            seed: u64::MAX,
            ..p(1e-3)
        },
        "sampling.seed",
        "2^63 - 1",
    );
}

#[test]
fn sampling_round_trips_through_toml() {
    let spec = sampled(
        "pendulum-sat",
        SamplingSpec {
            period: 2e-3,
            u_max: Some(2.5),
            u_rate_max: Some(100.0),
            noise_std: 1e-3,
            quantum: Some(1e-4),
            seed: 42,
            delay_samples: 1,
        },
        30.0,
    );
    let text = to_toml(&spec).unwrap();
    assert!(
        text.contains("[sampling]") && text.contains("u_rate_max = 100.0"),
        "{text}"
    );
    assert_eq!(from_toml(&text).unwrap(), spec);
    let bad = text.replace("u_max = 2.5", "u_max = -2.5");
    let e = from_toml(&bad).unwrap_err();
    assert_eq!(e.key.as_deref(), Some("sampling.u_max"));
    assert!(e.line.is_some());
    // Continuous-time specs dump no sampling table.
    assert!(
        !to_toml(&canonical("pendulum-sat").unwrap())
            .unwrap()
            .contains("sampling")
    );
}
