//! `kind = "open-loop"`: u ≡ 0.

use super::ControllerKind;
use dobc_core::ZeroInput;

pub(super) const KIND: ControllerKind = ControllerKind {
    name: "open-loop",
    label: "open loop",
    summary: "no control (u = 0)",
    kind_note: "",
    keys: &[],
    variants: &[],
};

/// The open loop.
pub(super) fn build() -> ZeroInput {
    ZeroInput
}
