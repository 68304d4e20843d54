//! Modelling errors Δf(x) (eq. 20).

use dobc_core::nalgebra::SVector;
use dobc_core::{ModelError, ParameterError, Scalar, ToScalar, cast, lit, require_finite, to_f64};

/// Δf = [0, a sin(x1) x2 + b cos(x1) x2]: Example 1's modelling error with
/// a = −0.2, b = −0.15 ([method §7](dobc_core::method#7-canonical-scenarios), pendulum-adaptive).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PendulumModelError<T> {
    a: T,
    b: T,
}

impl<T: Scalar> PendulumModelError<T> {
    /// Δf2 = a sin(x1) x2 + b cos(x1) x2 (finite a, b).
    pub fn new(a: T, b: T) -> Result<Self, ParameterError> {
        require_finite("a", to_f64(a))?;
        require_finite("b", to_f64(b))?;
        Ok(Self { a, b })
    }

    /// The paper's a = −0.2, b = −0.15.
    pub fn paper() -> Self {
        Self {
            a: lit(-0.2),
            b: lit(-0.15),
        }
    }
}

impl<T: Scalar> ModelError<T, 2> for PendulumModelError<T> {
    #[inline]
    fn value(&self, x: &SVector<T, 2>) -> SVector<T, 2> {
        let (s, c) = x[0].sin_cos();
        SVector::<T, 2>::new(T::zero(), (self.a * s + self.b * c) * x[1])
    }
}

/// Δf = [0, β sin x1]: the gyro's term the nominal model leaves out
/// (Example 2; β = 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GyroModelError<T> {
    beta: T,
}

impl<T: Scalar> GyroModelError<T> {
    /// Δf2 = beta · sin x1 (finite beta).
    pub fn new(beta: T) -> Result<Self, ParameterError> {
        require_finite("beta", to_f64(beta))?;
        Ok(Self { beta })
    }

    /// The paper's β = 1.
    pub fn paper() -> Self {
        Self { beta: T::one() }
    }
}

impl<T: Scalar> ModelError<T, 2> for GyroModelError<T> {
    #[inline]
    fn value(&self, x: &SVector<T, 2>) -> SVector<T, 2> {
        SVector::<T, 2>::new(T::zero(), self.beta * x[0].sin())
    }
}

/// A user-supplied modelling error Δf = F(x).
#[derive(Debug, Clone, Copy)]
pub struct FnModelError<F>(pub F);

impl<T: Scalar, const N: usize, F: Fn(&SVector<T, N>) -> SVector<T, N>> ModelError<T, N> for FnModelError<F> {
    #[inline]
    fn value(&self, x: &SVector<T, N>) -> SVector<T, N> {
        (self.0)(x)
    }
}

impl<T: Scalar> ToScalar for PendulumModelError<T> {
    type With<U: Scalar> = PendulumModelError<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<PendulumModelError<U>, ParameterError> {
        PendulumModelError::new(cast(self.a), cast(self.b))
    }
}

impl<T: Scalar> ToScalar for GyroModelError<T> {
    type With<U: Scalar> = GyroModelError<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<GyroModelError<U>, ParameterError> {
        GyroModelError::new(cast(self.beta))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dobc_core::nalgebra::Vector2;

    #[test]
    fn values() {
        let x = Vector2::new(0.3, -2.0);
        let e = PendulumModelError::<f64>::paper().value(&x);
        assert!((e[1] - (-0.2 * 0.3f64.sin() * -2.0 - 0.15 * 0.3f64.cos() * -2.0)).abs() < 1e-15);
        assert_eq!(e[0], 0.0);
        let e = GyroModelError::<f64>::paper().value(&x);
        assert_eq!(e[1], 0.3f64.sin());
    }
}
