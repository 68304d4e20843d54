//! The cost of composition: pendulum-tracking (method §7, the timing scenario)
//! integrated by a hand-fused loop, by the typed composed loop, and through
//! the data-driven canonical scenario; and NDO vs no observer.
#![allow(clippy::unwrap_used, clippy::expect_used)] // a bench that cannot build should fail loudly

#[path = "loops/fused.rs"]
mod fused;
#[path = "loops/lean.rs"]
mod lean;
#[path = "loops/pendulum_typed.rs"]
mod pendulum_typed;
#[path = "loops/third_order.rs"]
mod third_order;

use pendulum_typed::{ndo, typed_loop};

use criterion::{Criterion, criterion_group, criterion_main};
use dobc_observers::NoObserver;
use std::hint::black_box;

fn canonical_loop() -> f64 {
    let spec = dobc_scenarios::canonical("pendulum-tracking").unwrap();
    dobc_scenarios::run(&spec, 1_000_000, &mut ()).unwrap().final_error
}

fn bench(c: &mut Criterion) {
    // The three must compute the same trajectory before their times mean anything.
    let fused = fused::pendulum_tracking_fused(30.0, 1e-3);
    let typed = typed_loop(ndo(), 30.0);
    assert!((fused[0] - typed[0]).abs() < 1e-9 && (fused[1] - typed[1]).abs() < 1e-9);
    // The lean twin does the library's arithmetic: the same bits.
    let q_lean = lean::LeanParameters::canonical();
    let lean_end = lean::pendulum_tracking_lean(&q_lean, 30.0);
    assert_eq!(
        [lean_end[0], lean_end[1]].map(f64::to_bits),
        [typed[0], typed[1]].map(f64::to_bits)
    );

    let mut g = c.benchmark_group("pendulum-tracking 30 s RK4");
    g.sample_size(30);
    g.bench_function("lean by hand, run-time parameters, same bits", |b| {
        b.iter(|| lean::pendulum_tracking_lean(black_box(&q_lean), black_box(30.0)))
    });
    g.bench_function("lean by hand, with the library's checks", |b| {
        b.iter(|| lean::pendulum_tracking_lean_checked(black_box(&q_lean), black_box(30.0)))
    });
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

    // A user's third-order companion-form plant, dense and with its
    // structure known to the types, against its hand-fused twin.
    let servo = third_order::Servo::canonical();
    let fused3 = third_order::fused(30.0, 1e-3);
    for composed in [
        third_order::composed(third_order::DenseServo(servo), 30.0),
        third_order::composed(third_order::CompanionServo(servo), 30.0),
    ] {
        for i in 0..4 {
            assert!((fused3[i] - composed[i]).abs() < 1e-9, "{fused3:?} vs {composed:?}");
        }
    }
    let mut g = c.benchmark_group("third-order servo 30 s RK4");
    g.sample_size(30);
    g.bench_function("fused by hand, literals", |b| {
        b.iter(|| third_order::fused(black_box(30.0), 1e-3))
    });
    let q3 = third_order::FusedParameters::canonical();
    g.bench_function("fused by hand, run-time parameters", |b| {
        b.iter(|| third_order::fused_parameters(black_box(&q3), black_box(30.0), 1e-3))
    });
    g.bench_function("composed, dense AffineTerms", |b| {
        b.iter(|| third_order::composed(third_order::DenseServo(servo), black_box(30.0)))
    });
    g.bench_function("composed, CompanionTerms", |b| {
        b.iter(|| third_order::composed(third_order::CompanionServo(servo), black_box(30.0)))
    });
    g.finish();
}

/// pendulum-tracking through the data-driven path with another integrator.
fn tracking_with(integrator: dobc_scenarios::IntegratorSpec) -> f64 {
    let spec = dobc_scenarios::ScenarioSpec {
        integrator,
        ..dobc_scenarios::canonical("pendulum-tracking").unwrap()
    };
    dobc_scenarios::run(&spec, usize::MAX, &mut ()).unwrap().final_error
}

/// Time to accuracy: each integrator at the coarsest setting that puts the
/// state at t = 30 s within 1e-10 of a tight reference (the settings are
/// checked by tests/time_to_accuracy.rs).
fn time_to_accuracy(c: &mut Criterion) {
    use dobc_scenarios::IntegratorSpec;
    let adaptive = |dop853: bool, tol: f64| {
        let (atol, rtol, h_initial, h_min, h_max) = (tol, tol, 1e-3, 1e-12, 1.0);
        if dop853 {
            IntegratorSpec::Dop853 {
                atol,
                rtol,
                h_initial,
                h_min,
                h_max,
            }
        } else {
            IntegratorSpec::DormandPrince45 {
                atol,
                rtol,
                h_initial,
                h_min,
                h_max,
            }
        }
    };
    let mut g = c.benchmark_group("pendulum-tracking to 1e-10 at t = 30 s");
    g.sample_size(30);
    g.bench_function("RK4, h = 3e-3 (40 001 evaluations)", |b| {
        b.iter(|| tracking_with(IntegratorSpec::Rk4 { dt: black_box(3e-3) }))
    });
    g.bench_function("Dormand-Prince 5(4), tol 3e-10 (14 624 evaluations)", |b| {
        b.iter(|| tracking_with(adaptive(false, black_box(3e-10))))
    });
    g.bench_function("DOP853, tol 1e-8 (6 455 evaluations)", |b| {
        b.iter(|| tracking_with(adaptive(true, black_box(1e-8))))
    });
    g.finish();
}

criterion_group!(benches, bench, time_to_accuracy);
criterion_main!(benches);
