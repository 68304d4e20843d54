//! The checks of the gyro scenarios: Example 2 (eq. 41, Figs. 9–14). The
//! design constants (α², c1 and c2 through the plant, β, the forcing's
//! amplitude A and frequency ω, the reference, φ, the NDO's λ) are read
//! from the scenario checked.

use super::check::{Bound, Check};
use super::design::{constant_reference, gyro_beta, gyro_forcing, ndo_lambda, phi};
use super::error::{CheckError, DesignError};
use super::layer::{e_in_layer, sigma_in_layer};
use super::lyapunov::{ExponentEstimate, chaos_check, open_loop_exponent};
use super::plant::SpecPlant;
use dobc_core::nalgebra::Vector2;
use dobc_core::{Plant, VectorFields};
use dobc_scenarios::ScenarioSpec;
use dobc_study::Metrics;
use dobc_validation::Dual64;

/// The observer's lag under sat enters u through ε̂ and Ŵ by less than
/// 0.1 (a stated allowance of [`gyro_u_tolerance`]).
pub const OBSERVER_LAG_U: f64 = 0.1;

/// How far x1 wanders from its reference in the steady state, as a part of
/// the boundary layer: |e| ≤ φ/3, well inside the layer's bound φ.
pub const WANDER_OF_LAYER: f64 = 1.0 / 3.0;

/// f₂, b (= cᵀg1 with c = [0, 1]) and the partial derivatives ∂f₂/∂x1,
/// ∂f₂/∂x2 of the spec's nominal plant at (x1, 0), by dual numbers.
fn steady_terms(spec: &ScenarioSpec, x1: f64) -> Result<[f64; 4], DesignError> {
    let plant = SpecPlant::<Dual64>::new(&spec.plant)?;
    let at = |dx: Vector2<f64>| {
        let x = Vector2::new(Dual64::new(x1, dx[0]), Dual64::new(0.0, dx[1]));
        let t = plant.terms(&x);
        (t.f()[1], t.g1()[1])
    };
    let (f_x1, b) = at(Vector2::new(1.0, 0.0));
    let (f_x2, _) = at(Vector2::new(0.0, 1.0));
    Ok([f_x1.re, b.re, f_x1.eps, f_x2.eps])
}

/// The gyro's steady input: tracking x1 = x_d1 with x2 ≈ 0 needs ẋ2 ≈ 0, so
/// eq. 41 gives u ≈ −(f(x_d1, 0) + β sin x_d1 + d(t))/b with the nominal f
/// and b of the spec's plant (f = −α²(1 − cos x1)²/sin³x1, b = 1) and
/// d = A sin ωt sin x_d1: u between −(f + β sin x_d1)/b ∓ A sin x_d1/b
/// (5.067 − 0.199 ∓ 7.053 for the paper's α² = 100, β = 1, A = 35.5,
/// x_d1 = 0.2). Returns [min, max].
pub fn gyro_steady_u(spec: &ScenarioSpec) -> Result<[f64; 2], DesignError> {
    let x1 = constant_reference(spec)?[0];
    let [f, b, _, _] = steady_terms(spec, x1)?;
    let (amplitude, _) = gyro_forcing(spec)?;
    let centre = -(f + gyro_beta(spec)? * x1.sin()) / b;
    let swing = (amplitude * x1.sin() / b).abs();
    Ok([centre - swing, centre + swing])
}

/// The gyro's u band around [`gyro_steady_u`]. What moves u off it: x1
/// wanders by |e| ≤ φ/3 ([`WANDER_OF_LAYER`]) at the forcing's frequency
/// ω, so x2 ≈ ωφ/3 and ẋ2 ≈ ω²φ/3; through u = (ẋ2 − f − Δf − d)/b that
/// adds |∂f/∂x1|·φ/3 (∂f/∂x1 = −26.0 at x1 = 0.2: 0.434),
/// |∂Δf/∂x1|·φ/3 (Δf = β sin x1: β cos x1 = 0.980, 0.016),
/// |∂d/∂x1|·φ/3 where sin ωt = ±1, at the band's ends (d = A sin ωt sin
/// x1: A cos x1 = 34.79, 0.580), |∂f/∂x2|·ωφ/3 (∂f/∂x2 = −c1 = −0.5:
/// 0.017) and ω²φ/3 (0.067), all over b, and the observer's lag
/// [`OBSERVER_LAG_U`] (0.1). Sum 1.213 for the paper's gyro (0.617 before
/// the terms of Δf and d, which the derivation had left out, were added).
pub fn gyro_u_tolerance(spec: &ScenarioSpec) -> Result<f64, DesignError> {
    let x1 = constant_reference(spec)?[0];
    let [_, b, f_x1, f_x2] = steady_terms(spec, x1)?;
    let (amplitude, omega) = gyro_forcing(spec)?;
    let beta = gyro_beta(spec)?;
    let wander = WANDER_OF_LAYER * phi(spec)?;
    let of_x1 = f_x1.abs() + (beta * x1.cos()).abs() + (amplitude * x1.cos()).abs();
    Ok((of_x1 * wander + f_x2.abs() * omega * wander + omega * omega * wander) / b.abs() + OBSERVER_LAG_U)
}

