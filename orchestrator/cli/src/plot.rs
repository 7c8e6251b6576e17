//! The SVG plots of agvsim, drawn with plotters: those a system's
//! description asks for, from the rows the engine's plot collector kept,
//! and the domain commands' charts.
use agvsim_engine::system::{Endpoint, Plot};
use plotters::prelude::*;
use std::path::Path;

/// Draws each plot of the system into `dir` from the recorded `rows`
/// (time first, then the columns named `names`).
pub fn draw_plots(
    dir: &Path,
    plots: &[Plot],
    names: &[String],
    rows: &[&[f64]],
) -> Result<(), String> {
    let column = |e: &Endpoint| {
        let name = e.to_string();
        names
            .iter()
            .position(|n| *n == name)
            .map(|i| i + 1)
            .ok_or_else(|| format!("'{name}' was not recorded"))
    };
    for p in plots {
        let path = dir.join(&p.file);
        let fail = |e: &dyn std::fmt::Display| format!("{}: plot {}: {e}", p.at, path.display());
        // Validation keeps `file` inside `dir`; its subdirectories are made here.
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| fail(&e))?;
        }
        let series = (p.y.iter().enumerate())
            .map(|(i, e)| {
                let x = p.x_of(i).map_or(Ok(0), column)?;
                let name = match p.x.len() {
                    0 | 1 => e.to_string(),
                    _ => format!("{e} vs {}", p.x[i]),
                };
                column(e).map(|c| Series::from_rows(name, rows.iter(), x, c))
            })
            .collect::<Result<Vec<_>, _>>()
            .map_err(|m| fail(&m))?;
        let x_label = match p.x.as_slice() {
            [] => "time [s]".to_owned(),
            [x] => x.to_string(),
            _ => String::new(),
        };
        let chart =
            Chart { x_label: &x_label, y_label: "", series: &series, equal_scale: p.equal_scale };
        draw_chart(&path, &chart).map_err(|m| format!("{}: {m}", p.at))?;
    }
    Ok(())
}

/// A named line of `(x, y)` points. A point with a non-finite coordinate
/// is a gap: the line stops before it and starts again after it.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    /// Each point a marker, not joined, in the colour of the next line
    /// series: measured data before the curve through them.
    pub markers: bool,
}

impl Series {
    /// The line through `points`.
    pub fn line(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, markers: false }
    }

    /// The `points` as markers.
    pub fn markers(name: impl Into<String>, points: Vec<(f64, f64)>) -> Self {
        Self { name: name.into(), points, markers: true }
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
}

/// What [`draw_chart`] draws: the series with a legend, and the axis labels
/// (an empty label is left out).
#[derive(Debug, Clone, Copy)]
pub struct Chart<'a> {
    pub x_label: &'a str,
    pub y_label: &'a str,
    pub series: &'a [Series],
    /// One metre (or unit) is as long on both axes: for paths and regions.
    pub equal_scale: bool,
}

/// The crate's one plotting function: draws `chart` as an SVG at `path`
/// (900 x 540 px, axes fitted to the finite points, one colour per line series, its markers before it in its colour).
pub fn draw_chart(path: &Path, chart: &Chart) -> Result<(), String> {
    const SIZE: (u32, u32) = (900, 540);
    const MARGIN: u32 = 12;
    const X_AREA: u32 = 40;
    const Y_AREA: u32 = 70;
    let fail = |e: &dyn std::fmt::Display| format!("plot {}: {e}", path.display());
    let range = |coordinate: fn(&(f64, f64)) -> f64| {
        let (lo, hi) = chart
            .series
            .iter()
            .flat_map(|s| s.points.iter().map(coordinate))
            .filter(|v| v.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
        if lo > hi {
            (0.0, 1.0)
        } else if lo == hi {
            (lo - 0.5, hi + 0.5)
        } else {
            (lo, hi)
        }
    };
    let (mut x0, mut x1) = range(|p| p.0);
    let (mut y0, mut y1) = range(|p| p.1);
    if chart.equal_scale {
        // Widen the shorter axis about its centre to the plotting area's shape.
        let width = f64::from(SIZE.0 - 2 * MARGIN - Y_AREA);
        let height = f64::from(SIZE.1 - 2 * MARGIN - X_AREA);
        let scale = ((x1 - x0) / width).max((y1 - y0) / height);
        let (xc, yc) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        (x0, x1) = (xc - scale * width / 2.0, xc + scale * width / 2.0);
        (y0, y1) = (yc - scale * height / 2.0, yc + scale * height / 2.0);
    }
    let root = SVGBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let mut plot = ChartBuilder::on(&root)
        .margin(MARGIN)
        .x_label_area_size(X_AREA)
        .y_label_area_size(Y_AREA)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(|e| fail(&e))?;
    let mut mesh = plot.configure_mesh();
    if !chart.x_label.is_empty() {
        mesh.x_desc(chart.x_label);
    }
    if !chart.y_label.is_empty() {
        mesh.y_desc(chart.y_label);
    }
    mesh.draw().map_err(|e| fail(&e))?;
    // The palette advances with the lines only (see `Series::markers`).
    let mut lines = 0;
    for series in chart.series {
        let color = Palette99::pick(lines).to_rgba();
        if series.markers {
            let finite = series.points.iter().filter(|p| p.0.is_finite() && p.1.is_finite());
            plot.draw_series(finite.map(|&p| Circle::new(p, 4, color.filled())))
                .map_err(|e| fail(&e))?
                .label(series.name.clone())
                .legend(move |(x, y)| Circle::new((x + 10, y), 4, color.filled()));
            continue;
        }
        lines += 1;
        let mut runs = series
            .points
            .split(|p| !(p.0.is_finite() && p.1.is_finite()))
            .filter(|run| !run.is_empty())
            .peekable();
        // An empty series still gets its legend entry.
        let first: &[(f64, f64)] = runs.peek().copied().unwrap_or(&[]);
        plot.draw_series(LineSeries::new(first.iter().copied(), color.stroke_width(2)))
            .map_err(|e| fail(&e))?
            .label(series.name.clone())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 20, y)], color.stroke_width(2)));
        for run in runs.skip(1) {
            plot.draw_series(LineSeries::new(run.iter().copied(), color.stroke_width(2)))
                .map_err(|e| fail(&e))?;
        }
    }
    plot.configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))
}
