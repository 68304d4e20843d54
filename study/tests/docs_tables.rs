//! The observer table of docs/observers.md and the controller table of
//! docs/controllers.md are what `dobc compare` measures: each page's block
//! between its `<!-- … table: -->` markers is the study's own renderer
//! ([`runs_table`] without the machine-dependent ns/step column,
//! [`controllers_table`]) applied to a fresh run, and the figures quoted in
//! the prose around the tables are checked here at their stated precision.
//!
//! Regenerate the blocks with
//! `DOBC_REGENERATE_DOCS=1 cargo test -p dobc-study --test docs_tables`.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_scenarios::canonical;
use dobc_study::compare::{CompareOptions, CompareReport, CompareRow, compare, controllers_table, runs_table};
use std::path::PathBuf;

fn page_path(page: &str) -> PathBuf {
    PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/../docs")).join(page)
}

/// The generated block of `page` between `<!-- NAME table:` … `-->` and
/// `<!-- end of NAME table -->`, as (text before it, block, text after it).
fn block(page: &str, name: &str) -> (String, String, String) {
    let text = std::fs::read_to_string(page_path(page)).unwrap();
    let start = text.find(&format!("<!-- {name} table:")).unwrap();
    let body_start = start + text[start..].find('\n').unwrap() + 1;
    let end = body_start
        + text[body_start..]
            .find(&format!("<!-- end of {name} table -->"))
            .unwrap();
    (
        text[..body_start].to_string(),
        text[body_start..end].to_string(),
        text[end..].to_string(),
    )
}

/// Asserts that `page`'s block `name` is `generated`, or rewrites it when
/// `DOBC_REGENERATE_DOCS` is set.
fn assert_block(page: &str, name: &str, generated: &str) {
    let (before, current, after) = block(page, name);
    if std::env::var_os("DOBC_REGENERATE_DOCS").is_some() {
        std::fs::write(page_path(page), format!("{before}{generated}{after}")).unwrap();
        return;
    }
    assert_eq!(
        current, generated,
        "docs/{page}'s {name} table is not what the study measures; regenerate with \
         `DOBC_REGENERATE_DOCS=1 cargo test -p dobc-study --test docs_tables`"
    );
}

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dobc-docs-tables-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(scenario: &str, observers: &[&str], controllers: &[&str], tag: &str) -> CompareReport {
    let out = temp_dir(tag);
    let r = compare(&CompareOptions {
        scenario: canonical(scenario).unwrap(),
        observers: observers.iter().map(|s| s.to_string()).collect(),
        controllers: controllers.iter().map(|s| s.to_string()).collect(),
        out: out.clone(),
    })
    .unwrap();
    let _ = std::fs::remove_dir_all(&out);
    r
}

/// `value` shown to the stated figure's digits: `stated` is the page's text,
/// and the value rounded to as many significant digits (or decimals, for a
/// figure with a decimal point and a leading zero) must print as it.
fn shown_as(value: f64, stated: &str) {
    let printed = if let Some((mantissa, _)) = stated.split_once('e') {
        let digits = mantissa.split_once('.').map_or(0, |(_, f)| f.len());
        format!("{value:.digits$e}")
    } else {
        let digits = stated.split_once('.').map_or(0, |(_, f)| f.len());
        format!("{value:.digits$}")
    };
    assert_eq!(printed, stated, "measured {value:e}, the page says {stated}");
}

/// Asserts that `page` states `phrase` (whitespace runs made one space), so
/// that a changed figure on the page fails the test that checks it.
fn states(page: &str, phrase: &str) {
    let text = std::fs::read_to_string(page_path(page)).unwrap();
    let text = text.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(text.contains(phrase), "docs/{page} no longer says \"{phrase}\"");
}

fn by_observer<'a>(r: &'a CompareReport, observer: &str) -> &'a CompareRow {
    r.rows.iter().find(|row| row.observer == observer).unwrap()
}

fn by_controller<'a>(r: &'a CompareReport, controller: &str) -> &'a CompareRow {
    r.rows
        .iter()
        .find(|row| row.controller.as_deref() == Some(controller))
        .unwrap()
}

