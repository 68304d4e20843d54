//! Performance metrics of one run, computed while the rows stream past.
//!
//! With the tracking error $e = x_1 - x_{1d}$, the error vector
//! $\bar e = x - x_d$ and the estimation error $\tilde d = d - \hat d$,
//! over the recorded rows $t_0 = 0 < t_1 < \dots < t_K$ (every integration
//! step, so "full resolution"):
//!
//! * **settling time** (2 % band): with $\beta = 0.02 \lVert\bar e(0)\rVert_2$,
//!   $$T_s = \min \lbrace t_k : \lVert \bar e(t_j) \rVert_2 \le \beta \text{ for every } j \ge k \rbrace .$$
//!   It is undefined (`None`) when the last row lies outside the band, when
//!   $\bar e(0) = 0$, or when the run failed. The band is relative to the
//!   initial error *vector* so that a run starting on the reference in $x_1$
//!   but not in $x_2$ (the tracking scenario) still has a band.
//! * **IAE** $= \int_0^{t_K} |e| dt$ and **ISE** $= \int_0^{t_K} e^2 dt$,
//!   trapezoidal rule over the rows.
//! * **max |u|** $= \max_k |u(t_k)|$, and the range $[\min u, \max u]$.
//! * **total variation of u** (chattering index)
//!   $\mathrm{TV}(u) = \sum_{k \ge 1} |u(t_k) - u(t_{k-1})|$.
//! * **RMS d̃ for t > 5 s**
//!   $= \big(\frac{1}{K_5} \sum_{t_k > 5} \tilde d(t_k)^2\big)^{1/2}$,
//!   with $K_5$ the number of rows with $t_k > 5$, and $\max_{t_k \ge 5} |\tilde d|$
//!   (undefined without observer). By default d̃ = d − d̂; a sink built with
//!   [`MetricsSink::against`]`(`[`EstimateTarget::Lumped`]`)` scores d̂
//!   against the lumped disturbance D of the record's `d_lumped` column
//!   instead (what an observer of the disturbance channel can estimate:
//!   d plus the Δf and g1Δu it cannot tell apart from d).
//! * **final |e|** $= |e(t_K)|$.
//! * **e-folding time of d̃**: the first $t_k$ with
//!   $|\tilde d(t_k)| \le e^{-1} |\tilde d(0)|$ (the observer's time
//!   constant $1/\lambda$ when d is constant, eq. 13); undefined without
//!   observer, for $\tilde d(0) = 0$, or when it never gets there.
//! * **∫|d̃| dt** (trapezoidal), **max |σ| for t ≥ 10 s**, and the range of
//!   u over the rows with $t \ge 5$ s.
//!
//! ## Available in the library
//!
//! [`control::ControlMetricsSink`] computes four more, not yet in the
//! outputs of `dobc compare`, `sweep` or `reproduce`:
//!
//! * **overshoot** (of $x_1$ for a step reference): with the step
//!   $\Delta = x_{1d}(t_0) - x_1(t_0)$,
//!   $$\mathrm{OS} = \max_k \max\big(0,\ \operatorname{sign}(\Delta)\,(x_1(t_k) - x_{1d}(t_k))\big) / \lvert\Delta\rvert,$$
//!   a fraction (0.1 = 10 %); undefined (`None`) for $\Delta = 0$. For
//!   $\ddot y + 2\zeta\omega\dot y + \omega^2 y = \omega^2 r$ from rest it is
//!   $e^{-\zeta\pi/\sqrt{1-\zeta^2}}$ (checked to 1e-7).
//! * **control energy** $\int_{t_0}^{t_K} u^2\,dt$, trapezoidal over the
//!   rows like IAE and ISE.
//! * **steady-state error**: the mean of $\lvert e(t_k)\rvert$ over the rows
//!   with $t_k \ge t_{\mathrm{end}} - f\,(t_{\mathrm{end}} - t_0)$, for the
//!   run's stated end time $t_{\mathrm{end}}$ and a stated fraction
//!   $f \in (0, 1]$ (undefined without such a row).
//! * **chattering index per second** $\mathrm{TV}(u)/T$, with TV(u) as
//!   above and $T = t_K - t_0$ (undefined for a single row).

