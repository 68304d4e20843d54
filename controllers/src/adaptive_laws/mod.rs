//! The adaptive laws of Theorem 2, eqs. (26)–(28), as
//! [`dobc_core::AdaptiveLaw`] implementations.
//!
//! Each law is the paper's by default. The standard robustness fixes of
//! Remark 5 ([method §5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229)) are options, off by default: a dead zone |σ| < δ in
//! which the law stops learning, σ-modification (leakage) −ν·gain·θ̂, and for
//! Ŵ a projection onto ‖Ŵ‖_F ≤ M (the set Ω_f after eq. 23).

mod error_bound;
mod gain_matrix;
mod input_bound;
mod modification;
mod weight;

pub use error_bound::{ErrorBoundLaw, ErrorBoundSignal};
pub use gain_matrix::require_symmetric_positive_definite;
pub use input_bound::{InputBoundLaw, InputBoundSignal};
pub use modification::Modification;
pub use weight::{WeightLaw, WeightSignal};
