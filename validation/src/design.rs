//! Design checks with errors that say what failed and where (method [§2](dobc_core::method#2-sliding-surfaces), [§5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229), [§9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)):
//! the surface polynomial Hurwitz (Routh table, cross-checked against the
//! eigenvalues of its companion matrix computed with faer), Γ and Λ
//! symmetric positive definite, and λ(x) > 0 and |cᵀg1(x)| ≥ a margin over a
//! sampled region.

use crate::strategies::Region;
use dobc_core::nalgebra::SVector;
use dobc_core::{DisturbanceObserver, EvalError, HurwitzError, Plant, VectorFields, routh_hurwitz};
use faer::Mat;
use thiserror::Error;

/// A failed design check.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum DesignError {
    /// The polynomial is not Hurwitz; both methods agree.
    #[error(
        "`{name}` is not Hurwitz: {routh}; companion-matrix eigenvalues have max real part {max_real:e} at {root:?}"
    )]
    NotHurwitz {
        /// What was checked (`c`).
        name: String,
        /// The Routh table's verdict.
        routh: HurwitzError,
        /// The largest real part of the roots.
        max_real: f64,
        /// That root (re, im).
        root: (f64, f64),
    },
    /// The Routh table and the eigenvalues disagree (a root within rounding
    /// of the imaginary axis, or a bug).
    #[error(
        "`{name}`: the Routh table says {routh_says}, the companion-matrix eigenvalues say max real part {max_real:e}"
    )]
    MethodsDisagree {
        /// What was checked.
        name: String,
        /// "Hurwitz" or the Routh error.
        routh_says: String,
        /// The largest real part of the eigenvalues.
        max_real: f64,
    },
    /// The eigenvalue solver failed.
    #[error("eigenvalues of `{name}` could not be computed: {reason}")]
    Eigenvalues {
        /// What was checked.
        name: String,
        /// The solver's message.
        reason: String,
    },
    /// A matrix that must be symmetric is not.
    #[error("`{name}` is not symmetric: entry ({i}, {j}) = {a_ij:e} but ({j}, {i}) = {a_ji:e}")]
    NotSymmetric {
        /// The matrix (Γ, Λ).
        name: String,
        /// Row.
        i: usize,
        /// Column.
        j: usize,
        /// a_ij.
        a_ij: f64,
        /// a_ji.
        a_ji: f64,
    },
    /// An entry of a matrix that must be symmetric positive definite is
    /// not finite (NaN or ±∞), or the symmetry tolerance is not finite and
    /// ≥ 0.
    #[error("`{name}` entry ({i}, {j}) = {value} must be finite")]
    NotFinite {
        /// The matrix (or `rel_tol`).
        name: String,
        /// Row.
        i: usize,
        /// Column.
        j: usize,
        /// The value.
        value: f64,
    },
    /// A sampling grid of `per_axis` points along each of `dims` axes has
    /// more than [`MAX_GRID_POINTS`] points (or overflows `usize`).
    #[error("a grid of per_axis = {per_axis} points along {dims} axes has more than {max} points")]
    GridTooLarge {
        /// Points per axis.
        per_axis: usize,
        /// Axes.
        dims: usize,
        /// The limit.
        max: usize,
    },
    /// A symmetric matrix that must be positive definite is not.
    #[error("`{name}` is not positive definite: smallest eigenvalue {min_eigenvalue:e}")]
    NotPositiveDefinite {
        /// The matrix.
        name: String,
        /// Its smallest eigenvalue.
        min_eigenvalue: f64,
    },
    /// λ(x) ≤ 0 somewhere in the region (eq. 13).
    #[error(
        "observer gain lambda(x) = {lambda:e} <= 0 at x = {x:?} ({failing} of {sampled} sampled points fail; this is the one nearest the region's centre)"
    )]
    ObserverGain {
        /// The failing point nearest the centre.
        x: Vec<f64>,
        /// λ there.
        lambda: f64,
        /// Failing sample points.
        failing: usize,
        /// Sampled points.
        sampled: usize,
    },
    /// |cᵀg1(x)| < margin somewhere in the region ([method §2](dobc_core::method#2-sliding-surfaces)).
    #[error(
        "control authority |c^T g1(x)| = {gain:e} < margin {margin:e} at x = {x:?} ({failing} of {sampled} sampled points fail; this is the one nearest the region's centre; the smallest is {worst:e} at {worst_x:?})"
    )]
    Authority {
        /// The failing point nearest the centre.
        x: Vec<f64>,
        /// |cᵀg1| there.
        gain: f64,
        /// The margin.
        margin: f64,
        /// Failing sample points.
        failing: usize,
        /// Sampled points.
        sampled: usize,
        /// The smallest |cᵀg1| seen.
        worst: f64,
        /// Where.
        worst_x: Vec<f64>,
    },
    /// The model could not be evaluated at a sample point.
    #[error("the model cannot be evaluated at x = {x:?}: {reason}")]
    Model {
        /// The point.
        x: Vec<f64>,
        /// Why.
        reason: String,
    },
}

