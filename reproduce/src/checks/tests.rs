use super::lyapunov::ExponentEstimate;
use super::*;
use dobc_scenarios::{ControllerSpec, DisturbanceTerm, ObserverSpec, SwitchingSpec, canonical};

fn spec(name: &str) -> ScenarioSpec {
    canonical(name).unwrap()
}

#[test]
fn bounds_hold_as_stated_and_undefined_values_fail() {
    assert!(Bound::AtMost(3.0).holds(Some(3.0)) && !Bound::AtMost(3.0).holds(Some(3.1)));
    assert!(Bound::AtLeast(-6.0).holds(Some(-4.0)) && !Bound::AtLeast(-6.0).holds(Some(-7.0)));
    assert!(Bound::Within(0.8, 1.2).holds(Some(1.0)) && !Bound::Within(0.8, 1.2).holds(Some(1.3)));
    assert!(
        !Bound::AtMost(10.0).holds(None),
        "never settled is not 'settled within 10 s'"
    );
    assert!(!Bound::None.holds(Some(0.0)), "an info row is never a pass");
}

#[test]
fn info_is_neither_a_pass_nor_counted_and_a_failed_claim_is_not_reproduced() {
    let info = Check::new("q", "e", Kind::Info, Bound::None, Some(1.0));
    assert_eq!(info.verdict, Verdict::Info);
    assert!(!info.counted() && !info.fails());
    let claim = Check::new("q", "e", Kind::Claim, Bound::AtMost(1.0), Some(1.15));
    assert_eq!(claim.verdict, Verdict::NotReproduced);
    assert!(claim.counted() && !claim.fails());
    let range = Check::new("q", "e", Kind::Range, Bound::AtMost(1.0), Some(1.15));
    assert_eq!(range.verdict, Verdict::Fail);
    assert!(range.fails());
}

/// A chaotic estimate: λ_max = 0.2 s⁻¹ with SE = 0.02 (the canonical
/// gyro's order of magnitude).
fn chaotic() -> ExponentEstimate {
    ExponentEstimate {
        exponent: 0.2,
        standard_error: 0.02,
        windows: vec![0.2; 8],
        window: lyapunov::WINDOW,
    }
}

/// The checks of the canonical scenario `name` on `m`; the gyro's exponent
/// is `exponent` (not estimated: these tests are about the bounds).
fn measured(name: &str, m: &Metrics, exponent: &ExponentEstimate) -> Vec<Check> {
    if name == "gyro-open-loop" {
        gyro::open_loop_given(m, exponent)
    } else {
        checks_for(&spec(name), m).unwrap()
    }
}

/// The metrics of a run that meets every range of `name` (values in the
/// middle of each bound), to perturb one at a time.
fn good(name: &str) -> Metrics {
    let gyro = spec("gyro-adaptive");
    let [lo, hi] = gyro::gyro_steady_u(&gyro).unwrap();
    let r = gyro::gyro_d_tilde_ratio(&gyro).unwrap();
    let mut m = Metrics {
        settling_time: Some(5.0),
        max_abs_u: 2.5,
        initial_abs_d_tilde: Some(1.0),
        max_abs_d_tilde_late: Some(0.0067),
        d_tilde_e_fold_time: Some(1.0),
        state_ranges: vec![[-0.5, 0.9], [-3.4, 3.2]],
        max_abs_e_steady: Some(0.01),
        max_abs_sigma_steady: Some(0.03),
        u_range_late: Some([lo, hi]),
        max_abs_d_late: 7.05,
        rms_d_late: 5.0,
        rms_d_tilde_late: Some(5.0 * r),
        final_abs_e: 1e-6,
        ..Metrics::default()
    };
    if name == "gyro-open-loop" {
        m.settling_time = None;
    }
    if name == "pendulum-constant-disturbance" {
        m.max_abs_d_tilde_late = Some((-5.0f64).exp());
        m.final_abs_e = 8.648e-13; // the run's (summary.md)
    }
    m
}

