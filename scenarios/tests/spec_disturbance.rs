//! The spec disturbance's d of t alone (`Disturbance::time_only`): `Some`
//! exactly when the file names no term of x (A sin(x1 x2), the gyro's
//! forcing), and then `value(t, x)` bit for bit at every x, so that
//! sharing it between RK4's stages keeps the canonical records.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::Disturbance;
use dobc_core::nalgebra::Vector2;
use dobc_scenarios::{DisturbanceTerm, SpecDisturbance};

fn sinusoid(amplitude: f64, omega: f64, phase: f64) -> DisturbanceTerm {
    DisturbanceTerm::Sinusoid {
        amplitude,
        omega,
        phase,
    }
}

/// (t, x) on a grid over t ∈ [−3, 3], x ∈ [−2, 2]².
fn points() -> impl Iterator<Item = (f64, Vector2<f64>)> {
    (0..=24).flat_map(|i| {
        (0..=8).flat_map(move |j| {
            (0..=8).map(move |k| {
                let t = -3.0 + 0.25 * i as f64;
                (t, Vector2::new(-2.0 + 0.5 * j as f64, -2.0 + 0.5 * k as f64 + 0.01))
            })
        })
    })
}

#[test]
fn a_spec_without_terms_of_x_shares_its_value() {
    let specs: Vec<Vec<DisturbanceTerm>> = vec![
        vec![],
        vec![DisturbanceTerm::Constant { value: 0.5 }, sinusoid(0.3, 2.0, 0.0)],
        vec![
            sinusoid(0.3, 2.0, 0.0),
            DisturbanceTerm::Ramp { slope: 0.1 },
            sinusoid(1.5, 0.7, 0.2),
            DisturbanceTerm::Constant { value: -0.25 },
            sinusoid(-0.4, 5.0, 1.0),
        ],
    ];
    for spec in &specs {
        let d = SpecDisturbance::<f64>::new(spec).unwrap();
        for (t, x) in points() {
            let shared = Disturbance::<f64, 2>::time_only(&d, t).expect("no term of x");
            assert_eq!(
                shared.to_bits(),
                d.value(t, &x).to_bits(),
                "{spec:?} at t = {t}, x = {x:?}"
            );
        }
    }
}

#[test]
fn a_spec_with_a_term_of_x_does_not() {
    for term in [
        DisturbanceTerm::SineOfStateProduct { amplitude: 0.2 },
        DisturbanceTerm::GyroForcing {
            amplitude: 35.5,
            omega: 2.0,
        },
    ] {
        let d = SpecDisturbance::<f64>::new(&[DisturbanceTerm::Constant { value: 0.5 }, term.clone()]).unwrap();
        assert_eq!(Disturbance::<f64, 2>::time_only(&d, 0.5), None, "{term:?}");
    }
}
