//! The gain-versus-noise trade-off of the NDO in the sampled-data loop
//! (method §11): tracking error and RMS d̃ against the sample period, the
//! measurement noise and the observer gain, as the table in docs/sampled-data.md.
//!
//! The paper notes (after eq. 13) that a larger observer gain λ makes d̂
//! converge faster; on a real loop it also passes more measurement noise:
//! with p(x) = l x2 the estimate d̂ = z + p(x_m) carries l times the noise
//! on x2 straight through, while the lag of d̂ behind a disturbance of
//! frequency ω shrinks as |d̃/D| = ω/√(ω² + λ²). [`tradeoff_table`] measures
//! both on the tracking scenario (d = 0.5 + 0.3 sin 2t), sampled.

use dobc_io::RowSink;
use dobc_scenarios::{ObserverSpec, SamplingSpec, ScenarioError, ScenarioSpec, canonical};

/// The sample periods of the table (s).
pub const PERIODS: [f64; 2] = [1e-3, 1e-2];
/// The noise standard deviations of the table (on every state).
pub const NOISE: [f64; 3] = [0.0, 1e-3, 1e-2];
/// The observer gains λ = l of the table (p(x) = λ x2).
pub const GAINS: [f64; 3] = [1.0, 5.0, 25.0];
/// The horizon of each run (s); the metrics are taken over t ≥ [`T_FROM`].
pub const T_END: f64 = 20.0;
/// Start of the window of the metrics (s), after the transient.
pub const T_FROM: f64 = 10.0;
/// The noise seed of every run.
pub const SEED: u64 = 1;

/// RMS of e = x1 − x1_ref and of d̃ = d − d̂ over t ≥ [`T_FROM`].
#[derive(Debug, Default)]
struct Rms {
    names: Vec<String>,
    n: usize,
    e2: f64,
    d2: f64,
}

impl RowSink for Rms {
    fn columns(&mut self, names: &[String]) -> std::io::Result<()> {
        self.names = names.to_vec();
        Ok(())
    }
    fn row(&mut self, values: &[Option<f64>]) -> std::io::Result<()> {
        let at = |name: &str| {
            self.names
                .iter()
                .position(|n| n == name)
                .and_then(|i| values.get(i).copied().flatten())
                .unwrap_or(f64::NAN)
        };
        if at("t") >= T_FROM {
            self.n += 1;
            self.e2 += (at("x1") - at("x1_ref")).powi(2);
            self.d2 += (at("d") - at("d_hat")).powi(2);
        }
        Ok(())
    }
}

/// The scenario of one cell: pendulum-tracking sampled at `period` with
/// noise `noise` and observer gain `gain`.
pub fn cell_spec(period: f64, noise: f64, gain: f64) -> Option<ScenarioSpec> {
    let base = canonical("pendulum-tracking")?;
    Some(ScenarioSpec {
        name: "pendulum-tracking-tradeoff".into(),
        t_end: T_END,
        observer: ObserverSpec::Ndo { l: vec![0.0, gain] },
        sampling: Some(SamplingSpec {
            noise_std: noise,
            seed: SEED,
            ..SamplingSpec::with_period(period)
        }),
        ..base
    })
}

/// The table of docs/sampled-data.md, as Markdown: one row per (Ts, noise), for each gain
/// the RMS tracking error and the RMS d̃ over 10 s ≤ t ≤ 20 s.
pub fn tradeoff_table() -> Result<String, ScenarioError> {
    let mut out = String::from("| Ts (s) | noise std |");
    for g in GAINS {
        out.push_str(&format!(" λ = {g}: RMS e (rad) | λ = {g}: RMS d̃ |"));
    }
    out.push_str("\n|---|---|");
    out.push_str(&"---|---|".repeat(GAINS.len()));
    out.push('\n');
    for period in PERIODS {
        for noise in NOISE {
            let noise_text = if noise == 0.0 {
                "0".to_string()
            } else {
                format!("{noise:e}")
            };
            out.push_str(&format!("| {period:e} | {noise_text} |"));
            for gain in GAINS {
                let spec = cell_spec(period, noise, gain)
                    .ok_or_else(|| ScenarioError::invalid("name", "pendulum-tracking is not canonical"))?;
                let mut rms = Rms::default();
                dobc_scenarios::run(&spec, 1, &mut rms)?;
                let n = rms.n.max(1) as f64;
                out.push_str(&format!(" {:.3e} | {:.3e} |", (rms.e2 / n).sqrt(), (rms.d2 / n).sqrt()));
            }
            out.push('\n');
        }
    }
    Ok(out)
}
