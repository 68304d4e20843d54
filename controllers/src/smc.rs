//! Theorem 1's controller, eq. (14).

use crate::SmcGains;
use dobc_core::{ControlAction, Controller, ControllerInput, EvalError, Scalar, SlidingSurface, SwitchingLaw};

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
/// dropped. With V = ½σ² + ½d̃² and κ ≥ 1/4, V̇ ≤ −η σ s(σ) (eq. 19, SPEC §4).
///
/// |cᵀg1(x)| below [`SmcGains::min_gain`] is reported as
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
pub struct SmcTerms<T> {
    /// σ = cᵀ(x − x_d).
    pub sigma: T,
    /// s(σ).
    pub switch: T,
    /// cᵀg1(x), checked against the threshold.
    pub c_g1: T,
    /// The bracket of eq. (14): cᵀf − cᵀẋ_d + cᵀg2 d̂ + η s(σ) + κ|cᵀg2|²σ/λ.
    pub bracket: T,
}

impl<S, W, T: Scalar> SmcController<S, W, T> {
    /// Evaluates σ, s(σ), cᵀg1 and the bracket of eq. (14).
    #[inline(always)]
    pub fn terms<const N: usize>(&self, input: &ControllerInput<'_, T, N>) -> Result<SmcTerms<T>, EvalError>
    where
        S: SlidingSurface<T, N>,
        W: SwitchingLaw<T>,
    {
        let c = self.surface.coefficients();
        let sigma = self.surface.sigma(&(input.x - input.reference.state));
        let c_g1 = c.dot(&input.terms.g1);
        if !c_g1.is_finite() || c_g1.abs() < self.gains.min_gain() {
            return Err(EvalError::lost_control_authority(
                input.t,
                input.x,
                c_g1.abs(),
                self.gains.min_gain(),
            ));
        }
        let switch = self.switching.switch(sigma);
        let mut bracket = c.dot(&input.terms.f) - c.dot(&input.reference.rate) + self.gains.eta() * switch;
        if let Some(est) = input.estimate {
            let c_g2 = c.dot(&input.terms.g2);
            bracket += c_g2 * est.d_hat + self.gains.kappa() * c_g2 * c_g2 * sigma / est.lambda;
        }
        Ok(SmcTerms {
            sigma,
            switch,
            c_g1,
            bracket,
        })
    }
}

impl<T: Scalar, const N: usize, S: SlidingSurface<T, N>, W: SwitchingLaw<T>> Controller<T, N>
    for SmcController<S, W, T>
{
    type State = ();

    fn initial_state(&self) {}

    #[inline(always)]
    fn control(&self, input: &ControllerInput<'_, T, N>, _state: &()) -> Result<ControlAction<T, ()>, EvalError> {
        let k = self.terms(input)?;
        Ok(ControlAction {
            u: -k.bracket / k.c_g1,
            sigma: Some(k.sigma),
            state_rate: (),
        })
    }
}
