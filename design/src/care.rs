//! The continuous algebraic Riccati equation of the LQR baseline: the
//! stable invariant subspace of the Hamiltonian matrix, refined by
//! Newton–Kleinman steps (method §10.6).

use crate::checks::{max_abs, shaped, symmetric_definite};
use crate::{LqrError, solve_lyapunov, uncontrollable_modes};
use faer::linalg::solvers::Solve;
use faer::{Mat, MatRef};

/// The stabilising solution of the CARE (method §10.6, eq. CARE).
#[derive(Debug, Clone)]
pub struct CareSolution {
    /// P = Pᵀ ⪰ 0.
    pub p: Mat<f64>,
    /// K = R⁻¹BᵀP (m×n): u = −K x.
    pub k: Mat<f64>,
    /// ‖AᵀP + PA − PBR⁻¹BᵀP + Q‖_F at the returned P.
    pub residual: f64,
    /// The eigenvalues (re, im) of A − BK, all with Re < 0.
    pub closed_loop: Vec<(f64, f64)>,
    /// How many Newton–Kleinman steps improved the residual (0 to 4).
    pub newton_steps: usize,
}

/// Solves AᵀP + PA − PBR⁻¹BᵀP + Q = 0 for the stabilising P and returns
/// K = R⁻¹BᵀP ([method §10.6](dobc_core::method#106-the-lqr-baseline)).
///
/// `a` n×n, `b` n×m, `q` n×n symmetric positive semi-definite, `r` m×m
/// symmetric positive definite. Refused, each naming what is at fault:
/// a shape or a non-finite entry ([`LqrError::Shape`],
/// [`LqrError::NotFinite`]); Q or R not symmetric or not (semi-)definite;
/// (A, B) not stabilisable ([`LqrError::NotStabilisable`], the first
/// uncontrollable eigenvalue with Re λ ≥ 0 by the PBH test,
/// [`uncontrollable_modes`]); a Hamiltonian eigenvalue on the imaginary
/// axis ([`LqrError::ImaginaryAxis`]: (Q, A) not detectable there).
///
/// The method (Laub 1979's invariant subspace, through eigenvectors, then
/// Kleinman 1968): the Hamiltonian H = [[A, −BR⁻¹Bᵀ], [−Q, −Aᵀ]] has its
/// eigenvalues in ± pairs; the n with Re < 0 span [X₁; X₂], and
/// P = X₂X₁⁻¹ (a real basis: the real and imaginary parts of one vector of
/// each complex pair). Then up to four Newton–Kleinman steps, each the
/// Lyapunov solve (A − BKₖ)ᵀPₖ₊₁ + Pₖ₊₁(A − BKₖ) = −(Q + KₖᵀRKₖ) with
/// Kₖ = R⁻¹BᵀPₖ, kept while they lower the residual: the eigenvectors give
/// a stabilising P directly (Newton–Kleinman alone needs a stabilising
/// start), and the steps, quadratically convergent from it, take the
/// residual to rounding where the eigenvector basis is ill-conditioned.
pub fn solve_care(
    a: MatRef<'_, f64>,
    b: MatRef<'_, f64>,
    q: MatRef<'_, f64>,
    r: MatRef<'_, f64>,
) -> Result<CareSolution, LqrError> {
    let n = a.nrows();
    let m = b.ncols();
    shaped("A", a, n, n)?;
    shaped("B", b, n, m)?;
    shaped("Q", q, n, n)?;
    shaped("R", r, m, m)?;
    symmetric_definite("Q", q, false)?;
    symmetric_definite("R", r, true)?;
    let scale_a = max_abs(a).max(1.0);
    for mode in uncontrollable_modes(a, b)? {
        if mode.re >= -1e-9 * scale_a {
            return Err(LqrError::NotStabilisable {
                re: mode.re,
                im: mode.im,
                singular_value: mode.singular_value,
            });
        }
    }
    let r_lu = r.partial_piv_lu();
    let r_inv_bt = r_lu.solve(b.transpose().to_owned());
    let s = b * &r_inv_bt; // B R⁻¹ Bᵀ
    let mut p = hamiltonian_solution(a, q, s.as_ref())?;
    let mut res = residual(a, q, s.as_ref(), p.as_ref());
    let mut newton_steps = 0;
    for _ in 0..4 {
        let k = &r_inv_bt * &p;
        let closed = a - b * &k;
        let c = q + k.transpose() * r * &k;
        let Ok(next) = solve_lyapunov(closed.as_ref(), c.as_ref()) else {
            break;
        };
        let next = symmetrised(next.as_ref());
        let next_res = residual(a, q, s.as_ref(), next.as_ref());
        if next_res < res {
            p = next;
            res = next_res;
            newton_steps += 1;
        } else {
            break;
        }
    }
    let k = &r_inv_bt * &p;
    let closed = a - b * &k;
    let poles = closed.eigenvalues().map_err(|e| LqrError::Numerical {
        reason: format!("eigenvalues of A - BK: {e:?}"),
    })?;
    let closed_loop: Vec<(f64, f64)> = poles.iter().map(|z| (z.re, z.im)).collect();
    if let Some(&(re, im)) = closed_loop.iter().find(|(re, _)| re.is_nan() || *re >= 0.0) {
        return Err(LqrError::Numerical {
            reason: format!("A - BK has the eigenvalue {re} + {im}i, not in the open left half-plane"),
        });
    }
    Ok(CareSolution {
        p,
        k,
        residual: res,
        closed_loop,
        newton_steps,
    })
}

