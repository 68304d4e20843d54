//! The canonical scenarios behave as method §7 says.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;
use common::Rows;

use dobc_core::{EvalError, SimError};
use dobc_scenarios::{CANONICAL_NAMES, ScenarioError, ScenarioSpec, canonical, run};

fn spec(name: &str) -> ScenarioSpec {
    canonical(name).unwrap_or_else(|| panic!("no scenario {name}"))
}

fn run_rows(spec: &ScenarioSpec) -> (Rows, Result<dobc_scenarios::Summary, ScenarioError>) {
    let mut rows = Rows::default();
    let r = run(spec, 1, &mut rows);
    (rows, r)
}

#[test]
fn every_canonical_name_resolves() {
    for name in CANONICAL_NAMES {
        assert_eq!(spec(name).name, *name);
    }
    assert!(canonical("no-such-scenario").is_none());
}

#[test]
fn pendulum_sat_regulates_to_1e_8() {
    let (rows, r) = run_rows(&spec("pendulum-sat"));
    let s = r.unwrap();
    assert_eq!(rows.rows.len(), 30001);
    assert_eq!(rows.last("t"), 30.0);
    let x = (rows.last("x1"), rows.last("x2"));
    assert!(x.0.hypot(x.1) < 1e-8, "|x(30)| = {:e}", x.0.hypot(x.1));
    // The paper's figures: |u| ≲ 3 N; d̃ from ≈1 to near 0 within ≈5 s.
    assert!(s.max_abs_u < 3.0, "max |u| = {}", s.max_abs_u);
    let (t, d, dh) = (rows.index("t"), rows.index("d"), rows.index("d_hat"));
    let at5 = rows.rows.iter().find(|r| r[t].unwrap() >= 5.0).unwrap();
    assert!((at5[d].unwrap() - at5[dh].unwrap()).abs() < 0.02);
}

#[test]
fn record_columns_follow_the_contract() {
    let (rows, _) = run_rows(&ScenarioSpec {
        t_end: 0.01,
        ..spec("pendulum-sign-no-ndo")
    });
    assert_eq!(
        rows.names,
        [
            "t",
            "x1",
            "x2",
            "x1_ref",
            "x2_ref",
            "u",
            "d",
            "d_hat",
            "sigma",
            "delta_f_1",
            "delta_f_2",
            "g1_delta_u_1",
            "g1_delta_u_2",
            "d_lumped"
        ]
    );
    let first = &rows.rows[0];
    // No Δf, no Δu: the truth's parts are zero and D = d.
    assert_eq!(&first[9..13], &[Some(0.0); 4]);
    assert_eq!(first[13], first[6]);
    assert_eq!(first[0], Some(0.0));
    assert_eq!((first[1], first[2]), (Some(0.2), Some(0.1)));
    assert_eq!(first[7], None, "no observer: d_hat empty");
    // σ = cᵀ(x − x_d) = 0.3 at t = 0; d = 0.2 sin(0.02).
    assert!((first[8].unwrap() - 0.3).abs() < 1e-15);
    assert!((first[6].unwrap() - 0.2 * 0.02f64.sin()).abs() < 1e-15);
    let (rows, _) = run_rows(&ScenarioSpec {
        t_end: 0.01,
        ..spec("gyro-open-loop")
    });
    assert_eq!(rows.rows[0][8], None, "no controller: sigma empty");
    assert_eq!(rows.rows[0][5], Some(0.0));
}

#[test]
fn initial_estimate_is_d_hat0() {
    let (rows, _) = run_rows(&ScenarioSpec {
        t_end: 0.01,
        ..spec("pendulum-sign")
    });
    assert_eq!(rows.rows[0][rows.index("d_hat")], Some(-1.0));
}

#[test]
fn constant_disturbance_needs_the_observer() {
    let (rows, r) = run_rows(&spec("pendulum-constant-disturbance"));
    r.unwrap();
    let x = (rows.last("x1"), rows.last("x2"));
    assert!(x.0.hypot(x.1) < 1e-6, "with NDO |x(30)| = {:e}", x.0.hypot(x.1));
    assert!((rows.last("d_hat") - 1.5).abs() < 1e-6);

    // Without the observer d = 1.5 > η: the pole falls, and the run ends
    // with lost control authority as x1 nears π/2 (cᵀg1 → 0); a run that
    // completes is the failure of this claim.
    let (_, r) = run_rows(&spec("pendulum-constant-disturbance-no-ndo"));
    match r {
        Err(ScenarioError::Run(f)) => match &f.error {
            SimError::Eval(EvalError::LostControlAuthority { x, .. }) => {
                assert!(x[0].abs() > 1.5, "lost authority at x1 = {}, not near pi/2", x[0]);
            }
            other => panic!("unexpected error {other}"),
        },
        other => panic!("without observer the pole must fall, got {other:?}"),
    }
}

