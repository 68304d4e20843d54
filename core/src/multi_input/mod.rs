//! The multi-input system class and its loop (method §4.1):
//!
//! ```text
//! ẋ = f(x) + Δf(x) + G1(x) (u + Δu) + G2(x) d,   u ∈ Rᴹ, d ∈ Rᴾ
//! ```
//!
//! The nominal fields ([`MultiInputTerms`]) of a [`MultiInputPlant`], the
//! truth ([`MultiInputTruth`]), the observer and controller interfaces
//! ([`MultiInputObserver`], [`MultiInputController`]), the kernel
//! ([`evaluate_multi_input_stage`]) and the closed loop
//! ([`MultiInputLoop`], a [`crate::System`]); [`SingleInput`] turns a
//! single-input component into the M = P = 1 case. The single-input code
//! is not built on this layer: it stays as it is, and a test shows the
//! M = P = 1 loop computing its numbers.

mod closed_loop;
mod controller;
mod kernel;
pub mod linalg;
mod observer;
mod plant;
mod single_input;
mod terms;
mod truth;

pub use closed_loop::MultiInputLoop;
pub use controller::{MultiInputAction, MultiInputController, MultiInputControllerInput};
pub use kernel::{
    MultiInputOutput, MultiInputStage, MultiInputStagePoint, MultiInputStageTime, evaluate_multi_input_stage,
};
pub use observer::{MultiInputEstimate, MultiInputObserver};
pub use plant::MultiInputPlant;
pub use single_input::SingleInput;
pub use terms::{MultiInputTerms, mat_mul, mat_vec};
pub use truth::{
    MultiInputDisturbance, MultiInputExogenous, MultiInputTruePlant, MultiInputTrueRate, MultiInputTruth,
    MultiInputUncertainty,
};
