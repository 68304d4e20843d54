//! The figures, as a table of data ([`FIGURES`]) and one renderer.
//!
//! A figure is a [`FigureSpec`]: a file name, the paper's caption, axis
//! labels with units, and a list of [`SeriesSpec`]s, each naming a scenario
//! and the record columns it plots ([`Quantity`]). To add a figure, add an
//! entry to [`FIGURES`]; nothing else changes. A figure whose scenario is
//! not registered (not in [`dobc_scenarios::CANONICAL_NAMES`]) is skipped
//! with that reason rather than failing the run.
//!
//! Labels avoid combining accents (d̂, d̃): the bundled font backend does
//! not position them, so the figures say `d_hat`.

use crate::font;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::collections::HashMap;
use std::path::Path;

/// What a series plots on one axis: a record column, or the difference of
/// two (e.g. d̃ = d − d̂).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// A column of the SPEC §8 record (`t`, `x1`, `u`, `d_hat`, …).
    Column(&'static str),
    /// Column a minus column b.
    Difference(&'static str, &'static str),
}

impl Quantity {
    /// The columns it reads.
    pub fn columns(&self) -> Vec<&'static str> {
        match *self {
            Quantity::Column(a) => vec![a],
            Quantity::Difference(a, b) => vec![a, b],
        }
    }
}

/// Line style of a series.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    /// Solid line.
    Solid,
    /// Dashed line.
    Dashed,
}

/// One curve of a figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeriesSpec {
    /// The scenario whose record it plots.
    pub scenario: &'static str,
    /// The abscissa.
    pub x: Quantity,
    /// The ordinate.
    pub y: Quantity,
    /// Legend text.
    pub label: &'static str,
    /// Colour index into the palette.
    pub color: usize,
    /// Solid or dashed.
    pub dash: Dash,
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Legend {
    /// Upper right corner.
    UpperRight,
    /// Lower right corner.
    LowerRight,
    /// Upper left corner.
    UpperLeft,
}

/// One figure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FigureSpec {
    /// File stem: `DIR/<file>.svg` and `DIR/<file>.png`.
    pub file: &'static str,
    /// The figure of the paper it re-draws (`None`: beyond the paper).
    pub paper_figure: Option<u8>,
    /// The caption (the paper's, for its figures).
    pub caption: &'static str,
    /// Abscissa label with unit.
    pub x_label: &'static str,
    /// Ordinate label with unit.
    pub y_label: &'static str,
    /// The curves.
    pub series: &'static [SeriesSpec],
    /// Legend position.
    pub legend: Legend,
}

impl FigureSpec {
    /// The scenarios it needs.
    pub fn scenarios(&self) -> Vec<&'static str> {
        let mut v: Vec<&'static str> = self.series.iter().map(|s| s.scenario).collect();
        v.dedup();
        v
    }
}

const T: Quantity = Quantity::Column("t");
const X1: Quantity = Quantity::Column("x1");
const X2: Quantity = Quantity::Column("x2");
const U: Quantity = Quantity::Column("u");
const D: Quantity = Quantity::Column("d");
const D_HAT: Quantity = Quantity::Column("d_hat");
const D_TILDE: Quantity = Quantity::Difference("d", "d_hat");

const fn line(scenario: &'static str, y: Quantity, label: &'static str, color: usize, dash: Dash) -> SeriesSpec {
    SeriesSpec {
        scenario,
        x: T,
        y,
        label,
        color,
        dash,
    }
}

use Dash::{Dashed, Solid};

