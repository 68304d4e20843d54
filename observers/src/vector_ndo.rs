//! The nonlinear disturbance observer in vector form (method §4.1), with
//! the linear design function p(x) = L x.

use alloc::format;
use alloc::vec::Vec;
use dobc_core::multi_input::linalg::symmetric_eigenvalues;
use dobc_core::multi_input::{mat_mul, mat_vec};
use dobc_core::nalgebra::{DMatrix, SMatrix, SVector};
use dobc_core::{
    EvalError, MultiInputEstimate, MultiInputObserver, MultiInputTerms, ParameterError, Scalar, ToScalar, cast_matrix,
    finite_positive, require_finite, to_f64,
};

/// The NDO of eqs. (9)–(12) in matrix form (method §4.1), for d ∈ Rᴾ:
///
/// ```text
/// ż = −L G2(x) z − L (G2(x) p(x) + f(x) + G1(x) u),   d̂ = z + p(x),   p(x) = L x
/// ```
///
/// $$\dot z = -L G_2(x)\, z - L\big(G_2(x)\, p(x) + f(x) + G_1(x)\, u\big), \qquad \hat d = z + p(x), \qquad p(x) = L x$$
///
/// with the constant gain L = ∂p/∂x (P×N). For a constant d and the
/// nominal plant the error obeys d̃̇ = −L G2(x) d̃ (the matrix eq. 13). At
/// every evaluation the observer checks that the symmetric part of
/// Λ = L G2(x) is positive definite, the condition of the matrix
/// Theorem 1 (method §4.1; it implies −Λ Hurwitz): for P = 1 this is
/// λ > 0, refused as [`EvalError::ObserverGainNotPositive`] like the
/// scalar [`crate::Ndo`]; for P > 1 as
/// [`EvalError::ObserverGainNotPositiveDefinite`] with the smallest
/// eigenvalue of the symmetric part. [`VectorNdo::check_hurwitz`] is the
/// design check at a given state.
///
/// For P = 1 with L = [0, …, 0, k] the arithmetic is that of
/// [`crate::Ndo`] with [`crate::LinearGain::on_last_state`]: the same
/// values (the zero entries of L add ±0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VectorNdo<T: Scalar, const N: usize, const P: usize> {
    gain: SMatrix<T, P, N>,
}

impl<T: Scalar, const N: usize, const P: usize> VectorNdo<T, N, P> {
    /// The observer with p(x) = L x; every entry of `gain` finite (named
    /// `L[i][j]`).
    pub fn new(gain: SMatrix<T, P, N>) -> Result<Self, ParameterError> {
        for i in 0..P {
            for j in 0..N {
                require_finite(&format!("L[{i}][{j}]"), to_f64(gain[(i, j)]))?;
            }
        }
        Ok(Self { gain })
    }

    /// The gain L = ∂p/∂x.
    pub fn gain(&self) -> &SMatrix<T, P, N> {
        &self.gain
    }

    /// p(x) = L x.
    #[inline(always)]
    pub fn p(&self, x: &SVector<T, N>) -> SVector<T, P> {
        mat_vec(&self.gain, x)
    }

    /// Λ(x) = L G2(x), the matrix of the error dynamics d̃̇ = −Λ d̃.
    #[inline(always)]
    pub fn error_matrix<const M: usize>(&self, terms: &MultiInputTerms<T, N, M, P>) -> SMatrix<T, P, P> {
        mat_mul(&self.gain, &terms.g2)
    }

