//! "No observer": d̂ ≡ 0.

use dobc_core::nalgebra::SVector;
use dobc_core::{AffineTerms, DisturbanceObserver, Estimate, EvalError, Scalar};

/// No disturbance observer: the controller gets no estimate, so eq. (14)
/// runs with d̂ ≡ 0 and without its κ term (the "without observer" curve of
/// the paper's Figure 1). It has no state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NoObserver;

impl<T: Scalar, const N: usize> DisturbanceObserver<T, N> for NoObserver {
    type State = ();

    fn initial_state(&self, _x0: &SVector<T, N>, _d_hat0: T) {}

    #[inline]
    fn estimate(
        &self,
        _t: T,
        _x: &SVector<T, N>,
        _terms: &AffineTerms<T, N>,
        _state: &(),
    ) -> Result<Option<Estimate<T>>, EvalError> {
        Ok(None)
    }

    #[inline]
    fn derivative(&self, _t: T, _x: &SVector<T, N>, _terms: &AffineTerms<T, N>, _state: &(), _u: T) {}
}
