//! # dobc
//!
//! Disturbance-observer-based sliding-mode control (Chen & Chen 2010) in
//! one dependency. The crates are re-exported as modules, and
//! [`prelude`] holds what building, simulating, studying and (with the
//! `verify` feature) checking a loop needs:
//!
//! ```
//! use dobc::prelude::*;
//!
//! let truth = Truth::new(InvertedPendulum::<f64>::paper(), ConstantDisturbance::new(0.5)?);
//! let observer = Ndo::new(LinearGain::new(Vector2::new(0.0, 1.0))?); // p(x) = x2, λ = 1
//! let controller = SmcController::new(
//!     LinearSurface::new(Vector2::new(1.0, 1.0))?,
//!     Saturation::new(0.05)?,
//!     SmcGains::new(1.0)?,
//! );
//! let lp = ClosedLoop::new(truth, observer, controller, ConstantReference::origin());
//! let s0 = lp.initial_state(Vector2::new(0.2, 0.1), 0.0);
//! let mut max_u = 0.0_f64;
//! // The closure's arguments are references: write them `&_` / `&Type` so
//! // that it takes any lifetime (a bare `_` would fix one).
//! let mut seen = watch(|_t, _s: &_, o: &LoopOutput<f64, 2>| max_u = max_u.max(o.u.abs()));
//! let end = simulate(&lp, s0, &RunSettings::rk4(20.0, 1e-3)?, &mut seen)?;
//! assert!(end.state.x.norm() < 1e-6 && max_u > 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! To score a run with the library's metrics (RMS d̃, IAE, TV(u), …), a
//! [`TypedLoop`](prelude::TypedLoop) streams its rows into any
//! [`RowSink`](prelude::RowSink), here a [`MetricsSink`](prelude::MetricsSink);
//! the same `TypedLoop` is a variant of a [`Study`](prelude::Study) or a
//! sample of a [`LoopSweep`](prelude::LoopSweep) (`examples/compare_third_order.rs`):
//!
//! ```
//! use dobc::prelude::*;
//!
//! let truth = Truth::new(InvertedPendulum::<f64>::paper(), ConstantDisturbance::new(0.5)?);
//! let observer = Ndo::new(LinearGain::new(Vector2::new(0.0, 5.0))?);
//! let controller = SmcController::new(
//!     LinearSurface::new(Vector2::new(1.0, 1.0))?,
//!     Saturation::new(0.05)?,
//!     SmcGains::new(1.0)?,
//! );
//! let lp = ClosedLoop::new(truth, observer, controller, ConstantReference::origin());
//! let run = TypedLoop::new(lp, Vector2::new(0.2, 0.1), 0.0, RunSettings::rk4(10.0, 1e-3)?);
//! let mut sink = MetricsSink::new();
//! let end = run.run(&mut sink)?;
//! assert!(end.error.is_none());
//! assert!(sink.metrics().rms_d_tilde_late.is_some_and(|rms| rms < 1e-6));
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! A recorder of [`LoopOutput`](prelude::LoopOutput) rows, generic over the
//! run's state, scores a sampled-data run too through
//! [`DigitalSignals`](prelude::DigitalSignals).
//!
//! | module | crate | what |
//! |---|---|---|
//! | [`core`] | `dobc-core` | scalar, component traits, loop kernel, integrators, `simulate` |
//! | [`plants`] | `dobc-plants` | the paper's plants, a third-order arm (method §6.1) and disturbances |
//! | [`observers`] | `dobc-observers` | NDO, ESO, harmonic, super-twisting, UDE |
//! | [`controllers`] | `dobc-controllers` | SMC, surfaces, reaching laws, adaptive SMC |
//! | [`approximators`] | `dobc-approximators` | RBF networks |
//! | [`io`] | `dobc-io` | row sinks, CSV, atomic output |
//! | [`study`] | `dobc-study` | compare and sweep on any loop, metrics |
//! | [`design`] | `dobc-design` | off-line design: the LQR gain, the stabilisability test, the linearisation (method §10.6) |
//! | `validation` | `dobc-validation` | the claim checker (feature `verify`) |
//!
//! The facade is std-only; the `no_std` crates are used directly for a
//! microcontroller (docs/microcontroller.md).

pub use dobc_approximators as approximators;
pub use dobc_controllers as controllers;
pub use dobc_core as core;
pub use dobc_design as design;
pub use dobc_io as io;
pub use dobc_observers as observers;
pub use dobc_plants as plants;
pub use dobc_study as study;
/// The claim checker: Theorem 1, the observer-error and super-twisting
/// claims, proptest strategies (`dobc-validation`; feature `verify`).
#[cfg(feature = "verify")]
pub use dobc_validation as validation;

/// What building, simulating, studying and checking a loop needs, in one
/// `use dobc::prelude::*;`. Names are unique across it: the study's own
/// `LoopRunEnd` is [`study::LoopRunEnd`], not here (the
/// prelude's [`RunEnd`](dobc_core::RunEnd) is `simulate`'s).
pub mod prelude {
    pub use dobc_controllers::{
        AdaptiveSmcController, IntegralSurface, LinearSurface, MultiInputSmc, MultiInputSmcGains,
        MultiInputSuperTwisting, MultiInputSurface, NonsingularTerminalSurface, ReachingLaw, Saturation, Sign,
        SmcController, SmcGains, SuperTwistingController, SuperTwistingGains, Tanh,
    };
    pub use dobc_core::nalgebra::{self, SMatrix, SVector, Vector1, Vector2, Vector3};
    pub use dobc_core::{
        AffineTerms, ClosedLoop, CompanionTerms, ConstantReference, Controller, DigitalLoop, DigitalOutput,
        DigitalSignals, Discard, Disturbance, DisturbanceObserver, EvalError, FnReference, Integrator, LoopOutput,
        LoopState, Measurement, MultiInputController, MultiInputDisturbance, MultiInputLoop, MultiInputObserver,
        MultiInputOutput, MultiInputPlant, MultiInputTerms, MultiInputTruth, OdeState, ParameterError, Plant, Recorder,
        Reference, RunEnd, RunSettings, SampledSettings, Scalar, SimError, SingleInput, SinusoidalReference,
        SlidingSurface, SwitchingLaw, System, ToScalar, TruePlant, Truth, Watcher, lit, scalar_free, simulate,
        simulate_sampled, simulate_with, to_f64, watch,
    };
    pub use dobc_io::{CsvSink, RowSink};
    pub use dobc_observers::{
        ChannelEso, ExosystemObserver, ExtendedStateObserver, FnGain, LinearGain, Ndo, NoObserver,
        SuperTwistingObserver, UncertaintyDisturbanceEstimator, VectorNdo,
    };
    pub use dobc_plants::{
        ConstantDisturbance, ConstantVectorDisturbance, FnDisturbance, FnVectorDisturbance, Gyro, InvertedPendulum,
        QuadrotorAttitude, Ramp, SineOfStateProduct, SingleLinkArm, Sinusoid, Sum, TwoLinkArm, ZeroDisturbance,
    };
    pub use dobc_study::compare::{Study, StudyReport, StudySettings, Units};
    pub use dobc_study::sweep::{LoopSweep, SampleOutcome, Shard, VaryRange};
    pub use dobc_study::{EstimateTarget, LoopRun, Metrics, MetricsSink, Outcome, TypedLoop};
    #[cfg(feature = "verify")]
    pub use dobc_validation::prelude::*;
}
