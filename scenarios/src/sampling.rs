//! The sampled-data parts of a scenario (method §11): actuator,
//! measurement, delay and period, checked and built from [`SamplingSpec`].

use crate::{SamplingSpec, ScenarioError, ScenarioSpec};
use dobc_core::{Actuator, Measurement, Scalar, lit};

/// The sampled-data loop of a scenario, built in scalar type `T`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SampledParts<T> {
    /// Ts.
    pub period: T,
    /// The actuator's limits.
    pub actuator: Actuator<T>,
    /// Noise and quantisation of the measured x.
    pub measurement: Measurement<T>,
    /// The noise seed.
    pub seed: u64,
    /// One sample of delay.
    pub delay: bool,
}

/// The largest seed a scenario takes: TOML integers are signed 64-bit, so a
/// larger one could not be written to a scenario file.
pub const MAX_SEED: u64 = i64::MAX as u64;

/// The sampled-data parts of `spec` (None: the continuous-time loop). Every
/// bad value is an error naming its key (`sampling.period`,
/// `sampling.u_max`, …) and the bound it broke.
pub fn sampled_parts<T: Scalar>(spec: &ScenarioSpec) -> Result<Option<SampledParts<T>>, ScenarioError> {
    let Some(s) = &spec.sampling else {
        return Ok(None);
    };
    Ok(Some(parts(s, spec.t_end)?))
}

fn parts<T: Scalar>(s: &SamplingSpec, t_end: f64) -> Result<SampledParts<T>, ScenarioError> {
    let err = |e| ScenarioError::parameter("sampling", e);
    if !(s.period.is_finite() && s.period > 0.0) {
        return Err(ScenarioError::invalid(
            "sampling.period",
            format!("{} must be finite and > 0", s.period),
        ));
    }
    if t_end.is_finite() && s.period > t_end {
        return Err(ScenarioError::invalid(
            "sampling.period",
            format!("{} must be <= t_end = {t_end}", s.period),
        ));
    }
    let actuator = Actuator::new(s.u_max.map(lit::<T>), s.u_rate_max.map(lit::<T>)).map_err(err)?;
    let measurement = Measurement::new(lit::<T>(s.noise_std), s.quantum.map(lit::<T>)).map_err(err)?;
    if s.seed > MAX_SEED {
        return Err(ScenarioError::invalid(
            "sampling.seed",
            format!("{} must be <= 2^63 - 1 = {MAX_SEED}", s.seed),
        ));
    }
    let delay = match s.delay_samples {
        0 => false,
        1 => true,
        n => {
            return Err(ScenarioError::invalid(
                "sampling.delay_samples",
                format!("{n} must be 0 or 1"),
            ));
        }
    };
    Ok(SampledParts {
        period: lit(s.period),
        actuator,
        measurement,
        seed: s.seed,
        delay,
    })
}