/// The roots of the polynomial `a[0] s^m + … + a[m]` (descending powers,
/// `a[0] ≠ 0`) as eigenvalues of its companion matrix, computed with faer.
pub fn polynomial_roots(name: &str, a: &[f64]) -> Result<Vec<(f64, f64)>, DesignError> {
    let m = a.len().saturating_sub(1);
    if m == 0 {
        return Ok(Vec::new());
    }
    let lead = a[0];
    if lead == 0.0 || !lead.is_finite() {
        return Err(DesignError::Eigenvalues {
            name: name.into(),
            reason: format!("leading coefficient {lead} must be finite and non-zero"),
        });
    }
    // Companion matrix: first row −a[1..]/a[0], ones on the subdiagonal.
    let companion = Mat::<f64>::from_fn(m, m, |i, j| {
        if i == 0 {
            -a[j + 1] / lead
        } else if i == j + 1 {
            1.0
        } else {
            0.0
        }
    });
    let eig = companion.eigenvalues().map_err(|e| DesignError::Eigenvalues {
        name: name.into(),
        reason: format!("{e:?}"),
    })?;
    Ok(eig.into_iter().map(|z| (z.re, z.im)).collect())
}

/// What a passed Hurwitz check found.
#[derive(Debug, Clone, PartialEq)]
pub struct HurwitzReport {
    /// The roots (re, im) of c_n s^(n−1) + … + c1.
    pub roots: Vec<(f64, f64)>,
    /// The largest real part (< 0).
    pub max_real: f64,
}

/// Checks that the surface `c` (eq. 2) gives a Hurwitz polynomial
/// c_n s^(n−1) + … + c1, by the Routh table ([`routh_hurwitz`], exact for small
/// n) and, as a cross-check, by the eigenvalues of the companion matrix.
///
/// `rel_gap` is how far from the imaginary axis (relative to the largest
/// root modulus) a root must be for the eigenvalue verdict to count: roots
/// within it are too close to call, and a disagreement there is not reported.
pub fn check_hurwitz(c: &[f64], rel_gap: f64) -> Result<HurwitzReport, DesignError> {
    let descending: Vec<f64> = c.iter().rev().copied().collect();
    let routh = routh_hurwitz(&descending);
    if let Err(e @ HurwitzError::BadCoefficient { .. }) = &routh {
        return Err(DesignError::NotHurwitz {
            name: "c".into(),
            routh: e.clone(),
            max_real: f64::NAN,
            root: (f64::NAN, f64::NAN),
        });
    }
    let roots = polynomial_roots("c", &descending)?;
    let (max_real, root) = roots
        .iter()
        .fold((f64::NEG_INFINITY, (f64::NAN, f64::NAN)), |(m, r), &z| {
            if z.0 > m { (z.0, z) } else { (m, r) }
        });
    let modulus = roots.iter().map(|z| z.0.hypot(z.1)).fold(0.0f64, f64::max);
    let clear = max_real.abs() > rel_gap * modulus.max(f64::MIN_POSITIVE);
    match routh {
        Ok(()) if roots.is_empty() || max_real < 0.0 => Ok(HurwitzReport { roots, max_real }),
        Err(e) if max_real >= 0.0 || !clear => Err(DesignError::NotHurwitz {
            name: "c".into(),
            routh: e,
            max_real,
            root,
        }),
        Ok(()) if !clear => Ok(HurwitzReport { roots, max_real }),
        other => Err(DesignError::MethodsDisagree {
            name: "c".into(),
            routh_says: match other {
                Ok(()) => "Hurwitz".into(),
                Err(e) => e.to_string(),
            },
            max_real,
        }),
    }
}

