//! What the paper's figures show (SPEC §7), as checks on the [`Metrics`].
//!
//! Each check names the quantity, what the paper's figure shows, the bound
//! that stands for "about" that range, the measured value and pass/fail.
//! The bounds are read off the figures with a margin for "about", not tuned
//! to our runs. Checks on the beyond-the-paper scenarios say so: there the
//! expectation is SPEC §7's statement, not a figure.

use crate::metrics::Metrics;
use serde::Serialize;

/// How a run is expected to end.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum ExpectedOutcome {
    /// It runs to t_end.
    Completes,
    /// It ends in an error (the pole falls): an expected failure.
    Fails,
}

/// A bound on a measured value.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Bound {
    /// value ≤ bound.
    AtMost(f64),
    /// value ≥ bound.
    AtLeast(f64),
    /// lo ≤ value ≤ hi.
    Within(f64, f64),
    /// Shown, not checked.
    Info,
}

impl Bound {
    /// Whether `value` meets the bound (an undefined value does not, except
    /// for [`Bound::Info`], which always holds).
    pub fn holds(&self, value: Option<f64>) -> bool {
        if *self == Bound::Info {
            return true;
        }
        let Some(v) = value else { return false };
        match *self {
            Bound::AtMost(b) => v <= b,
            Bound::AtLeast(b) => v >= b,
            Bound::Within(lo, hi) => lo <= v && v <= hi,
            Bound::Info => true,
        }
    }

    /// The bound in words, e.g. `≤ 10`.
    pub fn describe(&self) -> String {
        match *self {
            Bound::AtMost(b) => format!("≤ {b}"),
            Bound::AtLeast(b) => format!("≥ {b}"),
            Bound::Within(lo, hi) => format!("in [{lo}, {hi}]"),
            Bound::Info => "shown, not checked".to_string(),
        }
    }
}

/// One check of one run against the paper.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// The quantity measured.
    pub quantity: String,
    /// What the paper (or, beyond it, SPEC §7) says.
    pub expected: String,
    /// The bound standing for it.
    pub bound: String,
    /// The measured value (`None`: undefined, e.g. never settled).
    pub value: Option<f64>,
    /// Whether it holds.
    pub pass: bool,
}

/// A check before it is measured.
struct Expect {
    quantity: &'static str,
    expected: &'static str,
    measure: fn(&Metrics) -> Option<f64>,
    bound: Bound,
}

const fn ex(
    quantity: &'static str,
    expected: &'static str,
    measure: fn(&Metrics) -> Option<f64>,
    bound: Bound,
) -> Expect {
    Expect {
        quantity,
        expected,
        measure,
        bound,
    }
}

fn settling(m: &Metrics) -> Option<f64> {
    m.settling_time
}
fn max_abs_u(m: &Metrics) -> Option<f64> {
    Some(m.max_abs_u)
}
fn min_u(m: &Metrics) -> Option<f64> {
    Some(m.min_u)
}
fn max_u(m: &Metrics) -> Option<f64> {
    Some(m.max_u)
}
/// max |d̃| for t ≥ 5 s relative to |d̃(0)|.
fn d_tilde_late_ratio(m: &Metrics) -> Option<f64> {
    Some(m.max_abs_d_tilde_late? / m.initial_abs_d_tilde?)
}
fn initial_d_tilde(m: &Metrics) -> Option<f64> {
    m.initial_abs_d_tilde
}
fn max_abs_x1(m: &Metrics) -> Option<f64> {
    m.state_ranges.first().map(|r| r[0].abs().max(r[1].abs()))
}
fn max_abs_x2(m: &Metrics) -> Option<f64> {
    m.state_ranges.get(1).map(|r| r[0].abs().max(r[1].abs()))
}
fn final_abs_e(m: &Metrics) -> Option<f64> {
    Some(m.final_abs_e)
}
fn max_abs_e_steady(m: &Metrics) -> Option<f64> {
    m.max_abs_e_steady
}
fn max_abs_d_late(m: &Metrics) -> Option<f64> {
    Some(m.max_abs_d_late)
}
/// RMS d̃ relative to RMS d, for t > 5 s.
fn d_tilde_rms_ratio(m: &Metrics) -> Option<f64> {
    Some(m.rms_d_tilde_late? / m.rms_d_late)
}
/// 1 when the run never settled, 0 when it did.
fn never_settles(m: &Metrics) -> Option<f64> {
    Some(if m.settling_time.is_none() { 1.0 } else { 0.0 })
}

