//! The size of a sampling grid over a region's box, refused above a bound
//! instead of overflowing.

use crate::claims::design::error::DesignError;
use dobc_core::nalgebra::SVector;

/// The most points a sampling grid ([`check_region`](super::check_region), [`fit_weights`](super::fit_weights),
/// the W* fits of Theorem 2) may have: 10⁸, each an evaluation of the loop.
pub const MAX_GRID_POINTS: usize = 100_000_000;

/// per_axisᴺ, refused above [`MAX_GRID_POINTS`] (instead of overflowing).
pub fn grid_points(per_axis: usize, dims: usize) -> Result<usize, DesignError> {
    let too_large = DesignError::GridTooLarge {
        per_axis,
        dims,
        max: MAX_GRID_POINTS,
    };
    let d = u32::try_from(dims).map_err(|_| too_large.clone())?;
    match per_axis.checked_pow(d) {
        Some(n) if n <= MAX_GRID_POINTS => Ok(n),
        _ => Err(too_large),
    }
}

/// The `k`-th point of the grid of `per_axis` points per axis (≥ 2, ends
/// included) over the box [lower, upper], the first axis fastest.
pub(crate) fn grid_state<const N: usize>(
    lower: &SVector<f64, N>,
    upper: &SVector<f64, N>,
    per_axis: usize,
    k: usize,
) -> SVector<f64, N> {
    let mut idx = k;
    SVector::<f64, N>::from_fn(|i, _| {
        let j = idx % per_axis;
        idx /= per_axis;
        lower[i] + (upper[i] - lower[i]) * j as f64 / (per_axis - 1) as f64
    })
}
