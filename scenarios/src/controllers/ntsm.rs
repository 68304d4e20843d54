//! `kind = "ntsm"`: eq. (14) on the nonsingular terminal surface.

use super::smc::Eq14;
use super::{err, other_kind, smc_gains};
use crate::build::switching;
use crate::{ControllerSpec, ScenarioError};
use dobc_controllers::{NonsingularTerminalSurface, ReachingLaw, SmcController};
use dobc_core::{Scalar, lit};

/// Eq. (14) on the nonsingular terminal surface σ = x1 + x2^{p/q}/β.
pub(super) fn build<T: Scalar>(
    spec: &ControllerSpec,
) -> Result<SmcController<NonsingularTerminalSurface<T>, ReachingLaw<T>, T>, ScenarioError> {
    let ControllerSpec::Ntsm { beta, p, q, .. } = spec else {
        return Err(other_kind("ntsm"));
    };
    let surface = NonsingularTerminalSurface::new(lit::<T>(*beta), *p, *q).map_err(err)?;
    let p = Eq14::of(spec)?;
    Ok(SmcController::new(
        surface,
        switching::<T>("controller.switching", p.switching)?,
        smc_gains::<T>(p.eta, p.kappa, p.min_gain)?,
    ))
}
