//! The SVG plots of agvsim, drawn with plotters: those a system's
//! description asks for (`system`, from the rows the engine's plot
//! collector kept, with the units the FMUs declare), and the domain
//! commands' charts.
//!
//! Every chart has a title, axis labels with units, and its legend in a
//! column beside the data (never on it). A chart may have a second y axis
//! on the right for the series of a second unit. A path chart (equal scale)
//! marks where each line starts (a circle) and ends (a square) and the
//! direction it was going at its end (an arrow: the direction of travel,
//! which is the heading unless the robot skids).
mod system;

pub use system::{draw_plots, humanised};

use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// A named line of `(x, y)` points. A point with a non-finite coordinate
/// is a gap: the line stops before it and starts again after it.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    /// Each point a marker, not joined, in the colour of the next line
    /// series: measured data before the curve through them.
    pub markers: bool,
    /// On the chart's second y axis ([`Chart::y2_label`]).
    pub secondary: bool,
}

impl Series {
    /// The line through `points`.
    pub fn line(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, markers: false, secondary: false }
    }

    /// The `points` as markers.
    pub fn markers(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { markers: true, ..Self::line(name, points) }
    }

    /// The series of columns `x` and `y` of `rows`.
    pub fn from_rows<R: AsRef<[f64]>>(
        name: impl Into<String>,
        rows: impl IntoIterator<Item = R>,
        x: usize,
        y: usize,
    ) -> Self {
        let points = rows.into_iter().map(|r| (r.as_ref()[x], r.as_ref()[y])).collect();
        Self::line(name, points)
    }

    fn finite(&self) -> impl Iterator<Item = &(f64, f64)> {
        self.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite())
    }
}

/// What [`draw_chart`] draws: the titled chart of the series, its legend
/// beside it, and the axis labels (an empty label is left out).
#[derive(Debug, Clone, Copy)]
pub struct Chart<'a> {
    pub title: &'a str,
    pub x_label: &'a str,
    pub y_label: &'a str,
    /// The second y axis's label, for the [`Series::secondary`] ones.
    pub y2_label: &'a str,
    pub series: &'a [Series],
    /// One metre (or unit) is as long on both axes: for paths and regions.
    pub equal_scale: bool,
    /// The lines are paths: their starts, ends and final directions are
    /// marked.
    pub paths: bool,
}

impl<'a> Chart<'a> {
    /// A chart of `series` on one y axis.
    pub fn new(title: &'a str, x_label: &'a str, y_label: &'a str, series: &'a [Series]) -> Self {
        Self { title, x_label, y_label, y2_label: "", series, equal_scale: false, paths: false }
    }

    /// The same chart with one unit as long on both axes.
    pub fn equal_scale(self) -> Self {
        Self { equal_scale: true, ..self }
    }

    /// The same chart of paths: equal scale, their ends marked.
    pub fn paths(self) -> Self {
        Self { paths: true, ..self.equal_scale() }
    }
}

/// Pixel sizes: the whole picture, the title's and labels' fonts.
const SIZE: (u32, u32) = (1100, 600);
const TITLE_FONT: u32 = 24;
const LABEL_FONT: u32 = 18;
const TICK_FONT: u32 = 15;
const LEGEND_FONT: u32 = 15;
const MARGIN: u32 = 14;
const X_AREA: u32 = 50;
const Y_AREA: u32 = 80;