const PENDULUM_SETTLES: Expect = ex(
    "settling time T_s (s)",
    "x → 0 within about 10 s",
    settling,
    Bound::AtMost(10.0),
);
const PENDULUM_U: Expect = ex("max |u| (N)", "|u| ≲ 3 N", max_abs_u, Bound::AtMost(3.0));
const D_TILDE_STARTS: Expect = ex(
    "|d̃(0)|",
    "d̃ starts from about 1",
    initial_d_tilde,
    Bound::Within(0.8, 1.2),
);
const D_TILDE_DECAYS: Expect = ex(
    "max |d̃| for t ≥ 5 s / |d̃(0)|",
    "d̃ near 0 within about 5 s",
    d_tilde_late_ratio,
    Bound::AtMost(0.05),
);

/// How the scenario `name` is expected to end.
pub fn expected_outcome(name: &str) -> ExpectedOutcome {
    match name {
        "pendulum-constant-disturbance-no-ndo" => ExpectedOutcome::Fails,
        _ => ExpectedOutcome::Completes,
    }
}

fn table(name: &str) -> Vec<Expect> {
    match name {
        "pendulum-sign" | "pendulum-sign-sampled" | "pendulum-sat" => {
            vec![PENDULUM_SETTLES, PENDULUM_U, D_TILDE_STARTS, D_TILDE_DECAYS]
        }
        // The paper omits u for the adaptive run ("the output of the sliding
        // mode controller is omitted", before Figs. 7-8): the |u| ≲ 3 N of
        // Figs. 2 and 5 is not a range of this scenario, so u is reported only.
        "pendulum-adaptive" => vec![
            PENDULUM_SETTLES,
            ex("max |u| (N)", "not shown (Figs. 7–8 omit u)", max_abs_u, Bound::Info),
            D_TILDE_STARTS,
            D_TILDE_DECAYS,
        ],
        "pendulum-sign-no-ndo" => vec![PENDULUM_SETTLES, PENDULUM_U],
        "gyro-open-loop" => vec![
            ex(
                "max |x1| (rad)",
                "x1 roughly within ±1",
                max_abs_x1,
                Bound::Within(0.5, 1.2),
            ),
            ex("max |x2| (rad/s)", "x2 within ±4", max_abs_x2, Bound::Within(2.0, 4.5)),
            ex(
                "never settles (1 = yes)",
                "chaotic: no equilibrium is reached",
                never_settles,
                Bound::AtLeast(1.0),
            ),
        ],
        "gyro-adaptive" => vec![
            ex(
                "max |e| = |x1 − 0.2| for t ≥ 10 s (rad)",
                "x1 → 0.2 (Fig. 11)",
                max_abs_e_steady,
                Bound::AtMost(0.02),
            ),
            ex("min u", "u within about −4…14 (Fig. 13)", min_u, Bound::AtLeast(-6.0)),
            ex("max u", "u within about −4…14 (Fig. 13)", max_u, Bound::AtMost(16.0)),
            ex(
                "max |d| for t > 5 s",
                "d of amplitude ≈ 7",
                max_abs_d_late,
                Bound::Within(6.0, 8.0),
            ),
            ex(
                "RMS d̃ / RMS d for t > 5 s",
                "d̂ follows d with a small lag",
                d_tilde_rms_ratio,
                Bound::AtMost(0.35),
            ),
        ],
        "pendulum-constant-disturbance" => vec![
            ex(
                "final |e| (rad)",
                "beyond: the NDO compensates d = 1.5 > η",
                final_abs_e,
                Bound::AtMost(1e-3),
            ),
            ex(
                "max |d̃| for t ≥ 5 s / |d̃(0)|",
                "beyond: d̂ → d = 1.5",
                d_tilde_late_ratio,
                Bound::AtMost(0.05),
            ),
        ],
        "pendulum-tracking" => vec![ex(
            "max |e| for t ≥ 10 s (rad)",
            "beyond: x1 tracks 0.1 sin t",
            max_abs_e_steady,
            Bound::AtMost(0.01),
        )],
        _ => Vec::new(),
    }
}

