//! Theorem 2's claim (eq. 29) for the adaptive controller of eq. (25), and
//! the tools to check it: sampled adaptive states, a counterexample search,
//! a measurement along a run, and the least-squares W*, ε* of a given Δf.
//!
//! # The claim
//!
//! ```text
//! V = ½σ² + ½d̃² + ½tr(W̃ᵀΓ⁻¹W̃) + (1/2k) ε̃² + ½ρ̃ᵀΛ⁻¹ρ̃,   W̃ = W* − Ŵ, ε̃ = ε* − ε̂, ρ̃ = ρ* − ρ̂   (29)
//! ```
//!
//! with W*, ε*, ρ* held by the claim ([`Theorem2Constants`]) and Γ, k, Λ the
//! gains of the laws (26)–(28) ([`AdaptiveGains`]).
//!
//! # What V̇ is (derivation, checked pointwise by the tests)
//!
//! With u of eq. (25), Δf = W*ᵀφ + e (‖e‖ ≤ ε*, Assumption 1),
//! |Δu| ≤ ψᵀρ* (Assumption 2) and the NDO (11)–(12), whose estimate obeys
//! d̂̇ = λ d̃ + l(Δf + g1Δu) (the observer integrates the true ẋ but the
//! nominal f and the commanded u), so that
//!
//! ```text
//! d̃̇ = ḋ − λ d̃ − l(Δf + g1Δu)                                        (method §5, open point)
//! ```
//!
//! the terms of V̇ are, for s = sign (or |σ| ≥ φ with s = sat):
//!
//! ```text
//! V̇ = −η σ s(σ) − (√λ|d̃| − |cᵀg2||σ|/(2√λ))²   (κ = 1/4; ≤ for κ > 1/4, eq. 19)
//!     + [σcᵀe − ε*‖c‖|σ|]                        ≤ 0   (W̃ cancels by (26), ε̃ by (27))
//!     + |cᵀg1σ|[sgn·Δu − ψᵀρ*] − ρ̂ᵀψ|σ|(‖g1‖²‖c‖²/|cᵀg1| − |cᵀg1|)   ≤ 0   ((28), Cauchy–Schwarz, ρ̂ᵀψ ≥ 0)
//!     − d̃ l(Δf + g1Δu) + d̃ ḋ
//! ```
//!
//! The paper's proof drops the last line (it reuses eq. 13, d̃̇ = −λd̃). The
//! term −d̃ l(Δf + g1Δu) has no sign, so **V̇ ≤ −η σ s(σ) fails** wherever
//! d̃ l(Δf + g1Δu) < 0 outweighs the slack of the other lines: the pointwise
//! search finds such points ([`ObserverCoupling::Ignored`]). What holds is the
//! input-to-state bound
//!
//! ```text
//! V̇ ≤ −η σ s(σ) + |d̃| |l(Δf + g1Δu)| (+ |d̃| |ḋ| for time-varying d)     (ObserverCoupling::Bounded)
//! ```
//!
//! where the checker reads l(Δf + g1Δu) = d̂̇ − λ d̃ from the observer's own
//! signals (a test compares it with l(Δf + g1Δu) computed from the truth).
//! With Δf = Δu = 0, or wherever l(Δf + g1Δu) = 0 (Δf outside the range of
//! l, Δu = 0), the two bounds coincide and the paper's claim holds.
//!
//! # Which check tests what
//!
//! - s = sign: the bound is claimed at every point.
//! - s = sat(σ/φ): the bound is claimed only for |σ| ≥ φ; inside the layer
//!   the ε̂ term contributes +ε̂‖c‖(|σ| − σ sat(σ/φ)) ≥ 0 and only ultimate
//!   boundedness holds, so [`Bound::NotClaimed`] there ([method §5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229)).
//! - [`DisturbanceClass::Constant`]: no ḋ term; [`DisturbanceClass::TimeVarying`]:
//!   the ISS form adds |d̃| |ḋ|.
//! - [`ObserverCoupling::Ignored`]: the paper's statement; with
//!   [`DisturbanceClass::Constant`] a [`Bound::Decrease`].
//!   [`ObserverCoupling::Bounded`]: the corrected, input-to-state statement.
//!
//! The adaptive states must lie in the set the laws keep invariant for the
//! Cauchy–Schwarz step: ρ̂ ≥ 0 componentwise with ψ ≥ 0 (ρ̂(0) = 0 and
//! ρ̂̇ = Λ|cᵀg1σ|ψ ≥ 0 for diagonal Λ ≥ 0). [`adaptive_points`] samples there.
//!
//! The claim reads Ŵ, ε̂, ρ̂ from the controller state by position (the
//! order of [`OdeState::for_each_component`]: Ŵ column-major, then ε̂, then
//! ρ̂), as [`dobc_controllers::AdaptiveSmcController`] lays them out; a state
//! of another size is a [`ClaimError::StateLayout`].

