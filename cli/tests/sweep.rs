//! `dobc sweep` and `dobc sweep merge` as a user calls them: outputs, the
//! rerun command, shards through the CLI, bad input, work bounds, exit
//! codes and interruption.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn dobc() -> Command {
    Command::new(env!("CARGO_BIN_EXE_dobc"))
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dobc-cli-sweep-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn text(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned() + &String::from_utf8_lossy(&o.stderr)
}

/// pendulum-sat as a scenario file, shortened to `t_end` (the test profile
/// is slow).
fn short_scenario(dir: &Path, t_end: &str) -> PathBuf {
    let dump = dobc().args(["run", "pendulum-sat", "--dump-config"]).output().unwrap();
    let toml = String::from_utf8(dump.stdout).unwrap();
    assert!(toml.contains("t_end = 30.0"));
    let path = dir.join("short.toml");
    std::fs::write(&path, toml.replace("t_end = 30.0", &format!("t_end = {t_end}"))).unwrap();
    path
}

fn sweep(dir: &Path, args: &[&str]) -> Output {
    dobc().arg("sweep").args(args).current_dir(dir).output().unwrap()
}

/// The words of a command as printed (single-quoted words, no spaces inside).
fn words(cmd: &str) -> Vec<String> {
    cmd.split_whitespace()
        .map(|w| w.trim_matches('\'').to_string())
        .collect()
}

