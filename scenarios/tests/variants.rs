//! The variant scenarios (method §10): every controller kind and switching
//! kind in a scenario file, checked with key and line, and what each
//! variant run shows.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;
use common::Rows;

use dobc_scenarios::{ControllerSpec, ScenarioSpec, SwitchingSpec, VARIANT_NAMES, canonical, from_toml, run, to_toml};

fn line_containing(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

fn total_variation(u: &[f64]) -> f64 {
    u.windows(2).map(|w| (w[1] - w[0]).abs()).sum()
}

/// The final |x − x_d| each variant reaches at t = 30 s (RK4, h = 10⁻³),
/// with where its bound comes from. Measured: sta 8.190e-7, sta without
/// NDO 1.026e-6, ntsm 1.228e-5, ism 8.0e-20, arm-tracking 4.41e-3.
/// - super-twisting (k2 = 4): a second-order sliding mode discretised with
///   step h keeps σ within O(h²) (Levant 2003); k2 h² = 4e-6 bounds it, and
///   e follows σ through ė = −e + σ (c = [1, 1]) with gain 1.
/// - ntsm (sign law): a first-order sliding mode, band O(h); the measured
///   1.228e-5 with a 25 % margin for integration-error changes: 1.6e-5.
/// - ism: σ starts at 0 and d̃ decays as e^{−t}, so the error decays to
///   rounding (8.0e-20); 1e-15 is far above that and far below any
///   residue a broken compensation would leave.
/// - arm-tracking (measured 4.41e-3): inside the boundary layer σ follows
///   the NDO's steady d̃ (amplitude 50·2/√404 = 4.975) through
///   1/(s + a), a = η/φ + κ/λ = 300.0125 (method §6.1), so |σ| ≤
///   4.975/300.01 = 0.01658; e = σ/(s + 2)² has
///   gain 1/8 at ω = 2, ė and ë 2/8 and 4/8, so ‖(e, ė, ë)‖ ≤
///   √21 · 0.01658/8 = 9.5e-3.
const VARIANT_FINAL_ERROR_BOUNDS: [(&str, f64); 5] = [
    ("pendulum-tracking-sta", 4e-6),
    ("pendulum-tracking-sta-no-ndo", 4e-6),
    ("pendulum-ntsm", 1.6e-5),
    ("pendulum-ism", 1e-15),
    ("arm-tracking", 9.5e-3),
];

#[test]
fn every_variant_runs_to_the_end() {
    assert_eq!(VARIANT_NAMES.len(), VARIANT_FINAL_ERROR_BOUNDS.len());
    for (name, bound) in VARIANT_FINAL_ERROR_BOUNDS {
        assert!(VARIANT_NAMES.contains(&name), "{name}");
        common::assert_final_error_within(name, &canonical(name).unwrap(), bound);
    }
}

#[test]
fn the_integral_surface_starts_and_stays_on_sigma_zero() {
    let mut rows = Rows::default();
    run(&canonical("pendulum-ism").unwrap(), 1, &mut rows).unwrap();
    let sigma = rows.column("sigma");
    assert_eq!(sigma[0], 0.0);
    let band = sigma.iter().fold(0.0_f64, |m, s| m.max(s.abs()));
    assert!(band < 1e-13, "max |sigma| = {band:e}");
}

#[test]
fn super_twisting_removes_the_chattering_of_the_sign_law() {
    let sta = canonical("pendulum-tracking-sta").unwrap();
    let sign = ScenarioSpec {
        controller: ControllerSpec::Smc {
            c: vec![1.0, 1.0],
            eta: 1.0,
            kappa: 0.25,
            switching: SwitchingSpec::Sign,
            min_gain: 1e-2,
        },
        ..sta.clone()
    };
    let (mut a, mut b) = (Rows::default(), Rows::default());
    run(&sta, 1, &mut a).unwrap();
    run(&sign, 1, &mut b).unwrap();
    let (tv_sta, tv_sign) = (total_variation(&a.column("u")), total_variation(&b.column("u")));
    assert!(10.0 * tv_sta < tv_sign, "TV(u): sta {tv_sta}, sign {tv_sign}");
    // The integrator v is recorded.
    assert_eq!(a.names.last().map(String::as_str), Some("sta_v"));
}

#[test]
fn new_kinds_are_checked_with_key_and_line() {
    // (scenario, replace, with, expected key, line that holds it)
    let cases = [
        ("pendulum-ntsm", "p = 5", "p = 4", "controller.p", "p = 4"),
        // p/q = 5/9 < 1: reported at p (the bound names q).
        ("pendulum-ntsm", "q = 3", "q = 9", "controller.p", "p = 5"),
        (
            "pendulum-ntsm",
            "beta = 2.0",
            "beta = -2.0",
            "controller.beta",
            "beta = -2.0",
        ),
        (
            "pendulum-ism",
            "nominal_gains = [4.0, 4.0]",
            "nominal_gains = [4.0, 0.0]",
            "controller.nominal_gains[1]",
            "nominal_gains = ",
        ),
        (
            "pendulum-ism",
            "nominal_gains = [4.0, 4.0]",
            "nominal_gains = [4.0]",
            "controller.nominal_gains",
            "nominal_gains = ",
        ),
        (
            "pendulum-tracking-sta",
            "k2 = 4.0",
            "k2 = -4.0",
            "controller.k2",
            "k2 = -4.0",
        ),
        (
            "pendulum-tracking-sta",
            "k1 = 3.0",
            "k1 = 0.0",
            "controller.k1",
            "k1 = 0.0",
        ),
    ];
    for (name, from, to, key, holder) in cases {
        let text = to_toml(&canonical(name).unwrap()).unwrap();
        assert!(text.contains(from), "{name}: no `{from}` in\n{text}");
        let bad = text.replace(from, to);
        let err = from_toml(&bad).unwrap_err();
        assert_eq!(err.key.as_deref(), Some(key), "{name}: {err}");
        let line = line_containing(&bad, holder);
        assert_eq!(err.line, Some(line), "{name}: {err}");
    }
    // The switching kinds (on the dump without its comments, so that the
    // section can be replaced whole).
    let text: String = to_toml(&canonical("pendulum-sat").unwrap())
        .unwrap()
        .lines()
        .map(|l| format!("{}\n", l.split("  #").next().unwrap_or(l)))
        .collect();
    let section = "[controller.switching]\nkind = \"saturation\"\nphi = 0.05";
    assert!(text.contains(section), "{text}");
    for (kind, key) in [
        ("kind = \"tanh\"\nphi = 0.0", "controller.switching.phi"),
        ("kind = \"power-rate\"\nalpha = 1.5", "controller.switching.alpha"),
        ("kind = \"exponential\"\nk = -1.0", "controller.switching.k"),
        (
            "kind = \"exponential\"\nk = 2.0\nphi = -0.1",
            "controller.switching.phi",
        ),
    ] {
        let bad = text.replace(section, &format!("[controller.switching]\n{kind}"));
        let err = from_toml(&bad).unwrap_err();
        assert_eq!(err.key.as_deref(), Some(key), "{kind}: {err}");
        let field = kind.lines().last().unwrap();
        let line = bad.lines().position(|l| l == field).unwrap() + 1;
        assert_eq!(err.line, Some(line), "{kind}: {err}");
    }
    // Good values load and run.
    for kind in [
        "kind = \"tanh\"\nphi = 0.05",
        "kind = \"power-rate\"\nalpha = 0.5",
        "kind = \"exponential\"\nk = 2.0",
    ] {
        let spec = from_toml(&text.replace(section, &format!("[controller.switching]\n{kind}"))).unwrap();
        let short = ScenarioSpec { t_end: 1.0, ..spec };
        run(&short, 1, &mut Rows::default()).unwrap();
    }
    // An unknown kind (`twisting` is one since issue 23).
    let bad = text.replace("kind = \"smc\"", "kind = \"twirling\"");
    let err = from_toml(&bad).unwrap_err();
    assert!(err.message.contains("twirling"), "{err}");
    assert_eq!(err.line, Some(line_containing(&bad, "twirling")), "{err}");
}
