//! The nominal, control-affine plant model of SPEC §1.

use crate::Scalar;
use nalgebra::SVector;

/// The three vector fields of the control-affine model (1) at one state:
/// `ẋ = f(x) + g1(x) u + g2(x) d`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AffineTerms<T: Scalar, const N: usize> {
    /// Drift `f(x)`.
    pub f: SVector<T, N>,
    /// Input vector field `g1(x)`.
    pub g1: SVector<T, N>,
    /// Disturbance vector field `g2(x)`.
    pub g2: SVector<T, N>,
}

impl<T: Scalar, const N: usize> AffineTerms<T, N> {
    /// True when f, g1 and g2 are all finite.
    pub fn is_finite(&self) -> bool {
        self.f
            .iter()
            .chain(self.g1.iter())
            .chain(self.g2.iter())
            .all(|v| v.is_finite())
    }

    /// `f + g1 u + g2 d`: the nominal vector field (1) for given u and d.
    #[inline]
    pub fn vector_field(&self, u: T, d: T) -> SVector<T, N> {
        self.f + self.g1 * u + self.g2 * d
    }
}

/// A nominal plant model: what a controller and an observer know (SPEC §1).
///
/// `N` is the state dimension; the state is in companion form
/// `x = [x1, ẋ1, …, x1^(n−1)]`. Implement [`Plant::terms`] for your own
/// plant; the simulated truth ([`crate::Truth`]) adds Δf, Δu and d on top.
pub trait Plant<T: Scalar, const N: usize> {
    /// Evaluates f(x), g1(x) and g2(x) together (they often share work).
    fn terms(&self, x: &SVector<T, N>) -> AffineTerms<T, N>;
}

impl<T: Scalar, const N: usize, P: Plant<T, N> + ?Sized> Plant<T, N> for &P {
    #[inline]
    fn terms(&self, x: &SVector<T, N>) -> AffineTerms<T, N> {
        (**self).terms(x)
    }
}
