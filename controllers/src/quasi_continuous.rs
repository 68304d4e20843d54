//! The quasi-continuous law (Levant 2005) of the 2-sliding controller.

use crate::{SecondOrderController, SecondOrderLaw, signed_sqrt};
use dobc_core::nalgebra::ComplexField;
use dobc_core::{ParameterError, Scalar, ToScalar, cast, require_positive, to_f64};

/// The quasi-continuous 2-sliding law (A. Levant 2005, r = 2;
/// [method §10.8](dobc_core::method#108-second-order-sliding-modes-twisting-and-quasi-continuous)):
///
/// ```text
/// v = −α (σ̇ + |σ|^{1/2} sign σ) / (|σ̇| + |σ|^{1/2}),   v(0, 0) = 0
/// ```
///
/// $$v = -\alpha\,\frac{\dot\sigma + \lvert\sigma\rvert^{1/2}\operatorname{sign}\sigma}{\lvert\dot\sigma\rvert + \lvert\sigma\rvert^{1/2}}$$
///
/// |v| ≤ α everywhere, and v is continuous except at σ = σ̇ = 0, where the
/// ratio is 0/0: there v = 0, the centre of its Filippov set [−α, α] and
/// the equivalent control of the unperturbed 2-sliding mode (σ̈ = 0 keeps
/// σ = σ̇ = 0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuasiContinuous<T> {
    alpha: T,
}

/// The quasi-continuous controller: [`SecondOrderController`] with
/// [`QuasiContinuous`].
pub type QuasiContinuousController<T> = SecondOrderController<QuasiContinuous<T>, T>;

impl<T: Scalar> QuasiContinuous<T> {
    /// α finite and > 0 (`alpha`).
    pub fn new(alpha: T) -> Result<Self, ParameterError> {
        require_positive("alpha", to_f64(alpha))?;
        Ok(Self { alpha })
    }

    /// α.
    pub fn alpha(&self) -> T {
        self.alpha
    }

    /// A sufficient condition for σ̈ = h + k v with |h| ≤ `c`, k ≥ `k_min` > 0
    /// (derived in [method §10.8](dobc_core::method#108-second-order-sliding-modes-twisting-and-quasi-continuous)
    /// from the curves σ̇ = −γ|σ|^{1/2} sign σ): αK_m > C, and some γ > 1
    /// has αK_m(γ − 1)/(γ + 1) − C > γ²/2. The best γ solves
    /// γ(γ + 1)² = 2αK_m, found by bisection.
    pub fn meets_condition(&self, c: f64, k_min: f64) -> bool {
        let a = to_f64(self.alpha) * k_min;
        // γ(γ + 1)² = 2αK_m has its root above 1 only when 2αK_m > 4.
        if a.is_nan() || a <= c || a <= 2.0 {
            return false;
        }
        let (mut lo, mut hi) = (1.0_f64, ComplexField::cbrt(2.0 * a)); // ComplexField's cbrt (no_std)
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid * (mid + 1.0) * (mid + 1.0) < 2.0 * a {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let gamma = 0.5 * (lo + hi);
        a * (gamma - 1.0) / (gamma + 1.0) - c > 0.5 * gamma * gamma
    }
}

impl<T: Scalar> SecondOrderLaw<T> for QuasiContinuous<T> {
    #[inline]
    fn v(&self, sigma: T, sigma_dot: T) -> T {
        let denominator = sigma_dot.abs() + sigma.abs().sqrt();
        if denominator == T::zero() {
            return T::zero();
        }
        -self.alpha * (sigma_dot + signed_sqrt(sigma)) / denominator
    }
}

impl<T: Scalar> ToScalar for QuasiContinuous<T> {
    type With<U: Scalar> = QuasiContinuous<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<QuasiContinuous<U>, ParameterError> {
        QuasiContinuous::new(cast(self.alpha))
    }
}
