//! What the baseline and second-order tests share: the chain-of-integrators
//! plant and a recorded RK4 run.
#![allow(dead_code, clippy::unwrap_used)] // each test binary uses a part

use dobc_core::nalgebra::SVector;
use dobc_core::{
    ClosedLoop, CompanionTerms, Controller, DisturbanceObserver, LoopOutput, LoopState, OdeState, Plant, Reference,
    RunSettings, Scalar, TruePlant, simulate,
};

/// ẋ_i = x_{i+1}, ẋ_N = u + d: the chain of integrators (N = 1: ẋ = u + d,
/// N = 2: the double integrator).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Chain;

impl<T: Scalar, const N: usize> Plant<T, N> for Chain {
    type Terms = CompanionTerms<T, N>;
    fn terms(&self, x: &SVector<T, N>) -> CompanionTerms<T, N> {
        CompanionTerms::new(*x, T::zero(), T::one(), T::one())
    }
}

/// One recorded step.
#[derive(Debug, Clone, Copy)]
pub struct Row<const N: usize, S> {
    pub t: f64,
    pub x: SVector<f64, N>,
    pub e: SVector<f64, N>,
    pub u: f64,
    pub sigma: Option<f64>,
    pub controller: S,
}

/// The loop from `x0` (d̂(0) = 0) to `t_end` with RK4 step `h`, every step.
pub fn run<const N: usize, P, O, C, R>(
    lp: &ClosedLoop<N, P, O, C, R>,
    x0: SVector<f64, N>,
    t_end: f64,
    h: f64,
) -> Vec<Row<N, C::State>>
where
    P: TruePlant<f64, N>,
    O: DisturbanceObserver<f64, N>,
    C: Controller<f64, N>,
    R: Reference<f64, N>,
    LoopState<f64, N, O::State, C::State>: OdeState<f64>,
{
    let mut rows = Vec::new();
    let mut rec = |t: f64, s: &LoopState<f64, N, O::State, C::State>, o: &LoopOutput<f64, N>| {
        rows.push(Row {
            t,
            x: s.x,
            e: s.x - o.x_ref,
            u: o.u,
            sigma: o.sigma,
            controller: s.controller.clone(),
        });
        Ok(())
    };
    simulate(
        lp,
        lp.initial_state(x0, 0.0),
        &RunSettings::rk4(t_end, h).unwrap(),
        &mut rec,
    )
    .unwrap();
    rows
}

/// `f` of the controller input at (t = 0, `x`, `reference`) with the
/// fields `terms` (no estimate).
pub fn at<const N: usize, R>(
    x: SVector<f64, N>,
    reference: dobc_core::ReferencePoint<f64, N>,
    terms: CompanionTerms<f64, N>,
    f: impl FnOnce(&dobc_core::ControllerInput<'_, f64, N, CompanionTerms<f64, N>>) -> R,
) -> R {
    f(&dobc_core::ControllerInput {
        t: 0.0,
        x: &x,
        reference: &reference,
        terms: &terms,
        estimate: None,
    })
}
