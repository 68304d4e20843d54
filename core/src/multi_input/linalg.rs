//! The small dense linear algebra of the multi-input loop (method §4.1):
//! solving with C G1 and with the observer's L G2, the smallest singular
//! value of C G1, the eigenvalues of a symmetric matrix.
//!
//! Written on fixed-size [`SMatrix`] values for any size `M` (nalgebra's
//! decompositions need dimension bounds that a const generic does not
//! carry), with no allocation, for any [`Scalar`] (dual numbers included:
//! the branches compare value parts). Each routine states its order of
//! evaluation where the m = 1 case must equal the single-input code.

use crate::{Scalar, lit};
use nalgebra::{SMatrix, SVector};

/// The solution y of A y = b by Gaussian elimination with partial
/// pivoting, or `None` when a pivot is zero or not finite (a non-finite b
/// gives a non-finite y, for the caller's finiteness check).
///
/// For M = 1 this is exactly b / a (one division), the single-input
/// eq. (14)'s division by cᵀg1.
#[inline]
pub fn solve<T: Scalar, const M: usize>(a: &SMatrix<T, M, M>, b: &SVector<T, M>) -> Option<SVector<T, M>> {
    if M == 1 {
        let a = a[(0, 0)];
        return if a.is_finite() && a != T::zero() {
            Some(SVector::from_element(b[0] / a))
        } else {
            None
        };
    }
    let mut a = *a;
    let mut y = *b;
    for k in 0..M {
        // Partial pivoting: the largest |a_ik| for i ≥ k.
        let mut pivot = k;
        for i in k + 1..M {
            if a[(i, k)].abs() > a[(pivot, k)].abs() {
                pivot = i;
            }
        }
        if !(a[(pivot, k)].is_finite() && a[(pivot, k)] != T::zero()) {
            return None;
        }
        if pivot != k {
            a.swap_rows(k, pivot);
            y.swap_rows(k, pivot);
        }
        for i in k + 1..M {
            let factor = a[(i, k)] / a[(k, k)];
            for j in k..M {
                let akj = a[(k, j)];
                a[(i, j)] -= factor * akj;
            }
            let yk = y[k];
            y[i] -= factor * yk;
        }
    }
    for k in (0..M).rev() {
        let mut acc = y[k];
        for j in k + 1..M {
            acc -= a[(k, j)] * y[j];
        }
        y[k] = acc / a[(k, k)];
    }
    Some(y)
}

/// The eigenvalues of the symmetric matrix `s` (only its upper triangle
/// is read), ascending, by the cyclic Jacobi method: rotations until every
/// off-diagonal entry is below 10⁻¹⁵ of the matrix's size (or 64 sweeps,
/// far more than the quadratic convergence of the method needs for the
/// sizes used here, M ≤ 6).
///
/// For M = 1 this is `[s₀₀]` exactly.
pub fn symmetric_eigenvalues<T: Scalar, const M: usize>(s: &SMatrix<T, M, M>) -> SVector<T, M> {
    let mut a = SMatrix::<T, M, M>::from_fn(|i, j| if i <= j { s[(i, j)] } else { s[(j, i)] });
    if M > 1 {
        let size = a.iter().fold(T::zero(), |acc, v| acc.max(v.abs()));
        let tolerance = size * lit::<T>(1e-15);
        for _ in 0..64 {
            let mut off = T::zero();
            for p in 0..M {
                for q in p + 1..M {
                    off = off.max(a[(p, q)].abs());
                }
            }
            if off <= tolerance {
                break;
            }
            for p in 0..M {
                for q in p + 1..M {
                    if a[(p, q)] == T::zero() {
                        continue;
                    }
                    // The rotation that zeroes a_pq (Golub & Van Loan,
                    // Matrix Computations, §8.5: the symmetric Schur
                    // decomposition of the 2×2 block).
                    let theta = (a[(q, q)] - a[(p, p)]) / (lit::<T>(2.0) * a[(p, q)]);
                    let sign = if theta >= T::zero() { T::one() } else { -T::one() };
                    let tan = sign / (theta.abs() + (theta * theta + T::one()).sqrt());
                    let cos = T::one() / (tan * tan + T::one()).sqrt();
                    let sin = tan * cos;
                    for k in 0..M {
                        let (akp, akq) = (a[(k, p)], a[(k, q)]);
                        a[(k, p)] = cos * akp - sin * akq;
                        a[(k, q)] = sin * akp + cos * akq;
                    }
                    for k in 0..M {
                        let (apk, aqk) = (a[(p, k)], a[(q, k)]);
                        a[(p, k)] = cos * apk - sin * aqk;
                        a[(q, k)] = sin * apk + cos * aqk;
                    }
                }
            }
        }
    }
    let mut values = SVector::<T, M>::from_fn(|i, _| a[(i, i)]);
    // Insertion sort, ascending (M is small).
    for i in 1..M {
        let mut j = i;
        while j > 0 && values[j - 1] > values[j] {
            values.swap_rows(j - 1, j);
            j -= 1;
        }
    }
    values
}

