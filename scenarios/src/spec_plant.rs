//! One type for the paper's two plants a scenario file names (method §7):
//! the inverted pendulum of its first example and the gyro of its second,
//! chosen at run time (both of state size 2; the arm, of 3, is its own
//! loop type).
//!
//! The runner builds one closed loop per scalar type instead of one per
//! plant; [`SpecPlant::terms`] is one match per evaluation, and each arm
//! calls the typed plant: the numbers are the typed plant's, bit for bit.

use dobc_core::nalgebra::SVector;
use dobc_core::{CompanionTerms, ParameterError, Plant, Scalar, ToScalar};
use dobc_plants::{Gyro, InvertedPendulum};

use crate::build::N;

/// A built-in plant, dispatched at run time (see the module documentation).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpecPlant<T: Scalar> {
    /// The inverted pendulum on a cart (method §7, Example 1).
    Pendulum(InvertedPendulum<T>),
    /// The gyro (method §7, Example 2).
    Gyro(Gyro<T>),
}

impl<T: Scalar> Plant<T, N> for SpecPlant<T> {
    type Terms = CompanionTerms<T, N>;

    #[inline(always)]
    fn terms(&self, x: &SVector<T, N>) -> CompanionTerms<T, N> {
        match self {
            SpecPlant::Pendulum(p) => p.terms(x),
            SpecPlant::Gyro(p) => p.terms(x),
        }
    }
}

/// Each arm's own conversion (the LQR design linearises the plant on dual
/// numbers through it, method §10.6).
impl<T: Scalar> ToScalar for SpecPlant<T> {
    type With<U: Scalar> = SpecPlant<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<SpecPlant<U>, ParameterError> {
        Ok(match self {
            SpecPlant::Pendulum(p) => SpecPlant::Pendulum(p.to_scalar()?),
            SpecPlant::Gyro(p) => SpecPlant::Gyro(p.to_scalar()?),
        })
    }
}
