//! The nonsingular terminal sliding surface of Feng, Yu & Man (2002), for a
//! second-order plant.

use alloc::format;
// The f64 float functions through simba: std's with `std`, libm's without.
use dobc_core::nalgebra::{ComplexField, Vector2};
use dobc_core::{
    EvalError, ParameterError, ReferencePoint, Scalar, SlidingDynamics, SlidingSurface, ToScalar, VectorFields, cast,
    lit, to_f64,
};

/// The nonsingular terminal sliding surface (Feng, Yu & Man 2002), n = 2:
///
/// ```text
/// s = e1 + β⁻¹ e2^{p/q},   e = x − x_d,   e2^{p/q} := sign(e2)|e2|^{p/q}
/// p, q odd, 1 < p/q < 2, β > 0
/// ```
///
/// $$s = e_1 + \frac{1}{\beta} e_2^{p/q}, \qquad 1 < p/q < 2$$
///
/// Along the nominal plant ė1 = e2, ė2 = f_n + b u + g d − ẋ_{2d}, so
///
/// ```text
/// ṡ = ρ (a + b u + g d),   ρ = β⁻¹ (p/q) |e2|^{p/q − 1} ≥ 0,
/// a = β (q/p) e2^{2 − p/q} + f_n − ẋ_{2d}
/// ```
///
/// $$\dot s = \rho\,\big(a + b u + g d\big), \quad \rho = \frac{p}{\beta q}|e_2|^{p/q-1}, \quad a = \beta\frac{q}{p} e_2^{2-p/q} + f_n - \dot x_{2d}$$
///
/// ρ vanishes at e2 = 0 but a stays finite there (2 − p/q > 0): factoring ρ
/// out is what makes the surface *nonsingular* (the terminal surface
/// e2 + β e1^{q/p} needs e2^{q/p − 1}, infinite at e2 = 0). With
/// [`crate::SmcController`] and sign switching the control is
/// u = −b⁻¹(f_n − ẋ_{2d} + β(q/p)e2^{2−p/q} + g d̂ + η sign s + κρg²s/λ):
/// Feng, Yu & Man's law, with the observer's g d̂ in place of their bound on
/// the uncertainty (κ term only with an observer that has first-order error
/// dynamics).
///
/// On s = 0, e2 = (−β e1)^{q/p} and ė1 = −β^{q/p} e1^{q/p}: e1 reaches 0
/// from e1(t_r) in the finite time ([`NonsingularTerminalSurface::time_on_surface`])
///
/// $$t_s = \frac{p\,|e_1(t_r)|^{1-q/p}}{\beta^{q/p}\,(p - q)} .$$
///
/// The plant is read in companion form (ė1 = e2 needs f_1 = x2 and a
/// reference with ẋ_{1d} = x_{2d}, as [`dobc_core::SinusoidalReference`]
/// and constant references have); f_n, b, g come from
/// [`VectorFields::last_row`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NonsingularTerminalSurface<T> {
    beta: T,
    p: u32,
    q: u32,
    /// p/q in T.
    ratio: T,
}

impl<T: Scalar> NonsingularTerminalSurface<T> {
    /// The surface with gain `beta` (finite, > 0) and exponent p/q: p and q
    /// odd, 1 < p/q < 2.
    pub fn new(beta: T, p: u32, q: u32) -> Result<Self, ParameterError> {
        let b = to_f64(beta);
        if !(b.is_finite() && b > 0.0) {
            return Err(ParameterError::new("beta", b, "finite and > 0"));
        }
        if p % 2 == 0 {
            return Err(ParameterError::new("p", f64::from(p), "odd (Feng, Yu & Man 2002)"));
        }
        if q % 2 == 0 {
            return Err(ParameterError::new("q", f64::from(q), "odd (Feng, Yu & Man 2002)"));
        }
        if !(q < p && p < 2 * q) {
            return Err(ParameterError::new(
                "p",
                f64::from(p),
                format!("such that 1 < p/q < 2 with q = {q}"),
            ));
        }
        Ok(Self {
            beta,
            p,
            q,
            ratio: lit(f64::from(p) / f64::from(q)),
        })
    }

    /// β.
    pub fn beta(&self) -> T {
        self.beta
    }

    /// (p, q).
    pub fn exponent(&self) -> (u32, u32) {
        (self.p, self.q)
    }

    /// s at the tracking error e = x − x_d.
    #[inline]
    pub fn s(&self, e: &Vector2<T>) -> T {
        e[0] + signed_power(e[1], self.ratio) / self.beta
    }

    /// The time to e1 = 0 on s = 0 from e1(t_r) = `e1`:
    /// p|e1|^{1−q/p} / (β^{q/p}(p − q)).
    pub fn time_on_surface(&self, e1: f64) -> f64 {
        let (p, q) = (f64::from(self.p), f64::from(self.q));
        let beta = to_f64(self.beta);
        p * ComplexField::powf(e1.abs(), 1.0 - q / p) / (ComplexField::powf(beta, q / p) * (p - q))
    }
}

