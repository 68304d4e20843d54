//! # dobc-core
//!
//! The bottom of the dobc workspace: the scalar bound, the plant and truth
//! models, the component traits of a disturbance-observer-based sliding-mode
//! controller, the integrators, and the closed-loop simulation.
//!
//! The system class (Chen & Chen 2010, eqs. 1 and 20):
//!
//! ```text
//! ẋ = f(x) + Δf(x) + g1(x) (u + Δu(x, t)) + g2(x) d,   y = x1
//! ```
//!
//! A controller and an observer see the nominal [`Plant`] (f, g1, g2); the
//! simulated truth ([`Truth`]) adds what they do not know. A stateful
//! component (observer, adaptive law) exposes its state type and its
//! derivative; [`ClosedLoop`] wires plant, observer, controller and reference
//! into one [`System`], so the whole loop is one ODE integrated by [`Rk4`]
//! or the adaptive [`DormandPrince45`] and [`Dop853`], with the controller
//! evaluated at every stage.
//! Theorem 2's adaptive controller (eqs. 22–28) is composed from an
//! [`Approximator`] (the basis φ(x) of Δf̂ = Ŵᵀφ) and [`AdaptiveLaw`]s (the
//! update laws of Ŵ, ε̂, ρ̂), whose estimates are controller state.
//!
//! The multi-input class ẋ = f + Δf + G1 (u + Δu) + G2 d, u ∈ Rᴹ, d ∈ Rᴾ
//! (method §4.1), has its own layer, [`multi_input`]: the plant, truth,
//! observer and controller traits, the kernel and [`MultiInputLoop`];
//! [`SingleInput`] makes a single-input component its M = P = 1 case.
//!
//! Everything is generic over `T: `[`Scalar`] (f32, f64, dual numbers) and
//! over the state size `N` by const generics; nothing on the per-step path
//! allocates or goes through a trait object.
//!
//! ```
//! use dobc_core::{DormandPrince45, Rate, System, EvalError, RunSettings, Integrator, simulate, Discard};
//! use nalgebra::Vector1;
//!
//! /// ẏ = −y.
//! struct Decay;
//! impl System<f64> for Decay {
//!     type State = Vector1<f64>;
//!     type Output = ();
//!     type TimeTerms = ();
//!     fn time_terms(&self, _t: f64) {}
//!     fn rate(&self, _t: f64, y: &Vector1<f64>) -> Result<Rate<Vector1<f64>, ()>, EvalError> {
//!         Ok(Rate { derivative: -y, output: () })
//!     }
//! }
//! let settings = RunSettings::rk4(1.0, 1e-3).unwrap();
//! let end = simulate(&Decay, Vector1::new(1.0), &settings, &mut Discard).unwrap();
//! assert!((end.state[0] - (-1.0f64).exp()).abs() < 1e-12);
//! ```

#![cfg_attr(not(feature = "std"), no_std)]

extern crate alloc;

#[doc = include_str!("../method.md")]
pub mod method {}

mod actuator;
mod adaptive_law;
mod approximator;
mod closed_loop;
mod controller;
mod convert;
mod digital_loop;
#[cfg(feature = "std")]
mod digital_signals;
mod dop853;
mod dormand_prince;
mod embedded_rk;
mod error;
mod estimator;
mod hurwitz;
mod kernel;
mod measurement;
pub mod multi_input;
mod noise;
mod observer;
mod plant;
mod reference;
mod rk4;
mod sampled_system;
mod scalar;
mod simulate;
mod simulate_sampled;
mod state;
mod step_control;
mod surface;
mod switching;
mod system;
mod truth;

pub use actuator::Actuator;
pub use adaptive_law::AdaptiveLaw;
pub use approximator::Approximator;
pub use closed_loop::{ClosedLoop, LoopState};
pub use controller::{ControlAction, Controller, ControllerInput, ZeroInput};
pub use convert::{ToScalar, cast, cast_matrix};
pub use digital_loop::{DigitalLoop, DigitalOutput, DigitalState};
#[cfg(feature = "std")]
pub use digital_signals::DigitalSignals;
pub use dop853::{DOP853, Dop853, Dop853Stepper};
pub use dormand_prince::{DORMAND_PRINCE_45, DormandPrince45, DormandPrinceStepper};
pub use embedded_rk::{EmbeddedStepper, ErrorEstimate, MAX_STAGES, Solution, StepRule, Tableau, Weights};
pub use error::{EvalError, ParameterError, SimError, require_finite, require_non_negative, require_positive};
pub use estimator::{EstimatorInput, StateEstimator};
pub use hurwitz::{HurwitzError, routh_hurwitz};
pub use kernel::{LoopOutput, Stage, StageOf, StagePoint, StageTime, TermsOf, evaluate_stage};
pub use measurement::Measurement;
pub use multi_input::{
    MultiInputAction, MultiInputController, MultiInputControllerInput, MultiInputDisturbance, MultiInputEstimate,
    MultiInputExogenous, MultiInputLoop, MultiInputObserver, MultiInputOutput, MultiInputPlant, MultiInputStage,
    MultiInputStagePoint, MultiInputStageTime, MultiInputTerms, MultiInputTruePlant, MultiInputTrueRate,
    MultiInputTruth, MultiInputUncertainty, SingleInput, evaluate_multi_input_stage,
};
pub use noise::GaussianNoise;
pub use observer::{DisturbanceObserver, Estimate};
pub use plant::{AffineTerms, CompanionTerms, Plant, VectorFields};
pub use reference::{ConstantReference, FnReference, Reference, ReferencePoint, SinusoidalReference};
pub use rk4::{Rk4, rk4_step_with};
pub use sampled_system::{Held, Sample, SampleOf, SampledState, SampledSystem};
pub use scalar::{Scalar, dot, finite_at_least, finite_positive, lit, to_f64, vec_to_f64};
#[cfg(feature = "std")]
pub use simulate::{Discard, Recorder, Watcher, simulate, simulate_rk4, simulate_with, watch};
pub use simulate::{Integrator, RunEnd, RunSettings};
#[cfg(feature = "std")]
pub use simulate_sampled::simulate_sampled;
pub use simulate_sampled::{SampledRunEnd, SampledSettings, SampledStateOf};
pub use state::{OdeState, offset};
pub use step_control::{AcceptedStep, StepControl, Stepper};
pub use surface::{ConstantGradient, SlidingDynamics, SlidingSurface};
pub use switching::SwitchingLaw;
pub use system::{Rate, System};
pub use truth::{
    Disturbance, Exogenous, InputUncertainty, ModelError, NoInputUncertainty, NoModelError, TruePlant, TrueRate, Truth,
};

pub use nalgebra;
