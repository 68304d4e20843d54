//! `kind = "pid"`: the PID baseline with an actuator limit and
//! back-calculation anti-windup (method §10.7).

use super::lqr::paper_linearisation;
use super::{ControllerKind, ControllerVariant, SmcDesign, err, other_kind};
use crate::{ControllerSpec, ObserverDesign, ScenarioError, ScenarioSpec};
use dobc_controllers::{AntiWindup, PidController};
use dobc_core::{Scalar, lit};

pub(super) const KIND: ControllerKind = ControllerKind {
    name: "pid",
    label: "PID",
    summary: "PID baseline on e1 with optional actuator limit and back-calculation anti-windup (Astrom & Hagglund)",
    kind_note: "",
    keys: &[
        ("kp", "proportional gain kp >= 0 on x_d1 - x1"),
        ("ki", "integral gain ki >= 0"),
        ("kd", "derivative gain kd >= 0 on x_d2 - x2"),
        ("u_max", "optional actuator limit |u| <= u_max, u_max > 0"),
        (
            "tracking_time",
            "optional back-calculation anti-windup time T_t > 0 (needs u_max)",
        ),
    ],
    variants: &[ControllerVariant {
        name: "pid",
        label: "PID",
        summary: "PID baseline, its linearised loop's three poles at -3 c1 (3x the sliding dynamics' rate)",
        design,
    }],
};

/// The PID controller of the spec: gains ≥ 0, and with `u_max` the limit
/// and, with `tracking_time`, back-calculation.
pub(super) fn build<T: Scalar>(spec: &ControllerSpec) -> Result<PidController<T>, ScenarioError> {
    let ControllerSpec::Pid {
        kp,
        ki,
        kd,
        u_max,
        tracking_time,
    } = spec
    else {
        return Err(other_kind("pid"));
    };
    let pid = PidController::new(lit::<T>(*kp), lit(*ki), lit(*kd)).map_err(err)?;
    match (u_max, tracking_time) {
        (None, None) => Ok(pid),
        (None, Some(_)) => Err(ScenarioError::invalid(
            "controller.tracking_time",
            "the anti-windup acts on a limited actuator: set controller.u_max too",
        )),
        (Some(max), t) => {
            let anti_windup = match t {
                None => AntiWindup::None,
                Some(t) => AntiWindup::BackCalculation { tracking_time: lit(*t) },
            };
            pid.with_limit(lit(*max), anti_windup).map_err(err)
        }
    }
}

/// `pid`: on the plant linearised at x = 0, ë1 = a21 e1 + a22 ė1 + b2 u
/// (the companion form's last row) with u = −kp e1 − ki ∫e1 − kd ė1 has
/// the characteristic polynomial s³ + (b2 kd − a22) s² + (b2 kp − a21) s +
/// b2 ki; the rule matches it to (s + λ)³ with λ = 3c1, three times the
/// rate of the scenario's sliding dynamics ė1 = −c1 e1: kd = (3λ + a22)/b2,
/// kp = (3λ² + a21)/b2, ki = λ³/b2. The PID has neither the
/// reference's feedforward nor d̂, so the error is driven through
/// s/(s + λ)³ by a21 x_d1 − ẍ_d1 + g d; with λ = c1 that gain,
/// (1 + λ²)^{−3/2} = 0.35 at ω = 1, let pendulum-tracking's error grow
/// into the nonlinear range, where the pole fell (method §10.7). No
/// limit. `Err` when a gain comes out negative or b2 ≤ 0.
fn design(spec: &mut ScenarioSpec, _d: &ObserverDesign) -> Result<String, String> {
    let d = SmcDesign::of(spec);
    if d.c.len() != 2 {
        return Err("the rule places the poles of a 2-state plant's linearisation".into());
    }
    let lin = paper_linearisation(spec).map_err(|e| e.to_string())?;
    let (a21, a22, b2) = (lin.a[(1, 0)], lin.a[(1, 1)], lin.b[1]);
    if !(b2 > 0.0 && lin.a[(0, 0)] == 0.0 && lin.a[(0, 1)] == 1.0 && lin.b[0] == 0.0) {
        return Err(format!(
            "the linearisation at x = 0 is not in companion form with b2 > 0 (b2 = {b2})"
        ));
    }
    let lambda = 3.0 * d.c[0];
    let (kp, ki, kd) = (
        (3.0 * lambda * lambda + a21) / b2,
        lambda.powi(3) / b2,
        (3.0 * lambda + a22) / b2,
    );
    if !(kp >= 0.0 && ki >= 0.0 && kd >= 0.0) {
        return Err(format!(
            "the poles at -c1 = {} need a negative gain (kp = {kp}, ki = {ki}, kd = {kd})",
            -lambda
        ));
    }
    spec.controller = ControllerSpec::Pid {
        kp,
        ki,
        kd,
        u_max: None,
        tracking_time: None,
    };
    Ok(format!(
        "kp = {kp:.4}, ki = {ki:.4}, kd = {kd:.4} (poles at {})",
        -lambda
    ))
}