/// P = X₂X₁⁻¹ from the stable invariant subspace of the Hamiltonian
/// [[A, −S], [−Q, −Aᵀ]], S = BR⁻¹Bᵀ.
fn hamiltonian_solution(a: MatRef<'_, f64>, q: MatRef<'_, f64>, s: MatRef<'_, f64>) -> Result<Mat<f64>, LqrError> {
    let n = a.nrows();
    let h = Mat::<f64>::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => a[(i, j)],
        (true, false) => -s[(i, j - n)],
        (false, true) => -q[(i - n, j)],
        (false, false) => -a[(j - n, i - n)],
    });
    let scale = max_abs(h.as_ref()).max(1.0);
    let eigen = h.eigen().map_err(|e| LqrError::Numerical {
        reason: format!("eigendecomposition of the Hamiltonian: {e:?}"),
    })?;
    let values = eigen.S().column_vector();
    let vectors = eigen.U();
    // An eigenvalue within 1e-9 of the axis (relative to H's largest entry)
    // is on it: the stable/unstable split is not decided there.
    let axis_tol = 1e-9 * scale;
    let mut basis: Vec<Vec<f64>> = Vec::with_capacity(n);
    for idx in 0..2 * n {
        let mu = values[idx];
        if mu.re.abs() <= axis_tol {
            return Err(LqrError::ImaginaryAxis { re: mu.re, im: mu.im });
        }
        if mu.re > 0.0 || mu.im < -axis_tol {
            continue;
        }
        basis.push((0..2 * n).map(|i| vectors[(i, idx)].re).collect());
        if mu.im > axis_tol {
            basis.push((0..2 * n).map(|i| vectors[(i, idx)].im).collect());
        }
    }
    if basis.len() != n {
        return Err(LqrError::Numerical {
            reason: format!(
                "the Hamiltonian's stable subspace has {} real vectors, not {n}",
                basis.len()
            ),
        });
    }
    let x1 = Mat::<f64>::from_fn(n, n, |i, j| basis[j][i]);
    let x2 = Mat::<f64>::from_fn(n, n, |i, j| basis[j][n + i]);
    // P X₁ = X₂  ⇔  X₁ᵀ Pᵀ = X₂ᵀ.
    let pt = x1
        .transpose()
        .to_owned()
        .partial_piv_lu()
        .solve(x2.transpose().to_owned());
    let p = symmetrised(pt.transpose());
    if p.col_iter().all(|col| col.iter().all(|v| v.is_finite())) {
        Ok(p)
    } else {
        Err(LqrError::Numerical {
            reason: "X1 of the Hamiltonian's stable subspace is singular".into(),
        })
    }
}

/// (M + Mᵀ)/2.
fn symmetrised(m: MatRef<'_, f64>) -> Mat<f64> {
    Mat::<f64>::from_fn(m.nrows(), m.ncols(), |i, j| 0.5 * (m[(i, j)] + m[(j, i)]))
}

/// ‖AᵀP + PA − PSP + Q‖_F.
fn residual(a: MatRef<'_, f64>, q: MatRef<'_, f64>, s: MatRef<'_, f64>, p: MatRef<'_, f64>) -> f64 {
    let ric = a.transpose() * p + p * a - p * s * p + q;
    let mut sum = 0.0;
    for j in 0..ric.ncols() {
        for i in 0..ric.nrows() {
            sum += ric[(i, j)] * ric[(i, j)];
        }
    }
    sum.sqrt()
}
