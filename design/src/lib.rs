//! # dobc-design
//!
//! Off-line design computations for dobc's controllers, done with faer in
//! `f64` (the component crates are `no_std` and carry no linear-algebra
//! solver): the gain of the LQR baseline from the continuous algebraic
//! Riccati equation ([method §10.6](dobc_core::method#106-the-lqr-baseline)).
//!
//! - [`solve_care`]: AᵀP + PA − PBR⁻¹BᵀP + Q = 0 for the stabilising P and
//!   K = R⁻¹BᵀP, any number of states and inputs (faer matrices);
//! - [`lqr`]: the single-input case on nalgebra's fixed-size matrices, whose
//!   gain feeds `dobc_controllers::LqrController`;
//! - [`uncontrollable_modes`]: the Popov–Belevitch–Hautus test behind the
//!   refusal of an (A, B) that is not stabilisable;
//! - [`solve_lyapunov`]: AᵀX + XA = −C, the step of the Newton–Kleinman
//!   refinement;
//! - [`linearise`]: (A, b) of a nominal plant at an operating point, exact
//!   through dual numbers.
//!
//! ```
//! use dobc_core::nalgebra::{Matrix2, Vector2};
//! // The double integrator, Q = I, R = 1: K = [1, √3] (method §10.6).
//! let a = Matrix2::new(0.0, 1.0, 0.0, 0.0);
//! let design = dobc_design::lqr(&a, &Vector2::new(0.0, 1.0), &Matrix2::identity(), 1.0)?;
//! assert!((design.gain - Vector2::new(1.0, 3f64.sqrt())).norm() < 1e-12);
//! # Ok::<(), dobc_design::LqrError>(())
//! ```

mod care;
mod checks;
mod error;
mod linearise;
mod lqr;
mod lyapunov;
mod pbh;

pub use care::{CareSolution, solve_care};
pub use error::LqrError;
pub use linearise::{Linearisation, linearise};
pub use lqr::{LqrDesign, lqr};
pub use lyapunov::solve_lyapunov;
pub use pbh::{UncontrollableMode, uncontrollable_modes};
