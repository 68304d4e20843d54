//! The small linear algebra of the multi-input layer (method §4.1) at
//! random matrices, against nalgebra's own decompositions at fixed sizes.

#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::multi_input::linalg::{smallest_singular_value, solve, symmetric_eigenvalues};
use dobc_core::nalgebra::{Matrix3, Vector3};
use proptest::prelude::*;

fn matrix3() -> impl Strategy<Value = Matrix3<f64>> {
    proptest::array::uniform9(-2.0f64..2.0).prop_map(|a| Matrix3::from_row_slice(&a))
}

proptest! {
    /// A y = b to the rounding of elimination: partial pivoting is
    /// backward stable, |A y − b| ≲ n ε g ‖A‖ ‖y‖ ≤ n ε g (‖A‖/σ_min) ‖b‖
    /// with n ε = 6.7e-16 and the growth factor g (≤ 4 for n = 3), so
    /// 1e-12 · (‖A‖/σ_min) · (1 + |b|) leaves a margin of over 300.
    #[test]
    fn solve_leaves_a_small_residual(a in matrix3(), b in proptest::array::uniform3(-2.0f64..2.0)) {
        let b = Vector3::from(b);
        let smallest = a.svd(false, false).singular_values.min();
        prop_assume!(smallest > 1e-3);
        let y = solve(&a, &b).unwrap();
        let condition = a.norm() / smallest;
        prop_assert!((a * y - b).amax() < 1e-12 * condition * (1.0 + b.amax()), "{}", a * y - b);
    }

    /// The Jacobi eigenvalues of a symmetric matrix are nalgebra's
    /// (`SymmetricEigen`), ascending, to 1e-13 of the matrix's size: the
    /// iteration stops at 1e-15 of it, and the eigenvalues move by at most
    /// the off-diagonal left (Weyl's inequality), times n = 3.
    #[test]
    fn symmetric_eigenvalues_are_nalgebra_s(a in matrix3()) {
        let s = (a + a.transpose()) * 0.5;
        let mine = symmetric_eigenvalues(&s);
        let mut theirs: Vec<f64> = s.symmetric_eigenvalues().iter().copied().collect();
        theirs.sort_by(f64::total_cmp);
        let size = s.amax().max(1e-300);
        for (m, t) in mine.iter().zip(&theirs) {
            prop_assert!((m - t).abs() < 1e-13 * size, "{} vs {:?}", mine, theirs);
        }
        prop_assert!(mine[0] <= mine[1] && mine[1] <= mine[2]);
    }

    /// The smallest singular value is nalgebra's SVD's, to 1e-7 absolute:
    /// it is the root of the Gram matrix's smallest eigenvalue, found to
    /// 1e-15 of the Gram matrix's size (≤ 36 here), so to √(36e-15) ≈ 2e-7
    /// near zero and far better away from it.
    #[test]
    fn smallest_singular_value_is_the_svd_s(a in matrix3()) {
        let theirs = a.svd(false, false).singular_values.min();
        prop_assert!((smallest_singular_value(&a) - theirs).abs() < 2e-7, "{} vs {}", smallest_singular_value(&a), theirs);
    }
}
