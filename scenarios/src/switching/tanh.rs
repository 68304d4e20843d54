//! `kind = "tanh"`: s(σ) = tanh(σ/φ), a smooth boundary layer.

use super::{PHI, SwitchingKind};
use dobc_controllers::{ReachingLaw, Tanh};
use dobc_core::{ParameterError, Scalar, lit};

pub(super) const KIND: SwitchingKind = SwitchingKind {
    name: "tanh",
    summary: "s(sigma) = tanh(sigma/phi), a smooth boundary layer",
    kind_note: "",
    keys: &[PHI],
};

/// tanh(σ/φ), φ > 0.
pub(super) fn build<T: Scalar>(phi: f64) -> Result<ReachingLaw<T>, ParameterError> {
    Ok(ReachingLaw::Tanh(Tanh::new(lit(phi))?))
}
