//! The chaotic symmetric gyro (eq. 41).

use dobc_core::nalgebra::SVector;
use dobc_core::{
    CompanionTerms, ParameterError, Plant, Scalar, ToScalar, cast, lit, require_finite, require_non_negative, to_f64,
};

/// Parameters of the gyro's nominal model (α², c1, c2). β and the forcing
/// f sin(ωt) belong to the truth ([`crate::GyroModelError`],
/// [`crate::GyroForcing`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GyroParameters<T> {
    /// α² (the paper: 100).
    pub alpha_sq: T,
    /// Linear damping c1 (0.5).
    pub c1: T,
    /// Cubic damping c2 (0.05).
    pub c2: T,
}

impl<T: Scalar> GyroParameters<T> {
    /// The paper's values α² = 100, c1 = 0.5, c2 = 0.05.
    pub fn paper() -> Self {
        Self {
            alpha_sq: lit(100.0),
            c1: lit(0.5),
            c2: lit(0.05),
        }
    }
}

/// The nominal gyro of eq. (41) ([method §6](dobc_core::method#6-plants)), with u entering x2 and g2 = [0, 1]:
///
/// ```text
/// f  = [ x2,  −α² (1 − cos x1)² / sin³x1 − c1 x2 − c2 x2³ ]
/// g1 = g2 = [ 0, 1 ]
/// ```
///
/// $$\dot x_2 = -\alpha^2 \frac{(1 - \cos x_1)^2}{\sin^3 x_1} - c_1 x_2 - c_2 x_2^3 + u \qquad \text{(41, nominal part)}$$
///
/// `(1 − cos x)² / sin³x` is evaluated in the half-angle form
/// `½ tan(x/2) / cos²(x/2)`, finite (zero) at x1 = 0 and singular only at
/// x1 = ±π. The paper's β sin x1 is *not* here: it is the modelling error Δf
/// that the adaptive controller learns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gyro<T> {
    p: GyroParameters<T>,
}

impl<T: Scalar> Gyro<T> {
    /// A gyro with finite, non-negative α², c1, c2.
    pub fn new(p: GyroParameters<T>) -> Result<Self, ParameterError> {
        require_non_negative("alpha_sq", to_f64(p.alpha_sq))?;
        require_non_negative("c1", to_f64(p.c1))?;
        require_non_negative("c2", to_f64(p.c2))?;
        require_finite("alpha_sq", to_f64(p.alpha_sq))?;
        Ok(Self { p })
    }

    /// The paper's gyro ([`GyroParameters::paper`]).
    pub fn paper() -> Self {
        Self {
            p: GyroParameters::paper(),
        }
    }

    /// Its parameters.
    pub fn parameters(&self) -> &GyroParameters<T> {
        &self.p
    }
}

/// `(1 − cos x)² / sin³x = ½ tan(x/2) / cos²(x/2)`, finite at x = 0.
#[inline]
pub(crate) fn restoring<T: Scalar>(x: T) -> T {
    let (s, c) = (x * lit::<T>(0.5)).sin_cos();
    s / (lit::<T>(2.0) * c * c * c)
}

impl<T: Scalar> Plant<T, 2> for Gyro<T> {
    type Terms = CompanionTerms<T, 2>;

    #[inline]
    fn terms(&self, x: &SVector<T, 2>) -> CompanionTerms<T, 2> {
        let GyroParameters { alpha_sq, c1, c2 } = self.p;
        let f2 = -alpha_sq * restoring(x[0]) - c1 * x[1] - c2 * x[1] * x[1] * x[1];
        CompanionTerms::new(*x, f2, T::one(), T::one())
    }
}

impl<T: Scalar> ToScalar for Gyro<T> {
    type With<U: Scalar> = Gyro<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Gyro<U>, ParameterError> {
        Gyro::new(GyroParameters {
            alpha_sq: cast(self.p.alpha_sq),
            c1: cast(self.p.c1),
            c2: cast(self.p.c2),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dobc_core::VectorFields;

    #[test]
    fn half_angle_form_equals_the_printed_form() {
        for x in [0.3f64, -0.7, 1.2, 2.5, -3.0] {
            let printed = (1.0 - x.cos()).powi(2) / x.sin().powi(3);
            assert!(
                (restoring(x) - printed).abs() < 1e-12 * printed.abs().max(1.0),
                "x = {x}"
            );
        }
        assert_eq!(restoring(0.0f64), 0.0);
        // Near 0 it behaves like x/4.
        assert!((restoring(1e-6f64) - 0.25e-6).abs() < 1e-15);
    }

    #[test]
    fn vector_field_matches_hand_computation() {
        let g = Gyro::<f64>::paper();
        // x = [0.5, 1.0]: (1 − cos .5)²/sin³.5 = (0.122417438)²/0.110195...
        //  = 0.014986029/0.110195407 = 0.135994...; f2 = −13.5994 − 0.5 − 0.05
        let x = SVector::<f64, 2>::new(0.5, 1.0);
        let r = (1.0 - 0.5f64.cos()).powi(2) / 0.5f64.sin().powi(3);
        assert!((r - 0.135_995).abs() < 1e-5, "{r}");
        let t = g.terms(&x);
        assert!((t.f_n - (-100.0 * r - 0.55)).abs() < 1e-10);
        assert_eq!(t.f()[0], 1.0);
        assert_eq!(t.g1(), SVector::<f64, 2>::new(0.0, 1.0));
        assert_eq!(t.g2(), SVector::<f64, 2>::new(0.0, 1.0));
        // Finite at x1 = 0.
        let t = g.terms(&SVector::<f64, 2>::new(0.0, 0.5));
        assert!((t.f_n - (-0.25 - 0.05 * 0.125)).abs() < 1e-15);
        // Singular at x1 = π.
        let t = g.terms(&SVector::<f64, 2>::new(std::f64::consts::PI, 0.0));
        assert!(t.f_n.abs() > 1e15 || !t.f_n.is_finite());
    }
}
