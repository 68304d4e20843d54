//! `kind = "sta"`: the super-twisting controller on the linear surface.

use super::{C, ControllerKind, ControllerVariant, MIN_GAIN, SmcDesign, err, other_kind};
use crate::build::vector;
use crate::{ControllerSpec, ObserverDesign, ScenarioError, ScenarioSpec};
use dobc_controllers::{LinearSurface, SuperTwistingController, SuperTwistingGains};
use dobc_core::{Scalar, lit};

pub(super) const KIND: ControllerKind = ControllerKind {
    name: "sta",
    label: "super-twisting",
    summary: "super-twisting controller (Levant 1993) on sigma = c^T e",
    kind_note: "",
    keys: &[
        C,
        ("k1", "super-twisting gain k1 > 0 on |sigma|^(1/2) sign(sigma)"),
        ("k2", "super-twisting integral gain k2 > 0"),
        MIN_GAIN,
    ],
    variants: &[ControllerVariant {
        name: "sta",
        label: "super-twisting",
        summary: "super-twisting controller (Levant 1993), k1 = 3, k2 = 4",
        design,
    }],
};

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

/// `sta`: the scenario's surface c, k1 = 3, k2 = 4 (the gains `dobc verify
/// pendulum-tracking-sta` checks).
fn design(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    let d = SmcDesign::of(spec);
    let text = format!("c = {:?}, k1 = 3, k2 = 4", d.c);
    spec.controller = ControllerSpec::Sta {
        c: d.c,
        k1: 3.0,
        k2: 4.0,
        min_gain: d.min_gain,
    };
    Ok(text)
}
