//! The vector fields of the multi-input system class (method §4.1).

use crate::Scalar;
use nalgebra::{SMatrix, SVector};

/// The nominal fields of the multi-input control-affine model at one
/// state (method §4.1):
///
/// ```text
/// ẋ = f(x) + G1(x) u + G2(x) d,   u ∈ Rᴹ, d ∈ Rᴾ, G1: N×M, G2: N×P
/// ```
///
/// $$\dot x = f(x) + G_1(x)\,u + G_2(x)\,d$$
///
/// Every product below is summed from its first term (no leading `0 +`),
/// so that for M = P = 1 each value equals the single-input
/// [`crate::VectorFields`] method it generalises.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputTerms<T: Scalar, const N: usize, const M: usize, const P: usize> {
    /// The drift f(x).
    pub f: SVector<T, N>,
    /// The input matrix G1(x), N×M.
    pub g1: SMatrix<T, N, M>,
    /// The disturbance matrix G2(x), N×P.
    pub g2: SMatrix<T, N, P>,
}

impl<T: Scalar, const N: usize, const M: usize, const P: usize> MultiInputTerms<T, N, M, P> {
    /// G1 u, each row Σⱼ G1ᵢⱼ uⱼ from j = 0.
    #[inline(always)]
    pub fn g1_times(&self, u: &SVector<T, M>) -> SVector<T, N> {
        mat_vec(&self.g1, u)
    }

    /// G2 d, each row Σₖ G2ᵢₖ dₖ from k = 0.
    #[inline(always)]
    pub fn g2_times(&self, d: &SVector<T, P>) -> SVector<T, N> {
        mat_vec(&self.g2, d)
    }

    /// The field f + G1 u + G2 d, componentwise (fᵢ + (G1 u)ᵢ) + (G2 d)ᵢ
    /// (the order of [`crate::VectorFields::field`]).
    #[inline(always)]
    pub fn field(&self, u: &SVector<T, M>, d: &SVector<T, P>) -> SVector<T, N> {
        self.f + self.g1_times(u) + self.g2_times(d)
    }

    /// The field with an addition to the drift,
    /// ((fᵢ + extraᵢ) + (G1 u)ᵢ) + (G2 d)ᵢ: with `extra` = Δf(x) and u + Δu
    /// in place of u the true ẋ (eq. 20 in matrix form).
    #[inline(always)]
    pub fn field_with(&self, extra: &SVector<T, N>, u: &SVector<T, M>, d: &SVector<T, P>) -> SVector<T, N> {
        self.f + extra + self.g1_times(u) + self.g2_times(d)
    }

    /// True when f, G1 and G2 are all finite.
    #[inline]
    pub fn is_finite(&self) -> bool {
        self.f
            .iter()
            .chain(self.g1.iter())
            .chain(self.g2.iter())
            .all(|v| v.is_finite())
    }
}

/// A v for any R×C matrix a: each row Σⱼ aᵢⱼ vⱼ summed from j = 0, with no
/// leading `0 +` (so a 1-column product is one multiplication). Zero when
/// C = 0.
#[inline(always)]
pub fn mat_vec<T: Scalar, const R: usize, const C: usize>(a: &SMatrix<T, R, C>, v: &SVector<T, C>) -> SVector<T, R> {
    SVector::from_fn(|i, _| {
        if C == 0 {
            return T::zero();
        }
        let mut acc = a[(i, 0)] * v[0];
        for j in 1..C {
            acc += a[(i, j)] * v[j];
        }
        acc
    })
}

/// A B for an R×K and a K×C matrix, each entry summed from its first
/// product as [`mat_vec`] does.
#[inline(always)]
pub fn mat_mul<T: Scalar, const R: usize, const K: usize, const C: usize>(
    a: &SMatrix<T, R, K>,
    b: &SMatrix<T, K, C>,
) -> SMatrix<T, R, C> {
    SMatrix::from_fn(|i, j| {
        if K == 0 {
            return T::zero();
        }
        let mut acc = a[(i, 0)] * b[(0, j)];
        for k in 1..K {
            acc += a[(i, k)] * b[(k, j)];
        }
        acc
    })
}
