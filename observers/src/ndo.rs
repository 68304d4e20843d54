//! The nonlinear disturbance observer, eqs. (9)–(12).

use crate::ObserverGain;
use dobc_core::nalgebra::{SVector, Vector1};
use dobc_core::{
    DisturbanceObserver, Estimate, EvalError, ParameterError, Scalar, ToScalar, VectorFields, finite_positive,
};

/// The NDO of Chen & Chen (2010), Section 3:
///
/// ```text
/// ż = −l(x) g2(x) z − l(x) ( g2(x) p(x) + f(x) + g1(x) u )      (11)
/// d̂ = z + p(x)                                                  (12)
/// ```
///
/// $$\dot z = -l(x) g_2(x) z - l(x) \big( g_2(x) p(x) + f(x) + g_1(x) u \big), \qquad \hat d = z + p(x), \qquad l(x) = \frac{\partial p}{\partial x}$$
///
/// $$\dot{\tilde d} = -\lambda(x) \tilde d, \qquad \lambda(x) = l(x) g_2(x) > 0 \qquad (13)$$
///
/// with l(x) = ∂p/∂x (eq. 10). For a constant d the error d̃ = d − d̂ obeys
/// d̃̇ = −λ(x) d̃, λ(x) = l(x) g2(x) (eq. 13). The observer uses the nominal
/// f, g1, g2 and the commanded u. Its state is z; it starts at
/// z(0) = d̂(0) − p(x(0)). λ(x) ≤ 0 at any evaluation is an error
/// ([`EvalError::ObserverGainNotPositive`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ndo<G> {
    gain: G,
}

impl<G> Ndo<G> {
    /// An NDO with design function p(x) (and l = ∂p/∂x) given by `gain`.
    pub fn new(gain: G) -> Self {
        Self { gain }
    }

    /// The design function.
    pub fn gain(&self) -> &G {
        &self.gain
    }

    /// λ(x) = l(x) g2(x) (eq. 13), refused unless finite and > 0.
    #[inline]
    fn error_gain<T: Scalar, const N: usize, F: VectorFields<T, N>>(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &F,
    ) -> Result<T, EvalError>
    where
        G: ObserverGain<T, N>,
    {
        let lambda = self.gain.lambda(x, terms);
        if !finite_positive(lambda) {
            return Err(EvalError::observer_gain_not_positive(t, x, lambda));
        }
        Ok(lambda)
    }
}

impl<T: Scalar, const N: usize, G: ObserverGain<T, N>> DisturbanceObserver<T, N> for Ndo<G> {
    type State = Vector1<T>;

    fn initial_state(&self, x0: &SVector<T, N>, d_hat0: T) -> Vector1<T> {
        Vector1::new(d_hat0 - self.gain.p(x0))
    }

    #[inline]
    fn estimate<F: VectorFields<T, N>>(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &F,
        z: &Vector1<T>,
    ) -> Result<Option<Estimate<T>>, EvalError> {
        let lambda = self.error_gain(t, x, terms)?;
        Ok(Some(Estimate::with_error_gain(z[0] + self.gain.p(x), lambda)))
    }

    #[inline]
    fn derivative<F: VectorFields<T, N>>(
        &self,
        _t: T,
        x: &SVector<T, N>,
        terms: &F,
        z: &Vector1<T>,
        u: T,
    ) -> Result<Vector1<T>, EvalError> {
        let lambda = self.gain.lambda(x, terms);
        let p = self.gain.p(x);
        Ok(Vector1::new(-lambda * z[0] - self.gain.project(x, terms, u, p)))
    }

    /// The exact discretisation of eq. (11) over a sample with x and u
    /// held (method §11): with λ = l(x) g2(x) and q = l(x)(g2 p + f + g1 u)
    /// constant over the sample, ż = −λ z − q is linear with constant
    /// coefficients, and
    ///
    /// ```text
    /// z(t + Ts) = z − φ (z + q/λ),   φ = 1 − e^{−λ Ts}
    /// ```
    ///
    /// (φ computed as −expm1(−λ Ts), accurate for small λ Ts). Stable for
    /// every Ts > 0; the provided RK4 step agrees with it to O((λ Ts)⁵).
    /// Refuses λ(x) ≤ 0 like [`DisturbanceObserver::estimate`].
    fn sampled_update<F: VectorFields<T, N>>(
        &self,
        t: T,
        period: T,
        x: &SVector<T, N>,
        terms: &F,
        z: &Vector1<T>,
        u: T,
    ) -> Result<Vector1<T>, EvalError> {
        let lambda = self.error_gain(t, x, terms)?;
        let q = self.gain.project(x, terms, u, self.gain.p(x));
        let phi = -(-lambda * period).exp_m1();
        Ok(Vector1::new(z[0] - phi * (z[0] + q / lambda)))
    }
}

impl<G: ToScalar> ToScalar for Ndo<G> {
    type With<U: Scalar> = Ndo<G::With<U>>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        Ok(Ndo::new(self.gain.to_scalar()?))
    }
}
