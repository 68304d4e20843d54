//! Eq. (26): the update law of the RBF weights Ŵ.

use crate::adaptive_laws::{Modification, require_symmetric_positive_definite};
use alloc::format;
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{
    AdaptiveLaw, ParameterError, Scalar, ToScalar, cast, cast_matrix, lit, require_finite, require_positive, to_f64,
};

/// The default transition layer ε of the projection.
const DEFAULT_PROJECTION_LAYER: f64 = 0.1;

/// What eq. (26) reads at one evaluation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightSignal<T: Scalar, const K: usize, const N: usize> {
    /// σ = cᵀ(x − x_d).
    pub sigma: T,
    /// The basis φ(x) ∈ R^K of the approximator.
    pub features: SVector<T, K>,
    /// The surface coefficients c.
    pub c: SVector<T, N>,
}

/// The weight law of eq. (26), Ŵ ∈ R^{K×n}:
///
/// ```text
/// Ŵ̇ = Γ φ(x) cᵀ σ                                  (26)
/// ```
///
/// with Γ ∈ R^{K×K} symmetric positive definite. Options (off by default):
///
/// - dead zone and leakage ([`Modification`]): Ŵ̇ = Γ (φcᵀσ·1{|σ| ≥ δ} − ν Ŵ);
/// - projection onto ‖Ŵ‖_F ≤ M (the set Ω_f of eq. 23), in the smooth form
///   of the Lavretsky–Wise projection operator: with
///   f(Ŵ) = ((1 + ε)‖Ŵ‖²_F − M²) / (ε M²) (0 at ‖Ŵ‖_F = M/√(1+ε), 1 at M),
///   when f > 0 and the unprojected rate τ points outward (⟨Ŵ, τ⟩_F > 0),
///   the rate is τ − f(Ŵ) ΓŴ ⟨Ŵ, τ⟩_F / ⟨Ŵ, ΓŴ⟩_F. On ‖Ŵ‖_F = M the
///   outward part is removed entirely (d‖Ŵ‖²/dt ≤ 0), so ‖Ŵ‖_F ≤ M for all
///   t; tr(W̃ᵀΓ⁻¹W̃̇) is not made worse for any ‖W*‖_F ≤ M/√(1+ε). Because
///   the rate is continuous in Ŵ (not switched on at the boundary), a
///   fixed-step integrator keeps the bound up to its local error instead of
///   overshooting by one step's worth of outward motion. The layer ε ∈ (0, 1]
///   defaults to 0.1 ([`WeightLaw::with_projection`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WeightLaw<T: Scalar, const K: usize> {
    gamma: SMatrix<T, K, K>,
    modification: Modification<T>,
    max_norm: Option<T>,
    layer: T,
}

impl<T: Scalar, const K: usize> WeightLaw<T, K> {
    /// Eq. (26) with gain Γ, checked symmetric positive definite (named
    /// `gamma`).
    pub fn new(gamma: SMatrix<T, K, K>) -> Result<Self, ParameterError> {
        require_symmetric_positive_definite("gamma", &gamma)?;
        Ok(Self {
            gamma,
            modification: Modification::none(),
            max_norm: None,
            layer: lit(DEFAULT_PROJECTION_LAYER),
        })
    }

    /// Eq. (26) with Γ = `scale` · I (scale finite and > 0, named `gamma`).
    pub fn scaled_identity(scale: T) -> Result<Self, ParameterError> {
        require_positive("gamma", to_f64(scale))?;
        Self::new(SMatrix::identity() * scale)
    }

    /// A gain outside Theorem 2 (for example Γ = 0, which freezes Ŵ): only
    /// finiteness is checked. A controller built from it makes no stability
    /// promise.
    pub fn outside_theorem(gamma: SMatrix<T, K, K>) -> Result<Self, ParameterError> {
        for (n, v) in gamma.iter().enumerate() {
            require_finite(&format!("gamma[{}][{}]", n % K, n / K), to_f64(*v))?;
        }
        Ok(Self {
            gamma,
            modification: Modification::none(),
            max_norm: None,
            layer: lit(DEFAULT_PROJECTION_LAYER),
        })
    }

    /// Sets the dead zone and leakage.
    pub fn with_modification(mut self, modification: Modification<T>) -> Self {
        self.modification = modification;
        self
    }

    /// Adds the projection onto ‖Ŵ‖_F ≤ `max_norm` (finite, > 0; named
    /// `max_norm`) with the default layer ε = 0.1: it starts to act at
    /// ‖Ŵ‖_F = M/√1.1 ≈ 0.953 M.
    pub fn with_projection(self, max_norm: T) -> Result<Self, ParameterError> {
        self.with_projection_layer(max_norm, lit(DEFAULT_PROJECTION_LAYER))
    }

    /// Adds the projection onto ‖Ŵ‖_F ≤ `max_norm` with transition layer
    /// `layer` = ε ∈ (0, 1] (named `max_norm`, `projection_layer`).
    pub fn with_projection_layer(mut self, max_norm: T, layer: T) -> Result<Self, ParameterError> {
        require_positive("max_norm", to_f64(max_norm))?;
        let e = to_f64(layer);
        if !(e.is_finite() && e > 0.0 && e <= 1.0) {
            return Err(ParameterError::new("projection_layer", e, "in (0, 1]"));
        }
        self.max_norm = Some(max_norm);
        self.layer = layer;
        Ok(self)
    }

