//! Monte Carlo sweeps: one scenario run at N sampled points of its keys,
//! or the user's own loops at N sampled points ([`LoopSweep`]).
//!
//! A sweep draws, for each sample index i = 0…N−1, one value per varied
//! key ([`VaryRange`]: any number of the scenario by its dotted TOML path,
//! `x0[0]`, `truth.disturbance[0].amplitude`, `plant.pole_mass`,
//! `integrator.dt`, …, uniformly in [LO, HI); a whole-number key such as a
//! seed or a count takes the whole numbers in [LO, HI]), runs the scenario with
//! those values ([`dobc_scenarios::SpecEditor`]), scores the run with the
//! same streaming [`crate::metrics::MetricsSink`] `reproduce` uses, and
//! writes one row per sample to `sweep.csv` ([`SampleRow`]).
//!
//! * **Determinism.** Sample i's values are a function of (seed, i) alone
//!   ([`draw`]: a ChaCha8 stream per sample index), and each run is
//!   single-threaded, so `sweep.csv` is byte-identical for any thread count
//!   and any split into shards.
//! * **Memory flat in N.** Samples run in parallel (rayon) and their rows
//!   are written in sample order through a bounded reorder buffer
//!   ([`run_in_order`]); the summaries and figures are computed by reading
//!   `sweep.csv` back, twice, row by row ([`SweepReport`]).
//! * **Shards.** `--shard K/M` runs the K-th of M contiguous slices of the
//!   same sample sequence ([`Shard`]); [`merge`] checks that the shards
//!   belong to one sweep and cover it exactly once, and joins them into the
//!   `sweep.csv` (byte for byte) and summaries a single machine writes.
//! * **Outputs** ([`write_sweep`]): `sweep.csv`, `sweep.md`, `sweep.json`
//!   (success rate, failures by class, metric statistics, the worst case
//!   with the command that reruns it alone), `sweep-worst.toml` (the worst
//!   sample as a scenario file) and the figures (histogram of the ranking
//!   metric, and the metric against each varied key), all through a
//!   staging folder and moved into place at the end, the summaries last.

mod definition;
mod error;
mod figure;
mod loop_sweep;
mod merge;
mod ordered;
mod report;
mod sample;
mod sampling;
mod shard;
mod write;

pub use definition::{
    ARM_X0_HALF_WIDTH, DEFAULT_RANK_BY, DEFAULT_SWEEP_MAX_STEPS, GYRO_X0_HALF_WIDTH, METRICS, MetricColumn,
    PENDULUM_X0_HALF_WIDTH, ScenarioSource, SweepDefinition, SweepPlan, VaryRange, default_ranges,
};
pub use error::SweepError;
pub use loop_sweep::LoopSweep;
pub use merge::merge;
pub use ordered::{REORDER_WINDOW_PER_THREAD, run_in_order};
pub use report::{
    BinOutcome, CaseReport, FigureOutcome, HISTOGRAM_BINS, KeyValue, MetricStats, RANGE_BINS, RangeOutcomes,
    SweepReport, markdown, rerun_command, sweep_command,
};
pub use sample::{SampleOutcome, SampleRow, error_class};
pub use sampling::{draw, unit_draws};
pub use shard::Shard;
pub use write::write_sweep;
