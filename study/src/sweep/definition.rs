//! What a sweep is: the scenario, the varied keys and their ranges, the
//! seed and the number of samples — everything its rows depend on.

use crate::metrics::Metrics;
use dobc_scenarios::{DisturbanceTerm, PlantSpec, ScenarioError, ScenarioSpec, SpecEditor};
use serde::{Deserialize, Serialize};
use std::str::FromStr;

/// The metric the worst completed sample is ranked by, unless `--rank-by`
/// says otherwise.
pub const DEFAULT_RANK_BY: &str = "iae";

/// Default `--max-steps` of `dobc sweep`: 10⁹ integration steps over the
/// whole sweep (all shards) — 33 000 samples of a 30 s pendulum run at
/// h = 1e-3.
pub const DEFAULT_SWEEP_MAX_STEPS: u64 = 1_000_000_000;

/// One varied key: its dotted TOML path and the range its values are drawn
/// from, uniformly in [lo, hi) (lo = hi: the fixed value lo).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VaryRange {
    /// Dotted TOML path (`x0[0]`, `truth.disturbance[0].amplitude`).
    pub key: String,
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

impl FromStr for VaryRange {
    type Err = String;

    /// Parses `KEY=LO..HI` (`x0[0]=-0.5..0.5`, `plant.pole_mass=0.05..0.2`).
    fn from_str(s: &str) -> Result<Self, String> {
        let form = "expected KEY=LO..HI, e.g. x0[0]=-0.5..0.5";
        let (key, range) = s.split_once('=').ok_or_else(|| format!("`{s}`: no `=`; {form}"))?;
        let (lo, hi) = range
            .split_once("..")
            .ok_or_else(|| format!("`{s}`: no `..` in the range; {form}"))?;
        let number = |t: &str, end: &str| {
            t.trim()
                .parse::<f64>()
                .map_err(|_| format!("`{s}`: {end} `{t}` is not a number; {form}"))
        };
        let r = VaryRange {
            key: key.trim().to_string(),
            lo: number(lo, "LO")?,
            hi: number(hi, "HI")?,
        };
        r.check()?;
        Ok(r)
    }
}

impl VaryRange {
    /// A range of `key`.
    pub fn new(key: impl Into<String>, lo: f64, hi: f64) -> Result<Self, String> {
        let r = Self {
            key: key.into(),
            lo,
            hi,
        };
        r.check()?;
        Ok(r)
    }

    pub(crate) fn check(&self) -> Result<(), String> {
        if self.key.is_empty() {
            return Err("--vary: the key is empty".into());
        }
        if !(self.lo.is_finite() && self.hi.is_finite()) {
            return Err(format!("--vary {}: LO and HI must be finite", self.key));
        }
        if self.lo > self.hi {
            return Err(format!(
                "--vary {}={}..{}: LO must be <= HI",
                self.key, self.lo, self.hi
            ));
        }
        Ok(())
    }

    /// The value at unit draw `u` ∈ [0, 1): lo + (hi − lo)·u; for a key
    /// that is a whole number (`whole`), the whole numbers ⌈lo⌉ … ⌊hi⌋ with
    /// equal chances, both ends included.
    pub fn value_at(&self, u: f64, whole: bool) -> f64 {
        if whole {
            let (a, b) = (self.lo.ceil(), self.hi.floor());
            return (a + ((b - a + 1.0) * u).floor()).min(b);
        }
        if self.lo == self.hi {
            self.lo
        } else {
            self.lo + (self.hi - self.lo) * u
        }
    }

    /// `KEY=LO..HI`, as `--vary` takes it.
    pub fn flag_value(&self) -> String {
        format!("{}={:e}..{:e}", self.key, self.lo, self.hi)
    }
}

