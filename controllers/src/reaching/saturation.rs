//! The boundary-layer switching law s(σ) = sat(σ/φ) of eq. (40).

use dobc_core::{ParameterError, Scalar, SwitchingLaw, ToScalar, cast, require_positive, to_f64};

/// s(σ) = sat(σ/φ) (eq. 40): σ/φ inside the layer |σ| ≤ φ, sign(σ) outside.
///
/// $$\operatorname{sat}(\sigma/\phi) = \begin{cases} \sigma/\phi, & |\sigma| \le \phi \\\\ \operatorname{sign}(\sigma), & |\sigma| > \phi \end{cases} \qquad (40)$$
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Saturation<T> {
    phi: T,
}

impl<T: Scalar> Saturation<T> {
    /// A boundary layer of width `phi` (finite, > 0).
    pub fn new(phi: T) -> Result<Self, ParameterError> {
        require_positive("phi", to_f64(phi))?;
        Ok(Self { phi })
    }
    /// The width φ.
    pub fn phi(&self) -> T {
        self.phi
    }
}

impl<T: Scalar> SwitchingLaw<T> for Saturation<T> {
    #[inline]
    fn switch(&self, sigma: T) -> T {
        // Clamped to [−1, 1] as `f64::clamp` does it, one bound after the
        // other (a `maxsd` and a `minsd` for f64), where simba's `clamp`
        // nests the two tests; the same value for every σ, NaN included.
        let s = sigma / self.phi;
        let s = if s < -T::one() { -T::one() } else { s };
        if s > T::one() { T::one() } else { s }
    }
    #[inline]
    fn boundary_layer(&self) -> Option<T> {
        Some(self.phi)
    }
}

impl<T: Scalar> ToScalar for Saturation<T> {
    type With<U: Scalar> = Saturation<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<Saturation<U>, ParameterError> {
        Saturation::new(cast(self.phi))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sat_values() {
        let s = Saturation::new(0.05).unwrap();
        assert!((s.switch(0.025_f64) - 0.5).abs() < 1e-15);
        assert_eq!(s.switch(1.0), 1.0);
        assert_eq!(s.switch(-1.0), -1.0);
        assert_eq!(Saturation::new(0.0).unwrap_err().name, "phi");
    }

    #[test]
    fn sat_is_f64_clamp_bit_for_bit() {
        // The records stay bit-identical: every σ/φ, the bounds, ±0, ±∞ and
        // NaN give f64::clamp's bits (the form simba's `clamp` gave before).
        let s = Saturation::new(0.5).unwrap();
        for sigma in [
            -1e300, -1.0, -0.5, -0.25, -1e-300, -0.0, 0.0, 1e-300, 0.25, 0.5, 1.0, 1e300,
        ] {
            let want = (sigma / 0.5_f64).clamp(-1.0, 1.0);
            let before = dobc_core::nalgebra::RealField::clamp(sigma / 0.5_f64, -1.0, 1.0);
            assert_eq!(s.switch(sigma).to_bits(), want.to_bits(), "sigma = {sigma}");
            assert_eq!(s.switch(sigma).to_bits(), before.to_bits(), "sigma = {sigma}");
        }
        for sigma in [f64::INFINITY, f64::NEG_INFINITY] {
            assert_eq!(s.switch(sigma), sigma.signum());
        }
        assert!(s.switch(f64::NAN).is_nan());
        assert!(dobc_core::nalgebra::RealField::clamp(f64::NAN, -1.0, 1.0).is_nan());
    }

    #[test]
    fn conversion_checks_the_width_again() {
        let sat = Saturation::new(0.05_f64).unwrap().to_scalar::<f32>().unwrap();
        assert_eq!(sat.phi(), 0.05_f32);
        // A width positive in f64 that underflows to 0 in f32 is refused.
        assert!(Saturation::new(1e-60_f64).unwrap().to_scalar::<f32>().is_err());
    }
}
