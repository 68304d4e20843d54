//! `dobc verify NAME` (the `verify` feature): a canonical scenario's
//! stability claim checked with [`dobc_validation`]'s checker, along the
//! scenario's run and pointwise around it ([method §9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)).
//!
//! - [`verify_scenario`] (`theorem1.rs`): Theorem 1 (eqs. 18–19) and its
//!   input-to-state form, continuous-time or sampled-data.
//! - [`verify_adaptive_scenario`] (`adaptive.rs`): Theorem 2 (eq. 29).
//! - [`verify_super_twisting_scenario`] (`super_twisting.rs`): Moreno &
//!   Osorio's quadratic Lyapunov function.
//!
//! The claims and the checker are scenario-free (dobc-validation); this
//! module only reads a [`ScenarioSpec`], builds its loop
//! on [`Dual64`](dobc_validation::Dual64) and hands it over.

mod adaptive;
mod super_twisting;
mod theorem1;

pub use adaptive::{AdaptiveVerifyReport, verify_adaptive_scenario};
pub use super_twisting::{
    SuperTwistingCounterexample, SuperTwistingPoint, SuperTwistingVerifyReport, verify_super_twisting_scenario,
};
pub use theorem1::{RunCheck, VerifyError, VerifyOptions, VerifyReport, verify_scenario};

use crate::ScenarioSpec;
use std::any::Any;

/// [`VerifyError::StateSize`] unless the plant of `spec` has `NS` states.
fn check_state_size<const NS: usize>(spec: &ScenarioSpec) -> Result<(), VerifyError> {
    let has = spec.plant.state_size();
    if has == NS {
        Ok(())
    } else {
        Err(VerifyError::StateSize {
            name: spec.name.clone(),
            asked: NS,
            has,
        })
    }
}

/// A report `R` of the loop's `M` states as the report type `S` of the `NS`
/// states the caller asked for. The runner builds the loop at the plant's
/// state size, which [`check_state_size`] compared with `NS` first: `M` is
/// `NS`, the two types are the same and the checked downcast succeeds (a
/// mismatch would be the same [`VerifyError::StateSize`]).
fn as_asked<const M: usize, const NS: usize, R: Any, S: Any>(name: &str, report: R) -> Result<S, VerifyError> {
    let boxed: Box<dyn Any> = Box::new(report);
    boxed.downcast::<S>().map(|b| *b).map_err(|_| VerifyError::StateSize {
        name: name.to_string(),
        asked: NS,
        has: M,
    })
}
