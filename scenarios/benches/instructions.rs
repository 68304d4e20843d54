//! One closed-loop variant run once, for instruction counts under callgrind
//! (repeatable whatever else the machine does, unlike wall time):
//!
//! ```sh
//! cargo bench -p dobc-scenarios --bench instructions --no-run
//! valgrind --tool=callgrind --callgrind-out-file=/dev/null target/release/deps/instructions-* VARIANT [T_END]
//! ```
//!
//! VARIANT is one of the names printed without an argument. Each runs
//! `T_END` seconds of its loop (default 3 s, 3000 RK4 steps of h = 1e-3).
//! The instructions per step are the difference of the `Collected` totals
//! of two horizons divided by the difference of their steps, so that the
//! start-up and each run's setup cancel: `instructions.sh` beside this file
//! does that for every pendulum variant. `--time [REPS]` times every variant
//! instead, interleaved, and prints each one's minimum and median.
#![allow(clippy::unwrap_used, clippy::expect_used)] // a tool that cannot build should fail loudly

#[path = "loops/fused.rs"]
mod fused;
#[path = "loops/lean.rs"]
mod lean;
#[path = "loops/pendulum_typed.rs"]
mod pendulum_typed;
#[path = "loops/third_order.rs"]
mod third_order;

use std::hint::black_box;

/// The horizon without a second argument: 3 s, 3000 RK4 steps.
const T_END: f64 = 3.0;

/// A named loop run over [0, t_end]: returns one component of its end state.
type Variant = (&'static str, fn(f64) -> f64);

fn main() {
    let variants: [Variant; 11] = [
        ("pendulum-lean", |t_end| {
            lean::pendulum_tracking_lean(black_box(&lean::LeanParameters::canonical()), t_end)[0]
        }),
        ("pendulum-lean-checked", |t_end| {
            lean::pendulum_tracking_lean_checked(black_box(&lean::LeanParameters::canonical()), t_end).unwrap()[0]
        }),
        ("pendulum-fused-literals", |t_end| {
            fused::pendulum_tracking_fused(t_end, 1e-3)[0]
        }),
        ("pendulum-fused-parameters", |t_end| {
            fused::pendulum_tracking_fused_parameters(black_box(&fused::FusedParameters::canonical()), t_end, 1e-3)[0]
        }),
        ("pendulum-composed", |t_end| {
            pendulum_typed::typed_loop(pendulum_typed::ndo(), t_end)[0]
        }),
        // The composed loop with the scenario runner's run-time dispatched
        // observer in place of the typed NDO: what the dispatch costs.
        ("pendulum-composed-spec-observer", |t_end| {
            pendulum_typed::typed_loop(dobc_scenarios::SpecObserver::Ndo(pendulum_typed::ndo()), t_end)[0]
        }),
        ("pendulum-spec", |t_end| {
            let spec = dobc_scenarios::ScenarioSpec {
                t_end,
                ..dobc_scenarios::canonical("pendulum-tracking").unwrap()
            };
            dobc_scenarios::run(&spec, 1_000_000, &mut ()).unwrap().final_error
        }),
        ("third-order-fused-literals", |t_end| third_order::fused(t_end, 1e-3)[0]),
        ("third-order-fused-parameters", |t_end| {
            third_order::fused_parameters(black_box(&third_order::FusedParameters::canonical()), t_end, 1e-3)[0]
        }),
        ("third-order-composed-dense", |t_end| {
            third_order::composed(third_order::DenseServo(third_order::Servo::canonical()), t_end)[0]
        }),
        ("third-order-composed-companion", |t_end| {
            third_order::composed(third_order::CompanionServo(third_order::Servo::canonical()), t_end)[0]
        }),
    ];
    let Some(name) = std::env::args().nth(1) else {
        for (n, _) in variants {
            println!("{n}");
        }
        return;
    };
    if name == "--time" {
        // Interleaved repetitions, minimum and median per variant: the
        // minimum is the least disturbed by other load on the machine.
        let reps: usize = std::env::args().nth(2).and_then(|s| s.parse().ok()).unwrap_or(21);
        let mut times = vec![Vec::new(); variants.len()];
        for _ in 0..reps {
            for (i, (_, run)) in variants.iter().enumerate() {
                let start = std::time::Instant::now();
                black_box(run(black_box(T_END)));
                times[i].push(start.elapsed().as_secs_f64());
            }
        }
        for (i, (n, _)) in variants.iter().enumerate() {
            let t = &mut times[i];
            t.sort_by(f64::total_cmp);
            println!(
                "{n:<34} min {:8.3} ms  median {:8.3} ms",
                t[0] * 1e3,
                t[t.len() / 2] * 1e3
            );
        }
        return;
    }
    // The horizon: the second argument, read at run time (no step count the
    // compiler could fold), 3 s without it.
    let t_end: f64 = match std::env::args().nth(2) {
        Some(s) => s.parse().expect("the second argument is t_end in seconds"),
        None => T_END,
    };
    let Some((_, run)) = variants.iter().find(|(n, _)| *n == name) else {
        eprintln!("unknown variant {name}");
        std::process::exit(2);
    };
    println!("{name}: {}", black_box(run(black_box(t_end))));
}
