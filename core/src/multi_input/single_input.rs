//! The m = p = 1 specialisation: a single-input component seen as a
//! multi-input one (method §4.1).

use super::{MultiInputDisturbance, MultiInputPlant, MultiInputTerms, MultiInputUncertainty};
use crate::{Disturbance, InputUncertainty, ParameterError, Plant, Scalar, ToScalar, VectorFields};
use nalgebra::{SMatrix, SVector, Vector1};

/// A single-input [`Plant`], [`Disturbance`] or [`InputUncertainty`] as
/// the M = P = 1 case of the multi-input class: G1 and G2 are the plant's
/// g1 and g2 as N×1 matrices, d and Δu one-component vectors. The values
/// are the single-input ones, unchanged (the fields are copied, not
/// recomputed), so the multi-input loop of a single-input design computes
/// what the single-input loop computes (method §4.1 says to which bit).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct SingleInput<X>(pub X);

impl<T: Scalar, const N: usize, X: Plant<T, N>> MultiInputPlant<T, N, 1, 1> for SingleInput<X> {
    #[inline(always)]
    fn terms(&self, x: &SVector<T, N>) -> MultiInputTerms<T, N, 1, 1> {
        let terms = self.0.terms(x);
        MultiInputTerms {
            f: terms.f(),
            g1: SMatrix::from_column_slice(terms.g1().as_slice()),
            g2: SMatrix::from_column_slice(terms.g2().as_slice()),
        }
    }
}

impl<T: Scalar, const N: usize, X: Disturbance<T, N>> MultiInputDisturbance<T, N, 1> for SingleInput<X> {
    #[inline(always)]
    fn value(&self, t: T, x: &SVector<T, N>) -> Vector1<T> {
        Vector1::new(self.0.value(t, x))
    }
    #[inline(always)]
    fn time_only(&self, t: T) -> Option<Vector1<T>> {
        self.0.time_only(t).map(Vector1::new)
    }
}

impl<T: Scalar, const N: usize, X: InputUncertainty<T, N>> MultiInputUncertainty<T, N, 1> for SingleInput<X> {
    #[inline(always)]
    fn value(&self, t: T, x: &SVector<T, N>) -> Vector1<T> {
        Vector1::new(self.0.value(t, x))
    }
    #[inline(always)]
    fn is_zero(&self) -> bool {
        self.0.is_zero()
    }
}

impl<X: ToScalar> ToScalar for SingleInput<X> {
    type With<U: Scalar> = SingleInput<X::With<U>>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        Ok(SingleInput(self.0.to_scalar()?))
    }
}
