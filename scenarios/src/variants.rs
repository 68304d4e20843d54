//! Built-in scenarios beyond the paper: the surfaces, reaching laws and the
//! super-twisting controller of method §10 on the paper's pendulum, and the
//! scenario of state size 3 (the arm, `arm_scenario.rs`). They run, dump,
//! compare, sweep and verify by name like the canonical ones, but are not
//! part of `reproduce` (whose records are the paper's).

use crate::canonical::canonical_or_study;
use crate::spec::*;

/// Names of the variant scenarios, in the order `dobc list` shows them.
pub const VARIANT_NAMES: &[&str] = &[
    "pendulum-tracking-sta",
    "pendulum-tracking-sta-no-ndo",
    "pendulum-ntsm",
    "pendulum-ism",
    "arm-tracking",
];

/// The super-twisting controller's gains on the pendulum: k1 = 3, k2 = 4.
pub(crate) fn sta() -> ControllerSpec {
    ControllerSpec::Sta {
        c: vec![1.0, 1.0],
        k1: 3.0,
        k2: 4.0,
        min_gain: 1e-2,
    }
}

/// Eq. (14) on the nonsingular terminal surface s = e1 + e2^{5/3}/2, sign.
pub(crate) fn ntsm(switching: SwitchingSpec) -> ControllerSpec {
    ControllerSpec::Ntsm {
        beta: 2.0,
        p: 5,
        q: 3,
        eta: 1.0,
        kappa: 0.25,
        switching,
        min_gain: 1e-2,
    }
}

/// Eq. (14) on the integral surface over c = [1, 1], nominal poles at −2.
pub(crate) fn ism(eta: f64, switching: SwitchingSpec) -> ControllerSpec {
    ControllerSpec::Ism {
        c: vec![1.0, 1.0],
        nominal_gains: vec![4.0, 4.0],
        eta,
        kappa: 0.25,
        switching,
        min_gain: 1e-2,
    }
}

/// The variant scenario called `name`, if there is one.
pub fn variant(name: &str) -> Option<ScenarioSpec> {
    let base = |from: &str| canonical_or_study(from);
    let s = match name {
        "pendulum-tracking-sta" => ScenarioSpec {
            name: name.into(),
            description: "Beyond the paper: pendulum-tracking with the super-twisting controller (k1 = 3, k2 = 4) and the NDO"
                .into(),
            controller: sta(),
            ..base("pendulum-tracking")?
        },
        "pendulum-tracking-sta-no-ndo" => ScenarioSpec {
            name: name.into(),
            description: "Beyond the paper: pendulum-tracking with the super-twisting controller, no observer".into(),
            controller: sta(),
            observer: ObserverSpec::None,
            ..base("pendulum-tracking")?
        },
        "pendulum-ntsm" => ScenarioSpec {
            name: name.into(),
            description: "Beyond the paper: pendulum-sign's truth and NDO with eq. (14) on the nonsingular terminal surface (beta = 2, p/q = 5/3)"
                .into(),
            controller: ntsm(SwitchingSpec::Sign),
            ..base("pendulum-sign")?
        },
        "pendulum-ism" => ScenarioSpec {
            name: name.into(),
            description: "Beyond the paper: d = 1.5, NDO started at d_hat(0) = 1.5, eq. (14) on the integral surface: sigma = 0 from t = 0"
                .into(),
            controller: ism(0.5, SwitchingSpec::Saturation { phi: 0.05 }),
            d_hat0: 1.5,
            ..base("pendulum-constant-disturbance")?
        },
        "arm-tracking" => crate::arm_scenario::arm_tracking(name),
        _ => return None,
    };
    Some(s)
}
