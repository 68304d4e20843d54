//! A predefined-time sliding surface for a second-order plant: on it the
//! error obeys the predefined-time stable law of Sánchez-Torres,
//! Gómez-Gutiérrez, López & Loukianov (2018).

// The f64 float functions through simba: std's with `std`, libm's without.
use dobc_core::nalgebra::{ComplexField, Vector2};
use dobc_core::{
    EvalError, ParameterError, ReferencePoint, Scalar, SlidingDynamics, SlidingSurface, ToScalar, VectorFields, cast,
    to_f64,
};

use crate::graph_surface::{ErrorShape, graph_sliding_surface};
use crate::terminal_surface::signed_power;

/// The predefined-time sliding surface, n = 2 (method §10.2):
///
/// ```text
/// s = e2 + φ(e1),   φ(e1) = (T_c p)⁻¹ exp(|e1|^p) e1^{1−p},   e^r := sign(e)|e|^r
/// T_c > 0,   0 < p ≤ 1/2
/// ```
///
/// $$s = e_2 + \frac{1}{T_c\,p}\,e^{\lvert e_1\rvert^p}\lceil e_1\rfloor^{1-p}$$
///
/// On s = 0 the error obeys ė1 = −φ(e1), the predefined-time stable system
/// of Sánchez-Torres et al. (2018, Lemma 1): dt = −T_c p z^{p−1}e^{−z^p} dz
/// for z = |e1|, so e1 reaches 0 from e1(t_r) at exactly
///
/// $$t_s = T_c\big(1 - e^{-\lvert e_1(t_r)\rvert^p}\big) < T_c$$
///
/// ([`PredefinedTimeSurface::time_on_surface`]): T_c, a parameter, is the
/// least upper bound over all initial errors
/// ([`PredefinedTimeSurface::settling_time_bound`]).
///
/// Along the nominal plant ρ = 1 and a = f_n − ẋ_{2d} + φ′(e1) e2, with
/// φ′(e1) = (T_c p)⁻¹ e^{|e1|^p}(p + (1 − p)|e1|^{−p}), unbounded at
/// e1 = 0: singular off s = 0 as the fixed-time surface is
/// ([`crate::FixedTimeSurface`]). On s = 0, φ′φ ~ (1 − p)/(T_c p)²
/// e1^{1−2p}, bounded for p ≤ 1/2: the paper's 0 < p ≤ 1 is narrowed to
/// that. At e1 = 0 exactly φ′(e1)e2 is taken as 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PredefinedTimeSurface<T> {
    t_c: T,
    p: T,
}

impl<T: Scalar> PredefinedTimeSurface<T> {
    /// The surface with predefined time `t_c` (finite, > 0) and exponent
    /// `p` ∈ (0, 1/2].
    pub fn new(t_c: T, p: T) -> Result<Self, ParameterError> {
        let tc = to_f64(t_c);
        if !(tc.is_finite() && tc > 0.0) {
            return Err(ParameterError::new("t_c", tc, "finite and > 0"));
        }
        let pf = to_f64(p);
        if !(pf > 0.0 && pf <= 0.5) {
            return Err(ParameterError::new(
                "p",
                pf,
                "in (0, 1/2] (p ≤ 1: Sánchez-Torres et al. 2018; p ≤ 1/2: a bounded on s = 0)",
            ));
        }
        Ok(Self { t_c, p })
    }

    /// T_c.
    pub fn predefined_time(&self) -> T {
        self.t_c
    }

    /// p.
    pub fn exponent(&self) -> T {
        self.p
    }

    /// s at the tracking error e = x − x_d.
    #[inline]
    pub fn s(&self, e: &Vector2<T>) -> T {
        e[1] + self.phi(e[0])
    }

    /// The least upper bound of the time to e1 = 0 on s = 0: T_c.
    pub fn settling_time_bound(&self) -> f64 {
        to_f64(self.t_c)
    }

