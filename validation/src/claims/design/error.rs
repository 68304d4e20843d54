//! What a failed design check reports: which check, on what, and where.

use dobc_core::HurwitzError;
use thiserror::Error;

/// A failed design check.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DesignError {
    /// The polynomial is not Hurwitz; both methods agree.
    #[error(
        "`{name}` is not Hurwitz: {routh}; companion-matrix eigenvalues have max real part {max_real:e} at {root:?}"
    )]
    NotHurwitz {
        /// What was checked (`c`).
        name: String,
        /// The Routh table's verdict.
        routh: HurwitzError,
        /// The largest real part of the roots.
        max_real: f64,
        /// That root (re, im).
        root: (f64, f64),
    },
    /// The Routh table and the eigenvalues disagree (a root within rounding
    /// of the imaginary axis, or a bug).
    #[error(
        "`{name}`: the Routh table says {routh_says}, the companion-matrix eigenvalues say max real part {max_real:e}"
    )]
    MethodsDisagree {
        /// What was checked.
        name: String,
        /// "Hurwitz" or the Routh error.
        routh_says: String,
        /// The largest real part of the eigenvalues.
        max_real: f64,
    },
    /// The eigenvalue solver failed.
    #[error("eigenvalues of `{name}` could not be computed: {reason}")]
    Eigenvalues {
        /// What was checked.
        name: String,
        /// The solver's message.
        reason: String,
    },
    /// A matrix that must be symmetric is not.
    #[error("`{name}` is not symmetric: entry ({i}, {j}) = {a_ij:e} but ({j}, {i}) = {a_ji:e}")]
    NotSymmetric {
        /// The matrix (Γ, Λ).
        name: String,
        /// Row.
        i: usize,
        /// Column.
        j: usize,
        /// a_ij.
        a_ij: f64,
        /// a_ji.
        a_ji: f64,
    },
    /// An entry of a matrix that must be symmetric positive definite is
    /// not finite (NaN or ±∞), or the symmetry tolerance is not finite and
    /// ≥ 0.
    #[error("`{name}` entry ({i}, {j}) = {value} must be finite")]
    NotFinite {
        /// The matrix (or `rel_tol`).
        name: String,
        /// Row.
        i: usize,
        /// Column.
        j: usize,
        /// The value.
        value: f64,
    },
    /// A sampling grid of `per_axis` points along each of `dims` axes has
    /// more than [`MAX_GRID_POINTS`](super::MAX_GRID_POINTS) points (or overflows `usize`).
    #[error("a grid of per_axis = {per_axis} points along {dims} axes has more than {max} points")]
    GridTooLarge {
        /// Points per axis.
        per_axis: usize,
        /// Axes.
        dims: usize,
        /// The limit.
        max: usize,
    },
    /// A symmetric matrix that must be positive definite is not.
    #[error("`{name}` is not positive definite: smallest eigenvalue {min_eigenvalue:e}")]
    NotPositiveDefinite {
        /// The matrix.
        name: String,
        /// Its smallest eigenvalue.
        min_eigenvalue: f64,
    },
    /// λ(x) ≤ 0 somewhere in the region (eq. 13).
    #[error(
        "observer gain lambda(x) = {lambda:e} <= 0 at x = {x:?} ({failing} of {sampled} sampled points fail; this is the one nearest the region's centre)"
    )]
    ObserverGain {
        /// The failing point nearest the centre.
        x: Vec<f64>,
        /// λ there.
        lambda: f64,
        /// Failing sample points.
        failing: usize,
        /// Sampled points.
        sampled: usize,
    },
    /// |cᵀg1(x)| < margin somewhere in the region ([method §2](dobc_core::method#2-sliding-surfaces)).
    #[error(
        "control authority |c^T g1(x)| = {gain:e} < margin {margin:e} at x = {x:?} ({failing} of {sampled} sampled points fail; this is the one nearest the region's centre; the smallest is {worst:e} at {worst_x:?})"
    )]
    Authority {
        /// The failing point nearest the centre.
        x: Vec<f64>,
        /// |cᵀg1| there.
        gain: f64,
        /// The margin.
        margin: f64,
        /// Failing sample points.
        failing: usize,
        /// Sampled points.
        sampled: usize,
        /// The smallest |cᵀg1| seen.
        worst: f64,
        /// Where.
        worst_x: Vec<f64>,
    },
    /// The smallest singular value of C G1(x) is below the threshold (or
    /// not a number) somewhere in the region ([method §4.1](dobc_core::method#41-multi-input-systems)).
    #[error(
        "C G1(x) is near singular: its smallest singular value {min_singular_value:e} < threshold {threshold:e} at x = {x:?} (the minimum over the grid; {failing} of {sampled} sampled points fail)"
    )]
    InputGainSingular {
        /// Where the smallest singular value is smallest.
        x: Vec<f64>,
        /// That value.
        min_singular_value: f64,
        /// The threshold.
        threshold: f64,
        /// Failing sample points.
        failing: usize,
        /// Sampled points.
        sampled: usize,
    },
    /// −L G2(x) has an eigenvalue with real part ≥ 0 at a sample point
    /// ([method §4.1](dobc_core::method#41-multi-input-systems)).
    #[error("-L G2(x) is not Hurwitz at x = {x:?}: its eigenvalues (re, im) are {eigenvalues:?}")]
    ErrorMatrixNotHurwitz {
        /// The point.
        x: Vec<f64>,
        /// The eigenvalues of −L G2 there.
        eigenvalues: Vec<(f64, f64)>,
    },
    /// A gain outside the theorem's condition.
    #[error("`{name}` = {value} must be {bound}")]
    Gain {
        /// The gain (`eta[j]`, `kappa`).
        name: String,
        /// Its value.
        value: f64,
        /// The bound it broke.
        bound: String,
    },
    /// The model could not be evaluated at a sample point.
    #[error("the model cannot be evaluated at x = {x:?}: {reason}")]
    Model {
        /// The point.
        x: Vec<f64>,
        /// Why.
        reason: String,
    },
}
