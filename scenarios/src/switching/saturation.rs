//! `kind = "saturation"`: s(σ) = sat(σ/φ), the boundary layer of eq. (40).

use super::{PHI, SwitchingKind};
use dobc_controllers::{ReachingLaw, Saturation};
use dobc_core::{ParameterError, Scalar, lit};

pub(super) const KIND: SwitchingKind = SwitchingKind {
    name: "saturation",
    summary: "s(sigma) = sat(sigma/phi), eq. (40)",
    kind_note: "(eq. 40)",
    keys: &[PHI],
};

/// sat(σ/φ), φ > 0.
pub(super) fn build<T: Scalar>(phi: f64) -> Result<ReachingLaw<T>, ParameterError> {
    Ok(ReachingLaw::Saturation(Saturation::new(lit(phi))?))
}
