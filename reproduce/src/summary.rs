//! `summary.md` and `summary.json`.

use crate::{FigureStatus, Outcome, Report, ReproduceError, io_err};
use std::fmt::Write as _;
use std::path::Path;

/// A number with about four significant digits (`—` when undefined).
pub(crate) fn num(v: Option<f64>) -> String {
    let Some(v) = v else { return "—".into() };
    if v == 0.0 {
        return "0".into();
    }
    if !v.is_finite() {
        return format!("{v}");
    }
    let a = v.abs();
    if !(1e-3..1e5).contains(&a) {
        return format!("{v:.3e}");
    }
    let digits = (3 - a.log10().floor() as i32).max(0) as usize;
    format!("{v:.digits$}")
}

fn pass(p: bool) -> &'static str {
    if p { "pass" } else { "FAIL" }
}

fn verdict(c: &crate::Check) -> &'static str {
    if c.bound == crate::checks::Bound::Info.describe() {
        "info"
    } else {
        pass(c.pass)
    }
}

/// The summary as Markdown.
pub fn markdown(r: &Report) -> String {
    let mut s = String::new();
    // Writing to a String cannot fail: the results are ignored below.
    let _ = writeln!(s, "# dobc reproduce: summary\n");
    let _ = writeln!(
        s,
        "Chen & Chen (2010), *Sliding mode control for a class of uncertain nonlinear system based on \
         disturbance observer*: every canonical scenario of SPEC §7, fixed-step RK4 (h = 1e-3 s), \
         metrics over every step.\n"
    );
    if let Some(t) = r.t_end_override {
        let _ = writeln!(
            s,
            "**Horizon shortened to {t} s for every scenario: the checks against the paper are not meaningful.**\n"
        );
    }
    let overall = if r.all_checks_pass {
        "every check passes"
    } else {
        "SOME CHECKS FAIL"
    };
    let _ = writeln!(s, "Overall: **{overall}**.\n");
    let _ = writeln!(s, "## Metrics\n");
    let _ = writeln!(
        s,
        "| scenario | paper figs | outcome | T_s (s) | IAE | ISE | max \\|u\\| | TV(u) | RMS d̃ (t > 5 s) | final \\|e\\| | checks |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|---|---|");
    for sc in &r.scenarios {
        let m = &sc.metrics;
        let figs = if sc.paper_figures.is_empty() {
            "beyond".to_string()
        } else {
            sc.paper_figures
                .iter()
                .map(u8::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        };
        let outcome = match (&sc.outcome, sc.outcome_as_expected) {
            (Outcome::Completed, true) => "completed".to_string(),
            (Outcome::Completed, false) => "completed (FAIL: expected to fail)".to_string(),
            (Outcome::Failed { t, .. }, true) => format!("expected failure at t = {} s: pass", num(Some(*t))),
            (Outcome::Failed { t, .. }, false) => format!("FAILED at t = {} s", num(Some(*t))),
        };
        let passed = sc.checks.iter().filter(|c| c.pass).count() + usize::from(sc.outcome_as_expected);
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {}/{} {} |",
            sc.name,
            figs,
            outcome,
            num(m.settling_time),
            num(Some(m.iae)),
            num(Some(m.ise)),
            num(Some(m.max_abs_u)),
            num(Some(m.total_variation_u)),
            num(m.rms_d_tilde_late),
            num(Some(m.final_abs_e)),
            passed,
            sc.checks.len() + 1,
            pass(sc.pass),
        );
    }
    let _ = writeln!(s, "\n## Against the paper's figures\n");
    let _ = writeln!(
        s,
        "| scenario | quantity | the paper shows | bound | measured | result |"
    );
    let _ = writeln!(s, "|---|---|---|---|---|---|");
    for sc in &r.scenarios {
        let (expected, measured) = match (&sc.expected_outcome, &sc.outcome) {
            (crate::ExpectedOutcome::Completes, _) => ("runs to t_end", outcome_text(&sc.outcome)),
            (crate::ExpectedOutcome::Fails, _) => (
                "beyond: without NDO, η < d, so the pole falls",
                outcome_text(&sc.outcome),
            ),
        };
        let _ = writeln!(
            s,
            "| {} | run outcome | {} | {} | {} | {} |",
            sc.name,
            expected,
            match sc.expected_outcome {
                crate::ExpectedOutcome::Completes => "completes",
                crate::ExpectedOutcome::Fails => "fails (expected failure)",
            },
            measured,
            pass(sc.outcome_as_expected)
        );
        for c in &sc.checks {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} | {} | {} |",
                sc.name,
                cell(&c.quantity),
                cell(&c.expected),
                c.bound,
                num(c.value),
                pass(c.pass)
            );
        }
    }
    for c in &r.comparisons {
        let _ = writeln!(
            s,
            "| {} vs {} | {} | {} | {} | {} | {} |",
            c.scenarios[0],
            c.scenarios[1],
            cell(&c.check.quantity),
            cell(&c.check.expected),
            c.check.bound,
            num(c.check.value),
            verdict(&c.check)
        );
    }
    let _ = writeln!(s, "\n## Figures\n");
    for f in &r.figures {
        let which = f
            .paper_figure
            .map_or("beyond the paper".to_string(), |n| format!("paper Fig. {n}"));
        let status = match &f.status {
            FigureStatus::Rendered { svg, png } => format!("[{png}]({png}), [{svg}]({svg})"),
            FigureStatus::Skipped { reason } => format!("skipped: {reason}"),
            FigureStatus::Failed { error } => format!("FAILED: {error}"),
        };
        let _ = writeln!(s, "- `{}` ({which}): {status}", f.file);
    }
    let _ = writeln!(s, "\n## Definitions\n");
    let _ = writeln!(
        s,
        "e = x1 − x1d, ē = x − x_d, d̃ = d − d̂; sums and integrals run over every recorded step t_0 = 0 … t_K.\n\n\
         - **T_s**, 2 % settling time: the earliest recorded t_k such that ‖ē(t_j)‖₂ ≤ 0.02 ‖ē(0)‖₂ for every \
         recorded t_j ≥ t_k; `—` when the last row is outside that band or the run failed.\n\
         - **IAE** = ∫|e| dt, **ISE** = ∫e² dt (trapezoidal rule).\n\
         - **max |u|** over all steps; **TV(u)** = Σ_k |u(t_k) − u(t_{{k−1}})|, the chattering index.\n\
         - **RMS d̃ (t > 5 s)** = √(mean of d̃² over the steps with t > 5 s); `—` without observer.\n\
         - **final |e|** = |e(t_K)|.\n\n\
         The paper's figure legends say x1 (degree), x2 (degree/s), but their values (x1(0) = 0.2) are radians, \
         as in SPEC §6; our figures say rad."
    );
    s
}

