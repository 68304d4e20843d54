//! The benchmarks' hand-fused loops compute the same trajectory as the
//! canonical pendulum-tracking scenario (else their timing comparison means
//! nothing); the lean twin the same bits.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

#[path = "../benches/loops/fused.rs"]
mod fused;
#[path = "../benches/loops/lean.rs"]
mod lean;
#[path = "../benches/loops/pendulum_typed.rs"]
mod pendulum_typed;
#[path = "../benches/loops/third_order.rs"]
mod third_order;

use dobc_io::RowSink;
use dobc_scenarios::{canonical, run};

struct Last(Vec<Option<f64>>);

impl RowSink for Last {
    fn columns(&mut self, _: &[String]) -> std::io::Result<()> {
        Ok(())
    }
    fn row(&mut self, v: &[Option<f64>]) -> std::io::Result<()> {
        self.0 = v.to_vec();
        Ok(())
    }
}

#[test]
fn fused_loop_equals_the_composed_one() {
    let spec = canonical("pendulum-tracking").unwrap();
    let mut last = Last(Vec::new());
    run(&spec, 1000, &mut last).unwrap();
    let y = fused::pendulum_tracking_fused(30.0, 1e-3);
    let (x1, x2, d_hat) = (last.0[1].unwrap(), last.0[2].unwrap(), last.0[7].unwrap());
    assert!((x1 - y[0]).abs() < 1e-10, "{x1} vs {}", y[0]);
    assert!((x2 - y[1]).abs() < 1e-10, "{x2} vs {}", y[1]);
    assert!((d_hat - (y[2] + y[1])).abs() < 1e-10);
    let q = fused::pendulum_tracking_fused_parameters(&fused::FusedParameters::canonical(), 30.0, 1e-3);
    for i in 0..3 {
        assert!(
            (q[i] - y[i]).abs() < 1e-10,
            "parametrised fused loop differs at {i}: {} vs {}",
            q[i],
            y[i]
        );
    }
}

/// The lean twin does the library's arithmetic in the library's order, so
/// its end state is the composed loop's and the data-driven path's to the
/// last bit, not merely close: any difference is a difference of operations.
#[test]
fn the_lean_twin_equals_the_library_bit_for_bit() {
    let spec = canonical("pendulum-tracking").unwrap();
    let mut last = Last(Vec::new());
    run(&spec, 1000, &mut last).unwrap();
    let q = lean::LeanParameters::canonical();
    let y = lean::pendulum_tracking_lean(&q, spec.t_end);
    let d_hat = y[2] + q.k * y[1];
    let spec_end = [last.0[1].unwrap(), last.0[2].unwrap(), last.0[7].unwrap()];
    assert_eq!(
        spec_end.map(f64::to_bits),
        [y[0], y[1], d_hat].map(f64::to_bits),
        "{spec_end:?} vs {y:?}"
    );
    let checked = lean::pendulum_tracking_lean_checked(&q, spec.t_end).expect("no check fails on pendulum-tracking");
    assert_eq!(checked.map(f64::to_bits), y.map(f64::to_bits));
    let typed = pendulum_typed::typed_loop(pendulum_typed::ndo(), spec.t_end);
    assert_eq!(
        [typed[0].to_bits(), typed[1].to_bits()],
        [y[0].to_bits(), y[1].to_bits()]
    );
}

#[test]
fn the_third_order_twins_compute_the_same_trajectory() {
    let servo = third_order::Servo::canonical();
    let want = third_order::fused(10.0, 1e-3);
    let params = third_order::fused_parameters(&third_order::FusedParameters::canonical(), 10.0, 1e-3);
    let dense = third_order::composed(third_order::DenseServo(servo), 10.0);
    let companion = third_order::composed(third_order::CompanionServo(servo), 10.0);
    for i in 0..4 {
        for (name, got) in [("parameters", params), ("dense", dense), ("companion", companion)] {
            assert!(
                (got[i] - want[i]).abs() < 1e-10,
                "{name} [{i}]: {} vs {}",
                got[i],
                want[i]
            );
        }
    }
}