use crate::claim::{Bound, ClaimError, DisturbanceClass, LyapunovFunction, PointSignals};
use crate::design::{DesignError, check_spd, fit_weights};
use crate::pointwise::{LoopPoint, PointError, PointReport, check_state, evaluate_with_rate, require_real, state_at};
use crate::search::Failure;
use crate::strategies::{Region, interval, loop_points, symmetric};
use dobc_core::nalgebra::{SMatrix, SVector};
use dobc_core::{
    Approximator, ClosedLoop, Controller, DisturbanceObserver, LoopOutput, LoopState, OdeState, ParameterError,
    Reference, Rk4, Scalar, SwitchingLaw, System, TruePlant, lit, require_finite, require_positive,
};
use num_dual::Dual64;
use proptest::strategy::Strategy;
use proptest::test_runner::{Config, TestCaseError, TestError, TestRunner};
use std::cell::{Cell, RefCell};

/// How the claim treats the observer's unmodelled input l(Δf + g1Δu).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ObserverCoupling {
    /// The paper's proof of Theorem 2: d̃̇ = −λd̃ is assumed (eq. 13), so the
    /// bound has no term for l(Δf + g1Δu).
    Ignored,
    /// The corrected input-to-state bound: + |d̃| |l(Δf + g1Δu)|, with
    /// l(Δf + g1Δu) = d̂̇ − λ d̃ read from the observer's signals.
    Bounded,
}

/// The constants of eq. (29): W* (K × N, Assumption 1, eq. 24), ε* and ρ*
/// (Assumption 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Theorem2Constants<const K: usize, const N: usize, const P: usize> {
    /// W*: Δf = W*ᵀφ + e (eq. 22).
    pub w_star: SMatrix<f64, K, N>,
    /// ε* ≥ ‖e‖.
    pub epsilon_star: f64,
    /// ρ* ≥ 0: |Δu| ≤ ψᵀρ*.
    pub rho_star: SVector<f64, P>,
}

/// The gains of the adaptive laws (26)–(28) that weight eq. (29)'s V.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveGains<const K: usize, const P: usize> {
    /// Γ of eq. (26), symmetric positive definite.
    pub gamma: SMatrix<f64, K, K>,
    /// k > 0 of eq. (27).
    pub k: f64,
    /// Λ of eq. (28), symmetric positive definite (ignored when P = 0).
    pub lambda: SMatrix<f64, P, P>,
}

/// Theorem 2's claim: V of eq. (29) with the bound stated by `coupling` and
/// `disturbance` (see the module documentation for which points each
/// variant claims).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Theorem2<W, const K: usize, const N: usize, const P: usize> {
    eta: f64,
    switching: W,
    disturbance: DisturbanceClass,
    coupling: ObserverCoupling,
    constants: Theorem2Constants<K, N, P>,
    gamma_inv: SMatrix<f64, K, K>,
    inv_k: f64,
    lambda_inv: SMatrix<f64, P, P>,
}

fn spd_inverse<const M: usize>(name: &str, m: &SMatrix<f64, M, M>) -> Result<SMatrix<f64, M, M>, ParameterError> {
    if M == 0 {
        return Ok(SMatrix::zeros());
    }
    check_spd(name, m, 1e-12).map_err(|e| ParameterError::new(name, f64::NAN, e.to_string()))?;
    m.try_inverse()
        .ok_or_else(|| ParameterError::new(name, f64::NAN, "an invertible matrix"))
}

