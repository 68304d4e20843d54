//! The cost of composition: pendulum-tracking (SPEC §7, the timing scenario)
//! integrated by a hand-fused loop, by the typed composed loop, and through
//! the data-driven canonical scenario; and NDO vs no observer.
#![allow(clippy::unwrap_used, clippy::expect_used)] // a bench that cannot build should fail loudly

#[path = "fused.rs"]
mod fused;

use criterion::{Criterion, criterion_group, criterion_main};
use dobc_controllers::{SmcController, SmcGains};
use dobc_core::nalgebra::Vector2;
use dobc_core::{
    ClosedLoop, Discard, DisturbanceObserver, LinearSurface, RunSettings, Saturation, SinusoidalReference, Truth,
    simulate,
};
use dobc_observers::{LinearGain, Ndo, NoObserver};
use dobc_plants::{ConstantDisturbance, InvertedPendulum, Sinusoid, Sum};
use std::hint::black_box;

/// pendulum-tracking composed from typed parts, with the given observer.
fn typed_loop<O: DisturbanceObserver<f64, 2>>(observer: O, t_end: f64) -> Vector2<f64> {
    let truth = Truth::new(
        InvertedPendulum::<f64>::paper(),
        Sum(
            ConstantDisturbance::new(0.5).unwrap(),
            Sinusoid::new(0.3, 2.0, 0.0).unwrap(),
        ),
    );
    let controller = SmcController::new(
        LinearSurface::new(Vector2::new(1.0, 1.0)).unwrap(),
        Saturation::new(0.05).unwrap(),
        SmcGains::new(1.0).unwrap(),
    );
    let reference = SinusoidalReference::new(0.1, 1.0, 0.0, 0.0).unwrap();
    let lp = ClosedLoop::new(truth, observer, controller, reference);
    let s0 = lp.initial_state(Vector2::zeros(), 0.0);
    simulate(&lp, s0, &RunSettings::rk4(t_end, 1e-3).unwrap(), &mut Discard)
        .unwrap()
        .state
        .x
}

fn ndo() -> Ndo<LinearGain<f64, 2>> {
    Ndo::new(LinearGain::new(Vector2::new(0.0, 1.0)).unwrap())
}

fn canonical_loop() -> f64 {
    let spec = dobc_scenarios::canonical("pendulum-tracking").unwrap();
    dobc_scenarios::run::<f64, _>(&spec, 1_000_000, &mut ())
        .unwrap()
        .final_error
}

fn bench(c: &mut Criterion) {
    // The three must compute the same trajectory before their times mean anything.
    let fused = fused::pendulum_tracking_fused(30.0, 1e-3);
    let typed = typed_loop(ndo(), 30.0);
    assert!((fused[0] - typed[0]).abs() < 1e-9 && (fused[1] - typed[1]).abs() < 1e-9);

    let mut g = c.benchmark_group("pendulum-tracking 30 s RK4");
    g.sample_size(30);
    g.bench_function("fused by hand, literals", |b| {
        b.iter(|| fused::pendulum_tracking_fused(black_box(30.0), 1e-3))
    });
    let q = fused::FusedParameters::canonical();
    g.bench_function("fused by hand, run-time parameters", |b| {
        b.iter(|| fused::pendulum_tracking_fused_parameters(black_box(&q), black_box(30.0), 1e-3))
    });
    g.bench_function("composed, typed", |b| b.iter(|| typed_loop(ndo(), black_box(30.0))));
    g.bench_function("composed, canonical spec (records discarded)", |b| {
        b.iter(canonical_loop)
    });
    g.bench_function("composed, typed, no observer", |b| {
        b.iter(|| typed_loop(NoObserver, black_box(30.0)))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
