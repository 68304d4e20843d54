//! Convergence orders measured against closed-form solutions: RK4 (4),
//! the 5th-order solution of Dormand–Prince 5(4), DOP853 (8), and a user's
//! own stepper (explicit midpoint, 2) driving `simulate_with`.
//!
//! The order is the slope of log(error) against log(h) between h and h/2.
//! With a global error e(h) = C hᵖ (1 + κh + O(h²)) at a fixed time, that
//! slope is
//!
//! ```text
//! s(h) = log2(e(h) / e(h/2)) = p + log2((1 + κh) / (1 + κh/2)) = p + κh / (2 ln 2) + O(h²),
//! ```
//!
//! so the deviation |s(h) − p| shrinks like h: with two consecutive slopes
//! s₁ = s(h), s₂ = s(h/2), the deviation of s₂ is about s₁ − s₂ to first
//! order. Rounding adds to each error at most the floor
//! r = steps · ε · max|y| (one rounding of y per step), which moves a slope
//! by at most log2(1 + r/e) at each end. The tolerance is therefore
//!
//! ```text
//! |s₂ − p| ≤ 2 |s₁ − s₂| + 2 log2(1 + r / e_min)
//! ```
//!
//! (a factor 2 on the drift for the O(h²) remainder), and |s₂ − p| < 0.5
//! besides, so that the measured order is p and no neighbour, however
//! large the drift.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::nalgebra::Vector1;
use dobc_core::{
    AcceptedStep, Discard, Dop853, DormandPrince45, EvalError, Integrator, OdeState, Rate, RunSettings, SimError,
    Stepper, System, simulate, simulate_with,
};

/// ẏ = y cos t, y(0) = 1: y(t) = exp(sin t). Non-autonomous, so the
/// nodes cᵢ are exercised, not only a method's stability polynomial.
struct ExpSin;
impl System<f64> for ExpSin {
    type State = Vector1<f64>;
    type Output = ();
    type TimeTerms = ();
    fn time_terms(&self, _t: f64) {}
    fn rate(&self, t: f64, y: &Vector1<f64>) -> Result<Rate<Vector1<f64>, ()>, EvalError> {
        Ok(Rate {
            derivative: Vector1::new(y[0] * t.cos()),
            output: (),
        })
    }
}

/// ẏ = 1 + y², y(0) = 0: y(t) = tan t. Nonlinear, with derivatives that
/// grow towards t = π/2, so that DOP853's error stays above rounding at
/// steps where its 8th order shows.
struct Tangent;
impl System<f64> for Tangent {
    type State = Vector1<f64>;
    type Output = ();
    type TimeTerms = ();
    fn time_terms(&self, _t: f64) {}
    fn rate(&self, _t: f64, y: &Vector1<f64>) -> Result<Rate<Vector1<f64>, ()>, EvalError> {
        Ok(Rate {
            derivative: Vector1::new(1.0 + y[0] * y[0]),
            output: (),
        })
    }
}

/// ẏ = −y, y(0) = 1: y(t) = e^{−t}.
struct Decay;
impl System<f64> for Decay {
    type State = Vector1<f64>;
    type Output = ();
    type TimeTerms = ();
    fn time_terms(&self, _t: f64) {}
    fn rate(&self, _t: f64, y: &Vector1<f64>) -> Result<Rate<Vector1<f64>, ()>, EvalError> {
        Ok(Rate {
            derivative: -y,
            output: (),
        })
    }
}

/// A problem, its initial value, its horizon, its exact solution there, and
/// max |y| on the way.
struct Problem<S> {
    system: S,
    y0: f64,
    t_end: f64,
    exact: f64,
    y_max: f64,
}

fn exp_sin() -> Problem<ExpSin> {
    Problem {
        system: ExpSin,
        y0: 1.0,
        t_end: 10.0,
        exact: 10f64.sin().exp(),
        y_max: 1f64.exp(),
    }
}

fn tangent() -> Problem<Tangent> {
    Problem {
        system: Tangent,
        y0: 0.0,
        t_end: 1.3,
        exact: 1.3f64.tan(),
        y_max: 1.3f64.tan(),
    }
}

/// (h, |y(T) − exact|, rounding floor steps · ε · max|y|) with `integrator`.
fn error_with<S: System<f64, State = Vector1<f64>>>(p: &Problem<S>, h: f64, integrator: Integrator<f64>) -> Point {
    let settings = RunSettings {
        integrator,
        ..RunSettings::rk4(p.t_end, h).unwrap()
    };
    let end = simulate(&p.system, Vector1::new(p.y0), &settings, &mut Discard).unwrap();
    let floor = end.steps as f64 * f64::EPSILON * p.y_max;
    (h, (end.state[0] - p.exact).abs(), floor)
}

