//! Sliding surfaces σ = cᵀē (eq. 2).

use crate::{ParameterError, Scalar, routh_hurwitz, to_f64};
use nalgebra::SVector;

/// A sliding surface over the tracking error ē = x − x_d.
///
/// The controllers of eqs. (14) and (25) need σ and its constant gradient
/// `c = ∂σ/∂ē`.
pub trait SlidingSurface<T: Scalar, const N: usize> {
    /// σ(ē) (eq. 2).
    fn sigma(&self, error: &SVector<T, N>) -> T;
    /// The coefficient vector c = ∂σ/∂ē.
    fn coefficients(&self) -> &SVector<T, N>;
}

/// The linear surface σ = cᵀē of eq. (2), with c checked at construction:
/// every cᵢ finite and > 0, and `c_n s^(n−1) + … + c1` Hurwitz (Routh table).
///
/// $$\sigma = c^\top \bar e, \qquad \bar e = x - x_d, \qquad c_n s^{n-1} + \dots + c_2 s + c_1 \text{ Hurwitz}$$
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearSurface<T: Scalar, const N: usize> {
    c: SVector<T, N>,
}

impl<T: Scalar, const N: usize> LinearSurface<T, N> {
    /// Builds σ = cᵀē, rejecting a c that is not positive or not Hurwitz.
    pub fn new(c: SVector<T, N>) -> Result<Self, ParameterError> {
        for (i, v) in c.iter().enumerate() {
            let v = to_f64(*v);
            if !(v.is_finite() && v > 0.0) {
                return Err(ParameterError::new(format!("c[{}]", i + 1), v, "finite and > 0"));
            }
        }
        let descending: Vec<f64> = c.iter().rev().map(|v| to_f64(*v)).collect();
        routh_hurwitz(&descending).map_err(|e| {
            ParameterError::new(
                "c",
                to_f64(c[N - 1]),
                format!("coefficients of a Hurwitz polynomial c_n s^(n-1) + ... + c1 ({e})"),
            )
        })?;
        Ok(Self { c })
    }

    /// The surface whose polynomial is `(s + λ)^(n−1)`: all closed-loop
    /// sliding-mode poles at −λ, c_n = 1.
    pub fn with_pole(lambda: T) -> Result<Self, ParameterError> {
        let l = to_f64(lambda);
        if !(l.is_finite() && l > 0.0) {
            return Err(ParameterError::new("lambda", l, "finite and > 0"));
        }
        // c_{k+1} = binom(n−1, k) λ^(n−1−k), k = 0..n−1.
        let mut c = SVector::<T, N>::zeros();
        let m = N - 1;
        let mut binom = T::one();
        for k in 0..N {
            c[k] = binom * lambda.powi((m - k) as i32);
            binom = binom * crate::lit::<T>((m - k) as f64) / crate::lit::<T>((k + 1) as f64);
        }
        Self::new(c)
    }
}

impl<T: Scalar, const N: usize> SlidingSurface<T, N> for LinearSurface<T, N> {
    #[inline]
    fn sigma(&self, error: &SVector<T, N>) -> T {
        self.c.dot(error)
    }
    #[inline]
    fn coefficients(&self) -> &SVector<T, N> {
        &self.c
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Vector2, Vector3};

    #[test]
    fn rejects_non_positive_and_non_hurwitz() {
        let e = LinearSurface::new(Vector2::new(1.0, -1.0)).unwrap_err();
        assert_eq!(e.name, "c[2]");
        // 1 + 1 s + 2 s^2 … fine; s^2 + s + 1 via c=[1,1,1] fine; c=[2,1,1] => s^2 + s + 2 fine.
        LinearSurface::new(Vector3::new(2.0, 1.0, 1.0)).unwrap();
        // n = 4: c4 s^3 + c3 s^2 + c2 s + c1 = s^3 + s^2 + s + 2 is not Hurwitz.
        let e = LinearSurface::new(nalgebra::Vector4::new(2.0, 1.0, 1.0, 1.0)).unwrap_err();
        assert_eq!(e.name, "c");
    }

    #[test]
    fn with_pole_gives_binomial_coefficients() {
        let s = LinearSurface::<f64, 3>::with_pole(2.0).unwrap();
        // (s + 2)^2 = s^2 + 4 s + 4 → c = [4, 4, 1]
        assert_eq!(*s.coefficients(), Vector3::new(4.0, 4.0, 1.0));
        assert_eq!(s.sigma(&Vector3::new(1.0, 1.0, 1.0)), 9.0);
    }
}
