//! The surfaces and controllers beyond eq. (14)'s linear surface, in the
//! closed loop with the NDO and without observer: the nonsingular terminal
//! surface's finite time on the surface, the integral surface's absent
//! reaching phase, Feng, Yu & Man's law from the eq. (14) construction, and
//! the super-twisting controller.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests fail loudly by design

use dobc_controllers::{
    FixedTimeSurface, IntegralSurface, LinearSurface, NonsingularTerminalSurface, PredefinedTimeSurface, Saturation,
    Sign, SmcController, SmcGains, SuperTwistingController, SuperTwistingGains,
};
use dobc_core::nalgebra::Vector2;
use dobc_core::{
    ClosedLoop, ConstantReference, Controller, ControllerInput, DisturbanceObserver, LoopOutput, LoopState, OdeState,
    Plant, Reference, ReferencePoint, RunSettings, SinusoidalReference, TruePlant, Truth, VectorFields, simulate,
};
use dobc_observers::{LinearGain, Ndo, NoObserver};
use dobc_plants::{ConstantDisturbance, InvertedPendulum, SineOfStateProduct, Sinusoid, Sum};

/// One recorded step.
#[derive(Debug, Clone, Copy)]
struct Row {
    t: f64,
    e: Vector2<f64>,
    sigma: f64,
    u: f64,
    d_tilde: f64,
}

fn run<P, O, C, R>(lp: &ClosedLoop<2, P, O, C, R>, x0: Vector2<f64>, d_hat0: f64, t_end: f64, h: f64) -> Vec<Row>
where
    P: TruePlant<f64, 2>,
    O: DisturbanceObserver<f64, 2>,
    C: Controller<f64, 2>,
    R: Reference<f64, 2>,
    LoopState<f64, 2, O::State, C::State>: OdeState<f64>,
{
    let mut rows = Vec::new();
    let mut rec = |t: f64, s: &LoopState<f64, 2, O::State, C::State>, o: &LoopOutput<f64, 2>| {
        rows.push(Row {
            t,
            e: s.x - o.x_ref,
            sigma: o.sigma.unwrap(),
            u: o.u,
            d_tilde: o.d - o.d_hat.unwrap_or(0.0),
        });
        Ok(())
    };
    simulate(
        lp,
        lp.initial_state(x0, d_hat0),
        &RunSettings::rk4(t_end, h).unwrap(),
        &mut rec,
    )
    .unwrap();
    rows
}

fn ndo() -> Ndo<LinearGain<f64, 2>> {
    Ndo::new(LinearGain::new(Vector2::new(0.0, 1.0)).unwrap())
}

fn ntsm() -> NonsingularTerminalSurface<f64> {
    NonsingularTerminalSurface::new(2.0, 5, 3).unwrap()
}

/// Reaching time t_r (first sign change of s, or first |s| ≤ `s_band`), e1
/// there, and the first time after t_r at which |e1| ≤ `tol` and stays
/// there.
fn on_surface_times(rows: &[Row], s_band: f64, tol: f64) -> (f64, f64, f64) {
    let k = rows
        .windows(2)
        .position(|w| w[0].sigma * w[1].sigma <= 0.0 || w[1].sigma.abs() <= s_band)
        .expect("s never reached 0");
    let reach = rows[k + 1];
    let last_out = rows
        .iter()
        .rposition(|r| r.e[0].abs() > tol)
        .expect("e1 started inside tol");
    assert!(last_out + 1 < rows.len(), "|e1| never settled within {tol}");
    (reach.t, reach.e[0], rows[last_out + 1].t)
}

#[test]
fn ntsm_converges_on_the_surface_within_the_finite_time_bound_across_step_sizes() {
    let surface = ntsm();
    let truth = Truth::new(InvertedPendulum::<f64>::paper(), SineOfStateProduct::new(0.2).unwrap());
    for h in [2e-3, 1e-3, 5e-4] {
        let with_ndo = ClosedLoop::new(
            truth,
            ndo(),
            SmcController::new(surface, Sign, SmcGains::new(1.0).unwrap()),
            ConstantReference::origin(),
        );
        let without = ClosedLoop::new(
            truth,
            NoObserver,
            SmcController::new(surface, Sign, SmcGains::new(1.0).unwrap()),
            ConstantReference::origin(),
        );
        for (name, rows) in [
            ("NDO", run(&with_ndo, Vector2::new(0.2, 0.1), -1.0, 15.0, h)),
            ("none", run(&without, Vector2::new(0.2, 0.1), 0.0, 15.0, h)),
        ] {
            let tol = 1e-4;
            let (t_r, e1_r, t_c) = on_surface_times(&rows, 0.0, tol);
            let bound = surface.time_on_surface(e1_r);
            let measured = t_c - t_r;
            println!(
                "{name} h = {h}: t_r = {t_r:.4}, e1(t_r) = {e1_r:.4e}, |e1| <= {tol} after {measured:.4} s, bound {bound:.4} s"
            );
            assert!(
                measured > 0.0 && measured <= bound,
                "{name} h = {h}: {measured} > bound {bound}"
            );
            // Not vacuous: the bound is not a huge over-estimate either
            // (the time to |e1| = tol on the exact surface is the bound
            // minus p tol^{1−q/p}/(β^{q/p}(p − q)).
            let to_tol = bound - surface.time_on_surface(tol);
            assert!(
                measured >= 0.8 * to_tol,
                "{name} h = {h}: {measured} much below {to_tol}"
            );
        }
    }
}