/// A way to break one metric (or the exponent), and (part of) the name of
/// the check it must fail.
type Breakage = (&'static str, fn(&mut Metrics, &mut ExponentEstimate));

/// Each way to break one metric of `name`.
fn breakages(name: &str) -> Vec<Breakage> {
    let slow: fn(&mut Metrics, &mut ExponentEstimate) = |m, _| m.settling_time = Some(12.0);
    let big_u: fn(&mut Metrics, &mut ExponentEstimate) = |m, _| m.max_abs_u = 3.5;
    let slow_observer: fn(&mut Metrics, &mut ExponentEstimate) = |m, _| m.d_tilde_e_fold_time = Some(1.5);
    let no_decay: fn(&mut Metrics, &mut ExponentEstimate) = |m, _| m.max_abs_d_tilde_late = Some(0.2);
    match name {
        "pendulum-sign" | "pendulum-sign-sampled" | "pendulum-sat" => vec![
            ("settling", slow),
            ("|u|", big_u),
            ("e-folding", slow_observer),
            ("for t ≥ 5 s /", no_decay),
        ],
        "pendulum-adaptive" => vec![
            ("settling", slow),
            ("e-folding", slow_observer),
            ("for t ≥ 5 s /", no_decay),
        ],
        "pendulum-sign-no-ndo" => vec![("settling", slow), ("|u|", big_u)],
        "gyro-open-loop" => vec![
            ("|x1|", |m, _| m.state_ranges[0] = [-0.1, 0.1]),
            ("|x2|", |m, _| m.state_ranges[1] = [-6.0, 6.0]),
            // Positive, but within three standard errors of 0.
            ("Lyapunov", |_, e| e.standard_error = 0.07),
        ],
        "gyro-adaptive" => vec![
            ("|σ|", |m, _| m.max_abs_sigma_steady = Some(0.08)),
            ("|e|", |m, _| m.max_abs_e_steady = Some(0.06)),
            ("min u", |m, _| {
                m.u_range_late = m.u_range_late.map(|[_, hi]| [-4.0, hi]);
            }),
            ("max u", |m, _| {
                m.u_range_late = m.u_range_late.map(|[lo, _]| [lo, 14.0])
            }),
            ("|d|", |m, _| m.max_abs_d_late = 4.0),
            ("RMS", |m, _| m.rms_d_tilde_late = Some(2.0)),
        ],
        "pendulum-constant-disturbance" => vec![
            ("final |e|", |m, _| m.final_abs_e = 2e-12),
            ("for t ≥ 5 s /", |m, _| m.max_abs_d_tilde_late = Some(0.0070)),
        ],
        "pendulum-tracking" => vec![
            ("|σ|", |m, _| m.max_abs_sigma_steady = Some(0.06)),
            ("|e|", |m, _| m.max_abs_e_steady = Some(0.051)),
        ],
        _ => Vec::new(),
    }
}

#[test]
fn every_check_passes_in_range_and_fails_out_of_it() {
    for name in dobc_scenarios::CANONICAL_NAMES {
        let ok = measured(name, &good(name), &chaotic());
        assert!(ok.iter().all(|c| !c.fails()), "{name}: {ok:#?}");
        let counted = ok.iter().filter(|c| c.counted()).count();
        let cases = breakages(name);
        assert_eq!(cases.len(), counted, "{name}: every counted check has a breakage");
        for (which, brk) in cases {
            let (mut m, mut e) = (good(name), chaotic());
            brk(&mut m, &mut e);
            let failed: Vec<Check> = measured(name, &m, &e).into_iter().filter(Check::fails).collect();
            assert_eq!(failed.len(), 1, "{name}, {which}: {failed:#?}");
            assert!(
                failed[0].quantity.contains(which),
                "{name}, {which}: {}",
                failed[0].quantity
            );
        }
        // An undefined value (e.g. no observer) fails, it does not pass.
        if counted > 0 && *name != "gyro-open-loop" {
            let empty = measured(name, &Metrics::default(), &chaotic());
            assert!(empty.iter().filter(|c| c.counted()).any(Check::fails), "{name}");
        }
    }
    let mut own = spec("pendulum-sat");
    own.name = "my-own-scenario".into();
    assert!(checks_for(&own, &good("x")).unwrap().is_empty());
    // u ≡ 0 is not a controller that cancels d: both ends of the u band fail.
    let mut zero_u = good("gyro-adaptive");
    zero_u.u_range_late = Some([0.0, 0.0]);
    let failed = measured("gyro-adaptive", &zero_u, &chaotic())
        .into_iter()
        .filter(Check::fails)
        .count();
    assert_eq!(failed, 2);
}

#[test]
fn the_exponent_row_says_what_was_measured_and_a_negative_exponent_fails() {
    let row = lyapunov::chaos_check(&chaotic());
    assert_eq!(row.verdict, Verdict::Pass);
    assert_eq!(row.bound, "≥ 3 SE = 0.06000");
    assert!(row.quantity.contains("SE = 0.02000") && row.quantity.contains("8 windows of 50 s"));
    let damped = ExponentEstimate {
        exponent: -0.25,
        standard_error: 1e-4,
        ..chaotic()
    };
    assert_eq!(lyapunov::chaos_check(&damped).verdict, Verdict::Fail);
}

fn find<'a>(checks: &'a [Check], quantity: &str) -> &'a Check {
    checks.iter().find(|c| c.quantity.starts_with(quantity)).unwrap()
}

