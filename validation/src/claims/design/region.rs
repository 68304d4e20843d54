//! λ(x) > 0 (eq. 13) and |cᵀg1(x)| ≥ a margin over a sampled region of
//! plant states ([method §2](dobc_core::method#2-sliding-surfaces)).

use crate::checker::strategies::Region;
use crate::claims::design::error::DesignError;
use crate::claims::design::grid::{grid_points, grid_state};
use dobc_core::nalgebra::SVector;
use dobc_core::{DisturbanceObserver, EvalError, Plant, VectorFields};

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
        let x = grid_state(&region.lower, &region.upper, per_axis, k);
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
