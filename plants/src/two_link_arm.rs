//! The planar two-link arm in a vertical plane (N = 4, M = P = 2;
//! [method §6.2](dobc_core::method#62-planar-two-link-arm)).

use dobc_core::nalgebra::{Matrix2, SMatrix, SVector, Vector2};
use dobc_core::{
    MultiInputPlant, MultiInputTerms, ParameterError, Scalar, ToScalar, cast, lit, require_non_negative,
    require_positive, to_f64,
};

/// Physical parameters of the two-link arm (Slotine & Li, *Applied
/// Nonlinear Control*, 1991, §9.1): link masses mᵢ, lengths lᵢ, the
/// distances l_cᵢ of the links' centres of mass from their joints, the
/// links' inertias Iᵢ about their centres of mass, gravity g.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoLinkParameters<T> {
    /// Link masses m1, m2 (kg).
    pub masses: [T; 2],
    /// Link lengths l1, l2 (m); l2 does not enter the dynamics.
    pub lengths: [T; 2],
    /// Centre-of-mass distances l_c1, l_c2 (m).
    pub centres_of_mass: [T; 2],
    /// Link inertias about the centre of mass I1, I2 (kg m²).
    pub inertias: [T; 2],
    /// Gravitational acceleration g (m/s²), acting in the arm's plane;
    /// 0 for an arm in a horizontal plane.
    pub gravity: T,
}

impl<T: Scalar> TwoLinkParameters<T> {
    /// The parameters of issue 20, after Slotine & Li's example:
    /// m = (1, 1) kg, l = (1, 1) m, l_c = (0.5, 0.5) m,
    /// I = (0.083, 0.083) kg m², g = 9.81 m/s².
    pub fn slotine_li() -> Self {
        Self {
            masses: [T::one(), T::one()],
            lengths: [T::one(), T::one()],
            centres_of_mass: [lit(0.5), lit(0.5)],
            inertias: [lit(0.083), lit(0.083)],
            gravity: lit(9.81),
        }
    }
}

/// The two-link arm with joint angles q = [q1, q2] (q1 from the
/// horizontal, q2 relative to link 1), state x = [q1, q2, q̇1, q̇2] and
/// joint torques u (N m):
///
/// ```text
/// H(q) q̈ + C(q, q̇) q̇ + g(q) = u + d,   ẋ = [q̇; −H⁻¹(C q̇ + g)] + [0; H⁻¹] u + [0; H⁻¹] d
/// ```
///
/// $$H(q)\ddot q + C(q, \dot q)\dot q + g(q) = u + d$$
///
/// with (Slotine & Li 1991, §9.1) H11 = m1 l_c1² + I1 + m2 (l1² + l_c2² +
/// 2 l1 l_c2 cos q2) + I2, H12 = H21 = m2 (l1 l_c2 cos q2 + l_c2²) + I2,
/// H22 = m2 l_c2² + I2, h = m2 l1 l_c2 sin q2, C q̇ = [−h q̇2 (2 q̇1 + q̇2),
/// h q̇1²], g = [(m1 l_c1 + m2 l1) g cos q1 + m2 l_c2 g cos(q1 + q2),
/// m2 l_c2 g cos(q1 + q2)]. G1 = G2 = [0; H(q)⁻¹]: d is a torque.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TwoLinkArm<T> {
    p: TwoLinkParameters<T>,
}

impl<T: Scalar> TwoLinkArm<T> {
    /// The arm with parameters `p`: masses, lengths and inertias finite
    /// and > 0, l_cᵢ in (0, lᵢ], g finite and ≥ 0 (each named).
    pub fn new(p: TwoLinkParameters<T>) -> Result<Self, ParameterError> {
        for i in 0..2 {
            require_positive(["m1", "m2"][i], to_f64(p.masses[i]))?;
            require_positive(["l1", "l2"][i], to_f64(p.lengths[i]))?;
            require_positive(["I1", "I2"][i], to_f64(p.inertias[i]))?;
            let lc = to_f64(p.centres_of_mass[i]);
            if !(lc > 0.0 && lc <= to_f64(p.lengths[i])) {
                return Err(ParameterError::new(["lc1", "lc2"][i], lc, "in (0, l] of its link"));
            }
        }
        require_non_negative("gravity", to_f64(p.gravity))?;
        Ok(Self { p })
    }

    /// The arm of [`TwoLinkParameters::slotine_li`].
    pub fn slotine_li() -> Self {
        Self {
            p: TwoLinkParameters::slotine_li(),
        }
    }

