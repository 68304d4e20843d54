//! Public proptest strategies: closed-loop points, gains that satisfy
//! Theorem 1 (and gains that do not), Hurwitz surfaces, switching laws and
//! pendulums with random physical parameters.
//!
//! Strategies produce plain `f64` data; the `to_*` helpers build the typed
//! components in any scalar (the checker needs them on
//! [`num_dual::Dual64`]). A downstream crate checks its own controller with
//!
//! ```
//! use dobc_validation::prelude::*;
//! # use dobc_core::nalgebra::Vector2;
//! # use dobc_core::{ClosedLoop, ConstantReference, Truth};
//! # use dobc_controllers::{LinearSurface, Saturation, SmcController};
//! # use dobc_observers::{LinearGain, Ndo};
//! # use dobc_plants::ConstantDisturbance;
//! # use proptest::prelude::*;
//! proptest! {
//!     #![proptest_config(ci_config(16))]
//!     fn theorem_1_holds(p in pendulum_parameters(), g in theorem1_gains(), point in loop_points(&Region::pendulum())) {
//!         let truth = Truth::new(to_pendulum::<Dual64>(&p)?, ConstantDisturbance::new(Dual64::from(1.0))?);
//!         let sat = Saturation::new(Dual64::from(0.05))?;
//!         let surface = LinearSurface::new(Vector2::new(Dual64::from(1.0), Dual64::from(1.0)))?;
//!         let controller = SmcController::new(surface, sat, g.to_smc_gains()?);
//!         let observer = Ndo::new(LinearGain::on_last_state(Dual64::from(1.0))?);
//!         let lp = ClosedLoop::new(truth, observer, controller, ConstantReference::origin());
//!         let claim = Theorem1::constant_disturbance(g.eta, Saturation::new(0.05)?)?;
//!         let report = check_point(&lp, &claim, &point, DEFAULT_RTOL)?;
//!         prop_assert!(report.violation().is_none(), "{report:?}");
//!     }
//! }
//! # theorem_1_holds();
//! ```

use crate::checker::pointwise::LoopPoint;
use dobc_controllers::{ReachingLaw, Saturation, SmcGains};
use dobc_core::nalgebra::SVector;
use dobc_core::{ParameterError, Scalar, ToScalar, lit, require_finite};
use dobc_plants::{InvertedPendulum, PendulumParameters};
use proptest::prelude::*;

/// The box of closed-loop points a claim is checked over: plant states in
/// [lower, upper], times in [0, t_max], and d̃ = a σ + b with
/// |a| ≤ `d_tilde_per_sigma`, |b| ≤ `d_tilde_offset` (see [`LoopPoint`]); for
/// a multi-input point d̃ = A σ + b, the same bounds on every entry of A and
/// b (`multi_input_loop_points`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region<const N: usize> {
    /// Lower corner of the plant-state box.
    pub lower: SVector<f64, N>,
    /// Upper corner of the plant-state box.
    pub upper: SVector<f64, N>,
    /// Largest time sampled (0: t = 0 only).
    pub t_max: f64,
    /// Largest |d̃ / σ| coefficient sampled.
    pub d_tilde_per_sigma: f64,
    /// Largest |d̃ offset| sampled.
    pub d_tilde_offset: f64,
}

impl<const N: usize> Region<N> {
    /// The box [lower, upper] at t = 0, d̃ = a σ + b with |a| ≤ 2, |b| ≤ 2.
    /// Every bound must be finite with lower ≤ upper.
    pub fn new(lower: SVector<f64, N>, upper: SVector<f64, N>) -> Result<Self, ParameterError> {
        for i in 0..N {
            require_finite(&format!("lower[{}]", i + 1), lower[i])?;
            require_finite(&format!("upper[{}]", i + 1), upper[i])?;
            if lower[i] > upper[i] {
                return Err(ParameterError::new(
                    format!("upper[{}]", i + 1),
                    upper[i],
                    format!(">= lower[{}] = {}", i + 1, lower[i]),
                ));
            }
        }
        Ok(Self {
            lower,
            upper,
            t_max: 0.0,
            d_tilde_per_sigma: 2.0,
            d_tilde_offset: 2.0,
        })
    }

