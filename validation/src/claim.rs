//! Stability claims: a Lyapunov function V over the closed-loop state and a
//! bound B on its derivative along the closed-loop flow ([method §9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)).
//!
//! A claim is checked, never trusted: [`crate::check_state`] evaluates
//! V̇ = ∇V·F exactly with dual numbers and compares it with
//! [`LyapunovFunction::bound`]; [`crate::check_trajectory`] follows V along a
//! simulated run.
//!
//! # Theorem 2 (eq. 29): the extension point
//!
//! Theorem 2's V adds the parameter errors of the adaptive laws (26)–(28):
//!
//! ```text
//! V = ½σ² + ½d̃² + ½tr(W̃ᵀΓ⁻¹W̃) + (1/2k) ε̃² + ½ρ̃ᵀΛ⁻¹ρ̃,   W̃ = W* − Ŵ, ε̃ = ε* − ε̂, ρ̃ = ρ* − ρ̂   (29)
//! ```
//!
//! It is added by implementing [`LyapunovFunction`] for
//! `LoopState<T, N, OS, A>` where `A` is the adaptive controller's state type
//! (Ŵ, ε̂, ρ̂): [`LyapunovFunction::terms`] pushes the five terms (reading Ŵ,
//! ε̂, ρ̂ from `state.controller` and σ, d, d̂ from the signals), and
//! [`LyapunovFunction::bound`] returns [`Bound::Decrease`]`(−η σ s(σ))` for
//! s = sign, or for s = sat only where |σ| ≥ φ and [`Bound::NotClaimed`]
//! inside the boundary layer ([method §5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229)). W*, ε*, ρ* are the claim's constants
//! (known where the truth is built to meet Assumptions 1–2; for a given Δf, W*
//! is a least-squares fit). The adaptive states are sampled by the user's
//! strategy and passed to [`crate::check_state`]; nothing else changes.
//! [`crate::theorem2::Theorem2`] is that claim (with the correction the
//! pointwise checker forces: see [`crate::theorem2`]).

use dobc_core::nalgebra::SVector;
use dobc_core::{LoopOutput, LoopState, ParameterError, Scalar, SwitchingLaw, require_finite};
use thiserror::Error;

/// A signal and its rate of change along the closed-loop flow at one point,
/// both from one dual-number evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Jet {
    /// The value.
    pub value: f64,
    /// Its total time derivative along the flow (∂/∂t + ∇·F).
    pub rate: f64,
}

impl std::ops::Sub for Jet {
    type Output = Jet;
    fn sub(self, rhs: Jet) -> Jet {
        Jet {
            value: self.value - rhs.value,
            rate: self.rate - rhs.rate,
        }
    }
}

/// The closed loop's signals at one point ([method §8](dobc_core::method#8-the-run-record-csv-contract)'s u, d, d̂, σ and λ), with
/// their rates along the flow: what a [`LyapunovFunction::bound`] may read.
#[derive(Debug, Clone, PartialEq)]
pub struct PointSignals<const N: usize> {
    /// Time.
    pub t: f64,
    /// Plant state x.
    pub x: SVector<f64, N>,
    /// The true ẋ there.
    pub x_dot: SVector<f64, N>,
    /// The reference x_d(t).
    pub x_ref: SVector<f64, N>,
    /// Commanded u.
    pub u: f64,
    /// The true disturbance d and ḋ (eq. 1).
    pub d: Jet,
    /// The lumped disturbance D = d + g2ᵀ(Δf + g1Δu)/|g2|² and its rate
    /// ([`dobc_core::LoopOutput::d_lumped`]): what an observer's error
    /// dynamics are driven by.
    pub d_lumped: Jet,
    /// The estimate d̂ (eq. 12) and its rate; `None` without an observer.
    pub d_hat: Option<Jet>,
    /// The rate λ(x) of the observer's first-order error dynamics (the NDO's
    /// λ = l(x) g2(x), eq. 13); `None` without an observer or for an observer
    /// without such a rate.
    pub error_gain: Option<f64>,
    /// σ = cᵀ(x − x_d) (eq. 2) and σ̇; `None` without a sliding-mode controller.
    pub sigma: Option<Jet>,
    /// The whole closed-loop state, flat, in the order of
    /// [`dobc_core::OdeState::for_each_component`] (plant, observer,
    /// controller): for claims whose bound reads observer or adaptive
    /// states (the observers' error Lyapunov functions,
    /// [`crate::observer_error`]).
    pub state: Vec<f64>,
}

