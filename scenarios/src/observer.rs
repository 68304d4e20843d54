//! From the observer section of a spec to the typed observers (method §10).
//!
//! The exosystem observers carry their dimension m in their type; the
//! runner dispatches on m over [`SUPPORTED_EXOSYSTEM_STATES`] (each entry
//! is one more monomorphised closed loop per plant and controller).

use crate::ScenarioError;
use crate::build::{N, vector};
use crate::spec::ObserverSpec;
use dobc_core::{Scalar, lit};
use dobc_observers::{ExosystemObserver, ExtendedStateObserver, LinearGain, Ndo, SuperTwistingObserver};

/// The exosystem dimensions m compiled into the runner: a harmonic observer
/// with m = (1 if constant) + 2k states (k frequencies), or a higher-order
/// observer of degree r = m − 1.
pub const SUPPORTED_EXOSYSTEM_STATES: &[usize] = &[2, 3, 4, 5];

fn err(e: dobc_core::ParameterError) -> ScenarioError {
    ScenarioError::parameter("observer", e)
}

/// The NDO with p(x) = lᵀx.
pub(crate) fn ndo<T: Scalar>(l: &[f64]) -> Result<Ndo<LinearGain<T, N>>, ScenarioError> {
    Ok(Ndo::new(LinearGain::new(vector::<T>("observer.l", l)?).map_err(err)?))
}

/// The ESO of bandwidth ω0.
pub(crate) fn eso<T: Scalar>(bandwidth: f64) -> Result<ExtendedStateObserver<T>, ScenarioError> {
    ExtendedStateObserver::new(lit(bandwidth)).map_err(err)
}

/// The super-twisting estimator for the rate bound L.
pub(crate) fn sto<T: Scalar>(rate_bound: f64) -> Result<SuperTwistingObserver<T>, ScenarioError> {
    SuperTwistingObserver::new(lit(rate_bound)).map_err(err)
}

/// The number of exosystem states the spec asks for (harmonic or
/// higher-order), or `None` for the other observers.
pub(crate) fn exosystem_states(spec: &ObserverSpec) -> Option<usize> {
    match spec {
        ObserverSpec::Harmonic { constant, omegas, .. } => Some(usize::from(*constant) + 2 * omegas.len()),
        ObserverSpec::HoNdo { poles, .. } => Some(poles.len()),
        _ => None,
    }
}

/// The exosystem observer of m = `M` states the spec describes.
pub(crate) fn exosystem<T: Scalar, const M: usize>(
    spec: &ObserverSpec,
) -> Result<ExosystemObserver<T, M>, ScenarioError> {
    let poles = |p: &[f64]| -> Result<[T; M], ScenarioError> {
        if p.len() != M {
            return Err(ScenarioError::invalid(
                "observer.poles",
                format!("expected {M} values (one per exosystem state), got {}", p.len()),
            ));
        }
        Ok(std::array::from_fn(|i| lit(p[i])))
    };
    match spec {
        ObserverSpec::Harmonic {
            constant,
            omegas,
            poles: p,
            channel_gain,
        } => {
            let w: Vec<T> = omegas.iter().map(|&w| lit(w)).collect();
            ExosystemObserver::harmonic(*constant, &w, &poles(p)?, lit(*channel_gain)).map_err(err)
        }
        ObserverSpec::HoNdo { poles: p, channel_gain } => {
            ExosystemObserver::polynomial(&poles(p)?, lit(*channel_gain)).map_err(err)
        }
        _ => Err(ScenarioError::invalid("observer.kind", "not an exosystem observer")),
    }
}