impl<W: SwitchingLaw<f64>, const K: usize, const N: usize, const P: usize> Theorem2<W, K, N, P> {
    /// The claim for reaching gain η (finite), switching law s, the adaptive
    /// gains (Γ, Λ symmetric positive definite, k > 0) and the constants
    /// (ε* ≥ 0, ρ* ≥ 0, all finite).
    pub fn new(
        eta: f64,
        switching: W,
        disturbance: DisturbanceClass,
        coupling: ObserverCoupling,
        constants: Theorem2Constants<K, N, P>,
        gains: &AdaptiveGains<K, P>,
    ) -> Result<Self, ParameterError> {
        require_finite("eta", eta)?;
        require_positive("k", gains.k)?;
        dobc_core::require_non_negative("epsilon_star", constants.epsilon_star)?;
        for (i, r) in constants.rho_star.iter().enumerate() {
            dobc_core::require_non_negative(&format!("rho_star[{}]", i + 1), *r)?;
        }
        for (i, w) in constants.w_star.iter().enumerate() {
            require_finite(&format!("w_star[{i}]"), *w)?;
        }
        Ok(Self {
            eta,
            switching,
            disturbance,
            coupling,
            constants,
            gamma_inv: spd_inverse("gamma", &gains.gamma)?,
            inv_k: 1.0 / gains.k,
            lambda_inv: spd_inverse("lambda", &gains.lambda)?,
        })
    }

    /// The constants W*, ε*, ρ*.
    pub fn constants(&self) -> &Theorem2Constants<K, N, P> {
        &self.constants
    }

    /// How l(Δf + g1Δu) is treated.
    pub fn coupling(&self) -> ObserverCoupling {
        self.coupling
    }

    /// True inside the boundary layer |σ| < φ (never for s = sign), where
    /// the claim says nothing.
    pub fn in_boundary_layer(&self, at: &PointSignals<N>) -> bool {
        match (self.switching.boundary_layer(), at.sigma) {
            (Some(phi), Some(s)) => s.value.abs() < phi,
            _ => false,
        }
    }

    /// l(Δf + g1Δu) = d̂̇ − λ d̃ at a point, read from the observer (None
    /// without an observer).
    pub fn observer_coupling(at: &PointSignals<N>) -> Option<f64> {
        let (d_hat, lambda) = (at.d_hat?, at.error_gain?);
        Some(d_hat.rate - lambda * at.d_tilde().value)
    }

    /// The bound's formula at a point, ignoring the boundary layer (inside
    /// it the value is reported by [`measure_run`] but not claimed).
    pub fn formula(&self, at: &PointSignals<N>) -> Bound {
        let Some(sigma) = at.sigma else {
            return Bound::NotClaimed;
        };
        let mut b = -self.eta * sigma.value * self.switching.switch(sigma.value);
        let d_tilde = at.d_tilde().value.abs();
        let mut iss = false;
        if self.coupling == ObserverCoupling::Bounded {
            b += d_tilde * Self::observer_coupling(at).map_or(0.0, f64::abs);
            iss = true;
        }
        if self.disturbance == DisturbanceClass::TimeVarying {
            b += d_tilde * at.d.rate.abs();
            iss = true;
        }
        if iss {
            Bound::InputToState(b)
        } else {
            Bound::Decrease(b)
        }
    }
}

impl<T, const N: usize, const K: usize, const P: usize, OS, CS, W> LyapunovFunction<T, LoopState<T, N, OS, CS>, N>
    for Theorem2<W, K, N, P>
