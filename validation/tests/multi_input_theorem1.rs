//! The matrix Theorem 1 (method §4.1) on the two-link arm (method §6.2),
//! through the multi-input checker: V = ½σᵀσ + ½d̃ᵀd̃ with V̇ exact from the
//! loop's own generic code on dual numbers, pointwise, along an RK4 run, in
//! a proptest search (a shrunk counterexample for κ = 0.1, none for
//! κ = 1/4), and on random designs.

use dobc_controllers::{MultiInputSmc, MultiInputSmcGains, Saturation};
use dobc_core::nalgebra::{Matrix2, SMatrix, SVector, Vector2, Vector4};
use dobc_core::{MultiInputLoop, MultiInputPlant, MultiInputTruth, Reference, ReferencePoint, Scalar, lit};
use dobc_observers::VectorNdo;
use dobc_plants::{ConstantVectorDisturbance, TwoLinkArm};
use dobc_validation::{
    DEFAULT_RTOL, DisturbanceClass, Dual64, MultiInputFailure, MultiInputLoopPoint, MultiInputSearchFailed,
    MultiInputTheorem1, Region, Violation, check_multi_input_point, check_multi_input_trajectory, ci_config,
    deterministic_config, find_multi_input_counterexample, mechanical_designs, multi_input_loop_points,
};
use proptest::prelude::*;

const PHI: f64 = 0.05;
const LAMBDA: f64 = 2.0;
const ETA: f64 = 2.0;
const OBSERVER_GAIN: f64 = 5.0;
const D: [f64; 2] = [0.5, -0.3];

/// q_d = [0.5 sin t, 0.3 cos t] with its rates, in any scalar.
#[derive(Debug, Clone, Copy)]
struct Sinusoids;

impl<T: Scalar> Reference<T, 4> for Sinusoids {
    fn at(&self, t: T) -> ReferencePoint<T, 4> {
        let (s, c) = (t.sin(), t.cos());
        let (a, b) = (lit::<T>(0.5), lit::<T>(0.3));
        ReferencePoint {
            state: Vector4::new(a * s, b * c, a * c, -b * s),
            rate: Vector4::new(a * c, -b * s, -a * s, -b * c),
        }
    }
}

type ArmLoop<T, W> = MultiInputLoop<
    4,
    2,
    2,
    MultiInputTruth<TwoLinkArm<T>, ConstantVectorDisturbance<T, 2>>,
    VectorNdo<T, 4, 2>,
    MultiInputSmc<T, 4, 2, W>,
    Sinusoids,
>;

/// The arm under the vector NDO with p = 5 q̇ (Λ = 5 H⁻¹) and the
/// multi-input SMC on C = [2 I, I] with sat(σⱼ/0.05), η = (2, 2) and κ.
fn arm_loop(kappa: f64) -> ArmLoop<Dual64, Saturation<Dual64>> {
    let eta = Vector2::new(lit::<Dual64>(ETA), lit(ETA));
    let gains = if kappa >= 0.25 {
        MultiInputSmcGains::new(eta).unwrap().with_kappa(lit(kappa)).unwrap()
    } else {
        MultiInputSmcGains::outside_theorem(eta, lit(kappa)).unwrap()
    };
    let sat = Saturation::new(lit::<Dual64>(PHI)).unwrap();
    let l = SMatrix::<f64, 2, 4>::new(0.0, 0.0, OBSERVER_GAIN, 0.0, 0.0, 0.0, 0.0, OBSERVER_GAIN);
    MultiInputLoop::new(
        MultiInputTruth::new(
            TwoLinkArm::slotine_li(),
            ConstantVectorDisturbance::new(Vector2::from(D).map(lit)).unwrap(),
        ),
        VectorNdo::new(l.map(lit)).unwrap(),
        MultiInputSmc::mechanical(Vector2::new(lit(LAMBDA), lit(LAMBDA)), [sat, sat], gains).unwrap(),
        Sinusoids,
    )
}

fn claim() -> MultiInputTheorem1<Saturation<f64>, 2> {
    let sat = Saturation::new(PHI).unwrap();
    MultiInputTheorem1::new(Vector2::new(ETA, ETA), [sat, sat], DisturbanceClass::Constant).unwrap()
}

