//! `compare --controllers`: the sliding-mode variants on pendulum-tracking
//! with the scenario's NDO, and a controller × observer grid.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_scenarios::canonical;
use dobc_study::compare::{CompareOptions, CompareReport, CompareRow, compare};
use std::path::PathBuf;

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dobc-compare-controllers-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn row<'a>(r: &'a CompareReport, controller: &str) -> &'a CompareRow {
    r.rows
        .iter()
        .find(|row| row.controller.as_deref() == Some(controller))
        .unwrap()
}

#[test]
fn controllers_on_pendulum_tracking_with_the_ndo() {
    let out = temp_dir("tracking");
    let names = ["smc-sign", "smc-sat", "smc-tanh", "sta", "ntsm", "ism"];
    let r = compare(&CompareOptions {
        scenario: canonical("pendulum-tracking").unwrap(),
        observers: Vec::new(),
        controllers: names.iter().map(|s| s.to_string()).collect(),
        out: out.clone(),
    })
    .unwrap();
    for c in names {
        assert!(out.join(format!("pendulum-tracking-{c}.csv")).is_file(), "{c}");
    }
    for f in ["compare.md", "compare.json", "compare-e.svg", "compare-u.svg"] {
        assert!(out.join(f).is_file(), "{f}");
    }
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("compare.json")).unwrap()).unwrap();
    assert_eq!(json["scenario"], "pendulum-tracking");
    for (i, c) in names.iter().enumerate() {
        let j = &json["rows"][i];
        assert_eq!(j["controller"], *c);
        assert_eq!(j["observer"], "scenario");
        for key in ["reach_time", "iae", "tv_u", "max_abs_u", "final_abs_e"] {
            assert!(j.get(key).is_some(), "{c}: no {key}");
        }
    }
    for row in &r.rows {
        assert!(matches!(row.outcome, dobc_study::Outcome::Completed), "{row:?}");
    }
    let (sign, sat, sta, ism) = (row(&r, "smc-sign"), row(&r, "smc-sat"), row(&r, "sta"), row(&r, "ism"));
    // Super-twisting + NDO against sat and sign, as docs/controllers.md states them:
    // IAE about 125× below sat's (measured 125.17), TV(u) 136× below the
    // sign law's (135.91), final |e| 6.5e-8 against sat's 2.5e-3 (6.454e-8,
    // 2.470e-3). The runs are bit-reproducible, so a figure moves only when
    // the code does; each bound is the stated figure widened by 0.5 % for a
    // change of integration-error size (RK4, h = 1e-3), and the final
    // errors by their stated digits.
    let within = |v: f64, stated: f64| (v / stated - 1.0).abs() <= 5e-3;
    assert!(within(sat.iae / sta.iae, 125.0), "IAE sat/sta = {}", sat.iae / sta.iae);
    assert!(
        within(sign.tv_u / sta.tv_u, 136.0),
        "TV(u) sign/sta = {}",
        sign.tv_u / sta.tv_u
    );
    assert!(sta.final_abs_e <= 6.5e-8, "final |e| sta {:e}", sta.final_abs_e);
    assert!(
        (2.4e-3..=2.5e-3).contains(&sat.final_abs_e),
        "final |e| sat {:e}",
        sat.final_abs_e
    );
    // The integral surface starts on sigma = 0.
    assert_eq!(ism.reach_time, Some(0.0));
    // The linear surface starts off it (sigma(0) = -0.1) and reaches it.
    assert!(sign.reach_time.is_some_and(|t| t > 0.0), "{:?}", sign.reach_time);
    let md = std::fs::read_to_string(out.join("compare.md")).unwrap();
    assert!(md.contains("## Controllers") && md.contains("| sta |"), "{md}");
}

#[test]
fn controllers_and_observers_make_a_grid() {
    let out = temp_dir("grid");
    let r = compare(&CompareOptions {
        scenario: dobc_scenarios::ScenarioSpec {
            t_end: 2.0,
            ..canonical("pendulum-tracking").unwrap()
        },
        observers: vec!["ndo".into(), "none".into()],
        controllers: vec!["sta".into(), "ism".into()],
        out: out.clone(),
    })
    .unwrap();
    assert_eq!(r.rows.len(), 4);
    for stem in ["sta-ndo", "sta-none", "ism-ndo", "ism-none"] {
        assert!(out.join(format!("pendulum-tracking-{stem}.csv")).is_file(), "{stem}");
    }
    let bad = compare(&CompareOptions {
        scenario: canonical("pendulum-tracking").unwrap(),
        observers: Vec::new(),
        controllers: vec!["h-infinity".into()],
        out,
    })
    .unwrap_err();
    assert!(
        bad.to_string().contains("h-infinity") && bad.to_string().contains("smc-sign"),
        "{bad}"
    );
}
