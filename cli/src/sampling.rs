//! The sampled-data flags shared by `dobc run` and `dobc verify`
//! (method §11): each sets one key of the scenario's `[sampling]` table.

use crate::exit::Failure;
use dobc_scenarios::{SamplingSpec, ScenarioSpec};

/// `--sample-period`, `--u-max`, `--u-rate-max`, `--noise-std`,
/// `--quantum`, `--seed`, `--delay-samples`.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct SamplingArgs {
    /// Run the sampled-data loop with this sample period Ts (s): observer and controller once a sample, u held between (key sampling.period).
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = crate::number)]
    pub sample_period: Option<f64>,
    /// Actuator magnitude limit |u| <= U (units of u; key sampling.u_max).
    #[arg(long, value_name = "U", allow_hyphen_values = true, value_parser = crate::number)]
    pub u_max: Option<f64>,
    /// Actuator rate limit |du/dt| <= R (units of u per second; key sampling.u_rate_max).
    #[arg(long, value_name = "R", allow_hyphen_values = true, value_parser = crate::number)]
    pub u_rate_max: Option<f64>,
    /// Standard deviation of the Gaussian noise on every measured state (units of x; key sampling.noise_std).
    #[arg(long, value_name = "STD", allow_hyphen_values = true, value_parser = crate::number)]
    pub noise_std: Option<f64>,
    /// Quantise the measured x to multiples of Q, after the noise (units of x; key sampling.quantum).
    #[arg(long, value_name = "Q", allow_hyphen_values = true, value_parser = crate::number)]
    pub quantum: Option<f64>,
    /// Seed of the measurement noise, 0 .. 2^63-1; the same seed gives the same run on every machine (key sampling.seed).
    #[arg(long, value_name = "SEED", allow_hyphen_values = true, value_parser = seed)]
    pub seed: Option<u64>,
    /// Samples of delay between measurement and actuation: 0 or 1 (key sampling.delay_samples).
    #[arg(long, value_name = "K", allow_hyphen_values = true, value_parser = delay)]
    pub delay_samples: Option<u32>,
}

/// A whole number ≥ 0 (the bound 2⁶³ − 1 is checked by the scenario's
/// validation, which names the key).
fn seed(s: &str) -> Result<u64, String> {
    s.trim()
        .parse::<u64>()
        .map_err(|_| format!("`{s}` is not a whole number >= 0"))
}

/// A whole number ≥ 0 (0 or 1 is checked by the scenario's validation).
fn delay(s: &str) -> Result<u32, String> {
    s.trim()
        .parse::<u32>()
        .map_err(|_| format!("`{s}` is not a whole number >= 0 (0 or 1 expected)"))
}

impl SamplingArgs {
    /// True when any flag is given.
    pub fn any(&self) -> bool {
        self.sample_period.is_some()
            || self.u_max.is_some()
            || self.u_rate_max.is_some()
            || self.noise_std.is_some()
            || self.quantum.is_some()
            || self.seed.is_some()
            || self.delay_samples.is_some()
    }

    /// Sets the given keys of `spec.sampling`; a flag other than
    /// `--sample-period` on a continuous-time scenario is a usage error
    /// naming `--sample-period`.
    pub fn apply(&self, spec: &mut ScenarioSpec) -> Result<(), Failure> {
        if let Some(period) = self.sample_period {
            match &mut spec.sampling {
                Some(s) => s.period = period,
                None => spec.sampling = Some(SamplingSpec::with_period(period)),
            }
        }
        let Some(s) = &mut spec.sampling else {
            if self.any() {
                return Err(Failure::Usage(format!(
                    "`{}` is a continuous-time scenario: --u-max, --u-rate-max, --noise-std, --quantum, --seed and \
                     --delay-samples apply to the sampled-data loop; give its sample period with --sample-period S \
                     (the continuous-time loop has no sample at which to hold, limit or measure u)",
                    spec.name
                )));
            }
            return Ok(());
        };
        if let Some(v) = self.u_max {
            s.u_max = Some(v);
        }
        if let Some(v) = self.u_rate_max {
            s.u_rate_max = Some(v);
        }
        if let Some(v) = self.noise_std {
            s.noise_std = v;
        }
        if let Some(v) = self.quantum {
            s.quantum = Some(v);
        }
        if let Some(v) = self.seed {
            s.seed = v;
        }
        if let Some(v) = self.delay_samples {
            s.delay_samples = v;
        }
        Ok(())
    }
}

/// The sampled-data flags of `dobc verify`: those of [`SamplingArgs`]
/// except `--seed`, which there is the pointwise search's (the sampled-data
/// claim is made for exact measurement, so no noise is drawn).
#[derive(Debug, Clone, Default, clap::Args)]
pub struct VerifySamplingArgs {
    /// Check the sampled-data loop with this sample period Ts (s) (key sampling.period).
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = crate::number)]
    pub sample_period: Option<f64>,
    /// Actuator magnitude limit |u| <= U (key sampling.u_max); where it bites, the claim fails.
    #[arg(long, value_name = "U", allow_hyphen_values = true, value_parser = crate::number)]
    pub u_max: Option<f64>,
    /// Actuator rate limit |du/dt| <= R (key sampling.u_rate_max); where it bites, the claim fails.
    #[arg(long, value_name = "R", allow_hyphen_values = true, value_parser = crate::number)]
    pub u_rate_max: Option<f64>,
    /// Measurement noise (key sampling.noise_std): > 0 makes no claim (exit 3).
    #[arg(long, value_name = "STD", allow_hyphen_values = true, value_parser = crate::number)]
    pub noise_std: Option<f64>,
    /// Quantum of the measured x (key sampling.quantum): makes no claim (exit 3).
    #[arg(long, value_name = "Q", allow_hyphen_values = true, value_parser = crate::number)]
    pub quantum: Option<f64>,
    /// Samples of delay, 0 or 1 (key sampling.delay_samples): 1 makes no claim (exit 3).
    #[arg(long, value_name = "K", allow_hyphen_values = true, value_parser = delay)]
    pub delay_samples: Option<u32>,
}

impl VerifySamplingArgs {
    /// Sets the given keys of `spec.sampling` (as [`SamplingArgs::apply`]).
    #[cfg(feature = "verify")]
    pub fn apply(&self, spec: &mut ScenarioSpec) -> Result<(), Failure> {
        SamplingArgs {
            sample_period: self.sample_period,
            u_max: self.u_max,
            u_rate_max: self.u_rate_max,
            noise_std: self.noise_std,
            quantum: self.quantum,
            seed: None,
            delay_samples: self.delay_samples,
        }
        .apply(spec)
    }
}
