//! The built-in scenario of state size 3, `arm-tracking`, through every
//! subcommand a user runs on a scenario: run, `--dump-config`/`--config`,
//! compare, sweep (threads and shards give the same bytes) and, with the
//! `verify` feature, verify.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn dobc(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dobc"))
        .args(args)
        .current_dir(dir)
        .output()
        .unwrap()
}

fn text(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr)
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dobc-cli-arm-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// arm-tracking as a scenario file shortened to `t_end` (the test profile
/// is slow).
fn short(dir: &Path, t_end: &str) -> PathBuf {
    let dump = dobc(dir, &["run", "arm-tracking", "--dump-config"]);
    assert!(dump.status.success(), "{}", text(&dump));
    let toml = String::from_utf8(dump.stdout).unwrap();
    assert!(
        toml.contains("t_end = 30.0") && toml.contains("kind = \"arm\""),
        "{toml}"
    );
    let path = dir.join("arm.toml");
    std::fs::write(&path, toml.replace("t_end = 30.0", &format!("t_end = {t_end}"))).unwrap();
    path
}

#[test]
fn runs_by_name_and_from_its_dumped_file_with_three_state_columns() {
    let dir = temp_dir("run");
    let by_name = dobc(&dir, &["run", "arm-tracking", "--t-end", "2", "--out", "a"]);
    assert!(by_name.status.success(), "{}", text(&by_name));
    let cfg = short(&dir, "2.0");
    let from_file = dobc(&dir, &["run", "--config", cfg.to_str().unwrap(), "--out", "b"]);
    assert!(from_file.status.success(), "{}", text(&from_file));
    let a = std::fs::read_to_string(dir.join("a/arm-tracking.csv")).unwrap();
    assert_eq!(a, std::fs::read_to_string(dir.join("b/arm-tracking.csv")).unwrap());
    let header = a.lines().next().unwrap();
    assert!(
        header.starts_with("t,x1,x2,x3,x1_ref,x2_ref,x3_ref,u,d,d_hat,sigma"),
        "{header}"
    );
    // 2 s at h = 1e-3: x(0) and 2000 steps.
    assert_eq!(a.lines().count(), 1 + 2001);
}

#[test]
fn a_wrong_state_size_is_a_usage_error_naming_the_key() {
    let dir = temp_dir("bad");
    let o = dobc(&dir, &["run", "arm-tracking", "--x0", "0.1,0.2"]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(
        text(&o).contains("x0") && text(&o).contains("expected 3 values, got 2"),
        "{}",
        text(&o)
    );
}

#[test]
fn compares_observers_as_linear_theory_ranks_them() {
    // On d = 50 sin 2t the harmonic observer (an exosystem with ω = 2)
    // estimates d exactly in steady state, the NDO lags it as the filter
    // s/(s + λ) does (|d~| = 50·2/√404 = 4.98) and the ESO as s(s + 2λ)/(s + λ)²
    // (9.91): the printed RMS d~ must rank them so.
    let dir = temp_dir("compare");
    let o = dobc(
        &dir,
        &[
            "compare",
            "arm-tracking",
            "--observers",
            "ndo,eso,harmonic",
            "--t-end",
            "11.2832",
            "--out",
            "c",
        ],
    );
    assert!(o.status.success(), "{}", text(&o));
    let out = text(&o);
    let rms = |name: &str| -> f64 {
        let line = out
            .lines()
            .find(|l| l.trim_start().starts_with(name) && l.contains("rms d~"))
            .unwrap_or_else(|| panic!("{name}: {out}"));
        let after = line.split("rms d~").nth(1).unwrap();
        after.split_whitespace().next().unwrap().parse().unwrap()
    };
    let (ndo, eso, harmonic) = (rms("ndo"), rms("eso"), rms("harmonic"));
    // RMS of the steady sinusoid: amplitude/√2 (3.518 and 7.010), to 1 %
    // (the window t > 5 s of the run to 5 + 2π s holds two periods of 2t,
    // to 2e-5 s).
    assert!((ndo - 4.9752 / 2f64.sqrt()).abs() < 0.01 * ndo, "ndo {ndo}");
    assert!((eso - 9.9134 / 2f64.sqrt()).abs() < 0.01 * eso, "eso {eso}");
    assert!(harmonic < 1e-3 * ndo, "harmonic {harmonic}");
    for v in ["ndo", "eso", "harmonic"] {
        assert!(dir.join(format!("c/arm-tracking-{v}.csv")).is_file());
    }
}

#[test]
fn sweeps_the_same_bytes_on_any_thread_count_and_shard_split() {
    let dir = temp_dir("sweep");
    let cfg = short(&dir, "1.0");
    let cfg = cfg.to_str().unwrap();
    let common = ["sweep", "--config", cfg, "--samples", "6", "--seed", "3"];
    let one = dobc(&dir, &[&common[..], &["--threads", "1", "--out", "one"]].concat());
    assert!(one.status.success(), "{}", text(&one));
    let two = dobc(&dir, &[&common[..], &["--threads", "2", "--out", "two"]].concat());
    assert!(two.status.success(), "{}", text(&two));
    for k in 1..=2 {
        let (shard, out) = (format!("{k}/2"), format!("part-{k}"));
        let o = dobc(&dir, &[&common[..], &["--shard", &shard, "--out", &out]].concat());
        assert!(o.status.success(), "{}", text(&o));
    }
    let m = dobc(&dir, &["sweep", "merge", "part-2", "part-1", "--out", "merged"]);
    assert!(m.status.success(), "{}", text(&m));
    let csv = std::fs::read(dir.join("one/sweep.csv")).unwrap();
    assert_eq!(csv, std::fs::read(dir.join("two/sweep.csv")).unwrap());
    assert_eq!(csv, std::fs::read(dir.join("merged/sweep.csv")).unwrap());
    // The default ranges vary all three states of x(0) and d's amplitude.
    let header = String::from_utf8(csv).unwrap();
    let header = header.lines().next().unwrap().to_string();
    assert!(
        header.starts_with("sample,x0[0],x0[1],x0[2],truth.disturbance[0].amplitude,"),
        "{header}"
    );
}

#[cfg(feature = "verify")]
#[test]
fn verifies_theorem_1_and_fails_it_outside_the_gains() {
    let dir = temp_dir("verify");
    let holds = dobc(&dir, &["verify", "arm-tracking", "--cases", "64", "--t-end", "5"]);
    assert_eq!(holds.status.code(), Some(0), "{}", text(&holds));
    assert!(text(&holds).contains("the claim HOLDS"), "{}", text(&holds));
    // κ = 0.1 < 1/4 lies outside Theorem 1: the search (256 points, the
    // default seed) finds a shrunk counterexample.
    let fails = dobc(
        &dir,
        &[
            "verify",
            "arm-tracking",
            "--cases",
            "256",
            "--t-end",
            "5",
            "--kappa",
            "0.1",
        ],
    );
    assert_eq!(fails.status.code(), Some(1), "{}", text(&fails));
    assert!(text(&fails).contains("counterexample at"), "{}", text(&fails));
}
