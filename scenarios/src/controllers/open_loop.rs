//! `kind = "open_loop"`: u ≡ 0.

use dobc_core::ZeroInput;

/// The open loop.
pub(super) fn build() -> ZeroInput {
    ZeroInput
}
