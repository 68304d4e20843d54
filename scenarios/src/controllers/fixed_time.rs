//! `kind = "fixed-time"`: eq. (14) on the fixed-time surface
//! s = e2 + α e1^p + β e1^q (Polyakov 2012; method §10.2).

use super::smc::on_surface;
use super::{ControllerKind, ControllerVariant, ETA, KAPPA, MIN_GAIN, SmcDesign, err, other_kind};
use crate::{ControllerSpec, ObserverDesign, ScenarioError, ScenarioSpec, SwitchingSpec};
use dobc_controllers::{FixedTimeSurface, ReachingLaw, SmcController};
use dobc_core::{Scalar, lit};

pub(super) const KIND: ControllerKind = ControllerKind {
    name: "fixed-time",
    label: "fixed-time",
    summary: "eq. (14) on the fixed-time surface s = e2 + alpha e1^p + beta e1^q (Polyakov 2012)",
    kind_note: "",
    keys: &[
        ("low_gain", "fixed-time surface: alpha > 0 on |e1|^p sign(e1)"),
        ("low_power", "fixed-time surface: p in [1/2, 1)"),
        ("high_gain", "fixed-time surface: beta > 0 on |e1|^q sign(e1)"),
        ("high_power", "fixed-time surface: q > 1"),
        ETA,
        KAPPA,
        MIN_GAIN,
    ],
    variants: &[ControllerVariant {
        name: "fixed-time",
        label: "fixed-time",
        summary: "eq. (14) on the fixed-time surface (Polyakov 2012), alpha = beta = 2 c1, p = 3/4, q = 5/4, sign",
        design,
    }],
};

/// Eq. (14) on the fixed-time surface.
pub(super) fn build<T: Scalar>(
    spec: &ControllerSpec,
) -> Result<SmcController<FixedTimeSurface<T>, ReachingLaw<T>, T>, ScenarioError> {
    let ControllerSpec::FixedTime {
        low_gain,
        low_power,
        high_gain,
        high_power,
        ..
    } = spec
    else {
        return Err(other_kind("fixed-time"));
    };
    // The surface's parameter names are its own (alpha, beta, p, q); the
    // file's keys are named in the error.
    let surface = FixedTimeSurface::new(lit::<T>(*low_gain), lit(*high_gain), lit(*low_power), lit(*high_power))
        .map_err(|mut e| {
            e.name = match e.name.as_str() {
                "alpha" => "low_gain",
                "beta" => "high_gain",
                "p" => "low_power",
                _ => "high_power",
            }
            .into();
            err(e)
        })?;
    on_surface(spec, surface)
}

/// `fixed-time`: α = β = 2c1, p = 3/4, q = 5/4, η sign s with the
/// scenario's η, κ and authority threshold; two states only. On s = 0 the
/// error reaches 0 within Polyakov's T_max = 1/(α(1 − p)) + 1/(β(q − 1))
/// = 4/c1 from any e1 (4 s for pendulum-tracking's c1 = 1), and p = 3/4
/// keeps φ′(e1) ~ |e1|^{−1/4} mild near the singular e1 = 0 (method
/// §10.2).
fn design(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    if spec.x0.len() != 2 {
        return Err("the fixed-time surface is for two states".into());
    }
    let d = SmcDesign::of(spec);
    let gain = 2.0 * d.c[0];
    spec.controller = ControllerSpec::FixedTime {
        low_gain: gain,
        low_power: 0.75,
        high_gain: gain,
        high_power: 1.25,
        eta: d.eta,
        kappa: d.kappa,
        switching: SwitchingSpec::Sign,
        min_gain: d.min_gain,
    };
    Ok(format!(
        "alpha = beta = {gain}, p = 3/4, q = 5/4, eta = {}, sign",
        d.eta
    ))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use dobc_controllers::FixedTimeSurface;

    #[test]
    fn the_rule_s_surface_settles_within_four_over_c1() {
        // method §10.5: α = β = 2c1, p = 3/4, q = 5/4 give T_max = 4/c1.
        for c1 in [0.5_f64, 1.0, 2.0] {
            let s = FixedTimeSurface::new(2.0 * c1, 2.0 * c1, 0.75, 1.25).unwrap();
            assert!((s.settling_time_bound() - 4.0 / c1).abs() <= 1e-12 * 4.0 / c1, "{c1}");
        }
    }
}