/// sign(v)|v|^r (the real odd root-power e^{p/q}), 0 at 0.
#[inline]
pub(crate) fn signed_power<T: Scalar>(v: T, r: T) -> T {
    if v == T::zero() {
        T::zero()
    } else if v > T::zero() {
        v.powf(r)
    } else {
        -(-v).powf(r)
    }
}

impl<T: Scalar> SlidingSurface<T, 2> for NonsingularTerminalSurface<T> {
    type State = ();

    #[inline]
    fn initial_state(&self, _t0: T, _x0: &Vector2<T>, _reference: &ReferencePoint<T, 2>) {}

    #[inline]
    fn evaluate<F: VectorFields<T, 2>>(
        &self,
        _t: T,
        x: &Vector2<T>,
        reference: &ReferencePoint<T, 2>,
        terms: &F,
        _state: &(),
    ) -> Result<SlidingDynamics<T, ()>, EvalError> {
        let e = x - reference.state;
        let (f_n, b, g) = terms.last_row();
        let e2 = e[1];
        let scale = if e2 == T::zero() {
            T::zero()
        } else {
            self.ratio * e2.abs().powf(self.ratio - T::one()) / self.beta
        };
        let two = lit::<T>(2.0);
        let drift = self.beta / self.ratio * signed_power(e2, two - self.ratio) + f_n - reference.rate[1];
        Ok(SlidingDynamics {
            sigma: self.s(&e),
            scale,
            drift,
            input_gain: b,
            disturbance_gain: g,
            state_rate: (),
        })
    }
}

impl<T: Scalar> ToScalar for NonsingularTerminalSurface<T> {
    type With<U: Scalar> = NonsingularTerminalSurface<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<NonsingularTerminalSurface<U>, ParameterError> {
        NonsingularTerminalSurface::new(cast(self.beta), self.p, self.q)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dobc_core::CompanionTerms;

    #[test]
    fn parameters_are_checked_with_names() {
        assert_eq!(NonsingularTerminalSurface::new(0.0, 5, 3).unwrap_err().name, "beta");
        assert_eq!(NonsingularTerminalSurface::new(1.0, 4, 3).unwrap_err().name, "p");
        assert_eq!(NonsingularTerminalSurface::new(1.0, 5, 2).unwrap_err().name, "q");
        // p/q = 7/3 > 2 and 3/5 < 1.
        assert_eq!(NonsingularTerminalSurface::new(1.0, 7, 3).unwrap_err().name, "p");
        assert_eq!(NonsingularTerminalSurface::new(1.0, 3, 5).unwrap_err().name, "p");
        let s = NonsingularTerminalSurface::new(1.0, 5, 3).unwrap();
        assert_eq!(s.to_scalar::<f32>().unwrap().exponent(), (5, 3));
        assert!(
            NonsingularTerminalSurface::new(1e-60, 5, 3)
                .unwrap()
                .to_scalar::<f32>()
                .is_err()
        );
    }

    #[test]
    fn sigma_dot_matches_a_finite_difference_and_stays_finite_at_e2_zero() {
        let s = NonsingularTerminalSurface::new(2.0, 5, 3).unwrap();
        let r = ReferencePoint {
            state: Vector2::new(0.1, 0.2),
            rate: Vector2::new(0.2, -0.1),
        };
        let (f_n, b, g, u, d) = (-1.3, 1.7, 1.0, 0.4, 0.25);
        let x = Vector2::new(0.5, -0.4);
        let terms = CompanionTerms::new(x, f_n, b, g);
        let k = s.evaluate(0.0, &x, &r, &terms, &()).unwrap();
        // ẋ = (x2, f_n + b u + g d); ṡ by a central difference along it.
        let xdot = Vector2::new(x[1], f_n + b * u + g * d);
        let h = 1e-6;
        let at = |t: f64| s.s(&((x + xdot * t) - (r.state + r.rate * t)));
        let fd = (at(h) - at(-h)) / (2.0 * h);
        let model = k.scale * (k.drift + k.input_gain * u + k.disturbance_gain * d);
        assert!((fd - model).abs() < 1e-7, "fd {fd} vs {model}");
        // At e2 = 0: ρ = 0 and a finite.
        let x0 = Vector2::new(0.5, r.state[1]);
        let k0 = s
            .evaluate(0.0, &x0, &r, &CompanionTerms::new(x0, f_n, b, g), &())
            .unwrap();
        assert_eq!(k0.scale, 0.0);
        assert!(k0.drift.is_finite());
        assert_eq!(k0.drift, f_n - r.rate[1]);
    }

    #[test]
    fn time_on_surface_is_the_closed_form() {
        let s = NonsingularTerminalSurface::new(2.0, 5, 3).unwrap();
        // p|e1|^{1−q/p}/(β^{q/p}(p − q)) = 5 · 0.5^{0.4} / (2^{0.6} · 2).
        let expect = 5.0 * 0.5_f64.powf(0.4) / (2.0_f64.powf(0.6) * 2.0);
        assert!((s.time_on_surface(-0.5) - expect).abs() < 1e-15);
    }
}
