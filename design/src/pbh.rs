//! The Popov–Belevitch–Hautus test: which eigenvalues of A the input B
//! cannot move (method §10.6).

use crate::LqrError;
use crate::checks::max_abs;
use faer::{Mat, MatRef};

/// An eigenvalue λ of A with rank [A − λI, B] < n.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UncontrollableMode {
    /// Re λ.
    pub re: f64,
    /// Im λ.
    pub im: f64,
    /// The smallest singular value of [A − λI, B] (0 in exact arithmetic).
    pub singular_value: f64,
}

/// The eigenvalues λ of `a` (n×n) at which [A − λI, B] loses rank: the PBH
/// test (Hautus 1969), with λ from faer's eigenvalues and the rank from the
/// smallest singular value of the complex matrix, computed on its real form
/// [[Re M, −Im M], [Im M, Re M]] (whose singular values are M's, each
/// twice). A singular value ≤ 1e-9·max(1, max|[A, B]|) counts as zero: far
/// above the ~1e-16 relative rounding of a mode that is uncontrollable by
/// construction, far below any real coupling of a well-scaled model.
///
/// (A, B) is controllable when the list is empty, and stabilisable when
/// every listed mode has Re λ < 0 ([`crate::solve_care`] refuses the
/// others with [`LqrError::NotStabilisable`]).
pub fn uncontrollable_modes(a: MatRef<'_, f64>, b: MatRef<'_, f64>) -> Result<Vec<UncontrollableMode>, LqrError> {
    let n = a.nrows();
    let m = b.ncols();
    let scale = max_abs(a).max(max_abs(b)).max(1.0);
    let eigenvalues = a.eigenvalues().map_err(|e| LqrError::Numerical {
        reason: format!("eigenvalues of `A`: {e:?}"),
    })?;
    let mut modes = Vec::new();
    for lambda in eigenvalues {
        // One of each conjugate pair: the other has the same rank. A real
        // eigenvalue whose computed imaginary part is a rounding below 0 is
        // kept.
        if lambda.im < -1e-12 * scale {
            continue;
        }
        let real = Mat::<f64>::from_fn(2 * n, 2 * (n + m), |i, j| {
            let (bi, ii) = (i / n, i % n);
            let (bj, jj) = (j / (n + m), j % (n + m));
            // M = [A − λI, B]: Re M in the diagonal blocks, ±Im M off them.
            let (re, im) = if jj < n {
                let diag = if ii == jj { 1.0 } else { 0.0 };
                (a[(ii, jj)] - lambda.re * diag, -lambda.im * diag)
            } else {
                (b[(ii, jj - n)], 0.0)
            };
            match (bi, bj) {
                (0, 0) | (1, 1) => re,
                (0, 1) => -im,
                _ => im,
            }
        });
        let singular = real.singular_values().map_err(|e| LqrError::Numerical {
            reason: format!("singular values of [A - lambda I, B]: {e:?}"),
        })?;
        let smallest = singular.iter().copied().fold(f64::INFINITY, f64::min);
        if smallest <= 1e-9 * scale {
            modes.push(UncontrollableMode {
                re: lambda.re,
                im: lambda.im,
                singular_value: smallest,
            });
        }
    }
    Ok(modes)
}
