//! Levant's arbitrary-order robust exact differentiator (Levant 2003), as a
//! state estimator from y = x1.

use crate::super_twisting::sign;
use dobc_core::nalgebra::{SVector, Vector1};
use dobc_core::{
    EstimatorInput, EvalError, ParameterError, Scalar, StateEstimator, ToScalar, cast, lit, require_positive, to_f64,
};

/// The highest order with published gains.
pub const LEVANT_MAX_ORDER: usize = 5;

/// Levant's (2003) gain sequence λ0 … λ5 = 1.1, 1.5, 2, 3, 5, 8, one
/// sequence for every order n ≤ 5: the order-n differentiator uses
/// λn, …, λ0 ([method §10.9](dobc_core::method#109-state-estimators-for-output-feedback)).
pub const LEVANT_GAINS: [f64; LEVANT_MAX_ORDER + 1] = [1.1, 1.5, 2.0, 3.0, 5.0, 8.0];

/// Levant's arbitrary-order robust exact differentiator (A. Levant,
/// *Higher-order sliding modes, differentiation and output-feedback
/// control*, Int. J. Control 76 (2003) 924–941), in its recursive form, of
/// order n ≤ 5 for a signal f whose n-th derivative has Lipschitz constant
/// L (|f^(n+1)| ≤ L) ([method §10.9](dobc_core::method#109-state-estimators-for-output-feedback)):
///
/// ```text
/// ż_i = v_i,  v_i = −λ_{n−i} L^{1/(n+1−i)} |z_i − v_{i−1}|^{(n−i)/(n+1−i)} sign(z_i − v_{i−1}) + z_{i+1}   (i < n, v_{−1} = f)
/// ż_n = −λ_0 L sign(z_n − v_{n−1})
/// ```
///
/// $$\dot z_i = v_i = -\lambda_{n-i} L^{\frac{1}{n+1-i}} \lvert z_i - v_{i-1}\rvert^{\frac{n-i}{n+1-i}} \operatorname{sign}(z_i - v_{i-1}) + z_{i+1}, \qquad \dot z_n = -\lambda_0 L \operatorname{sign}(z_n - v_{n-1})$$
///
/// After a finite-time transient z_i = f^(i) exactly; with a measurement
/// noise |η| ≤ ε, |z_i − f^(i)| ≤ μ_i L^{i/(n+1)} ε^{(n+1−i)/(n+1)}, and
/// sampled at step τ ([`StateEstimator::sampled_update`]: Livne & Levant's
/// discretisation), ≤ μ_i L τ^{n+1−i}. As a [`StateEstimator`]
/// of an N-state companion-form plant from y = x1, x̂_j = z_{j−1}
/// (n ≥ N − 1; a smaller order is an error of component `levant` at
/// evaluation). The state has six components, z_0 … z_n and zeros.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LevantDifferentiator<T> {
    order: usize,
    lipschitz: T,
    /// k_i = λ_{n−i} L^{1/(n+1−i)}.
    gains: [T; LEVANT_MAX_ORDER + 1],
    /// (n − i)/(n + 1 − i).
    powers: [T; LEVANT_MAX_ORDER + 1],
}

impl<T: Scalar> LevantDifferentiator<T> {
    /// The differentiator of order `order` (≤ 5, the published gains;
    /// `order`) for the Lipschitz constant `lipschitz` of f^(n) (finite,
    /// > 0; `lipschitz`).
    pub fn new(order: usize, lipschitz: T) -> Result<Self, ParameterError> {
        if order > LEVANT_MAX_ORDER {
            return Err(ParameterError::new(
                "order",
                order as f64,
                "<= 5 (Levant 2003 publishes the gains up to order 5)",
            ));
        }
        let l = to_f64(lipschitz);
        require_positive("lipschitz", l)?;
        let mut gains = [T::zero(); LEVANT_MAX_ORDER + 1];
        let mut powers = [T::zero(); LEVANT_MAX_ORDER + 1];
        for i in 0..=order {
            let m = (order + 1 - i) as f64;
            gains[i] = lit::<T>(LEVANT_GAINS[order - i]) * lipschitz.powf(lit(1.0 / m));
            powers[i] = lit((order - i) as f64 / m);
        }
        Ok(Self {
            order,
            lipschitz,
            gains,
            powers,
        })
    }

