//! The bounding functions ψ(x, t) of Assumption 2 (eq. 21).

use dobc_core::Scalar;
use dobc_core::nalgebra::SVector;

/// Known functions ψ(x, t) ∈ R^p with |Δu(x, t)| ≤ ψ(x, t)ᵀρ* for some
/// unknown ρ* (Assumption 2, eq. 21), used by eqs. (25) and (28).
pub trait Regressor<T: Scalar, const N: usize, const P: usize> {
    /// ψ(x, t).
    fn psi(&self, t: T, x: &SVector<T, N>) -> SVector<T, P>;
}

/// ψ = [x1², …, xn²]: Example 1's choice ([method §7](dobc_core::method#7-canonical-scenarios): ψ = [x1², x2²]), which
/// bounds Δu = −0.3 cos(t) x1² − 0.2 sin(t) x2² with ρ* = [0.3, 0.2].
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SquaredStates;

impl<T: Scalar, const N: usize> Regressor<T, N, N> for SquaredStates {
    #[inline]
    fn psi(&self, _t: T, x: &SVector<T, N>) -> SVector<T, N> {
        x.map(|v| v * v)
    }
}

/// A user-supplied ψ(x, t).
#[derive(Debug, Clone, Copy)]
pub struct FnRegressor<F>(pub F);

impl<T: Scalar, const N: usize, const P: usize, F: Fn(T, &SVector<T, N>) -> SVector<T, P>> Regressor<T, N, P>
    for FnRegressor<F>
{
    #[inline]
    fn psi(&self, t: T, x: &SVector<T, N>) -> SVector<T, P> {
        (self.0)(t, x)
    }
}

impl dobc_core::ToScalar for SquaredStates {
    type With<U: Scalar> = SquaredStates;
    fn to_scalar<U: Scalar>(&self) -> Result<SquaredStates, dobc_core::ParameterError> {
        Ok(SquaredStates)
    }
}
