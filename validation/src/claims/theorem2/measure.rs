//! Theorem 2 measured along a fixed-step RK4 run: the exact V̇ against the
//! bound at every state, split at the boundary layer ([method §5](dobc_core::method#5-theorem-2-adaptive-controller-eqs-2229)).

use crate::checker::claim::LyapunovFunction;
use crate::checker::out_of_line::OutOfLine;
use crate::checker::pointwise::{PointError, PointReport, evaluate_with_rate, require_real};
use crate::claims::theorem2::claim::Theorem2;
use dobc_core::nalgebra::SVector;
use dobc_core::{LoopOutput, OdeState, Rk4, SwitchingLaw, System};
use num_dual::Dual64;

/// One step of a run where V rose.
#[derive(Debug, Clone, PartialEq)]
pub struct RunRise<const N: usize> {
    /// Time of the step's start.
    pub t: f64,
    /// Plant state there.
    pub x: SVector<f64, N>,
    /// σ there.
    pub sigma: f64,
    /// V there.
    pub v: f64,
    /// V_{n+1} − V_n.
    pub rise: f64,
    /// Whether the step started inside the boundary layer.
    pub inside_layer: bool,
}

/// The worst V̇-bound margin in one part of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct RunMargin<const N: usize> {
    /// B − V̇ (negative: exceeded), B from [`Theorem2::formula`].
    pub margin: f64,
    /// The evaluation there.
    pub report: PointReport<N>,
}

/// Theorem 2 measured along a fixed-step RK4 run ([`measure_run`]).
#[derive(Debug, Clone, PartialEq)]
pub struct RunMeasurement<const N: usize> {
    /// Steps evaluated (states n = 0 … steps).
    pub steps: usize,
    /// States with |σ| ≥ φ (all states for s = sign): the bound is claimed.
    pub outside_layer: usize,
    /// Of them, states where V̇ exceeds the bound by more than the tolerance.
    pub outside_exceeded: usize,
    /// States inside the layer.
    pub inside_layer: usize,
    /// Of them, states where V̇ exceeds the formula's value (not claimed).
    pub inside_exceeded: usize,
    /// Worst margin where the bound is claimed.
    pub worst_outside: Option<RunMargin<N>>,
    /// Worst margin of the formula inside the layer (informational).
    pub worst_inside: Option<RunMargin<N>>,
    /// The largest rise of V between consecutive states.
    pub largest_rise: Option<RunRise<N>>,
    /// Steps where V rose, starting outside / inside the layer.
    pub rises: (usize, usize),
    /// V at the start and at the end.
    pub v_start: f64,
    /// V at the last state.
    pub v_end: f64,
    /// Componentwise smallest and largest plant state visited.
    pub x_range: (SVector<f64, N>, SVector<f64, N>),
    /// The error that ended the run early, with its time.
    pub ended_by: Option<(f64, PointError)>,
}

impl<const N: usize> RunMeasurement<N> {
    /// The claim's verdict along the run: the bound held at every state
    /// where it is claimed, and the run completed.
    pub fn holds(&self) -> bool {
        self.outside_exceeded == 0 && self.ended_by.is_none()
    }

    /// The fraction of claimed states where the bound was exceeded.
    pub fn outside_fraction(&self) -> f64 {
        self.outside_exceeded as f64 / self.outside_layer.max(1) as f64
    }

    /// The fraction of in-layer states where V̇ exceeded the formula.
    pub fn inside_fraction(&self) -> f64 {
        self.inside_exceeded as f64 / self.inside_layer.max(1) as f64
    }
}

fn keep_worst<const N: usize>(slot: &mut Option<RunMargin<N>>, margin: f64, report: &PointReport<N>) {
    if slot.as_ref().is_none_or(|w| margin < w.margin) {
        *slot = Some(RunMargin {
            margin,
            report: report.clone(),
        });
    }
}

/// Simulates `lp` from `y0` with fixed-step RK4 (step `h`, `steps` steps)
/// and evaluates `claim` pointwise (exact V̇, [`evaluate_with_rate`]) at
/// every state, splitting the states at the boundary layer. A measurement,
/// not an integrator-error analysis: rises of V between steps are reported
/// as they are.
pub fn measure_run<L, S, W, const N: usize, const K: usize, const P: usize>(
    lp: &L,
    claim: &Theorem2<W, K, N, P>,
    y0: S,
    h: f64,
    steps: usize,
    rtol: f64,
) -> Result<RunMeasurement<N>, PointError>
where
    L: System<Dual64, State = S, Output = LoopOutput<Dual64, N>>,
    S: OdeState<Dual64>,
    W: SwitchingLaw<f64>,
    Theorem2<W, K, N, P>: LyapunovFunction<Dual64, S, N>,
{
    require_real(&y0)?;
    let mut y = y0;
    let mut m = RunMeasurement {
        steps: 0,
        outside_layer: 0,
        outside_exceeded: 0,
        inside_layer: 0,
        inside_exceeded: 0,
        worst_outside: None,
        worst_inside: None,
        largest_rise: None,
        rises: (0, 0),
        v_start: f64::NAN,
        v_end: f64::NAN,
        x_range: (
            SVector::from_element(f64::INFINITY),
            SVector::from_element(f64::NEG_INFINITY),
        ),
        ended_by: None,
    };
    let mut previous: Option<PointReport<N>> = None;
    for n in 0..=steps {
        let t = h * n as f64;
        let td = Dual64::new(t, 0.0);
        let evaluated = lp
            .rate(td, &y)
            .map_err(PointError::from)
            .and_then(|rate| Ok((evaluate_with_rate(lp, claim, t, &y, &rate, rtol)?, rate)));
        let (report, rate) = match evaluated {
            Ok(x) => x,
            Err(e) => {
                m.ended_by = Some((t, e));
                return Ok(m);
            }
        };
        let s = &report.signals;
        m.x_range = (m.x_range.0.inf(&s.x), m.x_range.1.sup(&s.x));
        let inside = claim.in_boundary_layer(s);
        if let Some(b) = claim.formula(s).value() {
            let margin = b - report.v_dot;
            if inside {
                m.inside_layer += 1;
                if margin < -report.tolerance {
                    m.inside_exceeded += 1;
                }
                keep_worst(&mut m.worst_inside, margin, &report);
            } else {
                m.outside_layer += 1;
                if report.violation().is_some() {
                    m.outside_exceeded += 1;
                }
                keep_worst(&mut m.worst_outside, margin, &report);
            }
        }
        if let Some(p) = &previous {
            let rise = report.v - p.v;
            if rise > 0.0 {
                let was_inside = claim.in_boundary_layer(&p.signals);
                if was_inside {
                    m.rises.1 += 1;
                } else {
                    m.rises.0 += 1;
                }
                if m.largest_rise.as_ref().is_none_or(|r| rise > r.rise) {
                    m.largest_rise = Some(RunRise {
                        t: p.signals.t,
                        x: p.signals.x,
                        sigma: p.signals.sigma.map_or(f64::NAN, |s| s.value),
                        v: p.v,
                        rise,
                        inside_layer: was_inside,
                    });
                }
            }
        } else {
            m.v_start = report.v;
        }
        m.v_end = report.v;
        m.steps = n;
        if n == steps {
            break;
        }
        match Rk4.step_from(&OutOfLine(lp), td, &y, &rate.derivative, Dual64::new(h, 0.0)) {
            Ok(next) => y = next,
            Err(e) => {
                m.ended_by = Some((t, e.into()));
                return Ok(m);
            }
        }
        previous = Some(report);
    }
    Ok(m)
}