/// The most points a sampling grid ([`check_region`], [`fit_weights`],
/// the W* fits of Theorem 2) may have: 10⁸, each an evaluation of the loop.
pub const MAX_GRID_POINTS: usize = 100_000_000;

/// per_axisᴺ, refused above [`MAX_GRID_POINTS`] (instead of overflowing).
pub fn grid_points(per_axis: usize, dims: usize) -> Result<usize, DesignError> {
    let too_large = DesignError::GridTooLarge {
        per_axis,
        dims,
        max: MAX_GRID_POINTS,
    };
    let d = u32::try_from(dims).map_err(|_| too_large.clone())?;
    match per_axis.checked_pow(d) {
        Some(n) if n <= MAX_GRID_POINTS => Ok(n),
        _ => Err(too_large),
    }
}

/// Checks that `m` is symmetric (to `rel_tol` of its largest entry) and
/// positive definite (smallest eigenvalue > 0, computed with faer); returns
/// the smallest eigenvalue. For Γ (eq. 26) and Λ (eq. 28).
pub fn check_spd<const M: usize>(
    name: &str,
    m: &dobc_core::nalgebra::SMatrix<f64, M, M>,
    rel_tol: f64,
) -> Result<f64, DesignError> {
    // A NaN or infinite entry would make the tolerance (rel_tol · max|a|)
    // infinite or the eigenvalues NaN, which `f64::min` skips: refuse it
    // first, naming the entry.
    if !(rel_tol.is_finite() && rel_tol >= 0.0) {
        return Err(DesignError::NotFinite {
            name: format!("rel_tol (for `{name}`), which must be >= 0 and"),
            i: 0,
            j: 0,
            value: rel_tol,
        });
    }
    for i in 0..M {
        for j in 0..M {
            if !m[(i, j)].is_finite() {
                return Err(DesignError::NotFinite {
                    name: name.into(),
                    i,
                    j,
                    value: m[(i, j)],
                });
            }
        }
    }
    let scale = m.amax();
    for i in 0..M {
        for j in 0..i {
            if (m[(i, j)] - m[(j, i)]).abs() > rel_tol * scale || !m[(i, j)].is_finite() {
                return Err(DesignError::NotSymmetric {
                    name: name.into(),
                    i,
                    j,
                    a_ij: m[(i, j)],
                    a_ji: m[(j, i)],
                });
            }
        }
    }
    let a = Mat::<f64>::from_fn(M, M, |i, j| 0.5 * (m[(i, j)] + m[(j, i)]));
    let eig = a
        .self_adjoint_eigenvalues(faer::Side::Lower)
        .map_err(|e| DesignError::Eigenvalues {
            name: name.into(),
            reason: format!("{e:?}"),
        })?;
    // Any NaN eigenvalue is kept (f64::min would skip it) and refused.
    let min = eig.iter().copied().fold(f64::INFINITY, |a, b| {
        if a.is_nan() || b.is_nan() { f64::NAN } else { a.min(b) }
    });
    if min.is_nan() || min <= 0.0 {
        return Err(DesignError::NotPositiveDefinite {
            name: name.into(),
            min_eigenvalue: min,
        });
    }
    Ok(min)
}

/// What a passed region check found.
#[derive(Debug, Clone, PartialEq)]
pub struct RegionReport<const N: usize> {
    /// Grid points sampled.
    pub sampled: usize,
    /// The smallest λ(x) and where (None without observer).
    pub min_lambda: Option<(f64, SVector<f64, N>)>,
    /// The smallest |cᵀg1(x)| and where.
    pub min_authority: (f64, SVector<f64, N>),
}

