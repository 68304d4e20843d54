//! Design checks with errors that say what failed and where (method [§2](dobc_core::method#2-sliding-surfaces), [§5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229), [§9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)):
//! the surface polynomial Hurwitz (Routh table, cross-checked against the
//! eigenvalues of its companion matrix computed with faer), Γ and Λ
//! symmetric positive definite, and λ(x) > 0 and |cᵀg1(x)| ≥ a margin over a
//! sampled region; for the multi-input loop (method §4.1), C G1(x)
//! invertible over a region, −L G2(x) Hurwitz with Λₛ ≻ 0, and κ ≥ 1/4.

mod error;
mod grid;
mod hurwitz;
mod multi_input;
mod region;
mod spd;
mod weights;

pub use error::DesignError;
pub use grid::{MAX_GRID_POINTS, grid_points};
pub use hurwitz::{HurwitzReport, check_hurwitz, polynomial_roots};
pub use multi_input::{
    ErrorMatrixReport, InputGainReport, check_error_matrix_over, check_input_gain_over, check_multi_input_gains,
};
pub use region::{RegionReport, check_region};
pub use spd::check_spd;
pub use weights::{WeightFit, fit_weights};
