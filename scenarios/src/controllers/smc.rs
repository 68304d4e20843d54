//! `kind = "smc"`: eq. (14) on the linear surface σ = cᵀe.

use super::{err, other_kind};
use crate::build::{switching, vector};
use crate::{ControllerSpec, ScenarioError, SwitchingSpec};
use dobc_controllers::{LinearSurface, ReachingLaw, SmcController, SmcGains};
use dobc_core::{Scalar, lit};

/// Eq. (14) on the linear surface.
pub(super) fn build<T: Scalar, const N: usize>(
    spec: &ControllerSpec,
) -> Result<SmcController<LinearSurface<T, N>, ReachingLaw<T>, T>, ScenarioError> {
    let ControllerSpec::Smc { c, .. } = spec else {
        return Err(other_kind("smc"));
    };
    let p = Eq14::of(spec)?;
    linear(c, p.eta, p.kappa, p.switching, p.min_gain)
}

/// The eq. (14) values shared by the kinds built on it (and eq. 25), read
/// from the spec; each builder checks them in its own order.
pub(crate) struct Eq14<'a> {
    /// η.
    pub(crate) eta: f64,
    /// κ.
    pub(crate) kappa: f64,
    /// The switching or reaching law.
    pub(crate) switching: &'a SwitchingSpec,
    /// The control-authority threshold.
    pub(crate) min_gain: f64,
}

impl<'a> Eq14<'a> {
    /// The values of a kind built on eq. (14).
    pub(crate) fn of(spec: &'a ControllerSpec) -> Result<Self, ScenarioError> {
        match spec {
            ControllerSpec::Smc {
                eta,
                kappa,
                switching,
                min_gain,
                ..
            }
            | ControllerSpec::Ism {
                eta,
                kappa,
                switching,
                min_gain,
                ..
            }
            | ControllerSpec::Ntsm {
                eta,
                kappa,
                switching,
                min_gain,
                ..
            }
            | ControllerSpec::Adaptive {
                eta,
                kappa,
                switching,
                min_gain,
                ..
            } => Ok(Self {
                eta: *eta,
                kappa: *kappa,
                switching,
                min_gain: *min_gain,
            }),
            ControllerSpec::OpenLoop | ControllerSpec::Sta { .. } => Err(other_kind("eq. (14)")),
        }
    }
}

/// The gains of eq. (14), inside Theorem 1.
pub(crate) fn gains<T: Scalar>(eta: f64, kappa: f64, min_gain: f64) -> Result<SmcGains<T>, ScenarioError> {
    SmcGains::new(lit(eta))
        .and_then(|g| g.with_kappa(lit(kappa)))
        .and_then(|g| g.with_min_gain(lit(min_gain)))
        .map_err(err)
}

/// The eq. (14) controller on the linear surface, with gains inside
/// Theorem 1 (also the base of eq. 25).
pub(crate) fn linear<T: Scalar, const N: usize>(
    c: &[f64],
    eta: f64,
    kappa: f64,
    sw: &SwitchingSpec,
    min_gain: f64,
) -> Result<SmcController<LinearSurface<T, N>, ReachingLaw<T>, T>, ScenarioError> {
    let surface = LinearSurface::new(vector::<T, N>("controller.c", c)?).map_err(err)?;
    Ok(SmcController::new(
        surface,
        switching::<T>("controller.switching", sw)?,
        gains::<T>(eta, kappa, min_gain)?,
    ))
}
