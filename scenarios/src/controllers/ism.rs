//! `kind = "ism"`: eq. (14) on the integral surface.

use super::smc::Eq14;
use super::{err, other_kind, smc_gains};
use crate::build::{switching, vector};
use crate::{ControllerSpec, ScenarioError};
use dobc_controllers::{IntegralSurface, ReachingLaw, SmcController};
use dobc_core::Scalar;

/// Eq. (14) on the integral surface with the nominal gains of its
/// nominal loop.
pub(super) fn build<T: Scalar, const N: usize>(
    spec: &ControllerSpec,
) -> Result<SmcController<IntegralSurface<T, N>, ReachingLaw<T>, T>, ScenarioError> {
    let ControllerSpec::Ism { c, nominal_gains, .. } = spec else {
        return Err(other_kind("ism"));
    };
    let p = Eq14::of(spec)?;
    let surface = IntegralSurface::new(
        vector::<T, N>("controller.c", c)?,
        vector::<T, N>("controller.nominal_gains", nominal_gains)?,
    )
    .map_err(|mut e| {
        if let Some(rest) = e.name.strip_prefix('k') {
            e.name = format!("nominal_gains{rest}");
        }
        err(e)
    })?;
    Ok(SmcController::new(
        surface,
        switching::<T>("controller.switching", p.switching)?,
        smc_gains::<T>(p.eta, p.kappa, p.min_gain)?,
    ))
}
