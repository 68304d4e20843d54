//! `dobc compare`: files, exit codes and what it prints.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use std::process::Command;

fn compare(args: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_dobc"))
        .arg("compare")
        .args(args)
        .output()
        .unwrap();
    let text = String::from_utf8(out.stdout).unwrap() + &String::from_utf8(out.stderr).unwrap();
    (out.status.code().unwrap(), text)
}

#[test]
fn writes_one_record_per_observer_and_the_tables() {
    let dir = std::env::temp_dir().join(format!("dobc-cli-compare-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let d = dir.to_str().unwrap();
    let (code, text) = compare(&[
        "pendulum-tracking",
        "--observers",
        "ndo,harmonic,sto",
        "--t-end",
        "6",
        "--out",
        d,
    ]);
    assert_eq!(code, 0, "{text}");
    for o in ["ndo", "harmonic", "sto"] {
        assert!(dir.join(format!("pendulum-tracking-{o}.csv")).is_file(), "{o}: {text}");
    }
    assert!(dir.join("compare.md").is_file() && dir.join("compare.json").is_file());
    // The gains are printed.
    assert!(text.contains("poles = [-1.0, -2.0, -3.0]"), "{text}");
    assert!(text.contains("lambda = 1"), "{text}");
}

#[test]
fn unknown_observer_is_an_error_naming_the_known_ones() {
    let (code, text) = compare(&["pendulum-tracking", "--observers", "ndo,luenberger"]);
    assert_eq!(code, 2, "a bad variant name is a usage error: {text}");
    assert!(text.contains("unknown observer `luenberger`"), "{text}");
    assert!(text.contains("ho-ndo"), "{text}");
}

/// A list flag naming an entry twice is refused, naming the flag and the
/// entry (it would run the duplicate twice); so is a key `--set` twice.
#[test]
fn duplicate_entries_of_a_list_flag_are_refused() {
    for (flag, list, dup) in [
        ("--controllers", "sta,smc-sat,sta", "sta"),
        ("--observers", "ndo,eso,ndo", "ndo"),
    ] {
        let (code, text) = compare(&["pendulum-tracking", flag, list, "--t-end", "0.01"]);
        assert_eq!(code, 2, "{flag} {list}: {text}");
        assert!(text.contains(&format!("{flag}: `{dup}` is given twice")), "{text}");
    }
    let out = Command::new(env!("CARGO_BIN_EXE_dobc"))
        .args([
            "run",
            "pendulum-sat",
            "--set",
            "x0[0]=0.1",
            "--set",
            "x0[0]=0.2",
            "--dump-config",
        ])
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{text}");
    assert!(text.contains("--set: `x0[0]` is given twice"), "{text}");
}

#[test]
fn help_lists_every_registered_observer_and_the_default_list() {
    let (code, text) = compare(&["--help"]);
    assert_eq!(code, 0, "{text}");
    let names: Vec<&str> = dobc_scenarios::OBSERVER_KINDS.iter().map(|k| k.name).collect();
    assert!(text.contains(&names.join(", ")), "{text}");
    let defaults: Vec<&str> = dobc_scenarios::OBSERVER_KINDS
        .iter()
        .filter(|k| k.compared_by_default)
        .map(|k| k.name)
        .collect();
    assert!(defaults.contains(&"ude"));
    assert!(text.contains(&format!("default {}", defaults.join(","))), "{text}");
    for v in dobc_study::compare::CONTROLLERS {
        assert!(text.contains(v.name), "{}: {text}", v.name);
    }
}

#[test]
fn an_unknown_observer_is_a_usage_error_naming_every_registered_kind() {
    let (code, text) = compare(&["pendulum-tracking", "--observers", "luenberger"]);
    assert_eq!(code, 2, "{text}");
    for k in dobc_scenarios::OBSERVER_KINDS {
        assert!(text.contains(k.name), "{}: {text}", k.name);
    }
}

#[test]
fn an_unknown_controller_is_a_usage_error_naming_every_registered_design_rule() {
    let (code, text) = compare(&["pendulum-tracking", "--controllers", "h-infinity"]);
    assert_eq!(code, 2, "{text}");
    let rules: Vec<&str> = dobc_scenarios::CONTROLLER_KINDS
        .iter()
        .flat_map(|k| k.variants)
        .map(|v| v.name)
        .collect();
    assert!(rules.contains(&"smc-sign") && rules.contains(&"ism"), "{rules:?}");
    // `scenario`, then the registry's rules in its order.
    assert!(text.contains(&format!("scenario, {}", rules.join(", "))), "{text}");
}
