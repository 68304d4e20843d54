//! The control engineer's metrics of one run, beyond [`super::Metrics`]:
//! overshoot, control energy, steady-state error and the chattering index
//! per second, each defined in the [module documentation](super) (section
//! "Available in the library"). Not yet columns of `dobc compare`, `sweep`
//! or `reproduce`.

use dobc_core::ParameterError;
use dobc_io::RowSink;
use serde::Serialize;

use super::find;

/// Overshoot, control energy, steady-state error and chattering index per
/// second, as the [`super`] module documentation defines them.
#[derive(Debug, Clone, Default, PartialEq, Serialize)]
pub struct ControlMetrics {
    /// Overshoot of x1 as a fraction of the step (`None` for no step).
    pub overshoot: Option<f64>,
    /// ∫u² dt (trapezoidal).
    pub control_energy: f64,
    /// Mean |e| over the last stated fraction of the run.
    pub steady_state_error: Option<f64>,
    /// TV(u)/T (1/s · unit of u).
    pub chattering_index: Option<f64>,
}

/// A [`RowSink`] accumulating [`ControlMetrics`] with O(1) state.
#[derive(Debug, Clone)]
pub struct ControlMetricsSink {
    steady_from: Option<f64>,
    t_end: f64,
    fraction: f64,
    cols: Option<[usize; 4]>,
    first: Option<(f64, f64)>,
    step: f64,
    peak: f64,
    prev: Option<(f64, f64)>,
    energy: f64,
    tv: f64,
    t_last: f64,
    steady_sum: f64,
    steady_rows: usize,
}

impl ControlMetricsSink {
    /// A sink for a run that ends at `t_end` (finite), its steady-state
    /// window the last `fraction` ∈ (0, 1] of the run.
    pub fn new(t_end: f64, fraction: f64) -> Result<Self, ParameterError> {
        if !t_end.is_finite() {
            return Err(ParameterError::new("t_end", t_end, "finite"));
        }
        if !(fraction > 0.0 && fraction <= 1.0) {
            return Err(ParameterError::new("fraction", fraction, "in (0, 1]"));
        }
        Ok(Self {
            steady_from: None,
            t_end,
            fraction,
            cols: None,
            first: None,
            step: 0.0,
            peak: 0.0,
            prev: None,
            energy: 0.0,
            tv: 0.0,
            t_last: 0.0,
            steady_sum: 0.0,
            steady_rows: 0,
        })
    }

    /// The metrics of the rows seen so far.
    pub fn metrics(&self) -> ControlMetrics {
        let span = self.first.map(|(t0, _)| self.t_last - t0).unwrap_or(0.0);
        ControlMetrics {
            overshoot: (self.step != 0.0).then(|| self.peak / self.step.abs()),
            control_energy: self.energy,
            steady_state_error: (self.steady_rows > 0).then(|| self.steady_sum / self.steady_rows as f64),
            chattering_index: (span > 0.0).then(|| self.tv / span),
        }
    }
}

impl RowSink for ControlMetricsSink {
    fn columns(&mut self, names: &[String]) -> std::io::Result<()> {
        self.cols = Some([
            find(names, "t")?,
            find(names, "x1")?,
            find(names, "x1_ref")?,
            find(names, "u")?,
        ]);
        Ok(())
    }