/// Eq. (14) with sign switching (η = 2) and the NDO on `surface`, pendulum
/// with d = 0.2 sin(x1 x2), from each x(0) of `starts`: (e1(t_r), the
/// measured time from t_r to |e1| ≤ `tol` for good), h = 1e-3.
fn times_on_surface<S>(surface: S, starts: &[Vector2<f64>], tol: f64) -> Vec<(f64, f64)>
where
    S: dobc_core::SlidingSurface<f64, 2, State = ()> + Copy,
{
    let truth = Truth::new(InvertedPendulum::<f64>::paper(), SineOfStateProduct::new(0.2).unwrap());
    let lp = ClosedLoop::new(
        truth,
        ndo(),
        SmcController::new(surface, Sign, SmcGains::new(2.0).unwrap()),
        ConstantReference::origin(),
    );
    starts
        .iter()
        .map(|&x0| {
            let rows = run(&lp, x0, 0.0, 8.0, 1e-3);
            // Reached: s changes sign or enters the O(ηh) band |s| ≤ 2ηh
            // (RK4 on the discontinuous sign law can slide on one side of
            // s = 0, inside that band).
            let (t_r, e1_r, t_c) = on_surface_times(&rows, 4e-3, tol);
            (e1_r, t_c - t_r)
        })
        .collect()
}

/// From x(0) = (0.1, 0), (0.4, 0), (1, 0) and from e1 = 1.2 on s = 0 (below
/// π/2, where the pendulum's b vanishes; `s_at_rest` is s at (1.2, 0)): the
/// time from reaching to |e1| ≤ 1e-4 is below `bound` and within 5 steps of
/// the exact time `exact(e1(t_r)) − exact(1e-4)` (s in its O(ηh) band, the
/// NDO's d̃ moving it). Returns the time from the start on the surface.
fn settles_within<S>(name: &str, surface: S, s_at_rest: f64, bound: f64, exact: impl Fn(f64) -> f64) -> f64
where
    S: dobc_core::SlidingSurface<f64, 2, State = ()> + Copy,
{
    let tol = 1e-4;
    let starts = [
        Vector2::new(0.1, 0.0),
        Vector2::new(0.4, 0.0),
        Vector2::new(1.0, 0.0),
        Vector2::new(1.2, -s_at_rest),
    ];
    let times = times_on_surface(surface, &starts, tol);
    for &(e1_r, measured) in &times {
        let expect = exact(e1_r) - exact(tol);
        println!(
            "{name}: e1(t_r) = {e1_r:.4e}, to |e1| <= {tol} in {measured:.4} s, exact {expect:.4} s, bound {bound} s"
        );
        assert!(
            measured > 0.0 && measured <= bound,
            "{name}: {measured} > bound {bound}"
        );
        assert!(
            (measured - expect).abs() <= 5e-3,
            "{name}: {measured} vs exact {expect}"
        );
    }
    times[3].1
}

#[test]
fn fixed_time_surface_settles_within_polyakovs_bound_from_every_start() {
    let surface = FixedTimeSurface::new(1.0, 1.0, 0.5, 1.5).unwrap();
    let bound = surface.settling_time_bound();
    // 1/(α(1 − p)) + 1/(β(q − 1)) = 2 + 2.
    assert_eq!(bound, 4.0);
    let s_at_rest = surface.s(&Vector2::new(1.2, 0.0));
    let measured = settles_within("fixed time", surface, s_at_rest, bound, |e1| {
        surface.time_on_surface(e1)
    });
    // Tightness: from e1 = 1.2 on the surface the exact time is
    // 2 atan(√1.2) = 1.661 s, the bound 4 s within a factor 2.41 of it (and
    // 4/π = 1.27 of the supremum π, unit-tested with the closed form).
    assert!(measured >= bound / 2.5, "{measured} far below the bound {bound}");
}

