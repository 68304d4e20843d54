//! The finite-time super-twisting disturbance estimator (Levant's robust
//! exact differentiator).

use dobc_core::nalgebra::{SVector, Vector2};
use dobc_core::{
    DisturbanceObserver, Estimate, EvalError, ParameterError, Scalar, ToScalar, VectorFields, cast, lit,
    require_positive, to_f64,
};

use crate::last_state_channel::last_state_channel;

/// A super-twisting (robust exact differentiator) estimator of the
/// disturbance on the last state xₙ (A. Levant, *Robust exact
/// differentiation via sliding mode technique*, Automatica 34(3), 1998;
/// *Higher-order sliding modes, differentiation and output-feedback
/// control*, Int. J. Control 76(9–10), 2003):
///
/// ```text
/// e = z₁ − xₙ
/// ż₁ = fₙ + b u + g z₂ − k₁ |e|^{1/2} sign e
/// ż₂ = −(k₂ / g) sign e
/// d̂ = z₂,       k₁ = 1.5 √L,  k₂ = 1.1 L
/// ```
///
/// $$e = z_1 - x_n, \qquad \dot z_1 = f_n + b u + g z_2 - k_1 |e|^{1/2} \operatorname{sign} e, \qquad \dot z_2 = -\frac{k_2}{g} \operatorname{sign} e, \qquad \hat d = z_2$$
///
/// with (fₙ, b, g) the last row of the nominal fields. z₂ is in the units
/// of d (as in [`crate::ExtendedStateObserver`]). With w = g (z₂ − D), D
/// the lumped disturbance and g constant,
///
/// ```text
/// ė = w − k₁ |e|^{1/2} sign e,     ẇ = −k₂ sign e − g Ḋ
/// ```
///
/// the super-twisting algorithm: for |g Ḋ| ≤ L and Levant's gains
/// k₁ = 1.5√L, k₂ = 1.1L ([`SuperTwistingObserver::new`]), e and w reach 0
/// in finite time and stay there, so d̂ = D exactly (up to the integrator's
/// chattering of order k₂ h) from then on. The estimate is discontinuous in
/// its derivative only; it has no first-order error rate, so no
/// [`Estimate::error_gain`] (method §10). g = 0 is an
/// [`EvalError::Component`] named `sto`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuperTwistingObserver<T> {
    k1: T,
    k2: T,
}

/// sign(v) with sign(0) = 0.
#[inline]
pub(crate) fn sign<T: Scalar>(v: T) -> T {
    if v > T::zero() {
        T::one()
    } else if v < T::zero() {
        -T::one()
    } else {
        T::zero()
    }
}

impl<T: Scalar> SuperTwistingObserver<T> {
    /// Levant's gains for the rate bound L = `rate_bound` (finite, > 0) on
    /// |g Ḋ|: k₁ = 1.5 √L, k₂ = 1.1 L.
    pub fn new(rate_bound: T) -> Result<Self, ParameterError> {
        require_positive("rate_bound", to_f64(rate_bound))?;
        Self::with_gains(lit::<T>(1.5) * rate_bound.sqrt(), lit::<T>(1.1) * rate_bound)
    }

    /// The gains k₁, k₂, each finite and > 0.
    pub fn with_gains(k1: T, k2: T) -> Result<Self, ParameterError> {
        require_positive("k1", to_f64(k1))?;
        require_positive("k2", to_f64(k2))?;
        Ok(Self { k1, k2 })
    }

    /// (k₁, k₂).
    pub fn gains(&self) -> (T, T) {
        (self.k1, self.k2)
    }
}

impl<T: Scalar, const N: usize> DisturbanceObserver<T, N> for SuperTwistingObserver<T> {
    /// (z₁, z₂): the estimate of xₙ and d̂.
    type State = Vector2<T>;

    fn initial_state(&self, x0: &SVector<T, N>, d_hat0: T) -> Vector2<T> {
        const { assert!(N > 0, "an observer of the last state needs a state") };
        Vector2::new(x0[N - 1], d_hat0)
    }

    #[inline]
    fn estimate<F: VectorFields<T, N>>(
        &self,
        _t: T,
        _x: &SVector<T, N>,
        _terms: &F,
        z: &Vector2<T>,
    ) -> Result<Option<Estimate<T>>, EvalError> {
        Ok(Some(Estimate::without_error_gain(z[1])))
    }

    #[inline]
    fn derivative<F: VectorFields<T, N>>(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &F,
        z: &Vector2<T>,
        u: T,
    ) -> Result<Vector2<T>, EvalError> {
        const { assert!(N > 0, "an observer of the last state needs a state") };
        let (f_n, b, g) = last_state_channel("sto", terms, t, x)?;
        let e = z[0] - x[N - 1];
        let s = sign(e);
        Ok(Vector2::new(
            f_n + b * u + g * z[1] - self.k1 * e.abs().sqrt() * s,
            -self.k2 / g * s,
        ))
    }
}

impl<T: Scalar> ToScalar for SuperTwistingObserver<T> {
    type With<U: Scalar> = SuperTwistingObserver<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<SuperTwistingObserver<U>, ParameterError> {
        SuperTwistingObserver::with_gains(cast(self.k1), cast(self.k2))
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn levant_gains_and_validation() {
        let s = SuperTwistingObserver::new(4.0_f64).unwrap();
        assert_eq!(s.gains(), (3.0, 4.4));
        assert_eq!(SuperTwistingObserver::new(-1.0_f64).unwrap_err().name, "rate_bound");
        let e = SuperTwistingObserver::with_gains(1.0_f64, 0.0).unwrap_err();
        assert_eq!((e.name.as_str(), e.value), ("k2", 0.0));
        assert_eq!(sign(0.0_f64), 0.0);
        assert_eq!(sign(-0.0_f64), 0.0);
    }
}
