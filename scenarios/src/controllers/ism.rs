//! `kind = "ism"`: eq. (14) on the integral surface.

use super::smc::Eq14;
use super::{C, ControllerKind, ControllerVariant, ETA, KAPPA, MIN_GAIN, SmcDesign, err, other_kind, smc_gains};
use crate::build::vector;
use crate::switching::switching;
use crate::{ControllerSpec, ObserverDesign, ScenarioError, ScenarioSpec, SwitchingSpec};
use dobc_controllers::{IntegralSurface, ReachingLaw, SmcController};
use dobc_core::Scalar;

pub(super) const KIND: ControllerKind = ControllerKind {
    name: "ism",
    label: "ISM",
    summary: "eq. (14) on the integral sliding surface (Utkin & Shi 1996)",
    kind_note: "",
    keys: &[
        C,
        ("nominal_gains", "integral surface: the nominal state feedback's gains"),
        ETA,
        KAPPA,
        MIN_GAIN,
    ],
    variants: &[ControllerVariant {
        name: "ism",
        label: "ISM",
        summary: "eq. (14) on the integral sliding surface (Utkin & Shi 1996), nominal poles at -2, sat",
        design,
    }],
};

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

/// `ism`: the scenario's c, η, κ and φ, η sat(σ/φ), nominal poles all at
/// −2: s^n + k_n s^(n−1) + … + k_1 = (s + 2)^n.
fn design(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    let d = SmcDesign::of(spec);
    let n = d.c.len();
    // (s + 2)^n: k_{j+1} = binom(n, j) 2^(n − j).
    let mut k = Vec::with_capacity(n);
    let mut binom = 1.0_f64;
    for j in 0..n {
        k.push(binom * 2.0_f64.powi((n - j) as i32));
        binom = binom * (n - j) as f64 / (j + 1) as f64;
    }
    let text = format!(
        "c = {:?}, nominal gains {k:?} (poles at -2), eta = {}, sat(sigma/{})",
        d.c, d.eta, d.phi
    );
    spec.controller = ControllerSpec::Ism {
        c: d.c,
        nominal_gains: k,
        eta: d.eta,
        kappa: d.kappa,
        switching: SwitchingSpec::Saturation { phi: d.phi },
        min_gain: d.min_gain,
    };
    Ok(text)
}
