//! `kind = "ntsm"`: eq. (14) on the nonsingular terminal surface.

use super::smc::on_surface;
use super::{ControllerKind, ControllerVariant, ETA, KAPPA, MIN_GAIN, SmcDesign, err, other_kind};
use crate::{ControllerSpec, ObserverDesign, ScenarioError, ScenarioSpec, SwitchingSpec};
use dobc_controllers::{NonsingularTerminalSurface, ReachingLaw, SmcController};
use dobc_core::{Scalar, lit};

pub(super) const KIND: ControllerKind = ControllerKind {
    name: "ntsm",
    label: "NTSM",
    summary: "eq. (14) on the nonsingular terminal surface (Feng, Yu & Man 2002)",
    kind_note: "",
    keys: &[
        ("beta", "terminal surface sigma = e1 + e2^(p/q) / beta: beta > 0"),
        ("p", "odd whole number, q < p < 2q"),
        ("q", "odd whole number"),
        ETA,
        KAPPA,
        MIN_GAIN,
    ],
    variants: &[ControllerVariant {
        name: "ntsm",
        label: "NTSM",
        summary: "eq. (14) on the nonsingular terminal surface (Feng, Yu & Man 2002), beta = 2, p/q = 5/3, sign",
        design,
    }],
};

/// Eq. (14) on the nonsingular terminal surface σ = x1 + x2^{p/q}/β.
pub(super) fn build<T: Scalar>(
    spec: &ControllerSpec,
) -> Result<SmcController<NonsingularTerminalSurface<T>, ReachingLaw<T>, T>, ScenarioError> {
    let ControllerSpec::Ntsm { beta, p, q, .. } = spec else {
        return Err(other_kind("ntsm"));
    };
    let surface = NonsingularTerminalSurface::new(lit::<T>(*beta), *p, *q).map_err(err)?;
    on_surface(spec, surface)
}

/// `ntsm`: β = 2, p/q = 5/3, η sign s with the scenario's η, κ and
/// authority threshold; two states only.
fn design(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    if spec.x0.len() != 2 {
        return Err("the nonsingular terminal surface is for two states".into());
    }
    let d = SmcDesign::of(spec);
    spec.controller = ControllerSpec::Ntsm {
        beta: 2.0,
        p: 5,
        q: 3,
        eta: d.eta,
        kappa: d.kappa,
        switching: SwitchingSpec::Sign,
        min_gain: d.min_gain,
    };
    Ok(format!("beta = 2, p/q = 5/3, eta = {}, sign", d.eta))
}
