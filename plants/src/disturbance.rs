//! Disturbance signals d(t, x), composable by [`Sum`].

use crate::component::component;
use dobc_core::nalgebra::SVector;
use dobc_core::{Disturbance, ParameterError, Scalar, ToScalar, cast, require_finite, to_f64};

/// d ≡ 0.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ZeroDisturbance;

impl<T: Scalar, const N: usize> Disturbance<T, N> for ZeroDisturbance {
    #[inline]
    fn value(&self, _t: T, _x: &SVector<T, N>) -> T {
        T::zero()
    }
    #[inline]
    fn time_only(&self, _t: T) -> Option<T> {
        Some(T::zero())
    }
}

/// d = d0, the constant disturbance of Section 3 (ḋ = 0, eq. 3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantDisturbance<T>(T);

impl<T: Scalar> ConstantDisturbance<T> {
    /// d = `value` (finite).
    pub fn new(value: T) -> Result<Self, ParameterError> {
        require_finite("d", to_f64(value))?;
        Ok(Self(value))
    }
}

impl<T: Scalar, const N: usize> Disturbance<T, N> for ConstantDisturbance<T> {
    #[inline]
    fn value(&self, _t: T, _x: &SVector<T, N>) -> T {
        self.0
    }
    #[inline]
    fn time_only(&self, _t: T) -> Option<T> {
        Some(self.0)
    }
}

/// d = A sin(ωt + φ).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sinusoid<T> {
    amplitude: T,
    omega: T,
    phase: T,
}

impl<T: Scalar> Sinusoid<T> {
    /// d = amplitude · sin(omega · t + phase); all finite.
    pub fn new(amplitude: T, omega: T, phase: T) -> Result<Self, ParameterError> {
        require_finite("amplitude", to_f64(amplitude))?;
        require_finite("omega", to_f64(omega))?;
        require_finite("phase", to_f64(phase))?;
        Ok(Self {
            amplitude,
            omega,
            phase,
        })
    }
}

impl<T: Scalar, const N: usize> Disturbance<T, N> for Sinusoid<T> {
    #[inline]
    fn value(&self, t: T, _x: &SVector<T, N>) -> T {
        self.amplitude * (self.omega * t + self.phase).sin()
    }
    #[inline]
    fn time_only(&self, t: T) -> Option<T> {
        Some(Disturbance::<T, N>::value(self, t, &SVector::zeros()))
    }
}

/// d = slope · t: a ramp (beyond the paper), the disturbance the NDO lags
/// by ḋ/λ and a higher-order observer follows without steady error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ramp<T> {
    slope: T,
}

impl<T: Scalar> Ramp<T> {
    /// d = slope · t (finite slope).
    pub fn new(slope: T) -> Result<Self, ParameterError> {
        require_finite("slope", to_f64(slope))?;
        Ok(Self { slope })
    }
}

impl<T: Scalar, const N: usize> Disturbance<T, N> for Ramp<T> {
    #[inline]
    fn value(&self, t: T, _x: &SVector<T, N>) -> T {
        self.slope * t
    }
    #[inline]
    fn time_only(&self, t: T) -> Option<T> {
        Some(self.slope * t)
    }
}

/// d = A sin(x1 · x2): Example 1's disturbance with A = 0.2 ([method §7](dobc_core::method#7-canonical-scenarios)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SineOfStateProduct<T> {
    amplitude: T,
}

impl<T: Scalar> SineOfStateProduct<T> {
    /// d = amplitude · sin(x1 x2) (finite amplitude).
    pub fn new(amplitude: T) -> Result<Self, ParameterError> {
        require_finite("amplitude", to_f64(amplitude))?;
        Ok(Self { amplitude })
    }
}

/// Defined for N ≥ 2; on a smaller state the value is NaN (an error at the
/// closed loop's first evaluation), never a panic.
impl<T: Scalar, const N: usize> Disturbance<T, N> for SineOfStateProduct<T> {
    #[inline]
    fn value(&self, _t: T, x: &SVector<T, N>) -> T {
        self.amplitude * (component(x, 0) * component(x, 1)).sin()
    }
}

/// d = f sin(ωt) sin x1: the gyro's forcing, Example 2 (f = 35.5, ω = 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GyroForcing<T> {
    amplitude: T,
    omega: T,
}

impl<T: Scalar> GyroForcing<T> {
    /// d = amplitude · sin(omega · t) · sin(x1); both finite.
    pub fn new(amplitude: T, omega: T) -> Result<Self, ParameterError> {
        require_finite("amplitude", to_f64(amplitude))?;
        require_finite("omega", to_f64(omega))?;
        Ok(Self { amplitude, omega })
    }

