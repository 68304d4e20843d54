//! The adaptive scenarios of method §7 (pendulum-adaptive, gyro-adaptive)
//! behave as the paper and the derivations in method §5 say.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;
use common::Rows;

use dobc_scenarios::{
    ApproximatorSpec, BasisKind, ControllerSpec, MatrixSpec, NodesSpec, ScenarioError, ScenarioSpec, canonical, run,
};
use std::f64::consts::PI;

fn spec(name: &str) -> ScenarioSpec {
    canonical(name).unwrap_or_else(|| panic!("no scenario {name}"))
}

fn run_rows(spec: &ScenarioSpec) -> Rows {
    let mut rows = Rows::default();
    run(spec, 1, &mut rows).unwrap();
    rows
}

#[test]
fn adaptive_records_have_the_estimate_columns() {
    let short = |name: &str| ScenarioSpec {
        t_end: 0.01,
        ..spec(name)
    };
    let contract = dobc_scenarios::column_names(2, &[]);
    let rows = run_rows(&short("pendulum-adaptive"));
    let mut want = contract.clone();
    want.extend(["W_hat_norm", "eps_hat", "rho_hat_1", "rho_hat_2"].map(String::from));
    assert_eq!(rows.names, want);
    // Adaptive states start at 0; d̂(0) = −1.
    assert_eq!(&rows.rows[0][14..], &[Some(0.0); 4]);
    // The truth's parts: Δf = [0, (a sin x1 + b cos x1) x2], g1Δu = [0, b(x) Δu],
    // and the lumped disturbance D = d + Δf2 + g1,2 Δu (g2 = [0, 1]).
    for r in &rows.rows {
        let v = |c: &str| r[rows.index(c)].unwrap();
        let (x1, x2, t) = (v("x1"), v("x2"), v("t"));
        assert_eq!(v("delta_f_1"), 0.0);
        assert_eq!(v("delta_f_2"), (-0.2 * x1.sin() + -0.15 * x1.cos()) * x2);
        assert_eq!(v("g1_delta_u_1"), 0.0);
        let du = -0.3 * t.cos() * x1 * x1 + -0.2 * t.sin() * x2 * x2;
        assert!((v("g1_delta_u_2") / du - 1.43).abs() < 0.05, "b(x) ≈ 1.43 near x = 0.2");
        assert_eq!(v("d_lumped"), v("d") + (v("delta_f_2") + v("g1_delta_u_2")));
    }
    assert_eq!(rows.column("d_hat")[0], -1.0);
    // They move once σ ≠ 0: ε̂̇ = k‖c‖|σ| > 0.
    assert!(rows.column("eps_hat")[1] > 0.0 && rows.column("rho_hat_1")[1] > 0.0);

    let rows = run_rows(&short("gyro-adaptive"));
    let mut want = contract;
    want.extend(["W_hat_norm", "eps_hat"].map(String::from));
    assert_eq!(rows.names, want, "no bound estimator: no rho columns");
    assert_eq!(rows.column("x1_ref")[0], 0.2);
    // d̂(0) = 0.1 via z(0) = d̂(0) − p(x(0)) = 0.1 − 10·0.5.
    assert!((rows.column("d_hat")[0] - 0.1).abs() < 1e-14);
}

/// Figs. 11–14: x1 → 0.2 with |x1 − 0.2| < 0.02 for t > 5 s, and u within
/// the paper's range, about −4 … 14 (method §7).
#[test]
fn gyro_adaptive_tracks_within_the_papers_input_range() {
    let rows = run_rows(&spec("gyro-adaptive"));
    let (t, x1, u) = (rows.column("t"), rows.column("x1"), rows.column("u"));
    assert_eq!(t.len(), 20001);
    let worst = t
        .iter()
        .zip(&x1)
        .filter(|(t, _)| **t > 5.0)
        .map(|(_, x)| (x - 0.2).abs())
        .fold(0.0, f64::max);
    let (u_min, u_max) = (
        u.iter().copied().fold(f64::MAX, f64::min),
        u.iter().copied().fold(f64::MIN, f64::max),
    );
    println!("gyro-adaptive: max |x1 - 0.2| for t > 5 = {worst:e}; u in [{u_min}, {u_max}]");
    assert!(worst < 0.02, "max |x1 - 0.2| for t > 5 s = {worst}");
    assert!(u_min >= -4.0 && u_max <= 14.0, "u in [{u_min}, {u_max}]");
    // Not a trivially small input: the restoring term alone needs ≈ 5 at x1 = 0.2,
    // and d (amplitude ≈ 7) must be cancelled.
    assert!(u_max > 10.0 && u_min < -1.0, "u in [{u_min}, {u_max}]");
}

