//! What the digital controller measures: the plant state with Gaussian
//! noise and quantisation (method §11).

use crate::error::{require_non_negative, require_positive};
use crate::{GaussianNoise, ParameterError, Scalar, ToScalar, cast, lit, to_f64};
use nalgebra::SVector;

/// The measurement of x at a sample:
///
/// ```text
/// x_m = q · round((x + σ_n ξ) / q),   ξ ~ N(0, I)
/// ```
///
/// with noise standard deviation σ_n ≥ 0 and quantum q > 0 (the same on
/// every component; without a quantum, no rounding; ties round away from
/// zero). With σ_n = 0 and no quantum the measurement is exact and no
/// random number is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measurement<T> {
    noise_std: T,
    quantum: Option<T>,
}

impl<T: Scalar> Measurement<T> {
    /// x_m = x.
    pub fn exact() -> Self {
        Self {
            noise_std: T::zero(),
            quantum: None,
        }
    }

    /// Noise of standard deviation `noise_std` (finite, ≥ 0) and quantum
    /// `quantum` (finite, > 0, when given); errors name `noise_std` or
    /// `quantum`.
    pub fn new(noise_std: T, quantum: Option<T>) -> Result<Self, ParameterError> {
        require_non_negative("noise_std", to_f64(noise_std))?;
        if let Some(q) = quantum {
            require_positive("quantum", to_f64(q))?;
        }
        Ok(Self { noise_std, quantum })
    }

    /// σ_n.
    pub fn noise_std(&self) -> T {
        self.noise_std
    }

    /// q.
    pub fn quantum(&self) -> Option<T> {
        self.quantum
    }

    /// True when x_m = x.
    pub fn is_exact(&self) -> bool {
        self.noise_std == T::zero() && self.quantum.is_none()
    }

    /// x_m for the true `x`, drawing from `noise` only when σ_n > 0 (N
    /// samples, in component order).
    #[inline]
    pub fn measure<const N: usize>(&self, x: &SVector<T, N>, noise: &mut GaussianNoise) -> SVector<T, N> {
        let mut m = *x;
        if self.noise_std > T::zero() {
            for v in m.iter_mut() {
                *v += self.noise_std * lit::<T>(noise.next_standard_normal());
            }
        }
        if let Some(q) = self.quantum {
            for v in m.iter_mut() {
                *v = (*v / q).round() * q;
            }
        }
        m
    }
}

impl<T: Scalar> ToScalar for Measurement<T> {
    type With<U: Scalar> = Measurement<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Measurement<U>, ParameterError> {
        Measurement::new(cast(self.noise_std), self.quantum.map(cast))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector2;

    #[test]
    fn exact_draws_nothing_and_quantum_rounds() {
        let mut noise = GaussianNoise::new(1);
        let before = noise.clone();
        let x = Vector2::new(0.123456f64, -0.98765);
        assert_eq!(Measurement::exact().measure(&x, &mut noise), x);
        assert_eq!(noise, before);
        let q = Measurement::new(0.0, Some(0.01)).unwrap();
        let m = q.measure(&x, &mut noise);
        assert!((m[0] - 0.12).abs() < 1e-15 && (m[1] + 0.99).abs() < 1e-15, "{m}");
        assert_eq!(noise, before);
    }

    #[test]
    fn noise_has_its_standard_deviation() {
        let mut noise = GaussianNoise::new(3);
        let m = Measurement::new(0.1, None).unwrap();
        let n = 20_000;
        let mut sq = 0.0;
        for _ in 0..n {
            sq += m.measure(&Vector2::new(1.0f64, 0.0), &mut noise)[1].powi(2);
        }
        let std = (sq / n as f64).sqrt();
        assert!((std - 0.1).abs() < 0.002, "{std}");
    }

    #[test]
    fn bad_values_name_their_key() {
        assert_eq!(Measurement::new(-1.0, None).unwrap_err().name, "noise_std");
        assert_eq!(Measurement::new(0.0, Some(0.0)).unwrap_err().name, "quantum");
    }
}
