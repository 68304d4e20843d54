//! # dobc-controllers
//!
//! Implementations of [`dobc_core::Controller`]:
//!
//! - [`SmcController`]: Theorem 1's disturbance-observer-based sliding-mode
//!   controller, eq. (14), with any [`dobc_core::SlidingSurface`] and
//!   [`dobc_core::SwitchingLaw`], fed by any
//!   [`dobc_core::DisturbanceObserver`] through the closed loop.

mod gains;
mod smc;

pub use gains::SmcGains;
pub use smc::{SmcController, SmcTerms};