/// V̇ − B = −Q(σ, d̃) of method §4.1, in closed form from the f64 model at
/// a point: Q = wᵀΛₛw + (κ − ¼) σᵀΓΛₛ⁻¹Γᵀσ, w = d̃ − ½Λₛ⁻¹Γᵀσ, with
/// Γ = C G2 and Λ = L G2. Also returns σ and the size Σ|terms|.
fn minus_q(point: &MultiInputLoopPoint<4, 2, 2>, kappa: f64) -> (f64, f64) {
    let x = point.x;
    let terms = TwoLinkArm::<f64>::slotine_li().terms(&x);
    let c = SMatrix::<f64, 2, 4>::new(LAMBDA, 0.0, 1.0, 0.0, 0.0, LAMBDA, 0.0, 1.0);
    let l = SMatrix::<f64, 2, 4>::new(0.0, 0.0, OBSERVER_GAIN, 0.0, 0.0, 0.0, 0.0, OBSERVER_GAIN);
    let gamma: Matrix2<f64> = c * terms.g2;
    let lambda: Matrix2<f64> = l * terms.g2;
    let lambda_s = (lambda + lambda.transpose()) * 0.5;
    let inv = lambda_s.try_inverse().unwrap();
    let sigma = c * (x - Reference::<f64, 4>::at(&Sinusoids, point.t).state);
    let d_tilde = point.d_tilde_per_sigma * sigma + point.d_tilde_offset;
    let w = d_tilde - inv * gamma.transpose() * sigma * 0.5;
    let weight = sigma.dot(&(gamma * inv * gamma.transpose() * sigma));
    let q = w.dot(&(lambda_s * w)) + (kappa - 0.25) * weight;
    (-q, w.dot(&(lambda_s * w)).abs() + weight.abs())
}

/// The point where w = 0: d̃ = ½Λₛ⁻¹Γᵀσ = σ / (2 · 5) here (Γ = H⁻¹, Λₛ = 5 H⁻¹).
fn tight_point() -> MultiInputLoopPoint<4, 2, 2> {
    MultiInputLoopPoint {
        t: 0.0,
        x: Vector4::new(0.3, 0.4, 0.2, -0.1),
        d_tilde_per_sigma: Matrix2::identity() * (0.5 / OBSERVER_GAIN),
        d_tilde_offset: Vector2::zeros(),
    }
}

#[test]
fn the_exact_v_dot_is_the_bound_minus_q_at_w_zero() {
    let point = tight_point();
    for kappa in [0.1, 0.25] {
        let report = check_multi_input_point(&arm_loop(kappa), &claim(), &point, DEFAULT_RTOL).unwrap();
        let bound = report.bound.value().unwrap();
        let (expected, size) = minus_q(&point, kappa);
        // Both sides exact to rounding: 1e-12 of the size of the terms.
        let err = (report.v_dot - bound - expected).abs();
        assert!(err < 1e-12 * (size + report.scale), "kappa {kappa}: {err:e}");
        if kappa < 0.25 {
            // (¼ − κ) σᵀΓΛₛ⁻¹Γᵀσ = 1.065e-3 here: a clear violation.
            assert!(expected > 1e-3, "{expected:e}");
            assert!(
                matches!(report.violation(), Some(Violation::BoundExceeded { .. })),
                "{report:?}"
            );
        } else {
            assert!(report.violation().is_none(), "{report:?}");
        }
    }
}

#[test]
fn the_bound_holds_at_every_step_of_a_tracking_run() {
    let lp = arm_loop(0.25);
    let s0 = lp.initial_state(Vector4::new(0.3, -0.2, 0.0, 0.0).map(lit), SVector::zeros());
    let report = check_multi_input_trajectory(&lp, &claim(), &s0, 0.0, 1e-3, 5000, DEFAULT_RTOL).unwrap();
    assert_eq!(report.steps, 5000);
    let (start, end) = report.v_start_end;
    // V falls from its start (d̃(0) = d, the joints off the reference).
    assert!(end < 0.1 * start, "V from {start:e} to {end:e}");
    // Every step's margin B − V̇ is ≥ −tolerance (else it would have failed).
    assert!(report.tightest.is_some());
}

