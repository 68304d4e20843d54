//! Khalil's high-gain observer of a companion-form plant from y = x1.

use dobc_core::nalgebra::SVector;
use dobc_core::{
    EstimatorInput, EvalError, ParameterError, Plant, Scalar, StateEstimator, ToScalar, VectorFields, cast,
    cast_matrix, lit, require_positive, routh_hurwitz, to_f64,
};

/// The high-gain observer (H. K. Khalil, *Nonlinear Systems*, 3rd ed.,
/// Prentice Hall 2002, §14.5; Khalil & Praly 2014) of an N-state
/// companion-form plant from y = x1, with the nominal model's last row
/// φ0(x̂, u) = f_n(x̂) + b(x̂) u
/// ([method §10.9](dobc_core::method#109-state-estimators-for-output-feedback)):
///
/// ```text
/// dx̂_i/dt = x̂_{i+1} + (α_i/εⁱ)(y − x̂_1)   (i < N),   dx̂_N/dt = φ0(x̂, u) + (α_N/ε^N)(y − x̂_1)
/// ```
///
/// $$\dot{\hat x}_i = \hat x_{i+1} + \frac{\alpha_i}{\varepsilon^i}(y - \hat x_1), \qquad \dot{\hat x}_N = \varphi_0(\hat x, u) + \frac{\alpha_N}{\varepsilon^N}(y - \hat x_1)$$
///
/// with s^N + α_1 s^{N−1} + … + α_N Hurwitz and ε > 0 small. In the scaled
/// error ξ_i = (x_i − x̂_i)/ε^{N−i}, ε ξ̇ = (A − H C) ξ + ε B δ (δ what φ0
/// misses: g d, Δf, Δu): the error decays at the rate of the polynomial's
/// roots over ε, and what δ leaves is O(ε^{N+1−i}) in x̂_i; a measurement
/// noise η gives O(η/ε^{i−1}).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HighGainObserver<P, T, const N: usize> {
    model: P,
    epsilon: T,
    alpha: SVector<T, N>,
    /// α_i / εⁱ.
    gains: SVector<T, N>,
}

impl<P, T: Scalar, const N: usize> HighGainObserver<P, T, N> {
    /// The observer with the nominal `model`, ε = `epsilon` (finite, > 0;
    /// `epsilon`) and α = `alpha` (finite, s^N + α_1 s^{N−1} + … Hurwitz by
    /// the Routh test; `alpha`).
    pub fn new(model: P, epsilon: T, alpha: SVector<T, N>) -> Result<Self, ParameterError> {
        let eps = to_f64(epsilon);
        require_positive("epsilon", eps)?;
        let mut poly = alloc::vec![1.0];
        poly.extend(alpha.iter().map(|a| to_f64(*a)));
        if let Err(e) = routh_hurwitz(&poly) {
            return Err(ParameterError::new(
                "alpha",
                poly.get(1).copied().unwrap_or(f64::NAN),
                alloc::format!("the coefficients of a Hurwitz polynomial s^N + alpha_1 s^(N-1) + ... ({e})"),
            ));
        }
        let mut gains = SVector::<T, N>::zeros();
        let mut power = T::one();
        for i in 0..N {
            power *= epsilon;
            gains[i] = alpha[i] / power;
        }
        if gains.iter().any(|g| !g.is_finite()) {
            return Err(ParameterError::new(
                "epsilon",
                eps,
                "large enough that alpha_i / epsilon^i is finite",
            ));
        }
        Ok(Self {
            model,
            epsilon,
            alpha,
            gains,
        })
    }

    /// α_i = C(N, i): every root of the polynomial at −1, so every error
    /// pole at −1/ε (Khalil's usual choice).
    pub fn binomial(model: P, epsilon: T) -> Result<Self, ParameterError> {
        let mut alpha = SVector::<T, N>::zeros();
        let mut c = 1.0;
        for i in 0..N {
            c = c * (N - i) as f64 / (i + 1) as f64;
            alpha[i] = lit(c);
        }
        Self::new(model, epsilon, alpha)
    }

    /// ε.
    pub fn epsilon(&self) -> T {
        self.epsilon
    }

    /// α.
    pub fn alpha(&self) -> &SVector<T, N> {
        &self.alpha
    }

    /// The nominal model.
    pub fn model(&self) -> &P {
        &self.model
    }
}

impl<P: Plant<T, N>, T: Scalar, const N: usize> StateEstimator<T, N> for HighGainObserver<P, T, N> {
    type State = SVector<T, N>;

    fn initial_state(&self, _t0: T, y0: T) -> SVector<T, N> {
        let mut x = SVector::zeros();
        x[0] = y0;
        x
    }

    fn estimate(&self, state: &SVector<T, N>) -> SVector<T, N> {
        *state
    }

    fn rate(&self, input: &EstimatorInput<T>, state: &SVector<T, N>) -> Result<SVector<T, N>, EvalError> {
        let innovation = input.y - state[0];
        let terms = self.model.terms(state);
        if !terms.is_finite() {
            return Err(EvalError::non_finite_model("f(x_hat), g1(x_hat)", input.t, state));
        }
        let (f_n, b, _) = terms.last_row();
        Ok(SVector::from_fn(|i, _| {
            let drift = if i + 1 < N { state[i + 1] } else { f_n + b * input.u };
            drift + self.gains[i] * innovation
        }))
    }
}

impl<P: ToScalar, T: Scalar, const N: usize> ToScalar for HighGainObserver<P, T, N> {
    type With<U: Scalar> = HighGainObserver<P::With<U>, U, N>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        HighGainObserver::new(self.model.to_scalar()?, cast(self.epsilon), cast_matrix(&self.alpha))
    }
}
