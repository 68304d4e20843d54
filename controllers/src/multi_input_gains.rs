//! The gains of the multi-input SMC (method §4.1).

use alloc::format;
use dobc_core::nalgebra::SVector;
use dobc_core::{ParameterError, Scalar, ToScalar, cast, cast_matrix, lit, require_finite, require_positive, to_f64};

/// Gains of the multi-input SMC ([`crate::MultiInputSmc`], method §4.1):
///
/// - `eta` (ηⱼ > 0 per channel): the reaching gains of η ∘ s(σ);
/// - `kappa` (κ ≥ 1/4): the weight of the coupling term
///   κ Γ Λₛ⁻¹ Γᵀ σ (Γ = C G2, Λₛ the symmetric part of L G2); κ ≥ 1/4 is
///   the matrix Theorem 1's condition, as in the single-input eq. (14).
///   Default 1/4;
/// - `min_singular_value`: the smallest singular value of C G1(x) the
///   controller accepts before it reports
///   [`dobc_core::EvalError::SingularInputGain`]. Default 1e-2 (the
///   single-input `min_gain`'s default, which it is for M = 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputSmcGains<T: Scalar, const M: usize> {
    eta: SVector<T, M>,
    kappa: T,
    min_singular_value: T,
}

impl<T: Scalar, const M: usize> MultiInputSmcGains<T, M> {
    /// Gains inside the matrix Theorem 1: every ηⱼ finite and > 0 (named
    /// `eta[j]`), κ = 1/4, threshold 1e-2.
    pub fn new(eta: SVector<T, M>) -> Result<Self, ParameterError> {
        for (j, v) in eta.iter().enumerate() {
            require_positive(&format!("eta[{j}]"), to_f64(*v))?;
        }
        Ok(Self {
            eta,
            kappa: lit(0.25),
            min_singular_value: lit(1e-2),
        })
    }

    /// Sets κ, which must be finite and ≥ 1/4 (method §4.1).
    pub fn with_kappa(mut self, kappa: T) -> Result<Self, ParameterError> {
        let k = to_f64(kappa);
        if !(k.is_finite() && k >= 0.25) {
            return Err(ParameterError::new(
                "kappa",
                k,
                "finite and >= 1/4 (the matrix Theorem 1, method §4.1)",
            ));
        }
        self.kappa = kappa;
        Ok(self)
    }

    /// Sets the threshold on the smallest singular value of C G1 (finite, > 0).
    pub fn with_min_singular_value(mut self, threshold: T) -> Result<Self, ParameterError> {
        require_positive("min_singular_value", to_f64(threshold))?;
        self.min_singular_value = threshold;
        Ok(self)
    }

    /// Gains that may lie outside the theorem (ηⱼ ≤ 0, κ < 1/4), for the
    /// checks that must find them failing; only finiteness is checked.
    pub fn outside_theorem(eta: SVector<T, M>, kappa: T) -> Result<Self, ParameterError> {
        for (j, v) in eta.iter().enumerate() {
            require_finite(&format!("eta[{j}]"), to_f64(*v))?;
        }
        require_finite("kappa", to_f64(kappa))?;
        Ok(Self {
            eta,
            kappa,
            min_singular_value: lit(1e-2),
        })
    }

    /// η.
    pub fn eta(&self) -> &SVector<T, M> {
        &self.eta
    }
    /// κ.
    pub fn kappa(&self) -> T {
        self.kappa
    }
    /// The threshold on the smallest singular value of C G1.
    pub fn min_singular_value(&self) -> T {
        self.min_singular_value
    }
}

impl<T: Scalar, const M: usize> ToScalar for MultiInputSmcGains<T, M> {
    type With<U: Scalar> = MultiInputSmcGains<U, M>;
    /// Rebuilds the gains over `U`; gains made with
    /// [`MultiInputSmcGains::outside_theorem`] stay outside it.
    fn to_scalar<U: Scalar>(&self) -> Result<MultiInputSmcGains<U, M>, ParameterError> {
        let (eta, kappa) = (cast_matrix(&self.eta), cast::<T, U>(self.kappa));
        let inside = self.eta.iter().all(|v| to_f64(*v) > 0.0) && to_f64(self.kappa) >= 0.25;
        let gains = if inside {
            MultiInputSmcGains::new(eta)?.with_kappa(kappa)?
        } else {
            MultiInputSmcGains::outside_theorem(eta, kappa)?
        };
        gains.with_min_singular_value(cast(self.min_singular_value))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dobc_core::nalgebra::Vector2;

    #[test]
    fn bounds_are_enforced_with_names() {
        assert_eq!(
            MultiInputSmcGains::new(Vector2::new(1.0, 0.0)).unwrap_err().name,
            "eta[1]"
        );
        let g = MultiInputSmcGains::new(Vector2::new(1.0, 2.0)).unwrap();
        assert_eq!(g.with_kappa(0.2).unwrap_err().name, "kappa");
        assert_eq!(g.with_min_singular_value(0.0).unwrap_err().name, "min_singular_value");
        let g = MultiInputSmcGains::outside_theorem(Vector2::new(-1.0, 1.0), 0.1).unwrap();
        assert_eq!(g.kappa(), 0.1);
    }
}
