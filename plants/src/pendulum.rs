//! The cart–pole inverted pendulum (eq. 39).

use dobc_core::nalgebra::SVector;
use dobc_core::{CompanionTerms, ParameterError, Plant, Scalar, ToScalar, cast, lit, require_positive, to_f64};

/// Physical parameters of the inverted pendulum.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PendulumParameters<T> {
    /// Gravitational acceleration g (m/s²).
    pub gravity: T,
    /// Cart mass m_c (kg).
    pub cart_mass: T,
    /// Pole mass m (kg).
    pub pole_mass: T,
    /// Half length of the pole l (m).
    pub half_length: T,
}

impl<T: Scalar> PendulumParameters<T> {
    /// The paper's values: g = 9.8 m/s², m_c = 1 kg, m = 0.1 kg, l = 0.5 m.
    pub fn paper() -> Self {
        Self {
            gravity: lit(9.8),
            cart_mass: lit(1.0),
            pole_mass: lit(0.1),
            half_length: lit(0.5),
        }
    }
}

/// The inverted pendulum on a cart with force input (eq. 39, [method §6](dobc_core::method#6-plants)),
/// x1 = θ (rad), x2 = θ̇ (rad/s), u = force (N):
///
/// ```text
/// den = l (4/3 − m cos²x1 / (m_c + m))
/// f   = [ x2,  (g sin x1 − m l x2² cos x1 sin x1 / (m_c + m)) / den ]
/// g1  = [ 0,   (cos x1 / (m_c + m)) / den ]
/// g2  = [ 0, 1 ]
/// ```
///
///
/// $$\mathrm{den} = l \Big(\frac43 - \frac{m \cos^2 x_1}{m_c + m}\Big), \quad f = \begin{bmatrix} x_2 \\\\ \dfrac{g \sin x_1 - m l x_2^2 \cos x_1 \sin x_1 / (m_c + m)}{\mathrm{den}} \end{bmatrix}, \quad g_1 = \begin{bmatrix} 0 \\\\ \dfrac{\cos x_1 / (m_c + m)}{\mathrm{den}} \end{bmatrix}, \quad g_2 = \begin{bmatrix} 0 \\\\ 1 \end{bmatrix} \qquad (39)$$
/// g1 vanishes at |x1| = π/2: there the input has no authority.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InvertedPendulum<T> {
    p: PendulumParameters<T>,
}

impl<T: Scalar> InvertedPendulum<T> {
    /// A pendulum with the given parameters, all finite and > 0.
    pub fn new(p: PendulumParameters<T>) -> Result<Self, ParameterError> {
        require_positive("gravity", to_f64(p.gravity))?;
        require_positive("cart_mass", to_f64(p.cart_mass))?;
        require_positive("pole_mass", to_f64(p.pole_mass))?;
        require_positive("half_length", to_f64(p.half_length))?;
        Ok(Self { p })
    }

    /// The paper's pendulum ([`PendulumParameters::paper`]).
    pub fn paper() -> Self {
        Self {
            p: PendulumParameters::paper(),
        }
    }

    /// Its parameters.
    pub fn parameters(&self) -> &PendulumParameters<T> {
        &self.p
    }
}

impl<T: Scalar> Plant<T, 2> for InvertedPendulum<T> {
    type Terms = CompanionTerms<T, 2>;

    /// f = [x2, f2], g1 = [0, b], g2 = [0, 1] in companion form.
    #[inline]
    fn terms(&self, x: &SVector<T, 2>) -> CompanionTerms<T, 2> {
        let PendulumParameters {
            gravity,
            cart_mass,
            pole_mass,
            half_length,
        } = self.p;
        let (s, c) = x[0].sin_cos();
        let total = cart_mass + pole_mass;
        let den = half_length * (lit::<T>(4.0 / 3.0) - pole_mass * c * c / total);
        let f2 = (gravity * s - pole_mass * half_length * x[1] * x[1] * c * s / total) / den;
        CompanionTerms::new(*x, f2, c / total / den, T::one())
    }
}

impl<T: Scalar> ToScalar for InvertedPendulum<T> {
    type With<U: Scalar> = InvertedPendulum<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<InvertedPendulum<U>, ParameterError> {
        InvertedPendulum::new(PendulumParameters {
            gravity: cast(self.p.gravity),
            cart_mass: cast(self.p.cart_mass),
            pole_mass: cast(self.p.pole_mass),
            half_length: cast(self.p.half_length),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dobc_core::VectorFields;

    #[test]
    fn vector_field_matches_hand_computation() {
        let p = InvertedPendulum::<f64>::paper();
        // x = [0.2, 0.1]: cos 0.2 = 0.980066577841, sin 0.2 = 0.198669330795
        // den = 0.5 (4/3 − 0.1·0.960530497/1.1) = 0.5 (1.333333333 − 0.087320954) = 0.623006190
        // f2 = (9.8·0.198669331 − 0.1·0.5·0.01·0.980066578·0.198669331/1.1)/den
        //    = (1.946959442 − 0.000088505)/0.623006190 = 3.124962433
        // g1_2 = (0.980066578/1.1)/0.623006190 = 1.430113587
        let t = p.terms(&SVector::<f64, 2>::new(0.2, 0.1));
        let (f, g1, g2) = (t.f(), t.g1(), t.g2());
        assert_eq!(f[0], 0.1);
        assert!((f[1] - 3.124_962_433).abs() < 1e-8, "{}", f[1]);
        assert!((g1[1] - 1.430_113_587).abs() < 1e-8, "{}", g1[1]);
        assert_eq!(g1[0], 0.0);
        assert_eq!(g2, SVector::<f64, 2>::new(0.0, 1.0));
        // x = [0, 0]: f2 = 0, g1_2 = (1/1.1)/(0.5(4/3 − 0.1/1.1)) = 1.463414634
        let t = p.terms(&SVector::<f64, 2>::zeros());
        assert_eq!(t.f_n, 0.0);
        assert!((t.b - 1.463_414_634).abs() < 1e-8);
        // At |x1| = π/2 the input gain vanishes.
        let t = p.terms(&SVector::<f64, 2>::new(std::f64::consts::FRAC_PI_2, 0.0));
        assert!(t.b.abs() < 1e-15);
    }

    #[test]
    fn rejects_bad_parameters() {
        let mut p = PendulumParameters::<f64>::paper();
        p.half_length = -0.5;
        assert_eq!(InvertedPendulum::new(p).unwrap_err().name, "half_length");
    }
}