    /// The design check at one state: the eigenvalues of −L G2(x) (as
    /// (real, imaginary) pairs, from nalgebra's real Schur form), all with
    /// negative real part; else a [`ParameterError`] on `L` whose value is
    /// the largest real part and whose bound names x and every eigenvalue. Hurwitz is what d̃ → 0 needs; the matrix Theorem 1 needs
    /// the stronger condition checked at run time (the symmetric part of
    /// L G2 positive definite, method §4.1).
    pub fn check_hurwitz<const M: usize>(
        &self,
        x: &SVector<T, N>,
        terms: &MultiInputTerms<T, N, M, P>,
    ) -> Result<Vec<(f64, f64)>, ParameterError> {
        let lambda = self.error_matrix(terms);
        let xs: Vec<f64> = x.iter().map(|v| to_f64(*v)).collect();
        if let Some(bad) = lambda.iter().map(|v| to_f64(*v)).find(|v| !v.is_finite()) {
            return Err(ParameterError::new("L", bad, format!("L G2(x) finite at x = {xs:?}")));
        }
        let a = DMatrix::<f64>::from_fn(P, P, |i, j| -to_f64(lambda[(i, j)]));
        let eigenvalues: Vec<(f64, f64)> = a.complex_eigenvalues().iter().map(|c| (c.re, c.im)).collect();
        let largest = eigenvalues.iter().fold(f64::NEG_INFINITY, |acc, (re, _)| acc.max(*re));
        if largest < 0.0 {
            Ok(eigenvalues)
        } else {
            Err(ParameterError::new(
                "L",
                largest,
                format!(
                    "such that -L G2(x) is Hurwitz (every eigenvalue's real part < 0) at x = {xs:?}; its eigenvalues (re, im) are {eigenvalues:?}"
                ),
            ))
        }
    }

    /// Λ = L G2(x), refused unless its symmetric part is positive definite.
    #[inline(always)]
    fn checked_error_matrix<const M: usize>(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &MultiInputTerms<T, N, M, P>,
    ) -> Result<SMatrix<T, P, P>, EvalError> {
        let lambda = self.error_matrix(terms);
        if P == 1 {
            if !finite_positive(lambda[(0, 0)]) {
                return Err(EvalError::observer_gain_not_positive(t, x, lambda[(0, 0)]));
            }
        } else {
            let symmetric = (lambda + lambda.transpose()) * dobc_core::lit::<T>(0.5);
            let smallest = symmetric_eigenvalues(&symmetric)[0];
            if !finite_positive(smallest) {
                return Err(EvalError::observer_gain_not_positive_definite(t, x, smallest));
            }
        }
        Ok(lambda)
    }
}

impl<T: Scalar, const N: usize, const M: usize, const P: usize> MultiInputObserver<T, N, M, P> for VectorNdo<T, N, P> {
    type State = SVector<T, P>;

    /// z(0) = d̂(0) − p(x(0)).
    fn initial_state(&self, x0: &SVector<T, N>, d_hat0: &SVector<T, P>) -> SVector<T, P> {
        d_hat0 - self.p(x0)
    }

    #[inline]
    fn estimate(
        &self,
        t: T,
        x: &SVector<T, N>,
        terms: &MultiInputTerms<T, N, M, P>,
        z: &SVector<T, P>,
    ) -> Result<Option<MultiInputEstimate<T, P>>, EvalError> {
        let lambda = self.checked_error_matrix(t, x, terms)?;
        Ok(Some(MultiInputEstimate {
            d_hat: z + self.p(x),
            error_gain: Some(lambda),
        }))
    }

    /// ż = (−Λ) z − L w with w = (G2 p + f) + G1 u, each in the order of
    /// the scalar NDO's (−λ) z − l (g2 p + f + g1 u).
    #[inline]
    fn derivative(
        &self,
        _t: T,
        x: &SVector<T, N>,
        terms: &MultiInputTerms<T, N, M, P>,
        z: &SVector<T, P>,
        u: &SVector<T, M>,
    ) -> Result<SVector<T, P>, EvalError> {
        let lambda = self.error_matrix(terms);
        let p = self.p(x);
        let w = terms.g2_times(&p) + terms.f + terms.g1_times(u);
        Ok(mat_vec(&(-lambda), z) - mat_vec(&self.gain, &w))
    }
}

impl<T: Scalar, const N: usize, const P: usize> ToScalar for VectorNdo<T, N, P> {
    type With<U: Scalar> = VectorNdo<U, N, P>;
    fn to_scalar<U: Scalar>(&self) -> Result<VectorNdo<U, N, P>, ParameterError> {
        VectorNdo::new(cast_matrix(&self.gain))
    }
}