/// Measures the checks of scenario `name` on `m`.
pub fn checks_for(name: &str, m: &Metrics) -> Vec<Check> {
    table(name)
        .into_iter()
        .map(|e| {
            let value = (e.measure)(m);
            Check {
                quantity: e.quantity.to_string(),
                expected: e.expected.to_string(),
                bound: e.bound.describe(),
                value,
                pass: e.bound.holds(value),
            }
        })
        .collect()
}

/// A check across two scenarios (for example: sat against sign).
pub struct Comparison {
    /// What is compared.
    pub quantity: &'static str,
    /// What the paper says.
    pub expected: &'static str,
    /// The two scenarios (numerator, denominator).
    pub scenarios: [&'static str; 2],
    /// The measured ratio of the two.
    pub measure: fn(&Metrics, &Metrics) -> Option<f64>,
    /// The bound on it.
    pub bound: Bound,
}

/// The cross-scenario checks.
pub fn comparisons() -> Vec<Comparison> {
    vec![
        Comparison {
            quantity: "TV(u) sat / TV(u) sign",
            expected: "sat removes the chattering of u (Figs. 2 vs 5)",
            scenarios: ["pendulum-sat", "pendulum-sign"],
            measure: |a, b| Some(a.total_variation_u / b.total_variation_u),
            bound: Bound::AtMost(0.1),
        },
        Comparison {
            quantity: "TV(u) sat / TV(u) sign, sampled at 1 kHz",
            expected: "sat removes the chattering of u (Figs. 2 vs 5), against the chattering a digital \
                       controller has (method §11)",
            scenarios: ["pendulum-sat", "pendulum-sign-sampled"],
            measure: |a, b| Some(a.total_variation_u / b.total_variation_u),
            bound: Bound::AtMost(0.1),
        },
        Comparison {
            quantity: "max |e| for t ≥ 10 s: with NDO / without",
            expected: "the paper's text: SMC with the observer does better than without (Fig. 1); \
                       a claim, not a range of SPEC §7",
            scenarios: ["pendulum-sign", "pendulum-sign-no-ndo"],
            measure: |a, b| Some(a.max_abs_e_steady? / b.max_abs_e_steady?),
            bound: Bound::Info,
        },
        Comparison {
            quantity: "IAE: with NDO / without",
            expected: "transient cost of the deliberate initial estimate error d̂(0) = −1",
            scenarios: ["pendulum-sign", "pendulum-sign-no-ndo"],
            measure: |a, b| Some(a.iae / b.iae),
            bound: Bound::Info,
        },
        Comparison {
            quantity: "IAE sat / IAE sign",
            expected: "… without losing tracking (Figs. 1 vs 4)",
            scenarios: ["pendulum-sat", "pendulum-sign"],
            measure: |a, b| Some(a.iae / b.iae),
            bound: Bound::AtMost(1.1),
        },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_hold_as_stated_and_undefined_values_fail() {
        assert!(Bound::AtMost(3.0).holds(Some(3.0)) && !Bound::AtMost(3.0).holds(Some(3.1)));
        assert!(Bound::AtLeast(-6.0).holds(Some(-4.0)) && !Bound::AtLeast(-6.0).holds(Some(-7.0)));
        assert!(Bound::Within(0.8, 1.2).holds(Some(1.0)) && !Bound::Within(0.8, 1.2).holds(Some(1.3)));
        assert!(
            !Bound::AtMost(10.0).holds(None),
            "never settled is not 'settled within 10 s'"
        );
        assert!(Bound::Info.holds(None));
    }

    #[test]
    fn the_adaptive_scenarios_have_checks_ready_and_unknown_ones_have_none() {
        let m = Metrics {
            state_ranges: vec![[-1.0, 1.0]; 2],
            ..Metrics::default()
        };
        assert_eq!(checks_for("pendulum-adaptive", &m).len(), 4);
        assert_eq!(checks_for("gyro-adaptive", &m).len(), 5);
        assert!(checks_for("my-own-scenario", &m).is_empty());
        assert_eq!(
            expected_outcome("pendulum-constant-disturbance-no-ndo"),
            ExpectedOutcome::Fails
        );
        assert_eq!(expected_outcome("pendulum-sat"), ExpectedOutcome::Completes);
    }
}
