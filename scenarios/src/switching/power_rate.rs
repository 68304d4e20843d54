//! `kind = "power-rate"`: the power-rate reaching law r = η|σ|^α sign σ
//! (Gao & Hung 1993).

use super::SwitchingKind;
use dobc_controllers::{PowerRate, ReachingLaw};
use dobc_core::{ParameterError, Scalar, lit};

pub(super) const KIND: SwitchingKind = SwitchingKind {
    name: "power-rate",
    summary: "reaching law eta |sigma|^alpha sign(sigma) (Gao & Hung 1993)",
    kind_note: "",
    keys: &[("alpha", "power-rate exponent, 0 < alpha < 1")],
};

/// η|σ|^α sign σ, 0 < α < 1.
pub(super) fn build<T: Scalar>(alpha: f64) -> Result<ReachingLaw<T>, ParameterError> {
    Ok(ReachingLaw::PowerRate(PowerRate::new(lit(alpha))?))
}