    /// The paper's f = 35.5, ω = 2.
    pub fn paper() -> Self {
        Self {
            amplitude: dobc_core::lit(35.5),
            omega: dobc_core::lit(2.0),
        }
    }
}

/// Defined for N ≥ 1; on an empty state the value is NaN.
impl<T: Scalar, const N: usize> Disturbance<T, N> for GyroForcing<T> {
    #[inline]
    fn value(&self, t: T, x: &SVector<T, N>) -> T {
        self.amplitude * (self.omega * t).sin() * component(x, 0).sin()
    }
}

/// d = a(t, x) + b(t, x): composes any two disturbances, at no cost.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sum<A, B>(pub A, pub B);

impl<T: Scalar, const N: usize, A: Disturbance<T, N>, B: Disturbance<T, N>> Disturbance<T, N> for Sum<A, B> {
    #[inline]
    fn value(&self, t: T, x: &SVector<T, N>) -> T {
        self.0.value(t, x) + self.1.value(t, x)
    }
    /// a(t) + b(t) when both depend on t alone (the same sum as `value`).
    #[inline]
    fn time_only(&self, t: T) -> Option<T> {
        Some(self.0.time_only(t)? + self.1.time_only(t)?)
    }
}

/// A user-supplied disturbance d = F(t, x).
#[derive(Debug, Clone, Copy)]
pub struct FnDisturbance<F>(pub F);

impl<T: Scalar, const N: usize, F: Fn(T, &SVector<T, N>) -> T> Disturbance<T, N> for FnDisturbance<F> {
    #[inline]
    fn value(&self, t: T, x: &SVector<T, N>) -> T {
        (self.0)(t, x)
    }
}

impl ToScalar for ZeroDisturbance {
    type With<U: Scalar> = ZeroDisturbance;
    fn to_scalar<U: Scalar>(&self) -> Result<ZeroDisturbance, ParameterError> {
        Ok(ZeroDisturbance)
    }
}

impl<T: Scalar> ToScalar for ConstantDisturbance<T> {
    type With<U: Scalar> = ConstantDisturbance<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<ConstantDisturbance<U>, ParameterError> {
        ConstantDisturbance::new(cast(self.0))
    }
}

impl<T: Scalar> ToScalar for Sinusoid<T> {
    type With<U: Scalar> = Sinusoid<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Sinusoid<U>, ParameterError> {
        Sinusoid::new(cast(self.amplitude), cast(self.omega), cast(self.phase))
    }
}

impl<T: Scalar> ToScalar for Ramp<T> {
    type With<U: Scalar> = Ramp<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Ramp<U>, ParameterError> {
        Ramp::new(cast(self.slope))
    }
}

impl<T: Scalar> ToScalar for SineOfStateProduct<T> {
    type With<U: Scalar> = SineOfStateProduct<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<SineOfStateProduct<U>, ParameterError> {
        SineOfStateProduct::new(cast(self.amplitude))
    }
}

impl<T: Scalar> ToScalar for GyroForcing<T> {
    type With<U: Scalar> = GyroForcing<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<GyroForcing<U>, ParameterError> {
        GyroForcing::new(cast(self.amplitude), cast(self.omega))
    }
}

impl<A: ToScalar, B: ToScalar> ToScalar for Sum<A, B> {
    type With<U: Scalar> = Sum<A::With<U>, B::With<U>>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        Ok(Sum(self.0.to_scalar()?, self.1.to_scalar()?))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dobc_core::nalgebra::Vector2;

    #[test]
    fn pieces_and_sums() {
        let x = Vector2::new(0.5, 2.0);
        let d = Sum(
            ConstantDisturbance::new(0.5).unwrap(),
            Sinusoid::new(0.3, 2.0, 0.0).unwrap(),
        );
        assert!((Disturbance::<f64, 2>::value(&d, 1.0, &x) - (0.5 + 0.3 * 2.0f64.sin())).abs() < 1e-15);
        let d = SineOfStateProduct::new(0.2).unwrap();
        assert!((d.value(0.0, &x) - 0.2 * 1.0f64.sin()).abs() < 1e-15);
        let d = GyroForcing::<f64>::paper();
        assert!((d.value(0.25, &x) - 35.5 * 0.5f64.sin() * 0.5f64.sin()).abs() < 1e-12);
        let d = FnDisturbance(|t: f64, x: &Vector2<f64>| t * x[1]);
        assert_eq!(d.value(3.0, &x), 6.0);
        assert_eq!(ConstantDisturbance::new(f64::INFINITY).unwrap_err().name, "d");
        let d = Ramp::new(0.2).unwrap();
        assert_eq!(Disturbance::<f64, 2>::value(&d, 3.0, &x), 0.2 * 3.0);
        assert_eq!(Ramp::new(f64::NAN).unwrap_err().name, "slope");
    }
}
