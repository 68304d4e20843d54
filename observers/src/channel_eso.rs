//! The linear extended state observer per input channel of a mechanical
//! system (method §4.1, §10.1's ESO in matrix form).

use alloc::format;
use dobc_core::multi_input::linalg::solve;
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{
    EvalError, MultiInputEstimate, MultiInputObserver, MultiInputTerms, ParameterError, Scalar, ToScalar, cast_matrix,
    lit, require_positive, to_f64,
};

/// The ESO of [method §10.1](dobc_core::method) (Z. Gao, *Scaling and
/// bandwidth-parameterization based controller tuning*, Proc. American
/// Control Conference 2003), one per channel of a mechanical system
/// x = [q, q̇] with M joints and P = M disturbance torques (method §4.1):
/// channel j watches the velocity vⱼ = x_{N−M+j} and carries the
/// disturbance as an extended state in the units of d,
///
/// ```text
/// ż₁ = f_v + G1_v u + G2_v z₂ + β₁ ∘ (v − z₁)
/// ż₂ = G2_v⁻¹ (β₂ ∘ (v − z₁))
/// d̂ = z₂,      β₁ⱼ = 2ω₀ⱼ,  β₂ⱼ = ω₀ⱼ²
/// ```
///
/// $$\dot z_1 = f_v + G_{1v} u + G_{2v} z_2 + \beta_1 \circ (v - z_1), \qquad \dot z_2 = G_{2v}^{-1}\big(\beta_2 \circ (v - z_1)\big), \qquad \hat d = z_2$$
///
/// where f_v, G1_v and G2_v are the last M rows of f, G1, G2 (for the
/// two-link arm, G2_v = H⁻¹(q)). With e₁ = v − z₁ and e₂ = G2_v (d − z₂),
/// for a constant d and a constant G2_v every channel has the scalar
/// ESO's error dynamics, decoupled:
///
/// ```text
/// ė₁ⱼ = −β₁ⱼ e₁ⱼ + e₂ⱼ,   ė₂ⱼ = −β₂ⱼ e₁ⱼ,   det(sI − A_e) = (s + ω₀ⱼ)²
/// ```
///
/// For M = 1 and N = 2 this is [`crate::ExtendedStateObserver`] (g = G2_v).
/// Where G2_v depends on x, ė₂ gains the term Ġ2_v G2_v⁻¹ e₂, which is
/// proportional to the error (d̃ = 0 stays an equilibrium for constant d)
/// and which the bandwidths must dominate (method §4.1). The state is
/// [z₁ z₂] as an M×2 matrix. The error dynamics are second order, so it
/// gives no [`MultiInputEstimate::error_gain`]: the multi-input SMC then
/// runs without its κ term. A singular G2_v at an evaluation is an
/// [`EvalError::Component`] named `channel eso`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChannelEso<T: Scalar, const M: usize> {
    beta1: SVector<T, M>,
    beta2: SVector<T, M>,
}

impl<T: Scalar, const M: usize> ChannelEso<T, M> {
    /// The ESO of bandwidth ω₀ⱼ = `bandwidth[j]` (each finite and > 0,
    /// named `bandwidth[j]`) on channel j: β₁ⱼ = 2ω₀ⱼ, β₂ⱼ = ω₀ⱼ², both
    /// error poles of the channel at −ω₀ⱼ.
    pub fn new(bandwidth: SVector<T, M>) -> Result<Self, ParameterError> {
        for (j, w) in bandwidth.iter().enumerate() {
            require_positive(&format!("bandwidth[{j}]"), to_f64(*w))?;
        }
        Self::with_gains(bandwidth * lit::<T>(2.0), bandwidth.component_mul(&bandwidth))
    }

    /// The ESO with gains β₁, β₂ per channel, each finite and > 0 (named
    /// `beta1[j]`, `beta2[j]`; s² + β₁ⱼ s + β₂ⱼ Hurwitz).
    pub fn with_gains(beta1: SVector<T, M>, beta2: SVector<T, M>) -> Result<Self, ParameterError> {
        for j in 0..M {
            require_positive(&format!("beta1[{j}]"), to_f64(beta1[j]))?;
            require_positive(&format!("beta2[{j}]"), to_f64(beta2[j]))?;
        }
        Ok(Self { beta1, beta2 })
    }

    /// (β₁, β₂).
    pub fn gains(&self) -> (&SVector<T, M>, &SVector<T, M>) {
        (&self.beta1, &self.beta2)
    }
}

/// The last M rows of an N×C matrix.
#[inline(always)]
fn velocity_rows<T: Scalar, const N: usize, const C: usize, const M: usize>(a: &SMatrix<T, N, C>) -> SMatrix<T, M, C> {
    SMatrix::from_fn(|i, j| a[(N - M + i, j)])
}

impl<T: Scalar, const N: usize, const M: usize> MultiInputObserver<T, N, M, M> for ChannelEso<T, M> {
    /// [z₁ z₂]: the estimate of the velocities and d̂.
    type State = SMatrix<T, M, 2>;

    /// z₁(0) = v(0), z₂(0) = d̂(0).
    fn initial_state(&self, x0: &SVector<T, N>, d_hat0: &SVector<T, M>) -> SMatrix<T, M, 2> {
        const { assert!(N >= M, "the ESO per channel watches the last M states") };
        SMatrix::from_fn(|i, j| if j == 0 { x0[N - M + i] } else { d_hat0[i] })
    }

    #[inline]
    fn estimate(
        &self,
        _t: T,
        _x: &SVector<T, N>,
        _terms: &MultiInputTerms<T, N, M, M>,
        z: &SMatrix<T, M, 2>,
    ) -> Result<Option<MultiInputEstimate<T, M>>, EvalError> {
        Ok(Some(MultiInputEstimate {
            d_hat: z.column(1).into_owned(),
            error_gain: None,
        }))
    }

    #[inline]
    fn derivative(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &MultiInputTerms<T, N, M, M>,
        z: &SMatrix<T, M, 2>,
        u: &SVector<T, M>,
    ) -> Result<SMatrix<T, M, 2>, EvalError> {
        const { assert!(N >= M, "the ESO per channel watches the last M states") };
        let z1: SVector<T, M> = z.column(0).into_owned();
        let z2: SVector<T, M> = z.column(1).into_owned();
        let v = SVector::<T, M>::from_fn(|i, _| x[N - M + i]);
        let innovation = v - z1;
        let f_v: SVector<T, M> = SVector::from_fn(|i, _| terms.f[N - M + i]);
        let g1u: SVector<T, N> = terms.g1_times(u);
        let g1u_v = SVector::<T, M>::from_fn(|i, _| g1u[N - M + i]);
        let g2_v: SMatrix<T, M, M> = velocity_rows(&terms.g2);
        let z1_dot = f_v + g1u_v + g2_v * z2 + self.beta1.component_mul(&innovation);
        let Some(z2_dot) = solve(&g2_v, &self.beta2.component_mul(&innovation)) else {
            return Err(EvalError::component(
                "channel eso",
                "the velocity rows of G2 are singular: the disturbance does not reach every channel",
                t,
                x,
            ));
        };
        Ok(SMatrix::from_columns(&[z1_dot, z2_dot]))
    }
}

impl<T: Scalar, const M: usize> ToScalar for ChannelEso<T, M> {
    type With<U: Scalar> = ChannelEso<U, M>;
    fn to_scalar<U: Scalar>(&self) -> Result<ChannelEso<U, M>, ParameterError> {
        ChannelEso::with_gains(cast_matrix(&self.beta1), cast_matrix(&self.beta2))
    }
}