where
    T: Scalar,
    CS: OdeState<T>,
    W: SwitchingLaw<f64>,
{
    fn describe(&self) -> String {
        let mut bound = String::from("-eta sigma s(sigma)");
        if self.coupling == ObserverCoupling::Bounded {
            bound.push_str(" + |d~| |l(Df + g1 Du)|");
        }
        if self.disturbance == DisturbanceClass::TimeVarying {
            bound.push_str(" + |d~| |d'|");
        }
        let which = match (self.coupling, self.disturbance) {
            (ObserverCoupling::Ignored, DisturbanceClass::Constant) => "Theorem 2 as stated, constant d",
            (ObserverCoupling::Ignored, DisturbanceClass::TimeVarying) => {
                "Theorem 2 as stated, ISS form for time-varying d"
            }
            (ObserverCoupling::Bounded, _) => "corrected ISS form with the observer coupling",
        };
        let layer = match self.switching.boundary_layer() {
            Some(phi) => format!(", claimed for |sigma| >= phi = {phi}"),
            None => String::new(),
        };
        format!(
            "V of eq. 29 (W*, eps* = {:.4e}, rho* = {:?}), dV/dt <= {bound} ({which}{layer}), eta = {}",
            self.constants.epsilon_star,
            self.constants.rho_star.as_slice(),
            self.eta
        )
    }

    fn terms(
        &self,
        _t: T,
        state: &LoopState<T, N, OS, CS>,
        signals: &LoopOutput<T, N>,
        out: &mut dyn FnMut(T),
    ) -> Result<(), ClaimError> {
        let sigma = signals.sigma.ok_or_else(|| ClaimError::MissingSignal {
            claim: "Theorem 2".into(),
            signal: "sigma",
        })?;
        let expected = K * N + 1 + P;
        let found = state.controller.dim();
        if found != expected {
            return Err(ClaimError::StateLayout {
                claim: "Theorem 2".into(),
                expected,
                found,
            });
        }
        let mut est = Vec::with_capacity(expected);
        state.controller.for_each_component(&mut |v| est.push(v));
        let w_hat = SMatrix::<T, K, N>::from_column_slice(&est[..K * N]);
        let eps_hat = est[K * N];
        let rho_hat = SVector::<T, P>::from_column_slice(&est[K * N + 1..]);
        let half = lit::<T>(0.5);
        let d_tilde = signals.d - signals.d_hat.unwrap_or_else(T::zero);
        let w_tilde = self.constants.w_star.map(lit::<T>) - w_hat;
        let eps_tilde = lit::<T>(self.constants.epsilon_star) - eps_hat;
        let rho_tilde = self.constants.rho_star.map(lit::<T>) - rho_hat;
        out(half * sigma * sigma);
        out(half * d_tilde * d_tilde);
        out(half * (w_tilde.transpose() * self.gamma_inv.map(lit::<T>) * w_tilde).trace());
        out(half * lit::<T>(self.inv_k) * eps_tilde * eps_tilde);
        if P > 0 {
            out(half * (rho_tilde.transpose() * self.lambda_inv.map(lit::<T>) * rho_tilde)[(0, 0)]);
        }
        Ok(())
    }

    fn bound(&self, at: &PointSignals<N>) -> Bound {
        if self.in_boundary_layer(at) {
            return Bound::NotClaimed;
        }
        self.formula(at)
    }

    fn discontinuous_switching(&self) -> bool {
        self.switching.boundary_layer().is_none()
    }
}

/// A sampled closed-loop point with adaptive estimates: the plant and
/// observer part as a [`LoopPoint`], and Ŵ, ε̂, ρ̂.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptivePoint<const N: usize, const K: usize, const P: usize> {
    /// t, x and d̃.
    pub point: LoopPoint<N>,
    /// Ŵ.
    pub w_hat: SMatrix<f64, K, N>,
    /// ε̂.
    pub eps_hat: f64,
    /// ρ̂.
    pub rho_hat: SVector<f64, P>,
}

/// Adaptive points: the plant/observer part from [`loop_points`] over
/// `region`, Ŵ entries in [−w_max, w_max], ε̂ ∈ [0, eps_max] and
/// ρ̂ ∈ [0, rho_max]ᴾ (the invariant set of (27)–(28)); each estimate
/// shrinks towards 0.
pub fn adaptive_points<const N: usize, const K: usize, const P: usize>(
    region: &Region<N>,
    w_max: f64,
    eps_max: f64,
    rho_max: f64,
) -> impl Strategy<Value = AdaptivePoint<N, K, P>> + use<N, K, P> {
    let w: Vec<_> = (0..K * N).map(|_| symmetric(w_max)).collect();
    let rho: Vec<_> = (0..P).map(|_| interval(0.0, rho_max)).collect();
    (loop_points(region), w, interval(0.0, eps_max), rho).prop_map(|(point, w, eps_hat, rho)| AdaptivePoint {
        point,
        w_hat: SMatrix::<f64, K, N>::from_column_slice(&w),
        eps_hat,
        rho_hat: SVector::<f64, P>::from_column_slice(&rho),
    })
}

