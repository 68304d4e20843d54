//! The simulated multi-input truth: the nominal model plus what the
//! controller does not know (method §4.1).
//!
//! ```text
//! ẋ = f(x) + Δf(x) + G1(x) (u + Δu(x, t)) + G2(x) d(t, x)
//! ```

use super::{MultiInputPlant, MultiInputTerms};
use crate::{ModelError, NoInputUncertainty, NoModelError, Scalar, Truth};
use nalgebra::SVector;

/// An external disturbance d(t, x) ∈ Rᴾ entering through G2.
pub trait MultiInputDisturbance<T: Scalar, const N: usize, const P: usize> {
    /// The disturbance at time `t` and state `x`.
    fn value(&self, t: T, x: &SVector<T, N>) -> SVector<T, P>;

    /// d(t) when d depends on t alone, else `None` (provided); when `Some`,
    /// it must equal `value(t, x)` bit for bit at every x (as
    /// [`crate::Disturbance::time_only`]).
    #[inline]
    fn time_only(&self, t: T) -> Option<SVector<T, P>> {
        let _ = t;
        None
    }
}

/// An input uncertainty Δu(x, t) ∈ Rᴹ entering through G1.
pub trait MultiInputUncertainty<T: Scalar, const N: usize, const M: usize> {
    /// The input uncertainty at time `t` and state `x`.
    fn value(&self, t: T, x: &SVector<T, N>) -> SVector<T, M>;

    /// True when Δu ≡ 0, so that the truth skips adding zeros.
    #[inline]
    fn is_zero(&self) -> bool {
        false
    }
}

impl<T: Scalar, const N: usize, const M: usize> MultiInputUncertainty<T, N, M> for NoInputUncertainty {
    #[inline]
    fn value(&self, _t: T, _x: &SVector<T, N>) -> SVector<T, M> {
        SVector::zeros()
    }
    #[inline]
    fn is_zero(&self) -> bool {
        true
    }
}

/// What the truth adds at one (t, x) before the input is applied.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputExogenous<T: Scalar, const N: usize, const M: usize, const P: usize> {
    /// d(t, x).
    pub disturbance: SVector<T, P>,
    /// Δf(x) (zero when the truth has none).
    pub model_error: SVector<T, N>,
    /// Δu(x, t) (zero when the truth has none).
    pub input_uncertainty: SVector<T, M>,
}

/// What the true plant does at one (t, x, u), and the parts that made it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputTrueRate<T: Scalar, const N: usize, const P: usize> {
    /// ẋ of the true plant.
    pub x_dot: SVector<T, N>,
    /// The disturbance d(t, x) that acted (through G2).
    pub disturbance: SVector<T, P>,
    /// The modelling error Δf(x) that acted.
    pub model_error: SVector<T, N>,
    /// The input uncertainty's term G1(x) Δu(x, t).
    pub input_term: SVector<T, N>,
}

/// A simulated true multi-input plant: its nominal model and what it adds.
pub trait MultiInputTruePlant<T: Scalar, const N: usize, const M: usize, const P: usize> {
    /// The nominal model the controller and observer are given.
    type Nominal: MultiInputPlant<T, N, M, P>;

    /// The nominal model.
    fn nominal(&self) -> &Self::Nominal;

    /// d(t) when it depends on t alone, else `None`.
    fn disturbance_at_time(&self, t: T) -> Option<SVector<T, P>>;

    /// d, Δf and Δu at (t, x), given `d_t`, the
    /// [`MultiInputTruePlant::disturbance_at_time`] at the same t (the same
    /// values, without evaluating d again when `d_t` has it).
    fn exogenous_given(&self, d_t: Option<SVector<T, P>>, t: T, x: &SVector<T, N>) -> MultiInputExogenous<T, N, M, P>;

    /// The true ẋ for input `u`, given the nominal terms and the exogenous
    /// part at the same (t, x).
    fn apply(
        &self,
        nominal: &MultiInputTerms<T, N, M, P>,
        exogenous: &MultiInputExogenous<T, N, M, P>,
        u: &SVector<T, M>,
    ) -> MultiInputTrueRate<T, N, P>;
}

/// The multi-input truth: the single-input [`Truth`] itself, holding a
/// nominal [`MultiInputPlant`] `Q`, a [`MultiInputDisturbance`] `D`, a
/// modelling error `Df` (a [`ModelError`], Δf ∈ Rᴺ as in the
/// single-input class) and a [`MultiInputUncertainty`] `Du`; built with
/// [`Truth::new`], [`Truth::with_model_error`] and
/// [`Truth::with_input_uncertainty`] as the single-input one:
///
/// $$\dot x = f(x) + \Delta f(x) + G_1(x)\big(u + \Delta u(x, t)\big) + G_2(x)\, d(t, x)$$
pub type MultiInputTruth<Q, D, Df = NoModelError, Du = NoInputUncertainty> = Truth<Q, D, Df, Du>;

impl<T, const N: usize, const M: usize, const P: usize, Q, D, Df, Du> MultiInputTruePlant<T, N, M, P>
    for Truth<Q, D, Df, Du>
where
    T: Scalar,
    Q: MultiInputPlant<T, N, M, P>,
    D: MultiInputDisturbance<T, N, P>,
    Df: ModelError<T, N>,
    Du: MultiInputUncertainty<T, N, M>,
{
    type Nominal = Q;

    #[inline]
    fn nominal(&self) -> &Q {
        &self.nominal
    }

    #[inline]
    fn disturbance_at_time(&self, t: T) -> Option<SVector<T, P>> {
        self.disturbance.time_only(t)
    }

    #[inline(always)]
    fn exogenous_given(&self, d_t: Option<SVector<T, P>>, t: T, x: &SVector<T, N>) -> MultiInputExogenous<T, N, M, P> {
        MultiInputExogenous {
            disturbance: match d_t {
                Some(d) => d,
                None => self.disturbance.value(t, x),
            },
            model_error: if self.model_error.is_zero() {
                SVector::zeros()
            } else {
                self.model_error.value(x)
            },
            input_uncertainty: if self.input_uncertainty.is_zero() {
                SVector::zeros()
            } else {
                self.input_uncertainty.value(t, x)
            },
        }
    }

    #[inline(always)]
    fn apply(
        &self,
        nominal: &MultiInputTerms<T, N, M, P>,
        exogenous: &MultiInputExogenous<T, N, M, P>,
        u: &SVector<T, M>,
    ) -> MultiInputTrueRate<T, N, P> {
        let d = &exogenous.disturbance;
        // Absent parts add nothing, not zeros (the single-input Truth's rule).
        let (du, u_total) = if self.input_uncertainty.is_zero() {
            (SVector::zeros(), *u)
        } else {
            (exogenous.input_uncertainty, u + exogenous.input_uncertainty)
        };
        let (model_error, x_dot) = if self.model_error.is_zero() {
            (SVector::zeros(), nominal.field(&u_total, d))
        } else {
            let df = exogenous.model_error;
            (df, nominal.field_with(&df, &u_total, d))
        };
        let input_term = if self.input_uncertainty.is_zero() {
            SVector::zeros()
        } else {
            nominal.g1_times(&du)
        };
        MultiInputTrueRate {
            x_dot,
            disturbance: *d,
            model_error,
            input_term,
        }
    }
}
