//! Theorem 2's adaptive controller, eq. (25).

use crate::{BoundEstimator, ErrorBoundSignal, SmcController, WeightSignal};
use alloc::{
    string::{String, ToString},
    vec,
    vec::Vec,
};
use dobc_core::nalgebra::{SMatrix, SVector, Vector1};
use dobc_core::{
    AdaptiveLaw, Approximator, ConstantGradient, ControlAction, Controller, ControllerInput, EvalError, ParameterError,
    ReferencePoint, Scalar, SwitchingLaw, ToScalar, VectorFields,
};

/// The disturbance-observer-based adaptive sliding-mode controller of
/// Theorem 2, eq. (25), in the form of [method §5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229):
///
/// ```text
/// u = −(cᵀg1)⁻¹ [ cᵀf − cᵀẋ_d + cᵀg2 d̂ + η s(σ) + κ|cᵀg2|²σ/λ      (eq. 14's bracket)
///                 + cᵀŴᵀφ(x) + ε̂ ‖c‖ s(σ)
///                 + (ρ̂ᵀψ) (‖g1‖² ‖c‖² / |cᵀg1|) s(σ) ]                  (25)
/// Ŵ̇ = Γ φ cᵀ σ   (26),   ε̂̇ = k ‖c‖ |σ|   (27),   ρ̂̇ = Λ |cᵀg1 σ| ψ   (28)
/// ```
///
/// The printed eq. (25) writes the last two terms as ε̂ cᵀcσ/‖cσ‖ and
/// (ρ̂ᵀψ)²‖g1‖²cᵀcσ / (|cᵀg1σ| ρ̂ᵀψ); the forms above are equal where those
/// are defined, and finite at σ = 0 and ρ̂ = 0. With a boundary layer,
/// s(σ) = sat(σ/φ) in all three places.
///
/// Composed from:
/// - the eq. (14) controller (`SmcController`: surface, switching law, η, κ,
///   authority threshold), whose [`SmcController::terms`] gives σ, s(σ),
///   cᵀg1 and the bracket;
/// - any [`Approximator`] with K basis functions over x (Δf̂ = Ŵᵀφ, eq. 22);
/// - any [`AdaptiveLaw`]s for Ŵ (reading [`WeightSignal`]) and ε̂ (reading
///   [`ErrorBoundSignal`]), e.g. [`crate::WeightLaw`], [`crate::ErrorBoundLaw`];
/// - a [`BoundEstimator`] for ρ̂ (or [`crate::NoBoundEstimator`] when there is
///   no Δu).
///
/// Its state is (Ŵ ∈ R^{K×n}, ε̂ ∈ R¹, ρ̂, the surface's own state), the
/// estimates zero at t = 0. With the estimates zero it computes exactly
/// eq. (14)'s u. The surface must have a constant gradient c
/// ([`ConstantGradient`]: the linear and integral surfaces), which the
/// adaptive terms and the weight law read.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveSmcController<S, W, T, A, LW, LE, B, const K: usize> {
    smc: SmcController<S, W, T>,
    approximator: A,
    weight_law: LW,
    error_law: LE,
    bound_estimator: B,
}

impl<S, W, T: Scalar, A, LW, LE, B, const K: usize> AdaptiveSmcController<S, W, T, A, LW, LE, B, K> {
    /// Eq. (25) from the eq. (14) controller, the approximator, the laws of
    /// Ŵ and ε̂, and the bound estimator.
    pub fn new(
        smc: SmcController<S, W, T>,
        approximator: A,
        weight_law: LW,
        error_law: LE,
        bound_estimator: B,
    ) -> Self {
        Self {
            smc,
            approximator,
            weight_law,
            error_law,
            bound_estimator,
        }
    }

    /// The eq. (14) part.
    pub fn smc(&self) -> &SmcController<S, W, T> {
        &self.smc
    }

    /// The approximator.
    pub fn approximator(&self) -> &A {
        &self.approximator
    }

    /// The law of Ŵ.
    pub fn weight_law(&self) -> &LW {
        &self.weight_law
    }