/// Half-width of the default x(0) range of each pendulum state: x1(0) ∈
/// [−1, 1] rad (the input has no authority at |x1| = π/2), x2(0) ∈ [−1, 1]
/// rad/s.
pub const PENDULUM_X0_HALF_WIDTH: [f64; 2] = [1.0, 1.0];
/// Half-width of the default x(0) range of each gyro state (rad, rad/s).
pub const GYRO_X0_HALF_WIDTH: [f64; 2] = [1.0, 1.0];
/// Half-width of the default x(0) range of each state of the arm (x = (q,
/// q̇, q̈)): q(0) ∈ [−0.5, 0.5] rad, q̇(0) ∈ [−1, 1] rad/s, q̈(0) ∈ [−1, 1]
/// rad/s².
pub const ARM_X0_HALF_WIDTH: [f64; 3] = [0.5, 1.0, 1.0];

/// The ranges a sweep varies when no `--vary` is given:
///
/// * x(0): each state symmetric about 0 — pendulum x1(0) ∈ [−1, 1] rad,
///   x2(0) ∈ [−1, 1] rad/s; gyro the same ([`PENDULUM_X0_HALF_WIDTH`],
///   [`GYRO_X0_HALF_WIDTH`]); the arm [`ARM_X0_HALF_WIDTH`];
/// * every term of the disturbance d: its amplitude (a constant's value, a
///   ramp's slope) from 0 to twice the scenario's (a term whose amplitude is 0 is left
///   alone).
pub fn default_ranges(spec: &ScenarioSpec) -> Vec<VaryRange> {
    let half: &[f64] = match spec.plant {
        PlantSpec::Pendulum { .. } => &PENDULUM_X0_HALF_WIDTH,
        PlantSpec::Gyro { .. } => &GYRO_X0_HALF_WIDTH,
        PlantSpec::Arm { .. } => &ARM_X0_HALF_WIDTH,
    };
    let mut v: Vec<VaryRange> = (0..spec.x0.len())
        .map(|i| VaryRange {
            key: format!("x0[{i}]"),
            lo: -half.get(i).copied().unwrap_or(1.0),
            hi: half.get(i).copied().unwrap_or(1.0),
        })
        .collect();
    for (i, term) in spec.truth.disturbance.iter().enumerate() {
        let (field, a) = match *term {
            DisturbanceTerm::Constant { value } => ("value", value),
            DisturbanceTerm::Ramp { slope } => ("slope", slope),
            DisturbanceTerm::Sinusoid { amplitude, .. }
            | DisturbanceTerm::SineOfStateProduct { amplitude }
            | DisturbanceTerm::GyroForcing { amplitude, .. } => ("amplitude", amplitude),
        };
        if a != 0.0 && a.is_finite() {
            v.push(VaryRange {
                key: format!("truth.disturbance[{i}].{field}"),
                lo: (2.0 * a).min(0.0),
                hi: (2.0 * a).max(0.0),
            });
        }
    }
    v
}

/// One metric of [`Metrics`] written to `sweep.csv` (larger is worse for
/// every one of them).
#[derive(Debug, Clone, Copy)]
pub struct MetricColumn {
    /// Column name (the [`Metrics`] field).
    pub name: &'static str,
    /// Axis label with unit (figure label markup: `_` subscript, `^`
    /// superscript).
    pub label: &'static str,
    /// Its value for a run.
    pub get: fn(&Metrics) -> Option<f64>,
}

/// The metric columns of `sweep.csv`, in order (defined in
/// [`crate::metrics`]).
pub const METRICS: &[MetricColumn] = &[
    MetricColumn {
        name: "settling_time",
        label: "settling time T_s (s)",
        get: |m| m.settling_time,
    },
    MetricColumn {
        name: "iae",
        label: "IAE = ∫|e| dt (rad·s)",
        get: |m| Some(m.iae),
    },
    MetricColumn {
        name: "ise",
        label: "ISE = ∫e^2 dt (rad^2·s)",
        get: |m| Some(m.ise),
    },
    MetricColumn {
        name: "max_abs_u",
        label: "max |u| (input units)",
        get: |m| Some(m.max_abs_u),
    },
    MetricColumn {
        name: "total_variation_u",
        label: "total variation of u (input units)",
        get: |m| Some(m.total_variation_u),
    },
    MetricColumn {
        name: "rms_d_tilde_late",
        label: "RMS of d\u{303} = d \u{2212} d\u{302} for t > 5 s (units of d)",
        get: |m| m.rms_d_tilde_late,
    },
    MetricColumn {
        name: "max_abs_e_steady",
        label: "max |e| for t ≥ 10 s (rad)",
        get: |m| m.max_abs_e_steady,
    },
    MetricColumn {
        name: "final_abs_e",
        label: "final |e| (rad)",
        get: |m| Some(m.final_abs_e),
    },
];

