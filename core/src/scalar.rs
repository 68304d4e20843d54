//! The one scalar bound used throughout dobc.

use alloc::vec::Vec;
use nalgebra::RealField;

/// The scalar type of every dobc computation: `f32`, `f64`, or any other
/// `nalgebra::RealField + Copy` type (for example a dual number, so that the
/// same generic code yields exact directional derivatives).
///
/// Declared once, with a blanket implementation, in the manner of argmin's
/// `ArgminFloat`: downstream code writes `T: Scalar` and nothing else.
pub trait Scalar: RealField + Copy {}

impl<T: RealField + Copy> Scalar for T {}

/// Converts an `f64` literal or parameter into the scalar type `T`.
///
/// This is `nalgebra::convert`, named for what it does here.
#[inline]
pub fn lit<T: Scalar>(value: f64) -> T {
    nalgebra::convert(value)
}

/// Converts a scalar to `f64` for reporting (error messages, records).
///
/// For types that carry more than a value (dual numbers) this is the value
/// part; a type without an `f64` image reports NaN.
#[inline]
pub fn to_f64<T: Scalar>(value: T) -> f64 {
    value.to_subset().unwrap_or(f64::NAN)
}

/// Converts a vector to `f64` values for reporting.
pub fn vec_to_f64<T: Scalar, const N: usize>(x: &nalgebra::SVector<T, N>) -> Vec<f64> {
    x.iter().map(|v| to_f64(*v)).collect()
}

/// aᵀb summed from the first product, with no leading `0 +` (which the
/// compiler must keep, since `0 + (−0) = +0`); the same value as
/// nalgebra's `dot` up to the sign of an exact zero. Zero for N = 0.
#[inline(always)]
pub fn dot<T: Scalar, const N: usize>(a: &nalgebra::SVector<T, N>, b: &nalgebra::SVector<T, N>) -> T {
    if N == 0 {
        return T::zero();
    }
    let mut acc = a[0] * b[0];
    for i in 1..N {
        acc += a[i] * b[i];
    }
    acc
}

/// True when `v` is finite and `v >= lo`, in two comparisons (a NaN fails
/// both): the per-stage form of `v.is_finite() && v >= lo`, which compilers
/// tend to lower to a longer sequence of integer tests on the bits.
#[inline(always)]
pub fn finite_at_least<T: Scalar>(v: T, lo: T) -> bool {
    match T::max_value() {
        Some(max) => v >= lo && v <= max,
        None => v.is_finite() && v >= lo,
    }
}

/// True when `v` is finite and `v > 0`, in two comparisons (a NaN fails
/// both); see [`finite_at_least`].
#[inline(always)]
pub fn finite_positive<T: Scalar>(v: T) -> bool {
    match T::max_value() {
        Some(max) => v > T::zero() && v <= max,
        None => v.is_finite() && v > T::zero(),
    }
}
