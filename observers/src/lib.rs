//! # dobc-observers
//!
//! Implementations of [`dobc_core::DisturbanceObserver`]:
//!
//! - [`Ndo`]: the nonlinear disturbance observer of eqs. (9)–(12), for any
//!   [`ObserverGain`] p(x) with l(x) = ∂p/∂x;
//! - [`NoObserver`]: d̂ ≡ 0, the "without observer" comparison of Figure 1.

mod gain;
mod ndo;
mod none;

pub use gain::{FnGain, LinearGain, ObserverGain};
pub use ndo::Ndo;
pub use none::NoObserver;
