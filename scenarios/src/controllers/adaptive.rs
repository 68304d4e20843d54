//! `kind = "adaptive"`: the adaptive controller of eq. (25), with or
//! without the Δu bound estimator of eq. (28); its pieces (basis, laws)
//! are built by `crate::adaptive`.

use super::smc::Eq14;
use super::{C, ControllerKind, ETA, KAPPA, MIN_GAIN, other_kind, smc};
use crate::adaptive;
use crate::build::N;
use crate::spec_controller::{BuiltController, SpecAdaptive, SpecAdaptive10, SpecAdaptive25, SpecBoundEstimator};
use crate::{BoundEstimatorSpec, ControllerSpec, ScenarioError};
use dobc_controllers::{
    InputBoundEstimator, LinearSurface, NoBoundEstimator, ReachingLaw, SmcController, SquaredStates,
};
use dobc_core::Scalar;

pub(super) const KIND: ControllerKind = ControllerKind {
    name: "adaptive",
    label: "adaptive SMC",
    summary: "the adaptive controller of eq. (25) with the laws of eqs. (26)-(28) (Theorem 2)",
    kind_note: "(eq. 25)",
    keys: &[
        C,
        ETA,
        KAPPA,
        MIN_GAIN,
        ("approximator.nodes.count", "number of nodes K"),
        ("approximator.nodes.from", "first centre coordinate"),
        ("approximator.nodes.to", "last centre coordinate"),
        ("approximator.nodes.width", "common Gaussian width b"),
        ("approximator.nodes.per_axis", "points per axis (K = per_axis^n)"),
        ("approximator.nodes.lower", "lower corner of the grid"),
        ("approximator.nodes.upper", "upper corner of the grid"),
        ("approximator.nodes.centres", "one centre (n coordinates) per node"),
        ("approximator.nodes.widths", "one width per node"),
        ("weight_law.max_norm", "projection onto ||W_hat||_F <= max_norm"),
        ("weight_law.leakage", LEAKAGE),
        ("weight_law.dead_zone", DEAD_ZONE),
        ("weight_law.gamma.scale", "Gamma = scale I"),
        ("weight_law.gamma.values", "Gamma = diag(values)"),
        (
            "weight_law.gamma.rows",
            "Gamma, row by row (symmetric positive definite)",
        ),
        ("error_law.k", "adaptation rate k > 0 of eps_hat (eq. 27)"),
        ("error_law.leakage", LEAKAGE),
        ("error_law.dead_zone", DEAD_ZONE),
        ("bound_estimator.leakage", LEAKAGE),
        ("bound_estimator.dead_zone", DEAD_ZONE),
        ("bound_estimator.lambda.scale", "Lambda = scale I"),
        ("bound_estimator.lambda.values", "Lambda = diag(values)"),
        (
            "bound_estimator.lambda.rows",
            "Lambda, row by row (symmetric positive definite)",
        ),
    ],
    // Compare derives no eq. (25) design: its approximator and laws are
    // the scenario's own (`dobc compare --controllers scenario`).
    variants: &[],
};

/// The comment of each learning law's σ-modification rate.
const LEAKAGE: &str = "sigma-modification rate >= 0";
/// The comment of each learning law's dead zone.
const DEAD_ZONE: &str = "no learning while |sigma| < dead_zone";

/// Eq. (25) with the spec's node count (one of
/// [`crate::SUPPORTED_NODE_COUNTS`]). The values are checked in the order
/// of the file: the eq. (14) base, the nodes, the laws, the bound estimator.
pub(super) fn build<T: Scalar>(spec: &ControllerSpec) -> Result<BuiltController<T>, ScenarioError> {
    let ControllerSpec::Adaptive { c, approximator, .. } = spec else {
        return Err(other_kind("adaptive"));
    };
    let p = Eq14::of(spec)?;
    let base = smc::<T, N>(c, p.eta, p.kappa, p.switching, p.min_gain)?;
    let k = adaptive::node_count(approximator)?;
    // One arm per entry of SUPPORTED_NODE_COUNTS.
    match k {
        10 => Ok(BuiltController::Adaptive10(with_nodes::<T, 10, _>(
            spec,
            base,
            SpecAdaptive10::Plain,
            SpecAdaptive10::Bounded,
        )?)),
        25 => Ok(BuiltController::Adaptive25(with_nodes::<T, 25, _>(
            spec,
            base,
            SpecAdaptive25::Plain,
            SpecAdaptive25::Bounded,
        )?)),
        _ => Err(ScenarioError::invalid(
            "controller.approximator.nodes",
            format!("{k} nodes are not compiled in"),
        )),
    }
}

/// The base of eq. (25): eq. (14) on the linear surface.
type Base<T> = SmcController<LinearSurface<T, N>, ReachingLaw<T>, T>;

/// Eq. (25) with K nodes, wrapped by `plain` without a bound estimator and
/// by `bounded` with the one of eq. (28).
fn with_nodes<T: Scalar, const K: usize, C>(
    spec: &ControllerSpec,
    base: Base<T>,
    plain: fn(SpecAdaptive<T, K, NoBoundEstimator>) -> C,
    bounded: fn(SpecAdaptive<T, K, SpecBoundEstimator<T>>) -> C,
) -> Result<C, ScenarioError> {
    let ControllerSpec::Adaptive {
        approximator,
        weight_law,
        error_law,
        bound_estimator,
        ..
    } = spec
    else {
        return Err(other_kind("adaptive"));
    };
    let approximator = adaptive::approximator::<T, K>(approximator)?;
    let weight_law = adaptive::weight_law::<T, K>(weight_law)?;
    let error_law = adaptive::error_law::<T>(error_law)?;
    Ok(match bound_estimator {
        None => plain(SpecAdaptive::new(
            base,
            approximator,
            weight_law,
            error_law,
            NoBoundEstimator,
        )),
        Some(b) => bounded(SpecAdaptive::new(base, approximator, weight_law, error_law, bound(b)?)),
    })
}

/// The bound estimator of eq. (28), ψ = squared states.
fn bound<T: Scalar>(b: &BoundEstimatorSpec) -> Result<crate::spec_controller::SpecBoundEstimator<T>, ScenarioError> {
    Ok(InputBoundEstimator::new(
        SquaredStates,
        adaptive::input_bound_law::<T>(b)?,
    ))
}