#[test]
fn starting_past_half_pi_loses_control_authority() {
    let mut s = spec("pendulum-sat");
    s.x0 = vec![2.0, 1.0];
    let (rows, r) = run_rows(&s);
    let Err(ScenarioError::Run(f)) = r else {
        panic!("expected a failed run, got {r:?}")
    };
    match &f.error {
        SimError::Eval(EvalError::LostControlAuthority { t, x, gain, threshold }) => {
            let (t, summary) = (*t, &f.summary);
            assert!(gain < threshold);
            assert!((x[0] - std::f64::consts::FRAC_PI_2).abs() < 0.02, "x1 = {}", x[0]);
            assert!(t > 0.0);
            // The record reaches the failure.
            assert!(
                (rows.last("t") - t).abs() <= 1e-3 + 1e-12,
                "record ends {} vs failure {t}",
                rows.last("t")
            );
            assert_eq!(summary.steps, rows.rows.len());
        }
        other => panic!("expected lost control authority, got {other:?}"),
    }
}

#[test]
fn f32_and_f64_agree_to_f32_precision() {
    let s = ScenarioSpec {
        t_end: 5.0,
        ..spec("pendulum-sat")
    };
    let mut a = Rows::default();
    let mut b = Rows::default();
    dobc_scenarios::run_in::<f32>(&s, 1, &mut a).unwrap();
    run(&s, 1, &mut b).unwrap();
    assert_eq!(a.rows.len(), b.rows.len());
    // One evaluation: f32 relative precision.
    let u = a.index("u");
    let (u32_, u64_) = (a.rows[0][u].unwrap(), b.rows[0][u].unwrap());
    assert!(
        (u32_ - u64_).abs() <= 4.0 * f32::EPSILON as f64 * u64_.abs(),
        "{u32_} vs {u64_}"
    );
    // A trajectory of 5000 steps: rounding accumulates like sqrt(steps) f32 ulps.
    let mut worst: f64 = 0.0;
    for (ra, rb) in a.rows.iter().zip(&b.rows) {
        for c in [1, 2, 5, 7] {
            worst = worst.max((ra[c].unwrap() - rb[c].unwrap()).abs());
        }
    }
    assert!(worst < 1e-4, "worst f32/f64 difference {worst:e}");
    assert!(worst > 0.0, "the f32 run must really run in f32");
}

#[test]
fn bad_values_are_named() {
    let mut s = spec("pendulum-sat");
    s.x0 = vec![0.1];
    assert!(matches!(run(&s, 1, &mut ()), Err(ScenarioError::Invalid { key, .. }) if key == "x0"));
    let mut s = spec("pendulum-sat");
    if let dobc_scenarios::ControllerSpec::Smc { eta, .. } = &mut s.controller {
        *eta = -1.0;
    }
    assert!(matches!(run(&s, 1, &mut ()), Err(ScenarioError::Invalid { key, .. }) if key == "controller.eta"));
    let mut s = spec("pendulum-sat");
    if let dobc_scenarios::ControllerSpec::Smc { c, .. } = &mut s.controller {
        *c = vec![1.0, -1.0];
    }
    assert!(matches!(run(&s, 1, &mut ()), Err(ScenarioError::Invalid { key, .. }) if key == "controller.c[1]"));
    let s = ScenarioSpec {
        t_end: 0.0,
        ..spec("pendulum-sat")
    };
    assert!(matches!(run(&s, 1, &mut ()), Err(ScenarioError::Invalid { key, .. }) if key == "t_end"));
    let mut s = spec("pendulum-sat");
    s.integrator = dobc_scenarios::IntegratorSpec::Rk4 { dt: f64::NAN };
    assert!(matches!(run(&s, 1, &mut ()), Err(ScenarioError::Invalid { key, .. }) if key == "integrator.dt"));
    assert!(
        matches!(run(&spec("pendulum-sat"), 0, &mut ()), Err(ScenarioError::Invalid { key, .. }) if key == "record_every")
    );
}

#[test]
fn gyro_open_loop_is_finite_and_bounded() {
    let (rows, r) = run_rows(&spec("gyro-open-loop"));
    r.unwrap();
    let x1max = rows.rows.iter().map(|r| r[1].unwrap().abs()).fold(0.0, f64::max);
    let x2max = rows.rows.iter().map(|r| r[2].unwrap().abs()).fold(0.0, f64::max);
    // Figs. 9-10: x1 roughly within ±1, x2 within ±4.
    assert!(x1max < 1.2 && x1max > 0.5, "max |x1| = {x1max}");
    assert!(x2max < 4.5 && x2max > 2.0, "max |x2| = {x2max}");
}