#[test]
fn predefined_time_surface_settles_before_t_c_and_approaches_it() {
    let surface = PredefinedTimeSurface::new(1.5, 0.5).unwrap();
    let s_at_rest = surface.s(&Vector2::new(1.2, 0.0));
    let measured = settles_within("predefined time", surface, s_at_rest, 1.5, |e1| {
        surface.time_on_surface(e1)
    });
    // Tightness: from e1 = 1.2 on the surface the exact time is
    // 1.5(1 − e^{−√1.2}) = 0.9978 s; T_c within a factor 1.51 of it.
    assert!(measured >= 1.5 / 1.55, "{measured} far below T_c");
}

#[test]
fn eq_14_on_the_terminal_surface_is_feng_yu_man_law() {
    let surface = ntsm();
    let (eta, beta, p, q) = (1.5, 2.0, 5.0, 3.0);
    let c = SmcController::new(surface, Sign, SmcGains::new(eta).unwrap());
    let plant = InvertedPendulum::<f64>::paper();
    let r = SinusoidalReference::new(0.1, 1.0, 0.0, 0.0).unwrap();
    for (t, x) in [
        (0.3, Vector2::new(0.2, -0.15)),
        (1.7, Vector2::new(-0.1, 0.4)),
        (2.2, Vector2::new(0.05, 0.0)),
    ] {
        let reference: ReferencePoint<f64, 2> = r.at(t);
        let terms = plant.terms(&x);
        let input = ControllerInput {
            t,
            x: &x,
            reference: &reference,
            terms: &terms,
            estimate: None,
        };
        let u = c.control(&input, &()).unwrap().u;
        let e = x - reference.state;
        let pw = |v: f64, r: f64| v.signum() * v.abs().powf(r);
        let s = e[0] + pw(e[1], p / q) / beta;
        let (f_n, b, _) = terms.last_row();
        let feng = -(f_n - reference.rate[1] + beta * q / p * pw(e[1], 2.0 - p / q) + eta * s.signum()) / b;
        assert!(
            (u - feng).abs() < 1e-12 * (1.0 + feng.abs()),
            "t = {t}: {u} vs Feng {feng}"
        );
    }
}

#[test]
fn ism_sigma_stays_at_rounding_level_while_the_estimate_is_exact() {
    let plant = InvertedPendulum::<f64>::paper();
    let surface = IntegralSurface::with_nominal_pole(Vector2::new(1.0, 1.0), 2.0).unwrap();
    let smc = SmcController::new(surface, Saturation::new(0.05).unwrap(), SmcGains::new(1.0).unwrap());
    // d = 1.5 constant and the NDO starts at d̂(0) = 1.5: d̃ ≡ 0.
    let exact = ClosedLoop::new(
        Truth::new(plant, ConstantDisturbance::new(1.5).unwrap()),
        ndo(),
        smc,
        ConstantReference::origin(),
    );
    // No observer and no disturbance: d̃ = d = 0.
    let undisturbed = ClosedLoop::new(
        Truth::new(plant, ConstantDisturbance::new(0.0).unwrap()),
        NoObserver,
        smc,
        ConstantReference::origin(),
    );
    for (name, rows) in [
        (
            "NDO, exact d_hat(0)",
            run(&exact, Vector2::new(0.2, 0.1), 1.5, 10.0, 1e-3),
        ),
        (
            "no observer, d = 0",
            run(&undisturbed, Vector2::new(0.2, 0.1), 0.0, 10.0, 1e-3),
        ),
    ] {
        let band = rows.iter().map(|r| r.sigma.abs()).fold(0.0, f64::max);
        println!(
            "{name}: max |sigma| = {band:e}, final |e| = {:e}",
            rows.last().unwrap().e.norm()
        );
        assert_eq!(rows[0].sigma, 0.0, "{name}");
        assert!(band < 1e-13, "{name}: |sigma| reached {band}");
        // The nominal design (poles at −2) still brings e to 0.
        assert!(rows.last().unwrap().e.norm() < 1e-5, "{name}");
    }
}

