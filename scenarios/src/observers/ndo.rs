//! `kind = "ndo"`: the NDO of eqs. (9)–(12) with p(x) = lᵀx.

use super::{ObserverDesign, ObserverKind, err};
use crate::build::vector;
use crate::{ObserverSpec, ScenarioError, ScenarioSpec};
use dobc_core::Scalar;
use dobc_observers::{LinearGain, Ndo};

pub(super) const KIND: ObserverKind = ObserverKind {
    name: "ndo",
    label: "NDO",
    summary: "nonlinear disturbance observer, eqs. (9)-(12), p = lambda x_n",
    kind_note: "(eqs. 9-12, p(x) = l . x)",
    keys: &[("l", "observer gain l; lambda(x) = l . g2(x) must stay > 0")],
    compared_by_default: true,
    design,
};

/// The NDO with p(x) = lᵀx.
pub(crate) fn build<T: Scalar, const N: usize>(l: &[f64]) -> Result<Ndo<LinearGain<T, N>>, ScenarioError> {
    Ok(Ndo::new(
        LinearGain::new(vector::<T, N>("observer.l", l)?).map_err(err)?,
    ))
}

/// p = λ xₙ: the scenario's own l if it has an NDO.
fn design(spec: &mut ScenarioSpec, d: &ObserverDesign) -> Result<String, String> {
    let l = match &spec.observer {
        ObserverSpec::Ndo { l } => l.clone(),
        _ => {
            let mut l = vec![0.0; spec.x0.len()];
            if let Some(last) = l.last_mut() {
                *last = d.lambda;
            }
            l
        }
    };
    let text = format!("l = {l:?} (lambda = {})", d.lambda);
    spec.observer = ObserverSpec::Ndo { l };
    Ok(text)
}
