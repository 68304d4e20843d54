//! The sliding-mode controller for the multi-input class (method §4.1).

use crate::{MultiInputSmcGains, MultiInputSurface};
use dobc_core::multi_input::linalg::{solve, symmetric_eigenvalues};
use dobc_core::multi_input::{mat_mul, mat_vec};
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{
    EvalError, MultiInputAction, MultiInputController, MultiInputControllerInput, ParameterError, ReferencePoint,
    Scalar, SwitchingLaw, ToScalar, lit,
};

/// Eq. (14) in matrix form (method §4.1), on the surface σ = C(x − x_d)
/// ∈ Rᴹ ([`MultiInputSurface`]) with a switching law per channel:
///
/// ```text
/// u = −(C G1)⁻¹ [ C f − C ẋ_d + η ∘ s(σ) + C G2 d̂ + κ Γ Λₛ⁻¹ Γᵀ σ ],   Γ = C G2, Λₛ = ½(L G2 + (L G2)ᵀ)
/// ```
///
/// $$u = -(C G_1)^{-1}\Big[C f - C \dot x_d + \eta \circ s(\sigma) + C G_2 \hat d + \kappa\, \Gamma \Lambda_s^{-1} \Gamma^\top \sigma\Big]$$
///
/// $$V = \tfrac12 \sigma^\top\sigma + \tfrac12 \tilde d^\top \tilde d, \qquad \dot V \le -\textstyle\sum_j \eta_j \sigma_j s_j(\sigma_j) \quad (\kappa \ge \tfrac14)$$
///
/// The channel j's term is `switching[j].reaching(η_j, σ_j)` (η_j s_j(σ_j)
/// for the constant-rate laws; any single-input [`SwitchingLaw`]: sign,
/// sat of eq. 40, tanh, …). Λ = L G2 comes from the observer's estimate
/// ([`dobc_core::MultiInputEstimate::error_gain`]); without it (no
/// observer, or one without first-order error dynamics) the κ term is
/// dropped, and without an estimate d̂ = 0 too.
///
/// A smallest singular value of C G1(x) below
/// [`MultiInputSmcGains::min_singular_value`] is
/// [`EvalError::SingularInputGain`] naming t, x and the value, never a
/// NaN or a huge u.
///
/// Order of evaluation: each bracket entry is
/// ((C f)ⱼ − (C ẋ_d)ⱼ + rⱼ) + ((Γ d̂)ⱼ + (κ term)ⱼ), and for P = 1 the κ
/// term is ((κΓ)Γᵀ σ)/λ: for M = P = 1 the arithmetic of the single-input
/// [`crate::SmcController`] with the linear surface, so that the two
/// loops compute the same values (method §4.1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MultiInputSmc<T: Scalar, const N: usize, const M: usize, W> {
    surface: MultiInputSurface<T, N, M>,
    switching: [W; M],
    gains: MultiInputSmcGains<T, M>,
}

impl<T: Scalar, const N: usize, const M: usize, W> MultiInputSmc<T, N, M, W> {
    /// The controller on `surface` with a switching law per channel and
    /// the gains.
    pub fn new(surface: MultiInputSurface<T, N, M>, switching: [W; M], gains: MultiInputSmcGains<T, M>) -> Self {
        Self {
            surface,
            switching,
            gains,
        }
    }

    /// The controller on the mechanical surface
    /// [`MultiInputSurface::mechanical`]`(lambda)`.
    pub fn mechanical(
        lambda: SVector<T, M>,
        switching: [W; M],
        gains: MultiInputSmcGains<T, M>,
    ) -> Result<Self, ParameterError> {
        Ok(Self::new(MultiInputSurface::mechanical(lambda)?, switching, gains))
    }

    /// The surface.
    pub fn surface(&self) -> &MultiInputSurface<T, N, M> {
        &self.surface
    }

    /// The switching laws, one per channel.
    pub fn switching(&self) -> &[W; M] {
        &self.switching
    }

    /// The gains.
    pub fn gains(&self) -> &MultiInputSmcGains<T, M> {
        &self.gains
    }
}