    fn row(&mut self, v: &[Option<f64>]) -> std::io::Result<()> {
        let Some([ct, cx, cr, cu]) = self.cols else {
            return Err(std::io::Error::other("row before columns"));
        };
        let get = |i: usize| v.get(i).copied().flatten().unwrap_or(f64::NAN);
        let (t, x1, r, u) = (get(ct), get(cx), get(cr), get(cu));
        let (t0, _) = *self.first.get_or_insert_with(|| {
            self.step = r - x1;
            (t, x1)
        });
        let from = *self
            .steady_from
            .get_or_insert(self.t_end - self.fraction * (self.t_end - t0));
        let e = x1 - r;
        self.peak = self.peak.max(self.step.signum() * e);
        if let Some((tp, up)) = self.prev {
            self.energy += 0.5 * (t - tp) * (u * u + up * up);
            self.tv += (u - up).abs();
        }
        if t >= from {
            self.steady_sum += e.abs();
            self.steady_rows += 1;
        }
        self.prev = Some((t, u));
        self.t_last = t;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Feeds rows (t, x1, x1_ref, u) to a sink ending at the last t.
    fn metrics_of(rows: &[[f64; 4]], fraction: f64) -> ControlMetrics {
        let t_end = rows.last().map(|r| r[0]).unwrap_or(0.0);
        let mut sink = ControlMetricsSink::new(t_end, fraction).unwrap();
        let names = ["t", "x1", "x1_ref", "u"].map(String::from);
        sink.columns(&names).unwrap();
        for r in rows {
            sink.row(&r.map(Some)).unwrap();
        }
        sink.metrics()
    }

    #[test]
    fn overshoot_of_a_second_order_step_response_is_the_closed_form() {
        // y = 1 − e^{−ζωt}(cos ω_d t + ζ/√(1−ζ²) sin ω_d t), r = 1, from rest.
        for zeta in [0.2_f64, 0.5, 0.7] {
            let w = 2.0;
            let wd = w * (1.0 - zeta * zeta).sqrt();
            let h = 1e-4;
            let rows: Vec<[f64; 4]> = (0..=200_000)
                .map(|k| {
                    let t = k as f64 * h;
                    let y = 1.0
                        - (-zeta * w * t).exp() * ((wd * t).cos() + zeta / (1.0 - zeta * zeta).sqrt() * (wd * t).sin());
                    [t, y, 1.0, 0.0]
                })
                .collect();
            let os = metrics_of(&rows, 0.1).overshoot.unwrap();
            let expect = (-zeta * core::f64::consts::PI / (1.0 - zeta * zeta).sqrt()).exp();
            // The peak at t_p = π/ω_d is sampled within h/2 of it: ẏ = 0
            // there, so the sampled peak is low by O(ω² h²) ≈ 1e-8.
            assert!((os - expect).abs() < 1e-7, "ζ = {zeta}: {os} vs {expect}");
        }
        // A step downwards: the same fraction, and no step: undefined.
        let down = metrics_of(
            &[[0.0, 1.0, 0.0, 0.0], [1.0, -0.25, 0.0, 0.0], [2.0, 0.0, 0.0, 0.0]],
            0.5,
        );
        assert_eq!(down.overshoot, Some(0.25));
        assert_eq!(
            metrics_of(&[[0.0, 1.0, 1.0, 0.0], [1.0, 1.5, 1.0, 0.0]], 0.5).overshoot,
            None
        );
    }

    #[test]
    fn energy_chattering_and_steady_state_error_against_closed_forms() {
        // u = sin t on [0, 2π]: ∫u² = π, TV(u) = 4, TV/T = 2/π; e = e^{−t}
        // sampled every h.
        let n = 20_000;
        let h = 2.0 * core::f64::consts::PI / n as f64;
        let rows: Vec<[f64; 4]> = (0..=n)
            .map(|k| {
                let t = k as f64 * h;
                [t, (-t).exp(), 0.0, t.sin()]
            })
            .collect();
        let m = metrics_of(&rows, 0.5);
        // The trapezoidal rule is exact for sin² over whole periods (its
        // Fourier modes below the Nyquist rate): rounding only.
        assert!((m.control_energy - core::f64::consts::PI).abs() < 1e-12);
        // TV sums |Δu| between samples; the extrema at π/2, 3π/2 are on the
        // grid (n divisible by 4), so the sum is 4 up to rounding.
        assert!((m.chattering_index.unwrap() - 2.0 / core::f64::consts::PI).abs() < 1e-12);
        // Mean of e^{−t} over the rows with t ≥ π: the rectangle sum of
        // (1/π)∫_π^{2π} e^{−t} dt = (e^{−π} − e^{−2π})/π to O(h).
        let expect = ((-core::f64::consts::PI).exp() - (-2.0 * core::f64::consts::PI).exp()) / core::f64::consts::PI;
        assert!((m.steady_state_error.unwrap() - expect).abs() < 1e-3 * expect, "{m:?}");
    }

    #[test]
    fn bad_parameters_are_refused_by_name() {
        assert_eq!(ControlMetricsSink::new(f64::NAN, 0.5).unwrap_err().name, "t_end");
        assert_eq!(ControlMetricsSink::new(10.0, 0.0).unwrap_err().name, "fraction");
        assert_eq!(ControlMetricsSink::new(10.0, 1.5).unwrap_err().name, "fraction");
    }
}
