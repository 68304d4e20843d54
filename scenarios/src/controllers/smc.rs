//! `kind = "smc"`: eq. (14) on the linear surface σ = cᵀe.

use super::{C, ControllerKind, ControllerVariant, ETA, KAPPA, MIN_GAIN, SmcDesign, err, other_kind};
use crate::build::vector;
use crate::switching::switching;
use crate::{ControllerSpec, ObserverDesign, ScenarioError, ScenarioSpec, SwitchingSpec};
use dobc_controllers::{LinearSurface, ReachingLaw, SmcController, SmcGains};
use dobc_core::{Scalar, lit};

pub(super) const KIND: ControllerKind = ControllerKind {
    name: "smc",
    label: "SMC",
    summary: "eq. (14) on the linear surface sigma = c^T e (eq. 2)",
    kind_note: "(eq. 14)",
    keys: &[C, ETA, KAPPA, MIN_GAIN],
    variants: &[
        ControllerVariant {
            name: "smc-sign",
            label: "SMC sign",
            summary: "eq. (14) on sigma = c^T e, eta sign(sigma)",
            design: sign,
        },
        ControllerVariant {
            name: "smc-sat",
            label: "SMC sat",
            summary: "eq. (14), eta sat(sigma/phi) (eq. 40)",
            design: sat,
        },
        ControllerVariant {
            name: "smc-tanh",
            label: "SMC tanh",
            summary: "eq. (14), eta tanh(sigma/phi)",
            design: tanh,
        },
        ControllerVariant {
            name: "smc-power-rate",
            label: "SMC power rate",
            summary: "eq. (14), power-rate reaching eta |sigma|^(1/2) sign(sigma) (Gao & Hung 1993)",
            design: power_rate,
        },
        ControllerVariant {
            name: "smc-exponential",
            label: "SMC exponential",
            summary: "eq. (14), exponential reaching eta sat(sigma/phi) + 2 sigma (Gao & Hung 1993)",
            design: exponential,
        },
    ],
};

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
            }
            | ControllerSpec::FixedTime {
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
            ControllerSpec::OpenLoop
            | ControllerSpec::Sta { .. }
            | ControllerSpec::Pid { .. }
            | ControllerSpec::Lqr { .. }
            | ControllerSpec::Twisting { .. }
            | ControllerSpec::QcSmc { .. } => Err(other_kind("eq. (14)")),
        }
    }
}

/// Eq. (14) on `surface` with the spec's switching law, η, κ and
/// authority threshold (the kinds on a surface of their own: `ntsm`,
/// `fixed-time`).
pub(crate) fn on_surface<T: Scalar, S>(
    spec: &ControllerSpec,
    surface: S,
) -> Result<SmcController<S, ReachingLaw<T>, T>, ScenarioError> {
    let p = Eq14::of(spec)?;
    Ok(SmcController::new(
        surface,
        switching::<T>("controller.switching", p.switching)?,
        gains::<T>(p.eta, p.kappa, p.min_gain)?,
    ))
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

/// Eq. (14) on the scenario's linear surface with its η, κ and authority
/// threshold, and the switching law `switching`.
fn with_switching(spec: &mut ScenarioSpec, switching: SwitchingSpec) -> Result<String, String> {
    let d = SmcDesign::of(spec);
    let text = format!("c = {:?}, eta = {}, {switching:?}", d.c, d.eta);
    spec.controller = ControllerSpec::Smc {
        c: d.c,
        eta: d.eta,
        kappa: d.kappa,
        switching,
        min_gain: d.min_gain,
    };
    Ok(text)
}

/// `smc-sign`: η sign σ.
fn sign(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    with_switching(spec, SwitchingSpec::Sign)
}

/// `smc-sat`: η sat(σ/φ), the scenario's φ.
fn sat(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    let phi = SmcDesign::of(spec).phi;
    with_switching(spec, SwitchingSpec::Saturation { phi })
}

/// `smc-tanh`: η tanh(σ/φ), the scenario's φ.
fn tanh(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    let phi = SmcDesign::of(spec).phi;
    with_switching(spec, SwitchingSpec::Tanh { phi })
}

/// `smc-power-rate`: η|σ|^{1/2} sign σ.
fn power_rate(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    with_switching(spec, SwitchingSpec::PowerRate { alpha: 0.5 })
}

/// `smc-exponential`: η sat(σ/φ) + 2σ, the scenario's φ.
fn exponential(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    let phi = SmcDesign::of(spec).phi;
    with_switching(spec, SwitchingSpec::Exponential { k: 2.0, phi: Some(phi) })
}
