//! The sampled-data claim (method §11) along runs of the digital loop: it
//! holds on Theorem 1's designs at 1 kHz, and fails on a design outside the
//! theorem, on a too-large sample period, and where an actuator limit bites.

use dobc_scenarios::verify::{RunCheck, VerifyError, VerifyOptions, verify_scenario};
use dobc_scenarios::{SamplingSpec, ScenarioSpec, canonical};
use dobc_validation::SampledTrajectoryReport;

fn spec(name: &str, sampling: SamplingSpec, t_end: f64) -> ScenarioSpec {
    ScenarioSpec {
        t_end,
        sampling: Some(sampling),
        ..canonical(name).unwrap()
    }
}

fn options() -> VerifyOptions {
    VerifyOptions {
        cases: 16,
        ..VerifyOptions::default()
    }
}

fn sampled(spec: &ScenarioSpec, options: &VerifyOptions) -> SampledTrajectoryReport<2> {
    match verify_scenario::<2>(spec, options).unwrap().trajectory {
        RunCheck::Sampled(r) => r,
        RunCheck::Continuous(_) => panic!("a sampled scenario was checked in continuous time"),
    }
}

#[test]
fn the_claim_holds_at_1_khz_and_the_band_is_bounded() {
    for name in ["pendulum-sign", "pendulum-sat", "pendulum-constant-disturbance"] {
        let r = sampled(&spec(name, SamplingSpec::with_period(1e-3), 6.0), &options());
        assert!(r.holds(), "{name}: {r:#?}");
        assert_eq!(r.samples, 6000);
    }
    // With the sign law V does rise on some samples (the chattering), and
    // (S) is tight enough to matter there.
    let r = sampled(&spec("pendulum-sign", SamplingSpec::with_period(1e-3), 6.0), &options());
    assert!(r.largest_rise > 0.0);
    let tightest = r.tightest.unwrap().ratio();
    assert!(tightest > 0.05 && tightest <= 1.0, "{tightest}");
    let band = r.band.unwrap();
    assert!(band.band <= band.bound && band.band > 0.3e-3, "{band:?}");
}

#[test]
fn a_design_outside_theorem_1_fails_at_the_samples() {
    let s = spec("pendulum-constant-disturbance", SamplingSpec::with_period(1e-3), 5.0);
    let r = sampled(
        &s,
        &VerifyOptions {
            kappa: Some(0.1),
            ..options()
        },
    );
    assert!(!r.holds());
    assert!(r.point_violations > 0 && r.rise_violations > 0, "{r:#?}");
}

#[test]
fn a_too_large_sample_period_fails_the_band_claim() {
    // Ts = 0.2 s against the pendulum's unstable pole (about 4 rad/s): V
    // rises far from the surface, outside |sigma| <= 2 Ts max|dsigma/dt|.
    let r = sampled(
        &spec("pendulum-constant-disturbance", SamplingSpec::with_period(0.2), 10.0),
        &options(),
    );
    assert!(!r.holds());
    assert!(r.band_violations > 0, "{r:#?}");
    let first = r.first_band_violation.unwrap();
    assert!(first.change > 0.0 && first.sigma.abs() > first.band);
    // The same design at 1 kHz holds (above).
}

#[test]
fn an_actuator_limit_that_bites_breaks_the_claim() {
    // |u| <= 2 N where eq. (14) asks for 2.3 N at t = 0.
    let s = SamplingSpec {
        u_max: Some(2.0),
        ..SamplingSpec::with_period(1e-3)
    };
    let r = sampled(&spec("pendulum-sign", s, 1.0), &options());
    assert!(!r.holds());
    assert!(r.point_violations > 0, "{r:#?}");
}

#[test]
fn noise_and_delay_make_no_claim() {
    for s in [
        SamplingSpec {
            noise_std: 1e-3,
            ..SamplingSpec::with_period(1e-3)
        },
        SamplingSpec {
            quantum: Some(1e-3),
            ..SamplingSpec::with_period(1e-3)
        },
        SamplingSpec {
            delay_samples: 1,
            ..SamplingSpec::with_period(1e-3)
        },
    ] {
        let e = verify_scenario::<2>(&spec("pendulum-sign", s, 1.0), &options()).unwrap_err();
        assert!(matches!(e, VerifyError::NotApplicable { .. }), "{e}");
    }
}
