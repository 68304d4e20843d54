//! Every switching and reaching law, chosen at run time (scenario files).

use crate::reaching::{Exponential, PowerRate, Tanh};
use dobc_core::{ParameterError, Saturation, Scalar, Sign, Switching, SwitchingLaw, ToScalar};

/// One of the built-in switching and reaching laws, chosen at run time:
/// one branch per call. For sign and sat(σ/φ) every value is the one
/// [`dobc_core::Switching`] gives, bit for bit (the same operations in the
/// same order).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ReachingLaw<T> {
    /// r = η sign(σ).
    Sign,
    /// r = η sat(σ/φ) (eq. 40).
    Saturation(Saturation<T>),
    /// r = η tanh(σ/φ).
    Tanh(Tanh<T>),
    /// r = η |σ|^α sign σ (Gao & Hung 1993).
    PowerRate(PowerRate<T>),
    /// r = η s(σ) + kσ with s = sign or sat(σ/φ) (Gao & Hung 1993).
    Exponential(Exponential<T, Switching<T>>),
}

impl<T: Scalar> From<Switching<T>> for ReachingLaw<T> {
    fn from(s: Switching<T>) -> Self {
        match s {
            Switching::Sign => ReachingLaw::Sign,
            Switching::Saturation(s) => ReachingLaw::Saturation(s),
        }
    }
}

impl<T: Scalar> SwitchingLaw<T> for ReachingLaw<T> {
    #[inline]
    fn switch(&self, sigma: T) -> T {
        match self {
            ReachingLaw::Sign => Sign.switch(sigma),
            ReachingLaw::Saturation(s) => s.switch(sigma),
            ReachingLaw::Tanh(s) => s.switch(sigma),
            ReachingLaw::PowerRate(s) => s.switch(sigma),
            ReachingLaw::Exponential(s) => s.switch(sigma),
        }
    }
    #[inline]
    fn boundary_layer(&self) -> Option<T> {
        match self {
            ReachingLaw::Sign => None,
            ReachingLaw::Saturation(s) => Some(s.phi()),
            ReachingLaw::Tanh(s) => Some(s.phi()),
            ReachingLaw::PowerRate(s) => s.boundary_layer(),
            ReachingLaw::Exponential(s) => s.boundary_layer(),
        }
    }
    #[inline]
    fn reaching(&self, eta: T, sigma: T) -> T {
        match self {
            ReachingLaw::Sign => Sign.reaching(eta, sigma),
            ReachingLaw::Saturation(s) => s.reaching(eta, sigma),
            ReachingLaw::Tanh(s) => s.reaching(eta, sigma),
            ReachingLaw::PowerRate(s) => s.reaching(eta, sigma),
            ReachingLaw::Exponential(s) => s.reaching(eta, sigma),
        }
    }
}

impl<T: Scalar> ToScalar for ReachingLaw<T> {
    type With<U: Scalar> = ReachingLaw<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<ReachingLaw<U>, ParameterError> {
        Ok(match self {
            ReachingLaw::Sign => ReachingLaw::Sign,
            ReachingLaw::Saturation(s) => ReachingLaw::Saturation(s.to_scalar()?),
            ReachingLaw::Tanh(s) => ReachingLaw::Tanh(s.to_scalar()?),
            ReachingLaw::PowerRate(s) => ReachingLaw::PowerRate(s.to_scalar()?),
            ReachingLaw::Exponential(s) => ReachingLaw::Exponential(s.to_scalar()?),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_and_sat_give_the_core_values_bit_for_bit() {
        let sat = Saturation::new(0.05).unwrap();
        for sigma in [-1.0_f64, -0.03, -1e-9, 0.0, 1e-9, 0.017, 0.05, 2.0] {
            for (core, ours) in [
                (Switching::Sign, ReachingLaw::Sign),
                (Switching::Saturation(sat), ReachingLaw::Saturation(sat)),
            ] {
                assert_eq!(
                    core.reaching(1.0_f64, sigma).to_bits(),
                    ours.reaching(1.0_f64, sigma).to_bits()
                );
                assert_eq!(core.switch(sigma).to_bits(), ours.switch(sigma).to_bits());
                assert_eq!(ReachingLaw::from(core), ours);
            }
        }
        let e = ReachingLaw::Exponential(Exponential::new(2.0, Switching::Saturation(sat)).unwrap());
        assert_eq!(e.boundary_layer(), Some(0.05));
        assert_eq!(e.to_scalar::<f32>().unwrap().boundary_layer(), Some(0.05_f32));
    }
}
