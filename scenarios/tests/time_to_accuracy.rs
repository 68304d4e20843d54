//! Time to accuracy on pendulum-tracking: the state at t = 30 s within 1e-10
//! of a tight reference, with each integrator at the coarsest setting that
//! gets there (found by halving; the timings are in the closed_loop bench).
//! The chosen settings are published in the table of docs/performance.md
//! ("Time to accuracy"), so a change that loses accuracy at them fails here,
//! and so does a table whose settings or evaluation counts are not the runs'.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;

use common::Rows;
use dobc_scenarios::{IntegratorSpec, ScenarioSpec, canonical, run};

/// The target accuracy on x1, x2 and d̂ at t = 30 s.
const TARGET: f64 = 1e-10;

fn adaptive(kind: &str, tol: f64) -> IntegratorSpec {
    let (atol, rtol, h_initial, h_min, h_max) = (tol, tol, 1e-3, 1e-12, 1.0);
    match kind {
        "dp45" => IntegratorSpec::DormandPrince45 {
            atol,
            rtol,
            h_initial,
            h_min,
            h_max,
        },
        _ => IntegratorSpec::Dop853 {
            atol,
            rtol,
            h_initial,
            h_min,
            h_max,
        },
    }
}

/// (x1, x2, d̂) at t = 30 and the right-hand-side evaluations of the run.
fn end_state(integrator: IntegratorSpec) -> ([f64; 3], usize) {
    let spec = ScenarioSpec {
        integrator,
        ..canonical("pendulum-tracking").unwrap()
    };
    let mut rows = Rows::default();
    let summary = run(&spec, usize::MAX, &mut rows).unwrap();
    assert_eq!(rows.last("t"), 30.0);
    (
        [rows.last("x1"), rows.last("x2"), rows.last("d_hat")],
        summary.evaluations.unwrap(),
    )
}

/// The setting and the rhs evaluations that the time-to-accuracy table of
/// docs/performance.md publishes for the integrator `kind` (its row starts
/// with the kind as a code span; evaluations are written in groups of three
/// digits, `40 001`).
fn published_row(kind: &str) -> (String, usize) {
    let page = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs/performance.md")).unwrap();
    let start = format!("| `{kind}` |");
    let row = page
        .lines()
        .find(|l| l.starts_with(&start))
        .unwrap_or_else(|| panic!("docs/performance.md has no row {start}"));
    let cells: Vec<&str> = row.split('|').map(str::trim).collect();
    // | kind | setting | error at t = 30 s | rhs evaluations | median time |
    let evaluations = cells[4].replace(' ', "").parse().unwrap();
    (cells[2].to_string(), evaluations)
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max)
}

#[test]
fn each_integrator_reaches_1e_10_at_its_published_setting() {
    // The reference: DOP853 at 1e-14; RK4 at h = 1e-3 agrees with it to
    // about 4e-13 (RK4's own error there), two independent methods.
    let (reference, _) = end_state(adaptive("dop853", 1e-14));
    let (rk4_fine, _) = end_state(IntegratorSpec::Rk4 { dt: 1e-3 });
    assert!(distance(reference, rk4_fine) < 1e-12, "{reference:?} vs {rk4_fine:?}");

    let mut evaluations = Vec::new();
    for (kind, setting, integrator) in [
        ("rk4", "h = 3e-3", IntegratorSpec::Rk4 { dt: 3e-3 }),
        ("dormand-prince45", "atol = rtol = 3e-10", adaptive("dp45", 3e-10)),
        ("dop853", "atol = rtol = 1e-8", adaptive("dop853", 1e-8)),
    ] {
        let (state, n) = end_state(integrator);
        let error = distance(state, reference);
        eprintln!("{kind}, {setting}: error {error:.3e} after {n} evaluations");
        assert!(error < TARGET, "{kind}, {setting}: {error:e} >= {TARGET:e}");
        // The published row names this setting and this run's evaluations.
        let (published_setting, published_evaluations) = published_row(kind);
        assert_eq!(published_setting, setting, "docs/performance.md, row {kind}");
        assert_eq!(published_evaluations, n, "docs/performance.md, row {kind}");
        evaluations.push(n);
    }
    // The higher the order, the fewer evaluations to the same accuracy.
    assert!(
        evaluations[2] < evaluations[1] && evaluations[1] < evaluations[0],
        "{evaluations:?}"
    );
    // And the next coarser settings do not get there: the published ones are
    // the coarsest of their grids.
    for (name, integrator) in [
        ("RK4, h = 4e-3", IntegratorSpec::Rk4 { dt: 4e-3 }),
        ("Dormand-Prince 5(4), tol 1e-9", adaptive("dp45", 1e-9)),
        ("DOP853, tol 3e-8", adaptive("dop853", 3e-8)),
    ] {
        let (state, _) = end_state(integrator);
        assert!(distance(state, reference) >= TARGET, "{name} reaches the target too");
    }
}
