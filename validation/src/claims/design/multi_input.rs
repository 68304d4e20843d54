//! The design checks of the multi-input loop ([method §4.1](dobc_core::method#41-multi-input-systems)): C G1(x)
//! invertible over a region (its smallest singular value from faer's SVD
//! over a grid), −L G2(x) Hurwitz and Λₛ = ½(L G2 + (L G2)ᵀ) positive
//! definite over the grid (faer's eigenvalues), and the gain conditions
//! κ ≥ 1/4, ηⱼ > 0.

use crate::checker::strategies::Region;
use crate::claims::design::error::DesignError;
use crate::claims::design::grid::{grid_points, grid_state};
use dobc_core::MultiInputPlant;
use dobc_core::nalgebra::{SMatrix, SVector};
use faer::Mat;

/// What a passed check of C G1 over a region found.
#[derive(Debug, Clone, PartialEq)]
pub struct InputGainReport<const N: usize> {
    /// Grid points sampled.
    pub sampled: usize,
    /// The smallest singular value of C G1(x) over the grid.
    pub min_singular_value: f64,
    /// The state where it is smallest.
    pub at: SVector<f64, N>,
}

/// What a passed check of the observer's error matrix Λ = L G2 over a
/// region found.
#[derive(Debug, Clone, PartialEq)]
pub struct ErrorMatrixReport<const N: usize> {
    /// Grid points sampled.
    pub sampled: usize,
    /// The largest real part of an eigenvalue of −Λ(x) over the grid (< 0),
    /// and where.
    pub max_real_part: (f64, SVector<f64, N>),
    /// The smallest eigenvalue of Λₛ(x) over the grid (> 0), and where.
    pub min_symmetric_eigenvalue: (f64, SVector<f64, N>),
}

fn model_error<const N: usize>(x: &SVector<f64, N>, what: &str) -> DesignError {
    DesignError::Model {
        x: x.iter().copied().collect(),
        reason: format!("{what} is not finite"),
    }
}

/// The smallest singular value of `a`, from faer's SVD.
fn smallest_singular_value<const M: usize>(a: &SMatrix<f64, M, M>) -> Result<f64, DesignError> {
    let m = Mat::<f64>::from_fn(M, M, |i, j| a[(i, j)]);
    let s = m.singular_values().map_err(|e| DesignError::Eigenvalues {
        name: "C G1".into(),
        reason: format!("{e:?}"),
    })?;
    Ok(s.iter().copied().fold(f64::INFINITY, f64::min))
}

/// Samples the plant-state box of `region` on a grid of `per_axis` points
/// per axis (ends included, at least 2) and computes the smallest singular
/// value of C G1(x) at each point with faer's SVD: its minimum and where it
/// is reached. A minimum below `threshold` (the controller's
/// [`dobc_controllers::MultiInputSmcGains::min_singular_value`], say) is
/// [`DesignError::InputGainSingular`] naming the value, the threshold and
/// the state; a non-finite G1 is [`DesignError::Model`].
pub fn check_input_gain_over<Q, const N: usize, const M: usize, const P: usize>(
    plant: &Q,
    c: &SMatrix<f64, M, N>,
    region: &Region<N>,
    per_axis: usize,
    threshold: f64,
) -> Result<InputGainReport<N>, DesignError>
where
    Q: MultiInputPlant<f64, N, M, P>,
{
    let per_axis = per_axis.max(2);
    let sampled = grid_points(per_axis, N)?;
    let mut worst: Option<(f64, SVector<f64, N>)> = None;
    let mut failing = 0usize;
    for k in 0..sampled {
        let x = grid_state(&region.lower, &region.upper, per_axis, k);
        let terms = plant.terms(&x);
        if !terms.g1.iter().all(|v| v.is_finite()) {
            return Err(model_error(&x, "G1"));
        }
        let s = smallest_singular_value(&(c * terms.g1))?;
        if s.is_nan() || s < threshold {
            failing += 1;
        }
        if worst.as_ref().is_none_or(|(w, _)| s.is_nan() || s < *w) {
            worst = Some((s, x));
        }
    }
    // grid_points ≥ 2ᴺ ≥ 1: the loop ran at least once.
    let (min, at) = worst.unwrap_or((f64::NAN, region.lower));
    if failing > 0 {
        return Err(DesignError::InputGainSingular {
            x: at.iter().copied().collect(),
            min_singular_value: min,
            threshold,
            failing,
            sampled,
        });
    }
    Ok(InputGainReport {
        sampled,
        min_singular_value: min,
        at,
    })
}

