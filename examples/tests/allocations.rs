//! No heap allocation per integrator step or per control evaluation: the
//! closed loop, its controllers and observers, the three integrators and the
//! record path run on stack values only. Measured with a counting global
//! allocator (allocation-counter), on this thread.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use allocation_counter::measure;
use dobc::approximators::{GaussianRbf, RbfLayout};
use dobc::controllers::{
    AdaptiveSmcController, ErrorBoundLaw, InputBoundEstimator, InputBoundLaw, LinearSurface, Saturation, SmcController,
    SmcGains, SquaredStates, WeightLaw,
};
use dobc::core::nalgebra::Vector2;
use dobc::core::{
    ClosedLoop, Discard, Dop853, DormandPrince45, Integrator, Rk4, RunSettings, SinusoidalReference, Stepper, System,
    Truth, simulate,
};
use dobc::io::CsvSink;
use dobc::observers::{LinearGain, Ndo};
use dobc::plants::{
    ConstantDisturbance, InvertedPendulum, PendulumModelError, QuadraticInputUncertainty, Sinusoid, Sum,
};
use dobc_scenarios::{ScenarioSpec, canonical};

fn smc() -> SmcController<LinearSurface<f64, 2>, Saturation<f64>, f64> {
    SmcController::new(
        LinearSurface::new(Vector2::new(1.0, 1.0)).unwrap(),
        Saturation::new(0.05).unwrap(),
        SmcGains::new(1.0).unwrap(),
    )
}

/// pendulum-tracking composed by hand.
fn tracking() -> impl System<f64, State = dobc::core::LoopState<f64, 2, dobc::core::nalgebra::Vector1<f64>, ()>> {
    let d = Sum(
        ConstantDisturbance::new(0.5).unwrap(),
        Sinusoid::new(0.3, 2.0, 0.0).unwrap(),
    );
    ClosedLoop::new(
        Truth::new(InvertedPendulum::paper(), d),
        Ndo::new(LinearGain::new(Vector2::new(0.0, 1.0)).unwrap()),
        smc(),
        SinusoidalReference::new(0.1, 1.0, 0.0, 0.0).unwrap(),
    )
}

/// The counter is live: a zero below cannot pass vacuously.
#[test]
fn the_counter_sees_an_allocation() {
    let info = measure(|| {
        std::hint::black_box(Vec::<f64>::with_capacity(4));
    });
    assert_eq!(info.count_total, 1);
}

#[test]
fn control_evaluations_and_steps_allocate_nothing() {
    let lp = tracking();
    let s = dobc::core::LoopState {
        x: Vector2::new(0.05, -0.02),
        observer: dobc::core::nalgebra::Vector1::new(0.1),
        controller: (),
    };
    let info = measure(|| {
        for i in 0..1000 {
            let r = lp.rate(i as f64 * 1e-3, &s).unwrap();
            std::hint::black_box(r);
        }
    });
    assert_eq!(info.count_total, 0, "closed-loop evaluations allocated");

    let info = measure(|| {
        let mut y = s;
        for i in 0..1000 {
            y = Rk4.step(&lp, i as f64 * 1e-3, &y, 1e-3).unwrap().0;
        }
        std::hint::black_box(y);
    });
    assert_eq!(info.count_total, 0, "RK4 steps allocated");

    for (name, mut advance) in [
        (
            "Dormand-Prince 5(4)",
            Box::new({
                let mut st = DormandPrince45::new(1e-9, 1e-9, 1e-3, 1e-12, 1.0).unwrap().stepper();
                move |lp: &_, t, y: &_| st.advance(lp, t, y, 30.0).map(|a| (a.t, a.state))
            }) as Box<dyn FnMut(&_, f64, &_) -> _>,
        ),
        (
            "DOP853",
            Box::new({
                let mut st = Dop853::new(1e-9, 1e-9, 1e-3, 1e-12, 1.0).unwrap().stepper();
                move |lp: &_, t, y: &_| st.advance(lp, t, y, 30.0).map(|a| (a.t, a.state))
            }),
        ),
    ] {
        // The first step caches its first stage; measure the steps after it.
        let (mut t, mut y) = advance(&lp, 0.0, &s).unwrap();
        let info = measure(|| {
            for _ in 0..200 {
                (t, y) = advance(&lp, t, &y).unwrap();
            }
        });
        assert_eq!(info.count_total, 0, "{name} steps allocated");
    }
}

