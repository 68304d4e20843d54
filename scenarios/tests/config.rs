//! Scenario files: the TOML round trip, and errors that name key and line.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;
use common::Rows;

use dobc_scenarios::{CANONICAL_NAMES, ScenarioSpec, VARIANT_NAMES, canonical, from_toml, run, to_toml};

fn line_containing(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn every_canonical_scenario_round_trips_to_the_identical_run() {
    for name in CANONICAL_NAMES.iter().chain(VARIANT_NAMES) {
        let spec = canonical(name).unwrap();
        let text = to_toml(&spec).unwrap();
        let back = from_toml(&text).unwrap_or_else(|e| panic!("{name}: {e}\n{text}"));
        assert_eq!(back, spec, "{name}:\n{text}");
        // Same run, bit for bit (a short horizon keeps the test fast).
        let short = |s: &ScenarioSpec| ScenarioSpec {
            t_end: 0.5,
            ..s.clone()
        };
        let (mut a, mut b) = (Rows::default(), Rows::default());
        let ra = run::<f64, _>(&short(&spec), 1, &mut a).map(|s| s.steps);
        let rb = run::<f64, _>(&short(&back), 1, &mut b).map(|s| s.steps);
        assert_eq!(ra.ok(), rb.ok(), "{name}");
        assert_eq!(a.rows.len(), b.rows.len());
        for (x, y) in a.rows.iter().zip(&b.rows) {
            let bits = |r: &Vec<Option<f64>>| r.iter().map(|v| v.map(f64::to_bits)).collect::<Vec<_>>();
            assert_eq!(bits(x), bits(y), "{name}");
        }
    }
}

#[test]
fn unknown_key_is_named_with_its_line() {
    let text = to_toml(&canonical("pendulum-sat").unwrap()).unwrap();
    let bad = text.replace("eta = 1.0", "eta = 1.0\netaa = 2.0");
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("controller.etaa"), "{err}");
    assert_eq!(err.line, Some(line_containing(&bad, "etaa")), "{err}");
    assert!(err.to_string().contains("etaa"), "{err}");
}

#[test]
fn unknown_top_level_key_and_section() {
    let text = to_toml(&canonical("pendulum-sat").unwrap()).unwrap();
    let bad = format!("horizon = 3.0\n{text}");
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("horizon"), "{err}");
    assert_eq!(err.line, Some(1), "{err}");
    let bad = format!("{text}\n[extra]\nx = 1\n");
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("extra"), "{err}");
    assert_eq!(err.line, Some(line_containing(&bad, "[extra]")), "{err}");
}

#[test]
fn bad_values_are_named_with_their_line() {
    let text = to_toml(&canonical("pendulum-sat").unwrap()).unwrap();
    // Out of bounds (caught by the builder).
    let bad = text.replace("eta = 1.0", "eta = -1.0");
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("controller.eta"), "{err}");
    assert_eq!(err.line, Some(line_containing(&bad, "eta = -1.0")), "{err}");
    // Wrong type (caught by the parser).
    let bad = text.replace("t_end = 30.0", "t_end = \"long\"");
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("t_end"), "{err}");
    assert_eq!(err.line, Some(line_containing(&bad, "t_end")), "{err}");
    // Unknown variant.
    let bad = text.replace("kind = \"rk4\"", "kind = \"euler\"");
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.line, Some(line_containing(&bad, "euler")), "{err}");
    assert!(err.key.as_deref().unwrap_or("").starts_with("integrator"), "{err}");
    // A bad value inside an array of tables.
    let bad = text.replace("amplitude = 0.2", "amplitude = inf");
    let err = from_toml(&bad).unwrap_err();
    assert!(err.key.as_deref().unwrap().starts_with("truth.disturbance[0]"), "{err}");
    assert_eq!(err.line, Some(line_containing(&bad, "amplitude = inf")), "{err}");
    // A missing key is named, at its section.
    let bad = text.replace("eta = 1.0\n", "");
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("controller.eta"), "{err}");
    assert!(err.message.contains("missing field"), "{err}");
    assert_eq!(err.line, Some(line_containing(&bad, "[controller]")), "{err}");
    // Syntax error.
    let err = from_toml("name = \"x\"\nt_end = = 3\n").unwrap_err();
    assert_eq!(err.line, Some(2), "{err}");
}

#[test]
fn dumped_file_reads_like_a_config() {
    let text = to_toml(&canonical("pendulum-tracking").unwrap()).unwrap();
    assert!(text.contains("[controller]"));
    assert!(text.contains("[[truth.disturbance]]"));
    assert!(text.contains("kind = \"smc\""));
}