/// The smallest singular value of the square matrix `a`: the square root
/// of the smallest eigenvalue of aᵀa ([`symmetric_eigenvalues`]), and
/// exactly |a₀₀| for M = 1 (the single-input |cᵀg1|).
pub fn smallest_singular_value<T: Scalar, const M: usize>(a: &SMatrix<T, M, M>) -> T {
    if M == 0 {
        return T::zero();
    }
    if M == 1 {
        return a[(0, 0)].abs();
    }
    let gram = a.transpose() * a;
    symmetric_eigenvalues(&gram)[0].max(T::zero()).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix1, Matrix2, Matrix3, Vector1, Vector2, Vector3};

    #[test]
    fn one_by_one_is_a_division() {
        let y = solve(&Matrix1::new(3.0), &Vector1::new(1.0)).unwrap();
        assert_eq!(y[0], 1.0 / 3.0);
        assert!(solve(&Matrix1::new(0.0), &Vector1::new(1.0)).is_none());
        assert_eq!(smallest_singular_value(&Matrix1::new(-2.5)), 2.5);
    }

    #[test]
    fn solves_with_pivoting() {
        // The first pivot is zero without row exchange.
        let a = Matrix3::new(0.0, 2.0, 1.0, 1.0, 1.0, 0.0, 3.0, 0.0, 1.0);
        let b = Vector3::new(3.0, 2.0, 4.0);
        let y = solve(&a, &b).unwrap();
        // The exact solution is [1, 1, 1]; a few roundings of numbers of
        // size ≤ 4: 1e-15 is ~5 ulp of 1.
        assert!((y - Vector3::new(1.0, 1.0, 1.0)).amax() < 1e-15, "{y}");
        assert!(solve(&Matrix2::new(1.0, 2.0, 2.0, 4.0), &Vector2::new(1.0, 1.0)).is_none());
    }

    #[test]
    fn eigenvalues_and_singular_values_of_known_matrices() {
        // [[2, 1], [1, 2]] has eigenvalues 1 and 3.
        let e = symmetric_eigenvalues(&Matrix2::new(2.0, 1.0, 1.0, 2.0));
        assert!((e - Vector2::new(1.0, 3.0)).amax() < 1e-14, "{e}");
        // diag(3, −1, 2) rotated stays {−1, 2, 3}; here unrotated.
        let e = symmetric_eigenvalues(&Matrix3::new(3.0, 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 2.0));
        assert_eq!(e, Vector3::new(-1.0, 2.0, 3.0));
        // [[1, 1], [0, 1]]: singular values (√5 ∓ 1)/2.
        let s = smallest_singular_value(&Matrix2::new(1.0, 1.0, 0.0, 1.0));
        assert!((s - (5f64.sqrt() - 1.0) / 2.0).abs() < 1e-14, "{s}");
        // A singular matrix: the Gram matrix's smallest eigenvalue is found
        // to 1e-15 of its size 25 (the stopping rule), so its root is below
        // √(25e-15) ≈ 1.6e-7.
        assert!(smallest_singular_value(&Matrix2::new(1.0, 2.0, 2.0, 4.0)) < 1.6e-7);
    }
}
