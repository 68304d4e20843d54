//! The Routh–Hurwitz test for the sliding-surface polynomial ([method §2](crate::method#2-sliding-surfaces)).

use alloc::vec::Vec;
use thiserror::Error;

/// Why a polynomial is not Hurwitz.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum HurwitzError {
    /// A coefficient is not finite, or the leading one is not > 0.
    #[error("coefficient {index} (descending powers) = {value} must be finite, and the leading one > 0")]
    BadCoefficient {
        /// Index in the descending-power list.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A first-column entry of the Routh table is not strictly positive and
    /// finite: at least one root has a non-negative real part, or the table
    /// overflowed (a NaN or infinite entry), so the test cannot say.
    #[error(
        "Routh table row {row} has first-column entry {value:e}, not finite and > 0: the polynomial is not (shown to be) Hurwitz"
    )]
    RouthSignChange {
        /// Row of the table (0 is the leading row).
        row: usize,
        /// The first-column entry.
        value: f64,
    },
}

/// Checks that the polynomial `a[0] s^m + a[1] s^(m−1) + … + a[m]` has all
/// its roots in the open left half-plane, with a Routh table.
///
/// The table is exact in exact arithmetic and needs no iteration, unlike an
/// eigenvalue solver on the companion matrix. A zero first-column entry
/// (a root on the imaginary axis, or a symmetric root pair) is reported as
/// not Hurwitz. A constant (m = 0) with a positive value is Hurwitz.
pub fn routh_hurwitz(a: &[f64]) -> Result<(), HurwitzError> {
    for (index, &value) in a.iter().enumerate() {
        if !value.is_finite() || (index == 0 && value <= 0.0) {
            return Err(HurwitzError::BadCoefficient { index, value });
        }
    }
    if a.len() <= 1 {
        return Ok(());
    }
    let width = a.len().div_ceil(2);
    let mut upper: Vec<f64> = (0..width).map(|j| a.get(2 * j).copied().unwrap_or(0.0)).collect();
    let mut lower: Vec<f64> = (0..width).map(|j| a.get(2 * j + 1).copied().unwrap_or(0.0)).collect();
    // Row 0 is a[0] > 0 (checked above). Rows 1..=m must keep its sign.
    for row in 1..a.len() {
        let pivot = lower[0];
        // `!(pivot > 0.0)` also catches a NaN pivot (from 0·∞ or ∞ − ∞ when
        // the table overflows), which `pivot <= 0.0` would let pass; an
        // infinite pivot is refused too.
        if !(pivot > 0.0 && pivot.is_finite()) {
            return Err(HurwitzError::RouthSignChange { row, value: pivot });
        }
        let next: Vec<f64> = (0..width)
            .map(|j| {
                let up = upper.get(j + 1).copied().unwrap_or(0.0);
                let lo = lower.get(j + 1).copied().unwrap_or(0.0);
                (pivot * up - upper[0] * lo) / pivot
            })
            .collect();
        upper = lower;
        lower = next;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stable_polynomials_pass() {
        routh_hurwitz(&[1.0]).unwrap();
        routh_hurwitz(&[1.0, 1.0]).unwrap();
        routh_hurwitz(&[1.0, 3.0, 3.0, 1.0]).unwrap(); // (s+1)^3
        routh_hurwitz(&[1.0, 2.0, 3.0, 4.0, 1.0]).unwrap(); // by hand: first column 1, 2, 1, 2, 1
    }

    #[test]
    fn unstable_polynomials_fail() {
        // s^3 + s^2 + s + 2: a1 a2 = 1 < a0 a3 = 2.
        assert!(matches!(
            routh_hurwitz(&[1.0, 1.0, 1.0, 2.0]),
            Err(HurwitzError::RouthSignChange { .. })
        ));
        // s - 1
        assert!(routh_hurwitz(&[1.0, -1.0]).is_err());
        // s^2 + 1: roots on the imaginary axis.
        assert!(routh_hurwitz(&[1.0, 0.0, 1.0]).is_err());
        // leading coefficient must be positive
        assert!(matches!(
            routh_hurwitz(&[-1.0, 1.0]),
            Err(HurwitzError::BadCoefficient { index: 0, .. })
        ));
        assert!(routh_hurwitz(&[1.0, f64::NAN]).is_err());
    }

    #[test]
    fn an_overflowing_table_is_not_hurwitz() {
        // Finite coefficients whose table overflows: the first column of
        // s^3 + 1e300 s^2 + 1e300 s + 1 runs 1e300, inf, NaN, and that of the
        // quartic 1, 1e300, inf, NaN; both passed the `pivot <= 0` test.
        for a in [&[1.0, 1e300, 1e300, 1.0][..], &[1.0, 1.0, 1e300, 1e200, 1.0][..]] {
            assert!(routh_hurwitz(a).is_err(), "{a:?}");
        }
    }
}
