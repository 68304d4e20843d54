//! Scenario files: the TOML round trip, and errors that name key and line.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;
use common::Rows;

use dobc_scenarios::{CANONICAL_NAMES, STUDY_NAMES, ScenarioSpec, VARIANT_NAMES, canonical, from_toml, run, to_toml};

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
        let ra = run(&short(&spec), 1, &mut a).map(|s| s.steps);
        let rb = run(&short(&back), 1, &mut b).map(|s| s.steps);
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
    let bad: String = text
        .lines()
        .filter(|l| !l.starts_with("eta = "))
        .map(|l| format!("{l}\n"))
        .collect();
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("controller.eta"), "{err}");
    assert!(err.message.contains("missing field"), "{err}");
    assert_eq!(err.line, Some(line_containing(&bad, "[controller]")), "{err}");
    // An observer gain that makes λ = l·g2 ≤ 0 (eq. 13) is refused before
    // any run, naming observer.l and its line.
    let bad = text.replace("l = [0.0, 1.0]", "l = [0.0, -1.0]");
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("observer.l"), "{err}");
    assert_eq!(err.line, Some(line_containing(&bad, "l = [0.0, -1.0]")), "{err}");
    assert!(err.message.contains("lambda(x0) = l . g2(x0) = -1"), "{err}");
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

#[test]
fn a_type_error_inside_a_tagged_section_names_the_key_and_its_line() {
    let text = to_toml(&canonical("pendulum-sat").unwrap()).unwrap();
    for (from, to, key) in [
        ("eta = 1.0", "eta = \"1.0\"", "controller.eta"),
        ("phi = 0.05", "phi = true", "controller.switching.phi"),
        ("gravity = 9.8", "gravity = [9.8]", "plant.gravity"),
        ("dt = 0.001", "dt = 'fast'", "integrator.dt"),
    ] {
        let bad = text.replacen(&format!("\n{from}"), &format!("\n{to}"), 1);
        let err = from_toml(&bad).unwrap_err();
        assert_eq!(err.key.as_deref(), Some(key), "{to}: {err}");
        assert_eq!(err.line, Some(line_containing(&bad, to)), "{to}: {err}");
        assert!(err.message.contains("invalid type"), "{err}");
    }
    // A negative count is an invalid value at its key.
    let text = to_toml(&canonical("pendulum-adaptive").unwrap()).unwrap();
    let bad = text.replacen("\ncount = 10", "\ncount = -1", 1);
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("controller.approximator.nodes.count"), "{err}");
    assert_eq!(err.line, Some(line_containing(&bad, "count = -1")), "{err}");
}

#[test]
fn names_are_checked_as_file_stems_with_their_line() {
    let text = to_toml(&canonical("pendulum-sat").unwrap()).unwrap();
    for name in ["../x", "/tmp/abs", "", ".hidden", "a/b"] {
        let bad = text.replacen("name = \"pendulum-sat\"", &format!("name = {name:?}"), 1);
        let err = from_toml(&bad).unwrap_err();
        assert_eq!(err.key.as_deref(), Some("name"), "{name:?}: {err}");
        assert_eq!(err.line, Some(line_containing(&bad, "name = ")), "{name:?}: {err}");
    }
}

#[test]
fn dumped_file_has_comments_with_units() {
    for name in CANONICAL_NAMES.iter().chain(STUDY_NAMES).chain(VARIANT_NAMES) {
        let text = to_toml(&canonical(name).unwrap()).unwrap();
        assert!(text.starts_with("# dobc scenario file"), "{name}");
        for line in text.lines().filter(|l| l.contains(" = ") && !l.starts_with('#')) {
            assert!(line.contains("  # "), "{name}: no comment on `{line}`");
        }
    }
    let text = to_toml(&canonical("pendulum-sat").unwrap()).unwrap();
    assert!(text.contains("t_end = 30.0  # horizon (s)"), "{text}");
    assert!(text.contains("dt = 0.001  # RK4 step (s)"), "{text}");
}

#[test]
fn a_missing_top_level_field_is_named_alone() {
    let err = from_toml("name = \"x\"\n").unwrap_err();
    assert_eq!(err.key.as_deref(), Some("plant"), "{err}");
    // And inside a table: the table's path and the field.
    let text = to_toml(&canonical("pendulum-sat").unwrap()).unwrap();
    let bad: String = text
        .lines()
        .filter(|l| !l.starts_with("pole_mass = "))
        .map(|l| format!("{l}\n"))
        .collect();
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("plant.pole_mass"), "{err}");
}

#[test]
fn every_kind_comment_in_a_dumped_file_lists_every_name_the_file_accepts() {
    // The comment of each `kind = "…"` line lists quoted names; replacing
    // the value by each of them gets past the variant check (the parser
    // accepts it), and a name not listed is refused as an unknown variant
    // naming exactly the listed ones.
    for name in CANONICAL_NAMES.iter().chain(STUDY_NAMES).chain(VARIANT_NAMES) {
        let text = to_toml(&canonical(name).unwrap()).unwrap();
        for (i, line) in text.lines().enumerate() {
            let Some(rest) = line
                .strip_prefix("kind = \"")
                .or_else(|| line.strip_prefix("basis = \""))
            else {
                continue;
            };
            let (value, comment) = rest.split_once("\"  # ").expect("a commented kind");
            let listed: Vec<&str> = comment.split('"').skip(1).step_by(2).collect();
            assert!(
                listed.contains(&value),
                "{name} line {}: {value} not in {listed:?}",
                i + 1
            );
            let mut bad = text.lines().map(str::to_string).collect::<Vec<_>>();
            bad[i] = line.replacen(&format!("\"{value}\""), "\"no-such-kind\"", 1);
            let err = from_toml(&bad.join("\n")).unwrap_err();
            assert!(err.message.contains("unknown variant `no-such-kind`"), "{name}: {err}");
            let expected: Vec<&str> = err
                .message
                .split_once("expected")
                .unwrap()
                .1
                .split('`')
                .skip(1)
                .step_by(2)
                .collect();
            assert_eq!(listed, expected, "{name} line {}: `{line}`", i + 1);
        }
    }
}
