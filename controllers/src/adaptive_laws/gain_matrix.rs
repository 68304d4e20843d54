//! The check Γ ≻ 0, Λ ≻ 0 of eqs. (26) and (28).

use alloc::format;
use dobc_core::nalgebra::{Cholesky, DMatrix, SMatrix, SymmetricEigen};
use dobc_core::{ParameterError, Scalar, require_finite, to_f64};

/// Checks that a gain matrix is finite, symmetric and positive definite
/// (Cholesky factorisation in f64), as Theorem 2 requires of Γ (eq. 26) and
/// Λ (eq. 28). The error names `name[i][j]` for a non-finite or asymmetric
/// entry, and `name` with its smallest eigenvalue when it is not positive
/// definite.
///
/// Symmetry is checked up to a relative 1e-12 of the entries compared.
pub fn require_symmetric_positive_definite<T: Scalar, const D: usize>(
    name: &str,
    m: &SMatrix<T, D, D>,
) -> Result<(), ParameterError> {
    let f = SMatrix::<f64, D, D>::from_fn(|i, j| to_f64(m[(i, j)]));
    for i in 0..D {
        for j in 0..D {
            require_finite(&format!("{name}[{i}][{j}]"), f[(i, j)])?;
        }
    }
    for i in 0..D {
        for j in (i + 1)..D {
            let (a, b) = (f[(i, j)], f[(j, i)]);
            if (a - b).abs() > 1e-12 * a.abs().max(b.abs()) {
                return Err(ParameterError::new(
                    format!("{name}[{i}][{j}]"),
                    a,
                    format!("equal to {name}[{j}][{i}] = {b} (symmetric)"),
                ));
            }
        }
    }
    if Cholesky::new(f).is_none() {
        // Only on the error path: a dynamic copy for the eigenvalues.
        let smallest = SymmetricEigen::new(DMatrix::from_fn(D, D, |i, j| f[(i, j)]))
            .eigenvalues
            .min();
        return Err(ParameterError::new(
            name,
            smallest,
            "symmetric positive definite (value: smallest eigenvalue)",
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use dobc_core::nalgebra::Matrix2;

    #[test]
    fn accepts_spd_and_names_what_fails() {
        require_symmetric_positive_definite("gamma", &(Matrix2::<f64>::identity() * 10.0)).unwrap();
        let e = require_symmetric_positive_definite("gamma", &Matrix2::new(1.0, 0.5, 0.4, 1.0)).unwrap_err();
        assert_eq!(e.name, "gamma[0][1]");
        let e = require_symmetric_positive_definite("lambda", &Matrix2::new(1.0, 2.0, 2.0, 1.0)).unwrap_err();
        assert_eq!(e.name, "lambda");
        assert!((e.value - (-1.0)).abs() < 1e-12, "smallest eigenvalue {}", e.value);
        let e = require_symmetric_positive_definite("lambda", &Matrix2::new(1.0, 0.0, 0.0, f64::NAN)).unwrap_err();
        assert_eq!(e.name, "lambda[1][1]");
        let e = require_symmetric_positive_definite("gamma", &Matrix2::<f64>::zeros()).unwrap_err();
        assert_eq!(e.name, "gamma");
    }
}
