//! The sliding-mode design every controller variant of `dobc compare`
//! starts from ([method §10.5](dobc_core::method#105-comparing-variants-dobc-compare)),
//! read from the scenario's own controller.

use super::smc::Eq14;
use crate::{ControllerSpec, ScenarioSpec, SwitchingSpec};

/// The sliding-mode design the controller variants share, read from the
/// scenario's own eq. (14) or eq. (25) controller.
#[derive(Debug, Clone, PartialEq)]
pub struct SmcDesign {
    /// Surface coefficients c.
    pub c: Vec<f64>,
    /// η.
    pub eta: f64,
    /// κ.
    pub kappa: f64,
    /// φ of the scenario's sat(σ/φ) (0.05 otherwise).
    pub phi: f64,
    /// The authority threshold.
    pub min_gain: f64,
}

impl SmcDesign {
    /// The design of `spec` (defaults c = [1, …, 1], η = 1, κ = 1/4,
    /// φ = 0.05, 1e-2 without an eq. (14)/(25) controller).
    pub fn of(spec: &ScenarioSpec) -> Self {
        let phi_of = |sw: &SwitchingSpec| match *sw {
            SwitchingSpec::Saturation { phi } | SwitchingSpec::Tanh { phi } => phi,
            _ => 0.05,
        };
        let defaults = Self {
            c: vec![1.0; spec.x0.len()],
            eta: 1.0,
            kappa: 0.25,
            phi: 0.05,
            min_gain: 1e-2,
        };
        let (ControllerSpec::Smc { c, .. } | ControllerSpec::Adaptive { c, .. }) = &spec.controller else {
            return defaults;
        };
        // Both kinds are built on eq. (14), so `Eq14::of` reads them.
        match Eq14::of(&spec.controller) {
            Ok(p) => Self {
                c: c.clone(),
                eta: p.eta,
                kappa: p.kappa,
                phi: phi_of(p.switching),
                min_gain: p.min_gain,
            },
            Err(_) => defaults,
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn reads_eq14_and_eq25_and_falls_back_to_the_defaults_otherwise() {
        let sat = crate::canonical("pendulum-sat").unwrap();
        let ControllerSpec::Smc {
            c,
            eta,
            kappa,
            switching,
            min_gain,
        } = &sat.controller
        else {
            panic!("pendulum-sat has eq. (14)")
        };
        let SwitchingSpec::Saturation { phi } = switching else {
            panic!("pendulum-sat has sat(sigma/phi)")
        };
        let expected = SmcDesign {
            c: c.clone(),
            eta: *eta,
            kappa: *kappa,
            phi: *phi,
            min_gain: *min_gain,
        };
        assert_eq!(SmcDesign::of(&sat), expected);
        let adaptive = SmcDesign::of(&crate::canonical("pendulum-adaptive").unwrap());
        assert!(matches!(
            crate::canonical("pendulum-adaptive").unwrap().controller,
            ControllerSpec::Adaptive { eta, .. } if eta == adaptive.eta
        ));
        // The integral surface's c is of s0, not the design's: defaults.
        for name in ["pendulum-ism", "gyro-open-loop", "pendulum-tracking-sta"] {
            let spec = crate::canonical(name).unwrap();
            let d = SmcDesign::of(&spec);
            assert_eq!((d.eta, d.kappa, d.phi, d.min_gain), (1.0, 0.25, 0.05, 1e-2), "{name}");
            assert_eq!(d.c, vec![1.0; spec.x0.len()], "{name}");
        }
    }
}
