//! Where the K Gaussian nodes sit and how wide they are.

use alloc::format;
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{ParameterError, Scalar, lit, require_finite, require_positive, to_f64};

/// K Gaussian nodes over an `IN`-dimensional input: centres cᵢ ∈ R^IN (the
/// columns of a matrix) and widths bᵢ > 0, as in eq. (22),
/// φᵢ(x) = exp(−‖x − cᵢ‖² / bᵢ²).
///
/// Every centre coordinate must be finite and every width finite and > 0
/// (with b² finite and > 0);
/// the constructors name the offending parameter (`centres[i][j]`,
/// `widths[i]`, `width`, …).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RbfLayout<T: Scalar, const IN: usize, const K: usize> {
    centres: SMatrix<T, IN, K>,
    widths: SVector<T, K>,
}

impl<T: Scalar, const IN: usize, const K: usize> RbfLayout<T, IN, K> {
    /// Nodes with the given centres (column i is cᵢ) and widths.
    pub fn new(centres: SMatrix<T, IN, K>, widths: SVector<T, K>) -> Result<Self, ParameterError> {
        if K == 0 {
            return Err(ParameterError::new("K", 0.0, ">= 1 node"));
        }
        for i in 0..K {
            for j in 0..IN {
                require_finite(&format!("centres[{i}][{j}]"), to_f64(centres[(j, i)]))?;
            }
            require_width(&format!("widths[{i}]"), to_f64(widths[i]))?;
        }
        Ok(Self { centres, widths })
    }

    /// Nodes on the diagonal: cᵢ = (aᵢ, …, aᵢ) with
    /// aᵢ = from + (to − from)·i/(K − 1), i = 0 … K−1, all of width `width`.
    ///
    /// [method §7](dobc_core::method#7-canonical-scenarios)'s canonical design is `diagonal(-1.0, 1.0, 1.0)` with K = 10:
    /// aᵢ = −1 + 2i/9.
    pub fn diagonal(from: T, to: T, width: T) -> Result<Self, ParameterError> {
        require_finite("from", to_f64(from))?;
        require_finite("to", to_f64(to))?;
        require_width("width", to_f64(width))?;
        let a = |i: usize| {
            if K == 1 {
                from
            } else {
                from + (to - from) * lit::<T>(i as f64) / lit::<T>((K - 1) as f64)
            }
        };
        Self::new(SMatrix::from_fn(|_, i| a(i)), SVector::repeat(width))
    }

    /// Nodes on a regular grid over the box [lower, upper] with `per_axis`
    /// points along each axis (so K must equal per_axisᴵᴺ), all of width
    /// `width`. The first axis varies fastest; along axis j the points are
    /// lowerⱼ + (upperⱼ − lowerⱼ)·m/(per_axis − 1).
    pub fn grid(
        lower: SVector<T, IN>,
        upper: SVector<T, IN>,
        per_axis: usize,
        width: T,
    ) -> Result<Self, ParameterError> {
        let count = u32::try_from(IN)
            .ok()
            .and_then(|d| per_axis.checked_pow(d))
            .unwrap_or(usize::MAX);
        if per_axis == 0 || count != K {
            return Err(ParameterError::new(
                "per_axis",
                per_axis as f64,
                format!("such that per_axis^{IN} = K = {K}"),
            ));
        }
        for j in 0..IN {
            require_finite(&format!("lower[{j}]"), to_f64(lower[j]))?;
            require_finite(&format!("upper[{j}]"), to_f64(upper[j]))?;
        }
        require_width("width", to_f64(width))?;
        let centres = SMatrix::from_fn(|j, i| {
            let m = (i / per_axis.pow(j as u32)) % per_axis;
            if per_axis == 1 {
                lower[j]
            } else {
                lower[j] + (upper[j] - lower[j]) * lit::<T>(m as f64) / lit::<T>((per_axis - 1) as f64)
            }
        });
        Self::new(centres, SVector::repeat(width))
    }

    /// The centres, column i being cᵢ.
    pub fn centres(&self) -> &SMatrix<T, IN, K> {
        &self.centres
    }

    /// The widths bᵢ.
    pub fn widths(&self) -> &SVector<T, K> {
        &self.widths
    }