/// Every figure `dobc reproduce` draws: the paper's Figures 1–14, then the
/// beyond-the-paper ones.
pub const FIGURES: &[FigureSpec] = &[
    FigureSpec {
        file: "fig01-pendulum-sign-states",
        paper_figure: Some(1),
        caption: "Fig. 1. The closed-loop state response of inverted pendulum system (with and without NDO)",
        x_label: "t (s)",
        y_label: "state",
        series: &[
            line("pendulum-sign", X1, "x1 (rad), with NDO", 0, Solid),
            line("pendulum-sign", X2, "x2 (rad/s), with NDO", 1, Solid),
            line("pendulum-sign-no-ndo", X1, "x1 (rad), without NDO", 0, Dashed),
            line("pendulum-sign-no-ndo", X2, "x2 (rad/s), without NDO", 1, Dashed),
        ],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig02-pendulum-sign-u",
        paper_figure: Some(2),
        caption: "Fig. 2. The output of the sliding mode controller (sampled at 1 kHz, u held between samples)",
        x_label: "t (s)",
        y_label: "u (N)",
        series: &[line("pendulum-sign-sampled", U, "u (N)", 0, Solid)],
        legend: Legend::LowerRight,
    },
    FigureSpec {
        file: "fig03-pendulum-sign-d-tilde",
        paper_figure: Some(3),
        caption: "Fig. 3. The approximate error of the disturbance observer (sampled at 1 kHz)",
        x_label: "t (s)",
        y_label: "d − d_hat (rad/s²)",
        series: &[line("pendulum-sign-sampled", D_TILDE, "d − d_hat", 0, Solid)],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig04-pendulum-sat-states",
        paper_figure: Some(4),
        caption: "Fig. 4. The closed-loop state response of inverted pendulum system under smooth controller",
        x_label: "t (s)",
        y_label: "state",
        series: &[
            line("pendulum-sat", X1, "x1 (rad)", 0, Solid),
            line("pendulum-sat", X2, "x2 (rad/s)", 1, Solid),
        ],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig05-pendulum-sat-u",
        paper_figure: Some(5),
        caption: "Fig. 5. The output of the smooth sliding mode controller",
        x_label: "t (s)",
        y_label: "u (N)",
        series: &[line("pendulum-sat", U, "u (N)", 0, Solid)],
        legend: Legend::LowerRight,
    },
    FigureSpec {
        file: "fig06-pendulum-sat-d-tilde",
        paper_figure: Some(6),
        caption: "Fig. 6. The approximate error of the disturbance observer under smooth controller",
        x_label: "t (s)",
        y_label: "d − d_hat (rad/s²)",
        series: &[line("pendulum-sat", D_TILDE, "d − d_hat", 0, Solid)],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig07-pendulum-adaptive-states",
        paper_figure: Some(7),
        caption: "Fig. 7. The closed-loop state response of inverted pendulum system with modeling error and input uncertainty",
        x_label: "t (s)",
        y_label: "state",
        series: &[
            line("pendulum-adaptive", X1, "x1 (rad)", 0, Solid),
            line("pendulum-adaptive", X2, "x2 (rad/s)", 1, Solid),
        ],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig08-pendulum-adaptive-d-tilde",
        paper_figure: Some(8),
        caption: "Fig. 8. The approximate error of the disturbance observer",
        x_label: "t (s)",
        y_label: "d − d_hat (rad/s²)",
        series: &[line("pendulum-adaptive", D_TILDE, "d − d_hat", 0, Solid)],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig09-gyro-phase-plane",
        paper_figure: Some(9),
        caption: "Fig. 9. The chaotic behavior of the system (41) in x1–x2 plane with initial condition x = [0.001; 0.5]",
        x_label: "x1 (rad)",
        y_label: "x2 (rad/s)",
        series: &[SeriesSpec {
            scenario: "gyro-open-loop",
            x: X1,
            y: X2,
            label: "x(t), 0 ≤ t ≤ 20 s",
            color: 0,
            dash: Solid,
        }],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig10-gyro-open-loop-states",
        paper_figure: Some(10),
        caption: "Fig. 10. The uncontrol state response",
        x_label: "t (s)",
        y_label: "state",
        series: &[
            line("gyro-open-loop", X1, "x1 (rad)", 0, Solid),
            line("gyro-open-loop", X2, "x2 (rad/s)", 1, Solid),
        ],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig11-gyro-adaptive-x1",
        paper_figure: Some(11),
        caption: "Fig. 11. The tracking result of system state x1",
        x_label: "t (s)",
        y_label: "x1 (rad)",
        series: &[
            line("gyro-adaptive", X1, "x1", 0, Solid),
            line("gyro-adaptive", Quantity::Column("x1_ref"), "x1d", 1, Dashed),
        ],
        legend: Legend::LowerRight,
    },
    FigureSpec {
        file: "fig12-gyro-adaptive-x2",
        paper_figure: Some(12),
        caption: "Fig. 12. The tracking result of system state x2",
        x_label: "t (s)",
        y_label: "x2 (rad/s)",
        series: &[
            line("gyro-adaptive", X2, "x2", 0, Solid),
            line("gyro-adaptive", Quantity::Column("x2_ref"), "x2d", 1, Dashed),
        ],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig13-gyro-adaptive-u",
        paper_figure: Some(13),
        caption: "Fig. 13. The output of the sliding mode controller",
        x_label: "t (s)",
        y_label: "u",
        series: &[line("gyro-adaptive", U, "u", 0, Solid)],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig14-gyro-adaptive-disturbance",
        paper_figure: Some(14),
        caption: "Fig. 14. The output of disturbance observer and the real disturbance",
        x_label: "t (s)",
        y_label: "disturbance",
        series: &[
            line("gyro-adaptive", D_HAT, "disturbance observer output d_hat", 0, Solid),
            line("gyro-adaptive", D, "the real disturbance d", 1, Dashed),
        ],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig15-constant-disturbance-x1",
        paper_figure: None,
        caption: "Beyond the paper: constant d = 1.5 > η = 0.5, pole angle with and without NDO (without: the pole falls)",
        x_label: "t (s)",
        y_label: "x1 (rad)",
        series: &[
            line("pendulum-constant-disturbance", X1, "with NDO", 0, Solid),
            line("pendulum-constant-disturbance-no-ndo", X1, "without NDO", 1, Dashed),
        ],
        legend: Legend::UpperLeft,
    },
    FigureSpec {
        file: "fig16-constant-disturbance-estimate",
        paper_figure: None,
        caption: "Beyond the paper: constant d = 1.5, its NDO estimate d_hat (d_hat(0) = 0, λ = 1)",
        x_label: "t (s)",
        y_label: "disturbance (rad/s²)",
        series: &[
            line("pendulum-constant-disturbance", D_HAT, "d_hat", 0, Solid),
            line("pendulum-constant-disturbance", D, "d", 1, Dashed),
        ],
        legend: Legend::LowerRight,
    },
    FigureSpec {
        file: "fig17-tracking-states",
        paper_figure: None,
        caption: "Beyond the paper: tracking x_d = [0.1 sin t, 0.1 cos t] under d = 0.5 + 0.3 sin 2t",
        x_label: "t (s)",
        y_label: "state",
        series: &[
            line("pendulum-tracking", X1, "x1 (rad)", 0, Solid),
            line("pendulum-tracking", Quantity::Column("x1_ref"), "x1d (rad)", 0, Dashed),
            line("pendulum-tracking", X2, "x2 (rad/s)", 1, Solid),
            line(
                "pendulum-tracking",
                Quantity::Column("x2_ref"),
                "x2d (rad/s)",
                1,
                Dashed,
            ),
        ],
        legend: Legend::UpperRight,
    },
    FigureSpec {
        file: "fig18-tracking-disturbance",
        paper_figure: None,
        caption: "Beyond the paper: tracking scenario, d = 0.5 + 0.3 sin 2t and its NDO estimate d_hat",
        x_label: "t (s)",
        y_label: "disturbance (rad/s²)",
        series: &[
            line("pendulum-tracking", D_HAT, "d_hat", 0, Solid),
            line("pendulum-tracking", D, "d", 1, Dashed),
        ],
        legend: Legend::LowerRight,
    },
    FigureSpec {
        file: "fig19-pendulum-sign-continuous-u",
        paper_figure: None,
        caption: "Beyond the paper: u of the continuous-time sign-law loop, recorded at the RK4 steps (the switching happens inside the stages; method §11)",
        x_label: "t (s)",
        y_label: "u (N)",
        series: &[line("pendulum-sign", U, "u (N), continuous-time loop", 0, Solid)],
        legend: Legend::LowerRight,
    },
];