#[test]
fn adaptive_control_allocates_nothing() {
    let truth = Truth::new(InvertedPendulum::paper(), ConstantDisturbance::new(0.2).unwrap())
        .with_model_error(PendulumModelError::paper())
        .with_input_uncertainty(QuadraticInputUncertainty::paper());
    let controller = AdaptiveSmcController::<_, _, _, _, _, _, _, 10>::new(
        smc(),
        GaussianRbf::new(RbfLayout::<f64, 2, 10>::diagonal(-1.0, 1.0, 1.0).unwrap()),
        WeightLaw::scaled_identity(10.0).unwrap(),
        ErrorBoundLaw::new(0.5).unwrap(),
        InputBoundEstimator::<_, _, 2>::new(SquaredStates, InputBoundLaw::scaled_identity(1.0).unwrap()),
    );
    let lp = ClosedLoop::new(
        truth,
        Ndo::new(LinearGain::new(Vector2::new(0.0, 1.0)).unwrap()),
        controller,
        SinusoidalReference::new(0.1, 1.0, 0.0, 0.0).unwrap(),
    );
    let s0 = lp.initial_state(Vector2::new(0.2, 0.1), -1.0);
    let info = measure(|| {
        let mut y = s0;
        for i in 0..1000 {
            y = Rk4.step(&lp, i as f64 * 1e-3, &y, 1e-3).unwrap().0;
        }
        std::hint::black_box(y);
    });
    assert_eq!(info.count_total, 0, "adaptive steps allocated");
}

/// `simulate` and the run-record path: whatever a run allocates is set-up,
/// the same for a short and a long horizon, so nothing per step or per row.
#[test]
fn a_longer_run_allocates_no_more() {
    let lp = tracking();
    let s0 = dobc::core::LoopState {
        x: Vector2::zeros(),
        observer: dobc::core::nalgebra::Vector1::new(0.0),
        controller: (),
    };
    let count = |t_end: f64, integrator: Integrator<f64>| {
        let settings = RunSettings {
            t0: 0.0,
            t_end,
            integrator,
            record_every: 1,
        };
        measure(|| {
            simulate(&lp, s0, &settings, &mut Discard).unwrap();
        })
        .count_total
    };
    for integrator in [
        Integrator::Rk4 { h: 1e-3 },
        Integrator::DormandPrince45(DormandPrince45::new(1e-9, 1e-9, 1e-3, 1e-12, 1.0).unwrap()),
        Integrator::Dop853(Dop853::new(1e-9, 1e-9, 1e-3, 1e-12, 1.0).unwrap()),
    ] {
        assert_eq!(count(1.0, integrator), 0, "{integrator:?}");
        assert_eq!(count(3.0, integrator), 0, "{integrator:?}");
    }

    // The data-driven loop of a scenario, writing its CSV record.
    let spec = |t_end: f64| ScenarioSpec {
        t_end,
        ..canonical("pendulum-tracking").unwrap()
    };
    let run = |t_end: f64| {
        measure(|| {
            let mut sink = CsvSink::new(std::io::sink());
            dobc_scenarios::run(&spec(t_end), 1, &mut sink).unwrap();
        })
        .count_total
    };
    let (short, long) = (run(1.0), run(3.0));
    assert_eq!(
        short, long,
        "the record path allocated per row: {short} for 1 s, {long} for 3 s"
    );
}