    /// The exponents ‖x − cᵢ‖² / bᵢ² of the K Gaussians at x.
    #[inline]
    pub(crate) fn exponents(&self, x: &SVector<T, IN>) -> SVector<T, K> {
        SVector::from_fn(|i, _| {
            let mut d2 = T::zero();
            for j in 0..IN {
                let e = x[j] - self.centres[(j, i)];
                d2 += e * e;
            }
            let b = self.widths[i];
            let q = d2 / (b * b);
            // A point so far from cᵢ that ‖x − cᵢ‖²/bᵢ² overflows is held at
            // f64::MAX (its Gaussian is 0 either way), so that the
            // normalised basis, which subtracts the smallest exponent,
            // never computes ∞ − ∞. NaN (a NaN state) passes through.
            if q > lit::<T>(f64::MAX) { lit(f64::MAX) } else { q }
        })
    }
}

/// A width b must be finite and > 0 with b² still a positive finite number
/// (about 1.5e-154 ≤ b ≤ 1.3e154): the Gaussians divide by b², and b² = 0
/// would make exp(−0/0) NaN at the centre.
fn require_width(name: &str, b: f64) -> Result<(), ParameterError> {
    require_positive(name, b)?;
    let b2 = b * b;
    if b2 > 0.0 && b2.is_finite() {
        Ok(())
    } else {
        Err(ParameterError::new(
            name,
            b,
            "such that b^2 is finite and > 0 (1.5e-154 <= b <= 1.3e154)",
        ))
    }
}

impl<T: Scalar, const IN: usize, const K: usize> dobc_core::ToScalar for RbfLayout<T, IN, K> {
    type With<U: Scalar> = RbfLayout<U, IN, K>;
    fn to_scalar<U: Scalar>(&self) -> Result<RbfLayout<U, IN, K>, ParameterError> {
        RbfLayout::new(
            dobc_core::cast_matrix(&self.centres),
            dobc_core::cast_matrix(&self.widths),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dobc_core::nalgebra::Vector2;

    #[test]
    fn diagonal_is_the_papers_placement() {
        let l = RbfLayout::<f64, 2, 10>::diagonal(-1.0, 1.0, 1.0).unwrap();
        for i in 0..10 {
            let a = -1.0 + 2.0 * i as f64 / 9.0;
            assert_eq!(l.centres()[(0, i)], a);
            assert_eq!(l.centres()[(1, i)], a);
            assert_eq!(l.widths()[i], 1.0);
        }
        assert_eq!(l.centres()[(0, 9)], 1.0);
    }

    #[test]
    fn grid_covers_the_box() {
        let l = RbfLayout::<f64, 2, 9>::grid(Vector2::new(-1.0, 0.0), Vector2::new(1.0, 4.0), 3, 0.5).unwrap();
        assert_eq!(l.centres().column(0), Vector2::new(-1.0, 0.0));
        assert_eq!(l.centres().column(1), Vector2::new(0.0, 0.0));
        assert_eq!(l.centres().column(3), Vector2::new(-1.0, 2.0));
        assert_eq!(l.centres().column(8), Vector2::new(1.0, 4.0));
        let e = RbfLayout::<f64, 2, 10>::grid(Vector2::zeros(), Vector2::repeat(1.0), 3, 1.0).unwrap_err();
        assert_eq!(e.name, "per_axis");
    }

    #[test]
    fn bad_parameters_are_named() {
        let e = RbfLayout::<f64, 2, 10>::diagonal(-1.0, 1.0, 0.0).unwrap_err();
        assert_eq!(e.name, "width");
        let mut w = SVector::<f64, 3>::repeat(1.0);
        w[2] = -0.1;
        let e = RbfLayout::<f64, 1, 3>::new(SMatrix::zeros(), w).unwrap_err();
        assert_eq!(e.name, "widths[2]");
        let mut c = SMatrix::<f64, 2, 3>::zeros();
        c[(1, 0)] = f64::NAN;
        let e = RbfLayout::<f64, 2, 3>::new(c, SVector::repeat(1.0)).unwrap_err();
        assert_eq!(e.name, "centres[0][1]");
    }
}