use dobc_io::RowSink;

pub mod control;
use serde::Serialize;

/// Start of the "after the transient" window for the d̃ and d statistics (s).
pub const LATE_T: f64 = 5.0;

/// Start of the window for the late tracking error (s).
pub const STEADY_T: f64 = 10.0;

/// The metrics of one run (see the module documentation for definitions).
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct Metrics {
    /// Rows seen.
    pub rows: usize,
    /// Time of the last row (s).
    pub t_final: f64,
    /// ‖x(0) − x_d(0)‖₂.
    pub initial_error_norm: f64,
    /// 2 % settling time of ‖x − x_d‖₂ (s).
    pub settling_time: Option<f64>,
    /// ∫|e| dt, e = x1 − x1d.
    pub iae: f64,
    /// ∫e² dt.
    pub ise: f64,
    /// max |u|.
    pub max_abs_u: f64,
    /// min u.
    pub min_u: f64,
    /// max u.
    pub max_u: f64,
    /// Σ|Δu| over the rows: the chattering index.
    pub total_variation_u: f64,
    /// RMS of d̃ = d − d̂ over the rows with t > 5 s (no observer, or no
    /// row after 5 s: `None`).
    pub rms_d_tilde_late: Option<f64>,
    /// max |d̃| over the rows with t ≥ 5 s.
    pub max_abs_d_tilde_late: Option<f64>,
    /// |d̃(0)|.
    pub initial_abs_d_tilde: Option<f64>,
    /// RMS of d over the rows with t > 5 s.
    pub rms_d_late: f64,
    /// max |d| over the rows with t > 5 s.
    pub max_abs_d_late: f64,
    /// max |e| over the rows with t ≥ 10 s.
    pub max_abs_e_steady: Option<f64>,
    /// |e| at the last row.
    pub final_abs_e: f64,
    /// [min, max] of each state x1, x2, … over the run.
    pub state_ranges: Vec<[f64; 2]>,
    /// First time with |d̃| ≤ e⁻¹ |d̃(0)| (s).
    pub d_tilde_e_fold_time: Option<f64>,
    /// ∫|d̃| dt over the run.
    pub iae_d_tilde: Option<f64>,
    /// max |σ| over the rows with t ≥ 10 s (no controller: `None`).
    pub max_abs_sigma_steady: Option<f64>,
    /// [min u, max u] over the rows with t ≥ 5 s.
    pub u_range_late: Option<[f64; 2]>,
}

/// What d̂ is scored against in the d̃ statistics.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum EstimateTarget {
    /// The disturbance d (column `d`): the paper's d̃ = d − d̂.
    #[default]
    Disturbance,
    /// The lumped disturbance D = d + g2ᵀ(Δf + g1Δu)/|g2|² (column
    /// `d_lumped`), which the observer's error dynamics see.
    Lumped,
}

impl EstimateTarget {
    /// The record column d̂ is scored against (`d` or `d_lumped`).
    pub fn column(self) -> &'static str {
        match self {
            EstimateTarget::Disturbance => "d",
            EstimateTarget::Lumped => "d_lumped",
        }
    }
}

/// Column positions of the run record ([method §8](dobc_core::method#8-the-run-record-csv-contract)).
#[derive(Debug, Clone, Default)]
struct Columns {
    t: usize,
    x: Vec<usize>,
    x_ref: Vec<usize>,
    u: usize,
    d: usize,
    d_hat: usize,
    /// The column d̂ is scored against (`d`, or `d_lumped`).
    target: usize,
    sigma: usize,
}