/// The full-resolution record of one run, column by column (a missing
/// value is NaN). A [`dobc_scenarios::RowSink`].
#[derive(Debug, Clone, Default)]
pub struct Trace {
    names: Vec<String>,
    columns: Vec<Vec<f64>>,
}

impl Trace {
    /// The column called `name`.
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        let i = self.names.iter().position(|n| n == name)?;
        Some(&self.columns[i])
    }

    /// The values of `q` row by row.
    pub fn quantity(&self, q: Quantity) -> Result<Vec<f64>, String> {
        let col = |n: &str| self.column(n).ok_or_else(|| format!("the record has no column `{n}`"));
        Ok(match q {
            Quantity::Column(a) => col(a)?.to_vec(),
            Quantity::Difference(a, b) => col(a)?.iter().zip(col(b)?).map(|(x, y)| x - y).collect(),
        })
    }
}

impl dobc_scenarios::RowSink for Trace {
    fn columns(&mut self, names: &[String]) -> std::io::Result<()> {
        self.names = names.to_vec();
        self.columns = vec![Vec::new(); names.len()];
        Ok(())
    }

    fn row(&mut self, values: &[Option<f64>]) -> std::io::Result<()> {
        for (c, v) in self.columns.iter_mut().zip(values) {
            c.push(v.unwrap_or(f64::NAN));
        }
        Ok(())
    }
}

/// Colours (colour-blind-safe, after Okabe & Ito).
const PALETTE: [RGBColor; 4] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
];

