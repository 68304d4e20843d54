//! The continuous Lyapunov equation AᵀX + XA = −C by its Kronecker form
//! (method §10.6, the Newton–Kleinman step).

use crate::LqrError;
use faer::linalg::solvers::Solve;
use faer::{Mat, MatRef};

/// X with AᵀX + XA = −C, for square `a` and `c` of the same size.
///
/// Written out column-major, vec(AᵀX + XA) = (I ⊗ Aᵀ + Aᵀ ⊗ I) vec X, an
/// n²×n² linear system solved by LU with partial pivoting (faer): O(n⁶),
/// meant for the small n of a plant model. It has a unique solution exactly
/// when no two eigenvalues of A sum to zero (so when A is Hurwitz); a
/// singular system is [`LqrError::Numerical`].
pub fn solve_lyapunov(a: MatRef<'_, f64>, c: MatRef<'_, f64>) -> Result<Mat<f64>, LqrError> {
    let n = a.nrows();
    let size = n * n;
    let mut kron = Mat::<f64>::zeros(size, size);
    for j in 0..n {
        for i in 0..n {
            let row = i + n * j;
            for k in 0..n {
                // (AᵀX)_{ij} = Σ_k A_{ki} X_{kj};  (XA)_{ij} = Σ_k X_{ik} A_{kj}.
                kron[(row, k + n * j)] += a[(k, i)];
                kron[(row, i + n * k)] += a[(k, j)];
            }
        }
    }
    let rhs = Mat::<f64>::from_fn(size, 1, |r, _| -c[(r % n, r / n)]);
    let lu = kron.partial_piv_lu();
    let x = lu.solve(&rhs);
    let out = Mat::<f64>::from_fn(n, n, |i, j| x[(i + n * j, 0)]);
    if out.col_iter().all(|col| col.iter().all(|v| v.is_finite())) {
        Ok(out)
    } else {
        Err(LqrError::Numerical {
            reason: "the Lyapunov equation's Kronecker system is singular (two eigenvalues of A sum to 0)".into(),
        })
    }
}
