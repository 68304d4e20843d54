//! `kind = "sta"`: the super-twisting controller on the linear surface.

use super::{err, other_kind};
use crate::build::vector;
use crate::{ControllerSpec, ScenarioError};
use dobc_controllers::{LinearSurface, SuperTwistingController, SuperTwistingGains};
use dobc_core::{Scalar, lit};

/// The super-twisting controller with gains k1, k2.
pub(super) fn build<T: Scalar, const N: usize>(
    spec: &ControllerSpec,
) -> Result<SuperTwistingController<LinearSurface<T, N>, T>, ScenarioError> {
    let ControllerSpec::Sta { c, k1, k2, min_gain } = spec else {
        return Err(other_kind("sta"));
    };
    let surface = LinearSurface::new(vector::<T, N>("controller.c", c)?).map_err(err)?;
    let gains = SuperTwistingGains::new(lit::<T>(*k1), lit(*k2))
        .and_then(|g| g.with_min_gain(lit(*min_gain)))
        .map_err(err)?;
    Ok(SuperTwistingController::new(surface, gains))
}
