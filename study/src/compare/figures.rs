//! The overlay figures of a comparison: `compare-d-tilde` (d̃ = D − d̂ of
//! the runs with an observer, beside its magnitude |d̃| on a log axis),
//! `compare-e` (e = x1 − x1d of every run) and, when controllers were
//! named, `compare-u`.
//!
//! **Panels.** A panel holds at most [`MAX_PANEL_CURVES`] = 5 curves; a
//! figure of five curves or fewer is one panel. A figure of more is split
//! ([`panels`]): in a study of controllers × observers, into one group per
//! controller (its observers as the curves) — or one per observer (its
//! controllers as the curves) when that gives fewer panels — and a group
//! of more than five (or, with one list of variants, the whole list) into
//! consecutive panels of at most five, sizes as equal as they can be. A
//! panel is titled "controller: NAME" (or "observer: NAME"), with " (j/m)"
//! when its group is cut. So C controllers × O ≤ 5 observers give C
//! panels of O curves, one per controller.
//!
//! The k-th curve of a group is drawn in [`dobc_figures::style::series_style`]`(k)`:
//! no two curves of a panel, nor of the parts of a cut group, share a
//! colour and dash pair (28 pairs), and an observer (controller) keeps its
//! style from one controller's (observer's) panel to the next. Each
//! legend stands to the right of its frame, outside the data; in
//! `compare-d-tilde` each row is the linear panel and the log panel of the
//! same curves, with the legend once, beside the log panel.
//!
//! **The log panel** draws the largest |d̃| of each 1/256 of the horizon
//! ([`crate::render_panels`], from [`crate::Trace::peaks`]), on whole
//! decades down to at most 12 below the top one: an exact zero leaves a
//! gap, a smaller value is drawn at that floor and the axis label names it
//! ([`dobc_figures::Scale::Log`]).

use super::units::Units;
use crate::trace::{Quantity, Trace};
use dobc_figures::style::series_style;
use dobc_figures::{PanelFigure, PanelSpec, Scale, SeriesSpec};
use std::borrow::Cow;
use std::collections::HashMap;
use std::path::Path;

/// The most curves a panel of a compare figure holds.
pub(crate) const MAX_PANEL_CURVES: usize = 5;

/// The curves the overlay figures draw, kept by each run's trace.
pub(crate) const FIGURE_CURVES: [(Quantity, Quantity); 3] = [
    (Quantity::Column("t"), Quantity::Difference("d_lumped", "d_hat")),
    (Quantity::Column("t"), Quantity::Difference("x1", "x1_ref")),
    (Quantity::Column("t"), Quantity::Column("u")),
];

/// A run as the figures see it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct FigureRun {
    /// Its trace's key.
    pub(crate) stem: String,
    /// Its controller (position in the list named, legend text) when the
    /// study is a grid of controllers × observers.
    pub(crate) outer: Option<(usize, String)>,
    /// Its observer in a grid, else its variant: position and legend text.
    pub(crate) inner: (usize, String),
    /// Whether it has an estimate d̂ (a d̃ curve).
    pub(crate) estimates: bool,
}

/// The [`FigureRun`] of the run of controller `c` and observer `o`
/// (position in its list, legend text) of a compare study in which
/// controllers were named (`named.0`) and observers were (`named.1`): with
/// both, a run of the controllers × observers grid; else a run of the one
/// list named (the observers when neither was).
pub(crate) fn grid_run(
    stem: String,
    c: (usize, &str),
    o: (usize, &str),
    named: (bool, bool),
    estimates: bool,
) -> FigureRun {
    let (outer, inner) = match named {
        (true, true) => (Some(c), o),
        (true, false) => (None, c),
        _ => (None, o),
    };
    FigureRun {
        stem,
        outer: outer.map(|(i, l)| (i, l.to_string())),
        inner: (inner.0, inner.1.to_string()),
        estimates,
    }
}

