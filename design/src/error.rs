//! Why an LQR design was refused: each variant names the matrix or the
//! mode at fault (method §10.6).

use thiserror::Error;

/// A refused LQR design ([method §10.6](dobc_core::method#106-the-lqr-baseline)).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LqrError {
    /// A matrix has the wrong shape for the others.
    #[error("`{name}` is {rows}x{cols}, expected {expected_rows}x{expected_cols}")]
    Shape {
        /// `A`, `B`, `Q` or `R`.
        name: &'static str,
        /// Its rows.
        rows: usize,
        /// Its columns.
        cols: usize,
        /// The rows it must have.
        expected_rows: usize,
        /// The columns it must have.
        expected_cols: usize,
    },
    /// An entry is not finite.
    #[error("`{name}[{i}, {j}]` = {value} is not finite")]
    NotFinite {
        /// `A`, `B`, `Q` or `R`.
        name: &'static str,
        /// Row.
        i: usize,
        /// Column.
        j: usize,
        /// The entry.
        value: f64,
    },
    /// Q or R is not symmetric.
    #[error("`{name}` is not symmetric: [{i}, {j}] = {a_ij} but [{j}, {i}] = {a_ji}")]
    NotSymmetric {
        /// `Q` or `R`.
        name: &'static str,
        /// Row.
        i: usize,
        /// Column.
        j: usize,
        /// The entry at (i, j).
        a_ij: f64,
        /// The entry at (j, i).
        a_ji: f64,
    },
    /// Q is not positive semi-definite, or R not positive definite.
    #[error("`{name}` must be {bound}: its smallest eigenvalue is {min_eigenvalue:e}")]
    Definiteness {
        /// `Q` or `R`.
        name: &'static str,
        /// `positive semi-definite` or `positive definite`.
        bound: &'static str,
        /// Its smallest eigenvalue.
        min_eigenvalue: f64,
    },
    /// (A, B) is not stabilisable: an eigenvalue of A with Re λ ≥ 0 fails
    /// the PBH rank test, rank [A − λI, B] < n.
    #[error(
        "(A, B) is not stabilisable: the eigenvalue {re} + {im}i of A is uncontrollable \
         (PBH: smallest singular value of [A - lambda I, B] = {singular_value:e})"
    )]
    NotStabilisable {
        /// Re λ.
        re: f64,
        /// Im λ.
        im: f64,
        /// σ_min([A − λI, B]), ~0.
        singular_value: f64,
    },
    /// The Hamiltonian matrix has an eigenvalue on the imaginary axis:
    /// (Q, A) has an unobservable mode there, and no stabilising solution
    /// exists.
    #[error(
        "the Hamiltonian has the eigenvalue {re} + {im}i on the imaginary axis: \
         `Q` does not see a mode of A there ((Q, A) not detectable), no stabilising solution"
    )]
    ImaginaryAxis {
        /// Re μ (≈ 0).
        re: f64,
        /// Im μ.
        im: f64,
    },
    /// The plant could not be rebuilt on dual numbers for [`crate::linearise`].
    #[error(transparent)]
    Parameter(#[from] dobc_core::ParameterError),
    /// A factorisation failed, or the solution found does not stabilise.
    #[error("numerical failure: {reason}")]
    Numerical {
        /// What failed.
        reason: String,
    },
}
