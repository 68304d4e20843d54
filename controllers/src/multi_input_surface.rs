//! The linear surface σ = C (x − x_d) ∈ Rᴹ of the multi-input class and
//! what a multi-input controller needs of it (method §4.1).

use alloc::format;
use dobc_core::multi_input::linalg::smallest_singular_value;
use dobc_core::multi_input::{mat_mul, mat_vec};
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{
    EvalError, MultiInputControllerInput, ParameterError, Scalar, ToScalar, cast_matrix, finite_at_least,
    require_finite, require_positive, to_f64,
};

/// σ = C (x − x_d) with C ∈ R^{M×N} (method §4.1): along the nominal
/// plant σ̇ = (C f − C ẋ_d) + C G1 u + C G2 d.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputSurface<T: Scalar, const N: usize, const M: usize> {
    c: SMatrix<T, M, N>,
}

/// σ and the parts of σ̇ at one evaluation: σ̇ = drift + input_gain · u +
/// C G2 d.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputSurfaceTerms<T: Scalar, const M: usize> {
    /// σ = C (x − x_d).
    pub sigma: SVector<T, M>,
    /// C f − C ẋ_d.
    pub drift: SVector<T, M>,
    /// C G1, whose smallest singular value passed the threshold.
    pub input_gain: SMatrix<T, M, M>,
    /// The smallest singular value of C G1.
    pub smallest_singular_value: T,
}

impl<T: Scalar, const N: usize, const M: usize> MultiInputSurface<T, N, M> {
    /// The surface of `c` (every entry finite, named `C[i][j]`; M ≥ 1). The
    /// sliding dynamics C ė = 0 are the user's to make stable; for a
    /// mechanical state use [`MultiInputSurface::mechanical`].
    pub fn new(c: SMatrix<T, M, N>) -> Result<Self, ParameterError> {
        if M == 0 {
            return Err(ParameterError::new("M", 0.0, ">= 1 (a surface needs an input)"));
        }
        for i in 0..M {
            for j in 0..N {
                require_finite(&format!("C[{i}][{j}]"), to_f64(c[(i, j)]))?;
            }
        }
        Ok(Self { c })
    }

    /// The surface of a mechanical state x = [q, q̇] (N = 2M):
    /// σ = Λ (q − q_d) + (q̇ − q̇_d), C = [diag(λ), I], every λⱼ finite
    /// and positive: on σ = 0 each joint error decays as e^{−λⱼ t}. N ≠ 2M
    /// is refused naming `N`.
    pub fn mechanical(lambda: SVector<T, M>) -> Result<Self, ParameterError> {
        if N != 2 * M {
            return Err(ParameterError::new(
                "N",
                N as f64,
                format!("= 2 M = {} (x = [q, q_dot])", 2 * M),
            ));
        }
        for (j, v) in lambda.iter().enumerate() {
            require_positive(&format!("lambda[{j}]"), to_f64(*v))?;
        }
        Self::new(SMatrix::<T, M, N>::from_fn(|i, j| {
            if j == i {
                lambda[i]
            } else if j == M + i {
                T::one()
            } else {
                T::zero()
            }
        }))
    }

    /// The matrix C.
    pub fn matrix(&self) -> &SMatrix<T, M, N> {
        &self.c
    }

    /// σ, C f − C ẋ_d and C G1 at one evaluation, each sum from its first
    /// product; a smallest singular value of C G1 below `threshold` is
    /// [`EvalError::SingularInputGain`] naming t, x and the value.
    #[inline(always)]
    pub fn evaluate<const P: usize>(
        &self,
        input: &MultiInputControllerInput<'_, T, N, M, P>,
        threshold: T,
    ) -> Result<MultiInputSurfaceTerms<T, M>, EvalError> {
        let c = &self.c;
        let input_gain = mat_mul(c, &input.terms.g1);
        let smallest = smallest_singular_value(&input_gain);
        if !finite_at_least(smallest, threshold) {
            return Err(EvalError::singular_input_gain(input.t, input.x, smallest, threshold));
        }
        Ok(MultiInputSurfaceTerms {
            sigma: mat_vec(c, &(input.x - input.reference.state)),
            drift: mat_vec(c, &input.terms.f) - mat_vec(c, &input.reference.rate),
            input_gain,
            smallest_singular_value: smallest,
        })
    }
}

impl<T: Scalar, const N: usize, const M: usize> MultiInputSurface<T, N, M> {
    /// The design check of invertibility over a region (method §4.1): the
    /// smallest singular value of C G1(x) over the given `states` (a grid
    /// of the region, say), with the state where it is smallest. Below
    /// `threshold` (the controller's, e.g.
    /// [`crate::MultiInputSmcGains::min_singular_value`]) it is a
    /// [`ParameterError`] on `C` naming the value, the threshold and the
    /// state; a non-finite value is refused the same way. No states: an
    /// error on `states`.
    pub fn check_invertible_over<Q, const P: usize>(
        &self,
        plant: &Q,
        states: impl IntoIterator<Item = SVector<T, N>>,
        threshold: f64,
    ) -> Result<(f64, SVector<T, N>), ParameterError>
    where
        Q: dobc_core::MultiInputPlant<T, N, M, P>,
    {
        let mut worst: Option<(f64, SVector<T, N>)> = None;
        for x in states {
            let value = to_f64(smallest_singular_value(&mat_mul(&self.c, &plant.terms(&x).g1)));
            let value = if value.is_finite() { value } else { f64::NEG_INFINITY };
            if worst.as_ref().is_none_or(|(w, _)| value < *w) {
                worst = Some((value, x));
            }
        }
        let Some((value, x)) = worst else {
            return Err(ParameterError::new("states", 0.0, "at least one state to check"));
        };
        if value >= threshold {
            Ok((value, x))
        } else {
            let at: alloc::vec::Vec<f64> = x.iter().map(|v| to_f64(*v)).collect();
            Err(ParameterError::new(
                "C",
                value,
                format!(
                    "such that the smallest singular value of C G1(x) is finite and >= {threshold:e} over the region; it is {value:e} at x = {at:?}"
                ),
            ))
        }
    }
}

impl<T: Scalar, const N: usize, const M: usize> ToScalar for MultiInputSurface<T, N, M> {
    type With<U: Scalar> = MultiInputSurface<U, N, M>;
    fn to_scalar<U: Scalar>(&self) -> Result<MultiInputSurface<U, N, M>, ParameterError> {
        MultiInputSurface::new(cast_matrix(&self.c))
    }
}
