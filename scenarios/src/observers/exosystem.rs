//! The exosystem observers' shared builder (harmonic and higher-order):
//! their dimension m is in their type, dispatched over
//! [`SUPPORTED_EXOSYSTEM_STATES`].

use super::err;
use crate::spec_observer::SpecObserver;
use crate::{ObserverSpec, ScenarioError};
use dobc_core::{Scalar, lit};
use dobc_observers::ExosystemObserver;

/// The exosystem dimensions m compiled into the runner: a harmonic observer
/// with m = (1 if constant) + 2k states (k frequencies), or a higher-order
/// observer of degree r = m − 1.
pub const SUPPORTED_EXOSYSTEM_STATES: &[usize] = &[2, 3, 4, 5];

/// The number of exosystem states the spec asks for (harmonic or
/// higher-order), or `None` for the other observers.
fn states(spec: &ObserverSpec) -> Option<usize> {
    match spec {
        ObserverSpec::Harmonic { constant, omegas, .. } => Some(usize::from(*constant) + 2 * omegas.len()),
        ObserverSpec::HoNdo { poles, .. } => Some(poles.len()),
        _ => None,
    }
}

/// The exosystem observer the spec describes (one arm per entry of
/// [`SUPPORTED_EXOSYSTEM_STATES`]).
pub(super) fn build<T: Scalar, const N: usize>(spec: &ObserverSpec) -> Result<SpecObserver<T, N>, ScenarioError> {
    let m = states(spec).unwrap_or(0);
    Ok(match m {
        2 => SpecObserver::Exosystem2(of::<T, 2>(spec)?),
        3 => SpecObserver::Exosystem3(of::<T, 3>(spec)?),
        4 => SpecObserver::Exosystem4(of::<T, 4>(spec)?),
        5 => SpecObserver::Exosystem5(of::<T, 5>(spec)?),
        _ => {
            return Err(ScenarioError::invalid(
                match spec {
                    ObserverSpec::HoNdo { .. } => "observer.poles",
                    _ => "observer.omegas",
                },
                format!("an exosystem of {m} states is not compiled in (supported: {SUPPORTED_EXOSYSTEM_STATES:?})"),
            ));
        }
    })
}

/// The exosystem observer of m = `M` states the spec describes.
fn of<T: Scalar, const M: usize>(spec: &ObserverSpec) -> Result<ExosystemObserver<T, M>, ScenarioError> {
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

/// −λ, −2λ, …, −mλ: distinct poles (a repeated −λ leaves t^{m−1}e^{−λt}
/// terms still large at t = 5 s).
pub(super) fn poles(m: usize, lambda: f64) -> Vec<f64> {
    (1..=m).map(|k| -(k as f64) * lambda).collect()
}

/// The keys the harmonic and higher-order observers share.
pub(super) const POLE_KEYS: [(&str, &str); 2] = [
    ("poles", "eigenvalues of the observer error matrix, real and < 0 (1/s)"),
    ("channel_gain", "disturbance gain g the poles are placed for"),
];
