//! The controller kinds of the sliding-mode families and the baselines
//! (method §10.2, §10.6–§10.8): `twisting`, `qc-smc`, `fixed-time`, `pid`
//! and `lqr` in scenario files (a round trip, bad values named with key and
//! line) and their `dobc compare` design rules run on pendulum-tracking.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

mod common;
use common::assert_final_error_within;

use dobc_scenarios::{
    CONTROLLER_KINDS, ControllerSpec, ObserverDesign, ScenarioSpec, canonical, controller_kind, from_toml, to_toml,
};

const KINDS: [&str; 5] = ["twisting", "qc-smc", "fixed-time", "pid", "lqr"];

/// pendulum-tracking with the design rule of the compare variant `name`.
fn designed(name: &str) -> ScenarioSpec {
    let base = canonical("pendulum-tracking").unwrap();
    let variant = CONTROLLER_KINDS
        .iter()
        .flat_map(|k| k.variants)
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no compare variant {name}"));
    let mut spec = base.clone();
    (variant.design)(&mut spec, &ObserverDesign::of(&base)).unwrap();
    spec
}

fn line_containing(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn every_kind_round_trips_through_toml_with_its_kind_name() {
    let mut specs: Vec<ScenarioSpec> = KINDS.iter().map(|k| designed(k)).collect();
    specs.push(pid_with_limit());
    for spec in specs {
        let text = to_toml(&spec).unwrap();
        let kind = text
            .lines()
            .skip_while(|l| *l != "[controller]")
            .find_map(|l| l.strip_prefix("kind = \""))
            .and_then(|rest| rest.split('"').next())
            .unwrap();
        assert!(controller_kind(kind).is_some(), "{kind}");
        assert!(KINDS.contains(&kind), "{kind}");
        assert_eq!(from_toml(&text).unwrap(), spec, "{kind}");
    }
    // The PID's optional keys, written when given.
    let text = to_toml(&pid_with_limit()).unwrap();
    assert!(
        text.contains("u_max = 20.0") && text.contains("tracking_time = 0.1"),
        "{text}"
    );
}

/// The pid rule's spec with an actuator limit and anti-windup.
fn pid_with_limit() -> ScenarioSpec {
    let mut spec = designed("pid");
    let ControllerSpec::Pid {
        u_max, tracking_time, ..
    } = &mut spec.controller
    else {
        panic!("the pid rule writes a pid")
    };
    *u_max = Some(20.0);
    *tracking_time = Some(0.1);
    spec
}

#[test]
fn a_bad_value_of_each_kind_is_refused_naming_its_key_and_line() {
    // (kind, the line as written, the bad line, the key named)
    let cases = [
        ("twisting", "r2 = 1.0", "r2 = -1.0", "controller.r2"),
        ("twisting", "r1 = 2.0", "r1 = 0.5", "controller.r1"),
        ("qc-smc", "alpha = 10.0", "alpha = 0.0", "controller.alpha"),
        (
            "fixed-time",
            "low_power = 0.75",
            "low_power = 0.25",
            "controller.low_power",
        ),
        (
            "fixed-time",
            "high_power = 1.25",
            "high_power = 1.0",
            "controller.high_power",
        ),
        ("fixed-time", "low_gain = 2.0", "low_gain = -2.0", "controller.low_gain"),
        (
            "lqr",
            "input_weight = 1.0",
            "input_weight = 0.0",
            "controller.input_weight",
        ),
        (
            "lqr",
            "state_weights = [1.0, 2.0]",
            "state_weights = [1.0, -2.0]",
            "controller.state_weights[1]",
        ),
    ];
    for (kind, good, bad_line, key) in cases {
        let text = to_toml(&designed(kind)).unwrap();
        assert!(text.contains(good), "{kind}: {good} not in\n{text}");
        let bad = text.replacen(good, bad_line, 1);
        let err = from_toml(&bad).unwrap_err();
        assert_eq!(err.key.as_deref(), Some(key), "{kind}: {err}");
        assert_eq!(err.line, Some(line_containing(&bad, bad_line)), "{kind}: {err}");
    }
    // The PID (its gains are not round numbers): a negative gain, and an
    // anti-windup time without a limit.
    let text = to_toml(&designed("pid")).unwrap();
    let ki_line = text.lines().find(|l| l.starts_with("ki = ")).unwrap();
    let bad = text.replacen(ki_line, "ki = -1.0", 1);
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("controller.ki"), "{err}");
    let bad = text.replacen(ki_line, &format!("{ki_line}\ntracking_time = 0.1"), 1);
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("controller.tracking_time"), "{err}");
    // An unknown key of a new kind, named (serde's deny_unknown_fields).
    let text = to_toml(&designed("qc-smc")).unwrap();
    let bad = text.replacen("alpha = 10.0", "alpha = 10.0\nbeta = 1.0", 1);
    let err = from_toml(&bad).unwrap_err();
    assert_eq!(err.key.as_deref(), Some("controller.beta"), "{err}");
}

