//! What a run leaves besides `results.csv`: `summary.json` and the SVG
//! plots its description asks for.
use crate::execution::RunReport;
use crate::system::{Endpoint, Plot, System};
use plotters::prelude::*;
use std::path::Path;

/// Writes `summary.json`: steps, wall time, real-time factor (simulated
/// time over wall time: above 1 is faster than real time), the stepping
/// order and each component's share of the time spent in FMU calls.
pub fn write_summary(
    path: &Path,
    system: &System,
    report: &RunReport,
    unconnected: &[String],
) -> Result<(), String> {
    let e = &system.experiment;
    let wall = report.wall.as_secs_f64();
    let busy: f64 = report.busy.iter().map(|(_, d)| d.as_secs_f64()).sum();
    let components: Vec<_> = report
        .busy
        .iter()
        .map(|(name, d)| {
            serde_json::json!({
                "name": name,
                "time_s": d.as_secs_f64(),
                "share": if busy > 0.0 { d.as_secs_f64() / busy } else { 0.0 },
            })
        })
        .collect();
    let summary = serde_json::json!({
        "system": system.source,
        "algorithm": e.algorithm.to_string(),
        "start": e.start,
        "stop": e.stop,
        "step": e.step,
        "steps": report.steps,
        "order": report.order,
        "wall_time_s": wall,
        "real_time_factor": if wall > 0.0 { (e.stop - e.start) / wall } else { f64::INFINITY },
        "components": components,
        "unconnected_inputs": unconnected,
    });
    let text = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    std::fs::write(path, text + "\n").map_err(|e| format!("{}: {e}", path.display()))
}

/// Draws each plot of the system into `dir` from the recorded `rows`
/// (time first, then the columns named `names`).
pub fn draw_plots(
    dir: &Path,
    plots: &[Plot],
    names: &[String],
    rows: &[Vec<f64>],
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
        let x = match &p.x {
            Some(e) => column(e).map_err(|m| fail(&m))?,
            None => 0,
        };
        let ys =
            p.y.iter()
                .map(|e| column(e).map(|c| (e.to_string(), c)))
                .collect::<Result<Vec<_>, _>>()
                .map_err(|m| fail(&m))?;
        let range = |cols: &mut dyn Iterator<Item = usize>| {
            let cols: Vec<usize> = cols.collect();
            let (lo, hi) = rows
                .iter()
                .flat_map(|r| cols.iter().map(move |c| r[*c]))
                .filter(|v| v.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v), hi.max(v))
                });
            if lo > hi {
                (0.0, 1.0)
            } else if lo == hi {
                (lo - 0.5, hi + 0.5)
            } else {
                (lo, hi)
            }
        };
        let (x0, x1) = range(&mut std::iter::once(x));
        let (y0, y1) = range(&mut ys.iter().map(|(_, c)| *c));
        let root = SVGBackend::new(&path, (900, 540)).into_drawing_area();
        root.fill(&WHITE).map_err(|e| fail(&e))?;
        let x_label =
            p.x.as_ref()
                .map_or("time [s]".to_owned(), |e| e.to_string());
        let mut chart = ChartBuilder::on(&root)
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| fail(&e))?;
        chart
            .configure_mesh()
            .x_desc(x_label)
            .draw()
            .map_err(|e| fail(&e))?;
        for (i, (name, c)) in ys.iter().enumerate() {
            let color = Palette99::pick(i).to_rgba();
            chart
                .draw_series(LineSeries::new(
                    rows.iter().map(|r| (r[x], r[*c])),
                    color.stroke_width(2),
                ))
                .map_err(|e| fail(&e))?
                .label(name.clone())
                .legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.8))
            .border_style(BLACK)
            .draw()
            .map_err(|e| fail(&e))?;
        root.present().map_err(|e| fail(&e))?;
    }
    Ok(())
}