    /// Γ.
    pub fn gamma(&self) -> &SMatrix<T, K, K> {
        &self.gamma
    }

    /// The dead zone and leakage.
    pub fn modification(&self) -> &Modification<T> {
        &self.modification
    }

    /// The projection bound M, if any.
    pub fn max_norm(&self) -> Option<T> {
        self.max_norm
    }
}

impl<T: Scalar, const K: usize, const N: usize> AdaptiveLaw<T, WeightSignal<T, K, N>> for WeightLaw<T, K> {
    type State = SMatrix<T, K, N>;

    fn initial_state(&self) -> SMatrix<T, K, N> {
        SMatrix::zeros()
    }

    #[inline]
    fn rate(&self, input: &WeightSignal<T, K, N>, w: &SMatrix<T, K, N>) -> SMatrix<T, K, N> {
        let mut tau = if self.modification.learns(input.sigma) {
            self.gamma * input.features * input.c.transpose() * input.sigma
        } else {
            SMatrix::zeros()
        };
        if let Some(nu) = self.modification.leakage() {
            tau -= self.gamma * w * nu;
        }
        if let Some(m) = self.max_norm {
            let m2 = m * m;
            let f = ((T::one() + self.layer) * w.norm_squared() - m2) / (self.layer * m2);
            if f > T::zero() {
                let outward = w.dot(&tau);
                if outward > T::zero() {
                    let gw = self.gamma * w;
                    let weight = w.dot(&gw);
                    if weight > T::zero() {
                        tau -= gw * (f * outward / weight);
                    }
                }
            }
        }
        tau
    }
}

impl<T: Scalar, const K: usize> ToScalar for WeightLaw<T, K> {
    type With<U: Scalar> = WeightLaw<U, K>;
    /// Rebuilds the law over `U`: a Γ that was symmetric positive definite
    /// must stay so; one built [`WeightLaw::outside_theorem`] stays outside.
    fn to_scalar<U: Scalar>(&self) -> Result<WeightLaw<U, K>, ParameterError> {
        let gamma = cast_matrix(&self.gamma);
        let law = if require_symmetric_positive_definite("gamma", &self.gamma).is_ok() {
            WeightLaw::new(gamma)?
        } else {
            WeightLaw::outside_theorem(gamma)?
        };
        let law = law.with_modification(self.modification.to_scalar()?);
        match self.max_norm {
            Some(m) => law.with_projection_layer(cast(m), cast(self.layer)),
            None => Ok(law),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dobc_core::nalgebra::Vector2;

    fn signal(sigma: f64) -> WeightSignal<f64, 3, 2> {
        WeightSignal {
            sigma,
            features: SVector::<f64, 3>::new(0.2, 0.5, 1.0),
            c: Vector2::new(1.0, 2.0),
        }
    }

    #[test]
    fn projection_is_tangent_on_the_boundary() {
        let law = WeightLaw::<f64, 3>::scaled_identity(2.0)
            .unwrap()
            .with_projection(1.0)
            .unwrap();
        // Ŵ on the sphere, pointing along the unprojected rate: outward.
        let free = WeightLaw::<f64, 3>::scaled_identity(2.0).unwrap();
        let tau = free.rate(&signal(0.3), &SMatrix::zeros());
        let w = tau / tau.norm();
        let r = law.rate(&signal(0.3), &w);
        assert!(w.dot(&r).abs() < 1e-14, "radial part {}", w.dot(&r));
        // Inward rate (σ < 0) is left alone.
        assert_eq!(law.rate(&signal(-0.3), &w), free.rate(&signal(-0.3), &w));
    }

    #[test]
    fn dead_zone_and_leakage() {
        let m = Modification::none()
            .with_dead_zone(0.05)
            .unwrap()
            .with_leakage(0.5)
            .unwrap();
        let law = WeightLaw::<f64, 3>::scaled_identity(2.0).unwrap().with_modification(m);
        let w = SMatrix::<f64, 3, 2>::repeat(1.0);
        assert_eq!(law.rate(&signal(0.01), &w), -w);
        let want = signal(0.1).features * signal(0.1).c.transpose() * 0.2 - w;
        assert!((law.rate(&signal(0.1), &w) - want).norm() < 1e-15);
    }

    #[test]
    fn gains_are_checked() {
        assert_eq!(WeightLaw::<f64, 2>::scaled_identity(0.0).unwrap_err().name, "gamma");
        assert_eq!(
            WeightLaw::<f64, 2>::new(SMatrix::from_row_slice(&[1.0, 0.0, 1.0, 1.0]))
                .unwrap_err()
                .name,
            "gamma[0][1]"
        );
        assert_eq!(
            WeightLaw::<f64, 2>::scaled_identity(1.0)
                .unwrap()
                .with_projection(-1.0)
                .unwrap_err()
                .name,
            "max_norm"
        );
        WeightLaw::<f64, 2>::outside_theorem(SMatrix::zeros()).unwrap();
    }
}
