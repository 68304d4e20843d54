//! `compare`: the observer study on pendulum-tracking and gyro-adaptive,
//! against linear theory.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::nalgebra::{Matrix3, RowVector3, Vector3};
use dobc_scenarios::canonical;
use dobc_study::compare::{CompareOptions, CompareReport, compare};
use std::path::PathBuf;

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dobc-compare-test-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn study(name: &str, observers: &[&str], tag: &str) -> (CompareReport, PathBuf) {
    let out = temp_dir(tag);
    let report = compare(&CompareOptions {
        scenario: canonical(name).unwrap(),
        observers: observers.iter().map(|s| s.to_string()).collect(),
        controllers: Vec::new(),
        out: out.clone(),
    })
    .unwrap();
    (report, out)
}

fn rms(r: &CompareReport, observer: &str) -> f64 {
    r.rows
        .iter()
        .find(|row| row.observer == observer)
        .unwrap()
        .rms_d_tilde
        .unwrap()
}

/// |jω (jω + β)| / |(jω + a)(jω + b)|.
fn gain2(omega: f64, zero: f64, a: f64, b: f64) -> f64 {
    omega * omega.hypot(zero) / (omega.hypot(a) * omega.hypot(b))
}

#[test]
fn pendulum_tracking_study_matches_linear_theory() {
    let (r, out) = study(
        "pendulum-tracking",
        &["ndo", "eso", "harmonic", "ho-ndo", "sto"],
        "tracking",
    );
    for o in ["ndo", "eso", "harmonic", "ho-ndo", "sto"] {
        assert!(out.join(format!("pendulum-tracking-{o}.csv")).is_file(), "{o}");
    }
    for f in ["compare.md", "compare.json", "compare-d-tilde.svg", "compare-e.svg"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("compare.json")).unwrap()).unwrap();
    assert_eq!(json["scenario"], "pendulum-tracking");
    assert_eq!(json["d_tilde_against"], "d_lumped");
    for key in [
        "observer",
        "rms_d_tilde",
        "max_abs_d_tilde",
        "iae",
        "tv_u",
        "max_abs_u",
        "ns_per_step",
    ] {
        assert!(json["rows"][0].get(key).is_some(), "{key}");
    }

    // NDO (λ = 1) on d = 0.5 + 0.3 sin 2t: steady d̃ = 0.3 |2j/(2j + 1)| sin(…),
    // RMS 0.3 · (2/√5) / √2 = 0.1897.
    let ndo = rms(&r, "ndo");
    let ndo_theory = 0.3 * 2.0 / 5f64.sqrt() / 2f64.sqrt();
    assert!((ndo / ndo_theory - 1.0).abs() < 2e-3, "NDO {ndo} vs {ndo_theory}");
    // ESO (ω0 = 1): |s(s + 2)/(s + 1)²| at s = 2j over the NDO's |s/(s + 1)|.
    let eso = rms(&r, "eso");
    let ratio_theory = gain2(2.0, 2.0, 1.0, 1.0) / gain2(2.0, 0.0, 1.0, 0.0);
    eprintln!("ESO/NDO RMS ratio {} vs linear theory {ratio_theory}", eso / ndo);
    assert!((eso / ndo / ratio_theory - 1.0).abs() < 5e-3);

    // Harmonic (poles −1, −2, −3): the disturbance is in its class, so only
    // the transient d̃ = C e^{A_e t} e(0), e(0) = [0.5, 0, 0.3], is left
    // after t = 5; its RMS over the record's grid is the prediction.
    let h = rms(&r, "harmonic");
    let obs = dobc_observers::ExosystemObserver::<f64, 3>::harmonic(true, &[2.0], &[-1.0, -2.0, -3.0], 1.0).unwrap();
    let a_e: Matrix3<f64> = obs.error_matrix(1.0);
    let c = RowVector3::new(1.0, 1.0, 0.0);
    let e0 = Vector3::new(0.5, 0.0, 0.3);
    let step = (a_e * 1e-3).exp();
    let mut e = (a_e * 5.001).exp() * e0;
    let (mut sum, mut n) = (0.0, 0);
    for _ in 5001..=30000 {
        let d = (c * e)[0];
        sum += d * d;
        n += 1;
        e = step * e;
    }
    let h_theory = (sum / n as f64).sqrt();
    eprintln!(
        "harmonic RMS {h:e} vs linear theory {h_theory:e}; NDO/harmonic = {}",
        ndo / h
    );
    assert!((h / h_theory - 1.0).abs() < 1e-3);
    // docs/observers.md's table: NDO's / harmonic's = 212.3 (measured 212.305).
    // Runs are bit-reproducible; the bound is the stated figure widened by
    // 0.5 % for a change of integration-error size (RK4, h = 1e-3).
    assert!(
        (ndo / h / 212.3 - 1.0).abs() <= 5e-3,
        "NDO/harmonic = {}, docs/observers.md says 212.3",
        ndo / h
    );
}

#[test]
fn harmonic_observer_cuts_the_gyro_tracking_oscillation() {
    // Fig. 11: with the NDO (λ = 10) |x1 − 0.2| keeps oscillating at about
    // 0.014 after 10 s; the harmonic observer (ω = 2, poles −10, −20, −30)
    // removes the lag that causes it.
    let (r, _) = study("gyro-adaptive", &["ndo", "harmonic"], "gyro");
    let late = |o: &str| {
        r.rows
            .iter()
            .find(|row| row.observer == o)
            .unwrap()
            .max_abs_e_late
            .unwrap()
    };
    let (ndo, h) = (late("ndo"), late("harmonic"));
    eprintln!(
        "max |x1 - 0.2| for t >= 10 s: NDO {ndo:e}, harmonic {h:e} ({}x)",
        ndo / h
    );
    assert!((0.01..0.02).contains(&ndo), "NDO {ndo}");
    // docs/observers.md: 0.01434 with the NDO, 9.33e-6 with the harmonic observer,
    // 1537× smaller (measured 1537.24). Bit-reproducible runs; the stated
    // figure widened by 0.5 % for a change of integration-error size.
    assert!(
        (ndo / h / 1537.0 - 1.0).abs() <= 5e-3,
        "NDO/harmonic = {}, docs/observers.md says 1537",
        ndo / h
    );
}

#[test]
fn unknown_and_unfitting_variants_are_errors() {
    let out = temp_dir("bad");
    let opts = |observers: &[&str], name: &str| CompareOptions {
        scenario: canonical(name).unwrap(),
        observers: observers.iter().map(|s| s.to_string()).collect(),
        controllers: Vec::new(),
        out: out.clone(),
    };
    let e = compare(&opts(&["ndo", "kalman"], "pendulum-tracking")).unwrap_err();
    assert!(e.to_string().contains("unknown observer `kalman`"), "{e}");
    assert!(e.to_string().contains("harmonic"), "{e}");
    let e = compare(&opts(&["harmonic"], "pendulum-sat")).unwrap_err();
    assert!(e.to_string().contains("no frequency"), "{e}");
    let e = compare(&CompareOptions {
        controllers: vec!["h-infinity".into()],
        ..opts(&["ndo"], "pendulum-sat")
    })
    .unwrap_err();
    assert!(e.to_string().contains("unknown controller `h-infinity`"), "{e}");
}
