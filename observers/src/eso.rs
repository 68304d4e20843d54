//! The linear extended state observer with bandwidth parameterisation
//! (Gao 2003; ADRC).

use dobc_core::nalgebra::{Matrix2, SVector, Vector2};
use dobc_core::{
    DisturbanceObserver, Estimate, EvalError, ParameterError, Scalar, ToScalar, VectorFields, cast, lit,
    require_finite, require_positive, to_f64,
};

use crate::last_state_channel::last_state_channel;

/// The reduced-order linear extended state observer (ESO) on the last state
/// xₙ of a companion-form chain, with Gao's bandwidth parameterisation
/// (Z. Gao, *Scaling and bandwidth-parameterization based controller
/// tuning*, Proc. American Control Conference 2003): the disturbance is an
/// extended state beside xₙ,
///
/// ```text
/// ż₁ = fₙ + b u + g z₂ + β₁ (xₙ − z₁)
/// ż₂ = (β₂ / g) (xₙ − z₁)
/// d̂ = z₂,      β₁ = 2ω₀,  β₂ = ω₀²
/// ```
///
/// $$\dot z_1 = f_n + b u + g z_2 + \beta_1 (x_n - z_1), \qquad \dot z_2 = \frac{\beta_2}{g} (x_n - z_1), \qquad \hat d = z_2, \qquad \beta_1 = 2\omega_0,\ \beta_2 = \omega_0^2$$
///
/// with (fₙ, b, g) the last row of the nominal fields ([`VectorFields::last_row`]).
/// z₂ is kept in the units of d (Gao's total-disturbance state is g z₂),
/// so that [`DisturbanceObserver::initial_state`] can set d̂(0) without
/// knowing g; for constant g the two are the same observer. With
/// e = (xₙ − z₁, D − z₂), D the lumped disturbance,
///
/// ```text
/// ė = [[−β₁, g], [−β₂/g, 0]] e + (0, Ḋ),     det(sI − A_e) = s² + β₁ s + β₂ = (s + ω₀)²
/// d̃/D = s (s + β₁) / (s + ω₀)²              (linear theory, constant g)
/// ```
///
/// $$\dot e = \begin{bmatrix} -\beta_1 & g \\\\ -\beta_2/g & 0 \end{bmatrix} e + \begin{bmatrix} 0 \\\\ \dot D \end{bmatrix}, \qquad \frac{\tilde d(s)}{D(s)} = \frac{s (s + \beta_1)}{(s + \omega_0)^2}$$
///
/// (the NDO's is s/(s + λ)). A constant D is estimated without steady
/// error; a ramp leaves d̃ → β₁Ḋ/β₂ = 2Ḋ/ω₀ (twice the NDO's Ḋ/λ at
/// ω₀ = λ). The error dynamics are second order, so it gives no
/// [`Estimate::error_gain`] (method §10). g = 0 at an evaluation is an
/// [`EvalError::Component`] named `eso`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExtendedStateObserver<T> {
    beta1: T,
    beta2: T,
    /// Whether β₁, β₂ > 0 was checked (false only from `outside_hurwitz`).
    hurwitz: bool,
}

impl<T: Scalar> ExtendedStateObserver<T> {
    /// The ESO of bandwidth ω₀ = `bandwidth` (finite and > 0): β₁ = 2ω₀,
    /// β₂ = ω₀², both error poles at −ω₀.
    pub fn new(bandwidth: T) -> Result<Self, ParameterError> {
        require_positive("bandwidth", to_f64(bandwidth))?;
        Self::with_gains(lit::<T>(2.0) * bandwidth, bandwidth * bandwidth)
    }

    /// The ESO with gains β₁, β₂, each finite and > 0 (s² + β₁ s + β₂
    /// Hurwitz).
    pub fn with_gains(beta1: T, beta2: T) -> Result<Self, ParameterError> {
        require_positive("beta1", to_f64(beta1))?;
        require_positive("beta2", to_f64(beta2))?;
        Ok(Self {
            beta1,
            beta2,
            hurwitz: true,
        })
    }

    /// Gains outside the stable set (only finiteness is checked): a design
    /// for the validation crate to refute.
    pub fn outside_hurwitz(beta1: T, beta2: T) -> Result<Self, ParameterError> {
        require_finite("beta1", to_f64(beta1))?;
        require_finite("beta2", to_f64(beta2))?;
        Ok(Self {
            beta1,
            beta2,
            hurwitz: false,
        })
    }

    /// (β₁, β₂).
    pub fn gains(&self) -> (T, T) {
        (self.beta1, self.beta2)
    }

    /// The error matrix [[−β₁, g], [−β₂/g, 0]] of e = (xₙ − z₁, D − z₂) for
    /// a constant disturbance gain g (in `f64`).
    pub fn error_matrix(&self, channel_gain: f64) -> Matrix2<f64> {
        let (b1, b2) = (to_f64(self.beta1), to_f64(self.beta2));
        Matrix2::new(-b1, channel_gain, -b2 / channel_gain, 0.0)
    }
}

impl<T: Scalar, const N: usize> DisturbanceObserver<T, N> for ExtendedStateObserver<T> {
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
        let (f_n, b, g) = last_state_channel("eso", terms, t, x)?;
        let innovation = x[N - 1] - z[0];
        Ok(Vector2::new(
            f_n + b * u + g * z[1] + self.beta1 * innovation,
            self.beta2 / g * innovation,
        ))
    }
}

impl<T: Scalar> ToScalar for ExtendedStateObserver<T> {
    type With<U: Scalar> = ExtendedStateObserver<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<ExtendedStateObserver<U>, ParameterError> {
        if self.hurwitz {
            ExtendedStateObserver::with_gains(cast(self.beta1), cast(self.beta2))
        } else {
            ExtendedStateObserver::outside_hurwitz(cast(self.beta1), cast(self.beta2))
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn bandwidth_parameterisation() {
        let e = ExtendedStateObserver::new(3.0_f64).unwrap();
        assert_eq!(e.gains(), (6.0, 9.0));
        let a = e.error_matrix(1.0);
        assert_eq!((a.trace(), a.determinant()), (-6.0, 9.0));
    }

    #[test]
    fn bad_gains_are_named() {
        assert_eq!(ExtendedStateObserver::new(0.0_f64).unwrap_err().name, "bandwidth");
        assert_eq!(ExtendedStateObserver::new(f64::NAN).unwrap_err().name, "bandwidth");
        let e = ExtendedStateObserver::with_gains(2.0_f64, -1.0).unwrap_err();
        assert_eq!((e.name.as_str(), e.value), ("beta2", -1.0));
        assert!(ExtendedStateObserver::outside_hurwitz(2.0_f64, -1.0).is_ok());
        assert_eq!(
            ExtendedStateObserver::outside_hurwitz(f64::INFINITY, -1.0)
                .unwrap_err()
                .name,
            "beta1"
        );
        // Conversion keeps the check it was built with.
        assert!(
            ExtendedStateObserver::outside_hurwitz(2.0_f64, -1.0)
                .unwrap()
                .to_scalar::<f32>()
                .is_ok()
        );
    }
}
