//! The matrix Theorem 1 (method §4.1) on the two-link arm (method §6.2):
//! with V = ½σᵀσ + ½d̃ᵀd̃ and a constant d, the exact V̇ stays below
//! −Σⱼ ηⱼ σⱼ sat(σⱼ/φ) at every step of a tracking run with κ = 1/4, and
//! for κ = 0.1 < 1/4 a state is built where it does not (the bound's
//! condition is sharp).

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_controllers::{MultiInputSmc, MultiInputSmcGains, Saturation};
use dobc_core::nalgebra::{Matrix2, SMatrix, SVector, Vector2, Vector4};
use dobc_core::{
    FnReference, LoopState, MultiInputLoop, MultiInputPlant, MultiInputTruth, Reference, Rk4, SwitchingLaw, System,
};
use dobc_observers::VectorNdo;
use dobc_plants::{ConstantVectorDisturbance, TwoLinkArm};

type Ref = FnReference<fn(f64) -> (Vector4<f64>, Vector4<f64>)>;
type ArmLoop = MultiInputLoop<
    4,
    2,
    2,
    MultiInputTruth<TwoLinkArm<f64>, ConstantVectorDisturbance<f64, 2>>,
    VectorNdo<f64, 4, 2>,
    MultiInputSmc<f64, 4, 2, Saturation<f64>>,
    Ref,
>;
type State = LoopState<f64, 4, SVector<f64, 2>, ()>;

const PHI: f64 = 0.05;
const LAMBDA: f64 = 2.0;
const ETA: f64 = 2.0;
const D: [f64; 2] = [0.5, -0.3];

/// q_d = [0.5 sin t, 0.3 cos t] with its rates.
fn sinusoids(t: f64) -> (Vector4<f64>, Vector4<f64>) {
    let (s, c) = t.sin_cos();
    (
        Vector4::new(0.5 * s, 0.3 * c, 0.5 * c, -0.3 * s),
        Vector4::new(0.5 * c, -0.3 * s, -0.5 * s, -0.3 * c),
    )
}

fn arm_loop(kappa: f64) -> ArmLoop {
    let gains = MultiInputSmcGains::new(Vector2::new(ETA, ETA)).unwrap();
    let gains = if kappa >= 0.25 {
        gains.with_kappa(kappa).unwrap()
    } else {
        MultiInputSmcGains::outside_theorem(Vector2::new(ETA, ETA), kappa).unwrap()
    };
    let sat = Saturation::new(PHI).unwrap();
    MultiInputLoop::new(
        MultiInputTruth::new(
            TwoLinkArm::slotine_li(),
            ConstantVectorDisturbance::new(Vector2::from(D)).unwrap(),
        ),
        // p = 5 q̇: Λ = L G2 = 5 H(q)⁻¹, symmetric positive definite.
        VectorNdo::new(SMatrix::<f64, 2, 4>::new(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 5.0)).unwrap(),
        MultiInputSmc::mechanical(Vector2::new(LAMBDA, LAMBDA), [sat, sat], gains).unwrap(),
        FnReference(sinusoids as fn(f64) -> (Vector4<f64>, Vector4<f64>)),
    )
}

/// (V̇, the bound −Σ ηⱼ σⱼ sat(σⱼ/φ), the size of the terms of V̇) at (t, s).
fn v_dot_and_bound(lp: &ArmLoop, t: f64, s: &State) -> (f64, f64, f64) {
    let rate = lp.rate(t, s).unwrap();
    let sigma = rate.output.sigma.unwrap();
    let d_tilde = rate.output.d - rate.output.d_hat.unwrap();
    let c = lp.controller.surface().matrix();
    let sigma_dot = c * (rate.derivative.x - lp.reference.at(t).rate);
    // d̃̇ = −d̂̇ = −(ż + L ẋ) for a constant d.
    let d_tilde_dot = -(rate.derivative.observer + lp.observer.gain() * rate.derivative.x);
    let v_dot = sigma.dot(&sigma_dot) + d_tilde.dot(&d_tilde_dot);
    let sat = Saturation::new(PHI).unwrap();
    let bound = -(0..2).map(|j| ETA * sigma[j] * sat.switch(sigma[j])).sum::<f64>();
    let size = sigma.norm() * sigma_dot.norm() + d_tilde.norm() * d_tilde_dot.norm() + bound.abs();
    (v_dot, bound, size)
}

