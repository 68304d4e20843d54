//! The nominal plant a scenario names, built for the checks: its f, g1, g2
//! enter the bounds (λ = l·g2, the gyro's steady u), and the exponent of
//! the open-loop gyro is taken on it.

use super::error::DesignError;
use dobc_core::nalgebra::SVector;
use dobc_core::{CompanionTerms, Plant, Scalar, lit};
use dobc_plants::{Gyro, GyroParameters, InvertedPendulum, PendulumParameters};
use dobc_scenarios::{N, PlantSpec};

/// One of the built-in plants ([method §6](dobc_core::method#6-plants)),
/// as the spec's `[plant]` table names it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpecPlant<T> {
    /// The inverted pendulum (eq. 39).
    Pendulum(InvertedPendulum<T>),
    /// The gyro (eq. 41, nominal part).
    Gyro(Gyro<T>),
}

impl<T: Scalar> SpecPlant<T> {
    /// The plant of `spec`; a parameter its constructor refuses is an error
    /// under `plant`.
    pub fn new(spec: &PlantSpec) -> Result<Self, DesignError> {
        let refused = |e: dobc_core::ParameterError| DesignError::new("plant", e.to_string());
        Ok(match *spec {
            PlantSpec::Pendulum {
                gravity,
                cart_mass,
                pole_mass,
                half_length,
            } => SpecPlant::Pendulum(
                InvertedPendulum::new(PendulumParameters {
                    gravity: lit(gravity),
                    cart_mass: lit(cart_mass),
                    pole_mass: lit(pole_mass),
                    half_length: lit(half_length),
                })
                .map_err(refused)?,
            ),
            PlantSpec::Gyro { alpha_sq, c1, c2 } => SpecPlant::Gyro(
                Gyro::new(GyroParameters {
                    alpha_sq: lit(alpha_sq),
                    c1: lit(c1),
                    c2: lit(c2),
                })
                .map_err(refused)?,
            ),
            PlantSpec::Arm { .. } => {
                return Err(DesignError::new(
                    "plant.kind",
                    "the paper's checks are for its two plants (pendulum, gyro); the arm is not among them",
                ));
            }
        })
    }
}

impl<T: Scalar> Plant<T, N> for SpecPlant<T> {
    type Terms = CompanionTerms<T, N>;

    fn terms(&self, x: &SVector<T, N>) -> CompanionTerms<T, N> {
        match self {
            SpecPlant::Pendulum(p) => p.terms(x),
            SpecPlant::Gyro(p) => p.terms(x),
        }
    }
}
