//! The 2-sliding controller on the relative-degree-two output
//! σ = x1 − x_d1 of a second-order plant, for any law v(σ, σ̇): twisting,
//! quasi-continuous
//! ([method §10.8](dobc_core::method#108-second-order-sliding-modes-twisting-and-quasi-continuous)).

use dobc_core::nalgebra::{SVector, Vector2};
use dobc_core::{
    ControlAction, Controller, ControllerInput, EvalError, ParameterError, ReferencePoint, Scalar, ToScalar,
    VectorFields, cast, finite_at_least, lit, require_positive, to_f64,
};

/// A 2-sliding law: the virtual control v(σ, σ̇) of σ̈ = v + g d̃
/// ([`crate::Twisting`], [`crate::QuasiContinuous`], [`crate::GaoReaching`]).
pub trait SecondOrderLaw<T: Scalar> {
    /// v at (σ, σ̇).
    fn v(&self, sigma: T, sigma_dot: T) -> T;
}

/// A 2-sliding controller on σ = x1 − x_d1 of a second-order plant, with
/// the observer's d̂
/// ([method §10.8](dobc_core::method#108-second-order-sliding-modes-twisting-and-quasi-continuous)):
///
/// ```text
/// u = b⁻¹ (−(f_2 − ẋ_d2) − g d̂ + v(σ, σ̇)),   σ̇ = x2 − x_d2
/// ```
///
/// $$u = b^{-1}\big(-(f_2 - \dot x_{d,2}) - g\hat d + v(\sigma, \dot\sigma)\big)$$
///
/// so that σ̈ = v + g d̃ along the nominal plant (d̂ = 0 without an
/// observer). No state; the record's σ is x1 − x_d1. |b| below
/// [`SecondOrderController::min_gain`] (default 1e-2, as for eq. 14) is
/// [`EvalError::LostControlAuthority`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SecondOrderController<L, T> {
    law: L,
    min_gain: T,
}

impl<L, T: Scalar> SecondOrderController<L, T> {
    /// The controller with `law`.
    pub fn new(law: L) -> Self {
        Self {
            law,
            min_gain: lit(1e-2),
        }
    }

    /// Sets the control-authority threshold (finite, > 0; `min_gain`).
    pub fn with_min_gain(mut self, min_gain: T) -> Result<Self, ParameterError> {
        require_positive("min_gain", to_f64(min_gain))?;
        self.min_gain = min_gain;
        Ok(self)
    }

    /// The law.
    pub fn law(&self) -> &L {
        &self.law
    }

    /// The threshold on |b|.
    pub fn min_gain(&self) -> T {
        self.min_gain
    }
}

impl<T: Scalar, L: SecondOrderLaw<T>> Controller<T, 2> for SecondOrderController<L, T> {
    type State = ();

    fn initial_state(&self, _t0: T, _x0: &SVector<T, 2>, _reference: &ReferencePoint<T, 2>) {}

    fn control<F: VectorFields<T, 2>>(
        &self,
        input: &ControllerInput<'_, T, 2, F>,
        _state: &(),
    ) -> Result<ControlAction<T, ()>, EvalError> {
        let out = SecondOrderOutput::of(input, self.min_gain)?;
        let v = self.law.v(out.sigma, out.sigma_dot);
        Ok(ControlAction {
            u: out.input_for(v, input.estimate.map(|e| e.d_hat)),
            sigma: Some(out.sigma),
            state_rate: (),
        })
    }
}

impl<L: ToScalar, T: Scalar> ToScalar for SecondOrderController<L, T> {
    type With<U: Scalar> = SecondOrderController<L::With<U>, U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        SecondOrderController::new(self.law.to_scalar()?).with_min_gain(cast(self.min_gain))
    }
}

/// σ, σ̇ and the terms of σ̈ = a + b u + g d along the nominal plant, with
/// a = f_2 − ẋ_d2 (σ̈ = ẍ1 − ẍ_d1 = ẋ2 − ẋ_d2).
struct SecondOrderOutput<T> {
    sigma: T,
    sigma_dot: T,
    drift: T,
    b: T,
    g: T,
}

impl<T: Scalar> SecondOrderOutput<T> {
    /// The output at `input`; |b| below `min_gain` (or not finite) is
    /// [`EvalError::LostControlAuthority`].
    #[inline]
    fn of<F: VectorFields<T, 2>>(input: &ControllerInput<'_, T, 2, F>, min_gain: T) -> Result<Self, EvalError> {
        let (f_n, b, g) = input.terms.last_row();
        if !finite_at_least(b.abs(), min_gain) {
            return Err(EvalError::lost_control_authority(input.t, input.x, b.abs(), min_gain));
        }
        let e: Vector2<T> = input.x - input.reference.state;
        Ok(Self {
            sigma: e[0],
            sigma_dot: e[1],
            drift: f_n - input.reference.rate[1],
            b,
            g,
        })
    }

    /// u = b⁻¹(−a − g d̂ + v): σ̈ = v + g d̃ along the nominal plant
    /// (d̂ = 0 without an observer).
    #[inline]
    fn input_for(&self, v: T, d_hat: Option<T>) -> T {
        let compensation = d_hat.map_or(T::zero(), |d| self.g * d);
        (v - self.drift - compensation) / self.b
    }
}