/// Pixel size of the PNG (the SVG has the same nominal size).
pub const SIZE: (u32, u32) = (900, 600);

/// At most this many points per time-series curve: each of `BUCKETS`
/// buckets of the time axis keeps its minimum and maximum, so chattering
/// stays visible as a band.
const BUCKETS: usize = 1500;

/// Min–max decimation of a curve whose abscissa increases: per bucket of
/// the abscissa range, the first, minimum and maximum points (in order).
fn decimate(points: &[(f64, f64)]) -> Vec<(f64, f64)> {
    if points.len() <= 3 * BUCKETS {
        return points.to_vec();
    }
    let per = points.len().div_ceil(BUCKETS);
    let mut out = Vec::with_capacity(3 * BUCKETS + 1);
    for chunk in points.chunks(per) {
        let (mut lo, mut hi) = (0, 0);
        for (i, p) in chunk.iter().enumerate() {
            if p.1 < chunk[lo].1 {
                lo = i;
            }
            if p.1 > chunk[hi].1 {
                hi = i;
            }
        }
        let mut idx = vec![0, lo, hi];
        idx.sort_unstable();
        idx.dedup();
        out.extend(idx.into_iter().map(|i| chunk[i]));
    }
    if let Some(last) = points.last()
        && out.last() != Some(last)
    {
        out.push(*last);
    }
    out
}

/// The curves of `fig` from the traces, decimated for drawing.
fn curves(fig: &FigureSpec, traces: &HashMap<String, Trace>) -> Result<Vec<Vec<(f64, f64)>>, String> {
    fig.series
        .iter()
        .map(|s| {
            let trace = traces
                .get(s.scenario)
                .ok_or_else(|| format!("no record of scenario `{}`", s.scenario))?;
            let x = trace.quantity(s.x)?;
            let y = trace.quantity(s.y)?;
            let pts: Vec<(f64, f64)> = x
                .into_iter()
                .zip(y)
                .filter(|(a, b)| a.is_finite() && b.is_finite())
                .collect();
            Ok(if s.x == T { decimate(&pts) } else { pts })
        })
        .collect()
}

/// A padded range covering `values`.
fn range(values: impl Iterator<Item = f64>, pad: f64) -> (f64, f64) {
    let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
    if !lo.is_finite() || !hi.is_finite() {
        return (0.0, 1.0);
    }
    let span = hi - lo;
    if span <= 1e-12 * lo.abs().max(1.0) {
        return (lo - 0.5 * lo.abs().max(1.0), hi + 0.5 * hi.abs().max(1.0));
    }
    (lo - pad * span, hi + pad * span)
}

/// A tick label without trailing noise (`0.25`, `-1.5`, `1e-3`) on an axis
/// spanning `span` (a value within rounding of 0 is `0`).
fn tick(v: f64, span: f64) -> String {
    if v.abs() <= 1e-9 * span.abs() {
        return "0".into();
    }
    let a = v.abs();
    if !(1e-3..1e4).contains(&a) {
        return format!("{v:.1e}");
    }
    let s = format!("{v:.4}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    if s == "-0" { "0".into() } else { s.to_string() }
}

fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    fig: &FigureSpec,
    curves: &[Vec<(f64, f64)>],
    line_width: u32,
) -> Result<(), String>
where
    DB::ErrorType: 'static,
{
    let err = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("{}: drawing failed: {e}", fig.file);
    root.fill(&WHITE).map_err(err)?;
    let time_axis = fig.series.iter().all(|s| s.x == T);
    let (x0, x1) = range(curves.iter().flatten().map(|p| p.0), if time_axis { 0.0 } else { 0.05 });
    let (mut y0, mut y1) = range(curves.iter().flatten().map(|p| p.1), 0.06);
    // Headroom on the legend's side, so that it covers less of the data.
    let room = 0.07 * fig.series.len() as f64 * (y1 - y0);
    match fig.legend {
        Legend::UpperRight | Legend::UpperLeft => y1 += room,
        Legend::LowerRight => y0 -= room,
    }
    let mut chart = ChartBuilder::on(root)
        .caption(fig.caption, (font::FAMILY, 17))
        .margin(14)
        .margin_right(26)
        .x_label_area_size(48)
        .y_label_area_size(72)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .x_desc(fig.x_label)
        .y_desc(fig.y_label)
        .x_label_formatter(&|v| tick(*v, x1 - x0))
        .y_label_formatter(&|v| tick(*v, y1 - y0))
        .label_style((font::FAMILY, 15))
        .axis_desc_style((font::FAMILY, 17))
        .x_labels(11)
        .y_labels(9)
        .max_light_lines(2)
        .light_line_style(RGBColor(238, 238, 238))
        .bold_line_style(RGBColor(200, 200, 200))
        .draw()
        .map_err(err)?;
    for (s, pts) in fig.series.iter().zip(curves) {
        let color = PALETTE[s.color % PALETTE.len()];
        let style = ShapeStyle::from(&color).stroke_width(line_width);
        let anno = match s.dash {
            Dash::Solid => chart.draw_series(LineSeries::new(pts.iter().copied(), style)),
            Dash::Dashed => chart.draw_series(DashedLineSeries::new(pts.iter().copied(), 9, 6, style)),
        }
        .map_err(err)?;
        // Two segments: touching for a solid line, apart for a dashed one.
        let gap = match s.dash {
            Dash::Solid => 0,
            Dash::Dashed => 6,
        };
        anno.label(s.label).legend(move |(x, y)| {
            EmptyElement::at((x, y))
                + PathElement::new(vec![(0, 0), (13 - gap / 2, 0)], style)
                + PathElement::new(vec![(13 + gap / 2, 0), (26, 0)], style)
        });
    }
    chart
        .configure_series_labels()
        .position(match fig.legend {
            Legend::UpperRight => SeriesLabelPosition::UpperRight,
            Legend::LowerRight => SeriesLabelPosition::LowerRight,
            Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
        })
        .label_font((font::FAMILY, 15))
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(160, 160, 160))
        .draw()
        .map_err(err)?;
    root.present().map_err(err)?;
    Ok(())
}

