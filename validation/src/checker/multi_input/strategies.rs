//! Proptest strategies for the multi-input loop: points of a
//! [`Region`] (plant state, time, d̃ = A σ + b) and random designs of a mechanical
//! system's multi-input loop whose gains lie inside the matrix Theorem 1
//! ([method §4.1](dobc_core::method#41-multi-input-systems)).

use crate::checker::multi_input::pointwise::MultiInputLoopPoint;
use crate::checker::strategies::{Region, interval};
use dobc_controllers::{MultiInputSmc, MultiInputSmcGains, Saturation};
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{ParameterError, Scalar, cast_matrix, lit};
use dobc_observers::VectorNdo;
use proptest::prelude::*;

impl Region<4> {
    /// The two-link arm's region ([method §6.2](dobc_core::method#62-planar-two-link-arm)): q ∈ [−π, π]² (all
    /// configurations: C G1 = H⁻¹ is invertible everywhere), q̇ ∈ [−2, 2]² rad/s,
    /// t = 0, and for a multi-input point every entry |Aᵢⱼ| ≤ 1, |bₖ| ≤ 1.
    pub fn two_link_arm() -> Self {
        let pi = std::f64::consts::PI;
        Self {
            lower: SVector::<f64, 4>::new(-pi, -pi, -2.0, -2.0),
            upper: SVector::<f64, 4>::new(pi, pi, 2.0, 2.0),
            t_max: 0.0,
            d_tilde_per_sigma: 1.0,
            d_tilde_offset: 1.0,
        }
    }
}

/// Multi-input points of `region` (see [`MultiInputLoopPoint`]): plant
/// state and t uniform in their intervals, every entry of A uniform in
/// [−`d_tilde_per_sigma`, `d_tilde_per_sigma`] and of b in
/// [−`d_tilde_offset`, `d_tilde_offset`]
/// (shrinking towards the low end of each interval, as proptest's float
/// ranges do).
pub fn multi_input_loop_points<const N: usize, const M: usize, const P: usize>(
    region: &Region<N>,
) -> impl Strategy<Value = MultiInputLoopPoint<N, M, P>> + use<N, M, P> {
    let x: Vec<BoxedStrategy<f64>> = (0..N).map(|i| interval(region.lower[i], region.upper[i])).collect();
    let (a, b) = (region.d_tilde_per_sigma, region.d_tilde_offset);
    let a: Vec<BoxedStrategy<f64>> = (0..P * M).map(|_| interval(-a, a)).collect();
    let b: Vec<BoxedStrategy<f64>> = (0..P).map(|_| interval(-b, b)).collect();
    (interval(0.0, region.t_max), x, a, b).prop_map(|(t, x, a, b)| MultiInputLoopPoint {
        t,
        x: SVector::<f64, N>::from_column_slice(&x),
        d_tilde_per_sigma: SMatrix::<f64, P, M>::from_column_slice(&a),
        d_tilde_offset: SVector::<f64, P>::from_column_slice(&b),
    })
}

/// A random design of the multi-input loop of a mechanical system
/// x = [q, q̇] with M joints and P = M disturbance torques, as plain data
/// ([method §4.1](dobc_core::method#41-multi-input-systems)):
///
/// - the surface C = [diag(λ), I], λⱼ > 0 (each joint error decays as e^{−λⱼ t} on σ = 0);
/// - the vector NDO's L = [L_q, K]: for G2 = [0; H⁻¹(q)], Λ = L G2 = K H⁻¹
///   whatever L_q is, and K = k diag(r) with its ratios rⱼ ∈ [0.8, 1.25];
/// - the gains ηⱼ > 0, κ ≥ 1/4, and a sat boundary layer φ > 0 on every channel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MechanicalDesign<const M: usize> {
    /// λ of the surface.
    pub lambda: SVector<f64, M>,
    /// The reaching gains η.
    pub eta: SVector<f64, M>,
    /// κ.
    pub kappa: f64,
    /// The boundary layer φ of sat(σⱼ/φ).
    pub phi: f64,
    /// L_q, the position block of L (it does not enter Λ).
    pub position_gain: SMatrix<f64, M, M>,
    /// K, the velocity block of L.
    pub velocity_gain: SMatrix<f64, M, M>,
}

impl<const M: usize> MechanicalDesign<M> {
    /// L = [L_q, K] (N = 2M; another N is refused naming `N`).
    pub fn observer_matrix<const N: usize>(&self) -> Result<SMatrix<f64, M, N>, ParameterError> {
        if N != 2 * M {
            return Err(ParameterError::new("N", N as f64, format!("= 2 M = {}", 2 * M)));
        }
        Ok(SMatrix::<f64, M, N>::from_fn(|i, j| {
            if j < M {
                self.position_gain[(i, j)]
            } else {
                self.velocity_gain[(i, j - M)]
            }
        }))
    }

    /// The vector NDO of L = [L_q, K] in scalar `T`.
    pub fn to_observer<T: Scalar, const N: usize>(&self) -> Result<VectorNdo<T, N, M>, ParameterError> {
        VectorNdo::new(cast_matrix(&self.observer_matrix::<N>()?))
    }

    /// The multi-input SMC on C = [diag(λ), I] with sat(σⱼ/φ) on every
    /// channel, through the theorem-checked constructors (fails for
    /// ηⱼ ≤ 0 or κ < 1/4).
    pub fn to_controller<T: Scalar, const N: usize>(
        &self,
    ) -> Result<MultiInputSmc<T, N, M, Saturation<T>>, ParameterError> {
        let gains = MultiInputSmcGains::new(self.eta.map(lit))?.with_kappa(lit(self.kappa))?;
        MultiInputSmc::mechanical(self.lambda.map(lit), [Saturation::new(lit(self.phi))?; M], gains)
    }
}

/// Random [`MechanicalDesign`]s inside the matrix Theorem 1: λⱼ ∈ [0.5, 5],
/// ηⱼ ∈ [0.05, 5], κ ∈ [1/4, 2] (exactly 1/4, the tight case, a quarter
/// of the time), φ ∈ [0.01, 0.5], L_q entries in [−2, 2], K = k diag(r)
/// with k ∈ [0.5, 20] and rⱼ ∈ [0.8, 1.25].
pub fn mechanical_designs<const M: usize>() -> impl Strategy<Value = MechanicalDesign<M>> {
    let vec = |lo: f64, hi: f64, n: usize| proptest::collection::vec(lo..hi, n);
    (
        vec(0.5, 5.0, M),
        vec(0.05, 5.0, M),
        prop_oneof![3 => 0.25..2.0f64, 1 => Just(0.25)],
        0.01..0.5f64,
        vec(-2.0, 2.0, M * M),
        0.5..20.0f64,
        vec(0.8, 1.25, M),
    )
        .prop_map(|(lambda, eta, kappa, phi, lq, k, r)| MechanicalDesign {
            lambda: SVector::<f64, M>::from_column_slice(&lambda),
            eta: SVector::<f64, M>::from_column_slice(&eta),
            kappa,
            phi,
            position_gain: SMatrix::<f64, M, M>::from_column_slice(&lq),
            velocity_gain: SMatrix::<f64, M, M>::from_fn(|i, j| if i == j { k * r[i] } else { 0.0 }),
        })
}
