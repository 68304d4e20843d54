//! `kind = "sto"`: the super-twisting estimator (Levant 1998, 2003).

use super::{ObserverDesign, ObserverKind, err};
use crate::spec_observer::SpecObserver;
use crate::{DisturbanceTerm, ObserverSpec, ScenarioError, ScenarioSpec};
use dobc_core::{Scalar, lit};
use dobc_observers::SuperTwistingObserver;

pub(super) const KIND: ObserverKind = ObserverKind {
    name: "sto",
    label: "super-twisting",
    summary: "super-twisting estimator, Levant's gains (Levant 1998, 2003)",
    kind_note: "",
    keys: &[("rate_bound", "L >= |d(g d)/dt|, bound on the lumped disturbance's rate")],
    compared_by_default: true,
    design,
};

/// The super-twisting estimator for the rate bound L.
pub(super) fn build<T: Scalar, const N: usize>(rate_bound: f64) -> Result<SpecObserver<T, N>, ScenarioError> {
    Ok(SpecObserver::Sto(
        SuperTwistingObserver::new(lit(rate_bound)).map_err(err)?,
    ))
}

/// 2 × the bound of the disturbance's explicit time rate (Σ |a| ω over the
/// sinusoids and gyro forcings, |slope| over the ramps), at least λ²: its
/// state-dependent rate is not known in advance.
pub(crate) fn rate_bound(spec: &ScenarioSpec, d: &ObserverDesign) -> f64 {
    let explicit: f64 =
        spec.truth
            .disturbance
            .iter()
            .map(|term| match *term {
                DisturbanceTerm::Sinusoid { amplitude, omega, .. }
                | DisturbanceTerm::GyroForcing { amplitude, omega } => (amplitude * omega).abs(),
                DisturbanceTerm::Ramp { slope } => slope.abs(),
                _ => 0.0,
            })
            .sum();
    (2.0 * explicit).max(d.lambda * d.lambda)
}

/// L = [`rate_bound`], Levant's k1 = 1.5√L, k2 = 1.1L.
fn design(spec: &mut ScenarioSpec, d: &ObserverDesign) -> Result<String, String> {
    let l = rate_bound(spec, d);
    spec.observer = ObserverSpec::Sto { rate_bound: l };
    Ok(format!(
        "L = {l} (k1 = 1.5 sqrt(L) = {:.4}, k2 = 1.1 L = {:.4})",
        1.5 * l.sqrt(),
        1.1 * l
    ))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn the_rate_bound_is_twice_the_explicit_rate() {
        // d = 0.5 + 0.3 sin 2t: 2 × 0.6.
        let tracking = crate::canonical("pendulum-tracking").unwrap();
        assert_eq!(rate_bound(&tracking, &ObserverDesign::of(&tracking)), 1.2);
    }
}