/// Samples the plant-state box of `region` on a grid of `per_axis` points per
/// axis (ends included) and checks λ(x) > 0 (eq. 13, through the observer's
/// own estimate) and |cᵀg1(x)| ≥ `margin` ([method §2](dobc_core::method#2-sliding-surfaces)). A failure names the
/// failing point nearest the region's centre: for the pendulum, the first
/// points where |x1| approaches π/2.
pub fn check_region<P, O, const N: usize>(
    plant: &P,
    observer: &O,
    c: &SVector<f64, N>,
    region: &Region<N>,
    per_axis: usize,
    margin: f64,
) -> Result<RegionReport<N>, DesignError>
where
    P: Plant<f64, N>,
    O: DisturbanceObserver<f64, N>,
{
    let per_axis = per_axis.max(2);
    let sampled = grid_points(per_axis, N)?;
    let centre = region.centre();
    let span = region.upper - region.lower;
    let mut min_lambda: Option<(f64, SVector<f64, N>)> = None;
    let mut min_authority: Option<(f64, SVector<f64, N>)> = None;
    // Failing points nearest the centre (distance scaled by the box).
    let mut lambda_fail: Option<(f64, f64, SVector<f64, N>)> = None;
    let mut authority_fail: Option<(f64, f64, SVector<f64, N>)> = None;
    let (mut n_lambda, mut n_authority) = (0usize, 0usize);
    for k in 0..sampled {
        let mut idx = k;
        let x = SVector::<f64, N>::from_fn(|i, _| {
            let j = idx % per_axis;
            idx /= per_axis;
            region.lower[i] + span[i] * j as f64 / (per_axis - 1) as f64
        });
        let dist = (0..N)
            .map(|i| {
                if span[i] > 0.0 {
                    ((x[i] - centre[i]) / span[i]).powi(2)
                } else {
                    0.0
                }
            })
            .sum::<f64>();
        let terms = plant.terms(&x);
        if !terms.is_finite() {
            return Err(DesignError::Model {
                x: x.iter().copied().collect(),
                reason: "f, g1 or g2 is not finite".into(),
            });
        }
        let z = observer.initial_state(&x, 0.0);
        let lambda = match observer.estimate(0.0, &x, &terms, &z) {
            Ok(e) => e.and_then(|e| e.error_gain),
            Err(EvalError::ObserverGainNotPositive { lambda, .. }) => Some(lambda),
            Err(e) => {
                return Err(DesignError::Model {
                    x: x.iter().copied().collect(),
                    reason: e.to_string(),
                });
            }
        };
        if let Some(l) = lambda {
            if min_lambda.as_ref().is_none_or(|(m, _)| l < *m) {
                min_lambda = Some((l, x));
            }
            if l.is_nan() || l <= 0.0 {
                n_lambda += 1;
                if lambda_fail.as_ref().is_none_or(|(d, _, _)| dist < *d) {
                    lambda_fail = Some((dist, l, x));
                }
            }
        }
        let gain = terms.dot_g1(c).abs();
        if min_authority.as_ref().is_none_or(|(m, _)| gain < *m) {
            min_authority = Some((gain, x));
        }
        if gain.is_nan() || gain < margin {
            n_authority += 1;
            if authority_fail.as_ref().is_none_or(|(d, _, _)| dist < *d) {
                authority_fail = Some((dist, gain, x));
            }
        }
    }
    if let Some((_, lambda, x)) = lambda_fail {
        return Err(DesignError::ObserverGain {
            x: x.iter().copied().collect(),
            lambda,
            failing: n_lambda,
            sampled,
        });
    }
    let (worst, worst_x) = min_authority.unwrap_or((f64::NAN, centre));
    if let Some((_, gain, x)) = authority_fail {
        return Err(DesignError::Authority {
            x: x.iter().copied().collect(),
            gain,
            margin,
            failing: n_authority,
            sampled,
            worst,
            worst_x: worst_x.iter().copied().collect(),
        });
    }
    Ok(RegionReport {
        sampled,
        min_lambda,
        min_authority: (worst, worst_x),
    })
}