/// The loop state of an [`AdaptivePoint`]: [`state_at`] for x and d̃, then
/// Ŵ, ε̂, ρ̂ written into the controller state by position (Ŵ column-major,
/// ε̂, ρ̂).
pub fn adaptive_state<const N: usize, const K: usize, const P: usize, PL, O, C, R>(
    lp: &ClosedLoop<N, PL, O, C, R>,
    sample: &AdaptivePoint<N, K, P>,
) -> Result<LoopState<Dual64, N, O::State, C::State>, PointError>
where
    PL: TruePlant<Dual64, N>,
    O: DisturbanceObserver<Dual64, N>,
    C: Controller<Dual64, N>,
    R: Reference<Dual64, N>,
{
    let mut state = state_at(lp, &sample.point)?;
    let expected = K * N + 1 + P;
    let layout = |found| {
        PointError::Claim(ClaimError::StateLayout {
            claim: "Theorem 2".into(),
            expected,
            found,
        })
    };
    if state.controller.dim() != expected {
        return Err(layout(state.controller.dim()));
    }
    let values = sample
        .w_hat
        .iter()
        .copied()
        .chain(std::iter::once(sample.eps_hat))
        .chain(sample.rho_hat.iter().copied());
    for (i, v) in values.enumerate() {
        *state.controller.component_mut(i).ok_or_else(|| layout(i))? = Dual64::new(v, 0.0);
    }
    Ok(state)
}

/// A (shrunk) adaptive point where a claim fails.
#[derive(Debug, Clone, PartialEq)]
pub struct AdaptiveCounterexample<const N: usize, const K: usize, const P: usize> {
    /// The point, as proptest shrank it.
    pub sample: AdaptivePoint<N, K, P>,
    /// What fails there.
    pub failure: Failure<N>,
}

impl<const N: usize, const K: usize, const P: usize> std::fmt::Display for AdaptiveCounterexample<N, K, P> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let p = &self.sample.point;
        write!(
            f,
            "counterexample at t = {}, x = {:?}, d~ = {:e} * sigma + {:e}, |W_hat|_F = {:.4e}, eps_hat = {:.4e}, rho_hat = {:?}: {}",
            p.t,
            p.x.as_slice(),
            p.d_tilde_per_sigma,
            p.d_tilde_offset,
            self.sample.w_hat.norm(),
            self.sample.eps_hat,
            self.sample.rho_hat.as_slice(),
            self.failure
        )
    }
}

/// A search over adaptive points that found nothing.
#[derive(Debug, Clone, PartialEq)]
pub struct AdaptiveSearchPassed {
    /// Points checked.
    pub cases: u32,
    /// Evaluations where the claim states a bound (outside the layer).
    pub claimed: u32,
    /// Evaluations inside the boundary layer, where it states none.
    pub unclaimed: u32,
    /// The smallest relative margin (B − V̇) / (tolerance + |B|) seen.
    pub tightest: Option<f64>,
}

/// A search over adaptive points that did not pass.
#[derive(Debug, Clone, PartialEq)]
pub enum AdaptiveSearchFailed<const N: usize, const K: usize, const P: usize> {
    /// A counterexample, shrunk.
    Counterexample(Box<AdaptiveCounterexample<N, K, P>>),
    /// proptest gave up.
    Aborted(String),
}

/// Checks `claim` at one adaptive point.
pub fn adaptive_point_failure<const N: usize, const K: usize, const P: usize, PL, O, C, R, V>(
    lp: &ClosedLoop<N, PL, O, C, R>,
    claim: &V,
    sample: &AdaptivePoint<N, K, P>,
    rtol: f64,
) -> Result<PointReport<N>, Failure<N>>
where
    PL: TruePlant<Dual64, N>,
    O: DisturbanceObserver<Dual64, N>,
    C: Controller<Dual64, N>,
    R: Reference<Dual64, N>,
    V: LyapunovFunction<Dual64, LoopState<Dual64, N, O::State, C::State>, N>,
{
    let state = adaptive_state(lp, sample).map_err(Failure::Unevaluable)?;
    let report = check_state(lp, claim, sample.point.t, &state, rtol).map_err(Failure::Unevaluable)?;
    match report.violation() {
        Some(violation) => Err(Failure::Violation {
            violation,
            report: Box::new(report),
        }),
        None => Ok(report),
    }
}

