//! `reproduce`: figures are valid PNG and SVG files, the metrics mean what
//! their documentation says, and a short run writes every file.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_figures::style;
use dobc_io::RowSink;
use dobc_reproduce::checks::Verdict;
use dobc_reproduce::{FIGURES, FigureStatus, Options, Outcome, figures, reproduce};
use dobc_scenarios::{CANONICAL_NAMES, ControllerSpec, ScenarioSpec, canonical};
use dobc_study::MetricsSink;
use std::collections::HashMap;
use std::path::PathBuf;

fn temp_dir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dobc-reproduce-test-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn assert_png(path: &std::path::Path) {
    let bytes = std::fs::read(path).unwrap();
    assert!(bytes.len() > 1000, "{}: {} bytes", path.display(), bytes.len());
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}: not a PNG", path.display());
    // IHDR: width and height, big-endian, after the 8-byte magic and the chunk header.
    assert_eq!(&bytes[12..16], b"IHDR");
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    let size = |px: f64| (px * style::PNG_SCALE).round() as u32;
    assert_eq!((w, h), (size(style::WIDTH), size(style::HEIGHT)));
}

fn assert_pdf(path: &std::path::Path) {
    let bytes = std::fs::read(path).unwrap();
    assert!(bytes.starts_with(b"%PDF-"), "{}: not a PDF", path.display());
    assert!(
        bytes.trim_ascii_end().ends_with(b"%%EOF"),
        "{}: truncated",
        path.display()
    );
    // One page of the figure's size (px at 96 dpi, in pt), the text as the
    // bundled face's outlines: no font for a viewer to substitute.
    let text = String::from_utf8_lossy(&bytes);
    let (w, h) = (style::WIDTH * 0.75, style::HEIGHT * 0.75);
    assert!(
        text.contains(&format!("/MediaBox [0 0 {w} {h}]")),
        "{}: page size",
        path.display()
    );
    assert!(!text.contains("/Font"), "{}: text left to a font", path.display());
}

fn assert_svg(path: &std::path::Path) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(
        text.contains("<svg") && text.trim_end().ends_with("</svg>"),
        "{}",
        path.display()
    );
    assert!(text.contains("<path"), "{}: no curve", path.display());
    // The text is drawn in the bundled face's own outlines: no viewer
    // substitutes another font.
    assert!(
        !text.contains("<text"),
        "{}: text left to the viewer's fonts",
        path.display()
    );
}

#[test]
fn one_figure_renders_to_valid_png_and_svg() {
    let spec = ScenarioSpec {
        t_end: 2.0,
        ..canonical("pendulum-sat").unwrap()
    };
    let mut trace = figures::trace_for(&spec);
    dobc_scenarios::run(&spec, 1, &mut trace).unwrap();
    let traces = HashMap::from([(spec.name.clone(), trace)]);
    let fig = FIGURES.iter().find(|f| f.paper_figure == Some(5)).unwrap();
    let dir = temp_dir("figure");
    let [svg, png, pdf] = dobc_study::render(fig, &traces, &dir).unwrap();
    assert_png(&png);
    assert_svg(&svg);
    assert_pdf(&pdf);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains(&format!("<title>{}</title>", fig.caption)),
        "caption missing"
    );
}

#[test]
fn a_figure_without_its_record_is_an_error_not_a_panic() {
    let fig = FIGURES.iter().find(|f| f.paper_figure == Some(5)).unwrap();
    let err = dobc_study::render(fig, &HashMap::new(), &temp_dir("missing")).unwrap_err();
    assert!(err.contains("pendulum-sat"), "{err}");
}

/// Rows of a synthetic run: x1 = e^{−t}, x2 = 0, u = (−1)^k, d = 1, d̂ = 1 − e^{−t}.
fn synthetic() -> dobc_study::Metrics {
    let mut m = MetricsSink::new();
    let names: Vec<String> = ["t", "x1", "x2", "x1_ref", "x2_ref", "u", "d", "d_hat", "sigma"]
        .map(String::from)
        .to_vec();
    m.columns(&names).unwrap();
    for k in 0..=10_000 {
        let t = k as f64 * 1e-3;
        let u = if k % 2 == 0 { 1.0 } else { -1.0 };
        let e = (-t).exp();
        m.row(&[
            Some(t),
            Some(e),
            Some(0.0),
            Some(0.0),
            Some(0.0),
            Some(u),
            Some(1.0),
            Some(1.0 - e),
            None,
        ])
        .unwrap();
    }
    m.metrics()
}