#[test]
fn default_ranges_sweep_and_the_worst_sample_reruns_alone() {
    let dir = temp_dir("default");
    let cfg = short_scenario(&dir, "2.0");
    let cfg = cfg.to_str().unwrap();
    let out = sweep(&dir, &["--config", cfg, "--samples", "10", "--seed", "7", "--out", "s"]);
    let t = text(&out);
    assert_eq!(out.status.code(), Some(0), "{t}");
    assert!(t.contains("10 samples, seed 7: 10 completed (100.00 %)"), "{t}");
    for f in [
        "sweep.csv",
        "sweep.md",
        "sweep.json",
        "sweep-worst.toml",
        "sweep-histogram.svg",
    ] {
        assert!(dir.join("s").join(f).exists(), "{f}: {t}");
    }
    let header = std::fs::read_to_string(dir.join("s/sweep.csv")).unwrap();
    assert!(header.starts_with("sample,x0[0],x0[1],truth.disturbance[0].amplitude,outcome,"));
    // The printed rerun command writes the worst sample's full record, whose
    // max |u| is the sweep's.
    let line = t.lines().find(|l| l.starts_with("worst: sample ")).unwrap();
    let sample: u64 = line["worst: sample ".len()..]
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let cmd = line.split("rerun it alone: ").nth(1).unwrap();
    let w = words(cmd);
    assert_eq!(&w[..4], ["dobc", "run", "--config", cfg]);
    let rerun = dobc()
        .args(&w[1..])
        .args(["--out", "rerun"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(rerun.status.success(), "{}", text(&rerun));
    let row = header
        .lines()
        .find(|l| l.starts_with(&format!("{sample},")))
        .unwrap()
        .split(',')
        .map(String::from)
        .collect::<Vec<_>>();
    let max_u: f64 = row[11].parse().unwrap();
    let shown = text(&rerun);
    assert!(shown.contains(&format!("max |u| = {max_u:.4}")), "{shown} vs {max_u}");
    // And the scenario file of the worst sample runs the same record.
    let again = dobc()
        .args(["run", "--config", "s/sweep-worst.toml", "--out", "rerun"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(again.status.success(), "{}", text(&again));
    // (The file keeps pendulum-sat's name: the first rerun wrote pendulum-sat.csv.)
    assert!(
        std::fs::read(dir.join("rerun/pendulum-sat.csv")).unwrap()
            == std::fs::read(dir.join(format!("rerun/pendulum-sat-sample-{sample}.csv"))).unwrap()
    );
}

#[test]
fn shards_through_the_cli_merge_into_the_whole_sweep() {
    let dir = temp_dir("shards");
    let cfg = short_scenario(&dir, "0.5");
    let cfg = cfg.to_str().unwrap();
    let common = [
        "--config",
        cfg,
        "--samples",
        "9",
        "--seed",
        "11",
        "--vary",
        "x0[0]=-1.5..1.5",
        "--vary",
        "controller.eta=0.5..2",
    ];
    let whole = sweep(&dir, &[&common[..], &["--threads", "2", "--out", "whole"]].concat());
    assert!(whole.status.success(), "{}", text(&whole));
    for k in 1..=3 {
        let shard = format!("{k}/3");
        let out = format!("part-{k}");
        let o = sweep(
            &dir,
            &[&common[..], &["--threads", "1", "--shard", &shard, "--out", &out]].concat(),
        );
        assert!(o.status.success(), "{}", text(&o));
        assert!(text(&o).contains(&format!("shard {k}/3")), "{}", text(&o));
    }
    let m = sweep(&dir, &["merge", "part-3", "part-1", "part-2", "--out", "merged"]);
    assert!(m.status.success(), "{}", text(&m));
    for f in ["sweep.csv", "sweep.json", "sweep.md"] {
        assert!(
            std::fs::read(dir.join("merged").join(f)).unwrap() == std::fs::read(dir.join("whole").join(f)).unwrap(),
            "{f} differs"
        );
    }
    let m = sweep(&dir, &["merge", "part-1", "part-3", "--out", "merged2"]);
    assert_eq!(m.status.code(), Some(2), "{}", text(&m));
    assert!(text(&m).contains("shard 2/3 missing"), "{}", text(&m));
    let json = std::fs::read_to_string(dir.join("whole/sweep.json")).unwrap();
    assert!(json.contains("\"command\": \"dobc sweep --config"), "{json}");
}

#[test]
fn bad_input_and_work_above_the_limit_exit_2_naming_the_flag() {
    let dir = temp_dir("bad");
    let cases: &[(&[&str], &str)] = &[
        (&["pendulum-sat", "--seed", "1"], "--samples"),
        (
            &["pendulum-sat", "--samples", "0", "--seed", "1"],
            "must be a whole number >= 1",
        ),
        (
            &["pendulum-sat", "--samples", "5", "--seed", "1", "--vary", "x0[0]=2..1"],
            "LO must be <= HI",
        ),
        (
            &[
                "pendulum-sat",
                "--samples",
                "5",
                "--seed",
                "1",
                "--vary",
                "plant.nope=0..1",
            ],
            "unknown field `nope`",
        ),
        (
            &[
                "pendulum-sat",
                "--samples",
                "5",
                "--seed",
                "1",
                "--vary",
                "plant.pole_mass=-1..1",
            ],
            "plant.pole_mass",
        ),
        (
            &["pendulum-sat", "--samples", "5", "--seed", "1", "--shard", "3/2"],
            "K must be 1",
        ),
        (
            &["pendulum-sat", "--samples", "2", "--seed", "1", "--shard", "1/3"],
            "more shards than samples",
        ),
        (
            &["pendulum-sat", "--samples", "5", "--seed", "1", "--rank-by", "nope"],
            "--rank-by nope",
        ),
        (
            &[
                "pendulum-sat",
                "--samples",
                "5",
                "--seed",
                "1",
                "--min-success-rate",
                "2",
            ],
            "between 0 and 1",
        ),
        (&["nope", "--samples", "5", "--seed", "1"], "unknown scenario `nope`"),
        (&["pendulum-sat", "--samples", "100000", "--seed", "1"], "--max-steps"),
        (
            &[
                "pendulum-sat",
                "--samples",
                "5",
                "--seed",
                "1",
                "--vary",
                "t_end=1..1e6",
            ],
            "--max-steps",
        ),
        (&["merge", "--out", "x"], "DIR"),
        (&["merge", "nowhere", "--out", "x"], "did not finish"),
    ];
    for (args, says) in cases {
        let out: &[&str] = if args[0] == "merge" { &[] } else { &["--out", "o"] };
        let o = sweep(&dir, &[&args[..], out].concat());
        let t = text(&o);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {t}");
        assert!(t.contains(says), "{args:?}: {t}");
    }
    assert!(!dir.join("o").exists(), "nothing is written for refused input");
    // The step estimate is at the longest end of the ranges.
    let o = sweep(
        &dir,
        &[
            "pendulum-sat",
            "--samples",
            "50",
            "--seed",
            "1",
            "--vary",
            "integrator.dt=1e-6..1e-3",
        ],
    );
    let t = text(&o);
    assert_eq!(o.status.code(), Some(2), "{t}");
    assert!(t.contains("50 samples of up to 30000000 integration steps"), "{t}");
}

#[test]
fn failed_samples_are_results_unless_a_success_rate_is_required() {
    let dir = temp_dir("rate");
    let cfg = short_scenario(&dir, "3.0");
    let cfg = cfg.to_str().unwrap();
    let args = [
        "--config",
        cfg,
        "--samples",
        "8",
        "--seed",
        "5",
        "--vary",
        "x0[0]=1.4..1.5",
        "--vary",
        "x0[1]=1..2",
    ];
    let o = sweep(&dir, &[&args[..], &["--out", "a"]].concat());
    let t = text(&o);
    assert_eq!(o.status.code(), Some(0), "{t}");
    assert!(
        t.contains("0 completed (0.00 %), 8 failed, 0 invalid (lost-control-authority: 8)"),
        "{t}"
    );
    assert!(t.contains("worst: sample ") && t.contains("failed at t = "), "{t}");
    let o = sweep(
        &dir,
        &[&args[..], &["--min-success-rate", "0.5", "--out", "b"]].concat(),
    );
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("below --min-success-rate 0.5"), "{}", text(&o));
    assert!(dir.join("b/sweep.csv").exists(), "the outputs are written all the same");
}

#[test]
fn sigint_discards_the_unfinished_sweep_and_keeps_the_earlier_one() {
    let dir = temp_dir("sigint");
    let cfg = short_scenario(&dir, "0.2");
    let first = sweep(
        &dir,
        &[
            "--config",
            cfg.to_str().unwrap(),
            "--samples",
            "3",
            "--seed",
            "1",
            "--out",
            "s",
        ],
    );
    assert!(first.status.success(), "{}", text(&first));
    let earlier = std::fs::read(dir.join("s/sweep.csv")).unwrap();
    let mut child = dobc()
        .args([
            "sweep",
            "pendulum-sat",
            "--samples",
            "100000",
            "--seed",
            "2",
            "--max-steps",
            "1e10",
            "--out",
            "s",
        ])
        .current_dir(&dir)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // Wait for the staging folder and some rows in it.
    let start = Instant::now();
    loop {
        let busy = std::fs::read_dir(dir.join("s")).unwrap().flatten().any(|e| {
            e.file_name().to_string_lossy().starts_with(".dobc-staging")
                && std::fs::metadata(e.path().join("sweep.csv")).is_ok_and(|m| m.len() > 300)
        });
        if busy {
            break;
        }
        assert!(child.try_wait().unwrap().is_none(), "the sweep ended early");
        assert!(start.elapsed() < Duration::from_secs(120), "no staging folder appeared");
        std::thread::sleep(Duration::from_millis(20));
    }
    let s = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(s.success());
    let out = child.wait_with_output().unwrap();
    let t = text(&out);
    assert_eq!(out.status.code(), Some(130), "{t}");
    assert!(
        t.contains("interrupted by SIGINT") && t.contains("discarded the unfinished output"),
        "{t}"
    );
    assert_eq!(std::fs::read(dir.join("s/sweep.csv")).unwrap(), earlier);
    let hidden: Vec<String> = std::fs::read_dir(dir.join("s"))
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    assert!(hidden.is_empty(), "left behind: {hidden:?}");
}
