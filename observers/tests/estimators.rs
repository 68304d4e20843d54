//! The state estimators for output feedback (method §10.9): Levant's
//! differentiator differentiates exactly up to its sampling error, with the
//! orders τ^{n+1−i} of Livne & Levant's discretisation, and with noise ε
//! to the accuracy L^{i/(n+1)} ε^{(n+1−i)/(n+1)}, checked in magnitude and
//! slope; the high-gain observer meets its linear error dynamics in closed
//! form; bad parameters are named.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_core::nalgebra::{SVector, Vector2};
use dobc_core::{CompanionTerms, EstimatorInput, EvalError, Plant, Scalar, StateEstimator, ToScalar, rk4_step_with};
use dobc_observers::{HighGainObserver, LEVANT_GAINS, LevantDifferentiator};

/// Uniform noise in [−1, 1] from xorshift64* (Vigna 2016): reproducible,
/// and bounded, as Levant's accuracy theorem assumes.
struct Uniform(u64);

impl Uniform {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let bits = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11;
        2.0 * (bits as f64 / (1u64 << 53) as f64) - 1.0
    }
}

/// The Lipschitz constant used: |f^(n+1)| ≤ 1 for f = sin t, L = 2 above it.
const L: f64 = 2.0;

/// Max |z_i − f^(i)| over t ∈ [10, 20] s for f = sin t sampled every `tau`
/// with uniform noise of amplitude `noise`, by the estimator's own sampled
/// update (Livne & Levant's discretisation).
fn levant_errors(order: usize, tau: f64, noise: f64) -> Vec<f64> {
    let d = LevantDifferentiator::new(order, L).unwrap();
    let mut rng = Uniform(0x9E37_79B9_7F4A_7C15);
    let mut z = StateEstimator::<f64, 1>::initial_state(&d, 0.0, 0.0);
    let steps = (20.0 / tau).round() as usize;
    let mut worst = vec![0.0_f64; order + 1];
    for k in 0..steps {
        let t = k as f64 * tau;
        if t >= 10.0 {
            for (i, w) in worst.iter_mut().enumerate() {
                // f^(i) of sin t is sin(t + iπ/2).
                let exact = (t + i as f64 * std::f64::consts::FRAC_PI_2).sin();
                *w = w.max((z[i] - exact).abs());
            }
        }
        let input = EstimatorInput {
            t,
            y: t.sin() + noise * rng.next(),
            u: 0.0,
        };
        z = StateEstimator::<f64, 1>::sampled_update(&d, &input, &z, tau).unwrap();
    }
    worst
}

#[test]
fn levant_differentiates_exactly_up_to_its_sampling_error() {
    // Without noise the error is μ_i L τ^{n+1−i} (Levant 2003 with Livne &
    // Levant 2014's discretisation): halving τ divides it by 2^{n+1−i}.
    for order in [2usize, 3] {
        let coarse = levant_errors(order, 1e-3, 0.0);
        let fine = levant_errors(order, 5e-4, 0.0);
        for i in 0..=order {
            let expected = 2f64.powi((order + 1 - i) as i32);
            let ratio = coarse[i] / fine[i];
            println!(
                "n = {order}, i = {i}: error {:.3e} -> {:.3e}, ratio {ratio:.2} (theory {expected})",
                coarse[i], fine[i]
            );
            // Measured within 1 % of 2^{n+1−i}; ±25 % allowed.
            assert!(
                (ratio / expected - 1.0).abs() < 0.25,
                "n = {order}, i = {i}: {ratio} vs {expected}"
            );
            // And small: z_i is f^(i) to 1e-2 of its amplitude at τ = 1e-3.
            assert!(coarse[i] < 1e-2, "n = {order}, i = {i}: {}", coarse[i]);
        }
    }
    // Order 5 with the published gains converges too (measured largest
    // error 0.027, in z5 = f^(5)).
    let five = levant_errors(5, 1e-3, 0.0);
    println!("n = 5: {five:?}");
    assert!(five.iter().all(|e| *e < 0.05), "{five:?}");
}