#[test]
fn comparisons_fail_out_of_range_and_the_fig1_claim_is_a_claim() {
    let (mut sat, mut sign) = (Metrics::default(), Metrics::default());
    sat.total_variation_u = 3.0;
    sign.total_variation_u = 700.0;
    sat.iae = 0.37;
    sign.iae = 0.35;
    sat.iae_d_tilde = Some(1.0);
    sat.max_abs_e_steady = Some(1.0);
    sign.max_abs_e_steady = Some(1.0);
    let all = comparisons(&dobc_scenarios::all_canonical()).unwrap();
    assert_eq!(all.len(), 5);
    let by_name = |q: &str| all.iter().find(|c| c.quantity.starts_with(q)).unwrap();
    let tv = by_name("TV(u)");
    assert_eq!(tv.check(&sat, &sign).verdict, Verdict::Pass);
    sat.total_variation_u = 100.0;
    assert_eq!(tv.check(&sat, &sign).verdict, Verdict::Fail, "sat chatters");
    let iae = by_name("(IAE sat");
    assert_eq!(iae.check(&sat, &sign).verdict, Verdict::Pass);
    sat.iae = 0.45;
    assert_eq!(iae.check(&sat, &sign).verdict, Verdict::Fail, "sat lost tracking");
    let claim = by_name("max |e|");
    assert_eq!(claim.kind, Kind::Claim);
    assert_eq!(claim.check(&sign, &sign).verdict, Verdict::Pass);
    let mut worse = sign.clone();
    worse.max_abs_e_steady = Some(1.15);
    assert_eq!(claim.check(&worse, &sign).verdict, Verdict::NotReproduced);
    // Only the comparisons whose scenarios are both given.
    let only_sat = comparisons(&[spec("pendulum-sat")]).unwrap();
    assert!(only_sat.is_empty());
}

#[test]
fn only_a_fall_at_half_pi_is_the_expected_failure() {
    assert!(pole_fell(1.5635) && pole_fell(-1.5778));
    assert!(!pole_fell(0.3), "lost authority elsewhere is not the pole falling");
    assert!(!pole_fell(1.5));
    assert_eq!(
        expected_outcome("pendulum-constant-disturbance-no-ndo"),
        ExpectedOutcome::PoleFalls
    );
    assert_eq!(expected_outcome("pendulum-sat"), ExpectedOutcome::Completes);
}

