//! Eq. (28): the update law of the input-uncertainty bound parameters ρ̂.

use crate::adaptive_laws::{Modification, require_symmetric_positive_definite};
use alloc::format;
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{AdaptiveLaw, ParameterError, Scalar, ToScalar, cast_matrix, require_finite, require_positive, to_f64};

/// What eq. (28) reads at one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputBoundSignal<T: Scalar, const P: usize> {
    /// σ = cᵀ(x − x_d).
    pub sigma: T,
    /// cᵀg1(x).
    pub c_g1: T,
    /// The known bounding functions ψ(x, t) ∈ R^p of Assumption 2
    /// (|Δu| ≤ ψᵀρ*).
    pub psi: SVector<T, P>,
}

/// The law of eq. (28) for ρ̂, the estimate of ρ* in |Δu| ≤ ψ(x, t)ᵀρ*
/// (Assumption 2):
///
/// ```text
/// ρ̂̇ = Λ |cᵀg1 σ| ψ(x, t)                           (28)
/// ```
///
/// with Λ ∈ R^{p×p} symmetric positive definite. Options ([`Modification`],
/// off by default): dead zone and leakage, ρ̂̇ = Λ (|cᵀg1σ|ψ·1{|σ| ≥ δ} − ν ρ̂).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputBoundLaw<T: Scalar, const P: usize> {
    lambda: SMatrix<T, P, P>,
    modification: Modification<T>,
}

impl<T: Scalar, const P: usize> InputBoundLaw<T, P> {
    /// Eq. (28) with gain Λ, checked symmetric positive definite (named
    /// `lambda`).
    pub fn new(lambda: SMatrix<T, P, P>) -> Result<Self, ParameterError> {
        require_symmetric_positive_definite("lambda", &lambda)?;
        Ok(Self {
            lambda,
            modification: Modification::none(),
        })
    }

    /// Eq. (28) with Λ = `scale` · I (finite and > 0, named `lambda`).
    pub fn scaled_identity(scale: T) -> Result<Self, ParameterError> {
        require_positive("lambda", to_f64(scale))?;
        Self::new(SMatrix::identity() * scale)
    }

    /// A gain outside Theorem 2 (for example Λ = 0, which freezes ρ̂): only
    /// finiteness is checked.
    pub fn outside_theorem(lambda: SMatrix<T, P, P>) -> Result<Self, ParameterError> {
        for (n, v) in lambda.iter().enumerate() {
            require_finite(&format!("lambda[{}][{}]", n % P, n / P), to_f64(*v))?;
        }
        Ok(Self {
            lambda,
            modification: Modification::none(),
        })
    }

    /// Sets the dead zone and leakage.
    pub fn with_modification(mut self, modification: Modification<T>) -> Self {
        self.modification = modification;
        self
    }

    /// Λ.
    pub fn lambda(&self) -> &SMatrix<T, P, P> {
        &self.lambda
    }

    /// The dead zone and leakage.
    pub fn modification(&self) -> &Modification<T> {
        &self.modification
    }
}

impl<T: Scalar, const P: usize> AdaptiveLaw<T, InputBoundSignal<T, P>> for InputBoundLaw<T, P> {
    type State = SVector<T, P>;

    fn initial_state(&self) -> SVector<T, P> {
        SVector::zeros()
    }

    #[inline]
    fn rate(&self, input: &InputBoundSignal<T, P>, rho: &SVector<T, P>) -> SVector<T, P> {
        let mut r = if self.modification.learns(input.sigma) {
            self.lambda * input.psi * (input.c_g1 * input.sigma).abs()
        } else {
            SVector::zeros()
        };
        if let Some(nu) = self.modification.leakage() {
            r -= self.lambda * rho * nu;
        }
        r
    }
}

impl<T: Scalar, const P: usize> ToScalar for InputBoundLaw<T, P> {
    type With<U: Scalar> = InputBoundLaw<U, P>;
    /// Rebuilds the law over `U`: a Λ that was symmetric positive definite
    /// must stay so; one built [`InputBoundLaw::outside_theorem`] stays
    /// outside.
    fn to_scalar<U: Scalar>(&self) -> Result<InputBoundLaw<U, P>, ParameterError> {
        let lambda = cast_matrix(&self.lambda);
        let law = if require_symmetric_positive_definite("lambda", &self.lambda).is_ok() {
            InputBoundLaw::new(lambda)?
        } else {
            InputBoundLaw::outside_theorem(lambda)?
        };
        Ok(law.with_modification(self.modification.to_scalar()?))
    }
}