#[test]
fn levant_noise_accuracy_has_its_order_of_magnitude_and_slope() {
    // |z_i − f^(i)| ≤ c L^{i/(n+1)} ε^{(n+1−i)/(n+1)} (Levant 2003). At
    // τ = 1e-4 the sampling error (μ L τ^{n+1−i}, < 1e-3 by the test above)
    // is below the noise's at both levels ε = 1e-3 and 1e-5.
    let tau = 1e-4;
    let (high, low) = (1e-3, 1e-5);
    for order in [2usize, 3] {
        let at_high = levant_errors(order, tau, high);
        let at_low = levant_errors(order, tau, low);
        let m = (order + 1) as f64;
        for i in 0..=order {
            let exponent = (m - i as f64) / m;
            let scale = |eps: f64| L.powf(i as f64 / m) * eps.powf(exponent);
            let (c_high, c_low) = (at_high[i] / scale(high), at_low[i] / scale(low));
            let slope = (at_high[i] / at_low[i]).ln() / (high / low).ln();
            println!("n = {order}, i = {i}: c = {c_high:.3} / {c_low:.3}, slope {slope:.3} (theory {exponent:.3})");
            // c measured 0.53–2.1 over these cases: 4 bounds it with a
            // factor 1.9 to spare.
            assert!(
                c_high < 4.0 && c_low < 4.0,
                "n = {order}, i = {i}: c = {c_high}, {c_low}"
            );
            // The slope over two decades of ε: measured within 0.05 of the
            // theory's (n+1−i)/(n+1).
            assert!((slope - exponent).abs() < 0.1, "n = {order}, i = {i}: slope {slope}");
        }
    }
}

/// ẋ1 = x2, ẋ2 = u (+ d in the truth): the double integrator.
#[derive(Debug, Clone, Copy, PartialEq)]
struct DoubleIntegrator;

impl<T: Scalar> Plant<T, 2> for DoubleIntegrator {
    type Terms = CompanionTerms<T, 2>;
    fn terms(&self, x: &SVector<T, 2>) -> CompanionTerms<T, 2> {
        CompanionTerms::new(*x, T::zero(), T::one(), T::one())
    }
}

dobc_core::scalar_free!(DoubleIntegrator);

/// The observer's error x − x̂ along ẍ1 = sin 2t + d from x(0) = (0, 0.5),
/// x̂(0) = (y0, 0), by RK4 with step `h` to `t_end`, at each step.
fn high_gain_errors(epsilon: f64, d: f64, h: f64, t_end: f64) -> Vec<(f64, Vector2<f64>)> {
    let hgo = HighGainObserver::<_, f64, 2>::binomial(DoubleIntegrator, epsilon).unwrap();
    // x1 = 0.5t + (1 + 2d)t²/4·… : ẋ = 0.5 + (1 − cos 2t)/2 + d t,
    // x1 = 0.5 t + t/2 − sin(2t)/4 + d t²/2.
    let x = |t: f64| {
        Vector2::new(
            0.5 * t + 0.5 * t - (2.0 * t).sin() / 4.0 + 0.5 * d * t * t,
            0.5 + 0.5 * (1.0 - (2.0 * t).cos()) + d * t,
        )
    };
    let mut state = hgo.initial_state(0.0, x(0.0)[0]);
    let mut out = vec![(0.0, x(0.0) - hgo.estimate(&state))];
    let steps = (t_end / h).round() as usize;
    for k in 0..steps {
        let t = k as f64 * h;
        state = rk4_step_with(t, h, &state, None, |s, z| {
            hgo.rate(
                &EstimatorInput {
                    t: s,
                    y: x(s)[0],
                    u: (2.0 * s).sin(),
                },
                z,
            )
        })
        .unwrap();
        let t1 = (k + 1) as f64 * h;
        out.push((t1, x(t1) - hgo.estimate(&state)));
    }
    out
}

