//! The twisting law (Levant 1993) of the 2-sliding controller.

use crate::{SecondOrderController, SecondOrderLaw, Sign};
use dobc_core::nalgebra::ComplexField;
use dobc_core::{ParameterError, Scalar, SwitchingLaw, ToScalar, cast, require_positive, to_f64};

/// The twisting law (A. Levant 1993;
/// [method §10.8](dobc_core::method#108-second-order-sliding-modes-twisting-and-quasi-continuous)):
///
/// ```text
/// v = −r1 sign σ − r2 sign σ̇,   r1 > r2 > 0
/// ```
///
/// $$v = -r_1\operatorname{sign}\sigma - r_2\operatorname{sign}\dot\sigma$$
///
/// σ and σ̇ reach 0 in finite time when the gains meet
/// [`Twisting::meets_condition`] for the residual's bound C.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Twisting<T> {
    r1: T,
    r2: T,
}

/// The twisting controller: [`SecondOrderController`] with [`Twisting`].
pub type TwistingController<T> = SecondOrderController<Twisting<T>, T>;

impl<T: Scalar> Twisting<T> {
    /// r1 > r2 > 0, both finite (errors name `r2` when it is not > 0, `r1`
    /// when it is not > r2).
    pub fn new(r1: T, r2: T) -> Result<Self, ParameterError> {
        require_positive("r2", to_f64(r2))?;
        let (a, b) = (to_f64(r1), to_f64(r2));
        if !(a.is_finite() && a > b) {
            return Err(ParameterError::new("r1", a, "finite and > r2"));
        }
        Ok(Self { r1, r2 })
    }

    /// r1.
    pub fn r1(&self) -> T {
        self.r1
    }
    /// r2.
    pub fn r2(&self) -> T {
        self.r2
    }

    /// Levant's sufficient condition for σ̈ = h + k v with |h| ≤ `c` and
    /// 0 < `k_min` ≤ k ≤ `k_max` ([method §10.8](dobc_core::method#108-second-order-sliding-modes-twisting-and-quasi-continuous)):
    /// (r1 − r2) K_m > C and (r1 + r2) K_m − C > (r1 − r2) K_M + C.
    /// After the controller's compensation k = 1 (K_m = K_M = 1) and h = g d̃.
    pub fn meets_condition(&self, c: f64, k_min: f64, k_max: f64) -> bool {
        let (r1, r2) = (to_f64(self.r1), to_f64(self.r2));
        (r1 - r2) * k_min > c && (r1 + r2) * k_min - c > (r1 - r2) * k_max + c
    }

    /// An upper bound on the time σ and σ̇ take to reach 0 from
    /// (σ0, σ̇ = 0) for σ̈ = h + v with |h| ≤ `c` (K_m = K_M = 1; `None`
    /// outside the condition): each half-turn around the origin takes at
    /// most √|σ_i| (√(2/(r1 − r2 − C)) + √(2(r1 − r2 + C))/(r1 + r2 − C)),
    /// and shrinks |σ| by at least q = (r1 − r2 + C)/(r1 + r2 − C) < 1, so
    ///
    /// ```text
    /// T ≤ √|σ0| (√(2/(r1 − r2 − C)) + √(2(r1 − r2 + C))/(r1 + r2 − C)) / (1 − √q)
    /// ```
    ///
    /// ([method §10.8](dobc_core::method#108-second-order-sliding-modes-twisting-and-quasi-continuous)).
    pub fn convergence_time_bound(&self, c: f64, sigma0: f64) -> Option<f64> {
        if !self.meets_condition(c, 1.0, 1.0) {
            return None;
        }
        let (r1, r2) = (to_f64(self.r1), to_f64(self.r2));
        let q = (r1 - r2 + c) / (r1 + r2 - c);
        // ComplexField's sqrt and not f64's: that one is std-only.
        let half_turn =
            ComplexField::sqrt(2.0 / (r1 - r2 - c)) + ComplexField::sqrt(2.0 * (r1 - r2 + c)) / (r1 + r2 - c);
        Some(ComplexField::sqrt(sigma0.abs()) * half_turn / (1.0 - ComplexField::sqrt(q)))
    }
}

impl<T: Scalar> SecondOrderLaw<T> for Twisting<T> {
    #[inline]
    fn v(&self, sigma: T, sigma_dot: T) -> T {
        -self.r1 * Sign.switch(sigma) - self.r2 * Sign.switch(sigma_dot)
    }
}

impl<T: Scalar> ToScalar for Twisting<T> {
    type With<U: Scalar> = Twisting<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Twisting<U>, ParameterError> {
        Twisting::new(cast(self.r1), cast(self.r2))
    }
}