/// The bounds computed from the canonical designs are the numbers their
/// derivations state.
#[test]
fn the_bounds_of_the_canonical_designs_are_their_derivations_numbers() {
    let gyro = spec("gyro-adaptive");
    // u in 4.868 ∓ 7.053 (gyro_steady_u's derivation).
    let [lo, hi] = gyro::gyro_steady_u(&gyro).unwrap();
    assert!((lo + 2.185).abs() < 2e-3 && (hi - 11.921).abs() < 2e-3, "{lo} {hi}");
    // 0.434 + 0.016 + 0.580 + 0.017 + 0.067 + 0.1 (gyro_u_tolerance's
    // derivation).
    let tol = gyro::gyro_u_tolerance(&gyro).unwrap();
    assert!((tol - 1.213).abs() < 1e-3, "{tol}");
    let r = gyro::gyro_d_tilde_ratio(&gyro).unwrap();
    assert!((r - 0.2001).abs() < 1e-3, "{r}");
    // λ = l·g2 = 10 for p = 10 x2, 1 for p = x2.
    assert_eq!(design::ndo_lambda(&gyro).unwrap(), 10.0);
    let sat = spec("pendulum-sat");
    assert_eq!(design::ndo_lambda(&sat).unwrap(), 1.0);
    // |d̃(0)| = |0.2 sin(0.2·0.1) + 1| and the e-folding allowance 0.205 → 0.25 s.
    let d0 = design::initial_d_tilde(&sat).unwrap();
    assert!((d0 - 1.004).abs() < 1e-3, "{d0}");
    assert_eq!(pendulum::e_fold_allowance(1.0, d0), 0.25);
    let rows = checks_for(&sat, &good("pendulum-sat")).unwrap();
    assert_eq!(find(&rows, "e-folding").bound, "in [0.75, 1.25]");
}

/// A check reads its constants from the scenario it is given: the same
/// metrics against an edited design give the edited bound.
#[test]
fn an_edited_design_moves_the_bounds() {
    let m = good("pendulum-sat");
    // λ = 2 (l = [0, 2]): the e-folding time is 1/λ = 0.5 s, allowance
    // 0.12·(1 − e⁻¹)/(4 e⁻¹·1.004) = 0.051 → 0.1 s.
    let mut fast = spec("pendulum-sat");
    fast.observer = ObserverSpec::Ndo { l: vec![0.0, 2.0] };
    let rows = checks_for(&fast, &m).unwrap();
    let e_fold = find(&rows, "e-folding");
    assert_eq!(e_fold.bound, "in [0.4, 0.6]");
    assert_eq!(e_fold.verdict, Verdict::Fail, "1 s is the canonical λ's, not λ = 2's");
    assert!(e_fold.expected.contains("λ = 2"));
    // φ = 0.1: σ may reach 0.08.
    let mut wide = spec("pendulum-tracking");
    let ControllerSpec::Smc { switching, .. } = &mut wide.controller else {
        panic!()
    };
    *switching = SwitchingSpec::Saturation { phi: 0.1 };
    let mut m = good("pendulum-tracking");
    m.max_abs_sigma_steady = Some(0.08);
    assert_eq!(find(&checks_for(&wide, &m).unwrap(), "max |σ|").verdict, Verdict::Pass);
    assert_eq!(
        find(&checks_for(&spec("pendulum-tracking"), &m).unwrap(), "max |σ|").verdict,
        Verdict::Fail
    );
    // The gyro's forcing A = 40 instead of 35.5: the peak of d moves to
    // [40 sin 0.15, 40 sin 0.25].
    let mut strong = spec("gyro-adaptive");
    strong.truth.disturbance = vec![DisturbanceTerm::GyroForcing {
        amplitude: 40.0,
        omega: 2.0,
    }];
    let rows = checks_for(&strong, &good("gyro-adaptive")).unwrap();
    let d = find(&rows, "max |d|");
    assert_eq!(
        d.bound,
        Bound::Within(40.0 * 0.15f64.sin(), 40.0 * 0.25f64.sin()).describe()
    );
    assert_eq!(d.verdict, Verdict::Pass, "7.05 is inside [5.98, 9.90]");
    // η = 2 in both sat and sign: the layer's allowance halves, the
    // measure of the same runs doubles.
    let (mut sat_m, sign_m) = (Metrics::default(), Metrics::default());
    sat_m.iae = 0.37;
    sat_m.iae_d_tilde = Some(1.0);
    let mut sign_m = sign_m;
    sign_m.iae = 0.35;
    let canonical_excess = sat_iae_excess(&spec("pendulum-sat"), &spec("pendulum-sign")).unwrap()(&sat_m, &sign_m);
    let with_eta = |eta_new: f64, name: &str| {
        let mut s = spec(name);
        let ControllerSpec::Smc { eta, .. } = &mut s.controller else {
            panic!()
        };
        *eta = eta_new;
        s
    };
    let doubled =
        sat_iae_excess(&with_eta(2.0, "pendulum-sat"), &with_eta(2.0, "pendulum-sign")).unwrap()(&sat_m, &sign_m);
    let (a, b) = (canonical_excess.unwrap(), doubled.unwrap());
    assert!((b / a - 2.0).abs() < 1e-12, "{a} {b}");
    // Different gains in the two runs: the derivation does not apply.
    let err = sat_iae_excess(&with_eta(2.0, "pendulum-sat"), &spec("pendulum-sign"))
        .err()
        .unwrap();
    assert_eq!(err.key, "controller.eta");
}