/// Searches adaptive points of `strategy` for a violation of `claim` by
/// `lp` with proptest, shrinking the first failure (as
/// [`crate::find_counterexample`] does for non-adaptive points; an
/// unevaluable point is a failure).
pub fn find_adaptive_counterexample<const N: usize, const K: usize, const P: usize, PL, O, C, R, V, G>(
    lp: &ClosedLoop<N, PL, O, C, R>,
    claim: &V,
    strategy: &G,
    config: Config,
    rtol: f64,
) -> Result<AdaptiveSearchPassed, AdaptiveSearchFailed<N, K, P>>
where
    PL: TruePlant<Dual64, N>,
    O: DisturbanceObserver<Dual64, N>,
    C: Controller<Dual64, N>,
    R: Reference<Dual64, N>,
    V: LyapunovFunction<Dual64, LoopState<Dual64, N, O::State, C::State>, N>,
    G: Strategy<Value = AdaptivePoint<N, K, P>>,
{
    let cases = config.cases;
    let mut runner = TestRunner::new(config);
    let claimed = Cell::new(0u32);
    let unclaimed = Cell::new(0u32);
    let tightest: RefCell<Option<f64>> = RefCell::new(None);
    let result = runner.run(strategy, |sample| {
        match adaptive_point_failure(lp, claim, &sample, rtol) {
            Ok(report) => {
                if let Some(m) = report.margin() {
                    claimed.set(claimed.get() + 1);
                    let rel = m / (report.tolerance + report.bound.value().map_or(0.0, f64::abs));
                    let mut t = tightest.borrow_mut();
                    if t.is_none_or(|best| rel < best) {
                        *t = Some(rel);
                    }
                } else {
                    unclaimed.set(unclaimed.get() + 1);
                }
                Ok(())
            }
            Err(failure) => Err(TestCaseError::fail(failure.to_string())),
        }
    });
    match result {
        Ok(()) => Ok(AdaptiveSearchPassed {
            cases,
            claimed: claimed.get(),
            unclaimed: unclaimed.get(),
            tightest: tightest.into_inner(),
        }),
        Err(TestError::Fail(_, sample)) => match adaptive_point_failure(lp, claim, &sample, rtol) {
            Err(failure) => Err(AdaptiveSearchFailed::Counterexample(Box::new(AdaptiveCounterexample {
                sample,
                failure,
            }))),
            // Evaluation is deterministic; should it not fail again, say so.
            Ok(_) => Err(AdaptiveSearchFailed::Aborted(format!(
                "the shrunk point {sample:?} failed in the search but not when re-evaluated"
            ))),
        },
        Err(TestError::Abort(reason)) => Err(AdaptiveSearchFailed::Aborted(reason.to_string())),
    }
}

/// W*, ε* for a given Δf: [`fit_weights`] of the approximator's basis over
/// `per_axis` grid points per axis of `region`, as the K × N matrix of
/// eq. (29) (row j: the weights of φⱼ).
pub fn fit_w_star<const N: usize, const K: usize, A: Approximator<f64, N, K>>(
    approximator: &A,
    model_error: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
    region: &Region<N>,
    per_axis: usize,
) -> Result<(SMatrix<f64, K, N>, f64, SVector<f64, N>), DesignError> {
    let fit = fit_weights(
        K,
        |x, out| {
            let phi = approximator.features(x);
            out.copy_from_slice(phi.as_slice());
        },
        model_error,
        region,
        per_axis,
    )?;
    let w = SMatrix::<f64, K, N>::from_fn(|j, i| fit.w_star[j][i]);
    Ok((w, fit.epsilon_star, fit.worst_x))
}