/// Samples the plant-state box of `region` as [`check_input_gain_over`]
/// does and checks the vector NDO's error matrix Λ(x) = L G2(x) at every
/// point with faer: −Λ Hurwitz (every eigenvalue's real part < 0), else
/// [`DesignError::ErrorMatrixNotHurwitz`] with the eigenvalues and the
/// state; and its symmetric part Λₛ positive definite (what the matrix
/// Theorem 1 and the uniform decay of d̃ need, method §4.1), else
/// [`DesignError::NotPositiveDefinite`] on `L G2 (symmetric part) at x = …`.
pub fn check_error_matrix_over<Q, const N: usize, const M: usize, const P: usize>(
    plant: &Q,
    l: &SMatrix<f64, P, N>,
    region: &Region<N>,
    per_axis: usize,
) -> Result<ErrorMatrixReport<N>, DesignError>
where
    Q: MultiInputPlant<f64, N, M, P>,
{
    let per_axis = per_axis.max(2);
    let sampled = grid_points(per_axis, N)?;
    let mut max_real: Option<(f64, SVector<f64, N>)> = None;
    let mut min_sym: Option<(f64, SVector<f64, N>)> = None;
    let eig_error = |e: String| DesignError::Eigenvalues {
        name: "L G2".into(),
        reason: e,
    };
    for k in 0..sampled {
        let x = grid_state(&region.lower, &region.upper, per_axis, k);
        let lambda = l * plant.terms(&x).g2;
        if !lambda.iter().all(|v| v.is_finite()) {
            return Err(model_error(&x, "L G2"));
        }
        let minus = Mat::<f64>::from_fn(P, P, |i, j| -lambda[(i, j)]);
        let eigenvalues: Vec<(f64, f64)> = minus
            .eigenvalues()
            .map_err(|e| eig_error(format!("{e:?}")))?
            .into_iter()
            .map(|z| (z.re, z.im))
            .collect();
        let largest = eigenvalues.iter().fold(f64::NEG_INFINITY, |a, (re, _)| a.max(*re));
        if largest.is_nan() || largest >= 0.0 {
            return Err(DesignError::ErrorMatrixNotHurwitz {
                x: x.iter().copied().collect(),
                eigenvalues,
            });
        }
        if max_real.as_ref().is_none_or(|(w, _)| largest > *w) {
            max_real = Some((largest, x));
        }
        let sym = Mat::<f64>::from_fn(P, P, |i, j| 0.5 * (lambda[(i, j)] + lambda[(j, i)]));
        let smallest = sym
            .self_adjoint_eigenvalues(faer::Side::Lower)
            .map_err(|e| eig_error(format!("{e:?}")))?
            .into_iter()
            .fold(f64::INFINITY, f64::min);
        if smallest.is_nan() || smallest <= 0.0 {
            return Err(DesignError::NotPositiveDefinite {
                name: format!("L G2 (symmetric part) at x = {:?}", x.as_slice()),
                min_eigenvalue: smallest,
            });
        }
        if min_sym.as_ref().is_none_or(|(w, _)| smallest < *w) {
            min_sym = Some((smallest, x));
        }
    }
    // grid_points ≥ 2ᴺ ≥ 1: both are set by the first point.
    let nan = (f64::NAN, region.lower);
    Ok(ErrorMatrixReport {
        sampled,
        max_real_part: max_real.unwrap_or(nan),
        min_symmetric_eigenvalue: min_sym.unwrap_or(nan),
    })
}

/// The gain conditions of the matrix Theorem 1 (method §4.1): every ηⱼ
/// finite and > 0 (else [`DesignError::Gain`] on `eta[j]`) and κ finite
/// and ≥ 1/4 (else [`DesignError::Gain`] on `kappa`).
pub fn check_multi_input_gains<const M: usize>(eta: &SVector<f64, M>, kappa: f64) -> Result<(), DesignError> {
    for (j, v) in eta.iter().enumerate() {
        if !(v.is_finite() && *v > 0.0) {
            return Err(DesignError::Gain {
                name: format!("eta[{j}]"),
                value: *v,
                bound: "finite and > 0 (the reaching gain, method §4.1)".into(),
            });
        }
    }
    if !(kappa.is_finite() && kappa >= 0.25) {
        return Err(DesignError::Gain {
            name: "kappa".into(),
            value: kappa,
            bound: "finite and >= 1/4 (the matrix Theorem 1, method §4.1)".into(),
        });
    }
    Ok(())
}
