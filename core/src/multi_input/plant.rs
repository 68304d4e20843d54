//! The nominal multi-input plant (method §4.1).

use super::MultiInputTerms;
use crate::Scalar;
use nalgebra::SVector;

/// A nominal multi-input plant model ẋ = f(x) + G1(x) u + G2(x) d with
/// N states, M inputs and P disturbance channels (method §4.1): what a
/// multi-input observer and controller know. The simulated truth
/// ([`crate::MultiInputTruth`]) adds Δf, Δu and d on top.
///
/// A single-input [`crate::Plant`] is the M = P = 1 case through
/// [`crate::SingleInput`].
pub trait MultiInputPlant<T: Scalar, const N: usize, const M: usize, const P: usize> {
    /// f(x), G1(x) and G2(x) at `x`, evaluated together (they often share
    /// work: the two-link arm's G1 = G2 = [0; H(q)⁻¹]).
    fn terms(&self, x: &SVector<T, N>) -> MultiInputTerms<T, N, M, P>;
}

impl<T: Scalar, const N: usize, const M: usize, const P: usize, Q: MultiInputPlant<T, N, M, P> + ?Sized>
    MultiInputPlant<T, N, M, P> for &Q
{
    #[inline]
    fn terms(&self, x: &SVector<T, N>) -> MultiInputTerms<T, N, M, P> {
        (**self).terms(x)
    }
}