#[test]
fn high_gain_error_follows_its_double_pole_in_closed_form() {
    // With the exact model and d = 0: ė1 = e2 − (2/ε)e1, ė2 = −e1/ε², a
    // double pole at −1/ε; from e(0) = (0, 0.5),
    // e1 = 0.5 t e^{−t/ε}, e2 = 0.5 (1 + t/ε) e^{−t/ε}.
    let eps = 0.05;
    let rows = high_gain_errors(eps, 0.0, 1e-4, 1.0);
    let worst = rows
        .iter()
        .map(|(t, e)| {
            let decay = (-t / eps).exp();
            (e[0] - 0.5 * t * decay)
                .abs()
                .max((e[1] - 0.5 * (1.0 + t / eps) * decay).abs())
        })
        .fold(0.0, f64::max);
    println!("max |e - closed form| = {worst:e}");
    // RK4 at h/ε = 2e-3: relative local error (h/ε)⁵/120 ≈ 3e-16 a step.
    assert!(worst < 1e-10, "{worst}");
}

#[test]
fn high_gain_steady_error_under_an_unmodelled_disturbance_is_of_order_epsilon() {
    // A constant d the model misses: the error settles at e1 = ε² d,
    // e2 = 2ε d (the steady state of the error dynamics above with d
    // added to ė2): O(ε^{N+1−i}).
    let d = 0.3;
    for eps in [0.1, 0.05] {
        let rows = high_gain_errors(eps, d, 1e-4, 3.0);
        let (_, e) = rows.last().unwrap();
        println!("eps = {eps}: e = {e:?}, theory ({}, {})", eps * eps * d, 2.0 * eps * d);
        // After 30 time constants the transient is below e^{−30}·(1 + 30): 3e-12.
        assert!(
            (e[0] - eps * eps * d).abs() < 1e-9 && (e[1] - 2.0 * eps * d).abs() < 1e-9,
            "{e:?}"
        );
    }
}

#[test]
fn bad_parameters_are_named() {
    assert_eq!(LevantDifferentiator::new(6, 1.0).unwrap_err().name, "order");
    assert_eq!(LevantDifferentiator::new(2, 0.0).unwrap_err().name, "lipschitz");
    assert_eq!(LEVANT_GAINS, [1.1, 1.5, 2.0, 3.0, 5.0, 8.0]);
    // Order 0 estimates one state: not enough for a two-state plant.
    let d0 = LevantDifferentiator::new(0, 1.0).unwrap();
    let z = StateEstimator::<f64, 2>::initial_state(&d0, 0.0, 0.0);
    let err = StateEstimator::<f64, 2>::rate(&d0, &EstimatorInput { t: 0.0, y: 0.0, u: 0.0 }, &z).unwrap_err();
    assert!(
        matches!(&err, EvalError::Component { component, .. } if component == "levant"),
        "{err}"
    );
    assert_eq!(
        HighGainObserver::<_, f64, 2>::binomial(DoubleIntegrator, 0.0)
            .unwrap_err()
            .name,
        "epsilon"
    );
    // s² − s + 1 is not Hurwitz.
    assert_eq!(
        HighGainObserver::new(DoubleIntegrator, 0.1, Vector2::new(-1.0, 1.0))
            .unwrap_err()
            .name,
        "alpha"
    );
    // The provided sampled update is forward Euler.
    let hgo = HighGainObserver::<_, f64, 2>::binomial(DoubleIntegrator, 0.1).unwrap();
    let z = Vector2::new(0.2, -0.4);
    let input = EstimatorInput { t: 0.0, y: 0.3, u: 1.5 };
    let rate = hgo.rate(&input, &z).unwrap();
    assert_eq!(hgo.sampled_update(&input, &z, 1e-3).unwrap(), z + rate * 1e-3);
    // ẋ̂ = (x̂2 + 20(y − x̂1), u + 100(y − x̂1)) at ε = 0.1.
    assert!((rate - Vector2::new(-0.4 + 20.0 * 0.1, 1.5 + 100.0 * 0.1)).amax() < 1e-13);
    // The binomial gains: (s + 1)² = s² + 2s + 1; in f32 every bound again.
    assert_eq!(*hgo.alpha(), Vector2::new(2.0, 1.0));
    assert_eq!(hgo.to_scalar::<f32>().unwrap().epsilon(), 0.1_f32);
    assert_eq!(
        LevantDifferentiator::new(3, 2.0_f64)
            .unwrap()
            .to_scalar::<f32>()
            .unwrap()
            .order(),
        3
    );
}