impl<T: Scalar, const N: usize, const M: usize, const P: usize, W: SwitchingLaw<T>> MultiInputController<T, N, M, P>
    for MultiInputSmc<T, N, M, W>
{
    type State = ();

    fn initial_state(&self, _t0: T, _x0: &SVector<T, N>, _reference: &ReferencePoint<T, N>) {}

    #[inline(always)]
    fn control(
        &self,
        input: &MultiInputControllerInput<'_, T, N, M, P>,
        _state: &(),
    ) -> Result<MultiInputAction<T, M, ()>, EvalError> {
        let (t, x, terms) = (input.t, input.x, input.terms);
        let k = self.surface.evaluate(input, self.gains.min_singular_value())?;
        let (sigma, drift) = (k.sigma, k.drift);
        let eta = self.gains.eta();
        let mut bracket = SVector::<T, M>::from_fn(|j, _| drift[j] + self.switching[j].reaching(eta[j], sigma[j]));
        if let Some(est) = input.estimate {
            let gamma = mat_mul(self.surface.matrix(), &terms.g2);
            let coupling = mat_vec(&gamma, &est.d_hat);
            bracket += match est.error_gain {
                Some(lambda) => coupling + self.coupling_damping(t, x, &gamma, &lambda, &sigma)?,
                None => coupling,
            };
        }
        let Some(v) = solve(&k.input_gain, &bracket) else {
            return Err(EvalError::singular_input_gain(
                t,
                x,
                k.smallest_singular_value,
                self.gains.min_singular_value(),
            ));
        };
        Ok(MultiInputAction {
            u: -v,
            sigma: Some(sigma),
            state_rate: (),
        })
    }
}

impl<T: Scalar, const N: usize, const M: usize, W> MultiInputSmc<T, N, M, W> {
    /// κ Γ Λₛ⁻¹ Γᵀ σ, the matrix form of eq. (14)'s κ |cᵀg2|² σ / λ
    /// (method §4.1); for P = 1 evaluated as ((κΓ)Γᵀ σ)/λ, eq. (14)'s order.
    #[inline(always)]
    fn coupling_damping<const P: usize>(
        &self,
        t: T,
        x: &SVector<T, N>,
        gamma: &SMatrix<T, M, P>,
        lambda: &SMatrix<T, P, P>,
        sigma: &SVector<T, M>,
    ) -> Result<SVector<T, M>, EvalError> {
        let kappa = self.gains.kappa();
        if P == 1 {
            let k_gamma = gamma * kappa;
            let weight = mat_mul(&k_gamma, &gamma.transpose());
            return Ok(mat_vec(&weight, sigma) / lambda[(0, 0)]);
        }
        let symmetric = (lambda + lambda.transpose()) * lit::<T>(0.5);
        match solve(&symmetric, &mat_vec(&gamma.transpose(), sigma)) {
            Some(y) => Ok(mat_vec(gamma, &y) * kappa),
            None => Err(EvalError::observer_gain_not_positive_definite(
                t,
                x,
                symmetric_eigenvalues(&symmetric)[0],
            )),
        }
    }
}

impl<T: Scalar, const N: usize, const M: usize, W: ToScalar> ToScalar for MultiInputSmc<T, N, M, W> {
    type With<U: Scalar> = MultiInputSmc<U, N, M, W::With<U>>;
    fn to_scalar<U: Scalar>(&self) -> Result<Self::With<U>, ParameterError> {
        let mut converted = self.switching.each_ref().map(|w| w.to_scalar::<U>());
        if let Some(Err(e)) = converted.iter_mut().find(|r| r.is_err()) {
            return Err(e.clone());
        }
        let switching = converted.map(|r| match r {
            Ok(w) => w,
            // Every entry is `Ok`: the first `Err` returned above.
            Err(_) => unreachable!("checked above"),
        });
        Ok(MultiInputSmc::new(
            self.surface.to_scalar()?,
            switching,
            self.gains.to_scalar()?,
        ))
    }
}