#[test]
fn metrics_follow_their_definitions() {
    let m = synthetic();
    assert_eq!(m.rows, 10_001);
    // ‖ē‖ = e^{−t} ≤ 0.02 from t = ln 50 = 3.912… on: the first step after it.
    let ts = m.settling_time.unwrap();
    assert!((ts - 3.913).abs() < 1e-9, "{ts}");
    // IAE = ∫₀¹⁰ e^{−t} dt, ISE = ∫₀¹⁰ e^{−2t} dt (trapezoid error O(h²)).
    assert!((m.iae - (1.0 - (-10.0f64).exp())).abs() < 1e-6, "{}", m.iae);
    assert!((m.ise - 0.5 * (1.0 - (-20.0f64).exp())).abs() < 1e-6, "{}", m.ise);
    // u alternates ±1: every step changes u by 2.
    assert_eq!(m.total_variation_u, 2.0 * 10_000.0);
    assert_eq!((m.max_abs_u, m.min_u, m.max_u), (1.0, -1.0, 1.0));
    // d̃ = e^{−t}: max over t ≥ 5 is e^{−5}, its RMS over t > 5 is that of e^{−t}.
    assert!((m.max_abs_d_tilde_late.unwrap() - (-5.0f64).exp()).abs() < 1e-12);
    let rms = ((0.5 * ((-10.0f64).exp() - (-20.0f64).exp())) / 5.0).sqrt();
    // A mean over 5000 steps against the integral: O(h) relative difference.
    assert!(
        (m.rms_d_tilde_late.unwrap() - rms).abs() < 2e-3 * rms,
        "{:?} vs {rms}",
        m.rms_d_tilde_late
    );
    assert_eq!(m.initial_abs_d_tilde, Some(1.0));
    assert!((m.final_abs_e - (-10.0f64).exp()).abs() < 1e-15);
    assert_eq!(m.state_ranges[1], [0.0, 0.0]);
}

#[test]
fn a_run_that_leaves_the_band_at_the_end_has_not_settled() {
    let mut m = MetricsSink::new();
    let names: Vec<String> = ["t", "x1", "x1_ref", "u", "d", "d_hat", "sigma"]
        .map(String::from)
        .to_vec();
    m.columns(&names).unwrap();
    for (t, x) in [(0.0, 1.0), (1.0, 0.01), (2.0, 0.5)] {
        m.row(&[Some(t), Some(x), Some(0.0), Some(0.0), Some(0.0), None, None])
            .unwrap();
    }
    let m = m.metrics();
    assert_eq!(m.settling_time, None);
    assert_eq!(m.rms_d_tilde_late, None, "no observer, no d̃");
}