/// The crate's one plotting function: draws `chart` as an SVG at `path`
/// (module doc), axes fitted to the finite points, one colour per line
/// series, its markers before it in its colour.
pub fn draw_chart(path: &Path, chart: &Chart) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| format!("plot {}: {e}", path.display());
    let root = SVGBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let root = root.titled(chart.title, ("sans-serif", TITLE_FONT)).map_err(|e| fail(&e))?;
    let legend_width = legend_width(chart.series, chart.paths);
    let (area, legend) = root.split_horizontally(root.dim_in_pixel().0 - legend_width);
    let secondary = chart.series.iter().any(|s| s.secondary);
    let primary: Vec<&Series> = chart.series.iter().filter(|s| !s.secondary).collect();
    let (x, y) = (range(chart.series.iter(), |p| p.0), range(primary.iter().copied(), |p| p.1));
    let (x, y) = if chart.equal_scale {
        // Room for the arrows at the paths' ends (`PathMarks`).
        let room = if chart.paths { 0.06 * (x.1 - x.0).max(y.1 - y.0) } else { 0.0 };
        equal(&area, (x.0 - room, x.1 + room), (y.0 - room, y.1 + room), secondary)
    } else {
        (x, y)
    };
    let mut plot = ChartBuilder::on(&area)
        .margin(MARGIN)
        .x_label_area_size(X_AREA)
        .y_label_area_size(Y_AREA)
        .right_y_label_area_size(if secondary { Y_AREA } else { 0 })
        .build_cartesian_2d(x.0..x.1, y.0..y.1)
        .map_err(|e| fail(&e))?
        .set_secondary_coord(x.0..x.1, {
            let y2 = range(chart.series.iter().filter(|s| s.secondary), |p| p.1);
            y2.0..y2.1
        });
    let mut mesh = plot.configure_mesh();
    mesh.label_style(("sans-serif", TICK_FONT)).axis_desc_style(("sans-serif", LABEL_FONT));
    if !chart.x_label.is_empty() {
        mesh.x_desc(chart.x_label);
    }
    if !chart.y_label.is_empty() {
        mesh.y_desc(chart.y_label);
    }
    mesh.draw().map_err(|e| fail(&e))?;
    if secondary {
        plot.configure_secondary_axes()
            .label_style(("sans-serif", TICK_FONT))
            .axis_desc_style(("sans-serif", LABEL_FONT))
            .y_desc(chart.y2_label)
            .draw()
            .map_err(|e| fail(&e))?;
    }
    // The palette advances with the lines only (see `Series::markers`).
    let mut lines = 0;
    let mut keys = Vec::with_capacity(chart.series.len());
    for series in chart.series {
        let color = Palette99::pick(lines).to_rgba();
        let name = if series.secondary {
            format!("{} (right axis)", series.name)
        } else {
            series.name.clone()
        };
        keys.push((name, color, series.markers));
        macro_rules! on_its_axis {
            ($elements:expr) => {
                if series.secondary {
                    plot.draw_secondary_series($elements).map(|_| ())
                } else {
                    plot.draw_series($elements).map(|_| ())
                }
            };
        }
        if series.markers {
            on_its_axis!(series.finite().map(|&p| Circle::new(p, 4, color.filled())))
                .map_err(|e| fail(&e))?;
            continue;
        }
        lines += 1;
        let style = color.stroke_width(2);
        let runs = series.points.split(|p| !(p.0.is_finite() && p.1.is_finite()));
        let runs = runs.filter(|run| run.len() > 1);
        on_its_axis!(runs.map(|run| PathElement::new(run.to_vec(), style)))
            .map_err(|e| fail(&e))?;
        if let (true, Some(marks)) = (chart.paths, PathMarks::of(series)) {
            let end =
                EmptyElement::at(marks.end) + Rectangle::new([(-5, -5), (5, 5)], color.filled());
            let start = Circle::new(marks.start, 6, color.stroke_width(2));
            plot.draw_series(std::iter::once(start)).map_err(|e| fail(&e))?;
            plot.draw_series(std::iter::once(end)).map_err(|e| fail(&e))?;
            if let Some([tip, left, right]) = marks.arrow {
                let shaft = PathElement::new(vec![marks.end, tip], color.stroke_width(3));
                let head = Polygon::new(vec![tip, left, right], color.filled());
                plot.draw_series(std::iter::once(shaft)).map_err(|e| fail(&e))?;
                plot.draw_series(std::iter::once(head)).map_err(|e| fail(&e))?;
            }
        }
    }
    draw_legend(&legend, &keys, chart.paths).map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))
}

/// The smallest and largest finite coordinate of the series' points (a
/// unit wide about a lone value; `(0, 1)` without any).
fn range<'a>(
    series: impl Iterator<Item = &'a Series>,
    coordinate: fn(&(f64, f64)) -> f64,
) -> (f64, f64) {
    let (lo, hi) = series
        .flat_map(|s| s.finite().map(coordinate))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if lo > hi {
        (0.0, 1.0)
    } else if lo == hi {
        (lo - 0.5, hi + 0.5)
    } else {
        // A little room so that no line runs along the frame.
        let pad = 0.03 * (hi - lo);
        (lo - pad, hi + pad)
    }
}

