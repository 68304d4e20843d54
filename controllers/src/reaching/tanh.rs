//! s(σ) = tanh(σ/φ): a smooth boundary layer.

use dobc_core::{ParameterError, Scalar, SwitchingLaw, ToScalar, cast, require_positive, to_f64};

/// The smooth switching function s(σ) = tanh(σ/φ), φ > 0:
///
/// $$s(\sigma) = \tanh(\sigma/\phi), \qquad r(\sigma) = \eta \tanh(\sigma/\phi)$$
///
/// Like sat(σ/φ) of eq. (40) it is linear near σ = 0 (slope 1/φ) and tends
/// to sign(σ) outside a layer of width ~φ, but it is smooth everywhere
/// (|s| < 1, so the reaching rate η is approached, never reached: at |σ| = 2φ
/// s = 0.964). With eq. (14), V̇ ≤ −ρ η σ tanh(σ/φ) ≤ 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tanh<T> {
    phi: T,
}

impl<T: Scalar> Tanh<T> {
    /// tanh(σ/φ) with the layer width `phi` (finite, > 0).
    pub fn new(phi: T) -> Result<Self, ParameterError> {
        require_positive("phi", to_f64(phi))?;
        Ok(Self { phi })
    }

    /// The width φ.
    pub fn phi(&self) -> T {
        self.phi
    }
}

impl<T: Scalar> SwitchingLaw<T> for Tanh<T> {
    #[inline]
    fn switch(&self, sigma: T) -> T {
        (sigma / self.phi).tanh()
    }
    #[inline]
    fn boundary_layer(&self) -> Option<T> {
        Some(self.phi)
    }
}

impl<T: Scalar> ToScalar for Tanh<T> {
    type With<U: Scalar> = Tanh<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Tanh<U>, ParameterError> {
        Tanh::new(cast(self.phi))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tanh_is_odd_bounded_and_has_slope_one_over_phi() {
        let s = Tanh::new(0.05_f64).unwrap();
        assert_eq!(s.switch(0.0), 0.0);
        assert_eq!(s.switch(-0.3), -s.switch(0.3));
        assert!(s.switch(10.0) <= 1.0 && s.switch(10.0) > 0.999_999);
        // Near 0, tanh(σ/φ) ≈ σ/φ.
        // tanh(y) = y − y³/3 + …, y = 2e-5.
        assert!((s.switch(1e-6) - 1e-6 / 0.05).abs() < 1e-14);
        assert_eq!(s.reaching(2.0, 0.05), 2.0 * 1.0_f64.tanh());
        assert_eq!(Tanh::new(-1.0).unwrap_err().name, "phi");
        assert_eq!(Tanh::new(f64::NAN).unwrap_err().name, "phi");
        assert!(Tanh::new(1e-60).unwrap().to_scalar::<f32>().is_err());
    }
}