impl FigureRun {
    /// The run's full legend text: `controller, observer` in a grid.
    fn label(&self) -> String {
        match &self.outer {
            Some((_, c)) => format!("{c}, {}", self.inner.1),
            None => self.inner.1.clone(),
        }
    }
}

/// One panel: its title and its curves, as (index into the figure's runs,
/// legend text); the k-th is drawn in `series_style(first_style + k)`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Panel {
    pub(crate) title: String,
    pub(crate) curves: Vec<(usize, String)>,
    /// The position of its first curve in its group (0 unless the group
    /// is cut into several panels): a curve's style is its position in
    /// the group, so no style repeats across the parts of a group either.
    pub(crate) first_style: usize,
}

/// The distinct values of `key` over `runs`, in order of first appearance.
fn distinct(runs: &[&FigureRun], key: impl Fn(&FigureRun) -> Option<(usize, String)>) -> Vec<(usize, String)> {
    let mut out: Vec<(usize, String)> = Vec::new();
    for r in runs {
        if let Some(k) = key(r)
            && !out.iter().any(|o| o.0 == k.0)
        {
            out.push(k);
        }
    }
    out
}

/// `members` in consecutive panels of at most [`MAX_PANEL_CURVES`], sizes
/// as equal as they can be, titled `title (j/m)` (`part j of m` without a
/// title) when there are several.
fn chunks(title: &str, members: Vec<(usize, String)>) -> Vec<Panel> {
    let parts = members.len().div_ceil(MAX_PANEL_CURVES).max(1);
    let mut out = Vec::with_capacity(parts);
    let mut rest = members.into_iter();
    let n = rest.len();
    let mut first_style = 0;
    for j in 0..parts {
        // The first n mod parts panels take one more.
        let size = n / parts + usize::from(j < n % parts);
        let title = match (parts, title.is_empty()) {
            (1, _) => title.to_string(),
            (_, true) => format!("part {} of {parts}", j + 1),
            (_, false) => format!("{title} ({}/{parts})", j + 1),
        };
        out.push(Panel {
            title,
            curves: rest.by_ref().take(size).collect(),
            first_style,
        });
        first_style += size;
    }
    out
}

/// The panels of a figure of `runs`, by the rule of the module
/// documentation.
pub(crate) fn panels(runs: &[&FigureRun]) -> Vec<Panel> {
    let all = || runs.iter().enumerate();
    if runs.len() <= MAX_PANEL_CURVES {
        return vec![Panel {
            title: String::new(),
            curves: all().map(|(i, r)| (i, r.label())).collect(),
            first_style: 0,
        }];
    }
    let outers = distinct(runs, |r| r.outer.clone());
    if outers.is_empty() {
        return chunks("", all().map(|(i, r)| (i, r.label())).collect());
    }
    let inners = distinct(runs, |r| Some(r.inner.clone()));
    let by_controller = outers.len() * inners.len().div_ceil(MAX_PANEL_CURVES);
    let by_observer = inners.len() * outers.len().div_ceil(MAX_PANEL_CURVES);
    if by_controller <= by_observer {
        outers
            .iter()
            .flat_map(|(o, title)| {
                let members = all()
                    .filter(|(_, r)| r.outer.as_ref().is_some_and(|x| x.0 == *o))
                    .map(|(i, r)| (i, r.inner.1.clone()))
                    .collect();
                chunks(&format!("controller: {title}"), members)
            })
            .collect()
    } else {
        inners
            .iter()
            .flat_map(|(k, title)| {
                let members = all()
                    .filter(|(_, r)| r.inner.0 == *k)
                    .filter_map(|(i, r)| r.outer.as_ref().map(|o| (i, o.1.clone())))
                    .collect();
                chunks(&format!("observer: {title}"), members)
            })
            .collect()
    }
}

