//! A user's own multi-input plant (method §4.1), written as a downstream
//! crate writes it, through the `dobc` facade: two carts on a rail joined
//! by a spring, each pushed by a force, the second cart's actuator mounted
//! on the first (its reaction pushes the first cart back):
//!
//! ```text
//! m1 v̇1 = −k (p1 − p2) − c v1 + u1 − u2 + d1
//! m2 v̇2 = −k (p2 − p1) − c v2 + u2 + d2
//! ```
//!
//! x = [p1, p2, v1, v2], N = 4, M = P = 2: G1 = [0; [[1/m1, −1/m1], [0, 1/m2]]]
//! and G2 = [0; diag(1/m1, 1/m2)]. The unknown forces d are a constant
//! load on each cart and Coulomb friction on the first. The vector NDO
//! with p(x) = L x (Λ = L G2 = 10 I) estimates them; the multi-input SMC
//! on σ = 2 (p − p_d) + v places the carts at 0.5 m and 1.2 m.
//!
//! Run: `cargo run -p dobc-examples --example two_carts`.

use dobc::prelude::*;

/// The nominal model: masses, spring and damping the controller knows.
#[derive(Debug, Clone, Copy)]
struct TwoCarts {
    /// Masses m1, m2 (kg).
    m: [f64; 2],
    /// Spring constant k (N/m).
    k: f64,
    /// Viscous damping c (N s/m).
    c: f64,
}

impl MultiInputPlant<f64, 4, 2, 2> for TwoCarts {
    fn terms(&self, x: &SVector<f64, 4>) -> MultiInputTerms<f64, 4, 2, 2> {
        let [m1, m2] = self.m;
        let stretch = x[0] - x[1];
        let f = SVector::<f64, 4>::new(
            x[2],
            x[3],
            (-self.k * stretch - self.c * x[2]) / m1,
            (self.k * stretch - self.c * x[3]) / m2,
        );
        let g1 = SMatrix::<f64, 4, 2>::new(0.0, 0.0, 0.0, 0.0, 1.0 / m1, -1.0 / m1, 0.0, 1.0 / m2);
        let g2 = SMatrix::<f64, 4, 2>::new(0.0, 0.0, 0.0, 0.0, 1.0 / m1, 0.0, 0.0, 1.0 / m2);
        MultiInputTerms { f, g1, g2 }
    }
}

/// The unknown forces (N): loads of 0.8 N and −0.5 N, and Coulomb friction
/// of 1 N on the first cart, smoothed over 5 cm/s.
fn unknown_forces(_t: f64, x: &SVector<f64, 4>) -> SVector<f64, 2> {
    Vector2::new(0.8 - (x[2] / 0.05).tanh(), -0.5)
}

/// What a run shows.
struct Outcome {
    final_x: SVector<f64, 4>,
    d: SVector<f64, 2>,
    d_hat: Option<SVector<f64, 2>>,
    max_abs_u: f64,
}

const TARGET: [f64; 2] = [0.5, 1.2];

/// 20 s from rest at the origin, with or without the observer.
fn run<O: MultiInputObserver<f64, 4, 2, 2> + Copy>(observer: O) -> Result<Outcome, Box<dyn std::error::Error>> {
    let plant = TwoCarts {
        m: [2.0, 1.0],
        k: 4.0,
        c: 0.3,
    };
    let truth = MultiInputTruth::new(plant, FnVectorDisturbance(unknown_forces));
    let sat = Saturation::new(0.02)?;
    // η = 0.3 per channel (in σ̇'s units, m/s²), below what the loads give
    // σ̇ at rest, C G2 d = [0.8/2, −0.5/1]: without the observer the
    // boundary layer cannot hold them.
    let controller = MultiInputSmc::mechanical(
        Vector2::new(2.0, 2.0),
        [sat, sat],
        MultiInputSmcGains::new(Vector2::new(0.3, 0.3))?,
    )?;
    let reference = ConstantReference::new(SVector::<f64, 4>::new(TARGET[0], TARGET[1], 0.0, 0.0))?;
    let lp = MultiInputLoop::new(truth, observer, controller, reference);
    let s0 = lp.initial_state(SVector::<f64, 4>::zeros(), Vector2::zeros());
    let mut max_abs_u = 0.0_f64;
    let mut last = None;
    let mut seen = watch(|_t, _s: &_, o: &MultiInputOutput<f64, 4, 2, 2>| {
        max_abs_u = max_abs_u.max(o.u.amax());
        last = Some((o.d, o.d_hat));
    });
    let end = simulate(&lp, s0, &RunSettings::rk4(20.0, 1e-3)?, &mut seen)?;
    let (d, d_hat) = last.ok_or("the run recorded no step")?;
    Ok(Outcome {
        final_x: end.state.x,
        d,
        d_hat,
        max_abs_u,
    })
}

/// The observer of this design: p(x) = L x with L = [0, 0, 20, 0; 0, 0, 0, 10],
/// so Λ = L G2 = 10 I (checked Hurwitz at the start).
fn observer() -> Result<VectorNdo<f64, 4, 2>, Box<dyn std::error::Error>> {
    let ndo = VectorNdo::new(SMatrix::<f64, 2, 4>::new(0.0, 0.0, 20.0, 0.0, 0.0, 0.0, 0.0, 10.0))?;
    let plant = TwoCarts {
        m: [2.0, 1.0],
        k: 4.0,
        c: 0.3,
    };
    let x0 = SVector::<f64, 4>::zeros();
    ndo.check_hurwitz(&x0, &plant.terms(&x0))?;
    Ok(ndo)
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let with = run(observer()?)?;
    let without = run(NoObserver)?;
    println!(
        "with the NDO:    p = [{:.5}, {:.5}] m (targets 0.5, 1.2), d = {:?}, d_hat = {:?}, max |u| = {:.3} N",
        with.final_x[0],
        with.final_x[1],
        with.d.as_slice(),
        with.d_hat.map(|d| d.as_slice().to_vec()),
        with.max_abs_u
    );
    println!(
        "without it:      p = [{:.5}, {:.5}] m",
        without.final_x[0], without.final_x[1]
    );
    Ok(())
}

#[test]
fn the_observer_holds_the_carts_at_their_targets() {
    let with = run(observer().unwrap()).unwrap();
    // With d̂ → d the loop holds |σⱼ| ≤ φ = 0.02, so |p_j − p_dj| ≤ φ/λ =
    // 0.01 (method §2 per channel); at rest σ → 0 and the error with it.
    for (p, target) in with.final_x.iter().zip(TARGET) {
        assert!((p - target).abs() < 1e-3, "{}", with.final_x);
    }
    let d_hat = with.d_hat.unwrap();
    // At rest the friction vanishes: d → [0.8, −0.5], and d̂ with it.
    assert!((with.d - Vector2::new(0.8, -0.5)).amax() < 1e-2, "{}", with.d);
    assert!((d_hat - with.d).amax() < 1e-3, "{d_hat} vs {}", with.d);
    assert!(with.max_abs_u < 20.0, "{}", with.max_abs_u);
    // Without the observer the loads push the carts off by more than
    // the boundary layer allows: η = 0.3 cannot reject C G2 d = [0.4, −0.5]
    // (measured: p = [0.6217, −1.9500] m after 20 s, and drifting).
    let without = run(NoObserver).unwrap();
    let off = without
        .final_x
        .iter()
        .zip(TARGET)
        .map(|(p, target)| (p - target).abs())
        .fold(0.0, f64::max);
    assert!(off > 0.01, "{}", without.final_x);
}