/// Where the sweep's scenario came from (for the rerun command).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum ScenarioSource {
    /// A canonical scenario, by name.
    Canonical {
        /// Its name.
        name: String,
    },
    /// A scenario file, by the path it was given as.
    Config {
        /// The path as given.
        path: String,
    },
}

/// Everything a sweep's rows depend on (and nothing they do not: not the
/// thread count, not the shard).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepDefinition {
    /// The dobc version that ran it (shards of different versions are not
    /// merged).
    pub dobc_version: String,
    /// Where the scenario came from.
    pub source: ScenarioSource,
    /// The scenario, before the varied keys are set.
    pub spec: ScenarioSpec,
    /// The seed.
    pub seed: u64,
    /// Samples in the whole sweep (all shards).
    pub samples: u64,
    /// The varied keys, in the order their values are drawn.
    pub vary: Vec<VaryRange>,
    /// Whether `vary` is [`default_ranges`] (no `--vary` given).
    pub default_ranges: bool,
    /// The metric the worst completed sample is ranked by (a
    /// [`METRICS`] name).
    pub rank_by: String,
    /// A sample stops with the error class `step-limit` after this many
    /// integration steps (the whole sweep's `--max-steps` shared out over
    /// its samples; only an adaptive integrator can reach it).
    pub sample_step_cap: u64,
}

impl SweepDefinition {
    /// The position of `rank_by` in [`METRICS`].
    pub fn rank_index(&self) -> Option<usize> {
        METRICS.iter().position(|m| m.name == self.rank_by)
    }
}

/// A checked [`SweepDefinition`], ready to give each sample's scenario.
#[derive(Debug, Clone)]
pub struct SweepPlan {
    definition: SweepDefinition,
    editor: SpecEditor,
    rank: usize,
    /// Per varied key: whether it is a whole number in the scenario.
    whole: Vec<bool>,
}

impl SweepPlan {
    /// Checks `definition`: at least one sample, a known ranking metric, no
    /// key given twice, and every varied key settable to both ends of its
    /// range (each end alone, the other keys as in the scenario) — so a key
    /// that does not exist, is not a number, or whose range leaves its
    /// bounds is refused before anything runs, naming the key.
    pub fn new(definition: SweepDefinition) -> Result<Self, String> {
        if definition.samples == 0 {
            return Err("--samples 0: a sweep needs at least one sample".into());
        }
        let rank = definition.rank_index().ok_or_else(|| {
            format!(
                "--rank-by {}: not a metric; one of {}",
                definition.rank_by,
                METRICS.iter().map(|m| m.name).collect::<Vec<_>>().join(", ")
            )
        })?;
        if definition.vary.is_empty() {
            return Err("no key to vary: give --vary KEY=LO..HI".into());
        }
        for (i, r) in definition.vary.iter().enumerate() {
            r.check()?;
            if definition.vary[..i].iter().any(|q| q.key == r.key) {
                return Err(format!("--vary {}: the key is given twice", r.key));
            }
        }
        let editor = SpecEditor::new(&definition.spec).map_err(|e| e.to_string())?;
        let whole: Vec<bool> = definition.vary.iter().map(|r| editor.is_whole_number(&r.key)).collect();
        for (r, &whole) in definition.vary.iter().zip(&whole) {
            let ends = if whole {
                if r.lo.ceil() > r.hi.floor() {
                    return Err(format!(
                        "--vary {}: `{}` is a whole number, and no whole number lies in the range",
                        r.flag_value(),
                        r.key
                    ));
                }
                [r.lo.ceil(), r.hi.floor()]
            } else {
                [r.lo, r.hi]
            };
            for end in ends {
                editor
                    .with_values(&[(r.key.as_str(), end)])
                    .map_err(|e| format!("--vary {}: at {end}: {e}", r.flag_value()))?;
            }
        }
        Ok(Self {
            definition,
            editor,
            rank,
            whole,
        })
    }