/// The series of `panel` on `y`.
fn series(panel: &Panel, runs: &[&FigureRun], y: Quantity) -> Cow<'static, [SeriesSpec]> {
    panel
        .curves
        .iter()
        .enumerate()
        .map(|(k, (i, label))| {
            let (color, dash) = series_style(panel.first_style + k);
            SeriesSpec {
                scenario: Cow::Owned(runs[*i].stem.clone()),
                x: Quantity::Column("t"),
                y,
                label: Cow::Owned(label.clone()),
                color,
                dash,
            }
        })
        .collect()
}

/// The overlay figures of `runs` (`compare-u` only `with_u`), as specs.
pub(crate) fn figures(runs: &[FigureRun], with_u: bool, units: &Units) -> Vec<PanelFigure> {
    let all: Vec<&FigureRun> = runs.iter().collect();
    let estimating: Vec<&FigureRun> = runs.iter().filter(|r| r.estimates).collect();
    let t_label = Cow::Borrowed("t (s)");
    let mut out = Vec::new();
    if !estimating.is_empty() {
        let d_tilde = Quantity::Difference("d_lumped", "d_hat");
        let mut rows = Vec::new();
        for p in panels(&estimating) {
            let series = series(&p, &estimating, d_tilde);
            rows.push(PanelSpec {
                title: Cow::Owned(p.title.clone()),
                x_label: t_label.clone(),
                y_label: Cow::Owned(Units::label("D \u{2212} d\u{302}", &units.d)),
                y_scale: Scale::Linear,
                series: series.clone(),
                legend: false,
            });
            rows.push(PanelSpec {
                title: Cow::Owned(p.title),
                x_label: t_label.clone(),
                y_label: Cow::Owned(Units::label("|D \u{2212} d\u{302}|", &units.d)),
                y_scale: Scale::Log,
                series,
                legend: true,
            });
        }
        out.push(PanelFigure {
            file: Cow::Borrowed("compare-d-tilde"),
            caption: Cow::Borrowed(
                "Observer comparison: estimation error D − d̂ (D the lumped disturbance), and its magnitude on a \
                 log axis (the largest |D − d̂| of each 1/256 of the horizon)",
            ),
            columns: 2,
            panels: rows,
        });
    }
    let stacked = |file: &'static str, caption: &'static str, y: Quantity, y_label: String| {
        let panels: Vec<PanelSpec> = panels(&all)
            .into_iter()
            .map(|p| PanelSpec {
                series: series(&p, &all, y),
                title: Cow::Owned(p.title),
                x_label: t_label.clone(),
                y_label: Cow::Owned(y_label.clone()),
                y_scale: Scale::Linear,
                legend: true,
            })
            .collect();
        PanelFigure {
            file: Cow::Borrowed(file),
            caption: Cow::Borrowed(caption),
            columns: if panels.len() <= 3 { 1 } else { 2 },
            panels,
        }
    };
    if !all.is_empty() {
        out.push(stacked(
            "compare-e",
            "Observer comparison: tracking error e = x1 − x1d",
            Quantity::Difference("x1", "x1_ref"),
            Units::label("x_1 \u{2212} x_{1d}", &units.x1),
        ));
        if with_u {
            out.push(stacked(
                "compare-u",
                "Controller comparison: control input u",
                Quantity::Column("u"),
                Units::label("u", &units.u),
            ));
        }
    }
    out
}

/// A figure that could not be drawn: its file stem and why.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct FigureFailed {
    pub(crate) file: String,
    pub(crate) message: String,
}