/// The ranges widened about their centres to the plotting area's shape.
fn equal(
    area: &DrawingArea<SVGBackend, Shift>,
    x: (f64, f64),
    y: (f64, f64),
    secondary: bool,
) -> ((f64, f64), (f64, f64)) {
    let (w, h) = area.dim_in_pixel();
    let right = if secondary { Y_AREA } else { 0 };
    let width = f64::from(w - 2 * MARGIN - Y_AREA - right);
    let height = f64::from(h - 2 * MARGIN - X_AREA);
    let scale = ((x.1 - x.0) / width).max((y.1 - y.0) / height);
    let (xc, yc) = ((x.0 + x.1) / 2.0, (y.0 + y.1) / 2.0);
    let half = (scale * width / 2.0, scale * height / 2.0);
    ((xc - half.0, xc + half.0), (yc - half.1, yc + half.1))
}

/// Where a path starts and ends, and an arrow from its end in the
/// direction it was going: its tip and its head's two back corners (a
/// twentieth of the path's extent long; the chart's equal scale keeps the
/// angles true).
struct PathMarks {
    start: (f64, f64),
    end: (f64, f64),
    arrow: Option<[(f64, f64); 3]>,
}

impl PathMarks {
    fn of(series: &Series) -> Option<Self> {
        let points: Vec<(f64, f64)> = series.finite().copied().collect();
        let (&start, &end) = (points.first()?, points.last()?);
        let one = || std::iter::once(series);
        let (x, y) = (range(one(), |p| p.0), range(one(), |p| p.1));
        let extent = (x.1 - x.0).max(y.1 - y.0);
        // The direction over the last 2 % of the extent travelled.
        let from = points.iter().rev().find(|p| (p.0 - end.0).hypot(p.1 - end.1) > 0.02 * extent);
        let arrow = from.map(|&(x0, y0)| {
            let (dx, dy) = (end.0 - x0, end.1 - y0);
            let n = dx.hypot(dy);
            let (ux, uy) = (dx / n, dy / n);
            let (long, head) = (extent / 20.0, extent / 60.0);
            let tip = (end.0 + ux * long, end.1 + uy * long);
            let back = (tip.0 - ux * head, tip.1 - uy * head);
            let side = (-uy * head * 0.5, ux * head * 0.5);
            [tip, (back.0 + side.0, back.1 + side.1), (back.0 - side.0, back.1 - side.1)]
        });
        Some(Self { start, end, arrow })
    }
}

/// The legend column's width [px]: room for the longest name.
fn legend_width(series: &[Series], paths: bool) -> u32 {
    let name = |s: &Series| s.name.chars().count() + if s.secondary { 13 } else { 0 };
    let key = if paths { "end; arrow: direction".len() } else { 0 };
    let longest = series.iter().map(name).max().unwrap_or(0).max(key);
    (50 + 8 * longest as u32).clamp(200, 380)
}

/// The legend beside the chart: a key (line or marker) and the name of
/// each series, from the top; for a path chart, what its marks mean.
fn draw_legend(
    area: &DrawingArea<SVGBackend, Shift>,
    keys: &[(String, RGBAColor, bool)],
    paths: bool,
) -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
    let font = ("sans-serif", LEGEND_FONT).into_font();
    let row = |i: usize| 60 + 26 * i as i32;
    for (i, (name, color, marker)) in keys.iter().enumerate() {
        let y = row(i);
        if *marker {
            area.draw(&Circle::new((18, y), 4, color.filled()))?;
        } else {
            area.draw(&PathElement::new([(4, y), (32, y)], color.stroke_width(3)))?;
        }
        area.draw(&Text::new(name.clone(), (40, y - 8), font.clone()))?;
    }
    if paths {
        let y = row(keys.len()) + 10;
        area.draw(&Circle::new((18, y), 6, BLACK.stroke_width(2)))?;
        area.draw(&Text::new("start", (40, y - 8), font.clone()))?;
        let y = y + 26;
        area.draw(&Rectangle::new([(13, y - 5), (23, y + 5)], BLACK.filled()))?;
        area.draw(&Text::new("end; arrow: direction", (40, y - 8), font))?;
    }
    Ok(())
}