/// The final ‖x − x_d‖ of each rule's run on pendulum-tracking (t = 30 s,
/// RK4, h = 10⁻³), with where its bound comes from. C = 0.269 bounds the
/// observer error |g d̃| after the NDO's transient (`dobc compare
/// pendulum-tracking`'s max |d̃| over t > 5 s: 2.6874e-1). Measured
/// (the last row of `dobc compare`'s records, debug build): twisting
/// 3.343e-4, qc-smc 8.513e-5, fixed-time 1.853e-4, lqr 2.643e-2, pid
/// 4.169e-2 (the error is mostly e2 in all but the PID's).
/// - twisting, qc-smc: a 2-sliding mode sampled with step h keeps σ within
///   O(h²) and σ̇ within O(h) (Levant 2003), the O(h) constant at most the
///   largest |σ̈| = |v| + C: r1 + r2 + C = 3.27 (twisting), α + C = 10.27
///   (qc-smc), so ‖e‖ ≤ 3.3e-3 and 1.1e-2.
/// - fixed-time (sign law): a first-order sliding mode keeps |s| within
///   (η + C) h = 1.27e-3 per step; then |e2| ≤ |s| + φ(|e1|) and φ(|e1|) ≤
///   |s| on the converged surface, so ‖e‖ ≤ 2·1.27e-3·√2 = 3.6e-3.
/// - lqr: on the linearisation ė = (A − bKᵀ)e + e_2 w, w = g d̃ plus the
///   nonlinearity of f and g1 over |x1| ≤ 0.1 (below 0.02: a21 x1³/6 and
///   b2 x1²/2 · max|u|); ‖(1, s)/(s² + 8.217 s + 15.843)‖_∞ = 0.1257 (the
///   closed loop of K = (21.606, 5.615) for Q = diag(1, 2), R = 1), so
///   ‖e‖ ≤ 0.1257 · (0.269 + 0.02) = 0.036.
/// - pid: no feedforward, no d̂: e = s/(s + 3)³ · (a21 x_d1 − ẍ_d1 + g d)
///   on the linearisation; amplitudes 0.1 (a21 + 1) = 1.678 at ω = 1 and
///   0.3 at ω = 2 (the constant is integrated out) give |e1| ≤ 0.0658,
///   |e2| ≤ 0.0787, ‖e‖ ≤ 0.103; 0.12 leaves 15 % for the nonlinearity.
const FINAL_ERROR_BOUNDS: [(&str, f64); 5] = [
    ("twisting", 3.3e-3),
    ("qc-smc", 1.1e-2),
    ("fixed-time", 3.6e-3),
    ("lqr", 0.036),
    ("pid", 0.12),
];

#[test]
fn every_rule_tracks_pendulum_tracking_within_its_bound() {
    for (name, bound) in FINAL_ERROR_BOUNDS {
        assert_final_error_within(name, &designed(name), bound);
    }
}

#[test]
fn the_rules_refuse_what_they_do_not_fit() {
    // The second-order designs and the baselines are for two states: the
    // arm (3) is refused by every rule, naming why.
    let arm = canonical("arm-tracking").unwrap();
    for name in KINDS {
        let variant = CONTROLLER_KINDS
            .iter()
            .flat_map(|k| k.variants)
            .find(|v| v.name == name)
            .unwrap();
        let mut spec = arm.clone();
        let why = (variant.design)(&mut spec, &ObserverDesign::of(&arm)).unwrap_err();
        assert!(!why.is_empty(), "{name}");
        assert_eq!(spec, arm, "{name}: a refused rule leaves the spec");
    }
    // Written by hand for the arm, the runner refuses each naming the kind.
    for name in KINDS {
        let mut spec = arm.clone();
        spec.controller = designed(name).controller;
        let err = dobc_scenarios::validate(&spec).unwrap_err();
        assert!(
            matches!(&err, dobc_scenarios::ScenarioError::Invalid { key, message } if key == "controller.kind" && message.contains(name)),
            "{name}: {err}"
        );
    }
}

#[test]
fn the_pid_with_its_poles_at_minus_c1_loses_the_pole() {
    // The negative case of the pid rule (method §10.5): poles at −c1 = −1
    // instead of −3c1. On the linearisation (eq. 39 at x = 0: a21 = g/den,
    // b2 = 1/((mc + m) den), den = l (4/3 − m/(mc + m))) the gains are
    // kp = (3 + a21)/b2, ki = 1/b2, kd = 3/b2; the reference and d drive e
    // through s/(s + 1)³, gain 0.35 at ω = 1, into the nonlinear range,
    // where the loop is lost: the final error is above 1 rad (measured:
    // |e1| = 2.88 at the end, `dobc compare`'s final |e|), while the
    // rule's own gains end below 0.12.
    let den = 0.5 * (4.0 / 3.0 - 0.1 / 1.1);
    let (a21, b2) = (9.8 / den, 1.0 / (1.1 * den));
    let mut spec = designed("pid");
    spec.controller = ControllerSpec::Pid {
        kp: (3.0 + a21) / b2,
        ki: 1.0 / b2,
        kd: 3.0 / b2,
        u_max: None,
        tracking_time: None,
    };
    let s = dobc_scenarios::run(&spec, 100, &mut common::Rows::default()).unwrap();
    assert!(s.final_error > 1.0, "{:e}", s.final_error);
    assert!((1.0_f64 + 1.0).powf(-1.5) > 0.35 && (1.0_f64 + 1.0).powf(-1.5) < 0.355);
}
