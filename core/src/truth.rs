//! The simulated truth: the nominal model plus what the controller does not know.
//!
//! ```text
//! ẋ = f(x) + Δf(x) + g1(x) (u + Δu(x, t)) + g2(x) d(t, x)      (1), (20)
//! ```

use crate::{ParameterError, Plant, Scalar, ToScalar, VectorFields};
use nalgebra::SVector;

/// An external disturbance d(t, x) entering through g2 (eq. 1).
pub trait Disturbance<T: Scalar, const N: usize> {
    /// The disturbance at time `t` and state `x`.
    fn value(&self, t: T, x: &SVector<T, N>) -> T;

    /// d(t) when d depends on t alone, else `None` (the provided method:
    /// a disturbance that does not say is taken to depend on x). When it
    /// is `Some(v)`, `v` must equal `value(t, x)` bit for bit for every x:
    /// the closed loop then evaluates d once per stage time and shares it
    /// between the integrator's stages at that time
    /// ([`crate::StageTime`]).
    #[inline]
    fn time_only(&self, t: T) -> Option<T> {
        let _ = t;
        None
    }
}

/// A modelling error Δf(x) (eq. 20).
pub trait ModelError<T: Scalar, const N: usize> {
    /// The modelling error at state `x`.
    fn value(&self, x: &SVector<T, N>) -> SVector<T, N>;

    /// True when Δf ≡ 0, so that the truth skips adding zeros (a
    /// floating-point `x + 0` is not free: the compiler must keep it).
    #[inline]
    fn is_zero(&self) -> bool {
        false
    }
}

/// An input uncertainty Δu(x, t) entering through g1 (eq. 20).
pub trait InputUncertainty<T: Scalar, const N: usize> {
    /// The input uncertainty at time `t` and state `x`.
    fn value(&self, t: T, x: &SVector<T, N>) -> T;

    /// True when Δu ≡ 0 (see [`ModelError::is_zero`]).
    #[inline]
    fn is_zero(&self) -> bool {
        false
    }
}

/// No modelling error: Δf ≡ 0.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NoModelError;

impl<T: Scalar, const N: usize> ModelError<T, N> for NoModelError {
    #[inline]
    fn value(&self, _x: &SVector<T, N>) -> SVector<T, N> {
        SVector::zeros()
    }
    #[inline]
    fn is_zero(&self) -> bool {
        true
    }
}

/// No parameter: converts to itself.
impl ToScalar for NoModelError {
    type With<U: Scalar> = NoModelError;
    #[inline]
    fn to_scalar<U: Scalar>(&self) -> Result<NoModelError, ParameterError> {
        Ok(*self)
    }
}

/// No input uncertainty: Δu ≡ 0.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct NoInputUncertainty;

impl<T: Scalar, const N: usize> InputUncertainty<T, N> for NoInputUncertainty {
    #[inline]
    fn value(&self, _t: T, _x: &SVector<T, N>) -> T {
        T::zero()
    }
    #[inline]
    fn is_zero(&self) -> bool {
        true
    }
}

/// No parameter: converts to itself.
impl ToScalar for NoInputUncertainty {
    type With<U: Scalar> = NoInputUncertainty;
    #[inline]
    fn to_scalar<U: Scalar>(&self) -> Result<NoInputUncertainty, ParameterError> {
        Ok(*self)
    }
}

/// What the true plant does at one (t, x, u), and the parts of the truth
/// that made it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrueRate<T: Scalar, const N: usize> {
    /// ẋ of the true plant.
    pub x_dot: SVector<T, N>,
    /// The disturbance d(t, x) that acted (through g2).
    pub disturbance: T,
    /// The modelling error Δf(x) that acted.
    pub model_error: SVector<T, N>,
    /// The input uncertainty's term g1(x) Δu(x, t).
    pub input_term: SVector<T, N>,
    /// The lumped disturbance D = d + g2ᵀ(Δf + g1Δu) / (g2ᵀg2): the part of
    /// everything the nominal model misses that acts along the disturbance
    /// channel g2, which an observer of d cannot tell apart from d (method §3).
    /// In companion form, D = d + (Δf_n + b Δu)/g; for the NDO with l ∥ g2
    /// it is what d̂ converges to.
    pub lumped: T,
}

/// What the truth adds at one (t, x), before any input is applied: the
/// disturbance d(t, x), the modelling error Δf(x) and the input uncertainty
/// Δu(x, t) of eq. (20).
///
/// The closed loop evaluates it first, together with the other signals that
/// do not depend on u (the nominal terms, the reference), and applies u
/// afterwards ([`TruePlant::apply`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exogenous<T: Scalar, const N: usize> {
    /// d(t, x).
    pub disturbance: T,
    /// Δf(x) (zero when the truth has none).
    pub model_error: SVector<T, N>,
    /// Δu(x, t) (zero when the truth has none).
    pub input_uncertainty: T,
}

/// A simulated true plant: its nominal model and what it adds to it.
///
/// The true ẋ is evaluated in two parts: what does not depend on the input
/// ([`TruePlant::exogenous`]), then the input applied to it
/// ([`TruePlant::apply`]); [`TruePlant::rate`] does both.
pub trait TruePlant<T: Scalar, const N: usize> {
    /// The nominal model the controller and observer are given.
    type Nominal: Plant<T, N>;

    /// The nominal model.
    fn nominal(&self) -> &Self::Nominal;

    /// d, Δf and Δu at (t, x).
    fn exogenous(&self, t: T, x: &SVector<T, N>) -> Exogenous<T, N>;

    /// The disturbance d(t) when it depends on t alone
    /// ([`Disturbance::time_only`]), else `None` (the provided method).
    #[inline]
    fn disturbance_at_time(&self, t: T) -> Option<T> {
        let _ = t;
        None
    }