    /// The definition.
    pub fn definition(&self) -> &SweepDefinition {
        &self.definition
    }

    /// The position of the ranking metric in [`METRICS`].
    pub fn rank(&self) -> usize {
        self.rank
    }

    /// The values of sample `index`, one per varied key.
    pub fn values(&self, index: u64) -> Vec<f64> {
        let vary = &self.definition.vary;
        super::sampling::unit_draws(self.definition.seed, index, vary.len())
            .into_iter()
            .zip(vary.iter().zip(&self.whole))
            .map(|(u, (r, &whole))| r.value_at(u, whole))
            .collect()
    }

    /// The scenario with the varied keys set to `values` (in
    /// [`SweepDefinition::vary`] order).
    pub fn spec_with(&self, values: &[f64]) -> Result<ScenarioSpec, ScenarioError> {
        let pairs: Vec<(&str, f64)> = self
            .definition
            .vary
            .iter()
            .map(|r| r.key.as_str())
            .zip(values.iter().copied())
            .collect();
        self.editor.with_values(&pairs)
    }

    /// The scenario of sample `index`, named `NAME-sample-INDEX`.
    pub fn sample_spec(&self, index: u64) -> Result<ScenarioSpec, ScenarioError> {
        let mut spec = self.spec_with(&self.values(index))?;
        spec.name = format!("{}-sample-{index}", spec.name);
        Ok(spec)
    }

    /// For each varied key, the end of its range (`lo` or `hi`) at which
    /// `measure` of the scenario is larger, the other keys as in the
    /// scenario; and the scenario with every key at its chosen end. For a
    /// measure that grows separately in each key (the step count t_end/h),
    /// that corner is the largest over the whole box.
    pub fn corner_by(&self, measure: impl Fn(&ScenarioSpec) -> f64) -> Result<ScenarioSpec, ScenarioError> {
        let mut ends = Vec::with_capacity(self.definition.vary.len());
        for (r, &whole) in self.definition.vary.iter().zip(&self.whole) {
            let (lo, hi) = if whole {
                (r.lo.ceil(), r.hi.floor())
            } else {
                (r.lo, r.hi)
            };
            let at = |v: f64| self.editor.with_values(&[(r.key.as_str(), v)]).map(|s| measure(&s));
            ends.push(if at(hi)? >= at(lo)? { hi } else { lo });
        }
        self.spec_with(&ends)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_parse_with_negative_ends_and_refuse_bad_ones() {
        let r: VaryRange = "x0[0]=-0.5..0.5".parse().unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((r.key.as_str(), r.lo, r.hi), ("x0[0]", -0.5, 0.5));
        let r: VaryRange = "integrator.dt=1e-4..1e-3".parse().unwrap_or_else(|e| panic!("{e}"));
        assert_eq!((r.lo, r.hi), (1e-4, 1e-3));
        for (bad, says) in [
            ("x0[0]", "no `=`"),
            ("x0[0]=1", "no `..`"),
            ("x0[0]=a..1", "LO `a`"),
            ("x0[0]=1..2..3", "HI `2..3`"),
            ("x0[0]=2..1", "LO must be <= HI"),
            ("x0[0]=0..inf", "finite"),
            ("=0..1", "empty"),
        ] {
            let e = bad.parse::<VaryRange>().err().unwrap_or_default();
            assert!(e.contains(says), "{bad}: {e}");
        }
    }

    #[test]
    fn defaults_cover_x0_and_every_disturbance_amplitude() {
        let spec = dobc_scenarios::canonical("pendulum-tracking").unwrap_or_else(|| panic!("canonical"));
        let keys: Vec<String> = default_ranges(&spec).into_iter().map(|r| r.flag_value()).collect();
        assert_eq!(
            keys,
            [
                "x0[0]=-1e0..1e0",
                "x0[1]=-1e0..1e0",
                "truth.disturbance[0].value=0e0..1e0",
                "truth.disturbance[1].amplitude=0e0..6e-1"
            ]
        );
    }
}
