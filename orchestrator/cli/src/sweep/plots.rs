//! The plots a sweep declares, drawn as SVG from runs.csv's rows when it
//! ends (900 x 540 px, as [`crate::plot`]'s charts), each run coloured by
//! its verdict: pass green, fail (a requirement violated) red, error grey.
//!
//! - `scatter = [x, y]`: one marker per run; `[x, y, series]`: a line per
//!   value of `series` through its runs, sorted by x ([`crate::plot`]);
//! - `heatmap = [x, y, value]`: a cell per pair of x and y values (two grid
//!   dimensions), filled from blue (least) to yellow (most), a failed
//!   run's cell framed red, an errored one grey (runs that share a cell,
//!   when more dimensions vary, are warned of: the last is shown);
//! - `histogram = column`: Sturges' number of bins over the runs that have
//!   a value, stacked by verdict.
use super::output::Row;
use super::spec::Sweep;
use super::units::label;
use crate::plot::{draw_chart, Chart, Series};
use agvsim_engine::system::Location;
use plotters::prelude::*;
use serde::Deserialize;
use std::collections::HashMap;
use std::path::Path;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlotKind {
    Scatter,
    Heatmap,
    Histogram,
}

/// A plot of runs.csv's columns, drawn into DIR when the sweep ends.
#[derive(Debug, Clone)]
pub struct SweepPlot {
    pub file: String,
    pub kind: PlotKind,
    /// Column names: scatter x, y (and an optional series column); heat
    /// map x, y, value; histogram the column.
    pub columns: Vec<String>,
    pub at: Location,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RawPlot {
    file: String,
    scatter: Option<Vec<String>>,
    heatmap: Option<[String; 3]>,
    histogram: Option<String>,
}

/// Checks a `[[plot]]` table against runs.csv's `columns`.
pub(super) fn parse(p: RawPlot, columns: &[String], at: Location) -> Result<SweepPlot, String> {
    let (kind, names) = match (p.scatter, p.heatmap, p.histogram) {
        (Some(s), None, None) if (2..=3).contains(&s.len()) => (PlotKind::Scatter, s),
        (Some(_), None, None) => {
            return Err(format!("plot {}: scatter = [x, y] or [x, y, series]", p.file))
        }
        (None, Some(h), None) => (PlotKind::Heatmap, h.to_vec()),
        (None, None, Some(h)) => (PlotKind::Histogram, vec![h]),
        _ => {
            return Err(format!(
                "plot {}: give exactly one of scatter, heatmap or histogram",
                p.file
            ))
        }
    };
    if let Some(unknown) = names.iter().find(|n| !columns.contains(n)) {
        return Err(format!(
            "plot {}: no column '{unknown}' (dimensions and metrics: {})",
            p.file,
            columns.join(", ")
        ));
    }
    if !p.file.ends_with(".svg") || p.file.contains("..") || Path::new(&p.file).is_absolute() {
        return Err(format!("plot {}: expected a .svg file inside the output directory", p.file));
    }
    Ok(SweepPlot { file: p.file, kind, columns: names, at })
}

const SIZE: (u32, u32) = (900, 540);
const PASS: RGBColor = RGBColor(30, 150, 60);
const FAIL: RGBColor = RGBColor(210, 40, 40);
const ERROR: RGBColor = RGBColor(150, 150, 150);

/// Draws every plot of `sweep` into `out` from `rows` of `header`, the axes
/// named with the columns' `units` (`units` module).
pub fn draw(
    out: &Path,
    sweep: &Sweep,
    header: &[String],
    rows: &[Row],
    units: &HashMap<String, String>,
) -> Result<(), String> {
    let verdict = header.iter().position(|h| h == "verdict").ok_or("no verdict column")?;
    for p in &sweep.plots {
        let path = out.join(&p.file);
        let fail = |e: &dyn std::fmt::Display| format!("{}: plot {}: {e}", p.at, path.display());
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| fail(&e))?;
        }
        let column = |name: &str| {
            let i = header.iter().position(|h| h == name).expect("the sweep checked the names");
            rows.iter().map(|r| r[i].parse::<f64>().unwrap_or(f64::NAN)).collect::<Vec<f64>>()
        };
        let columns: Vec<Vec<f64>> = p.columns.iter().map(|c| column(c)).collect();
        let verdicts: Vec<&str> = rows.iter().map(|r| r[verdict].as_str()).collect();
        let axes: Vec<String> = p.columns.iter().map(|c| label(c, units)).collect();
        match (p.kind, columns.as_slice()) {
            (PlotKind::Scatter, [x, y, s]) => lines(&path, p, &axes, x, y, s),
            (PlotKind::Scatter, [x, y]) => {
                scatter(&path, p, &axes, x, y, &verdicts).map_err(|e| fail(&e))
            }
            (PlotKind::Heatmap, [x, y, z]) => {
                heatmap(&path, p, &axes, [x, y, z], &verdicts).map_err(|e| fail(&e))
            }
            (PlotKind::Histogram, [x]) => {
                histogram(&path, p, &axes, x, &verdicts).map_err(|e| fail(&e))
            }
            _ => unreachable!("the sweep checked the plot's columns"),
        }?;
    }
    Ok(())
}

