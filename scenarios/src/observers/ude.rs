//! `kind = "ude"`: the uncertainty and disturbance estimator (Zhong &
//! Rees 2004) with the filter 1/(T s + 1).

use super::{ObserverDesign, ObserverKind, err};
use crate::spec_observer::SpecObserver;
use crate::{ObserverSpec, ScenarioError, ScenarioSpec};
use dobc_core::{Scalar, lit};
use dobc_observers::UncertaintyDisturbanceEstimator;

pub(super) const KIND: ObserverKind = ObserverKind {
    name: "ude",
    label: "UDE",
    summary: "uncertainty and disturbance estimator, filter 1/(T s + 1) with 1/T = lambda (Zhong & Rees 2004)",
    kind_note: "(Zhong & Rees 2004)",
    keys: &[(
        "time_constant",
        "UDE filter time constant T > 0 of 1/(T s + 1); its bandwidth 1/T is the error's rate (s)",
    )],
    compared_by_default: true,
    design,
};

/// The UDE with filter time constant T.
pub(super) fn build<T: Scalar, const N: usize>(time_constant: f64) -> Result<SpecObserver<T, N>, ScenarioError> {
    Ok(SpecObserver::Ude(
        UncertaintyDisturbanceEstimator::new(lit(time_constant)).map_err(err)?,
    ))
}

/// 1/T = λ: the filter's bandwidth at the NDO's rate (at g = 1 the same
/// error transfer T s/(T s + 1) = s/(s + λ)).
fn design(spec: &mut ScenarioSpec, d: &ObserverDesign) -> Result<String, String> {
    let time_constant = 1.0 / d.lambda;
    spec.observer = ObserverSpec::Ude { time_constant };
    Ok(format!("T = 1/lambda = {time_constant}"))
}