    /// The exact time to e1 = 0 on s = 0 from e1(t_r) = `e1`:
    /// T_c(1 − exp(−|e1|^p)).
    pub fn time_on_surface(&self, e1: f64) -> f64 {
        let (tc, p) = (to_f64(self.t_c), to_f64(self.p));
        tc * (1.0 - ComplexField::exp(-ComplexField::powf(e1.abs(), p)))
    }
}

impl<T: Scalar> ErrorShape<T> for PredefinedTimeSurface<T> {
    /// φ(e1) = (T_c p)⁻¹ exp(|e1|^p) e1^{1−p}.
    #[inline]
    fn phi(&self, e1: T) -> T {
        e1.abs().powf(self.p).exp() * signed_power(e1, T::one() - self.p) / (self.t_c * self.p)
    }

    /// φ′(z) = (T_c p)⁻¹ exp(z^p)(p + (1 − p) z^{−p}).
    #[inline]
    fn slope(&self, z: T) -> T {
        let zp = z.powf(self.p);
        zp.exp() * (self.p + (T::one() - self.p) / zp) / (self.t_c * self.p)
    }
}

graph_sliding_surface!(PredefinedTimeSurface);

impl<T: Scalar> ToScalar for PredefinedTimeSurface<T> {
    type With<U: Scalar> = PredefinedTimeSurface<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<PredefinedTimeSurface<U>, ParameterError> {
        PredefinedTimeSurface::new(cast(self.t_c), cast(self.p))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph_surface::assert_sigma_dot_matches_a_finite_difference;

    #[test]
    fn parameters_are_checked_with_names() {
        assert_eq!(PredefinedTimeSurface::new(0.0, 0.5).unwrap_err().name, "t_c");
        assert_eq!(PredefinedTimeSurface::new(f64::INFINITY, 0.5).unwrap_err().name, "t_c");
        assert_eq!(PredefinedTimeSurface::new(1.0, 0.0).unwrap_err().name, "p");
        assert_eq!(PredefinedTimeSurface::new(1.0, 0.6).unwrap_err().name, "p");
        let s = PredefinedTimeSurface::new(2.0, 0.5).unwrap();
        assert_eq!(s.to_scalar::<f32>().unwrap().exponent(), 0.5);
        assert!(
            PredefinedTimeSurface::new(1e-60, 0.5)
                .unwrap()
                .to_scalar::<f32>()
                .is_err()
        );
    }

    #[test]
    fn sigma_dot_matches_a_finite_difference() {
        assert_sigma_dot_matches_a_finite_difference(&PredefinedTimeSurface::new(2.0, 0.4).unwrap());
    }

    #[test]
    fn time_on_surface_solves_the_scalar_law_and_tends_to_t_c() {
        // ė1 = −φ(e1) by RK4 from e1 = 0.8 until e1 ≤ 0 (h = 1e-5), against
        // the closed form; e1 must reach 0 (not approach it).
        let s = PredefinedTimeSurface::new(1.5, 0.5).unwrap();
        let (mut e1, mut t, h) = (0.8_f64, 0.0, 1e-5);
        let rate = |e: f64| -s.phi(e.max(0.0));
        while e1 > 0.0 && t < 10.0 {
            let k1 = rate(e1);
            let k2 = rate(e1 + 0.5 * h * k1);
            let k3 = rate(e1 + 0.5 * h * k2);
            let k4 = rate(e1 + h * k3);
            e1 += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            t += h;
        }
        let exact = s.time_on_surface(0.8);
        // The zero crossing within one step; the non-smooth end (e1^{1/2})
        // costs RK4 its order there: a few steps' worth.
        assert!((t - exact).abs() < 1e-3, "{t} vs {exact}");
        assert!(s.time_on_surface(1e6) <= s.settling_time_bound());
        assert!(s.time_on_surface(400.0) > 0.999_999_99 * 1.5);
    }
}