/// A [`RowSink`] that accumulates [`Metrics`] row by row, keeping O(1)
/// state (nothing per row).
#[derive(Debug, Clone, Default)]
pub struct MetricsSink {
    target: EstimateTarget,
    cols: Option<Columns>,
    m: Metrics,
    band: f64,
    settle_candidate: Option<f64>,
    prev: Option<(f64, f64, f64, Option<f64>)>,
    d_tilde_sq: f64,
    d_sq: f64,
    late_rows: usize,
}

fn find(names: &[String], name: &str) -> std::io::Result<usize> {
    names.iter().position(|n| n == name).ok_or_else(|| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("record has no column `{name}`"),
        )
    })
}

impl MetricsSink {
    /// An empty accumulator.
    pub fn new() -> Self {
        Self::default()
    }

    /// An empty accumulator scoring d̂ against `target`.
    pub fn against(target: EstimateTarget) -> Self {
        Self {
            target,
            ..Self::default()
        }
    }

    /// The metrics of the rows seen so far.
    pub fn metrics(&self) -> Metrics {
        let mut m = self.m.clone();
        if self.late_rows > 0 {
            let n = self.late_rows as f64;
            m.rms_d_late = (self.d_sq / n).sqrt();
            if m.rms_d_tilde_late.is_some() {
                m.rms_d_tilde_late = Some((self.d_tilde_sq / n).sqrt());
            }
        } else {
            // No row after 5 s: no RMS to report (not 0).
            m.rms_d_tilde_late = None;
        }
        m.settling_time = self.settle_candidate;
        m
    }
}

impl RowSink for MetricsSink {
    fn columns(&mut self, names: &[String]) -> std::io::Result<()> {
        let n = names.iter().filter(|c| is_state(c)).count();
        let x = (1..=n)
            .map(|i| find(names, &format!("x{i}")))
            .collect::<Result<Vec<_>, _>>()?;
        let x_ref = (1..=n)
            .map(|i| find(names, &format!("x{i}_ref")))
            .collect::<Result<Vec<_>, _>>()?;
        self.cols = Some(Columns {
            t: find(names, "t")?,
            x,
            x_ref,
            u: find(names, "u")?,
            d: find(names, "d")?,
            d_hat: find(names, "d_hat")?,
            target: match self.target {
                EstimateTarget::Disturbance => find(names, "d")?,
                EstimateTarget::Lumped => find(names, "d_lumped")?,
            },
            sigma: find(names, "sigma")?,
        });
        self.m = Metrics {
            state_ranges: vec![[f64::INFINITY, f64::NEG_INFINITY]; n],
            min_u: f64::INFINITY,
            max_u: f64::NEG_INFINITY,
            ..Metrics::default()
        };
        Ok(())
    }