type DrawResult = Result<(), Box<dyn std::error::Error>>;

/// The picture at `path`, white, with the plot's title (its file's name in
/// words) above what is drawn in the area returned.
fn titled<'a>(
    path: &'a Path,
    p: &SweepPlot,
) -> Result<DrawingArea<SVGBackend<'a>, plotters::coord::Shift>, Box<dyn std::error::Error>> {
    let root = SVGBackend::new(path, SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let title = crate::plot::humanised(Path::new(&p.file));
    let title = match p.kind {
        PlotKind::Heatmap => format!("{title} (a red frame: the run fails a requirement)"),
        _ => title,
    };
    Ok(root.titled(&title, ("sans-serif", 22))?)
}

fn colour(verdict: &str) -> RGBColor {
    match verdict {
        "pass" => PASS,
        "fail" => FAIL,
        _ => ERROR,
    }
}

/// The finite range of `v`, widened when it is one value.
fn range(v: &[f64]) -> (f64, f64) {
    let (lo, hi) = (v.iter().filter(|x| x.is_finite()))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| (lo.min(x), hi.max(x)));
    match (lo, hi) {
        _ if lo > hi => (0.0, 1.0),
        _ if lo == hi => (lo - 0.5, hi + 0.5),
        _ => {
            let pad = (hi - lo) * 0.03;
            (lo - pad, hi + pad)
        }
    }
}