/// W*, ε* for a given Δf by ridge-regularised least squares over the same
/// grid as [`fit_w_star`]: W* = argmin Σ‖Δf(x) − Wᵀφ(x)‖² + μ‖W‖²_F with
/// μ = `relative_mu` · tr(AᵀA)/K (A the grid's basis matrix), solved by
/// Cholesky of AᵀA + μI. Why: a Gaussian network with wide, close nodes
/// ([method §7](dobc_core::method#7-canonical-scenarios): width 1, spacing 2/9) is nearly collinear on a small region, so
/// the plain fit's W* has a huge norm (its W*ᵀφ is fine, but eq. 29's
/// ½tr(W̃ᵀΓ⁻¹W̃) then swamps V); any W* with ‖Δf − W*ᵀφ‖ ≤ ε* meets
/// Assumption 1, and the ridge one trades a slightly larger ε* for a small
/// ‖W*‖. Returns W*, ε* (largest residual on the grid) and where.
pub fn fit_w_star_ridge<const N: usize, const K: usize, A: Approximator<f64, N, K>>(
    approximator: &A,
    model_error: impl Fn(&SVector<f64, N>) -> SVector<f64, N>,
    region: &Region<N>,
    per_axis: usize,
    relative_mu: f64,
) -> Result<(SMatrix<f64, K, N>, f64, SVector<f64, N>), DesignError> {
    let per_axis = per_axis.max(2);
    let sampled = crate::design::grid_points(per_axis, N)?;
    let span = region.upper - region.lower;
    let point = |k: usize| {
        let mut idx = k;
        SVector::<f64, N>::from_fn(|i, _| {
            let j = idx % per_axis;
            idx /= per_axis;
            region.lower[i] + span[i] * j as f64 / (per_axis - 1) as f64
        })
    };
    let mut ata = SMatrix::<f64, K, K>::zeros();
    let mut atb = SMatrix::<f64, K, N>::zeros();
    for k in 0..sampled {
        let x = point(k);
        let phi = approximator.features(&x);
        let y = model_error(&x);
        if phi.iter().chain(y.iter()).any(|v| !v.is_finite()) {
            return Err(DesignError::Model {
                x: x.iter().copied().collect(),
                reason: "phi(x) or the target is not finite".into(),
            });
        }
        ata += phi * phi.transpose();
        atb += phi * y.transpose();
    }
    let mu = relative_mu * ata.trace() / K as f64;
    let chol = (ata + SMatrix::<f64, K, K>::identity() * mu)
        .cholesky()
        .ok_or_else(|| DesignError::Eigenvalues {
            name: "W*".into(),
            reason: format!("A^T A + mu I is not positive definite (mu = {mu:e})"),
        })?;
    let w = chol.solve(&atb);
    let mut eps = 0.0f64;
    let mut worst = point(0);
    for k in 0..sampled {
        let x = point(k);
        let r = (model_error(&x) - approximator.output(&w, &x)).norm();
        if r > eps {
            eps = r;
            worst = x;
        }
    }
    Ok((w, eps, worst))
}

/// One step of a run where V rose.
#[derive(Debug, Clone, PartialEq)]
pub struct RunRise<const N: usize> {
    /// Time of the step's start.
    pub t: f64,
    /// Plant state there.
    pub x: SVector<f64, N>,
    /// σ there.
    pub sigma: f64,
    /// V there.
    pub v: f64,
    /// V_{n+1} − V_n.
    pub rise: f64,
    /// Whether the step started inside the boundary layer.
    pub inside_layer: bool,
}

/// The worst V̇-bound margin in one part of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunMargin<const N: usize> {
    /// B − V̇ (negative: exceeded), B from [`Theorem2::formula`].
    pub margin: f64,
    /// The evaluation there.
    pub report: PointReport<N>,
}

/// Theorem 2 measured along a fixed-step RK4 run ([`measure_run`]).
#[derive(Debug, Clone, PartialEq)]
pub struct RunMeasurement<const N: usize> {
    /// Steps evaluated (states n = 0 … steps).
    pub steps: usize,
    /// States with |σ| ≥ φ (all states for s = sign): the bound is claimed.
    pub outside_layer: usize,
    /// Of them, states where V̇ exceeds the bound by more than the tolerance.
    pub outside_exceeded: usize,
    /// States inside the layer.
    pub inside_layer: usize,
    /// Of them, states where V̇ exceeds the formula's value (not claimed).
    pub inside_exceeded: usize,
    /// Worst margin where the bound is claimed.
    pub worst_outside: Option<RunMargin<N>>,
    /// Worst margin of the formula inside the layer (informational).
    pub worst_inside: Option<RunMargin<N>>,
    /// The largest rise of V between consecutive states.
    pub largest_rise: Option<RunRise<N>>,
    /// Steps where V rose, starting outside / inside the layer.
    pub rises: (usize, usize),
    /// V at the start and at the end.
    pub v_start: f64,
    /// V at the last state.
    pub v_end: f64,
    /// Componentwise smallest and largest plant state visited.
    pub x_range: (SVector<f64, N>, SVector<f64, N>),
    /// The error that ended the run early, with its time.
    pub ended_by: Option<(f64, PointError)>,
}

impl<const N: usize> RunMeasurement<N> {
    /// The claim's verdict along the run: the bound held at every state
    /// where it is claimed, and the run completed.
    pub fn holds(&self) -> bool {
        self.outside_exceeded == 0 && self.ended_by.is_none()
    }

    /// The fraction of claimed states where the bound was exceeded.
    pub fn outside_fraction(&self) -> f64 {
        self.outside_exceeded as f64 / self.outside_layer.max(1) as f64
    }

