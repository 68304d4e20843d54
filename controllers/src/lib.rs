//! # dobc-controllers
//!
//! Implementations of [`dobc_core::Controller`]:
//!
//! - [`SmcController`]: Theorem 1's disturbance-observer-based sliding-mode
//!   controller, eq. (14), with any [`dobc_core::SlidingSurface`] and
//!   [`dobc_core::SwitchingLaw`], fed by any
//!   [`dobc_core::DisturbanceObserver`] through the closed loop.
//! - [`AdaptiveSmcController`]: Theorem 2's adaptive controller, eq. (25),
//!   built on eq. (14) with any [`dobc_core::Approximator`] for Δf, any
//!   [`dobc_core::AdaptiveLaw`]s for Ŵ and ε̂ (the paper's: [`WeightLaw`],
//!   eq. 26; [`ErrorBoundLaw`], eq. 27) and an optional [`BoundEstimator`]
//!   for Δu ([`InputBoundEstimator`] with [`InputBoundLaw`], eq. 28, or
//!   [`NoBoundEstimator`]).
//! - The baselines: [`LqrController`] (u = u* − Kᵀ(x − x_d) with the
//!   linear model's feedforward; K from `dobc_design::lqr`, method §10.6)
//!   and [`PidController`] (with back-calculation anti-windup, method
//!   §10.7).
//! - Second-order sliding modes on σ = x1 − x_d1 of a second-order plant:
//!   [`SecondOrderController`] with the [`SecondOrderLaw`] [`Twisting`]
//!   (Levant 1993; [`TwistingController`]) or [`QuasiContinuous`] (Levant
//!   2005; [`QuasiContinuousController`]), method §10.8, and Gao's discrete
//!   reaching law [`GaoReaching`] ([`GaoController`]) for the sampled-data
//!   loop, method §11.7.
//!
//! And the parts they are built from:
//!
//! - sliding surfaces ([`dobc_core::SlidingSurface`]): the linear surface of
//!   eq. (2) ([`LinearSurface`]), the [`IntegralSurface`], the
//!   [`NonsingularTerminalSurface`], and the [`FixedTimeSurface`]
//!   (Polyakov 2012) and [`PredefinedTimeSurface`] (Sánchez-Torres et al.
//!   2018) with their settling-time bounds (method §10.2);
//! - switching and reaching laws ([`dobc_core::SwitchingLaw`]): [`Sign`],
//!   [`Saturation`] (eq. 40), [`Tanh`], [`PowerRate`], [`Exponential`], and
//!   [`ReachingLaw`], the run-time choice among them.

#![cfg_attr(not(feature = "std"), no_std)]

extern crate alloc;

mod adaptive_laws;
mod adaptive_smc;
mod bound_estimator;
mod fixed_time_surface;
mod gains;
mod gao_reaching;
mod graph_surface;
mod integral_surface;
mod linear_surface;
mod lqr;
mod multi_input_gains;
mod multi_input_smc;
mod multi_input_super_twisting;
mod multi_input_surface;
mod pid;
mod predefined_time_surface;
mod quasi_continuous;
mod reaching;
mod regressor;
mod second_order;
mod smc;
mod super_twisting;
mod terminal_surface;
mod twisting;

pub use adaptive_laws::{
    ErrorBoundLaw, ErrorBoundSignal, InputBoundLaw, InputBoundSignal, Modification, WeightLaw, WeightSignal,
    require_symmetric_positive_definite,
};
pub use adaptive_smc::AdaptiveSmcController;
pub use bound_estimator::{BoundEstimator, BoundTerm, InputBoundEstimator, NoBoundEstimator};
pub use fixed_time_surface::FixedTimeSurface;
pub use gains::SmcGains;
pub use gao_reaching::{GaoController, GaoReaching};
pub use integral_surface::IntegralSurface;
pub use linear_surface::LinearSurface;
pub use lqr::{LinearFeedforward, LqrController};
pub use multi_input_gains::MultiInputSmcGains;
pub use multi_input_smc::MultiInputSmc;
pub use multi_input_super_twisting::MultiInputSuperTwisting;
pub use multi_input_surface::{MultiInputSurface, MultiInputSurfaceTerms};
pub use pid::{AntiWindup, PidController};
pub use predefined_time_surface::PredefinedTimeSurface;
pub use quasi_continuous::{QuasiContinuous, QuasiContinuousController};
pub use reaching::{Exponential, PowerRate, ReachingLaw, Saturation, Sign, Tanh};
pub use regressor::{FnRegressor, Regressor, SquaredStates};
pub use second_order::{SecondOrderController, SecondOrderLaw};
pub use smc::{SmcController, SmcTerms};
pub use super_twisting::{SuperTwistingController, SuperTwistingGains, signed_sqrt};
pub use terminal_surface::NonsingularTerminalSurface;
pub use twisting::{Twisting, TwistingController};
