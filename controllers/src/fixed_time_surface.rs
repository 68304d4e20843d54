//! A fixed-time sliding surface for a second-order plant: on it the error
//! obeys Polyakov's (2012) fixed-time stable scalar law.

// The f64 float functions through simba: std's with `std`, libm's without.
use dobc_core::nalgebra::{ComplexField, Vector2};
use dobc_core::{
    EvalError, ParameterError, ReferencePoint, Scalar, SlidingDynamics, SlidingSurface, ToScalar, VectorFields, cast,
    to_f64,
};

use crate::graph_surface::{ErrorShape, graph_sliding_surface};
use crate::terminal_surface::signed_power;

/// The fixed-time sliding surface, n = 2 (method §10.2):
///
/// ```text
/// s = e2 + φ(e1),   φ(e1) = α e1^p + β e1^q,   e = x − x_d,   e^r := sign(e)|e|^r
/// α, β > 0,   1/2 ≤ p < 1 < q
/// ```
///
/// $$s = e_2 + \alpha\lceil e_1\rfloor^{p} + \beta\lceil e_1\rfloor^{q}$$
///
/// On s = 0 the error obeys ė1 = −α e1^p − β e1^q, fixed-time stable
/// (Polyakov 2012, Lemma 1 with k = 1): e1 reaches 0 from *any*
/// e1(t_r) within
///
/// $$T_{\max} = \frac{1}{\alpha(1-p)} + \frac{1}{\beta(q-1)}$$
///
/// ([`FixedTimeSurface::settling_time_bound`]); the exact time from a given
/// e1(t_r) is [`FixedTimeSurface::time_on_surface`].
///
/// Along the nominal plant ṡ = f_n + b u + g d − ẋ_{2d} + φ′(e1) e2, so
/// ρ = 1 and a = f_n − ẋ_{2d} + φ′(e1) e2, with
/// φ′(e1) = αp|e1|^{p−1} + βq|e1|^{q−1}. φ′ is unbounded at e1 = 0 (p < 1):
/// the surface is singular there off s = 0 (as the terminal surface
/// e2 + β e1^{q/p} is, method §10.2). On s = 0, e2 = −φ(e1) and
/// φ′(e1)e2 ~ −α²p e1^{2p−1}, bounded for p ≥ 1/2: that is why p < 1/2 is
/// refused. At e1 = 0 exactly the term φ′(e1)e2 is taken as 0. From a
/// start with s(0) and e1(0) of the same sign, e1 cannot cross 0 before s
/// does (at e1 = 0, s = e2), so the reaching phase does not meet the
/// singularity.
///
/// The plant is read in companion form, as for
/// [`crate::NonsingularTerminalSurface`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedTimeSurface<T> {
    alpha: T,
    beta: T,
    p: T,
    q: T,
}

impl<T: Scalar> FixedTimeSurface<T> {
    /// The surface with gains `alpha`, `beta` (finite, > 0) and exponents
    /// `p` ∈ [1/2, 1) and `q` > 1 (finite).
    pub fn new(alpha: T, beta: T, p: T, q: T) -> Result<Self, ParameterError> {
        for (name, v) in [("alpha", alpha), ("beta", beta)] {
            let v = to_f64(v);
            if !(v.is_finite() && v > 0.0) {
                return Err(ParameterError::new(name, v, "finite and > 0"));
            }
        }
        let (pf, qf) = (to_f64(p), to_f64(q));
        if !(0.5..1.0).contains(&pf) {
            return Err(ParameterError::new(
                "p",
                pf,
                "in [1/2, 1) (p < 1: Polyakov 2012; p ≥ 1/2: a bounded on s = 0)",
            ));
        }
        if !(qf.is_finite() && qf > 1.0) {
            return Err(ParameterError::new("q", qf, "finite and > 1 (Polyakov 2012)"));
        }
        Ok(Self { alpha, beta, p, q })
    }

    /// (α, β).
    pub fn gains(&self) -> (T, T) {
        (self.alpha, self.beta)
    }

    /// (p, q).
    pub fn exponents(&self) -> (T, T) {
        (self.p, self.q)
    }

    /// s at the tracking error e = x − x_d.
    #[inline]
    pub fn s(&self, e: &Vector2<T>) -> T {
        e[1] + self.phi(e[0])
    }

    /// Polyakov's uniform bound on the time to e1 = 0 on s = 0:
    /// 1/(α(1 − p)) + 1/(β(q − 1)).
    pub fn settling_time_bound(&self) -> f64 {
        let (a, b, p, q) = self.as_f64();
        1.0 / (a * (1.0 - p)) + 1.0 / (b * (q - 1.0))
    }

