//! `kind = "exponential"`: the exponential reaching law r = η s(σ) + kσ
//! (Gao & Hung 1993), s = sign, or sat(σ/φ) when `phi` is given.

use super::{PHI, SwitchingKind};
use dobc_controllers::{Exponential, ReachingLaw, Saturation, Sign};
use dobc_core::{ParameterError, Scalar, lit};

pub(super) const KIND: SwitchingKind = SwitchingKind {
    name: "exponential",
    summary: "reaching law eta s(sigma) + k sigma, s = sign or sat(sigma/phi) (Gao & Hung 1993)",
    kind_note: "",
    keys: &[("k", "exponential reaching: proportional gain k > 0"), PHI],
};

/// η s(σ) + kσ, k > 0: s = sign without `phi`, sat(σ/φ) with it.
pub(super) fn build<T: Scalar>(k: f64, phi: Option<f64>) -> Result<ReachingLaw<T>, ParameterError> {
    Ok(match phi {
        None => ReachingLaw::ExponentialSign(Exponential::new(lit(k), Sign)?),
        Some(phi) => {
            let sat = Saturation::new(lit(phi))?;
            ReachingLaw::ExponentialSaturation(Exponential::new(lit(k), sat)?)
        }
    })
}