    /// n.
    pub fn order(&self) -> usize {
        self.order
    }

    /// L.
    pub fn lipschitz(&self) -> T {
        self.lipschitz
    }

    /// The estimates z_0 … z_n of f, ḟ, …, f^(n).
    pub fn derivatives<'a>(&self, state: &'a SVector<T, { LEVANT_MAX_ORDER + 1 }>) -> &'a [T] {
        &state.as_slice()[..=self.order]
    }

    /// ż for the sample `f` (the recursion above).
    pub fn differentiator_rate(
        &self,
        f: T,
        z: &SVector<T, { LEVANT_MAX_ORDER + 1 }>,
    ) -> SVector<T, { LEVANT_MAX_ORDER + 1 }> {
        let n = self.order;
        let mut rate = SVector::<T, { LEVANT_MAX_ORDER + 1 }>::zeros();
        let mut previous = f;
        for i in 0..n {
            let e = z[i] - previous;
            let v = -self.gains[i] * e.abs().powf(self.powers[i]) * sign(e) + z[i + 1];
            rate[i] = v;
            previous = v;
        }
        rate[n] = -self.gains[n] * sign(z[n] - previous);
        rate
    }
}

impl<T: Scalar, const N: usize> StateEstimator<T, N> for LevantDifferentiator<T> {
    type State = SVector<T, { LEVANT_MAX_ORDER + 1 }>;

    fn initial_state(&self, _t0: T, y0: T) -> Self::State {
        let mut z = Self::State::zeros();
        z[0] = y0;
        z
    }

    fn estimate(&self, state: &Self::State) -> SVector<T, N> {
        SVector::from_fn(|j, _| if j <= self.order { state[j] } else { T::zero() })
    }

    fn rate(&self, input: &EstimatorInput<T>, state: &Self::State) -> Result<Self::State, EvalError> {
        if self.order + 1 < N {
            return Err(EvalError::component(
                "levant",
                alloc::format!(
                    "order {} estimates {} states, the plant has {N}",
                    self.order,
                    self.order + 1
                ),
                input.t,
                &Vector1::new(input.y),
            ));
        }
        Ok(self.differentiator_rate(input.y, state))
    }

    /// One sample of the discretisation of Livne & Levant (2014) with the
    /// sample y held:
    /// z_j ← z_j + τ v_j + Σ_{s=2}^{n−j} τˢ/s! z_{j+s} (j < n),
    /// z_n ← z_n + τ ż_n. Forward Euler alone leaves |z_i − f^(i)| = O(τ)
    /// for i ≥ 1; the Taylor terms restore Levant's O(τ^{n+1−i}).
    fn sampled_update(
        &self,
        input: &EstimatorInput<T>,
        state: &Self::State,
        period: T,
    ) -> Result<Self::State, EvalError> {
        let rate = StateEstimator::<T, N>::rate(self, input, state)?;
        let n = self.order;
        let mut next = *state;
        for j in 0..=n {
            next[j] += period * rate[j];
            let mut coefficient = period;
            for s in 2..=(n - j) {
                coefficient *= period / lit::<T>(s as f64);
                next[j] += coefficient * state[j + s];
            }
        }
        Ok(next)
    }
}

impl<T: Scalar> ToScalar for LevantDifferentiator<T> {
    type With<U: Scalar> = LevantDifferentiator<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<LevantDifferentiator<U>, ParameterError> {
        LevantDifferentiator::new(self.order, cast(self.lipschitz))
    }
}