fn scatter(
    path: &Path,
    p: &SweepPlot,
    axes: &[String],
    x: &[f64],
    y: &[f64],
    verdicts: &[&str],
) -> DrawResult {
    let root = titled(path, p)?;
    let ((x0, x1), (y0, y1)) = (range(x), range(y));
    let mut chart = ChartBuilder::on(&root)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart.configure_mesh().x_desc(axes[0].as_str()).y_desc(axes[1].as_str()).draw()?;
    for (name, v) in [("pass", "pass"), ("fail", "fail"), ("error", "error")] {
        let c = colour(v);
        let points: Vec<(f64, f64)> = (0..x.len())
            .filter(|&i| verdicts[i] == v && x[i].is_finite() && y[i].is_finite())
            .map(|i| (x[i], y[i]))
            .collect();
        if points.is_empty() {
            continue;
        }
        chart
            .draw_series(points.into_iter().map(|q| Circle::new(q, 4, c.filled())))?
            .label(name)
            .legend(move |(x, y)| Circle::new((x + 10, y), 4, c.filled()));
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw()?;
    root.present()?;
    Ok(())
}

/// A line per value of `s` through its runs, sorted by x.
fn lines(
    path: &Path,
    p: &SweepPlot,
    axes: &[String],
    x: &[f64],
    y: &[f64],
    s: &[f64],
) -> Result<(), String> {
    let mut values: Vec<f64> = s.to_vec();
    values.sort_by(f64::total_cmp);
    values.dedup();
    let series: Vec<Series> = (values.iter())
        .map(|&v| {
            let mut points: Vec<(f64, f64)> =
                (0..x.len()).filter(|&i| s[i] == v).map(|i| (x[i], y[i])).collect();
            points.sort_by(|a, b| a.0.total_cmp(&b.0));
            Series::line(format!("{} = {v}", p.columns[2]), points)
        })
        .collect();
    let title = crate::plot::humanised(Path::new(&p.file));
    let chart = Chart::new(&title, &axes[0], &axes[1], &series);
    draw_chart(path, &chart).map_err(|e| format!("{}: {e}", p.at))
}

/// The distinct finite values of `v`, sorted.
fn levels(v: &[f64]) -> Vec<f64> {
    let mut l: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    l.sort_by(f64::total_cmp);
    l.dedup();
    l
}

fn heatmap(
    path: &Path,
    p: &SweepPlot,
    axes: &[String],
    [x, y, z]: [&[f64]; 3],
    verdicts: &[&str],
) -> DrawResult {
    let (xs, ys) = (levels(x), levels(y));
    let (z0, z1) = range(z);
    let root = titled(path, p)?;
    let (main, bar) = root.split_horizontally(SIZE.0 - 170);
    let label = |l: &[f64], k: usize| l.get(k).map_or(String::new(), |v| format!("{v}"));
    let mut chart = ChartBuilder::on(&main)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(0.0..xs.len() as f64, 0.0..ys.len() as f64)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(xs.len() * 2 + 1)
        .y_labels(ys.len() * 2 + 1)
        .x_label_formatter(&|v| {
            if v.fract() == 0.5 {
                label(&xs, *v as usize)
            } else {
                String::new()
            }
        })
        .y_label_formatter(&|v| {
            if v.fract() == 0.5 {
                label(&ys, *v as usize)
            } else {
                String::new()
            }
        })
        .x_desc(axes[0].as_str())
        .y_desc(axes[1].as_str())
        .draw()?;
    let mut filled = vec![false; xs.len() * ys.len()];
    for i in 0..x.len() {
        let (Some(cx), Some(cy)) =
            (xs.iter().position(|&v| v == x[i]), ys.iter().position(|&v| v == y[i]))
        else {
            continue;
        };
        if std::mem::replace(&mut filled[cx * ys.len() + cy], true) {
            eprintln!(
                "agvsim: warning: {}: plot {}: several runs share the cell {} = {}, {} = {}: it shows the last (sweep only the map's two dimensions)",
                p.at, p.file, p.columns[0], x[i], p.columns[1], y[i]
            );
        }
        let cell = [(cx as f64, cy as f64), (cx as f64 + 1.0, cy as f64 + 1.0)];
        let fill = if z[i].is_finite() { blend((z[i] - z0) / (z1 - z0)) } else { ERROR };
        chart.draw_series([Rectangle::new(cell, fill.filled())])?;
        if verdicts[i] != "pass" {
            let inset =
                [(cx as f64 + 0.04, cy as f64 + 0.04), (cx as f64 + 0.96, cy as f64 + 0.96)];
            chart.draw_series([Rectangle::new(inset, colour(verdicts[i]).stroke_width(4))])?;
        }
    }
    // The colour scale.
    let mut scale = ChartBuilder::on(&bar)
        .margin(12)
        .margin_left(0)
        .x_label_area_size(40)
        .y_label_area_size(90)
        .caption(axes[2].as_str(), ("sans-serif", 14))
        .build_cartesian_2d(0.0..1.0, z0..z1)?;
    scale
        .configure_mesh()
        .disable_mesh()
        .disable_x_axis()
        .y_label_style(("sans-serif", 12))
        .draw()?;
    let steps = 64;
    scale.draw_series((0..steps).map(|k| {
        let (a, b) = (k as f64 / steps as f64, (k + 1) as f64 / steps as f64);
        Rectangle::new([(0.0, z0 + a * (z1 - z0)), (1.0, z0 + b * (z1 - z0))], blend(a).filled())
    }))?;
    root.present()?;
    Ok(())
}

/// Blue at 0 to yellow at 1.
fn blend(u: f64) -> RGBColor {
    let u = u.clamp(0.0, 1.0);
    let mix = |a: u8, b: u8| (f64::from(a) + u * (f64::from(b) - f64::from(a))).round() as u8;
    RGBColor(mix(40, 250), mix(60, 220), mix(160, 40))
}

fn histogram(
    path: &Path,
    p: &SweepPlot,
    axes: &[String],
    x: &[f64],
    verdicts: &[&str],
) -> DrawResult {
    let finite: Vec<usize> = (0..x.len()).filter(|&i| x[i].is_finite()).collect();
    let bins = ((finite.len().max(1) as f64).log2().ceil() as usize + 1).max(1);
    let (lo, hi) = range(x);
    let width = (hi - lo) / bins as f64;
    // Per bin, the counts of pass, fail, error.
    let mut counts = vec![[0usize; 3]; bins];
    for &i in &finite {
        let b = (((x[i] - lo) / width) as usize).min(bins - 1);
        counts[b][match verdicts[i] {
            "pass" => 0,
            "fail" => 1,
            _ => 2,
        }] += 1;
    }
    let top = counts.iter().map(|c| c.iter().sum::<usize>()).max().unwrap_or(1).max(1);
    let root = titled(path, p)?;
    let mut chart = ChartBuilder::on(&root)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(lo..hi, 0.0..top as f64 * 1.05)?;
    chart
        .configure_mesh()
        .x_desc(axes[0].as_str())
        .y_desc("runs")
        .y_label_formatter(&|v| format!("{v:.0}"))
        .draw()?;
    for (k, (name, c)) in [("pass", PASS), ("fail", FAIL), ("error", ERROR)].into_iter().enumerate()
    {
        let bars: Vec<Rectangle<(f64, f64)>> = (counts.iter().enumerate())
            .filter(|(_, n)| n[k] > 0)
            .map(|(b, n)| {
                let below: usize = n[..k].iter().sum();
                let x0 = lo + b as f64 * width;
                Rectangle::new(
                    [(x0, below as f64), (x0 + width, (below + n[k]) as f64)],
                    c.filled(),
                )
            })
            .collect();
        if bars.is_empty() {
            continue;
        }
        chart
            .draw_series(bars)?
            .label(name)
            .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 10, y + 5)], c.filled()));
    }
    chart.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw()?;
    root.present()?;
    Ok(())
}
