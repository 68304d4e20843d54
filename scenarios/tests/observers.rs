//! The observer variants in scenario files: round trip, runs, and errors
//! that name key and line.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;
use common::Rows;

use dobc_scenarios::{ObserverSpec, STUDY_NAMES, ScenarioSpec, canonical, from_toml, run, to_toml};

fn line_containing(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

fn tracking_with(observer: ObserverSpec) -> ScenarioSpec {
    ScenarioSpec {
        observer,
        ..canonical("pendulum-tracking").unwrap()
    }
}

fn variants() -> Vec<ObserverSpec> {
    vec![
        ObserverSpec::Eso { bandwidth: 1.0 },
        ObserverSpec::Harmonic {
            constant: true,
            omegas: vec![2.0],
            poles: vec![-1.0, -2.0, -3.0],
            channel_gain: 1.0,
        },
        ObserverSpec::Harmonic {
            constant: false,
            omegas: vec![2.0, 5.0],
            poles: vec![-1.0, -2.0, -3.0, -4.0],
            channel_gain: 1.0,
        },
        ObserverSpec::HoNdo {
            poles: vec![-1.0, -2.0],
            channel_gain: 1.0,
        },
        ObserverSpec::HoNdo {
            poles: vec![-2.0, -3.0, -4.0, -5.0, -6.0],
            channel_gain: 1.0,
        },
        ObserverSpec::Sto { rate_bound: 1.2 },
    ]
}

#[test]
fn every_variant_round_trips_and_runs() {
    for observer in variants() {
        let spec = ScenarioSpec {
            t_end: 2.0,
            ..tracking_with(observer.clone())
        };
        let text = to_toml(&spec).unwrap();
        let back = from_toml(&text).unwrap_or_else(|e| panic!("{observer:?}: {e}\n{text}"));
        assert_eq!(back, spec);
        let mut rows = Rows::default();
        let summary = run(&spec, 1, &mut rows).unwrap_or_else(|e| panic!("{observer:?}: {e}"));
        assert_eq!(summary.steps, 2001);
        // Every row has an estimate, and the record's contract columns come first.
        assert_eq!(
            &rows.names[..9],
            &["t", "x1", "x2", "x1_ref", "x2_ref", "u", "d", "d_hat", "sigma"]
        );
        assert!(rows.rows.iter().all(|r| r[7].is_some_and(f64::is_finite)));
        // d_hat(0) = d_hat0.
        assert_eq!(rows.rows[0][7], Some(spec.d_hat0));
    }
}

#[test]
fn defaults_may_be_left_out() {
    let text = to_toml(&tracking_with(ObserverSpec::HoNdo {
        poles: vec![-1.0, -2.0],
        channel_gain: 1.0,
    }))
    .unwrap();
    let short: String = text
        .lines()
        .filter(|l| !l.starts_with("channel_gain = 1.0"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_ne!(short, text);
    assert!(from_toml(&short).is_ok());
}

fn harmonic_text() -> String {
    to_toml(&tracking_with(ObserverSpec::Harmonic {
        constant: true,
        omegas: vec![2.0],
        poles: vec![-1.0, -2.0, -3.0],
        channel_gain: 1.0,
    }))
    .unwrap()
}

#[test]
fn bad_observer_values_are_named_with_their_line() {
    let cases: Vec<(String, &str, &str)> = vec![
        (
            to_toml(&tracking_with(ObserverSpec::Eso { bandwidth: 1.0 }))
                .unwrap()
                .replace("bandwidth = 1.0", "bandwidth = -2.0"),
            "observer.bandwidth",
            "bandwidth = -2.0",
        ),
        (
            harmonic_text().replace("poles = [-1.0, -2.0, -3.0]", "poles = [-1.0, 2.0, -3.0]"),
            "observer.poles[1]",
            "poles = [-1.0, 2.0",
        ),
        (
            harmonic_text().replace("poles = [-1.0, -2.0, -3.0]", "poles = [-1.0, -2.0]"),
            "observer.poles",
            "poles = [-1.0, -2.0]",
        ),
        (
            harmonic_text().replace("omegas = [2.0]", "omegas = [-2.0]"),
            "observer.omegas[0]",
            "omegas = [-2.0]",
        ),
        (
            harmonic_text().replace("channel_gain = 1.0", "channel_gain = 0.0"),
            "observer.channel_gain",
            "channel_gain = 0.0",
        ),
        (
            to_toml(&tracking_with(ObserverSpec::Sto { rate_bound: 1.2 }))
                .unwrap()
                .replace("rate_bound = 1.2", "rate_bound = inf"),
            "observer.rate_bound",
            "rate_bound = inf",
        ),
        (
            harmonic_text().replace("omegas = [2.0]", "omegas = [2.0]\nomega = 3.0"),
            "observer.omega",
            "omega = 3.0",
        ),
    ];
    for (text, key, line) in cases {
        let err = from_toml(&text).unwrap_err();
        assert_eq!(err.key.as_deref(), Some(key), "{err}");
        assert_eq!(err.line, Some(line_containing(&text, line)), "{err}");
    }
    // Too many states for the compiled-in exosystems.
    let big = harmonic_text().replace("omegas = [2.0]", "omegas = [2.0, 3.0, 4.0]");
    let err = from_toml(&big).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("observer.omegas"), "{err}");
    assert!(err.message.contains("not compiled in"), "{err}");
}

#[test]
fn study_scenarios_resolve_and_run() {
    for name in STUDY_NAMES {
        let spec = canonical(name).unwrap();
        assert_eq!(spec.name, *name);
        let text = to_toml(&spec).unwrap();
        assert_eq!(from_toml(&text).unwrap(), spec);
    }
}

/// Late (t > 10 s) mean of d̃ on the ramp scenario with `observer`.
fn ramp_late_mean_d_tilde(observer: ObserverSpec) -> f64 {
    let spec = ScenarioSpec {
        observer,
        ..canonical("pendulum-ramp-disturbance").unwrap()
    };
    let mut rows = Rows::default();
    run(&spec, 1, &mut rows).unwrap();
    let late: Vec<f64> = rows
        .rows
        .iter()
        .filter(|r| r[0].unwrap() > 10.0)
        .map(|r| r[6].unwrap() - r[7].unwrap())
        .collect();
    late.iter().sum::<f64>() / late.len() as f64
}

#[test]
fn higher_order_observer_removes_the_ramp_lag() {
    // The NDO with λ = 1 lags a ramp of slope 0.1 by ḋ/λ = 0.1 (eq. 13 with
    // ḋ ≠ 0); the degree-1 exosystem observer has a double zero at s = 0.
    let ndo = ramp_late_mean_d_tilde(ObserverSpec::Ndo { l: vec![0.0, 1.0] });
    assert!((ndo - 0.1).abs() < 1e-6, "NDO lag {ndo}");
    let ho = ramp_late_mean_d_tilde(ObserverSpec::HoNdo {
        poles: vec![-1.0, -2.0],
        channel_gain: 1.0,
    });
    assert!(ho.abs() < 1e-5, "higher-order observer lag {ho}");
    // The ESO's error transfer s(s + 2ω0)/(s + ω0)² has one zero at s = 0,
    // so it lags a ramp by 2ḋ/ω0 = 0.2 (ω0 = λ = 1).
    let eso = ramp_late_mean_d_tilde(ObserverSpec::Eso { bandwidth: 1.0 });
    // docs/observers.md states the three measured lags: 0.1000, 0.2000 and
    // −9.1e-7; each must print as stated at the page's digits.
    assert_eq!(format!("{ndo:.4}"), "0.1000", "NDO lag {ndo}");
    assert_eq!(format!("{eso:.4}"), "0.2000", "ESO lag {eso}");
    assert_eq!(format!("{ho:.1e}"), "-9.1e-7", "higher-order observer lag {ho}");
    let page = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/observers.md")).unwrap();
    let page = page.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(
        page.contains("(mean d̃ for t > 10 s: 0.1000), the ESO by 2ḋ/ω0 = 0.2 (0.2000), and the higher-order observer not at all (−9.1e-7)"),
        "docs/observers.md no longer states the ramp lags this test checks"
    );
}

/// The super-twisting estimator is exact after a finite time only for
/// |Ḋ| ≤ L. On pendulum-tracking D = 0.5 + 0.3 sin 2t, |Ḋ| ≤ 0.6; d̂ = z₂
/// moves at most at k₂ = 1.1 L (ż₂ = −k₂ sign e, g = 1). With L = 0.2
/// (k₂ = 0.22 < 0.6), while Ḋ = 0.6 cos 2t > k₂ — on |2t − 2πn| < θ,
/// θ = acos(k₂/0.6) — d̃ = D − d̂ rises by at least
/// ∫(Ḋ − k₂) dt = 0.6 sin θ − k₂ θ = 0.295 in every period, so
/// max |d̃| ≥ 0.295/2 over any late period: the estimate cannot converge.
/// With L = 1.2 (k₂ = 1.32 > 0.6) it does (docs/observers.md: max |d̃| 1.2e-3 after 5 s).
#[test]
fn super_twisting_estimator_fails_above_its_rate_bound() {
    let late_max_d_tilde = |rate_bound: f64| {
        let spec = ScenarioSpec {
            t_end: 20.0,
            ..tracking_with(ObserverSpec::Sto { rate_bound })
        };
        let mut rows = Rows::default();
        run(&spec, 1, &mut rows).unwrap_or_else(|e| panic!("L = {rate_bound}: {e}"));
        let (t, d, d_hat) = (rows.column("t"), rows.column("d"), rows.column("d_hat"));
        (0..t.len())
            .filter(|&i| t[i] >= 10.0)
            .map(|i| (d[i] - d_hat[i]).abs())
            .fold(0.0, f64::max)
    };
    let k2 = 1.1 * 0.2;
    let theta = (k2 / 0.6_f64).acos();
    let rise = 0.6 * theta.sin() - k2 * theta;
    let (below, above) = (late_max_d_tilde(0.2), late_max_d_tilde(1.2));
    eprintln!(
        "max |d~| for t >= 10 s: L = 0.2 {below:e} (bound {:e}), L = 1.2 {above:e}",
        rise / 2.0
    );
    assert!(below >= rise / 2.0, "L = 0.2: max |d~| = {below:e} < {:e}", rise / 2.0);
    // Within Levant's class the same bound is far from met.
    assert!(above < rise / 20.0, "L = 1.2: max |d~| = {above:e}");
}
