//! The built-in scenario of state size 3: the single-link arm driven by a
//! DC motor in normal form (method §6.1; Dawson, Carroll & Schneider 1994,
//! with the parameter values of its backstepping benchmark), tracking
//! q_d = 0.5 sin t under a sinusoidal matched disturbance with the NDO and
//! eq. (14) on a linear surface. `plants/tests/arm_closed_loop.rs` checks
//! the same loop, composed by hand, against what linear theory predicts.

use crate::spec::*;

/// The arm's parameters ([`dobc_plants::ArmParameters::benchmark`]).
pub(crate) fn arm_plant() -> PlantSpec {
    PlantSpec::Arm {
        rotor_inertia: 1.625e-3,
        link_mass: 0.506,
        load_mass: 0.434,
        link_length: 0.305,
        load_radius: 0.023,
        viscous_friction: 16.25e-3,
        inductance: 25.0e-3,
        resistance: 5.0,
        back_emf: 0.90,
        torque_constant: 0.90,
        gravity: 9.8,
    }
}

/// `arm-tracking`: d = 50 sin 2t (rad/s³, about 0.080 V sin 2t at the
/// motor's terminals), q_d = 0.5 sin t from rest; the NDO with p(x) = 20 x3
/// (λ = 20); eq. (14) on σ = ë + 4ė + 4e (c = [4, 4, 1], a double pole at
/// −2) with sat(σ/0.05), η = 15 (a margin of 1.5 over the ESO's steady
/// |d̃| ≈ 9.9 at ω0 = λ, for `dobc compare`), κ = 1/4; RK4 h = 1e-3, 30 s.
pub(crate) fn arm_tracking(name: &str) -> ScenarioSpec {
    ScenarioSpec {
        name: name.into(),
        description: "Beyond the paper, state size 3: the single-link arm with its DC motor (method 6.1) tracking \
                      q_d = 0.5 sin t under d = 50 sin 2t, NDO (lambda = 20) + eq. (14) on c = [4, 4, 1]"
            .into(),
        plant: arm_plant(),
        truth: TruthSpec {
            disturbance: vec![DisturbanceTerm::Sinusoid {
                amplitude: 50.0,
                omega: 2.0,
                phase: 0.0,
            }],
            ..TruthSpec::default()
        },
        observer: ObserverSpec::Ndo {
            l: vec![0.0, 0.0, 20.0],
        },
        controller: ControllerSpec::Smc {
            c: vec![4.0, 4.0, 1.0],
            eta: 15.0,
            kappa: 0.25,
            switching: SwitchingSpec::Saturation { phi: 0.05 },
            min_gain: 1e-2,
        },
        reference: ReferenceSpec::Sinusoid {
            amplitude: 0.5,
            omega: 1.0,
            phase: 0.0,
            offset: 0.0,
        },
        x0: vec![0.0, 0.0, 0.0],
        d_hat0: 0.0,
        t_end: 30.0,
        integrator: IntegratorSpec::Rk4 { dt: 1e-3 },
        sampling: None,
    }
}