#[test]
fn v_dot_stays_below_the_bound_along_a_tracking_run() {
    let lp = arm_loop(0.25);
    let mut s = lp.initial_state(Vector4::new(0.3, -0.2, 0.0, 0.0), Vector2::zeros());
    let h = 1e-3;
    let mut worst = f64::NEG_INFINITY;
    for n in 0..5000 {
        let t = f64::from(n) * h;
        let (v_dot, bound, size) = v_dot_and_bound(&lp, t, &s);
        // V̇ − B = −Q ≤ 0 in exact arithmetic; the products of V̇ are
        // rounded to ~1e-16 of their size each, so 1e-12 of it is room.
        assert!(v_dot <= bound + 1e-12 * size, "t = {t}: V_dot = {v_dot:e} > {bound:e}");
        worst = worst.max(v_dot - bound);
        s = Rk4.step(&lp, t, &s, h).unwrap().0;
    }
    assert!(worst <= 1e-12, "{worst:e}");
    // The joints track: |σⱼ| ≤ φ keeps |q̃ⱼ| ≤ φ/λ + |q̃ⱼ(t0)| e^{−λ(t − t0)}
    // (method §2 per channel); after 5 s that is 0.025 plus a transient.
    let (x_d, _) = sinusoids(5.0);
    let e = s.x - x_d;
    assert!(e[0].abs() < 0.03 && e[1].abs() < 0.03, "{e}");
}

#[test]
fn kappa_below_a_quarter_breaks_the_bound_where_the_square_is_zero() {
    // At w = d̃ − ½ Λₛ⁻¹ Γᵀ σ = 0, Q = (κ − ¼) σᵀ Γ Λₛ⁻¹ Γᵀ σ: V̇ exceeds
    // the bound by (¼ − κ) σᵀΓΛₛ⁻¹Γᵀσ for κ < ¼ and meets it for κ = ¼.
    let x = Vector4::new(0.3, 0.4, 0.2, -0.1);
    let t = 0.0;
    let arm = TwoLinkArm::<f64>::slotine_li();
    let terms = arm.terms(&x);
    let lp = arm_loop(0.1);
    let c = *lp.controller.surface().matrix();
    let gamma: Matrix2<f64> = c * terms.g2;
    let lambda: Matrix2<f64> = lp.observer.gain() * terms.g2;
    let lambda_s = (lambda + lambda.transpose()) * 0.5;
    let sigma = c * (x - sinusoids(t).0);
    let lambda_s_inv = lambda_s.try_inverse().unwrap();
    let d_tilde = lambda_s_inv * gamma.transpose() * sigma * 0.5;
    let d_hat = Vector2::from(D) - d_tilde;
    let z = d_hat - lp.observer.p(&x);
    let s = LoopState {
        x,
        observer: z,
        controller: (),
    };
    let weight = sigma.dot(&(gamma * lambda_s_inv * gamma.transpose() * sigma));
    let (v_dot, bound, size) = v_dot_and_bound(&lp, t, &s);
    let excess = (0.25 - 0.1) * weight;
    // 1.065e-3 at this state (computed by this test): a clear violation.
    assert!(excess > 1e-3, "{excess}");
    assert!(
        (v_dot - bound - excess).abs() < 1e-12 * size.max(1.0),
        "V_dot - B = {:e}, expected {excess:e}",
        v_dot - bound
    );
    let (v_dot, bound, size) = v_dot_and_bound(&arm_loop(0.25), t, &s);
    assert!((v_dot - bound).abs() < 1e-12 * size.max(1.0), "{:e}", v_dot - bound);
}
