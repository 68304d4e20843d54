#![doc = include_str!("../README.md")]
//!
//! ```
//! use dobc_approximators::{GaussianRbf, RbfLayout};
//! use dobc_core::Approximator;
//! use dobc_core::nalgebra::{SMatrix, Vector2};
//!
//! // method §7: 10 nodes at (a_i, a_i), a_i = −1 + 2i/9, widths 1.
//! let rbf = GaussianRbf::new(RbfLayout::<f64, 2, 10>::diagonal(-1.0, 1.0, 1.0)?);
//! let phi = rbf.features(&Vector2::new(-1.0, -1.0));
//! assert_eq!(phi[0], 1.0); // at the first centre
//! let w = SMatrix::<f64, 10, 2>::zeros();
//! assert_eq!(rbf.output(&w, &Vector2::new(0.3, 0.1)), Vector2::zeros());
//! # Ok::<(), dobc_core::ParameterError>(())
//! ```

#![cfg_attr(not(feature = "std"), no_std)]

extern crate alloc;

mod gaussian_rbf;
mod layout;
mod normalized_gaussian;

pub use gaussian_rbf::GaussianRbf;
pub use layout::RbfLayout;
pub use normalized_gaussian::NormalizedGaussian;
