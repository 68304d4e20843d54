//! A quadrotor's attitude under the small-angle assumption (N = 6,
//! M = P = 3; [method §6.3](dobc_core::method#63-quadrotor-attitude)).

use dobc_core::nalgebra::{SMatrix, SVector, Vector3};
use dobc_core::{
    MultiInputPlant, MultiInputTerms, ParameterError, Scalar, ToScalar, cast, lit, require_positive, to_f64,
};

/// Physical parameters of the quadrotor (T. Luukkonen, *Modelling and
/// control of quadcopter*, Aalto University, 2011, Table 1): mass m, arm
/// length l (rotor centre to the centre of mass), principal inertias.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadrotorParameters<T> {
    /// Mass m (kg); it does not enter the attitude dynamics (it sets the
    /// hover thrust m g, shared by the four rotors).
    pub mass: T,
    /// Arm length l (m): a thrust difference ΔF across an arm gives the
    /// torque l ΔF.
    pub arm: T,
    /// Principal moments of inertia Ixx, Iyy, Izz (kg m²).
    pub inertia: [T; 3],
}

impl<T: Scalar> QuadrotorParameters<T> {
    /// Luukkonen's values: m = 0.468 kg, l = 0.225 m,
    /// Ixx = Iyy = 4.856·10⁻³, Izz = 8.801·10⁻³ kg m².
    pub fn luukkonen() -> Self {
        Self {
            mass: lit(0.468),
            arm: lit(0.225),
            inertia: [lit(4.856e-3), lit(4.856e-3), lit(8.801e-3)],
        }
    }
}

/// The quadrotor's attitude with state x = [φ, θ, ψ, φ̇, θ̇, ψ̇] (roll,
/// pitch, yaw and their rates; rad, rad/s), body torques u = [τφ, τθ, τψ]
/// (N m) and disturbance torques d (a wind gust):
///
/// ```text
/// φ̈ = (Iyy − Izz)/Ixx θ̇ ψ̇ + (τφ + dφ)/Ixx
/// θ̈ = (Izz − Ixx)/Iyy φ̇ ψ̇ + (τθ + dθ)/Iyy
/// ψ̈ = (Ixx − Iyy)/Izz φ̇ θ̇ + (τψ + dψ)/Izz
/// ```
///
/// Euler's rigid-body rate equations with the body rates (p, q, r) taken
/// equal to the Euler-angle rates, the small-angle assumption of
/// Bouabdallah (2007) and Luukkonen (2011, §2.1) near hover, and without
/// the rotors' gyroscopic torque. G1 = G2 = [0; diag(1/Ixx, 1/Iyy, 1/Izz)].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct QuadrotorAttitude<T> {
    p: QuadrotorParameters<T>,
}

impl<T: Scalar> QuadrotorAttitude<T> {
    /// The attitude model with parameters `p` (each finite and > 0, named
    /// `mass`, `arm`, `Ixx`, `Iyy`, `Izz`).
    pub fn new(p: QuadrotorParameters<T>) -> Result<Self, ParameterError> {
        require_positive("mass", to_f64(p.mass))?;
        require_positive("arm", to_f64(p.arm))?;
        for (name, v) in ["Ixx", "Iyy", "Izz"].into_iter().zip(p.inertia) {
            require_positive(name, to_f64(v))?;
        }
        Ok(Self { p })
    }

    /// The model of [`QuadrotorParameters::luukkonen`].
    pub fn luukkonen() -> Self {
        Self {
            p: QuadrotorParameters::luukkonen(),
        }
    }

    /// The parameters.
    pub fn parameters(&self) -> &QuadrotorParameters<T> {
        &self.p
    }

    /// The roll and pitch torques of the four rotor thrusts F1…F4 in the
    /// "+" configuration of Luukkonen (2011, eq. 4): τφ = l (F4 − F2),
    /// τθ = l (F3 − F1). (The yaw torque comes from the rotors' drag, whose
    /// coefficient is not a parameter here.)
    pub fn roll_pitch_torques(&self, thrusts: [T; 4]) -> (T, T) {
        let l = self.p.arm;
        (l * (thrusts[3] - thrusts[1]), l * (thrusts[2] - thrusts[0]))
    }
}

impl<T: Scalar> MultiInputPlant<T, 6, 3, 3> for QuadrotorAttitude<T> {
    fn terms(&self, x: &SVector<T, 6>) -> MultiInputTerms<T, 6, 3, 3> {
        let [ixx, iyy, izz] = self.p.inertia;
        let (p, q, r) = (x[3], x[4], x[5]);
        let acc = Vector3::new(
            (iyy - izz) / ixx * q * r,
            (izz - ixx) / iyy * p * r,
            (ixx - iyy) / izz * p * q,
        );
        let inv = [T::one() / ixx, T::one() / iyy, T::one() / izz];
        let g = SMatrix::<T, 6, 3>::from_fn(|i, j| if i == j + 3 { inv[j] } else { T::zero() });
        MultiInputTerms {
            f: SVector::<T, 6>::from_fn(|i, _| if i < 3 { x[i + 3] } else { acc[i - 3] }),
            g1: g,
            g2: g,
        }
    }
}

impl<T: Scalar> ToScalar for QuadrotorAttitude<T> {
    type With<U: Scalar> = QuadrotorAttitude<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<QuadrotorAttitude<U>, ParameterError> {
        QuadrotorAttitude::new(QuadrotorParameters {
            mass: cast(self.p.mass),
            arm: cast(self.p.arm),
            inertia: self.p.inertia.map(cast),
        })
    }
}