/// The NDO's lag on the gyro (λ = 10, ω = 2), derived from the actual d.
///
/// From (11)–(12), d̂̇ = λ(d − d̂) + l(Δf + g1Δu) for any d; here l = [0, 10],
/// Δf = [0, sin x1], Δu = 0, so d̂ follows the lumped D = d + sin x1 through
/// λ/(s + λ) (method §5's open point: the NDO also absorbs Δf). With x1 ≈ 0.2,
/// D ≈ A sin(ωt) + sin(0.2), A = 35.5 sin(0.2) = 7.053. In steady state
/// d̂ − D = −s/(s + λ) D: the constant passes without error, the sinusoid
/// leaves an error of amplitude A ω/√(ω² + λ²) = 7.053 · 0.1961 = 1.383.
/// Hence d̂ − d = (d̂ − D) + sin x1 has
///
/// - mean sin(0.2) = 0.1987,
/// - AC RMS 1.383/√2 = 0.978,
/// - RMS √(0.978² + 0.1987²) = 0.998.
///
/// Measured over t ∈ (5, 5 + 4π] (four whole periods of sin 2t, so a partial
/// period does not bias the mean; the e^{−10t} transient is gone). Tolerance
/// 3% on the RMS values (x1 wanders by ±0.015 about 0.2, which modulates d
/// and leaves a 4 rad/s component; ≈ 1% in the run), 0.01 on the mean.
#[test]
fn gyro_adaptive_estimate_lags_like_a_first_order_observer() {
    let rows = run_rows(&spec("gyro-adaptive"));
    let (t, d, d_hat) = (rows.column("t"), rows.column("d"), rows.column("d_hat"));
    let err: Vec<f64> = (0..t.len())
        .filter(|&i| t[i] > 5.0 && t[i] <= 5.0 + 4.0 * PI)
        .map(|i| d_hat[i] - d[i])
        .collect();
    let n = err.len() as f64;
    let mean = err.iter().sum::<f64>() / n;
    let rms = (err.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
    let ac = (err.iter().map(|e| (e - mean) * (e - mean)).sum::<f64>() / n).sqrt();

    let (lambda, omega) = (10.0f64, 2.0f64);
    let amplitude = 35.5 * 0.2f64.sin();
    let want_ac = amplitude * omega / (omega * omega + lambda * lambda).sqrt() / 2f64.sqrt();
    let want_mean = 0.2f64.sin();
    let want_rms = want_ac.hypot(want_mean);
    println!(
        "d_hat - d on (5, 5 + 4 pi]: mean {mean:.4} (expected {want_mean:.4}), AC RMS {ac:.4} (expected {want_ac:.4}), \
         RMS {rms:.4} (expected {want_rms:.4})"
    );
    assert!((mean - want_mean).abs() < 0.01, "mean {mean} vs {want_mean}");
    assert!((ac / want_ac - 1.0).abs() < 0.03, "AC RMS {ac} vs {want_ac}");
    assert!((rms / want_rms - 1.0).abs() < 0.03, "RMS {rms} vs {want_rms}");

    // Scored against the lumped disturbance the record also carries
    // (d_lumped = D = d + sin x1), the offset is gone and only the
    // first-order lag remains: mean 0, RMS 0.978.
    let lumped = rows.column("d_lumped");
    let err_d: Vec<f64> = (0..t.len())
        .filter(|&i| t[i] > 5.0 && t[i] <= 5.0 + 4.0 * PI)
        .map(|i| d_hat[i] - lumped[i])
        .collect();
    let mean_d = err_d.iter().sum::<f64>() / n;
    let rms_d = (err_d.iter().map(|e| e * e).sum::<f64>() / n).sqrt();
    println!("d_hat - d_lumped: mean {mean_d:.4} (expected 0), RMS {rms_d:.4} (expected {want_ac:.4})");
    assert!(mean_d.abs() < 0.01, "mean {mean_d}");
    assert!((rms_d / want_ac - 1.0).abs() < 0.03, "RMS {rms_d} vs {want_ac}");
}

/// IAE of x1 (rectangle rule, h = 1e-3) and final |x|.
fn iae_and_final(rows: &Rows) -> (f64, f64) {
    let (x1, x2) = (rows.column("x1"), rows.column("x2"));
    let iae = x1.iter().map(|v| v.abs()).sum::<f64>() * 1e-3;
    (iae, x1.last().unwrap().hypot(*x2.last().unwrap()))
}

/// Figs. 7–8: on the truth with Δf and Δu, eq. (25) tracks at least as well
/// as eq. (14) (pendulum-sat's controller) on the same truth.
#[test]
fn pendulum_adaptive_tracks_at_least_as_well_as_eq_14() {
    let adaptive = spec("pendulum-adaptive");
    let eq14 = ScenarioSpec {
        controller: spec("pendulum-sat").controller,
        ..adaptive.clone()
    };
    let a = run_rows(&adaptive);
    let b = run_rows(&eq14);
    let ((iae_a, fin_a), (iae_b, fin_b)) = (iae_and_final(&a), iae_and_final(&b));
    println!("IAE(x1): adaptive {iae_a:.6}, eq. 14 {iae_b:.6}; final |x|: adaptive {fin_a:e}, eq. 14 {fin_b:e}");
    assert!(iae_a <= iae_b, "IAE adaptive {iae_a} > eq. 14 {iae_b}");
    assert!(fin_a < 1e-8, "final |x| = {fin_a:e}");
    // The paper's figures: |u| ≲ 3 N with sat; ours peaks a little higher
    // at t = 0 where the adaptive terms add to the reaching effort.
    let u_max = a.column("u").iter().map(|v| v.abs()).fold(0.0, f64::max);
    assert!(u_max < 4.0, "max |u| = {u_max}");
}

/// The spec's other choices build and run: a 5×5 grid of normalised
/// Gaussians (K = 25) with projection, leakage and dead zones.
#[test]
fn fuzzy_grid_with_options_runs() {
    let mut s = spec("gyro-adaptive");
    let ControllerSpec::Adaptive {
        approximator,
        weight_law,
        error_law,
        ..
    } = &mut s.controller
    else {
        panic!("gyro-adaptive is adaptive")
    };
    *approximator = ApproximatorSpec {
        basis: BasisKind::NormalizedGaussian,
        nodes: NodesSpec::Grid {
            per_axis: 5,
            lower: vec![-1.0, -2.0],
            upper: vec![1.0, 2.0],
            width: 0.5,
        },
    };
    weight_law.gamma = MatrixSpec::Diagonal { values: vec![5.0; 25] };
    weight_law.max_norm = Some(1.0);
    weight_law.leakage = Some(0.01);
    error_law.dead_zone = Some(0.05);
    let rows = run_rows(&s);
    let w = rows.column("W_hat_norm");
    assert!(w.iter().all(|v| *v <= 1.0 + 1e-9), "projection bound");
    let t = rows.column("t");
    let x1 = rows.column("x1");
    let worst = (0..t.len())
        .filter(|&i| t[i] > 5.0)
        .map(|i| (x1[i] - 0.2).abs())
        .fold(0.0, f64::max);
    // Without ε̂'s growth inside the layer it tracks less tightly than the
    // canonical design (0.0146), but it tracks.
    assert!(worst < 0.1, "max |x1 - 0.2| for t > 5 = {worst}");
    // The dead zone: ε̂ does not move over a step that stays well inside
    // |σ| < 0.05, and does outside it.
    let (sigma, eps) = (rows.column("sigma"), rows.column("eps_hat"));
    let (mut inside, mut outside) = (0, 0);
    for i in 0..t.len() - 1 {
        if sigma[i].abs() < 0.04 && sigma[i + 1].abs() < 0.04 {
            assert_eq!(eps[i], eps[i + 1], "eps_hat moved at t = {}", t[i]);
            inside += 1;
        } else if sigma[i].abs() > 0.06 && sigma[i + 1].abs() > 0.06 {
            assert!(eps[i + 1] > eps[i]);
            outside += 1;
        }
    }
    assert!(inside > 1000 && outside > 10, "inside {inside}, outside {outside}");
}

fn invalid_key(s: &ScenarioSpec) -> String {
    match run(s, 1, &mut ()) {
        Err(ScenarioError::Invalid { key, .. }) => key,
        other => panic!("expected an invalid value, got {other:?}"),
    }
}

#[test]
fn bad_adaptive_values_are_named() {
    let with = |f: &dyn Fn(&mut ControllerSpec)| {
        let mut s = spec("pendulum-adaptive");
        f(&mut s.controller);
        s
    };
    let key = |f: &dyn Fn(&mut ControllerSpec)| invalid_key(&with(f));
    assert_eq!(
        key(&|c| if let ControllerSpec::Adaptive { weight_law, .. } = c {
            weight_law.gamma = MatrixSpec::ScaledIdentity { scale: -1.0 };
        }),
        "controller.weight_law.gamma"
    );
    assert_eq!(
        key(&|c| if let ControllerSpec::Adaptive { error_law, .. } = c {
            error_law.k = 0.0;
        }),
        "controller.error_law.k"
    );
    assert_eq!(
        key(&|c| if let ControllerSpec::Adaptive { bound_estimator, .. } = c {
            bound_estimator.as_mut().unwrap().lambda = MatrixSpec::Full {
                rows: vec![vec![1.0, 0.5], vec![0.0, 1.0]],
            };
        }),
        "controller.bound_estimator.lambda[0][1]"
    );
    assert_eq!(
        key(&|c| if let ControllerSpec::Adaptive { approximator, .. } = c {
            approximator.nodes = NodesSpec::Diagonal {
                count: 10,
                from: -1.0,
                to: 1.0,
                width: 0.0,
            };
        }),
        "controller.approximator.nodes.width"
    );
    assert_eq!(
        key(&|c| if let ControllerSpec::Adaptive { approximator, .. } = c {
            approximator.nodes = NodesSpec::Diagonal {
                count: 7,
                from: -1.0,
                to: 1.0,
                width: 1.0,
            };
        }),
        "controller.approximator.nodes"
    );
    assert_eq!(
        key(&|c| if let ControllerSpec::Adaptive { weight_law, .. } = c {
            weight_law.gamma = MatrixSpec::Diagonal { values: vec![1.0; 3] };
        }),
        "controller.weight_law.gamma"
    );
    assert_eq!(
        key(&|c| if let ControllerSpec::Adaptive { weight_law, .. } = c {
            weight_law.max_norm = Some(0.0);
        }),
        "controller.weight_law.max_norm"
    );
}

/// The adaptive specs are plain data: they survive TOML both ways (options
/// that are off are left out rather than written as nulls).
#[test]
fn adaptive_specs_round_trip_through_toml() {
    for name in ["pendulum-adaptive", "gyro-adaptive"] {
        let s = spec(name);
        let text = toml::to_string(&s).unwrap();
        let back: ScenarioSpec = toml::from_str(&text).unwrap();
        assert_eq!(back, s, "{text}");
        assert!(!text.contains("max_norm"), "{text}");
    }
}
