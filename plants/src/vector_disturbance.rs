//! Disturbances d(t, x) ∈ Rᴾ of the multi-input class
//! ([method §4.1](dobc_core::method#41-multi-input-systems)).

use crate::ZeroDisturbance;
use alloc::format;
use dobc_core::nalgebra::SVector;
use dobc_core::{MultiInputDisturbance, ParameterError, Scalar, ToScalar, cast_matrix, require_finite, to_f64};

/// d ≡ 0 on every channel.
impl<T: Scalar, const N: usize, const P: usize> MultiInputDisturbance<T, N, P> for ZeroDisturbance {
    #[inline]
    fn value(&self, _t: T, _x: &SVector<T, N>) -> SVector<T, P> {
        SVector::zeros()
    }
    #[inline]
    fn time_only(&self, _t: T) -> Option<SVector<T, P>> {
        Some(SVector::zeros())
    }
}

/// d = d0 ∈ Rᴾ, constant (the case of the matrix Theorem 1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantVectorDisturbance<T: Scalar, const P: usize>(SVector<T, P>);

impl<T: Scalar, const P: usize> ConstantVectorDisturbance<T, P> {
    /// d = `value`, every component finite (named `d[k]`).
    pub fn new(value: SVector<T, P>) -> Result<Self, ParameterError> {
        for (k, v) in value.iter().enumerate() {
            require_finite(&format!("d[{k}]"), to_f64(*v))?;
        }
        Ok(Self(value))
    }
}

impl<T: Scalar, const N: usize, const P: usize> MultiInputDisturbance<T, N, P> for ConstantVectorDisturbance<T, P> {
    #[inline]
    fn value(&self, _t: T, _x: &SVector<T, N>) -> SVector<T, P> {
        self.0
    }
    #[inline]
    fn time_only(&self, _t: T) -> Option<SVector<T, P>> {
        Some(self.0)
    }
}

impl<T: Scalar, const P: usize> ToScalar for ConstantVectorDisturbance<T, P> {
    type With<U: Scalar> = ConstantVectorDisturbance<U, P>;
    fn to_scalar<U: Scalar>(&self) -> Result<ConstantVectorDisturbance<U, P>, ParameterError> {
        ConstantVectorDisturbance::new(cast_matrix(&self.0))
    }
}

/// A user's d(t, x) ∈ Rᴾ as a closure (evaluated at every stage).
#[derive(Debug, Clone, Copy)]
pub struct FnVectorDisturbance<F>(pub F);

impl<T: Scalar, const N: usize, const P: usize, F: Fn(T, &SVector<T, N>) -> SVector<T, P>>
    MultiInputDisturbance<T, N, P> for FnVectorDisturbance<F>
{
    #[inline]
    fn value(&self, t: T, x: &SVector<T, N>) -> SVector<T, P> {
        (self.0)(t, x)
    }
}
