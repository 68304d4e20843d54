//! The checker for the multi-input loop ([method §4.1](dobc_core::method#41-multi-input-systems),
//! [§9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)): the counterpart of the single-input claim contract,
//! pointwise check, counterexample search, trajectory check and point
//! strategies for a [`dobc_core::MultiInputLoop`], whose signals are
//! [`dobc_core::MultiInputOutput`] (σ ∈ Rᴹ, d, d̂ ∈ Rᴾ) rather than the
//! single-input [`dobc_core::LoopOutput`]. What does not depend on the
//! signals is shared with the single-input checker: [`crate::checker::claim::Bound`],
//! [`crate::checker::pointwise::Violation`], [`crate::checker::claim::ClaimError`], [`crate::checker::pointwise::require_real`],
//! the proptest configurations. Nothing here names a particular claim.

pub mod claim;
pub mod pointwise;
pub mod search;
pub mod strategies;
pub mod trajectory;
