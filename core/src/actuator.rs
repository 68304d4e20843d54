//! The actuator of a sampled-data loop: magnitude and rate limits on the
//! held input (method §11).

use crate::error::require_positive;
use crate::{ParameterError, Scalar, ToScalar, cast, to_f64};

/// Magnitude and rate limits of the actuator that holds u between samples.
///
/// At a sample of length Δ after the previous output u⁻ (the actuator
/// starts at rest, u⁻ = 0 at the first sample), the command u_c becomes
///
/// ```text
/// u = clamp( clamp(u_c, u⁻ − r Δ, u⁻ + r Δ), −u_max, u_max )
/// ```
///
/// the rate limit first, then the magnitude (u⁻ already lies within ±u_max,
/// so the result meets both). An absent limit is not applied.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Actuator<T> {
    u_max: Option<T>,
    rate_max: Option<T>,
}

impl<T: Scalar> Actuator<T> {
    /// An actuator that passes every command unchanged.
    pub fn ideal() -> Self {
        Self {
            u_max: None,
            rate_max: None,
        }
    }

    /// Limits |u| ≤ `u_max` and |u̇| ≤ `rate_max` (each finite and > 0 when
    /// given; the error names `u_max` or `u_rate_max`).
    pub fn new(u_max: Option<T>, rate_max: Option<T>) -> Result<Self, ParameterError> {
        if let Some(m) = u_max {
            require_positive("u_max", to_f64(m))?;
        }
        if let Some(r) = rate_max {
            require_positive("u_rate_max", to_f64(r))?;
        }
        Ok(Self { u_max, rate_max })
    }

    /// The magnitude limit.
    pub fn u_max(&self) -> Option<T> {
        self.u_max
    }

    /// The rate limit (units of u per second).
    pub fn rate_max(&self) -> Option<T> {
        self.rate_max
    }

    /// True when neither limit is set.
    pub fn is_ideal(&self) -> bool {
        self.u_max.is_none() && self.rate_max.is_none()
    }

    /// The output for command `command` over a sample of length `period`,
    /// after the previous output `previous`.
    #[inline]
    pub fn apply(&self, command: T, previous: T, period: T) -> T {
        let mut u = command;
        if let Some(r) = self.rate_max {
            let step = r * period;
            u = u.max(previous - step).min(previous + step);
        }
        if let Some(m) = self.u_max {
            u = u.max(-m).min(m);
        }
        u
    }
}

impl<T: Scalar> ToScalar for Actuator<T> {
    type With<U: Scalar> = Actuator<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Actuator<U>, ParameterError> {
        Actuator::new(self.u_max.map(cast), self.rate_max.map(cast))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn limits_magnitude_then_rate() {
        let a = Actuator::new(Some(2.0), Some(100.0)).unwrap();
        // Rate: at most 100 * 0.01 = 1 away from the previous output.
        assert_eq!(a.apply(5.0, 0.0, 0.01), 1.0);
        assert_eq!(a.apply(5.0, 1.5, 0.01), 2.0);
        assert_eq!(a.apply(-5.0, 1.5, 0.01), 0.5);
        assert_eq!(Actuator::<f64>::ideal().apply(-7.0, 3.0, 1.0), -7.0);
    }

    #[test]
    fn bad_limits_name_their_key() {
        let e = Actuator::new(Some(-1.0), None).unwrap_err();
        assert_eq!((e.name.as_str(), e.bound.as_str()), ("u_max", "finite and > 0"));
        let e = Actuator::new(None, Some(f64::NAN)).unwrap_err();
        assert_eq!(e.name, "u_rate_max");
    }
}