/// An adaptive pair at the fixed step h: h_min = h_initial = h_max = h and
/// tolerances so wide that no step is rejected, so that the carried
/// solution's own order is measured.
fn fixed(h: f64) -> (f64, f64, f64, f64, f64) {
    (1e6, 1e6, h, h, h)
}

/// (h, error, rounding floor).
type Point = (f64, f64, f64);

/// Asserts the order `p` from the last two slopes of `points` (tolerance
/// in the module documentation).
fn assert_order(name: &str, p: f64, points: &[Point]) {
    let s: Vec<f64> = points.windows(2).map(|w| (w[0].1 / w[1].1).log2()).collect();
    eprintln!("{name}: (h, error, floor) {points:?}, slopes {s:?}");
    let (s1, s2) = (s[s.len() - 2], s[s.len() - 1]);
    let last = points[points.len() - 1];
    let rounding = 2.0 * (1.0 + last.2 / last.1).log2();
    let tolerance = 2.0 * (s1 - s2).abs() + rounding;
    assert!(
        (s2 - p).abs() <= tolerance && (s2 - p).abs() < 0.5,
        "{name}: slope {s2} (before it {s1}), expected {p} within {tolerance}"
    );
}

#[test]
fn rk4_converges_with_order_4() {
    let p = exp_sin();
    let points: Vec<_> = [0.1, 0.05, 0.025]
        .iter()
        .map(|&h| error_with(&p, h, Integrator::Rk4 { h }))
        .collect();
    assert_order("RK4", 4.0, &points);
}

#[test]
fn dormand_prince_5th_order_solution_converges_with_order_5() {
    let p = exp_sin();
    let points: Vec<_> = [0.1, 0.05, 0.025]
        .iter()
        .map(|&h| {
            let (a, r, hi, lo, hm) = fixed(h);
            let dp = DormandPrince45::new(a, r, hi, lo, hm).unwrap();
            error_with(&p, h, Integrator::DormandPrince45(dp))
        })
        .collect();
    assert_order("Dormand-Prince 5(4)", 5.0, &points);
}

#[test]
fn dop853_converges_with_order_8() {
    let p = tangent();
    let points: Vec<_> = [0.1, 0.05, 0.025]
        .iter()
        .map(|&h| {
            let (a, r, hi, lo, hm) = fixed(h);
            let dp = Dop853::new(a, r, hi, lo, hm).unwrap();
            error_with(&p, h, Integrator::Dop853(dp))
        })
        .collect();
    assert_order("DOP853", 8.0, &points);
}

/// The explicit midpoint rule, y⁺ = y + h F(t + h/2, y + h/2 F(t, y)), at a
/// fixed step: a user's stepper, written against the public trait only.
struct Midpoint {
    h: f64,
    evaluations: usize,
}

impl<S: System<f64>> Stepper<f64, S> for Midpoint {
    fn advance(
        &mut self,
        system: &S,
        t: f64,
        y: &S::State,
        t_max: f64,
    ) -> Result<AcceptedStep<f64, S::State, S::Output>, SimError> {
        let remaining = t_max - t;
        // The last step ends exactly at t_max (within a rounding of h).
        let last = self.h >= remaining * (1.0 - 1e-12);
        let h = if last { remaining } else { self.h };
        let k1 = system.rate(t, y)?;
        let mut half = y.clone();
        half.add_scaled(0.5 * h, &k1.derivative);
        let k2 = system.rate(t + 0.5 * h, &half)?;
        self.evaluations += 2;
        let mut next = y.clone();
        next.add_scaled(h, &k2.derivative);
        Ok(AcceptedStep {
            t: if last { t_max } else { t + h },
            state: next,
            output_at_start: k1.output,
            h,
        })
    }

    fn evaluations(&self) -> usize {
        self.evaluations
    }
}

#[test]
fn a_user_stepper_drives_simulate_with_order_2() {
    let settings = RunSettings::rk4(1.0, 0.1).unwrap();
    let points: Vec<_> = [0.1, 0.05, 0.025]
        .iter()
        .map(|&h| {
            let end = simulate_with(
                &Decay,
                Vector1::new(1.0),
                &settings,
                Midpoint { h, evaluations: 0 },
                &mut Discard,
            )
            .unwrap();
            // The stepper's own count (2 a step) and the final evaluation.
            assert_eq!(end.evaluations, 2 * end.steps + 1);
            assert_eq!(end.t, 1.0);
            let floor = end.steps as f64 * f64::EPSILON;
            (h, (end.state[0] - (-1.0f64).exp()).abs(), floor)
        })
        .collect();
    assert_order("explicit midpoint", 2.0, &points);
}