impl<const N: usize> PointSignals<N> {
    /// The observer error d̃ = d − d̂ (d̂ = 0 without an observer) and its rate.
    pub fn d_tilde(&self) -> Jet {
        match self.d_hat {
            Some(d_hat) => self.d - d_hat,
            None => self.d,
        }
    }
}

/// What a claim states about V̇ at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// V̇ ≤ B, and V is a Lyapunov function: V̇ ≤ 0 is promised as well
    /// (Theorem 1 for constant d, eq. 19: B = −η σ s(σ)). A design whose B
    /// is positive (η ≤ 0) fails on V̇ > 0.
    Decrease(f64),
    /// V̇ ≤ B with B allowed to be positive: the input-to-state form for a
    /// time-varying d, B = −η σ s(σ) + |d̃| |ḋ| ([method §5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229)).
    InputToState(f64),
    /// The claim says nothing here (for Theorem 2 with sat: inside the
    /// boundary layer |σ| < φ only ultimate boundedness holds).
    NotClaimed,
}

impl Bound {
    /// The bound's value, if one is claimed.
    pub fn value(&self) -> Option<f64> {
        match *self {
            Bound::Decrease(b) | Bound::InputToState(b) => Some(b),
            Bound::NotClaimed => None,
        }
    }
}

/// Why a claim cannot be evaluated on a closed loop.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
pub enum ClaimError {
    /// The claim needs a signal this loop does not produce.
    #[error("claim `{claim}` needs the signal `{signal}`, which this closed loop does not produce")]
    MissingSignal {
        /// The claim.
        claim: String,
        /// The signal (σ needs a sliding-mode controller).
        signal: &'static str,
    },
    /// The claim reads the controller state by position (Theorem 2: Ŵ, ε̂,
    /// ρ̂) and this loop's controller state has another size.
    #[error(
        "claim `{claim}` expects a controller state of {expected} components (W_hat, eps_hat, rho_hat), found {found}"
    )]
    StateLayout {
        /// The claim.
        claim: String,
        /// Components expected (K·n + 1 + p).
        expected: usize,
        /// Components found.
        found: usize,
    },
}

/// A Lyapunov function V over the closed-loop state `S`, with the bound its
/// theorem states for V̇ (a *claim*, [method §9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)).
///
/// V is given as a sum of terms V = Σ Vₖ computed in the generic scalar `T`,
/// so that the checker gets V̇ₖ exactly by evaluating on dual numbers; the
/// sizes |V̇ₖ| set the rounding scale of the comparison. The bound is read
/// from the point's signals in `f64`.
pub trait LyapunovFunction<T: Scalar, S, const N: usize> {
    /// A one-line statement of the claim (for reports).
    fn describe(&self) -> String;

    /// Pushes the terms Vₖ of V at `(t, state)`, given the closed loop's
    /// signals evaluated there.
    fn terms(&self, t: T, state: &S, signals: &LoopOutput<T, N>, out: &mut dyn FnMut(T)) -> Result<(), ClaimError>;

    /// The claimed bound on V̇ at a point.
    fn bound(&self, at: &PointSignals<N>) -> Bound;

    /// True when the switching law is discontinuous on σ = 0 (s = sign):
    /// along a run, V then chatters by O(h²) around the surface, and the
    /// trajectory checker allows for it (see [`crate::check_trajectory`]).
    fn discontinuous_switching(&self) -> bool {
        false
    }
}

/// Whether the disturbance is constant (Theorem 1 as stated, eq. 3) or
/// time-varying (only the input-to-state bound holds).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DisturbanceClass {
    /// ḋ = 0: V̇ ≤ −η σ s(σ) (eq. 19).
    Constant,
    /// ḋ ≠ 0: V̇ ≤ −η σ s(σ) + |d̃| |ḋ|.
    TimeVarying,
}

