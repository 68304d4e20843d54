//! The optional input-uncertainty bound estimator of eqs. (25) and (28).

use crate::{InputBoundSignal, Regressor};
use alloc::{format, string::String, vec::Vec};
use dobc_core::nalgebra::SVector;
use dobc_core::{AdaptiveLaw, OdeState, ParameterError, Scalar, ToScalar};

/// The bound estimator's contribution at one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoundTerm<T, S> {
    /// The estimated bound ρ̂ᵀψ(x, t) on |Δu| (0 without an estimator).
    pub bound: T,
    /// The estimate's time derivative ρ̂̇ (eq. 28).
    pub rate: S,
}

/// The part of eq. (25) that copes with the input uncertainty Δu: an
/// estimate ρ̂ of ρ* in |Δu| ≤ ψᵀρ* (Assumption 2), with its law (28).
///
/// A scenario without Δu uses [`NoBoundEstimator`] (no state, bound 0), so
/// eq. (25) loses its last term.
pub trait BoundEstimator<T: Scalar, const N: usize> {
    /// The estimate ρ̂ (`()` without an estimator).
    type State: OdeState<T>;

    /// The estimate at t = 0 (zero, [method §7](dobc_core::method#7-canonical-scenarios)).
    fn initial_state(&self) -> Self::State;

    /// ρ̂ᵀψ(x, t) and ρ̂̇ at one evaluation, for σ and cᵀg1 there.
    fn evaluate(&self, t: T, x: &SVector<T, N>, sigma: T, c_g1: T, estimate: &Self::State)
    -> BoundTerm<T, Self::State>;

    /// Names of the record columns of the estimate (`rho_hat_1`, …).
    fn diagnostic_names(&self) -> Vec<String>;

    /// Values of those columns.
    fn diagnostics(&self, estimate: &Self::State, out: &mut dyn FnMut(T));
}

/// No bound estimator: ρ̂ᵀψ ≡ 0, no state, no columns.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NoBoundEstimator;

impl<T: Scalar, const N: usize> BoundEstimator<T, N> for NoBoundEstimator {
    type State = ();

    fn initial_state(&self) {}

    #[inline]
    fn evaluate(&self, _t: T, _x: &SVector<T, N>, _sigma: T, _c_g1: T, _estimate: &()) -> BoundTerm<T, ()> {
        BoundTerm {
            bound: T::zero(),
            rate: (),
        }
    }

    fn diagnostic_names(&self) -> Vec<String> {
        Vec::new()
    }

    fn diagnostics(&self, _estimate: &(), _out: &mut dyn FnMut(T)) {}
}

/// ρ̂ ∈ R^p with bounding functions ψ (any [`Regressor`]) and update law
/// (any [`AdaptiveLaw`] reading [`InputBoundSignal`], e.g.
/// [`crate::InputBoundLaw`], eq. 28).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InputBoundEstimator<R, L, const P: usize> {
    regressor: R,
    law: L,
}

impl<R, L, const P: usize> InputBoundEstimator<R, L, P> {
    /// The estimator with bounding functions `regressor` and law `law`.
    pub fn new(regressor: R, law: L) -> Self {
        Self { regressor, law }
    }

    /// ψ.
    pub fn regressor(&self) -> &R {
        &self.regressor
    }

    /// The update law.
    pub fn law(&self) -> &L {
        &self.law
    }
}

impl<T, const N: usize, const P: usize, R, L> BoundEstimator<T, N> for InputBoundEstimator<R, L, P>
where
    T: Scalar,
    R: Regressor<T, N, P>,
    L: AdaptiveLaw<T, InputBoundSignal<T, P>, State = SVector<T, P>>,
{
    type State = SVector<T, P>;

    fn initial_state(&self) -> SVector<T, P> {
        self.law.initial_state()
    }

    #[inline]
    fn evaluate(&self, t: T, x: &SVector<T, N>, sigma: T, c_g1: T, rho: &SVector<T, P>) -> BoundTerm<T, SVector<T, P>> {
        let psi = self.regressor.psi(t, x);
        BoundTerm {
            bound: rho.dot(&psi),
            rate: self.law.rate(&InputBoundSignal { sigma, c_g1, psi }, rho),
        }
    }

    fn diagnostic_names(&self) -> Vec<String> {
        (1..=P).map(|i| format!("rho_hat_{i}")).collect()
    }

    fn diagnostics(&self, rho: &SVector<T, P>, out: &mut dyn FnMut(T)) {
        for v in rho.iter() {
            out(*v);
        }
    }
}

impl ToScalar for NoBoundEstimator {
    type With<U: Scalar> = NoBoundEstimator;
    fn to_scalar<U: Scalar>(&self) -> Result<NoBoundEstimator, ParameterError> {
        Ok(NoBoundEstimator)
    }
}

impl<R: ToScalar, L: ToScalar, const P: usize> ToScalar for InputBoundEstimator<R, L, P> {
    type With<U: Scalar> = InputBoundEstimator<R::With<U>, L::With<U>, P>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        Ok(InputBoundEstimator::new(
            self.regressor.to_scalar()?,
            self.law.to_scalar()?,
        ))
    }
}