    /// [`TruePlant::exogenous`] at (t, x), given `d_t`, the
    /// [`TruePlant::disturbance_at_time`] at the same t: the same values, bit
    /// for bit, without evaluating d again when `d_t` has it. The provided
    /// method ignores `d_t`.
    #[inline(always)]
    fn exogenous_given(&self, d_t: Option<T>, t: T, x: &SVector<T, N>) -> Exogenous<T, N> {
        let _ = d_t;
        self.exogenous(t, x)
    }

    /// The true ẋ for input `u`, given the nominal terms and the exogenous
    /// part already evaluated at the same (t, x).
    fn apply(
        &self,
        nominal: &<Self::Nominal as Plant<T, N>>::Terms,
        exogenous: &Exogenous<T, N>,
        u: T,
    ) -> TrueRate<T, N>;

    /// The true ẋ, given the nominal terms already evaluated at `x`.
    #[inline(always)]
    fn rate(&self, t: T, x: &SVector<T, N>, nominal: &<Self::Nominal as Plant<T, N>>::Terms, u: T) -> TrueRate<T, N> {
        self.apply(nominal, &self.exogenous(t, x), u)
    }
}

/// The truth built from composable pieces: nominal model `P`, modelling
/// error `Df`, input uncertainty `Du`, disturbance `D` (eq. 20).
///
/// $$\dot x = f(x) + \Delta f(x) + g_1(x) \big(u + \Delta u(x, t)\big) + g_2(x) d(t, x) \qquad (1), (20)$$
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Truth<P, D, Df = NoModelError, Du = NoInputUncertainty> {
    /// The nominal model (f, g1, g2).
    pub nominal: P,
    /// The disturbance d(t, x).
    pub disturbance: D,
    /// The modelling error Δf(x).
    pub model_error: Df,
    /// The input uncertainty Δu(x, t).
    pub input_uncertainty: Du,
}

impl<P, D> Truth<P, D> {
    /// A truth that is the nominal model plus a disturbance (eq. 1).
    pub fn new(nominal: P, disturbance: D) -> Self {
        Self {
            nominal,
            disturbance,
            model_error: NoModelError,
            input_uncertainty: NoInputUncertainty,
        }
    }
}

impl<P, D, Df, Du> Truth<P, D, Df, Du> {
    /// Adds a modelling error Δf (eq. 20).
    pub fn with_model_error<Df2>(self, model_error: Df2) -> Truth<P, D, Df2, Du> {
        Truth {
            nominal: self.nominal,
            disturbance: self.disturbance,
            model_error,
            input_uncertainty: self.input_uncertainty,
        }
    }

    /// Adds an input uncertainty Δu (eq. 20).
    pub fn with_input_uncertainty<Du2>(self, input_uncertainty: Du2) -> Truth<P, D, Df, Du2> {
        Truth {
            nominal: self.nominal,
            disturbance: self.disturbance,
            model_error: self.model_error,
            input_uncertainty,
        }
    }
}

impl<T, const N: usize, P, D, Df, Du> TruePlant<T, N> for Truth<P, D, Df, Du>
where
    T: Scalar,
    P: Plant<T, N>,
    D: Disturbance<T, N>,
    Df: ModelError<T, N>,
    Du: InputUncertainty<T, N>,
{
    type Nominal = P;

    #[inline]
    fn nominal(&self) -> &P {
        &self.nominal
    }

    #[inline(always)]
    fn exogenous(&self, t: T, x: &SVector<T, N>) -> Exogenous<T, N> {
        self.exogenous_given(None, t, x)
    }

    #[inline]
    fn disturbance_at_time(&self, t: T) -> Option<T> {
        self.disturbance.time_only(t)
    }

    #[inline(always)]
    fn exogenous_given(&self, d_t: Option<T>, t: T, x: &SVector<T, N>) -> Exogenous<T, N> {
        Exogenous {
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
                T::zero()
            } else {
                self.input_uncertainty.value(t, x)
            },
        }
    }

    #[inline(always)]
    fn apply(&self, nominal: &P::Terms, exogenous: &Exogenous<T, N>, u: T) -> TrueRate<T, N> {
        let d = exogenous.disturbance;
        // Absent parts add nothing, not zeros (same values, fewer operations).
        if self.input_uncertainty.is_zero() && self.model_error.is_zero() {
            return TrueRate {
                x_dot: nominal.field(u, d),
                disturbance: d,
                model_error: SVector::zeros(),
                input_term: SVector::zeros(),
                lumped: d,
            };
        }
        let (du, u_total) = if self.input_uncertainty.is_zero() {
            (T::zero(), u)
        } else {
            let du = exogenous.input_uncertainty;
            (du, u + du)
        };
        let (model_error, x_dot) = if self.model_error.is_zero() {
            (SVector::zeros(), nominal.field(u_total, d))
        } else {
            let df = exogenous.model_error;
            (df, nominal.field_with(&df, u_total, d))
        };
        let input_term = nominal.g1() * du;
        TrueRate {
            x_dot,
            disturbance: d,
            model_error,
            input_term,
            lumped: d + nominal.along_g2(&(model_error + input_term)),
        }
    }
}

impl<P: ToScalar, D: ToScalar, Df: ToScalar, Du: ToScalar> ToScalar for Truth<P, D, Df, Du> {
    type With<U: Scalar> = Truth<P::With<U>, D::With<U>, Df::With<U>, Du::With<U>>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        Ok(Truth {
            nominal: self.nominal.to_scalar()?,
            disturbance: self.disturbance.to_scalar()?,
            model_error: self.model_error.to_scalar()?,
            input_uncertainty: self.input_uncertainty.to_scalar()?,
        })
    }
}
