//! The super-twisting controller per channel for the multi-input class
//! (method §4.1).

use crate::{MultiInputSurface, Sign, signed_sqrt};
use alloc::format;
use dobc_core::multi_input::linalg::solve;
use dobc_core::multi_input::{mat_mul, mat_vec};
use dobc_core::nalgebra::SVector;
use dobc_core::{
    EvalError, MultiInputAction, MultiInputController, MultiInputControllerInput, ParameterError, ReferencePoint,
    Scalar, SwitchingLaw, ToScalar, cast, cast_matrix, lit, require_positive, to_f64,
};

/// The super-twisting controller (Levant 1993) on each channel of the
/// multi-input surface σ = C (x − x_d) ∈ Rᴹ, with the observer's d̂:
///
/// ```text
/// u = (C G1)⁻¹ ( −(C f − C ẋ_d) − C G2 d̂ − k1 ∘ |σ|^{1/2} sign σ + v ),   v̇ = −k2 ∘ sign σ,   v(t0) = 0
/// ```
///
/// $$u = (C G_1)^{-1}\big(-(C f - C\dot x_d) - C G_2\hat d - k_1\circ|\sigma|^{1/2}\operatorname{sign}\sigma + v\big), \qquad \dot v = -k_2\circ\operatorname{sign}\sigma$$
///
/// so that σ̇ⱼ = −k1ⱼ |σⱼ|^{1/2} sign σⱼ + vⱼ + (C G2 d̃)ⱼ: the channels
/// decouple, and each is the single-input
/// [`crate::SuperTwistingController`]'s closed loop, perturbed by
/// (C G2 d̃)ⱼ in its second channel (method §4.1, §10.4). The controller's
/// state is v ∈ Rᴹ. A smallest singular value of C G1 below the
/// threshold (default 1e-2) is [`EvalError::SingularInputGain`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputSuperTwisting<T: Scalar, const N: usize, const M: usize> {
    surface: MultiInputSurface<T, N, M>,
    k1: SVector<T, M>,
    k2: SVector<T, M>,
    min_singular_value: T,
}

impl<T: Scalar, const N: usize, const M: usize> MultiInputSuperTwisting<T, N, M> {
    /// The controller on `surface` with per-channel gains k1ⱼ, k2ⱼ (finite
    /// and > 0, named `k1[j]`, `k2[j]`).
    pub fn new(
        surface: MultiInputSurface<T, N, M>,
        k1: SVector<T, M>,
        k2: SVector<T, M>,
    ) -> Result<Self, ParameterError> {
        for j in 0..M {
            require_positive(&format!("k1[{j}]"), to_f64(k1[j]))?;
            require_positive(&format!("k2[{j}]"), to_f64(k2[j]))?;
        }
        Ok(Self {
            surface,
            k1,
            k2,
            min_singular_value: lit(1e-2),
        })
    }

    /// Sets the threshold on the smallest singular value of C G1 (finite, > 0).
    pub fn with_min_singular_value(mut self, threshold: T) -> Result<Self, ParameterError> {
        require_positive("min_singular_value", to_f64(threshold))?;
        self.min_singular_value = threshold;
        Ok(self)
    }

    /// The surface.
    pub fn surface(&self) -> &MultiInputSurface<T, N, M> {
        &self.surface
    }

    /// The gains k1 and k2.
    pub fn gains(&self) -> (&SVector<T, M>, &SVector<T, M>) {
        (&self.k1, &self.k2)
    }
}

impl<T: Scalar, const N: usize, const M: usize, const P: usize> MultiInputController<T, N, M, P>
    for MultiInputSuperTwisting<T, N, M>
{
    type State = SVector<T, M>;

    /// v(t0) = 0.
    fn initial_state(&self, _t0: T, _x0: &SVector<T, N>, _reference: &ReferencePoint<T, N>) -> SVector<T, M> {
        SVector::zeros()
    }

    #[inline(always)]
    fn control(
        &self,
        input: &MultiInputControllerInput<'_, T, N, M, P>,
        v: &SVector<T, M>,
    ) -> Result<MultiInputAction<T, M, SVector<T, M>>, EvalError> {
        let k = self.surface.evaluate(input, self.min_singular_value)?;
        let sigma = k.sigma;
        let mut rhs = SVector::<T, M>::from_fn(|j, _| -k.drift[j] - self.k1[j] * signed_sqrt(sigma[j]) + v[j]);
        if let Some(est) = input.estimate {
            rhs -= mat_vec(&mat_mul(self.surface.matrix(), &input.terms.g2), &est.d_hat);
        }
        let Some(u) = solve(&k.input_gain, &rhs) else {
            return Err(EvalError::singular_input_gain(
                input.t,
                input.x,
                k.smallest_singular_value,
                self.min_singular_value,
            ));
        };
        Ok(MultiInputAction {
            u,
            sigma: Some(sigma),
            state_rate: SVector::from_fn(|j, _| -self.k2[j] * Sign.switch(sigma[j])),
        })
    }
}

impl<T: Scalar, const N: usize, const M: usize> ToScalar for MultiInputSuperTwisting<T, N, M> {
    type With<U: Scalar> = MultiInputSuperTwisting<U, N, M>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        MultiInputSuperTwisting::new(self.surface.to_scalar()?, cast_matrix(&self.k1), cast_matrix(&self.k2))?
            .with_min_singular_value(cast(self.min_singular_value))
    }
}
