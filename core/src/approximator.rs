//! The function-approximator interface of Theorem 2 (eq. 22).

use crate::Scalar;
use nalgebra::{SMatrix, SVector};

/// A linearly parametrised approximator: a fixed basis φ(x) ∈ R^K over an
/// input x ∈ R^IN, whose output is Ŵᵀφ(x) for a weight matrix Ŵ ∈ R^{K×OUT}.
///
/// Eq. (22): Δf̂(x) = Ŵᵀφ(x), with Ŵ ∈ R^{N×n} learnt by the adaptive law
/// (26). The approximator holds only the basis (centres, widths); the weights
/// are adaptive state integrated with the plant, so one approximator serves
/// any number of outputs and never changes during a run.
///
/// Implementations: a Gaussian RBF network and normalised Gaussian (fuzzy)
/// basis functions in `dobc-approximators`; the consumer is the eq. (25)
/// controller in `dobc-controllers`, generic over this trait.
pub trait Approximator<T: Scalar, const IN: usize, const K: usize> {
    /// The basis vector φ(x) = [φ1(x), …, φK(x)]ᵀ.
    fn features(&self, x: &SVector<T, IN>) -> SVector<T, K>;

    /// The output Ŵᵀφ(x) (eq. 22).
    #[inline]
    fn output<const OUT: usize>(&self, weights: &SMatrix<T, K, OUT>, x: &SVector<T, IN>) -> SVector<T, OUT> {
        weights.tr_mul(&self.features(x))
    }
}

impl<T: Scalar, const IN: usize, const K: usize, A: Approximator<T, IN, K> + ?Sized> Approximator<T, IN, K> for &A {
    #[inline]
    fn features(&self, x: &SVector<T, IN>) -> SVector<T, K> {
        (**self).features(x)
    }
}