    /// Samples times in [0, t_max] (for time-varying d or x_d).
    pub fn with_time(mut self, t_max: f64) -> Result<Self, ParameterError> {
        dobc_core::require_non_negative("t_max", t_max)?;
        self.t_max = t_max;
        Ok(self)
    }

    /// Sets the d̃ sampling: |a| ≤ `per_sigma`, |b| ≤ `offset`.
    pub fn with_observer_error(mut self, per_sigma: f64, offset: f64) -> Result<Self, ParameterError> {
        dobc_core::require_non_negative("d_tilde_per_sigma", per_sigma)?;
        dobc_core::require_non_negative("d_tilde_offset", offset)?;
        self.d_tilde_per_sigma = per_sigma;
        self.d_tilde_offset = offset;
        Ok(self)
    }

    /// The centre of the plant-state box.
    pub fn centre(&self) -> SVector<f64, N> {
        (self.lower + self.upper) * 0.5
    }
}

impl Region<2> {
    /// The pendulum's working region: |x1| ≤ 1.2 rad (clear of |x1| = π/2,
    /// where cᵀg1 = 0), |x2| ≤ 3 rad/s.
    pub fn pendulum() -> Self {
        Self {
            lower: SVector::<f64, 2>::new(-1.2, -3.0),
            upper: SVector::<f64, 2>::new(1.2, 3.0),
            t_max: 0.0,
            d_tilde_per_sigma: 2.0,
            d_tilde_offset: 2.0,
        }
    }
}

/// A value in [−m, m] that is exactly 0 a quarter of the time (and shrinks
/// towards 0).
pub(crate) fn symmetric(m: f64) -> BoxedStrategy<f64> {
    if m > 0.0 {
        prop_oneof![3 => -m..m, 1 => Just(0.0)].boxed()
    } else {
        Just(0.0).boxed()
    }
}

/// A value uniform in [lo, hi), or exactly `lo` when the interval is empty
/// (hi ≤ lo): one axis of a [`Region`] box.
pub fn interval(lo: f64, hi: f64) -> BoxedStrategy<f64> {
    if hi > lo { (lo..hi).boxed() } else { Just(lo).boxed() }
}

/// Closed-loop points in `region` (see [`LoopPoint`]): plant state uniform in
/// the box, t uniform in [0, t_max], d̃ = a σ + b with a and b uniform in
/// their ranges or exactly 0.
pub fn loop_points<const N: usize>(region: &Region<N>) -> impl Strategy<Value = LoopPoint<N>> + use<N> {
    let x: Vec<BoxedStrategy<f64>> = (0..N).map(|i| interval(region.lower[i], region.upper[i])).collect();
    (
        interval(0.0, region.t_max),
        x,
        symmetric(region.d_tilde_per_sigma),
        symmetric(region.d_tilde_offset),
    )
        .prop_map(|(t, x, a, b)| LoopPoint {
            t,
            x: SVector::<f64, N>::from_column_slice(&x),
            d_tilde_per_sigma: a,
            d_tilde_offset: b,
        })
}

/// The gains η, κ of eq. (14) as plain data.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GainsSample {
    /// η.
    pub eta: f64,
    /// κ.
    pub kappa: f64,
}

impl GainsSample {
    /// [`SmcGains`] in scalar `T`, through the theorem-checked constructors
    /// (fails for η ≤ 0 or κ < 1/4).
    pub fn to_smc_gains<T: Scalar>(&self) -> Result<SmcGains<T>, ParameterError> {
        SmcGains::new(lit(self.eta))?.with_kappa(lit(self.kappa))
    }

    /// [`SmcGains`] in scalar `T` without the theorem's conditions
    /// ([`SmcGains::outside_theorem`]), for counterexample searches.
    pub fn to_gains_outside_theorem<T: Scalar>(&self) -> Result<SmcGains<T>, ParameterError> {
        SmcGains::outside_theorem(lit(self.eta), lit(self.kappa))
    }
}

