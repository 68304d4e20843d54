//! `kind = "qc-smc"`: quasi-continuous 2-sliding control (Levant 2005) on
//! σ = x1 − x_d1 (method §10.8).

use super::{ControllerKind, ControllerVariant, MIN_GAIN, SmcDesign, err, other_kind};
use crate::{ControllerSpec, ObserverDesign, ScenarioError, ScenarioSpec};
use dobc_controllers::{QuasiContinuous, QuasiContinuousController};
use dobc_core::{Scalar, lit};

pub(super) const KIND: ControllerKind = ControllerKind {
    name: "qc-smc",
    label: "quasi-continuous",
    summary: "quasi-continuous 2-sliding controller (Levant 2005) on sigma = x1 - x_d1",
    kind_note: "",
    keys: &[
        ("alpha", "quasi-continuous gain alpha > 0, the bound |v| <= alpha"),
        MIN_GAIN,
    ],
    variants: &[ControllerVariant {
        name: "qc-smc",
        label: "quasi-continuous",
        summary: "quasi-continuous 2-sliding controller (Levant 2005), alpha = 10 eta",
        design,
    }],
};

/// The quasi-continuous controller with gain α > 0.
pub(super) fn build<T: Scalar>(spec: &ControllerSpec) -> Result<QuasiContinuousController<T>, ScenarioError> {
    let ControllerSpec::QcSmc { alpha, min_gain } = spec else {
        return Err(other_kind("qc-smc"));
    };
    let law = QuasiContinuous::new(lit::<T>(*alpha)).map_err(err)?;
    QuasiContinuousController::new(law)
        .with_min_gain(lit(*min_gain))
        .map_err(err)
}

/// `qc-smc`: α = 10η with the scenario's η. The sufficient condition of
/// method §10.8 (`QuasiContinuous::meets_condition`) needs α > 2 even for
/// C = 0; α = 10 meets it for C < 1.35 (γ = 2.09 solves γ(γ + 1)² = 20,
/// and 10 (γ − 1)/(γ + 1) − γ²/2 = 1.35), so with η = 1 it admits a larger
/// observer error than η does in eq. (14).
fn design(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    if spec.x0.len() != 2 {
        return Err("the quasi-continuous controller is a second-order design, for two states".into());
    }
    let d = SmcDesign::of(spec);
    spec.controller = ControllerSpec::QcSmc {
        alpha: 10.0 * d.eta,
        min_gain: d.min_gain,
    };
    Ok(format!("alpha = {}", 10.0 * d.eta))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use dobc_controllers::QuasiContinuous;

    #[test]
    fn the_rule_s_gain_admits_the_stated_observer_error() {
        // method §10.5: α = 10 meets the condition for C < 1.35, and no α ≤ 2
        // meets it even for C = 0.
        let law = QuasiContinuous::new(10.0).unwrap();
        assert!(law.meets_condition(1.34, 1.0));
        assert!(!law.meets_condition(1.36, 1.0));
        assert!(!QuasiContinuous::new(2.0).unwrap().meets_condition(0.0, 1.0));
    }
}