    /// The law of ε̂.
    pub fn error_law(&self) -> &LE {
        &self.error_law
    }

    /// The bound estimator.
    pub fn bound_estimator(&self) -> &B {
        &self.bound_estimator
    }
}

impl<T, const N: usize, const K: usize, S, W, A, LW, LE, B> Controller<T, N>
    for AdaptiveSmcController<S, W, T, A, LW, LE, B, K>
where
    T: Scalar,
    S: ConstantGradient<T, N>,
    W: SwitchingLaw<T>,
    A: Approximator<T, N, K>,
    LW: AdaptiveLaw<T, WeightSignal<T, K, N>, State = SMatrix<T, K, N>>,
    LE: AdaptiveLaw<T, ErrorBoundSignal<T>, State = Vector1<T>>,
    B: BoundEstimator<T, N>,
{
    type State = (SMatrix<T, K, N>, Vector1<T>, B::State, S::State);

    fn initial_state(&self, t0: T, x0: &SVector<T, N>, reference: &ReferencePoint<T, N>) -> Self::State {
        (
            self.weight_law.initial_state(),
            self.error_law.initial_state(),
            self.bound_estimator.initial_state(),
            self.smc.surface().initial_state(t0, x0, reference),
        )
    }

    #[inline]
    fn control<F: VectorFields<T, N>>(
        &self,
        input: &ControllerInput<'_, T, N, F>,
        state: &Self::State,
    ) -> Result<ControlAction<T, Self::State>, EvalError> {
        let (w_hat, eps_hat, rho_hat, surface_state) = state;
        let k = self.smc.terms(input, surface_state)?;
        let c = *self.smc.surface().coefficients();
        let phi = self.approximator.features(input.x);
        let c_norm_sq = c.norm_squared();
        let c_norm = c_norm_sq.sqrt();
        let bound = self
            .bound_estimator
            .evaluate(input.t, input.x, k.sigma, k.input_gain, rho_hat);

        let learned = c.dot(&w_hat.tr_mul(&phi));
        let robust = eps_hat[0] * c_norm * k.switch;
        let input_bound = bound.bound * (input.terms.g1().norm_squared() * c_norm_sq / k.input_gain.abs()) * k.switch;
        let u = -(k.bracket + learned + robust + input_bound) / k.input_gain;

        let w_rate = self.weight_law.rate(
            &WeightSignal {
                sigma: k.sigma,
                features: phi,
                c,
            },
            w_hat,
        );
        let eps_rate = self
            .error_law
            .rate(&ErrorBoundSignal { sigma: k.sigma, c_norm }, eps_hat);
        Ok(ControlAction {
            u,
            sigma: Some(k.sigma),
            state_rate: (w_rate, eps_rate, bound.rate, k.surface_rate),
        })
    }

    fn diagnostic_names(&self) -> Vec<String> {
        let mut names = vec!["W_hat_norm".to_string(), "eps_hat".to_string()];
        names.extend(self.bound_estimator.diagnostic_names());
        names
    }

    fn diagnostics(&self, state: &Self::State, out: &mut dyn FnMut(T)) {
        out(state.0.norm());
        out(state.1[0]);
        self.bound_estimator.diagnostics(&state.2, out);
    }
}

impl<S, W, T, A, LW, LE, B, const K: usize> ToScalar for AdaptiveSmcController<S, W, T, A, LW, LE, B, K>
where
    T: Scalar,
    S: ToScalar,
    W: ToScalar,
    A: ToScalar,
    LW: ToScalar,
    LE: ToScalar,
    B: ToScalar,
{
    type With<U: Scalar> =
        AdaptiveSmcController<S::With<U>, W::With<U>, U, A::With<U>, LW::With<U>, LE::With<U>, B::With<U>, K>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        Ok(AdaptiveSmcController::new(
            self.smc.to_scalar()?,
            self.approximator.to_scalar()?,
            self.weight_law.to_scalar()?,
            self.error_law.to_scalar()?,
            self.bound_estimator.to_scalar()?,
        ))
    }
}
