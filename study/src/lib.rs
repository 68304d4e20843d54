//! # dobc-study
//!
//! Studies of closed loops, scored while their rows stream past:
//!
//! * [`compare`]: several variants of a loop side by side — the user's own
//!   loops of any state size ([`compare::Study`]), or one scenario with
//!   several observers and controllers (`dobc compare`);
//! * [`sweep`]: Monte Carlo sweeps, deterministic for any thread count and
//!   any split into shards (`dobc sweep`);
//! * the streaming parts they share: the [`metrics`] of a run
//!   ([`MetricsSink`]), a min–max envelope of what a figure draws
//!   ([`Trace`], drawn by [`render`] through dobc-figures), and [`Tee`],
//!   which feeds one row stream to two sinks.
//!
//! Memory does not grow with the horizon: nothing keeps a run's rows.
//!
//! The boundary between a study and a loop is [`LoopRun`]: a trait object
//! per run (never per step), made of any typed `dobc_core::ClosedLoop` by
//! [`TypedLoop`].

pub mod compare;
mod draw;
pub mod metrics;
mod number;
mod outcome;
pub mod run;
pub mod sweep;
mod tee;
pub mod trace;

pub use draw::{render, render_panels};
pub use metrics::control::{ControlMetrics, ControlMetricsSink};
pub use metrics::{EstimateTarget, Metrics, MetricsSink};
pub use number::num;
pub use outcome::Outcome;
pub use run::{LoopRun, LoopRunEnd, TypedLoop};
pub use tee::Tee;
pub use trace::{EarlyEnd, Quantity, Trace};
