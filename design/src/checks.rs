//! The input checks of an LQR design: shapes, finiteness, the symmetry and
//! definiteness of Q and R (method §10.6).

use crate::LqrError;
use faer::MatRef;

/// `m` is `rows`×`cols` with finite entries, or the error naming it.
pub(crate) fn shaped(name: &'static str, m: MatRef<'_, f64>, rows: usize, cols: usize) -> Result<(), LqrError> {
    if m.nrows() != rows || m.ncols() != cols {
        return Err(LqrError::Shape {
            name,
            rows: m.nrows(),
            cols: m.ncols(),
            expected_rows: rows,
            expected_cols: cols,
        });
    }
    for j in 0..cols {
        for i in 0..rows {
            let value = m[(i, j)];
            if !value.is_finite() {
                return Err(LqrError::NotFinite { name, i, j, value });
            }
        }
    }
    Ok(())
}

/// The largest |entry| of `m` (0 for an empty matrix).
pub(crate) fn max_abs(m: MatRef<'_, f64>) -> f64 {
    let mut worst = 0.0_f64;
    for j in 0..m.ncols() {
        for i in 0..m.nrows() {
            worst = worst.max(m[(i, j)].abs());
        }
    }
    worst
}

/// `m` (square, finite) is symmetric to 1e-12 of its largest entry and its
/// smallest eigenvalue is ≥ −1e-12·scale (`definite` false: semi-definite)
/// or > 1e-12·scale (`definite` true); returns the smallest eigenvalue.
///
/// The relative 1e-12 is a few hundred roundings of the largest entry: a
/// matrix typed as symmetric passes, one with a transcription error fails.
pub(crate) fn symmetric_definite(name: &'static str, m: MatRef<'_, f64>, definite: bool) -> Result<f64, LqrError> {
    let n = m.nrows();
    let scale = max_abs(m).max(f64::MIN_POSITIVE);
    let tol = 1e-12 * scale;
    for j in 0..n {
        for i in (j + 1)..n {
            if (m[(i, j)] - m[(j, i)]).abs() > tol {
                return Err(LqrError::NotSymmetric {
                    name,
                    i,
                    j,
                    a_ij: m[(i, j)],
                    a_ji: m[(j, i)],
                });
            }
        }
    }
    let eigenvalues = m
        .self_adjoint_eigenvalues(faer::Side::Lower)
        .map_err(|e| LqrError::Numerical {
            reason: format!("eigenvalues of `{name}`: {e:?}"),
        })?;
    let min = eigenvalues.iter().copied().fold(f64::INFINITY, f64::min);
    let ok = if definite { min > tol } else { min >= -tol };
    if ok {
        Ok(min)
    } else {
        Err(LqrError::Definiteness {
            name,
            bound: if definite {
                "positive definite"
            } else {
                "positive semi-definite"
            },
            min_eigenvalue: min,
        })
    }
}
