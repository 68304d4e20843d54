//! "No observer": d̂ ≡ 0.

use dobc_core::nalgebra::SVector;
use dobc_core::{
    DisturbanceObserver, Estimate, EvalError, MultiInputEstimate, MultiInputObserver, MultiInputTerms, Scalar,
    VectorFields,
};

/// No disturbance observer: the controller gets no estimate, so eq. (14)
/// runs with d̂ ≡ 0 and without its κ term (the "without observer" curve of
/// the paper's Figure 1). It has no state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NoObserver;

impl<T: Scalar, const N: usize> DisturbanceObserver<T, N> for NoObserver {
    type State = ();

    fn initial_state(&self, _x0: &SVector<T, N>, _d_hat0: T) {}

    #[inline]
    fn estimate<F: VectorFields<T, N>>(
        &self,
        _t: T,
        _x: &SVector<T, N>,
        _terms: &F,
        _state: &(),
    ) -> Result<Option<Estimate<T>>, EvalError> {
        Ok(None)
    }

    #[inline]
    fn derivative<F: VectorFields<T, N>>(
        &self,
        _t: T,
        _x: &SVector<T, N>,
        _terms: &F,
        _state: &(),
        _u: T,
    ) -> Result<(), EvalError> {
        Ok(())
    }
}

impl dobc_core::ToScalar for NoObserver {
    type With<U: Scalar> = NoObserver;
    fn to_scalar<U: Scalar>(&self) -> Result<NoObserver, dobc_core::ParameterError> {
        Ok(NoObserver)
    }
}

/// No observer for a multi-input loop (method §4.1): no estimate, so the
/// multi-input SMC runs with d̂ ≡ 0 and without its κ term.
impl<T: Scalar, const N: usize, const M: usize, const P: usize> MultiInputObserver<T, N, M, P> for NoObserver {
    type State = ();

    fn initial_state(&self, _x0: &SVector<T, N>, _d_hat0: &SVector<T, P>) {}

    #[inline]
    fn estimate(
        &self,
        _t: T,
        _x: &SVector<T, N>,
        _terms: &MultiInputTerms<T, N, M, P>,
        _state: &(),
    ) -> Result<Option<MultiInputEstimate<T, P>>, EvalError> {
        Ok(None)
    }

    #[inline]
    fn derivative(
        &self,
        _t: T,
        _x: &SVector<T, N>,
        _terms: &MultiInputTerms<T, N, M, P>,
        _state: &(),
        _u: &SVector<T, M>,
    ) -> Result<(), EvalError> {
        Ok(())
    }
}
