//! The single-input LQR gain on nalgebra's fixed-size matrices, for
//! `dobc_controllers::LqrController` (method §10.6).

use crate::{LqrError, solve_care};
use dobc_core::nalgebra::{SMatrix, SVector};
use faer::Mat;

/// A single-input LQR design: the gain, the Riccati solution and what the
/// solver found (method §10.6).
#[derive(Debug, Clone, PartialEq)]
pub struct LqrDesign<const N: usize> {
    /// K = R⁻¹BᵀP as a vector: u = −Kᵀ(x − x*) (+ the feedforward of
    /// `LqrController`).
    pub gain: SVector<f64, N>,
    /// P.
    pub riccati: SMatrix<f64, N, N>,
    /// ‖AᵀP + PA − PBR⁻¹BᵀP + Q‖_F.
    pub residual: f64,
    /// The eigenvalues (re, im) of A − BKᵀ.
    pub closed_loop: Vec<(f64, f64)>,
}

/// The LQR gain for ẋ = A x + b u with cost ∫ xᵀQx + r u² dt
/// ([method §10.6](dobc_core::method#106-the-lqr-baseline)), through
/// [`solve_care`]; the same errors (`r` is the 1×1 `R`).
pub fn lqr<const N: usize>(
    a: &SMatrix<f64, N, N>,
    b: &SVector<f64, N>,
    q: &SMatrix<f64, N, N>,
    r: f64,
) -> Result<LqrDesign<N>, LqrError> {
    let fa = Mat::<f64>::from_fn(N, N, |i, j| a[(i, j)]);
    let fb = Mat::<f64>::from_fn(N, 1, |i, _| b[i]);
    let fq = Mat::<f64>::from_fn(N, N, |i, j| q[(i, j)]);
    let fr = Mat::<f64>::from_fn(1, 1, |_, _| r);
    let solution = solve_care(fa.as_ref(), fb.as_ref(), fq.as_ref(), fr.as_ref())?;
    Ok(LqrDesign {
        gain: SVector::from_fn(|i, _| solution.k[(0, i)]),
        riccati: SMatrix::from_fn(|i, j| solution.p[(i, j)]),
        residual: solution.residual,
        closed_loop: solution.closed_loop,
    })
}