    /// The exact time to e1 = 0 on s = 0 from e1(t_r) = `e1`,
    /// ∫₀^{|e1|} dz/(αz^p + βz^q). With z = w^{1/(1−p)} it is
    /// (1 − p)⁻¹ ∫₀^{|e1|^{1−p}} dw/(α + β w^m), m = (q − p)/(1 − p) > 1,
    /// a smooth integrand, here by composite Simpson over 2000 intervals
    /// (checked against the closed form of m = 2 to 1e-12 relative).
    pub fn time_on_surface(&self, e1: f64) -> f64 {
        let (a, b, p, q) = self.as_f64();
        let m = (q - p) / (1.0 - p);
        let top = ComplexField::powf(e1.abs(), 1.0 - p);
        let f = |w: f64| 1.0 / (a + b * ComplexField::powf(w, m));
        const INTERVALS: u32 = 2000;
        let h = top / f64::from(INTERVALS);
        let mut sum = f(0.0) + f(top);
        for i in 1..INTERVALS {
            let weight = if i % 2 == 1 { 4.0 } else { 2.0 };
            sum += weight * f(h * f64::from(i));
        }
        sum * h / 3.0 / (1.0 - p)
    }

    fn as_f64(&self) -> (f64, f64, f64, f64) {
        (to_f64(self.alpha), to_f64(self.beta), to_f64(self.p), to_f64(self.q))
    }
}

impl<T: Scalar> ErrorShape<T> for FixedTimeSurface<T> {
    /// φ(e1) = α e1^p + β e1^q.
    #[inline]
    fn phi(&self, e1: T) -> T {
        self.alpha * signed_power(e1, self.p) + self.beta * signed_power(e1, self.q)
    }

    /// φ′(z) = αp z^{p−1} + βq z^{q−1}.
    #[inline]
    fn slope(&self, z: T) -> T {
        self.alpha * self.p * z.powf(self.p - T::one()) + self.beta * self.q * z.powf(self.q - T::one())
    }
}

graph_sliding_surface!(FixedTimeSurface);

impl<T: Scalar> ToScalar for FixedTimeSurface<T> {
    type With<U: Scalar> = FixedTimeSurface<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<FixedTimeSurface<U>, ParameterError> {
        FixedTimeSurface::new(cast(self.alpha), cast(self.beta), cast(self.p), cast(self.q))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::graph_surface::assert_sigma_dot_matches_a_finite_difference;

    #[test]
    fn parameters_are_checked_with_names() {
        assert_eq!(FixedTimeSurface::new(0.0, 1.0, 0.5, 1.5).unwrap_err().name, "alpha");
        assert_eq!(FixedTimeSurface::new(1.0, f64::NAN, 0.5, 1.5).unwrap_err().name, "beta");
        assert_eq!(FixedTimeSurface::new(1.0, 1.0, 0.4, 1.5).unwrap_err().name, "p");
        assert_eq!(FixedTimeSurface::new(1.0, 1.0, 1.0, 1.5).unwrap_err().name, "p");
        // q = 1: the bound 1/(β(q − 1)) is infinite, no fixed time.
        assert_eq!(FixedTimeSurface::new(1.0, 1.0, 0.5, 1.0).unwrap_err().name, "q");
        let s = FixedTimeSurface::new(1.0, 2.0, 0.5, 1.5).unwrap();
        assert_eq!(s.to_scalar::<f32>().unwrap().exponents(), (0.5, 1.5));
        assert!(
            FixedTimeSurface::new(1e-60, 1.0, 0.5, 1.5)
                .unwrap()
                .to_scalar::<f32>()
                .is_err()
        );
    }

    #[test]
    fn sigma_dot_matches_a_finite_difference() {
        assert_sigma_dot_matches_a_finite_difference(&FixedTimeSurface::new(1.5, 0.8, 0.6, 1.7).unwrap());
    }

    #[test]
    fn time_on_surface_is_the_closed_form_and_below_the_bound() {
        // p = 1/2, q = 3/2: m = 2 and ∫₀^W dw/(α + βw²) = atan(W√(β/α))/√(αβ),
        // so t(e1) = 2 atan(√(e1 β/α))/√(αβ), sup π/√(αβ).
        let (a, b) = (1.0_f64, 2.0_f64);
        let s = FixedTimeSurface::new(a, b, 0.5, 1.5).unwrap();
        for e1 in [1e-3_f64, 0.3, -1.0, 50.0] {
            let exact = 2.0 * (e1.abs() * b / a).sqrt().atan() / (a * b).sqrt();
            let t = s.time_on_surface(e1);
            // Simpson with 2000 intervals of a smooth integrand.
            assert!((t - exact).abs() <= 1e-12 * exact, "{t} vs {exact}");
            assert!(t < s.settling_time_bound());
        }
        // Polyakov's bound 2/α + 2/β = 3 against the supremum π/√2 = 2.221:
        // tight within the factor (2/π)(√(β/α) + √(α/β)) = 1.350.
        assert_eq!(s.settling_time_bound(), 3.0);
        let ratio = s.settling_time_bound() / (core::f64::consts::PI / (a * b).sqrt());
        assert!((ratio - 2.0 / core::f64::consts::PI * (2.0_f64.sqrt() + 0.5_f64.sqrt())).abs() < 1e-15);
    }
}