/// Draws the overlay figures of `runs` from their `traces` into `out`.
pub(crate) fn draw(
    runs: &[FigureRun],
    traces: &HashMap<String, Trace>,
    out: &Path,
    with_u: bool,
    units: &Units,
) -> Result<(), FigureFailed> {
    for f in figures(runs, with_u, units) {
        crate::draw::render_panels(&f, traces, out).map_err(|message| FigureFailed {
            file: f.file.to_string(),
            message,
        })?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A study of `c` controllers × `o` observers (`c` = 0: one list of
    /// `o` variants).
    fn grid(c: usize, o: usize) -> Vec<FigureRun> {
        let inner = |j: usize| (j, format!("obs{j}"));
        if c == 0 {
            return (0..o)
                .map(|j| FigureRun {
                    stem: format!("v{j}"),
                    outer: None,
                    inner: inner(j),
                    estimates: true,
                })
                .collect();
        }
        (0..c)
            .flat_map(|i| {
                (0..o).map(move |j| FigureRun {
                    stem: format!("c{i}-o{j}"),
                    outer: Some((i, format!("ctl{i}"))),
                    inner: inner(j),
                    estimates: true,
                })
            })
            .collect()
    }

    #[test]
    fn a_figure_splits_above_five_curves_and_never_holds_more_than_five_in_a_panel() {
        // Up to 9 controllers (the registry's) and 12 observers or variants.
        for c in 0..=9 {
            for o in 1..=12 {
                let runs = grid(c, o);
                let refs: Vec<&FigureRun> = runs.iter().collect();
                let p = panels(&refs);
                let n = runs.len();
                assert_eq!(p.len() == 1, n <= MAX_PANEL_CURVES, "{c} × {o}: {} panels", p.len());
                let mut seen: Vec<usize> = p.iter().flat_map(|q| q.curves.iter().map(|x| x.0)).collect();
                seen.sort_unstable();
                assert_eq!(seen, (0..n).collect::<Vec<_>>(), "{c} × {o}: every run once");
                for q in &p {
                    assert!(!q.curves.is_empty() && q.curves.len() <= MAX_PANEL_CURVES, "{c} × {o}");
                }
                if n > MAX_PANEL_CURVES && c > 0 {
                    // Grouped by controller, or by observer when fewer.
                    let by_c = c * o.div_ceil(MAX_PANEL_CURVES);
                    let by_o = o * c.div_ceil(MAX_PANEL_CURVES);
                    assert_eq!(p.len(), by_c.min(by_o), "{c} × {o}");
                    let same = |q: &Panel, f: fn(&FigureRun) -> usize| {
                        q.curves.iter().all(|x| f(&runs[x.0]) == f(&runs[q.curves[0].0]))
                    };
                    let by: fn(&FigureRun) -> usize = if by_c <= by_o {
                        |r: &FigureRun| r.outer.as_ref().map_or(0, |x| x.0)
                    } else {
                        |r: &FigureRun| r.inner.0
                    };
                    assert!(p.iter().all(|q| same(q, by)), "{c} × {o}: a panel is one group");
                    if o <= MAX_PANEL_CURVES && by_c <= by_o {
                        assert!(
                            p.iter().all(|q| q.curves.len() == o),
                            "{c} × {o}: a panel per controller"
                        );
                    }
                }
            }
        }
    }

    #[test]
    fn no_two_curves_of_a_panel_share_a_style_and_a_variant_keeps_its_style_across_panels() {
        for c in 0..=9 {
            for o in 1..=12 {
                let runs = grid(c, o);
                for f in figures(&runs, true, &Units::new("rad", "rad/s²", "N")) {
                    for panel in &f.panels {
                        let styles: Vec<_> = panel.series.iter().map(|s| (s.color, s.dash)).collect();
                        for (k, a) in styles.iter().enumerate() {
                            assert!(!styles[..k].contains(a), "{c} × {o}, {}: {styles:?}", f.file);
                        }
                    }
                }
            }
        }
        // Two controllers × five observers: NDO is the same curve style in
        // both controllers' panels.
        let runs = grid(2, 5);
        let f = figures(&runs, false, &Units::new("rad", "rad/s²", "N"));
        let e = f.iter().find(|f| f.file == "compare-e").unwrap();
        assert_eq!(e.panels.len(), 2);
        assert_eq!(e.panels[0].series.len(), 5);
        let style = |p: usize, k: usize| (e.panels[p].series[k].color, e.panels[p].series[k].dash);
        for k in 0..5 {
            assert_eq!(style(0, k), style(1, k));
            assert_eq!(e.panels[0].series[k].label, e.panels[1].series[k].label);
        }
        assert_eq!(e.panels[1].title, "controller: ctl1");
    }

    #[test]
    fn d_tilde_has_a_log_panel_beside_each_linear_one_with_the_legend_outside() {
        let mut runs = grid(2, 5);
        // A run without an estimate has no d̃ curve.
        runs[4].estimates = false;
        let f = figures(&runs, true, &Units::new("rad", "rad/s²", "N"));
        let d = f.iter().find(|f| f.file == "compare-d-tilde").unwrap();
        assert_eq!(d.columns, 2);
        assert_eq!(d.panels.len(), 4, "2 panels (9 curves), each linear and log");
        for row in d.panels.chunks(2) {
            assert_eq!((row[0].y_scale, row[1].y_scale), (Scale::Linear, Scale::Log));
            assert_eq!(row[0].series, row[1].series);
            assert_eq!((row[0].legend, row[1].legend), (false, true));
        }
        assert_eq!(d.panels[0].series.len(), 4);
        assert!(f.iter().any(|f| f.file == "compare-u"));
        assert!(
            !figures(&runs, false, &Units::new("rad", "rad/s²", "N"))
                .iter()
                .any(|f| f.file == "compare-u")
        );
        // Five curves or fewer: one row, untitled, legend texts in full.
        let one = figures(&grid(1, 3), false, &Units::new("rad", "rad/s²", "N"));
        assert_eq!(one.len(), 2, "no u without controllers named");
        assert_eq!(one[0].panels.len(), 2);
        assert_eq!(one[0].panels[0].title, "");
        assert_eq!(one[0].panels[1].series[0].label, "ctl0, obs0");
    }

    #[test]
    fn only_a_study_of_both_lists_is_a_grid() {
        let run = |named| grid_run("s".into(), (3, "SMC sat"), (1, "NDO"), named, true);
        assert_eq!(run((true, true)).outer, Some((3, "SMC sat".to_string())));
        assert_eq!(run((true, true)).inner, (1, "NDO".to_string()));
        // Controllers alone: one list of controllers, not a grid of one
        // observer (which would draw a panel per controller).
        assert_eq!(
            (run((true, false)).outer, run((true, false)).inner),
            (None, (3, "SMC sat".to_string()))
        );
        assert_eq!(
            (run((false, true)).outer, run((false, true)).inner),
            (None, (1, "NDO".to_string()))
        );
        let six: Vec<FigureRun> = (0..6)
            .map(|i| {
                grid_run(
                    format!("c{i}"),
                    (i, "ctl"),
                    (0, "scenario's observer"),
                    (true, false),
                    true,
                )
            })
            .collect();
        let refs: Vec<&FigureRun> = six.iter().collect();
        assert_eq!(
            panels(&refs).iter().map(|p| p.curves.len()).collect::<Vec<_>>(),
            vec![3, 3]
        );
    }

    #[test]
    fn one_list_of_seven_variants_is_drawn_in_panels_of_four_and_three() {
        let runs = grid(0, 7);
        let refs: Vec<&FigureRun> = runs.iter().collect();
        let p = panels(&refs);
        assert_eq!(p.iter().map(|q| q.curves.len()).collect::<Vec<_>>(), vec![4, 3]);
        assert_eq!(p[1].title, "part 2 of 2");
        // The second part's styles continue the first's.
        let f = figures(&runs, false, &Units::new("rad", "rad/s²", "N"));
        let styles: Vec<_> = f[1]
            .panels
            .iter()
            .flat_map(|q| q.series.iter().map(|s| (s.color, s.dash)))
            .collect();
        assert_eq!(styles.len(), 7);
        for (k, a) in styles.iter().enumerate() {
            assert!(!styles[..k].contains(a), "{styles:?}");
        }
    }
}