/// Gains inside Theorem 1: η ∈ [0.05, 5], κ ∈ [1/4, 2] (κ = 1/4, the
/// tight case of eq. 19, a quarter of the time).
pub fn theorem1_gains() -> impl Strategy<Value = GainsSample> {
    (0.05..5.0f64, prop_oneof![3 => 0.25..2.0f64, 1 => Just(0.25)]).prop_map(|(eta, kappa)| GainsSample { eta, kappa })
}

/// Gains outside Theorem 1 in κ: η ∈ [0.05, 5], κ ∈ [0, 0.24].
pub fn gains_below_quarter_kappa() -> impl Strategy<Value = GainsSample> {
    (0.05..5.0f64, 0.0..0.24f64).prop_map(|(eta, kappa)| GainsSample { eta, kappa })
}

/// Sliding-surface coefficients c ∈ Rᴺ whose polynomial
/// c_N s^(N−1) + … + c1 = Π (s + rᵢ) has real roots −rᵢ, rᵢ ∈ [0.2, 5],
/// c_N = 1: Hurwitz by construction.
pub fn hurwitz_surfaces<const N: usize>() -> impl Strategy<Value = SVector<f64, N>> {
    proptest::collection::vec(0.2..5.0f64, N.saturating_sub(1)).prop_map(|roots| {
        // Ascending coefficients of Π (s + r).
        let mut poly = vec![1.0];
        for r in roots {
            let mut next = vec![0.0; poly.len() + 1];
            for (k, a) in poly.iter().enumerate() {
                next[k] += r * a;
                next[k + 1] += a;
            }
            poly = next;
        }
        SVector::<f64, N>::from_fn(|i, _| poly.get(i).copied().unwrap_or(0.0))
    })
}

/// sign(σ) a quarter of the time, else sat(σ/φ) with φ ∈ [0.01, 0.5].
pub fn switching_laws() -> impl Strategy<Value = ReachingLaw<f64>> {
    prop_oneof![
        1 => Just(ReachingLaw::Sign),
        3 => (0.01..0.5f64).prop_map(|phi| match Saturation::new(phi) {
            Ok(s) => ReachingLaw::Saturation(s),
            // Invariant: φ ∈ [0.01, 0.5] is finite and > 0.
            Err(_) => ReachingLaw::Sign,
        }),
    ]
}

/// A switching law in scalar `T` (its bounds checked again in `T`).
pub fn to_switching<T: Scalar>(s: &ReachingLaw<f64>) -> Result<ReachingLaw<T>, ParameterError> {
    s.to_scalar()
}

/// Pendulums with random physical parameters: g ∈ [9.78, 9.83] m/s²,
/// m_c ∈ [0.5, 2] kg, m ∈ [0.05, 0.5] kg, l ∈ [0.25, 1] m (eq. 39).
pub fn pendulum_parameters() -> impl Strategy<Value = PendulumParameters<f64>> {
    (9.78..9.83f64, 0.5..2.0f64, 0.05..0.5f64, 0.25..1.0f64).prop_map(|(gravity, cart_mass, pole_mass, half_length)| {
        PendulumParameters {
            gravity,
            cart_mass,
            pole_mass,
            half_length,
        }
    })
}

/// The pendulum of parameters `p` in scalar `T`.
pub fn to_pendulum<T: Scalar>(p: &PendulumParameters<f64>) -> Result<InvertedPendulum<T>, ParameterError> {
    InvertedPendulum::new(PendulumParameters {
        gravity: lit(p.gravity),
        cart_mass: lit(p.cart_mass),
        pole_mass: lit(p.pole_mass),
        half_length: lit(p.half_length),
    })
}

/// A vector in scalar `T`.
pub fn to_vector<T: Scalar, const N: usize>(v: &SVector<f64, N>) -> SVector<T, N> {
    v.map(lit)
}

/// A vector from a slice of length N (finite entries), naming `key` on error.
pub fn vector_from_slice<const N: usize>(key: &str, v: &[f64]) -> Result<SVector<f64, N>, ParameterError> {
    if v.len() != N {
        return Err(ParameterError::new(
            key,
            v.len() as f64,
            format!("a list of {N} values"),
        ));
    }
    for (i, x) in v.iter().enumerate() {
        require_finite(&format!("{key}[{}]", i + 1), *x)?;
    }
    Ok(SVector::<f64, N>::from_column_slice(v))
}
