//! The LQR baseline at run time: u = u* − Kᵀ(x − x_d) with a gain designed
//! off line (dobc-design), and the linear model's tracking feedforward.

use alloc::format;
use dobc_core::nalgebra::SVector;
use dobc_core::{
    ControlAction, Controller, ControllerInput, EvalError, ParameterError, ReferencePoint, Scalar, ToScalar,
    VectorFields, cast, cast_matrix, dot, require_finite, to_f64,
};

/// The last rows (a_n, b_n) of the linearisation (A, B) in companion form:
/// what the feedforward of [`LqrController`] inverts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LinearFeedforward<T, const N: usize> {
    a_last: SVector<T, N>,
    b_last: T,
}

/// The LQR baseline ([method §10.6](dobc_core::method#106-the-lqr-baseline)):
///
/// ```text
/// u = u* + u_ff − Kᵀ(x − x_d),   u_ff = b_n⁻¹ (ẋ_d,n − a_nᵀ(x_d − x*) − g d̂)   (with feedforward; else u_ff = 0)
/// ```
///
/// $$u = u^\ast + u_{\mathrm{ff}} - K^\top (x - x_d), \qquad u_{\mathrm{ff}} = b_n^{-1}\big(\dot x_{d,n} - a_n^\top (x_d - x^\ast) - g\,\hat d\big)$$
///
/// K comes from the CARE on the linearisation (A, B) at the operating point
/// (x*, u*) (`dobc_design::lqr`); (a_n, b_n) is the last row of (A, B) and
/// g the plant's disturbance gain at x (its last row; d̂ = 0 without an
/// observer). On the linear companion-form plant ẋ = A(x − x*) + B(u − u*) + e_n g d
/// and a reference with ẋ_d,i = x_d,i+1 the error obeys
/// ė = (A − BKᵀ)e + e_n g d̃: the LQR's closed loop, driven by the observer
/// error. Without feedforward, u = u* − Kᵀ(x − x_d): regulation to x_d.
///
/// No state (`()`), no sliding variable (σ is `None`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LqrController<T, const N: usize> {
    gain: SVector<T, N>,
    operating_state: SVector<T, N>,
    operating_input: T,
    feedforward: Option<LinearFeedforward<T, N>>,
}

fn require_finite_vector<T: Scalar, const N: usize>(name: &str, v: &SVector<T, N>) -> Result<(), ParameterError> {
    for (i, value) in v.iter().enumerate() {
        require_finite(&format!("{name}[{i}]"), to_f64(*value))?;
    }
    Ok(())
}

impl<T: Scalar, const N: usize> LqrController<T, N> {
    /// u = −Kᵀ(x − x_d) for the gain `gain` (finite; errors name
    /// `gain[i]`), about x* = 0, u* = 0, without feedforward.
    pub fn new(gain: SVector<T, N>) -> Result<Self, ParameterError> {
        require_finite_vector("gain", &gain)?;
        Ok(Self {
            gain,
            operating_state: SVector::zeros(),
            operating_input: T::zero(),
            feedforward: None,
        })
    }

    /// The operating point (x*, u*) of the linearisation (finite; errors
    /// name `operating_state[i]`, `operating_input`).
    pub fn at_operating_point(mut self, state: SVector<T, N>, input: T) -> Result<Self, ParameterError> {
        require_finite_vector("operating_state", &state)?;
        require_finite("operating_input", to_f64(input))?;
        self.operating_state = state;
        self.operating_input = input;
        Ok(self)
    }

    /// Adds the feedforward of the linear model whose last rows are
    /// `a_last` (a_n, finite) and `b_last` (b_n, finite and ≠ 0); errors
    /// name `a_last[i]` or `b_last`.
    pub fn with_feedforward(mut self, a_last: SVector<T, N>, b_last: T) -> Result<Self, ParameterError> {
        require_finite_vector("a_last", &a_last)?;
        let b = to_f64(b_last);
        if !(b.is_finite() && b != 0.0) {
            return Err(ParameterError::new("b_last", b, "finite and != 0"));
        }
        self.feedforward = Some(LinearFeedforward { a_last, b_last });
        Ok(self)
    }

    /// K.
    pub fn gain(&self) -> &SVector<T, N> {
        &self.gain
    }

    /// (x*, u*).
    pub fn operating_point(&self) -> (&SVector<T, N>, T) {
        (&self.operating_state, self.operating_input)
    }

    /// (a_n, b_n) when the feedforward is on.
    pub fn feedforward(&self) -> Option<(&SVector<T, N>, T)> {
        self.feedforward.as_ref().map(|f| (&f.a_last, f.b_last))
    }
}

impl<T: Scalar, const N: usize> Controller<T, N> for LqrController<T, N> {
    type State = ();

    fn initial_state(&self, _t0: T, _x0: &SVector<T, N>, _reference: &ReferencePoint<T, N>) {}

    fn control<F: VectorFields<T, N>>(
        &self,
        input: &ControllerInput<'_, T, N, F>,
        _state: &(),
    ) -> Result<ControlAction<T, ()>, EvalError> {
        let error = input.x - input.reference.state;
        let mut u = self.operating_input - dot(&self.gain, &error);
        if let Some(ff) = &self.feedforward {
            let offset = input.reference.state - self.operating_state;
            let (_, _, g) = input.terms.last_row();
            let compensation = input.estimate.map_or(T::zero(), |e| g * e.d_hat);
            u += (input.reference.rate[N - 1] - dot(&ff.a_last, &offset) - compensation) / ff.b_last;
        }
        Ok(ControlAction {
            u,
            sigma: None,
            state_rate: (),
        })
    }
}

impl<T: Scalar, const N: usize> ToScalar for LqrController<T, N> {
    type With<U: Scalar> = LqrController<U, N>;
    fn to_scalar<U: Scalar>(&self) -> Result<LqrController<U, N>, ParameterError> {
        let c = LqrController::new(cast_matrix(&self.gain))?
            .at_operating_point(cast_matrix(&self.operating_state), cast(self.operating_input))?;
        match &self.feedforward {
            Some(ff) => c.with_feedforward(cast_matrix(&ff.a_last), cast(ff.b_last)),
            None => Ok(c),
        }
    }
}