/// A table cell: `|` escaped.
fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

fn outcome_text(o: &Outcome) -> String {
    match o {
        Outcome::Completed => "completed".into(),
        Outcome::Failed { t, error } => format!("failed at t = {} s: {}", num(Some(*t)), short(error)),
    }
}

/// The first clause of an error message (the state vector etc. cut off).
fn short(e: &str) -> String {
    let s = e.split(" at x = ").next().unwrap_or(e);
    s.replace('|', "\\|")
}

/// Writes `summary.md` and `summary.json` into `dir`.
pub fn write_summary(r: &Report, dir: &Path) -> Result<(), ReproduceError> {
    let md = dir.join("summary.md");
    std::fs::write(&md, markdown(r)).map_err(io_err(&md))?;
    let json = dir.join("summary.json");
    let mut text = serde_json::to_string_pretty(r)?;
    text.push('\n');
    std::fs::write(&json, text).map_err(io_err(&json))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::num;

    #[test]
    fn numbers_have_four_significant_digits() {
        assert_eq!(num(Some(2.71234)), "2.712");
        assert_eq!(num(Some(12.3456)), "12.35");
        assert_eq!(num(Some(0.012346)), "0.01235");
        assert_eq!(num(Some(1234.4)), "1234");
        assert_eq!(num(Some(1.5e-9)), "1.500e-9");
        assert_eq!(num(None), "—");
    }
}
