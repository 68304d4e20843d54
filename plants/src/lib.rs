//! # dobc-plants
//!
//! The two plants of Chen & Chen (2010) and a third-order arm as nominal
//! [`dobc_core::Plant`] models, and the pieces from which a simulated truth is composed
//! ([`dobc_core::Truth`]): disturbances d(t, x), modelling errors Δf(x) and
//! input uncertainties Δu(x, t).
//!
//! - [`InvertedPendulum`]: the cart–pole of eq. (39), [method §6](dobc_core::method#6-plants).
//! - [`Gyro`]: the chaotic symmetric gyro of eq. (41), with the paper's
//!   split into a nominal model, Δf = β sin x1 and d = f sin(ωt) sin x1.
//! - [`SingleLinkArm`]: a single-link arm driven by a brush DC motor, in
//!   normal form (state size 3), [method §6.1](dobc_core::method#61-single-link-arm-driven-by-a-dc-motor).

#![cfg_attr(not(feature = "std"), no_std)]

extern crate alloc;

mod arm;
mod component;
mod disturbance;
mod gyro;
mod input_uncertainty;
mod model_error;
mod pendulum;
mod quadrotor;
mod two_link_arm;
mod vector_disturbance;

pub use arm::{ArmLumped, ArmParameters, SingleLinkArm};
pub use disturbance::{
    ConstantDisturbance, FnDisturbance, GyroForcing, Ramp, SineOfStateProduct, Sinusoid, Sum, ZeroDisturbance,
};
pub use gyro::{Gyro, GyroParameters};
pub use input_uncertainty::{FnInputUncertainty, QuadraticInputUncertainty};
pub use model_error::{FnModelError, GyroModelError, PendulumModelError};
pub use pendulum::{InvertedPendulum, PendulumParameters};
pub use quadrotor::{QuadrotorAttitude, QuadrotorParameters};
pub use two_link_arm::{TwoLinkArm, TwoLinkParameters};
pub use vector_disturbance::{ConstantVectorDisturbance, FnVectorDisturbance};
