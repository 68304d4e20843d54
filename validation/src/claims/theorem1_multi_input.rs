//! Theorem 1 in matrix form ([method §4.1](dobc_core::method#41-multi-input-systems)): V = ½σᵀσ + ½d̃ᵀd̃ over the
//! multi-input loop of the matrix eq. (14) with an observer whose error
//! obeys d̃̇ = −Λ d̃, Λₛ ≻ 0.

use crate::checker::claim::{Bound, ClaimError};
use crate::checker::multi_input::claim::{MultiInputLyapunovFunction, MultiInputPointSignals};
use crate::claims::disturbance_class::DisturbanceClass;
use dobc_core::nalgebra::SVector;
use dobc_core::{LoopState, MultiInputOutput, ParameterError, Scalar, SwitchingLaw, lit, require_finite};

/// The matrix Theorem 1's claim for [`dobc_controllers::MultiInputSmc`]
/// with an observer obeying the matrix eq. (13) (method §4.1):
///
/// ```text
/// V = ½σᵀσ + ½d̃ᵀd̃,   V̇ = −Σⱼ ηⱼ σⱼ sⱼ(σⱼ) − Q(σ, d̃),
/// Q = wᵀΛₛw + (κ − ¼) σᵀΓΛₛ⁻¹Γᵀσ ≥ 0 for κ ≥ ¼,   w = d̃ − ½Λₛ⁻¹Γᵀσ
/// ```
///
/// so V̇ ≤ −Σⱼ ηⱼ σⱼ sⱼ(σⱼ) for constant d ([`DisturbanceClass::Constant`],
/// a [`Bound::Decrease`]), and V̇ ≤ −Σⱼ ηⱼ σⱼ sⱼ(σⱼ) + ‖d̃‖‖ḋ‖ for a
/// time-varying d ([`Bound::InputToState`]). The channel j's term is
/// `switching[j].reaching(eta[j], σⱼ)`, the controller's own. η and s are
/// the claimed design's; a controller built outside the theorem (κ < 1/4)
/// is refuted by the checker. Without an observer, d̂ = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputTheorem1<W, const M: usize> {
    eta: SVector<f64, M>,
    switching: [W; M],
    disturbance: DisturbanceClass,
}

impl<W: SwitchingLaw<f64>, const M: usize> MultiInputTheorem1<W, M> {
    /// The claim for reaching gains η (each finite, named `eta[j]`; ηⱼ ≤ 0
    /// is allowed so that such a design can be refuted) and a switching
    /// law per channel.
    pub fn new(eta: SVector<f64, M>, switching: [W; M], disturbance: DisturbanceClass) -> Result<Self, ParameterError> {
        for (j, v) in eta.iter().enumerate() {
            require_finite(&format!("eta[{j}]"), *v)?;
        }
        Ok(Self {
            eta,
            switching,
            disturbance,
        })
    }

    /// η.
    pub fn eta(&self) -> &SVector<f64, M> {
        &self.eta
    }

    /// The disturbance class the claim is stated for.
    pub fn disturbance(&self) -> DisturbanceClass {
        self.disturbance
    }
}

impl<T, const N: usize, const M: usize, const P: usize, OS, CS, W>
    MultiInputLyapunovFunction<T, LoopState<T, N, OS, CS>, N, M, P> for MultiInputTheorem1<W, M>
where
    T: Scalar,
    W: SwitchingLaw<f64>,
{
    fn describe(&self) -> String {
        let bound = match self.disturbance {
            DisturbanceClass::Constant => {
                "dV/dt <= -sum_j eta_j sigma_j s_j(sigma_j) <= 0 (matrix Theorem 1, constant d)"
            }
            DisturbanceClass::TimeVarying => {
                "dV/dt <= -sum_j eta_j sigma_j s_j(sigma_j) + |d~| |d'| (input-to-state form, time-varying d)"
            }
        };
        format!(
            "V = sigma^T sigma/2 + d~^T d~/2, {bound}, eta = {:?}",
            self.eta.as_slice()
        )
    }

    fn terms(
        &self,
        _t: T,
        _state: &LoopState<T, N, OS, CS>,
        signals: &MultiInputOutput<T, N, M, P>,
        out: &mut dyn FnMut(T),
    ) -> Result<(), ClaimError> {
        let sigma = signals.sigma.ok_or_else(|| ClaimError::MissingSignal {
            claim: "matrix Theorem 1".into(),
            signal: "sigma",
        })?;
        let d_tilde = match signals.d_hat {
            Some(d_hat) => signals.d - d_hat,
            None => signals.d,
        };
        let half = lit::<T>(0.5);
        for s in sigma.iter() {
            out(half * *s * *s);
        }
        for e in d_tilde.iter() {
            out(half * *e * *e);
        }
        Ok(())
    }

    fn bound(&self, at: &MultiInputPointSignals<N, M, P>) -> Bound {
        let Some(sigma) = at.sigma else {
            return Bound::NotClaimed;
        };
        let reaching = -(0..M)
            .map(|j| sigma.value[j] * self.switching[j].reaching(self.eta[j], sigma.value[j]))
            .sum::<f64>();
        match self.disturbance {
            DisturbanceClass::Constant => Bound::Decrease(reaching),
            DisturbanceClass::TimeVarying => {
                Bound::InputToState(reaching + at.d_tilde().value.norm() * at.d.rate.norm())
            }
        }
    }
}
