//! The adaptive-law interface of Theorem 2 (eqs. 26–28).

use crate::{OdeState, Scalar};

/// A continuous-time update law for an adaptive estimate θ̂: θ̂̇ = F(signal, θ̂).
///
/// The estimate is state integrated with the plant at every stage ([method §7](crate::method#7-canonical-scenarios)),
/// never stepped by the law itself; the law only says how fast it moves. The
/// law is an immutable description, so an integrator may evaluate it at trial
/// stages freely.
///
/// `I` is the signal the law reads (for eq. 26: σ, φ(x) and c; for eq. 27:
/// σ and ‖c‖; for eq. 28: σ, cᵀg1 and ψ(x, t)). Making it a trait parameter
/// lets one law serve every state dimension (the estimate's shape follows
/// from the signal's).
///
/// Implementations: the laws of eqs. (26), (27), (28) in `dobc-controllers`;
/// the consumer is the eq. (25) controller, generic over them.
pub trait AdaptiveLaw<T: Scalar, I> {
    /// The estimate's type (Ŵ ∈ R^{K×n}, ε̂ ∈ R¹, ρ̂ ∈ R^p).
    type State: OdeState<T>;

    /// The estimate at t = 0 ([method §7](crate::method#7-canonical-scenarios): adaptive states start at 0).
    fn initial_state(&self) -> Self::State;

    /// The time derivative of the estimate for the signal `input` at the
    /// current estimate `estimate`.
    fn rate(&self, input: &I, estimate: &Self::State) -> Self::State;
}

impl<T: Scalar, I, L: AdaptiveLaw<T, I> + ?Sized> AdaptiveLaw<T, I> for &L {
    type State = L::State;
    #[inline]
    fn initial_state(&self) -> Self::State {
        (**self).initial_state()
    }
    #[inline]
    fn rate(&self, input: &I, estimate: &Self::State) -> Self::State {
        (**self).rate(input, estimate)
    }
}