#[test]
fn short_reproduce_writes_every_file_and_skips_only_unregistered_scenarios() {
    let dir = temp_dir("short");
    let report = reproduce(&Options {
        t_end: Some(0.3),
        ..Options::new(&dir)
    })
    .unwrap();
    assert_eq!(report.t_end_override, Some(0.3));
    assert_eq!(report.scenarios.len(), CANONICAL_NAMES.len());
    for s in &report.scenarios {
        let text = std::fs::read_to_string(dir.join(&s.csv)).unwrap();
        assert_eq!(text.lines().count(), 1 + 301, "{}", s.name);
    }
    assert_eq!(report.figures.len(), FIGURES.len());
    for (f, spec) in report.figures.iter().zip(FIGURES) {
        let registered = spec.scenarios().iter().all(|s| CANONICAL_NAMES.contains(s));
        match &f.status {
            FigureStatus::Rendered { svg, png, pdf } => {
                assert!(registered);
                assert_png(&dir.join(png));
                assert_svg(&dir.join(svg));
                assert_pdf(&dir.join(pdf));
            }
            FigureStatus::Skipped { reason } => {
                assert!(!registered, "{}", f.file);
                assert!(reason.contains("not available"), "{reason}");
            }
            FigureStatus::Failed { error } => panic!("{}: {error}", f.file),
        }
    }
    assert!(report.all_figures_drawn);
    let md = std::fs::read_to_string(dir.join("summary.md")).unwrap();
    assert!(md.contains("| pendulum-sat |") && md.contains("not meaningful"), "{md}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(json["scenarios"].as_array().unwrap().len(), CANONICAL_NAMES.len());
}

#[test]
fn full_reproduce_passes_every_range_check_reports_the_fig1_claim_and_is_deterministic() {
    let (a, b) = (temp_dir("full-a"), temp_dir("full-b"));
    let report = reproduce(&Options::new(&a)).unwrap();
    let failing: Vec<String> = report
        .scenarios
        .iter()
        .flat_map(|s| {
            s.checks
                .iter()
                .filter(|c| c.fails())
                .map(move |c| format!("{}: {} = {:?}", s.name, c.quantity, c.value))
        })
        .collect();
    assert!(
        report.all_checks_pass,
        "failing: {failing:?}\n{}",
        dobc_reproduce::markdown(&report)
    );
    // The expected failure is a result: the pole fell, and that passes.
    let fall = report
        .scenarios
        .iter()
        .find(|s| s.name == "pendulum-constant-disturbance-no-ndo")
        .unwrap();
    match &fall.outcome {
        Outcome::Failed {
            lost_authority_at_x1: Some(x1),
            ..
        } => assert!((x1.abs() - std::f64::consts::FRAC_PI_2).abs() < 1e-2, "{x1}"),
        other => panic!("{other:?}"),
    }
    assert!(fall.pass);
    // The paper's Fig. 1 claim (the observer improves the steady error) is
    // contradicted by our runs, and the headline says so, beside the claims
    // the validation refutes (method §12): Theorem 2 as printed, and
    // Example 1 from the printed x(0).
    assert_eq!(report.not_reproduced.len(), 3, "{:?}", report.not_reproduced);
    assert!(
        report.not_reproduced[0].contains("Fig. 1"),
        "{:?}",
        report.not_reproduced
    );
    assert!(
        report.not_reproduced[1].starts_with("Theorem 2 as printed"),
        "{:?}",
        report.not_reproduced
    );
    assert!(
        report.not_reproduced[2].starts_with("Example 1 from the printed x(0)"),
        "{:?}",
        report.not_reproduced
    );
    let md = dobc_reproduce::markdown(&report);
    assert!(md.contains("3 of the paper's claims are not reproduced"), "{md}");
    // "runs to t_end" is shown as info, not counted; the stress run's
    // outcome (the pole falls) is its claim, and counted.
    assert!(
        md.contains("| pendulum-sign | run outcome | runs to t_end | completes | completed | info |"),
        "{md}"
    );
    assert!(md.contains("| pendulum-sign | 1 | completed |"), "{md}");
    let sign = md.lines().find(|l| l.starts_with("| pendulum-sign | 1 |")).unwrap();
    assert!(sign.ends_with("| 4/4 pass, 1 info |"), "{sign}");
    let fall_row = md
        .lines()
        .find(|l| l.starts_with("| pendulum-constant-disturbance-no-ndo | beyond |"))
        .unwrap();
    assert!(fall_row.ends_with("| 1/1 pass |"), "{fall_row}");
    // The gyro's chaos is its largest Lyapunov exponent, beyond three
    // standard errors, not "outside the band at the end".
    let chaos = md
        .lines()
        .find(|l| l.starts_with("| gyro-open-loop | largest Lyapunov exponent λ_max (1/s)"))
        .unwrap();
    assert!(chaos.contains("| ≥ 3 SE = ") && chaos.ends_with("| pass |"), "{chaos}");
    assert!(!md.contains("never settles"), "{md}");
    // Info rows are shown as info, outside the pass count.
    let adaptive = report.scenarios.iter().find(|s| s.name == "pendulum-adaptive").unwrap();
    assert!(adaptive.checks.iter().any(|c| c.verdict == Verdict::Info));
    assert!(
        md.contains("| pendulum-adaptive |") && md.contains("4/4 pass, 1 info"),
        "{md}"
    );
    // Same inputs, same bytes (the scenarios run in parallel).
    reproduce(&Options::new(&b)).unwrap();
    for name in [
        "summary.json",
        "summary.md",
        "pendulum-sign.csv",
        "fig01-pendulum-sign-states.svg",
        "fig01-pendulum-sign-states.png",
        "fig01-pendulum-sign-states.pdf",
    ] {
        assert_eq!(
            std::fs::read(a.join(name)).unwrap(),
            std::fs::read(b.join(name)).unwrap(),
            "{name}"
        );
    }
}

/// The no-observer stress scenario, changed by `edit`, run for 5 s alone.
fn stress_variant(tag: &str, edit: impl FnOnce(&mut ScenarioSpec)) -> dobc_reproduce::ScenarioReport {
    let mut spec = canonical("pendulum-constant-disturbance-no-ndo").unwrap();
    edit(&mut spec);
    let report = reproduce(&Options {
        t_end: Some(5.0),
        scenarios: vec![spec],
        ..Options::new(temp_dir(tag))
    })
    .unwrap();
    assert!(
        !report.all_checks_pass,
        "{tag}: an unexpected outcome must fail reproduce"
    );
    report.scenarios.into_iter().next().unwrap()
}

#[test]
fn the_expected_failure_fails_when_the_pole_does_not_fall() {
    // η = 2 > d = 1.5: the switching gain alone rejects d, the run completes.
    let completes = stress_variant("completes", |s| {
        if let ControllerSpec::Smc { eta, .. } = &mut s.controller {
            *eta = 2.0;
        }
    });
    assert_eq!(completes.outcome, Outcome::Completed);
    assert!(!completes.outcome_as_expected && !completes.pass);
    // A threshold of 1.3 on |cᵀg1| = 1.364 cos x1 stops the run at
    // x1 ≈ 0.31 rad: an error, but not the pole falling.
    let early = stress_variant("early", |s| {
        if let ControllerSpec::Smc { min_gain, .. } = &mut s.controller {
            *min_gain = 1.3;
        }
    });
    match &early.outcome {
        Outcome::Failed {
            lost_authority_at_x1: Some(x1),
            ..
        } => assert!(x1.abs() < 0.5, "{x1}"),
        other => panic!("{other:?}"),
    }
    assert!(!early.outcome_as_expected && !early.pass);
}
