//! The controller builders: one file per `[controller] kind` a scenario
//! file can name (method §7), each turning its [`ControllerSpec`] variant
//! into a run-time dispatched controller (the typed controller in its arm;
//! [`BuiltController`] says which of the three enums). The comments of the controller keys stay in
//! `config.rs`'s key table, shared by kinds that share keys.
//!
//! To add a controller: a variant of [`ControllerSpec`], a file here with
//! its builder and its arm in [`spec_controller`] (and in
//! [`chain_controller`] when it is defined for every state size), and its
//! variant (and its state's) in the enums of `spec_controller.rs`.

mod adaptive;
mod ism;
mod ntsm;
mod open_loop;
mod smc;
mod sta;

use crate::spec_controller::{BuiltController, SpecChainController, SpecController};
use crate::{ControllerSpec, ScenarioError};
use dobc_core::Scalar;

pub(crate) use smc::{gains as smc_gains, linear as smc};

/// The run-time dispatched controller of `spec` for the paper's 2-state
/// plants (one arm per kind).
pub(crate) fn spec_controller<T: Scalar>(spec: &ControllerSpec) -> Result<BuiltController<T>, ScenarioError> {
    let small = match spec {
        ControllerSpec::OpenLoop => SpecController::OpenLoop(open_loop::build()),
        ControllerSpec::Smc { .. } => SpecController::Smc(smc::build(spec)?),
        ControllerSpec::Ism { .. } => SpecController::Ism(ism::build(spec)?),
        ControllerSpec::Ntsm { .. } => SpecController::Ntsm(ntsm::build(spec)?),
        ControllerSpec::Sta { .. } => SpecController::Sta(sta::build(spec)?),
        ControllerSpec::Adaptive { .. } => return adaptive::build(spec),
    };
    Ok(BuiltController::Small(small))
}

/// The run-time dispatched controller of `spec` for a plant of `M` states
/// named `plant` (the kinds of [`SpecChainController`]; the others are an
/// error naming `controller.kind` and why).
pub(crate) fn chain_controller<T: Scalar, const M: usize>(
    spec: &ControllerSpec,
    plant: &str,
) -> Result<SpecChainController<T, M>, ScenarioError> {
    let refuse = |why: String| Err(ScenarioError::invalid("controller.kind", why));
    Ok(match spec {
        ControllerSpec::OpenLoop => SpecChainController::OpenLoop(open_loop::build()),
        ControllerSpec::Smc { .. } => SpecChainController::Smc(smc::build(spec)?),
        ControllerSpec::Ism { .. } => SpecChainController::Ism(ism::build(spec)?),
        ControllerSpec::Sta { .. } => SpecChainController::Sta(sta::build(spec)?),
        ControllerSpec::Ntsm { .. } => {
            return refuse(format!(
                "\"ntsm\": the nonsingular terminal surface sigma = e1 + e2^(p/q)/beta is a second-order \
                 design, and the {plant} plant has {M} states (use \"smc\", \"ism\" or \"sta\")"
            ));
        }
        ControllerSpec::Adaptive { .. } => {
            return refuse(format!(
                "\"adaptive\": the scenario runner compiles eq. (25) for the 2-state plants (pendulum, gyro) \
                 only, and the {plant} plant has {M} states (compose AdaptiveSmcController in Rust for it)"
            ));
        }
    })
}

/// A constructor's error, under `controller.`.
fn err(e: dobc_core::ParameterError) -> ScenarioError {
    ScenarioError::parameter("controller", e)
}

/// The error of a builder handed another kind's spec (the dispatch in
/// [`spec_controller`] hands each its own).
fn other_kind(kind: &str) -> ScenarioError {
    ScenarioError::invalid("controller.kind", format!("not the {kind} controller"))
}