#[test]
fn kappa_a_tenth_yields_a_shrunk_counterexample_of_the_predicted_size() {
    // d̃ = A σ + b with |Aᵢⱼ| ≤ 0.15 covers A = I/10, the centre of the
    // set where κ = 0.1 fails (w = 0); |b| ≤ 0.01.
    let region = Region::two_link_arm()
        .with_time(6.3)
        .unwrap()
        .with_observer_error(0.15, 0.01)
        .unwrap();
    let found = find_multi_input_counterexample(
        &arm_loop(0.1),
        &claim(),
        &multi_input_loop_points(&region),
        deterministic_config(4096, 20),
        DEFAULT_RTOL,
    );
    let Err(MultiInputSearchFailed::Counterexample(c)) = found else {
        panic!("expected a counterexample, got {found:?}");
    };
    let MultiInputFailure::Violation { violation, report } = &c.failure else {
        panic!("expected a violation, got {}", c.failure);
    };
    assert!(matches!(violation, Violation::BoundExceeded { .. }), "{c}");
    // At the shrunk point, V̇ − B is −Q of method §4.1, in closed form.
    let (expected, size) = minus_q(&c.point, 0.1);
    let excess = report.v_dot - report.bound.value().unwrap();
    assert!(
        expected > 0.0 && (excess - expected).abs() < 1e-12 * (size + report.scale),
        "{c}"
    );
    println!("{c}");
}

#[test]
fn kappa_a_quarter_has_no_counterexample_in_the_arm_region() {
    // The stated region: q ∈ [−π, π]², q̇ ∈ [−2, 2]², t ∈ [0, 2π], |Aᵢⱼ| ≤ 1, |bₖ| ≤ 1.
    let region = Region::two_link_arm().with_time(6.3).unwrap();
    let passed = find_multi_input_counterexample(
        &arm_loop(0.25),
        &claim(),
        &multi_input_loop_points(&region),
        ci_config(512),
        DEFAULT_RTOL,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert!(passed.cases >= 1, "{passed:?}");
    println!(
        "kappa = 1/4: {} cases, tightest relative margin {:?}",
        passed.cases,
        passed.tightest.map(|(m, _)| m)
    );
}

#[test]
fn a_loop_without_sigma_is_refused_by_name() {
    use dobc_validation::{ClaimError, MultiInputLyapunovFunction, PointError};
    let lp = arm_loop(0.25);
    let output = dobc_core::MultiInputOutput::<Dual64, 4, 2, 2> {
        x_ref: SVector::zeros(),
        u: SVector::zeros(),
        d: SVector::zeros(),
        d_hat: None,
        sigma: None,
        delta_f: SVector::zeros(),
        g1_delta_u: SVector::zeros(),
    };
    let s = lp.initial_state(SVector::zeros(), SVector::zeros());
    let err = claim().terms(lit(0.0), &s, &output, &mut |_| {}).unwrap_err();
    assert!(
        matches!(err, ClaimError::MissingSignal { signal: "sigma", .. }),
        "{err}"
    );
    let _ = PointError::Claim(err);
}

proptest! {
    #![proptest_config(ci_config(64))]
    /// Random designs inside the conditions (`mechanical_designs`) on the
    /// arm at random points of its region: the bound holds.
    #[test]
    fn the_bound_holds_for_random_designs_at_random_states(
        design in mechanical_designs::<2>(),
        point in multi_input_loop_points::<4, 2, 2>(&Region::two_link_arm().with_time(6.3).unwrap()),
    ) {
        let lp = MultiInputLoop::new(
            MultiInputTruth::new(
                TwoLinkArm::<Dual64>::slotine_li(),
                ConstantVectorDisturbance::new(Vector2::from(D).map(lit)).unwrap(),
            ),
            design.to_observer::<Dual64, 4>().unwrap(),
            design.to_controller::<Dual64, 4>().unwrap(),
            Sinusoids,
        );
        let sat = Saturation::new(design.phi).unwrap();
        let claim = MultiInputTheorem1::new(design.eta, [sat, sat], DisturbanceClass::Constant).unwrap();
        let report = check_multi_input_point(&lp, &claim, &point, DEFAULT_RTOL)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert!(report.violation().is_none(), "{report:?}");
    }
}
