//! `kind = "sign"`: s(σ) = sign σ, the discontinuous law of eq. (14).

use super::SwitchingKind;
use dobc_controllers::ReachingLaw;

pub(super) const KIND: SwitchingKind = SwitchingKind {
    name: "sign",
    summary: "s(sigma) = sign(sigma)",
    kind_note: "",
    keys: &[],
};

/// sign σ.
pub(super) fn build<T>() -> ReachingLaw<T> {
    ReachingLaw::Sign
}