    fn row(&mut self, v: &[Option<f64>]) -> std::io::Result<()> {
        let Some(c) = &self.cols else {
            return Err(std::io::Error::other("row before columns"));
        };
        let get = |i: usize| v.get(i).copied().flatten().unwrap_or(f64::NAN);
        let t = get(c.t);
        let u = get(c.u);
        let d = get(c.d);
        let target = get(c.target);
        let d_hat = v.get(c.d_hat).copied().flatten();
        let sigma = v.get(c.sigma).copied().flatten();
        // d̃ against the chosen target (d, or the lumped D).
        let d_tilde = d_hat.map(|dh| target - dh);
        let e = get(c.x[0]) - get(c.x_ref[0]);
        let e_norm =
            c.x.iter()
                .zip(&c.x_ref)
                .map(|(&i, &j)| (get(i) - get(j)).powi(2))
                .sum::<f64>()
                .sqrt();
        let m = &mut self.m;
        if m.rows == 0 {
            m.initial_error_norm = e_norm;
            self.band = 0.02 * e_norm;
            m.initial_abs_d_tilde = d_tilde.map(f64::abs);
            m.rms_d_tilde_late = d_hat.map(|_| 0.0);
            m.iae_d_tilde = d_tilde.map(|_| 0.0);
        }
        if let (Some(dt), Some(dt0)) = (d_tilde, m.initial_abs_d_tilde)
            && m.d_tilde_e_fold_time.is_none()
            && dt0 > 0.0
            && dt.abs() <= dt0 * (-1.0f64).exp()
        {
            m.d_tilde_e_fold_time = Some(t);
        }
        m.rows += 1;
        m.t_final = t;
        for (r, &i) in m.state_ranges.iter_mut().zip(&c.x) {
            r[0] = r[0].min(get(i));
            r[1] = r[1].max(get(i));
        }
        // Settling: the first row of the final stretch inside the band.
        if e_norm <= self.band && self.band > 0.0 {
            self.settle_candidate.get_or_insert(t);
        } else {
            self.settle_candidate = None;
        }
        if let Some((t0, e0, u0, dt0)) = self.prev {
            let h = t - t0;
            m.iae += 0.5 * h * (e0.abs() + e.abs());
            m.ise += 0.5 * h * (e0 * e0 + e * e);
            m.total_variation_u += (u - u0).abs();
            if let (Some(a), Some(b), Some(acc)) = (dt0, d_tilde, m.iae_d_tilde.as_mut()) {
                *acc += 0.5 * h * (a.abs() + b.abs());
            }
        }
        self.prev = Some((t, e, u, d_tilde));
        m.max_abs_u = m.max_abs_u.max(u.abs());
        m.min_u = m.min_u.min(u);
        m.max_u = m.max_u.max(u);
        m.final_abs_e = e.abs();
        if t >= STEADY_T {
            m.max_abs_e_steady = Some(m.max_abs_e_steady.unwrap_or(0.0).max(e.abs()));
            if let Some(s) = sigma {
                m.max_abs_sigma_steady = Some(m.max_abs_sigma_steady.unwrap_or(0.0).max(s.abs()));
            }
        }
        if t >= LATE_T {
            let [lo, hi] = m.u_range_late.get_or_insert([u, u]);
            *lo = lo.min(u);
            *hi = hi.max(u);
        }
        if t >= LATE_T
            && let Some(dh) = d_hat
        {
            let dt = (target - dh).abs();
            m.max_abs_d_tilde_late = Some(m.max_abs_d_tilde_late.unwrap_or(0.0).max(dt));
        }
        if t > LATE_T {
            self.late_rows += 1;
            self.d_sq += d * d;
            m.max_abs_d_late = m.max_abs_d_late.max(d.abs());
            if let Some(dh) = d_hat {
                self.d_tilde_sq += (target - dh).powi(2);
            }
        }
        Ok(())
    }
}

/// `x1`, `x2`, … (not `x1_ref`).
fn is_state(name: &str) -> bool {
    name.strip_prefix('x')
        .is_some_and(|rest| !rest.is_empty() && rest.bytes().all(|b| b.is_ascii_digit()))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    /// Rows of a 1-state loop with d̂ = 0 and d = 1 (so |d̃| = 1), every
    /// 0.5 s from 0 to `t_end`.
    fn metrics_to(t_end: f64) -> Metrics {
        let names: Vec<String> = ["t", "x1", "x1_ref", "u", "d", "d_hat", "sigma", "d_lumped"]
            .map(String::from)
            .to_vec();
        let mut m = MetricsSink::against(EstimateTarget::Disturbance);
        m.columns(&names).unwrap();
        let mut t = 0.0;
        while t <= t_end {
            m.row(&[
                Some(t),
                Some(0.0),
                Some(0.0),
                Some(0.0),
                Some(1.0),
                Some(0.0),
                Some(0.0),
                Some(1.0),
            ])
            .unwrap();
            t += 0.5;
        }
        m.metrics()
    }

    #[test]
    fn the_late_rms_of_d_tilde_is_none_without_a_row_after_5_s() {
        // A run that ended at 3 s has no row with t > 5 s: no RMS, not 0.
        assert_eq!(metrics_to(3.0).rms_d_tilde_late, None);
        // One that reached 8 s has six such rows, each with |d~| = 1.
        assert_eq!(metrics_to(8.0).rms_d_tilde_late, Some(1.0));
    }
}