#[test]
fn ism_sigma_band_follows_the_observer_error() {
    // d = 0.2 sin(x1 x2) + 0.5 + 0.3 sin 2t, d̂(0) = −1: d̃ ≠ 0. With sat(σ/φ)
    // σ̇ = −(η/φ + κg²/λ)σ + g d̃ inside the layer, so |σ| ≤ φ max|d̃|/η.
    let plant = InvertedPendulum::<f64>::paper();
    let d = Sum(
        Sum(
            SineOfStateProduct::new(0.2).unwrap(),
            ConstantDisturbance::new(0.5).unwrap(),
        ),
        Sinusoid::new(0.3, 2.0, 0.0).unwrap(),
    );
    let (phi, eta) = (0.05, 2.0);
    let surface = IntegralSurface::with_nominal_pole(Vector2::new(1.0, 1.0), 2.0).unwrap();
    let lp = ClosedLoop::new(
        Truth::new(plant, d),
        ndo(),
        SmcController::new(surface, Saturation::new(phi).unwrap(), SmcGains::new(eta).unwrap()),
        ConstantReference::origin(),
    );
    let rows = run(&lp, Vector2::new(0.2, 0.1), -1.0, 10.0, 1e-3);
    let band = rows.iter().map(|r| r.sigma.abs()).fold(0.0, f64::max);
    let max_d_tilde = rows.iter().map(|r| r.d_tilde.abs()).fold(0.0, f64::max);
    let late = rows.iter().filter(|r| r.t > 5.0);
    let late_band = late.clone().map(|r| r.sigma.abs()).fold(0.0, f64::max);
    let late_d = late.map(|r| r.d_tilde.abs()).fold(0.0, f64::max);
    println!(
        "max |sigma| = {band:e} (phi max|d~|/eta = {:e}); t > 5: {late_band:e} ({:e})",
        phi * max_d_tilde / eta,
        phi * late_d / eta
    );
    assert!(band > 1e-6, "d~ != 0 must move sigma off 0");
    assert!(band <= phi * max_d_tilde / eta * (1.0 + 1e-9));
    assert!(late_band <= phi * late_d / eta * (1.0 + 1e-9) + 1e-12);
}

#[test]
fn super_twisting_tracks_with_the_ndo_and_without_observer() {
    let plant = InvertedPendulum::<f64>::paper();
    let d = Sum(
        ConstantDisturbance::new(0.5).unwrap(),
        Sinusoid::new(0.3, 2.0, 0.0).unwrap(),
    );
    let r = SinusoidalReference::new(0.1, 1.0, 0.0, 0.0).unwrap();
    let sta = SuperTwistingController::new(
        LinearSurface::new(Vector2::new(1.0, 1.0)).unwrap(),
        SuperTwistingGains::new(3.0, 4.0).unwrap(),
    );
    let with_ndo = ClosedLoop::new(Truth::new(plant, d), ndo(), sta, r);
    let without = ClosedLoop::new(Truth::new(plant, d), NoObserver, sta, r);
    // The sign law of eq. (14) on the same loop, for the chattering index.
    let sign = SmcController::new(
        LinearSurface::new(Vector2::new(1.0, 1.0)).unwrap(),
        Sign,
        SmcGains::new(1.0).unwrap(),
    );
    let sign_rows = run(
        &ClosedLoop::new(Truth::new(plant, d), ndo(), sign, r),
        Vector2::zeros(),
        0.0,
        20.0,
        1e-3,
    );
    let tv_sign: f64 = sign_rows.windows(2).map(|w| (w[1].u - w[0].u).abs()).sum();
    for (name, rows) in [
        ("NDO", run(&with_ndo, Vector2::zeros(), 0.0, 20.0, 1e-3)),
        ("none", run(&without, Vector2::zeros(), 0.0, 20.0, 1e-3)),
    ] {
        let late_e = rows
            .iter()
            .filter(|r| r.t > 10.0)
            .map(|r| r.e[0].abs())
            .fold(0.0, f64::max);
        let late_sigma = rows
            .iter()
            .filter(|r| r.t > 10.0)
            .map(|r| r.sigma.abs())
            .fold(0.0, f64::max);
        let tv: f64 = rows.windows(2).map(|w| (w[1].u - w[0].u).abs()).sum();
        println!(
            "{name}: max|e1| (t > 10) = {late_e:e}, max|sigma| = {late_sigma:e}, TV(u) = {tv} (sign law, NDO: {tv_sign})"
        );
        assert!(late_e < 1e-4, "{name}: {late_e}");
        assert!(late_sigma < 1e-5, "{name}: {late_sigma}");
        // Continuous control: no sign-law chattering in u.
        assert!(10.0 * tv < tv_sign, "{name}: TV(u) = {tv}, sign law {tv_sign}");
    }
}