    /// The parameters.
    pub fn parameters(&self) -> &TwoLinkParameters<T> {
        &self.p
    }

    /// The inertia matrix H(q), symmetric positive definite for every q.
    pub fn inertia_matrix(&self, q2: T) -> Matrix2<T> {
        let [m1, m2] = self.p.masses;
        let [l1, _] = self.p.lengths;
        let [lc1, lc2] = self.p.centres_of_mass;
        let [i1, i2] = self.p.inertias;
        let c2 = q2.cos();
        let h12 = m2 * (l1 * lc2 * c2 + lc2 * lc2) + i2;
        let h11 = m1 * lc1 * lc1 + i1 + m2 * (l1 * l1 + lc2 * lc2 + lit::<T>(2.0) * l1 * lc2 * c2) + i2;
        let h22 = m2 * lc2 * lc2 + i2;
        Matrix2::new(h11, h12, h12, h22)
    }

    /// C(q, q̇) q̇ + g(q), the torques the drift must overcome.
    pub fn bias_torques(&self, x: &SVector<T, 4>) -> Vector2<T> {
        let [m1, m2] = self.p.masses;
        let [l1, _] = self.p.lengths;
        let [lc1, lc2] = self.p.centres_of_mass;
        let g = self.p.gravity;
        let (q1, q2, w1, w2) = (x[0], x[1], x[2], x[3]);
        let h = m2 * l1 * lc2 * q2.sin();
        let c12 = (q1 + q2).cos();
        Vector2::new(
            -h * w2 * (lit::<T>(2.0) * w1 + w2) + (m1 * lc1 + m2 * l1) * g * q1.cos() + m2 * lc2 * g * c12,
            h * w1 * w1 + m2 * lc2 * g * c12,
        )
    }

    /// The mechanical energy ½ q̇ᵀH q̇ + m1 g l_c1 sin q1 + m2 g (l1 sin q1 +
    /// l_c2 sin(q1 + q2)), conserved with u = d = 0 (no friction).
    pub fn energy(&self, x: &SVector<T, 4>) -> T {
        let [m1, m2] = self.p.masses;
        let [l1, _] = self.p.lengths;
        let [lc1, lc2] = self.p.centres_of_mass;
        let g = self.p.gravity;
        let w = Vector2::new(x[2], x[3]);
        let kinetic = (w.transpose() * self.inertia_matrix(x[1]) * w)[(0, 0)] * lit::<T>(0.5);
        kinetic + m1 * g * lc1 * x[0].sin() + m2 * g * (l1 * x[0].sin() + lc2 * (x[0] + x[1]).sin())
    }
}

/// H⁻¹ of a 2×2 symmetric positive definite H (the adjugate over the
/// determinant, which is > 0).
fn inverse_2x2<T: Scalar>(h: &Matrix2<T>) -> Matrix2<T> {
    let det = h[(0, 0)] * h[(1, 1)] - h[(0, 1)] * h[(1, 0)];
    Matrix2::new(h[(1, 1)], -h[(0, 1)], -h[(1, 0)], h[(0, 0)]) / det
}

impl<T: Scalar> MultiInputPlant<T, 4, 2, 2> for TwoLinkArm<T> {
    fn terms(&self, x: &SVector<T, 4>) -> MultiInputTerms<T, 4, 2, 2> {
        let h_inv = inverse_2x2(&self.inertia_matrix(x[1]));
        let acc = -(h_inv * self.bias_torques(x));
        let g = SMatrix::<T, 4, 2>::from_fn(|i, j| if i >= 2 { h_inv[(i - 2, j)] } else { T::zero() });
        MultiInputTerms {
            f: SVector::<T, 4>::new(x[2], x[3], acc[0], acc[1]),
            g1: g,
            g2: g,
        }
    }
}

impl<T: Scalar> ToScalar for TwoLinkArm<T> {
    type With<U: Scalar> = TwoLinkArm<U>;
    fn to_scalar<U: Scalar>(&self) -> Result<TwoLinkArm<U>, ParameterError> {
        let p = &self.p;
        TwoLinkArm::new(TwoLinkParameters {
            masses: p.masses.map(cast),
            lengths: p.lengths.map(cast),
            centres_of_mass: p.centres_of_mass.map(cast),
            inertias: p.inertias.map(cast),
            gravity: cast(p.gravity),
        })
    }
}
