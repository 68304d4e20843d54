//! # dobc-plants
//!
//! The two plants of Chen & Chen (2010) as nominal [`dobc_core::Plant`]
//! models, and the pieces from which a simulated truth is composed
//! ([`dobc_core::Truth`]): disturbances d(t, x), modelling errors Δf(x) and
//! input uncertainties Δu(x, t).
//!
//! - [`InvertedPendulum`]: the cart–pole of eq. (39), [method §6](dobc_core::method#6-plants).
//! - [`Gyro`]: the chaotic symmetric gyro of eq. (41), with the paper's
//!   split into a nominal model, Δf = β sin x1 and d = f sin(ωt) sin x1.

#![cfg_attr(not(feature = "std"), no_std)]

mod component;
mod disturbance;
mod gyro;
mod input_uncertainty;
mod model_error;
mod pendulum;

pub use disturbance::{
    ConstantDisturbance, FnDisturbance, GyroForcing, Ramp, SineOfStateProduct, Sinusoid, Sum, ZeroDisturbance,
};
pub use gyro::{Gyro, GyroParameters};
pub use input_uncertainty::{FnInputUncertainty, QuadraticInputUncertainty};
pub use model_error::{FnModelError, GyroModelError, PendulumModelError};
pub use pendulum::{InvertedPendulum, PendulumParameters};