/// Draws `fig` from `traces` into `dir/<file>.svg` and `dir/<file>.png`,
/// returning the two paths.
pub fn render(
    fig: &FigureSpec,
    traces: &HashMap<String, Trace>,
    dir: &Path,
) -> Result<[std::path::PathBuf; 2], String> {
    font::register()?;
    let curves = curves(fig, traces)?;
    let svg = dir.join(format!("{}.svg", fig.file));
    let png = dir.join(format!("{}.png", fig.file));
    // The bitmap backend draws a line wider than 1 px as a polygon with
    // mitred joins, which spikes at the sharp turns of a chattering curve;
    // an SVG renderer limits the mitres itself.
    draw(&SVGBackend::new(&svg, SIZE).into_drawing_area(), fig, &curves, 2)?;
    draw(&BitMapBackend::new(&png, SIZE).into_drawing_area(), fig, &curves, 1)?;
    Ok([svg, png])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decimation_keeps_the_envelope_and_the_ends() {
        let pts: Vec<(f64, f64)> = (0..100_000)
            .map(|i| (i as f64, if i % 2 == 0 { 1.0 } else { -1.0 }))
            .collect();
        let d = decimate(&pts);
        assert!(d.len() <= 3 * BUCKETS + 1, "{}", d.len());
        assert_eq!(d.first(), pts.first());
        assert_eq!(d.last(), pts.last());
        assert!(d.windows(2).all(|w| w[0].0 < w[1].0));
        // Every bucket keeps both extremes: the band stays a band.
        let lows = d.iter().filter(|p| p.1 == -1.0).count();
        assert!(lows.abs_diff(d.len() - lows) <= 1, "{lows} of {}", d.len());
    }

    #[test]
    fn tick_labels_are_short() {
        assert_eq!(tick(0.25, 1.0), "0.25");
        assert_eq!(tick(-1.5, 1.0), "-1.5");
        assert_eq!(tick(10.0, 1.0), "10");
        assert_eq!(tick(0.0, 1.0), "0");
        assert_eq!(tick(-5.6e-17, 1.4), "0");
        assert_eq!(tick(1e-5, 1e-4), "1.0e-5");
    }

    #[test]
    fn every_figure_names_known_columns() {
        let known = ["t", "x1", "x2", "x1_ref", "x2_ref", "u", "d", "d_hat", "sigma"];
        for f in FIGURES {
            for s in f.series {
                for c in s.x.columns().into_iter().chain(s.y.columns()) {
                    assert!(known.contains(&c), "{}: {c}", f.file);
                }
            }
        }
        let mut files: Vec<_> = FIGURES.iter().map(|f| f.file).collect();
        files.sort_unstable();
        files.dedup();
        assert_eq!(files.len(), FIGURES.len());
        let paper: Vec<u8> = FIGURES.iter().filter_map(|f| f.paper_figure).collect();
        assert_eq!(paper, (1..=14).collect::<Vec<u8>>());
    }
}
