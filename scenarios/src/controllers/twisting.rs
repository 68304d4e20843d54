//! `kind = "twisting"`: the twisting controller (Levant 1993) on
//! σ = x1 − x_d1 (method §10.8).

use super::{ControllerKind, ControllerVariant, MIN_GAIN, SmcDesign, err, other_kind};
use crate::{ControllerSpec, ObserverDesign, ScenarioError, ScenarioSpec};
use dobc_controllers::{Twisting, TwistingController};
use dobc_core::{Scalar, lit};

pub(super) const KIND: ControllerKind = ControllerKind {
    name: "twisting",
    label: "twisting",
    summary: "twisting 2-sliding controller (Levant 1993) on sigma = x1 - x_d1",
    kind_note: "",
    keys: &[
        ("r1", "twisting gain r1 > r2 on sign(sigma)"),
        ("r2", "twisting gain r2 > 0 on sign(dsigma/dt)"),
        MIN_GAIN,
    ],
    variants: &[ControllerVariant {
        name: "twisting",
        label: "twisting",
        summary: "twisting controller (Levant 1993), r1 = 2 eta, r2 = eta",
        design,
    }],
};

/// The twisting controller with r1 > r2 > 0.
pub(super) fn build<T: Scalar>(spec: &ControllerSpec) -> Result<TwistingController<T>, ScenarioError> {
    let ControllerSpec::Twisting { r1, r2, min_gain } = spec else {
        return Err(other_kind("twisting"));
    };
    let law = Twisting::new(lit::<T>(*r1), lit(*r2)).map_err(err)?;
    TwistingController::new(law).with_min_gain(lit(*min_gain)).map_err(err)
}

/// `twisting`: r1 = 2η, r2 = η with the scenario's η. Levant's condition
/// for σ̈ = g d̃ + v after the compensation (K_m = K_M = 1),
/// r1 − r2 > C and r2 > C, then reads C < η: the same bound on the
/// observer error |g d̃| that η meets in eq. (14).
fn design(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    if spec.x0.len() != 2 {
        return Err("the twisting controller is a second-order design, for two states".into());
    }
    let d = SmcDesign::of(spec);
    spec.controller = ControllerSpec::Twisting {
        r1: 2.0 * d.eta,
        r2: d.eta,
        min_gain: d.min_gain,
    };
    Ok(format!("r1 = {}, r2 = {}", 2.0 * d.eta, d.eta))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use dobc_controllers::Twisting;

    #[test]
    fn the_rule_s_gains_meet_levant_s_condition_exactly_below_eta() {
        // method §10.5: r1 = 2η, r2 = η meets the condition iff C < η.
        for eta in [0.5, 1.0, 3.0] {
            let law = Twisting::new(2.0 * eta, eta).unwrap();
            assert!(law.meets_condition(0.99 * eta, 1.0, 1.0), "{eta}");
            assert!(!law.meets_condition(1.01 * eta, 1.0, 1.0), "{eta}");
        }
    }
}
