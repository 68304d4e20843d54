//! Input uncertainties Δu(x, t) (eq. 20).

use crate::component::component;
use dobc_core::nalgebra::SVector;
use dobc_core::{InputUncertainty, ParameterError, Scalar, ToScalar, cast, lit, require_finite, to_f64};

/// Δu = a cos(t) x1² + b sin(t) x2²: Example 1's input uncertainty with
/// a = −0.3, b = −0.2 ([method §7](dobc_core::method#7-canonical-scenarios)). It satisfies Assumption 2 with
/// ψ = [x1², x2²] and ρ* = [|a|, |b|].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadraticInputUncertainty<T> {
    a: T,
    b: T,
}

impl<T: Scalar> QuadraticInputUncertainty<T> {
    /// Δu = a cos(t) x1² + b sin(t) x2² (finite a, b).
    pub fn new(a: T, b: T) -> Result<Self, ParameterError> {
        require_finite("a", to_f64(a))?;
        require_finite("b", to_f64(b))?;
        Ok(Self { a, b })
    }

    /// The paper's a = −0.3, b = −0.2.
    pub fn paper() -> Self {
        Self {
            a: lit(-0.3),
            b: lit(-0.2),
        }
    }

    /// The coefficients (a, b).
    pub fn coefficients(&self) -> (T, T) {
        (self.a, self.b)
    }
}

/// Defined for N ≥ 2; on a smaller state the value is NaN (an error at the
/// closed loop's first evaluation), never a panic.
impl<T: Scalar, const N: usize> InputUncertainty<T, N> for QuadraticInputUncertainty<T> {
    #[inline]
    fn value(&self, t: T, x: &SVector<T, N>) -> T {
        let (s, c) = t.sin_cos();
        let (x1, x2) = (component(x, 0), component(x, 1));
        self.a * c * x1 * x1 + self.b * s * x2 * x2
    }
}

/// A user-supplied input uncertainty Δu = F(t, x).
#[derive(Debug, Clone, Copy)]
pub struct FnInputUncertainty<F>(pub F);

impl<T: Scalar, const N: usize, F: Fn(T, &SVector<T, N>) -> T> InputUncertainty<T, N> for FnInputUncertainty<F> {
    #[inline]
    fn value(&self, t: T, x: &SVector<T, N>) -> T {
        (self.0)(t, x)
    }
}

impl<T: Scalar> ToScalar for QuadraticInputUncertainty<T> {
    type With<U: Scalar> = QuadraticInputUncertainty<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<QuadraticInputUncertainty<U>, ParameterError> {
        QuadraticInputUncertainty::new(cast(self.a), cast(self.b))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dobc_core::nalgebra::Vector2;

    #[test]
    fn value_matches_formula() {
        let du = QuadraticInputUncertainty::<f64>::paper();
        let x = Vector2::new(0.5, 2.0);
        let v: f64 = InputUncertainty::<f64, 2>::value(&du, 1.0, &x);
        assert!((v - (-0.3 * 1.0f64.cos() * 0.25 - 0.2 * 1.0f64.sin() * 4.0)).abs() < 1e-15);
    }
}