/// RMS d̃ / RMS d predicted for the gyro: the observer (λ = l·g2 = 10)
/// follows D = d + β sin x1 through λ/(s + λ) (it also sees Δf), so at
/// ω, d̃ has the mean β sin x_d1 and an oscillation of relative amplitude
/// ω/√(ω² + λ²); d has amplitude A sin x_d1.
pub fn gyro_d_tilde_ratio(spec: &ScenarioSpec) -> Result<f64, DesignError> {
    let x1 = constant_reference(spec)?[0];
    let (amplitude, omega) = gyro_forcing(spec)?;
    let lambda = ndo_lambda(spec)?;
    let a = amplitude * x1.sin();
    let mean = gyro_beta(spec)? * x1.sin();
    let osc = a * omega / (omega * omega + lambda * lambda).sqrt();
    Ok((mean * mean + osc * osc / 2.0).sqrt() / (a / 2.0f64.sqrt()))
}

fn max_abs(range: Option<&[f64; 2]>) -> Option<f64> {
    range.map(|r| r[0].abs().max(r[1].abs()))
}

/// gyro-open-loop (Figs. 9–10). Figs. 9 and 10 draw x1 over about
/// −0.5…0.9 and x2 over about −3.4…3.2: the paper's "roughly within ±1"
/// and "within ±4" with the lower ends there so that a trajectory that
/// collapses (a broken plant) fails as surely as one that escapes. That it
/// is chaotic is tested by its largest Lyapunov exponent
/// ([`super::lyapunov`]).
pub fn open_loop(spec: &ScenarioSpec, m: &Metrics) -> Result<Vec<Check>, CheckError> {
    Ok(open_loop_given(m, &open_loop_exponent(spec)?))
}

/// [`open_loop`]'s checks with the exponent `exponent` already estimated
/// (by [`open_loop_exponent`] or, for another loop, by
/// [`super::lyapunov::windowed_exponent`]).
pub fn open_loop_given(m: &Metrics, exponent: &ExponentEstimate) -> Vec<Check> {
    vec![
        Check::range(
            "max |x1| (rad)",
            "x1 roughly within ±1",
            Bound::Within(0.5, 1.2),
            max_abs(m.state_ranges.first()),
        ),
        Check::range(
            "max |x2| (rad/s)",
            "x2 within ±4",
            Bound::Within(2.0, 4.5),
            max_abs(m.state_ranges.get(1)),
        ),
        chaos_check(exponent),
    ]
}

/// gyro-adaptive (Figs. 11–14).
pub fn adaptive(spec: &ScenarioSpec, m: &Metrics) -> Result<Vec<Check>, DesignError> {
    let [lo, hi] = gyro_steady_u(spec)?;
    let tol = gyro_u_tolerance(spec)?;
    let r = gyro_d_tilde_ratio(spec)?;
    let x1 = constant_reference(spec)?[0];
    let (amplitude, _) = gyro_forcing(spec)?;
    let phi = phi(spec)?;
    let u_expected = "u cancels f + Δf + d (Fig. 13: about −4…14)";
    Ok(vec![
        sigma_in_layer(spec, m)?,
        e_in_layer(
            spec,
            m,
            &format!("max |e| = |x1 − {x1}| for t ≥ 10 s (rad)"),
            &format!("x1 → {x1} (Fig. 11), within the layer's bound φ"),
        )?,
        Check::range(
            "min u for t ≥ 5 s",
            u_expected,
            Bound::Within(lo - tol, lo + tol),
            m.u_range_late.map(|r| r[0]),
        ),
        Check::range(
            "max u for t ≥ 5 s",
            u_expected,
            Bound::Within(hi - tol, hi + tol),
            m.u_range_late.map(|r| r[1]),
        ),
        // d = A sin ωt sin x1 with |x1 − x_d1| ≤ φ: its peak lies in
        // [A sin(x_d1 − φ), A sin(x_d1 + φ)] (Fig. 14: amplitude ≈ 7).
        Check::range(
            "max |d| for t > 5 s",
            "d of amplitude ≈ 7 (Fig. 14)",
            Bound::Within(amplitude * (x1 - phi).sin(), amplitude * (x1 + phi).sin()),
            Some(m.max_abs_d_late),
        ),
        // The prediction of [`gyro_d_tilde_ratio`] (0.200), ± 15 %: x1
        // wanders by up to φ/3 (sin x1 by ±7 %), and the window
        // (t > 5 s, 4.8 periods of d) is not a whole number of periods.
        Check::range(
            "RMS d̃ / RMS d for t > 5 s",
            "d̂ follows d with a small lag (Fig. 14)",
            Bound::Within(0.85 * r, 1.15 * r),
            m.rms_d_tilde_late.map(|v| v / m.rms_d_late),
        ),
    ])
}