#[test]
fn observers_page_table_is_measured() {
    let r = run(
        "pendulum-tracking",
        &["ndo", "eso", "harmonic", "ho-ndo", "sto", "ude"],
        &[],
        "observers",
    );
    assert_block("observers.md", "observer", &runs_table(&r.rows, false));
    // "What linear theory predicts, and what the runs give": the measured
    // figures, at the digits the page states them.
    let ndo = by_observer(&r, "ndo").rms_d_tilde.unwrap();
    shown_as(ndo, "0.1896");
    shown_as(by_observer(&r, "eso").rms_d_tilde.unwrap() / ndo, "1.2654");
    shown_as(by_observer(&r, "harmonic").rms_d_tilde.unwrap(), "8.9288e-4");
    shown_as(ndo / by_observer(&r, "harmonic").rms_d_tilde.unwrap(), "212");
    // Linear theory (NDO: d̃/D = s/(s + λ); ESO over NDO: |s + 2|/|s + 1|
    // at s = 2j), at the page's digits.
    let ndo_amplitude = 0.3 * 2.0 / 5f64.sqrt();
    shown_as(ndo_amplitude, "0.268");
    shown_as(ndo_amplitude / 2f64.sqrt(), "0.1897");
    shown_as((8f64 / 5.0).sqrt(), "1.2649");
    states("observers.md", "= 0.268 in amplitude, RMS 0.1897; measured 0.1896.");
    states("observers.md", "at s = 2j = 1.2649");
    states("observers.md", "measured ratio 1.2654.");
    states("observers.md", "8.9288e-4 measured, 212× below the NDO.");
}

#[test]
fn gyro_figures_of_the_observers_page_are_measured() {
    // docs/observers.md: max |x1 − 0.2| for t ≥ 10 s on gyro-adaptive is
    // 0.01434 with the NDO and 9.33e-6 with the harmonic observer, 1537×.
    let r = run("gyro-adaptive", &["ndo", "harmonic"], &[], "gyro");
    let ndo = by_observer(&r, "ndo").max_abs_e_late.unwrap();
    let harmonic = by_observer(&r, "harmonic").max_abs_e_late.unwrap();
    shown_as(ndo, "0.01434");
    shown_as(harmonic, "9.33e-6");
    shown_as(ndo / harmonic, "1537");
    states(
        "observers.md",
        "0.01434 with the NDO (Fig. 11) and 9.33e-6 with the harmonic observer (poles −10, −20, −30): 1537× smaller",
    );
}

#[test]
fn families_table_is_measured() {
    let r = run(
        "pendulum-tracking",
        &[],
        &["smc-sat", "sta", "twisting", "qc-smc", "fixed-time", "pid", "lqr"],
        "families",
    );
    assert_block("controllers.md", "families", &controllers_table(&r.rows));
}

#[test]
fn controllers_page_table_is_measured() {
    let r = run(
        "pendulum-tracking",
        &[],
        &["smc-sign", "smc-sat", "smc-tanh", "sta", "ntsm", "ism"],
        "controllers",
    );
    assert_block("controllers.md", "controller", &controllers_table(&r.rows));
    // The prose under the table, at its stated digits.
    let (sign, sat, sta) = (
        by_controller(&r, "smc-sign"),
        by_controller(&r, "smc-sat"),
        by_controller(&r, "sta"),
    );
    shown_as(sta.iae, "9.5e-4");
    shown_as(sat.iae, "0.119");
    shown_as(sta.final_abs_e, "6.5e-8");
    shown_as(sat.final_abs_e, "2.5e-3");
    shown_as(sign.tv_u / sta.tv_u, "136");
    shown_as(sta.tv_u, "52.6");
    shown_as(sign.tv_u, "7151");
    shown_as(sat.tv_u, "25");
    states(
        "controllers.md",
        "IAE 9.5e-4 against 0.119, final |e| 6.5e-8 against 2.5e-3,",
    );
    states(
        "controllers.md",
        "136× below the sign law's (52.6 against 7151) and about twice sat's (u must follow the sinusoidal \
         reference and disturbance: sat's 25 is",
    );
}