/// Theorem 1's claim for the eq. (14) controller with an observer obeying
/// eq. (13):
///
/// ```text
/// V = ½σ² + ½d̃²,   d̃ = d − d̂
/// V̇ = −(√λ|d̃| − |cᵀg2||σ|/(2√λ))² − η σ s(σ) ≤ −η σ s(σ)      (18)–(19), κ = 1/4
/// ```
///
/// for constant d ([`DisturbanceClass::Constant`], a [`Bound::Decrease`]),
/// and V̇ ≤ −η σ s(σ) + |d̃||ḋ| for time-varying d
/// ([`DisturbanceClass::TimeVarying`], [`Bound::InputToState`]). η and s are
/// the claimed design's: a controller built outside the theorem (κ < 1/4,
/// η ≤ 0) is stated with its own η and refuted by the checker. Without an
/// observer, d̂ = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Theorem1<W> {
    eta: f64,
    switching: W,
    disturbance: DisturbanceClass,
}

impl<W: SwitchingLaw<f64>> Theorem1<W> {
    /// The claim for reaching gain η (finite; η ≤ 0 is allowed so that such a
    /// design can be refuted) and switching law s.
    pub fn new(eta: f64, switching: W, disturbance: DisturbanceClass) -> Result<Self, ParameterError> {
        require_finite("eta", eta)?;
        Ok(Self {
            eta,
            switching,
            disturbance,
        })
    }

    /// Theorem 1 as stated (constant d): V̇ ≤ −η σ s(σ) ≤ 0.
    pub fn constant_disturbance(eta: f64, switching: W) -> Result<Self, ParameterError> {
        Self::new(eta, switching, DisturbanceClass::Constant)
    }

    /// The input-to-state form for time-varying d: V̇ ≤ −η σ s(σ) + |d̃||ḋ|.
    pub fn time_varying_disturbance(eta: f64, switching: W) -> Result<Self, ParameterError> {
        Self::new(eta, switching, DisturbanceClass::TimeVarying)
    }

    /// η.
    pub fn eta(&self) -> f64 {
        self.eta
    }

    /// The disturbance class the claim is stated for.
    pub fn disturbance(&self) -> DisturbanceClass {
        self.disturbance
    }
}

impl<T: Scalar, const N: usize, OS, CS, W: SwitchingLaw<f64>> LyapunovFunction<T, LoopState<T, N, OS, CS>, N>
    for Theorem1<W>
{
    fn describe(&self) -> String {
        let bound = match self.disturbance {
            DisturbanceClass::Constant => "dV/dt <= -eta sigma s(sigma) <= 0 (Theorem 1, eq. 19, constant d)",
            DisturbanceClass::TimeVarying => {
                "dV/dt <= -eta sigma s(sigma) + |d~| |d'| (input-to-state form, time-varying d)"
            }
        };
        format!("V = sigma^2/2 + d~^2/2, {bound}, eta = {}", self.eta)
    }

    fn terms(
        &self,
        _t: T,
        _state: &LoopState<T, N, OS, CS>,
        signals: &LoopOutput<T, N>,
        out: &mut dyn FnMut(T),
    ) -> Result<(), ClaimError> {
        let sigma = signals.sigma.ok_or_else(|| ClaimError::MissingSignal {
            claim: "Theorem 1".into(),
            signal: "sigma",
        })?;
        let d_tilde = signals.d - signals.d_hat.unwrap_or_else(T::zero);
        let half = dobc_core::lit::<T>(0.5);
        out(half * sigma * sigma);
        out(half * d_tilde * d_tilde);
        Ok(())
    }

    fn bound(&self, at: &PointSignals<N>) -> Bound {
        let Some(sigma) = at.sigma else {
            return Bound::NotClaimed;
        };
        // −σ r(σ), r = η s(σ) for the constant-rate law (eq. 19).
        let reaching = -sigma.value * self.switching.reaching(self.eta, sigma.value);
        match self.disturbance {
            DisturbanceClass::Constant => Bound::Decrease(reaching),
            DisturbanceClass::TimeVarying => Bound::InputToState(reaching + at.d_tilde().value.abs() * at.d.rate.abs()),
        }
    }

    fn discontinuous_switching(&self) -> bool {
        self.switching.boundary_layer().is_none()
    }
}
