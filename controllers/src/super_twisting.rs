//! The super-twisting controller (Levant 1993) on any sliding surface, with
//! the observer's estimate.

use crate::Sign;
use alloc::{
    string::{String, ToString},
    vec,
    vec::Vec,
};
use dobc_core::nalgebra::{SVector, Vector1};
use dobc_core::{
    ControlAction, Controller, ControllerInput, EvalError, ParameterError, ReferencePoint, Scalar, SlidingSurface,
    SwitchingLaw, ToScalar, VectorFields, cast, finite_at_least, lit, require_positive, to_f64,
};

/// The gains of the super-twisting controller: k1, k2 > 0 and the
/// control-authority threshold on |b| (default 1e-2, as for eq. 14).
///
/// Any k1, k2 > 0 builds a controller; whether they reject a given
/// perturbation is the claim checked in dobc-validation (Moreno & Osorio's
/// quadratic Lyapunov function, method §10), not a bound enforced here.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuperTwistingGains<T> {
    k1: T,
    k2: T,
    min_gain: T,
}

impl<T: Scalar> SuperTwistingGains<T> {
    /// k1 (the gain of |σ|^{1/2} sign σ) and k2 (the integral gain), both
    /// finite and > 0.
    pub fn new(k1: T, k2: T) -> Result<Self, ParameterError> {
        require_positive("k1", to_f64(k1))?;
        require_positive("k2", to_f64(k2))?;
        Ok(Self {
            k1,
            k2,
            min_gain: lit(1e-2),
        })
    }

    /// Sets the control-authority threshold (finite, > 0).
    pub fn with_min_gain(mut self, min_gain: T) -> Result<Self, ParameterError> {
        require_positive("min_gain", to_f64(min_gain))?;
        self.min_gain = min_gain;
        Ok(self)
    }

    /// k1.
    pub fn k1(&self) -> T {
        self.k1
    }
    /// k2.
    pub fn k2(&self) -> T {
        self.k2
    }
    /// The threshold on |b|.
    pub fn min_gain(&self) -> T {
        self.min_gain
    }
}

impl<T: Scalar> ToScalar for SuperTwistingGains<T> {
    type With<U: Scalar> = SuperTwistingGains<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<SuperTwistingGains<U>, ParameterError> {
        SuperTwistingGains::new(cast(self.k1), cast(self.k2))?.with_min_gain(cast(self.min_gain))
    }
}

/// The super-twisting controller (Levant 1993) on σ̇ = ρ(a + b u + g d)
/// ([`dobc_core::SlidingDynamics`]), with the observer's d̂:
///
/// ```text
/// u = b⁻¹ ( −a − g d̂ − k1 |σ|^{1/2} sign σ + v ),   v̇ = −k2 sign σ,   v(t0) = 0
/// ```
///
/// $$u = b^{-1}\big(-a - g\hat d - k_1 |\sigma|^{1/2}\operatorname{sign}\sigma + v\big), \qquad \dot v = -k_2 \operatorname{sign}\sigma$$
///
/// so that σ̇ = ρ(−k1|σ|^{1/2} sign σ + v + g d̃), d̃ = d − d̂: with ρ = 1 (the
/// linear surface) and ζ = (|σ|^{1/2} sign σ, v + g d̃) this is the
/// super-twisting algorithm perturbed by ϱ = d/dt(g d̃) in its second
/// channel only. The control is continuous (the discontinuity sits under
/// the integral); σ and σ̇ reach 0 in finite time when k1, k2 dominate
/// |ϱ| (Moreno & Osorio 2008, 2012; the claim and its gain condition are in
/// dobc-validation, method §10). Without an observer d̂ = 0 and ϱ = d/dt(g d);
/// the κ term of eq. (14) has no counterpart here.
///
/// The controller's state is (v, the surface's own state). |b| below
/// [`SuperTwistingGains::min_gain`] is [`EvalError::LostControlAuthority`].
/// The record gets the column `sta_v` (v).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SuperTwistingController<S, T> {
    surface: S,
    gains: SuperTwistingGains<T>,
}

impl<S, T: Scalar> SuperTwistingController<S, T> {
    /// The controller on `surface` with `gains`.
    pub fn new(surface: S, gains: SuperTwistingGains<T>) -> Self {
        Self { surface, gains }
    }

    /// The sliding surface.
    pub fn surface(&self) -> &S {
        &self.surface
    }

    /// The gains.
    pub fn gains(&self) -> &SuperTwistingGains<T> {
        &self.gains
    }
}

/// |σ|^{1/2} sign σ (0 at 0).
#[inline]
pub fn signed_sqrt<T: Scalar>(sigma: T) -> T {
    if sigma == T::zero() {
        T::zero()
    } else {
        sigma.abs().sqrt() * Sign.switch(sigma)
    }
}

impl<T: Scalar, const N: usize, S: SlidingSurface<T, N>> Controller<T, N> for SuperTwistingController<S, T> {
    type State = (Vector1<T>, S::State);

