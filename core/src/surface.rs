//! Sliding surfaces σ(t, x, x_d) and what the equivalent control needs of
//! them (eq. 2, method §2).

use crate::{EvalError, OdeState, ReferencePoint, Scalar, VectorFields};
use nalgebra::SVector;

/// A surface's account of σ at one evaluation: σ itself and the form of its
/// time derivative along the nominal plant,
///
/// ```text
/// σ̇ = ρ · ( a + b u + g d )        (ρ ≥ 0)
/// ```
///
/// $$\dot\sigma = \rho \, \big( a + b\,u + g\,d \big), \qquad \rho \ge 0$$
///
/// with the surface's own state (if any) moving at `state_rate`. For the
/// linear surface σ = cᵀ(x − x_d) of eq. (2): ρ = 1, a = cᵀf − cᵀẋ_d,
/// b = cᵀg1, g = cᵀg2 — the quantities of eq. (14). A surface whose gradient
/// vanishes somewhere (the nonsingular terminal surface, at ė = 0) factors
/// that out as ρ(x) ≥ 0 and keeps a and b finite there.
///
/// The controller of eq. (14) makes the bracket cancel a and add the
/// reaching term: u = −b⁻¹ (a + g d̂ + r(σ) + κ ρ g² σ / λ), so
/// σ̇ = −ρ (r(σ) + κ ρ g² σ / λ − g d̃) for any surface.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SlidingDynamics<T, S> {
    /// σ.
    pub sigma: T,
    /// ρ ≥ 0, the scale of σ̇ (1 for the linear surface).
    pub scale: T,
    /// a: the drift of σ̇/ρ along the nominal plant, reference included.
    pub drift: T,
    /// b: the input gain of σ̇/ρ (cᵀg1 for the linear surface).
    pub input_gain: T,
    /// g: the disturbance gain of σ̇/ρ (cᵀg2 for the linear surface).
    pub disturbance_gain: T,
    /// The time derivative of the surface's own state (`()` without one).
    pub state_rate: S,
}

/// A sliding surface σ(t, x, x_d), possibly with its own state (integral
/// action), integrated with the loop like every other state.
///
/// Implementations, in `dobc-controllers`: the linear surface of eq. (2)
/// (`LinearSurface`), the integral, the nonsingular terminal, the
/// fixed-time and the predefined-time surfaces.
/// The consumers are the controllers of eqs. (14) and (25), generic over
/// this trait.
pub trait SlidingSurface<T: Scalar, const N: usize> {
    /// The surface's own state; `()` for a static surface.
    type State: OdeState<T>;

    /// The state at the start of a run, from the initial plant state and the
    /// reference there (the integral surface sets σ(t0) = 0 with it).
    fn initial_state(&self, t0: T, x0: &SVector<T, N>, reference: &ReferencePoint<T, N>) -> Self::State;

    /// σ and the form of σ̇ at one (t, x, x_d, state), given the nominal
    /// vector fields there.
    fn evaluate<F: VectorFields<T, N>>(
        &self,
        t: T,
        x: &SVector<T, N>,
        reference: &ReferencePoint<T, N>,
        terms: &F,
        state: &Self::State,
    ) -> Result<SlidingDynamics<T, Self::State>, EvalError>;
}

/// A surface whose gradient ∂σ/∂x = c is constant: what Theorem 2's adaptive
/// terms need (cᵀŴᵀφ, ε̂‖c‖ and the weight law Ŵ̇ = Γφcᵀσ of eqs. 25–26).
pub trait ConstantGradient<T: Scalar, const N: usize>: SlidingSurface<T, N> {
    /// The gradient c = ∂σ/∂x.
    fn coefficients(&self) -> &SVector<T, N>;
}
