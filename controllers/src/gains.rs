//! The gains η, κ of eq. (14) and the control-authority threshold.

use dobc_core::{ParameterError, Scalar, ToScalar, cast, lit, require_finite, require_positive, to_f64};

/// Gains of the eq. (14) controller.
///
/// - `eta` (η > 0): the reaching gain of the switching term η s(σ).
/// - `kappa` (κ ≥ 1/4): the weight of the observer-coupling term
///   κ |cᵀg2|² σ / λ. The printed eq. (14) is garbled; completing the square
///   in (18)→(19) needs κ ≥ 1/4, and κ = 1/4 makes (19) hold with equality
///   ([method §4](dobc_core::method#4-theorem-1-controller-eq-14)). Default 1/4.
/// - `min_gain`: the smallest |cᵀg1(x)| the controller accepts before it
///   reports lost control authority instead of dividing by ~0. Default 1e-2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SmcGains<T> {
    eta: T,
    kappa: T,
    min_gain: T,
}

impl<T: Scalar> SmcGains<T> {
    /// Gains inside Theorem 1: η > 0, κ ≥ 1/4, κ = 1/4 and min_gain = 1e-2.
    pub fn new(eta: T) -> Result<Self, ParameterError> {
        require_positive("eta", to_f64(eta))?;
        Ok(Self {
            eta,
            kappa: lit(0.25),
            min_gain: lit(1e-2),
        })
    }

    /// Sets κ, which must be finite and ≥ 1/4 (Theorem 1).
    pub fn with_kappa(mut self, kappa: T) -> Result<Self, ParameterError> {
        let k = to_f64(kappa);
        if !(k.is_finite() && k >= 0.25) {
            return Err(ParameterError::new(
                "kappa",
                k,
                "finite and >= 1/4 (Theorem 1, method §4)",
            ));
        }
        self.kappa = kappa;
        Ok(self)
    }

    /// Sets the control-authority threshold (finite, > 0).
    pub fn with_min_gain(mut self, min_gain: T) -> Result<Self, ParameterError> {
        require_positive("min_gain", to_f64(min_gain))?;
        self.min_gain = min_gain;
        Ok(self)
    }

    /// Gains that may lie outside Theorem 1 (η ≤ 0, κ < 1/4), for
    /// experiments that look for a counterexample to the stability claim.
    /// Only finiteness is checked; a controller built from these makes no
    /// stability promise.
    pub fn outside_theorem(eta: T, kappa: T) -> Result<Self, ParameterError> {
        require_finite("eta", to_f64(eta))?;
        require_finite("kappa", to_f64(kappa))?;
        Ok(Self {
            eta,
            kappa,
            min_gain: lit(1e-2),
        })
    }

    /// η.
    pub fn eta(&self) -> T {
        self.eta
    }
    /// κ.
    pub fn kappa(&self) -> T {
        self.kappa
    }
    /// The control-authority threshold on |cᵀg1|.
    pub fn min_gain(&self) -> T {
        self.min_gain
    }
}

impl<T: Scalar> ToScalar for SmcGains<T> {
    type With<U: Scalar> = SmcGains<U>;
    /// Rebuilds the gains over `U`; gains made with
    /// [`SmcGains::outside_theorem`] stay outside it (only finiteness is
    /// checked again).
    fn to_scalar<U: Scalar>(&self) -> Result<SmcGains<U>, ParameterError> {
        let (eta, kappa) = (cast::<T, U>(self.eta), cast::<T, U>(self.kappa));
        let inside = to_f64(self.eta) > 0.0 && to_f64(self.kappa) >= 0.25;
        let gains = if inside {
            SmcGains::new(eta)?.with_kappa(kappa)?
        } else {
            SmcGains::outside_theorem(eta, kappa)?
        };
        gains.with_min_gain(cast(self.min_gain))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_are_enforced_with_names() {
        assert_eq!(SmcGains::new(0.0f64).unwrap_err().name, "eta");
        assert_eq!(
            SmcGains::new(1.0f64).unwrap().with_kappa(0.2).unwrap_err().name,
            "kappa"
        );
        assert_eq!(
            SmcGains::new(1.0f64).unwrap().with_min_gain(-1.0).unwrap_err().name,
            "min_gain"
        );
        let g = SmcGains::outside_theorem(-1.0f64, 0.1).unwrap();
        assert_eq!((g.eta(), g.kappa()), (-1.0, 0.1));
        assert_eq!(SmcGains::outside_theorem(f64::NAN, 0.1).unwrap_err().name, "eta");
    }
}
