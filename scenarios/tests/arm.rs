//! The built-in scenario of state size 3, `arm-tracking` (the single-link
//! arm of method §6.1 under the NDO and eq. 14): the runner's loop is the
//! typed components' bit for bit, its observer error is the one linear
//! theory predicts, and what the runner does not build for 3 states is an
//! error naming its key.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_controllers::{LinearSurface, Saturation, SmcController, SmcGains};
use dobc_core::nalgebra::Vector3;
use dobc_core::{ClosedLoop, Discard, RunSettings, SinusoidalReference, Truth, simulate};
use dobc_io::RowSink;
use dobc_observers::{LinearGain, Ndo};
use dobc_plants::{ArmParameters, SingleLinkArm, Sinusoid};
use dobc_scenarios::{ControllerSpec, ModelErrorSpec, ScenarioError, ScenarioSpec, SwitchingSpec, canonical};

fn arm() -> ScenarioSpec {
    canonical("arm-tracking").unwrap()
}

/// Keeps the named columns of every row.
struct Columns {
    names: Vec<String>,
    wanted: Vec<&'static str>,
    rows: Vec<Vec<f64>>,
}

impl Columns {
    fn new(wanted: &[&'static str]) -> Self {
        Self {
            names: Vec::new(),
            wanted: wanted.to_vec(),
            rows: Vec::new(),
        }
    }
}

impl RowSink for Columns {
    fn columns(&mut self, names: &[String]) -> std::io::Result<()> {
        self.names = names.to_vec();
        Ok(())
    }
    fn row(&mut self, values: &[Option<f64>]) -> std::io::Result<()> {
        let at = |name: &str| {
            let i = self.names.iter().position(|n| n == name).unwrap();
            values[i].unwrap_or(f64::NAN)
        };
        let row = self.wanted.iter().map(|w| at(w)).collect();
        self.rows.push(row);
        Ok(())
    }
}

#[test]
fn the_scenario_is_the_typed_loop_bit_for_bit() {
    let spec = arm();
    let summary = dobc_scenarios::run(&spec, 1_000_000, &mut ()).unwrap();

    // The same loop composed from the typed components, with the values of
    // scenarios/src/arm_scenario.rs.
    let truth = Truth::new(
        SingleLinkArm::new(ArmParameters::<f64>::benchmark()).unwrap(),
        Sinusoid::new(50.0, 2.0, 0.0).unwrap(),
    );
    let controller = SmcController::new(
        LinearSurface::new(Vector3::new(4.0, 4.0, 1.0)).unwrap(),
        Saturation::new(0.05).unwrap(),
        SmcGains::new(15.0)
            .unwrap()
            .with_kappa(0.25)
            .unwrap()
            .with_min_gain(1e-2)
            .unwrap(),
    );
    let observer = Ndo::new(LinearGain::new(Vector3::new(0.0, 0.0, 20.0)).unwrap());
    let reference = SinusoidalReference::new(0.5, 1.0, 0.0, 0.0).unwrap();
    let lp = ClosedLoop::new(truth, observer, controller, reference);
    let y0 = lp.initial_state(Vector3::zeros(), 0.0);
    let end = simulate(&lp, y0, &RunSettings::rk4(30.0, 1e-3).unwrap(), &mut Discard).unwrap();

    assert_eq!(summary.steps, end.steps + 1, "rows: every step and x(0)");
    assert_eq!(summary.x_final, end.state.x.iter().copied().collect::<Vec<_>>());
}

#[test]
fn the_observer_error_is_the_first_order_filter_of_the_disturbance_rate() {
    // With g2 = e3 and p(x) = λ x3 the NDO's error obeys d~' = −λ d~ + d'
    // exactly (eq. 12), so for d = A sin ωt its steady amplitude is
    // A ω / √(ω² + λ²) = 50·2/√404 = 4.9752 (the initial error d(0) − d̂(0)
    // = 0 and the transient of the particular solution decay as e^{−λt},
    // below 1e-40 after 5 s).
    let spec = arm();
    let mut rows = Columns::new(&["t", "d", "d_hat"]);
    dobc_scenarios::run(&spec, 1, &mut rows).unwrap();
    let late = rows.rows.iter().filter(|r| r[0] >= 5.0);
    let max_d_tilde = late.map(|r| (r[1] - r[2]).abs()).fold(0.0, f64::max);
    let (a, omega, lambda) = (50.0_f64, 2.0_f64, 20.0_f64);
    let predicted = a * omega / (omega * omega + lambda * lambda).sqrt();
    // The peak is sampled every h = 1e-3 s: the sampled maximum is below the
    // true one by at most 1 − cos(ω h/2) ≈ 5e-7 relative; RK4's error at
    // h = 1e-3 is smaller still. 1e-5 relative covers both.
    assert!(
        (max_d_tilde - predicted).abs() <= 1e-5 * predicted,
        "max |d~| = {max_d_tilde}, linear theory {predicted}"
    );
}

fn invalid_key(e: ScenarioError) -> (String, String) {
    match e {
        ScenarioError::Invalid { key, message } => (key, message),
        other => panic!("expected an invalid value, got {other}"),
    }
}

#[test]
fn what_the_runner_does_not_build_for_three_states_names_its_key() {
    // The nonsingular terminal surface is a second-order design.
    let mut spec = arm();
    spec.controller = ControllerSpec::Ntsm {
        beta: 2.0,
        p: 5,
        q: 3,
        eta: 15.0,
        kappa: 0.25,
        switching: SwitchingSpec::Sign,
        min_gain: 1e-2,
    };
    let (key, message) = invalid_key(dobc_scenarios::validate(&spec).unwrap_err());
    assert_eq!(key, "controller.kind");
    assert!(
        message.contains("second-order") && message.contains("3 states"),
        "{message}"
    );

    // The adaptive controller is compiled for the 2-state plants only.
    let mut spec = arm();
    spec.controller = canonical("pendulum-adaptive").unwrap().controller;
    let (key, message) = invalid_key(dobc_scenarios::validate(&spec).unwrap_err());
    assert_eq!(key, "controller.kind");
    assert!(message.contains("2-state plants"), "{message}");

    // The pendulum's Δf is a 2-state model.
    let mut spec = arm();
    spec.truth.model_error = ModelErrorSpec::Pendulum { a: -0.2, b: -0.15 };
    let (key, message) = invalid_key(dobc_scenarios::validate(&spec).unwrap_err());
    assert_eq!(key, "truth.model_error.kind");
    assert!(message.contains("has 3"), "{message}");

    // x(0), the NDO's l and the surface's c need 3 entries.
    for (edit, want) in [
        (
            (|s: &mut ScenarioSpec| s.x0 = vec![0.0, 0.0]) as fn(&mut ScenarioSpec),
            "x0",
        ),
        (
            |s: &mut ScenarioSpec| s.observer = dobc_scenarios::ObserverSpec::Ndo { l: vec![0.0, 20.0] },
            "observer.l",
        ),
        (
            |s: &mut ScenarioSpec| {
                if let ControllerSpec::Smc { c, .. } = &mut s.controller {
                    *c = vec![1.0, 1.0];
                }
            },
            "controller.c",
        ),
    ] {
        let mut spec = arm();
        edit(&mut spec);
        let (key, message) = invalid_key(dobc_scenarios::validate(&spec).unwrap_err());
        assert_eq!(key, want);
        assert!(message.contains("expected 3 values, got 2"), "{key}: {message}");
    }
}

#[test]
fn the_file_round_trips() {
    let spec = arm();
    let text = dobc_scenarios::to_toml(&spec).unwrap();
    assert!(text.contains("kind = \"arm\""), "{text}");
    assert_eq!(dobc_scenarios::from_toml(&text).unwrap(), spec);
    assert_eq!(spec.plant.state_size(), 3);
}
