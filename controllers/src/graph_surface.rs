//! What the fixed- and predefined-time surfaces share: s = e2 + φ(e1) on a
//! second-order plant, φ odd (method §10.2).

use dobc_core::nalgebra::Vector2;
use dobc_core::{ReferencePoint, Scalar, SlidingDynamics, VectorFields};

/// The shape φ of a surface s = e2 + φ(e1), φ odd.
pub(crate) trait ErrorShape<T: Scalar> {
    /// φ(e1).
    fn phi(&self, e1: T) -> T;
    /// φ′(z) at z = |e1| > 0 (φ′ is even).
    fn slope(&self, z: T) -> T;
}

/// s = e2 + φ(e1) and its σ̇ along the nominal plant: ρ = 1,
/// a = f_n − ẋ_{2d} + φ′(e1) e2 (the term taken as 0 at e1 = 0, where φ′
/// may be unbounded), b and g the last row.
#[inline]
pub(crate) fn graph_dynamics<T: Scalar, S: ErrorShape<T>, F: VectorFields<T, 2>>(
    shape: &S,
    x: &Vector2<T>,
    reference: &ReferencePoint<T, 2>,
    terms: &F,
) -> SlidingDynamics<T, ()> {
    let e = x - reference.state;
    let (f_n, b, g) = terms.last_row();
    let z = e[0].abs();
    let slope_term = if z == T::zero() {
        T::zero()
    } else {
        shape.slope(z) * e[1]
    };
    SlidingDynamics {
        sigma: e[1] + shape.phi(e[0]),
        scale: T::one(),
        drift: f_n - reference.rate[1] + slope_term,
        input_gain: b,
        disturbance_gain: g,
        state_rate: (),
    }
}

/// Test helper: σ̇ = ρ(a + b u + g d) of [`graph_dynamics`] against a central
/// difference of s along ẋ = (x2, f_n + b u + g d), at two states.
#[cfg(test)]
pub(crate) fn assert_sigma_dot_matches_a_finite_difference<S: ErrorShape<f64>>(shape: &S) {
    use dobc_core::CompanionTerms;
    let r = ReferencePoint {
        state: Vector2::new(0.1, 0.2),
        rate: Vector2::new(0.2, -0.1),
    };
    let (f_n, b, g, u, d) = (-1.3, 1.7, 1.0, 0.4, 0.25);
    for x in [Vector2::new(0.5, -0.4), Vector2::new(-0.7, 0.3)] {
        let k = graph_dynamics(shape, &x, &r, &CompanionTerms::new(x, f_n, b, g));
        let xdot = Vector2::new(x[1], f_n + b * u + g * d);
        let h = 1e-6;
        let at = |t: f64| {
            let e = (x + xdot * t) - (r.state + r.rate * t);
            e[1] + shape.phi(e[0])
        };
        let fd = (at(h) - at(-h)) / (2.0 * h);
        let model = k.scale * (k.drift + k.input_gain * u + k.disturbance_gain * d);
        // Central difference: O(h²) truncation, rounding ~1e-16/h.
        assert!((fd - model).abs() < 1e-8, "fd {fd} vs {model}");
    }
}

/// `SlidingSurface<T, 2>` for a static surface `$ty<T>: ErrorShape<T>`
/// through [`graph_dynamics`].
macro_rules! graph_sliding_surface {
    ($ty:ident) => {
        impl<T: Scalar> SlidingSurface<T, 2> for $ty<T> {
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
                Ok(crate::graph_surface::graph_dynamics(self, x, reference, terms))
            }
        }
    };
}
pub(crate) use graph_sliding_surface;