#[test]
fn a_design_the_bound_is_not_derived_for_is_an_error_naming_its_key() {
    let mut sign = spec("pendulum-tracking");
    let ControllerSpec::Smc { switching, .. } = &mut sign.controller else {
        panic!()
    };
    *switching = SwitchingSpec::Sign;
    match checks_for(&sign, &good("pendulum-tracking")) {
        Err(CheckError::Design(e)) => assert_eq!(e.key, "controller.switching"),
        other => panic!("{other:?}"),
    }
    let mut no_ndo = spec("pendulum-sat");
    no_ndo.observer = ObserverSpec::None;
    match checks_for(&no_ndo, &good("pendulum-sat")) {
        Err(CheckError::Design(e)) => assert_eq!(e.key, "observer.kind"),
        other => panic!("{other:?}"),
    }
    let mut ramp = spec("pendulum-constant-disturbance");
    ramp.truth.disturbance.push(DisturbanceTerm::Ramp { slope: 0.1 });
    match checks_for(&ramp, &good("pendulum-constant-disturbance")) {
        Err(CheckError::Design(e)) => assert_eq!(e.key, "truth.disturbance[1]"),
        other => panic!("{other:?}"),
    }
}

/// [`POLE_FALL_TOLERANCE`] is its derivation's δ = min_gain·(mc + m)·l·4/3 / c₂
/// (the band around π/2 where |cᵀg1| < min_gain) of the stress scenario,
/// rounded up to the next power of ten.
#[test]
fn the_pole_fall_tolerance_is_the_stress_scenarios_band_rounded_up() {
    let s = spec("pendulum-constant-disturbance-no-ndo");
    let dobc_scenarios::PlantSpec::Pendulum {
        cart_mass,
        pole_mass,
        half_length,
        ..
    } = s.plant
    else {
        panic!("{:?}", s.plant)
    };
    let ControllerSpec::Smc { c, min_gain, .. } = &s.controller else {
        panic!("{:?}", s.controller)
    };
    let delta = min_gain * (cart_mass + pole_mass) * half_length * 4.0 / 3.0 / c[1].abs();
    assert!((delta - 7.33e-3).abs() < 1e-5, "{delta}");
    assert_eq!(POLE_FALL_TOLERANCE, 10f64.powf(delta.log10().ceil()));
}
