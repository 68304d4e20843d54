//! `kind = "eso"`: the linear extended state observer (Gao 2003).

use super::{ObserverDesign, ObserverKind, err};
use crate::spec_observer::SpecObserver;
use crate::{ObserverSpec, ScenarioError, ScenarioSpec};
use dobc_core::{Scalar, lit};
use dobc_observers::ExtendedStateObserver;

pub(super) const KIND: ObserverKind = ObserverKind {
    name: "eso",
    label: "ESO",
    summary: "linear extended state observer, bandwidth lambda (Gao 2003)",
    kind_note: "",
    keys: &[(
        "bandwidth",
        "ESO bandwidth omega0 > 0: both error poles at -omega0 (rad/s)",
    )],
    compared_by_default: true,
    design,
};

/// The ESO of bandwidth ω0.
pub(super) fn build<T: Scalar, const N: usize>(bandwidth: f64) -> Result<SpecObserver<T, N>, ScenarioError> {
    Ok(SpecObserver::Eso(
        ExtendedStateObserver::new(lit(bandwidth)).map_err(err)?,
    ))
}

/// ω0 = λ: both poles at −λ.
fn design(spec: &mut ScenarioSpec, d: &ObserverDesign) -> Result<String, String> {
    spec.observer = ObserverSpec::Eso { bandwidth: d.lambda };
    Ok(format!(
        "omega0 = {} (beta1 = {}, beta2 = {})",
        d.lambda,
        2.0 * d.lambda,
        d.lambda * d.lambda
    ))
}
