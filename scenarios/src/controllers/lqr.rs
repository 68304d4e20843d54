//! `kind = "lqr"`: the LQR baseline, its gain from the Riccati equation of
//! the scenario's plant linearised at x* = 0, u* = 0 (method §10.6).

use super::{ControllerKind, ControllerVariant, SmcDesign, err, other_kind};
use crate::build::{N, vector};
use crate::spec_plant::SpecPlant;
use crate::{ControllerSpec, ObserverDesign, ScenarioError, ScenarioSpec};
use dobc_controllers::LqrController;
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{Scalar, lit};
use dobc_design::{Linearisation, linearise, lqr};

pub(super) const KIND: ControllerKind = ControllerKind {
    name: "lqr",
    label: "LQR",
    summary: "LQR baseline on the plant linearised at x = 0, with the linear model's tracking feedforward and d_hat",
    kind_note: "",
    keys: &[
        ("state_weights", "diagonal of Q in the cost x^T Q x + R u^2, each >= 0"),
        ("input_weight", "R > 0 in the cost x^T Q x + R u^2"),
    ],
    variants: &[ControllerVariant {
        name: "lqr",
        label: "LQR",
        summary: "LQR baseline, Q = diag(c1^4, 2 c1^2), R = 1 (on a double integrator: both poles at -c1)",
        design,
    }],
};

/// The linearisation of `plant` at x* = 0, u* = 0, refused (naming
/// `plant`) when x = 0 is not an equilibrium of the nominal model.
fn at_origin<T: Scalar>(plant: &SpecPlant<T>) -> Result<Linearisation<N>, ScenarioError> {
    let lin = linearise(plant, &SVector::zeros(), 0.0).map_err(|e| ScenarioError::invalid("plant", e.to_string()))?;
    if lin.residual.iter().any(|r| *r != 0.0) {
        return Err(ScenarioError::invalid(
            "plant",
            format!(
                "x = 0, u = 0 is not an equilibrium of the nominal model (f(0) = {:?}), the LQR's operating point",
                lin.residual.as_slice()
            ),
        ));
    }
    Ok(lin)
}

/// The linearisation at x* = 0, u* = 0 of the spec's plant (the
/// pendulum's or the gyro's; another plant is an error naming
/// `plant.kind`).
pub(super) fn paper_linearisation(spec: &ScenarioSpec) -> Result<Linearisation<N>, ScenarioError> {
    match crate::run::paper_plant::<f64>(spec)? {
        Some(plant) => at_origin(&plant),
        None => Err(ScenarioError::invalid(
            "plant.kind",
            "the LQR and PID rules linearise the 2-state plants (pendulum, gyro)",
        )),
    }
}

/// The LQR controller of the spec on `plant`: K = R⁻¹bᵀP from the CARE of
/// the linearisation (A, b) at the origin with Q = diag(`state_weights`),
/// R = `input_weight`, and the feedforward of the linearisation's last
/// row. A weight out of bounds is an error naming it; an LQR problem
/// without a stabilising solution (e.g. (A, b) not stabilisable) is an
/// error naming `controller.state_weights` with the solver's reason (the
/// uncontrollable eigenvalue).
pub(super) fn build<T: Scalar>(
    spec: &ControllerSpec,
    plant: &SpecPlant<T>,
) -> Result<LqrController<T, N>, ScenarioError> {
    let ControllerSpec::Lqr {
        state_weights,
        input_weight,
    } = spec
    else {
        return Err(other_kind("lqr"));
    };
    let weights = vector::<f64, N>("controller.state_weights", state_weights)?;
    if let Some(i) = weights.iter().position(|w| *w < 0.0) {
        return Err(ScenarioError::invalid(
            format!("controller.state_weights[{i}]"),
            format!("{} must be >= 0", weights[i]),
        ));
    }
    if !(input_weight.is_finite() && *input_weight > 0.0) {
        return Err(ScenarioError::invalid(
            "controller.input_weight",
            format!("{input_weight} must be finite and > 0"),
        ));
    }
    let lin = at_origin(plant)?;
    let q = SMatrix::<f64, N, N>::from_diagonal(&weights);
    let design = lqr(&lin.a, &lin.b, &q, *input_weight)
        .map_err(|e| ScenarioError::invalid("controller.state_weights", e.to_string()))?;
    let a_last = SVector::<T, N>::from_fn(|j, _| lit(lin.a[(N - 1, j)]));
    LqrController::new(SVector::<T, N>::from_fn(|i, _| lit(design.gain[i])))
        .and_then(|c| c.with_feedforward(a_last, lit(lin.b[N - 1])))
        .map_err(err)
}

/// `lqr`: Q = diag(c1⁴, 2c1²), R = 1 from the scenario's surface c. On the
/// double integrator ẍ = u these weights give k1 = c1², k2 = 2c1, so
/// (s + c1)²: both poles at the sliding dynamics' pole −c1.
fn design(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    let d = SmcDesign::of(spec);
    if d.c.len() != 2 {
        return Err("the rule weighs the 2 states of the paper's plants".into());
    }
    let c1 = d.c[0];
    let state_weights = vec![c1.powi(4), 2.0 * c1 * c1];
    let text = format!("Q = diag({state_weights:?}), R = 1");
    spec.controller = ControllerSpec::Lqr {
        state_weights,
        input_weight: 1.0,
    };
    Ok(text)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn the_rule_s_weights_put_a_double_integrator_s_poles_at_minus_c1() {
        // method §10.5: Q = diag(c1⁴, 2c1²), R = 1 on ẍ = u give K = (c1², 2c1).
        let a = SMatrix::<f64, 2, 2>::new(0.0, 1.0, 0.0, 0.0);
        let b = SVector::<f64, 2>::new(0.0, 1.0);
        for c1 in [0.5_f64, 1.0, 3.0] {
            let q = SMatrix::<f64, 2, 2>::from_diagonal(&SVector::<f64, 2>::new(c1.powi(4), 2.0 * c1 * c1));
            let k = lqr(&a, &b, &q, 1.0).unwrap().gain;
            // The CARE solve's residual is at rounding (dobc-design's tests).
            assert!((k[0] - c1 * c1).abs() <= 1e-9 * c1 * c1, "{c1}: {k}");
            assert!((k[1] - 2.0 * c1).abs() <= 1e-9 * c1, "{c1}: {k}");
        }
    }

    #[test]
    fn the_pendulum_s_linearisation_at_the_origin_is_the_closed_form() {
        // Eq. (39) at x = 0: a21 = g/(l(4/3 − m/(mc + m))),
        // b2 = 1/((mc + m) l (4/3 − m/(mc + m))).
        let lin = paper_linearisation(&crate::canonical("pendulum-tracking").unwrap()).unwrap();
        let den = 0.5 * (4.0 / 3.0 - 0.1 / 1.1);
        assert!((lin.a[(1, 0)] - 9.8 / den).abs() <= 1e-12 * 9.8 / den);
        assert!((lin.b[1] - 1.0 / (1.1 * den)).abs() <= 1e-12 / (1.1 * den));
        assert_eq!(
            (lin.a[(0, 0)], lin.a[(0, 1)], lin.a[(1, 1)], lin.b[0]),
            (0.0, 1.0, 0.0, 0.0)
        );
    }
}
