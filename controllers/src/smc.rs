//! Theorem 1's controller, eq. (14).

use crate::SmcGains;
use dobc_core::nalgebra::SVector;
use dobc_core::{
    ControlAction, Controller, ControllerInput, EvalError, ParameterError, ReferencePoint, Scalar, SlidingSurface,
    SwitchingLaw, ToScalar, VectorFields, finite_at_least,
};

/// The disturbance-observer-based sliding-mode controller of eq. (14):
///
/// ```text
/// u = −(cᵀg1)⁻¹ [ cᵀf − cᵀẋ_d + cᵀg2 d̂ + η s(σ) + κ |cᵀg2|² σ / λ(x) ]      (14)
/// ```
///
/// $$u = -\big(c^\top g_1(x)\big)^{-1} \Big[ c^\top f(x) - c^\top \dot x_d + c^\top g_2(x) \hat d + \eta s(\sigma) + \kappa \frac{|c^\top g_2(x)|^2}{\lambda(x)} \sigma \Big] \qquad (14)$$
///
/// $$V = \tfrac12 \sigma^2 + \tfrac12 \tilde d^2, \qquad \dot V \le -\eta \sigma s(\sigma) \quad (\kappa \ge \tfrac14)$$
///
/// σ = cᵀ(x − x_d) (eq. 2), s = sign or sat(σ/φ) (eq. 40), d̂ and λ from the
/// observer. Without an observer (estimate `None`) d̂ = 0 and the κ term is
/// dropped; an observer without first-order error dynamics
/// ([`dobc_core::Estimate::error_gain`] `None`) gives d̂ and no κ term. With
/// V = ½σ² + ½d̃² and κ ≥ 1/4, V̇ ≤ −η σ s(σ) (eq. 19, method §4).
///
/// Any [`SlidingSurface`] fits: with σ̇ = ρ(a + b u + g d) along the nominal
/// plant ([`dobc_core::SlidingDynamics`]) the controller is
/// u = −b⁻¹ [a + g d̂ + r(σ) + κ ρ g² σ/λ], the reaching term r(σ) from the
/// switching law ([`SwitchingLaw::reaching`]; η s(σ) by default), and then
/// V̇ ≤ −ρ σ r(σ); for the linear surface (ρ = 1, a = cᵀf − cᵀẋ_d, b = cᵀg1,
/// g = cᵀg2) this is eq. (14) exactly.
///
/// |b| (|cᵀg1(x)|) below [`SmcGains::min_gain`] is reported as
/// [`EvalError::LostControlAuthority`] (with t and x), not as a huge u.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SmcController<S, W, T> {
    surface: S,
    switching: W,
    gains: SmcGains<T>,
}

impl<S, W, T: Scalar> SmcController<S, W, T> {
    /// Eq. (14) with the given surface, switching law and gains.
    pub fn new(surface: S, switching: W, gains: SmcGains<T>) -> Self {
        Self {
            surface,
            switching,
            gains,
        }
    }

    /// The sliding surface.
    pub fn surface(&self) -> &S {
        &self.surface
    }

    /// The switching law.
    pub fn switching(&self) -> &W {
        &self.switching
    }

    /// The gains.
    pub fn gains(&self) -> &SmcGains<T> {
        &self.gains
    }
}

/// The parts of eq. (14) shared with the adaptive controller of eq. (25).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SmcTerms<T, S> {
    /// σ (eq. 2 for the linear surface).
    pub sigma: T,
    /// s(σ).
    pub switch: T,
    /// b, the input gain of σ̇/ρ (cᵀg1 for the linear surface), checked
    /// against the authority threshold.
    pub input_gain: T,
    /// ρ ≥ 0, the scale of σ̇ (1 for the linear surface).
    pub scale: T,
    /// The bracket of eq. (14): a + r(σ) + g d̂ + κ ρ g² σ/λ (for the linear
    /// surface cᵀf − cᵀẋ_d + η s(σ) + cᵀg2 d̂ + κ|cᵀg2|²σ/λ).
    pub bracket: T,
    /// The time derivative of the surface's own state.
    pub surface_rate: S,
}

impl<S, W, T: Scalar> SmcController<S, W, T> {
    /// Evaluates σ, s(σ), the input gain and the bracket of eq. (14) for
    /// the surface's state `surface_state`.
    #[inline(always)]
    pub fn terms<const N: usize, F: VectorFields<T, N>>(
        &self,
        input: &ControllerInput<'_, T, N, F>,
        surface_state: &S::State,
    ) -> Result<SmcTerms<T, S::State>, EvalError>
    where
        S: SlidingSurface<T, N>,
        W: SwitchingLaw<T>,
    {
        let k = self
            .surface
            .evaluate(input.t, input.x, input.reference, input.terms, surface_state)?;
        let b = k.input_gain;
        if !finite_at_least(b.abs(), self.gains.min_gain()) {
            return Err(EvalError::lost_control_authority(
                input.t,
                input.x,
                b.abs(),
                self.gains.min_gain(),
            ));
        }
        let sigma = k.sigma;
        let switch = self.switching.switch(sigma);
        let mut bracket = k.drift + self.switching.reaching(self.gains.eta(), sigma);
        if let Some(est) = input.estimate {
            let g = k.disturbance_gain;
            bracket += match est.error_gain {
                Some(lambda) => g * est.d_hat + self.gains.kappa() * g * g * sigma / lambda * k.scale,
                None => g * est.d_hat,
            };
        }
        Ok(SmcTerms {
            sigma,
            switch,
            input_gain: b,
            scale: k.scale,
            bracket,
            surface_rate: k.state_rate,
        })
    }
}

impl<T: Scalar, const N: usize, S: SlidingSurface<T, N>, W: SwitchingLaw<T>> Controller<T, N>
    for SmcController<S, W, T>
{
    type State = S::State;

    fn initial_state(&self, t0: T, x0: &SVector<T, N>, reference: &ReferencePoint<T, N>) -> S::State {
        self.surface.initial_state(t0, x0, reference)
    }

    #[inline(always)]
    fn control<F: VectorFields<T, N>>(
        &self,
        input: &ControllerInput<'_, T, N, F>,
        state: &S::State,
    ) -> Result<ControlAction<T, S::State>, EvalError> {
        let k = self.terms(input, state)?;
        Ok(ControlAction {
            u: -k.bracket / k.input_gain,
            sigma: Some(k.sigma),
            state_rate: k.surface_rate,
        })
    }
}

impl<S: ToScalar, W: ToScalar, T: Scalar> ToScalar for SmcController<S, W, T> {
    type With<U: Scalar> = SmcController<S::With<U>, W::With<U>, U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        Ok(SmcController::new(
            self.surface.to_scalar()?,
            self.switching.to_scalar()?,
            self.gains.to_scalar()?,
        ))
    }
}