/// A least-squares fit of an approximator's weights: Theorem 2's W* and ε*
/// (Assumption 1, [method §5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229); the fit, [§9](dobc_core::method#9-checking-a-stability-claim-and-what-the-checks-found)), for a given Δf.
#[derive(Debug, Clone, PartialEq)]
pub struct WeightFit<const N: usize> {
    /// W* (basis size × N), row i the weights of basis function i:
    /// Δf(x) ≈ W*ᵀ φ(x) (eq. 22).
    pub w_star: Vec<SVector<f64, N>>,
    /// ε*: the largest residual ‖Δf(x) − W*ᵀφ(x)‖ over the sampled points.
    pub epsilon_star: f64,
    /// Where it occurs.
    pub worst_x: SVector<f64, N>,
    /// Points sampled.
    pub sampled: usize,
}

/// Fits W* in Δf(x) ≈ W*ᵀ φ(x) by least squares (faer, column-pivoted QR)
/// over a grid of `per_axis` points per axis of `region`'s box, and reports
/// ε* as the largest residual norm there. `basis(x, out)` writes φ(x) into
/// `out` (length `basis_size`). The fit is a Theorem 2 hook: W* and ε* are
/// the constants of eq. (29)'s V for a Δf that is not built to meet
/// Assumption 1 exactly.
pub fn fit_weights<const N: usize>(
    basis_size: usize,
    basis: impl Fn(&SVector<f64, N>, &mut [f64]),
    target: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
    region: &Region<N>,
    per_axis: usize,
) -> Result<WeightFit<N>, DesignError> {
    use faer::linalg::solvers::SolveLstsq;
    let per_axis = per_axis.max(2);
    let sampled = grid_points(per_axis, N)?;
    if basis_size == 0 || sampled < basis_size {
        return Err(DesignError::Eigenvalues {
            name: "W*".into(),
            reason: format!("{sampled} sample points cannot determine {basis_size} weights per output"),
        });
    }
    let span = region.upper - region.lower;
    let point = |k: usize| {
        let mut idx = k;
        SVector::<f64, N>::from_fn(|i, _| {
            let j = idx % per_axis;
            idx /= per_axis;
            region.lower[i] + span[i] * j as f64 / (per_axis - 1) as f64
        })
    };
    let mut phi = vec![0.0; basis_size];
    let mut a = Mat::<f64>::zeros(sampled, basis_size);
    let mut b = Mat::<f64>::zeros(sampled, N);
    for k in 0..sampled {
        let x = point(k);
        basis(&x, &mut phi);
        let y = target(&x);
        if phi.iter().chain(y.iter()).any(|v| !v.is_finite()) {
            return Err(DesignError::Model {
                x: x.iter().copied().collect(),
                reason: "phi(x) or the target is not finite".into(),
            });
        }
        for (j, p) in phi.iter().enumerate() {
            a[(k, j)] = *p;
        }
        for i in 0..N {
            b[(k, i)] = y[i];
        }
    }
    let w = a.col_piv_qr().solve_lstsq(&b);
    let w_star: Vec<SVector<f64, N>> = (0..basis_size)
        .map(|j| SVector::<f64, N>::from_fn(|i, _| w[(j, i)]))
        .collect();
    let mut epsilon_star = 0.0f64;
    let mut worst_x = point(0);
    for k in 0..sampled {
        let x = point(k);
        basis(&x, &mut phi);
        let approx = w_star
            .iter()
            .zip(phi.iter())
            .fold(SVector::<f64, N>::zeros(), |acc, (row, p)| acc + row * *p);
        let r = (target(&x) - approx).norm();
        if r > epsilon_star {
            epsilon_star = r;
            worst_x = x;
        }
    }
    Ok(WeightFit {
        w_star,
        epsilon_star,
        worst_x,
        sampled,
    })
}