    fn initial_state(&self, t0: T, x0: &SVector<T, N>, reference: &ReferencePoint<T, N>) -> Self::State {
        (Vector1::zeros(), self.surface.initial_state(t0, x0, reference))
    }

    // Inlined into the loop's stage, as eq. (14)'s is: out of line, its
    // borrowed input keeps the stage's x, x_d and terms in memory in every
    // loop that can run it, a run-time dispatched controller's other kinds
    // too (measured: 241 instructions per RK4 step on pendulum-tracking's
    // data-driven path, which runs eq. 14; docs/performance.md).
    #[inline(always)]
    fn control<F: VectorFields<T, N>>(
        &self,
        input: &ControllerInput<'_, T, N, F>,
        state: &Self::State,
    ) -> Result<ControlAction<T, Self::State>, EvalError> {
        let k = self
            .surface
            .evaluate(input.t, input.x, input.reference, input.terms, &state.1)?;
        let b = k.input_gain;
        if !finite_at_least(b.abs(), self.gains.min_gain) {
            return Err(EvalError::lost_control_authority(
                input.t,
                input.x,
                b.abs(),
                self.gains.min_gain,
            ));
        }
        let sigma = k.sigma;
        let compensation = input.estimate.map_or(T::zero(), |e| k.disturbance_gain * e.d_hat);
        let v = state.0[0];
        let u = (-k.drift - compensation - self.gains.k1 * signed_sqrt(sigma) + v) / b;
        Ok(ControlAction {
            u,
            sigma: Some(sigma),
            state_rate: (Vector1::new(-self.gains.k2 * Sign.switch(sigma)), k.state_rate),
        })
    }

    fn diagnostic_names(&self) -> Vec<String> {
        vec!["sta_v".to_string()]
    }

    fn diagnostics(&self, state: &Self::State, out: &mut dyn FnMut(T)) {
        out(state.0[0]);
    }
}

impl<S: ToScalar, T: Scalar> ToScalar for SuperTwistingController<S, T> {
    type With<U: Scalar> = SuperTwistingController<S::With<U>, U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        Ok(SuperTwistingController::new(
            self.surface.to_scalar()?,
            self.gains.to_scalar()?,
        ))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::LinearSurface;
    use dobc_core::nalgebra::Vector2;
    use dobc_core::{CompanionTerms, Estimate};

    #[test]
    fn gains_are_checked_with_names() {
        assert_eq!(SuperTwistingGains::new(0.0, 1.0).unwrap_err().name, "k1");
        assert_eq!(SuperTwistingGains::new(1.0, -1.0).unwrap_err().name, "k2");
        assert_eq!(
            SuperTwistingGains::new(1.0, 1.0)
                .unwrap()
                .with_min_gain(0.0)
                .unwrap_err()
                .name,
            "min_gain"
        );
    }

    #[test]
    fn closed_sigma_dynamics_are_the_super_twisting_algorithm() {
        let surface = LinearSurface::new(Vector2::new(2.0, 1.0)).unwrap();
        let c = SuperTwistingController::new(surface, SuperTwistingGains::new(3.0_f64, 5.0).unwrap());
        let x = Vector2::new(0.3, -0.1);
        let r = ReferencePoint {
            state: Vector2::zeros(),
            rate: Vector2::zeros(),
        };
        let terms = CompanionTerms::new(x, -0.8, 1.25, 1.0);
        let state = (Vector1::new(0.4), ());
        let input = ControllerInput {
            t: 0.0,
            x: &x,
            reference: &r,
            terms: &terms,
            estimate: Some(Estimate::with_error_gain(0.2, 1.0)),
        };
        let a = c.control(&input, &state).unwrap();
        let sigma: f64 = 2.0 * 0.3 - 0.1;
        assert_eq!(a.sigma, Some(sigma));
        // σ̇ = cᵀ(f + g1 u + g2 d) with d = d̂ + d̃.
        let d_tilde = 0.15;
        let d = 0.2 + d_tilde;
        let sigma_dot = 2.0 * x[1] + (-0.8 + 1.25 * a.u + d);
        let sta = -3.0 * sigma.sqrt() + 0.4 + d_tilde;
        assert!((sigma_dot - sta).abs() < 1e-14, "{sigma_dot} vs {sta}");
        assert_eq!(a.state_rate.0[0], -5.0);
        // Without observer: no compensation.
        let none = ControllerInput {
            estimate: None,
            ..input
        };
        let b = c.control(&none, &state).unwrap();
        assert!((b.u - (a.u + 0.2 / 1.25)).abs() < 1e-14);
        // Rebuilt in f32, every bound checked again.
        let c32 = c.to_scalar::<f32>().unwrap();
        assert_eq!((c32.gains().k1(), c32.gains().k2()), (3.0_f32, 5.0));
        assert_eq!(signed_sqrt(-4.0), -2.0);
        assert_eq!(signed_sqrt(0.0), 0.0);
    }
}