    /// The fraction of in-layer states where V̇ exceeded the formula.
    pub fn inside_fraction(&self) -> f64 {
        self.inside_exceeded as f64 / self.inside_layer.max(1) as f64
    }
}

fn keep_worst<const N: usize>(slot: &mut Option<RunMargin<N>>, margin: f64, report: &PointReport<N>) {
    if slot.as_ref().is_none_or(|w| margin < w.margin) {
        *slot = Some(RunMargin {
            margin,
            report: report.clone(),
        });
    }
}

/// Simulates `lp` from `y0` with fixed-step RK4 (step `h`, `steps` steps)
/// and evaluates `claim` pointwise (exact V̇, [`evaluate_with_rate`]) at
/// every state, splitting the states at the boundary layer. A measurement,
/// not an integrator-error analysis: rises of V between steps are reported
/// as they are.
pub fn measure_run<L, S, W, const N: usize, const K: usize, const P: usize>(
    lp: &L,
    claim: &Theorem2<W, K, N, P>,
    y0: S,
    h: f64,
    steps: usize,
    rtol: f64,
) -> Result<RunMeasurement<N>, PointError>
where
    L: System<Dual64, State = S, Output = LoopOutput<Dual64, N>>,
    S: OdeState<Dual64>,
    W: SwitchingLaw<f64>,
    Theorem2<W, K, N, P>: LyapunovFunction<Dual64, S, N>,
{
    require_real(&y0)?;
    let mut y = y0;
    let mut m = RunMeasurement {
        steps: 0,
        outside_layer: 0,
        outside_exceeded: 0,
        inside_layer: 0,
        inside_exceeded: 0,
        worst_outside: None,
        worst_inside: None,
        largest_rise: None,
        rises: (0, 0),
        v_start: f64::NAN,
        v_end: f64::NAN,
        x_range: (
            SVector::from_element(f64::INFINITY),
            SVector::from_element(f64::NEG_INFINITY),
        ),
        ended_by: None,
    };
    let mut previous: Option<PointReport<N>> = None;
    for n in 0..=steps {
        let t = h * n as f64;
        let td = Dual64::new(t, 0.0);
        let evaluated = lp
            .rate(td, &y)
            .map_err(PointError::from)
            .and_then(|rate| Ok((evaluate_with_rate(lp, claim, t, &y, &rate, rtol)?, rate)));
        let (report, rate) = match evaluated {
            Ok(x) => x,
            Err(e) => {
                m.ended_by = Some((t, e));
                return Ok(m);
            }
        };
        let s = &report.signals;
        m.x_range = (m.x_range.0.inf(&s.x), m.x_range.1.sup(&s.x));
        let inside = claim.in_boundary_layer(s);
        if let Some(b) = claim.formula(s).value() {
            let margin = b - report.v_dot;
            if inside {
                m.inside_layer += 1;
                if margin < -report.tolerance {
                    m.inside_exceeded += 1;
                }
                keep_worst(&mut m.worst_inside, margin, &report);
            } else {
                m.outside_layer += 1;
                if report.violation().is_some() {
                    m.outside_exceeded += 1;
                }
                keep_worst(&mut m.worst_outside, margin, &report);
            }
        }
        if let Some(p) = &previous {
            let rise = report.v - p.v;
            if rise > 0.0 {
                let was_inside = claim.in_boundary_layer(&p.signals);
                if was_inside {
                    m.rises.1 += 1;
                } else {
                    m.rises.0 += 1;
                }
                if m.largest_rise.as_ref().is_none_or(|r| rise > r.rise) {
                    m.largest_rise = Some(RunRise {
                        t: p.signals.t,
                        x: p.signals.x,
                        sigma: p.signals.sigma.map_or(f64::NAN, |s| s.value),
                        v: p.v,
                        rise,
                        inside_layer: was_inside,
                    });
                }
            }
        } else {
            m.v_start = report.v;
        }
        m.v_end = report.v;
        m.steps = n;
        if n == steps {
            break;
        }
        match Rk4.step_from(lp, td, &y, &rate.derivative, Dual64::new(h, 0.0)) {
            Ok(next) => y = next,
            Err(e) => {
                m.ended_by = Some((t, e.into()));
                return Ok(m);
            }
        }
        previous = Some(report);
    }
    Ok(m)
}
