//! `agvsim plan`: the fastest safe speed along a path ([`agv_models::plan`],
//! issue 18): `plan.csv` (one row per grid point), `summary.json`, three
//! plots (speed over arc length with the limit curve, the use of the limits
//! over time, the path coloured by speed) and `report.html`; it prints the
//! traversal time, the active limit by stretch, and the thesis's profile
//! time for its paths (test 4, the lap).
// The clap help texts (doc comments) give units in brackets, like [kg].
#![allow(rustdoc::broken_intra_doc_links)]
use crate::options::{check, hitch_line, load_robot, LoadCase, ModelOptions};
use crate::plot::{self, Chart, Series};
use agv_models::path::Path;
use agv_models::plan::{plan, Options, Plan, Vehicle};
use agv_models::trajectory::{Lap, Profile, TurnTest};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

/// `agvsim plan`.
#[derive(Debug, Clone, clap::Args)]
pub struct PlanOptions {
    /// test4, lap, or a path TOML file (segments or waypoints).
    #[arg(value_name = "test4|lap|FILE.toml")]
    pub path: String,
    #[command(flatten)]
    pub model: ModelOptions,
    #[command(flatten)]
    pub load: LoadCase,
    /// Motor speed limit [rad/s] at the motor side; 0: none.
    #[arg(long, default_value_t = 0.0, value_name = "RAD/S")]
    pub speed_max: f64,
    /// Largest grid step along the path [m].
    #[arg(long, default_value_t = 0.01, value_name = "M")]
    pub ds: f64,
    /// Output directory.
    #[arg(long, default_value = "out", value_name = "DIR")]
    pub out: PathBuf,
}

/// The columns of `plan.csv`.
pub const COLUMNS: &[&str] = &[
    "s",
    "t",
    "v",
    "v_dot",
    "omega",
    "omega_dot",
    "x",
    "y",
    "psi",
    "kappa",
    "v_limit",
    "theta_dot_L",
    "theta_dot_R",
    "omega_mL",
    "omega_mR",
    "tau_L",
    "tau_R",
    "tau_mL",
    "tau_mR",
    "f_c1x",
    "f_c1y",
    "f_c1z",
    "f_c2x",
    "f_c2y",
    "f_c2z",
    "f_t3z",
    "use_L",
    "use_R",
    "castor_front",
    "ratio",
    "active",
];

/// The path of `spec`, and the thesis profile's time in motion for it
/// (its duration less the rests at both ends).
fn load_path(spec: &str) -> Result<(Path, Option<f64>), String> {
    match spec {
        "test4" => {
            Ok((Path::test4(), Some(Profile::test4().duration() - 2.0 * TurnTest::TEST4.t_rest)))
        }
        "lap" => Ok((Path::lap(), Some(Profile::lap().duration() - 2.0 * Lap::default().t_rest))),
        file if file.ends_with(".toml") || std::path::Path::new(file).is_file() => {
            let text =
                std::fs::read_to_string(file).map_err(|e| format!("path file {file}: {e}"))?;
            Ok((Path::from_toml(&text, file)?, None))
        }
        other => Err(format!("unknown path '{other}': expected test4, lap or a path .toml file")),
    }
}

/// One row of `plan.csv` but the last column (the active limit's name).
fn row(sample: &agv_models::plan::Sample, vehicle: &Vehicle) -> Vec<f64> {
    let m = &vehicle.model;
    let sol = &sample.solution;
    let f = &sol.forces;
    let th = [(sample.v - m.b1 * sample.omega) / m.R, (sample.v + m.b1 * sample.omega) / m.R];
    let p = sample.pose;
    vec![
        sample.s,
        sample.t,
        sample.v,
        sample.v_dot,
        sample.omega,
        sample.omega_dot,
        p.x,
        p.y,
        p.psi,
        sample.kappa,
        sample.v_limit,
        th[0],
        th[1],
        m.n * th[0],
        m.n * th[1],
        sol.tau_L,
        sol.tau_R,
        sol.tau_mL,
        sol.tau_mR,
        f.f_c1[0],
        f.f_c1[1],
        f.f_c1[2],
        f.f_c2[0],
        f.f_c2[1],
        f.f_c2[2],
        f.f_t3z,
        sol.use_L,
        sol.use_R,
        if sol.castor_front { 1.0 } else { 0.0 },
        sample.ratio,
    ]
}

/// `agvsim plan`: see the module doc.
pub fn run(o: &PlanOptions) -> Result<(), String> {
    let (path, thesis) = load_path(&o.path)?;
    let robot = load_robot(&o.model.robot)?;
    let model = o.model.model(&robot, o.load.mu)?;
    check("--speed-max", o.speed_max, o.speed_max >= 0.0, ">= 0")?;
    check("--ds", o.ds, o.ds > 0.0, "> 0")?;
    let mut vehicle = Vehicle::new(model, o.load.slope()?, o.load.cart()?);
    vehicle.speed_max = o.speed_max;
    let began = Instant::now();
    let plan = plan(&path, &vehicle, &Options { ds: o.ds })?;
    let elapsed = began.elapsed().as_secs_f64();

    std::fs::create_dir_all(&o.out).map_err(|e| format!("{}: {e}", o.out.display()))?;
    let rows: Vec<Vec<f64>> = plan.samples.iter().map(|s| row(s, &vehicle)).collect();
    let mut csv = COLUMNS.join(",") + "\n";
    for (r, sample) in rows.iter().zip(&plan.samples) {
        let numbers: Vec<String> = r.iter().map(|v| v.to_string()).collect();
        let _ = writeln!(csv, "{},{}", numbers.join(","), sample.active.name());
    }
    let csv_file = o.out.join("plan.csv");
    std::fs::write(&csv_file, csv).map_err(|e| format!("{}: {e}", csv_file.display()))?;

    let stretches = plan.stretches();
    let peak = plan.samples.iter().fold(0.0f64, |m, s| m.max(s.v));
    let mut text = format!(
        "robot {}: {}\npath {}: {:.3} m, {} grid points (ds <= {} m); planned in {:.1} ms ({} repetitions)\n\
         traversal time {:.3} s, peak speed {:.3} m/s\n",
        o.model.robot,
        hitch_line(&robot),
        o.path,
        path.length(),
        plan.samples.len(),
        o.ds,
        elapsed * 1e3,
        plan.iterations,
        plan.time,
        peak,
    );
    if let Some(thesis) = thesis {
        let _ = writeln!(
            text,
            "the thesis's profile drives this path in {thesis:.3} s (without its rests): the plan takes {:.1} % of it",
            100.0 * plan.time / thesis
        );
    }
    let _ = writeln!(text, "active limit by stretch ({} stretches):", stretches.len());
    for (a, b, c) in stretches.iter().take(12) {
        let _ = writeln!(text, "  s {a:8.3} .. {b:8.3} m  {}", c.name());
    }
    if stretches.len() > 12 {
        let _ = writeln!(text, "  ... {} more in plan.csv", stretches.len() - 12);
    }
    let _ = writeln!(text, "results in {}", o.out.display());
    print!("{text}");

    let summary = serde_json::json!({
        "path": o.path,
        "length_m": path.length(),
        "time_s": plan.time,
        "thesis_time_s": thesis,
        "peak_speed_m_s": peak,
        "samples": plan.samples.len(),
        "ds_m": o.ds,
        "repetitions": plan.iterations,
        "stretches": stretches.iter().map(|(a, b, c)| serde_json::json!({"from_m": a, "to_m": b, "limit": c.name()})).collect::<Vec<_>>(),
    });
    let summary_file = o.out.join("summary.json");
    let json = serde_json::to_string_pretty(&summary).map_err(|e| e.to_string())?;
    std::fs::write(&summary_file, json).map_err(|e| format!("{}: {e}", summary_file.display()))?;

    let mut files = plots(&o.out, &plan, &rows, 1.0 - vehicle.model.margin)?;
    files.extend(["plan.csv".to_owned(), "summary.json".to_owned()]);
    crate::report::command_page(&o.out, &format!("agvsim plan {}", o.path), &text, &files)
}

/// The three plots; their file names.
fn plots(
    dir: &std::path::Path,
    plan: &Plan,
    rows: &[Vec<f64>],
    use_limit: f64,
) -> Result<Vec<String>, String> {
    let col = |name: &str| COLUMNS.iter().position(|c| *c == name).expect("a column of plan.csv");
    let peak = plan.samples.iter().fold(0.0f64, |m, s| m.max(s.v));
    // The limit curve is the bounding box (100 m/s) where nothing binds at
    // a point alone (straights): clipped for the plot.
    let clip = 1.5 * peak;
    let limit: Vec<(f64, f64)> = plan.samples.iter().map(|s| (s.s, s.v_limit.min(clip))).collect();
    let speed = vec![
        Series::from_rows("planned speed v", rows, col("s"), col("v")),
        Series::line(
            format!("limit curve (the largest safe v at each s, clipped at {clip:.2})"),
            limit,
        ),
    ];
    let (t0, t1) = (0.0, plan.time);
    let uses = vec![
        Series::from_rows("use_L left wheel", rows, col("t"), col("use_L")),
        Series::from_rows("use_R right wheel", rows, col("t"), col("use_R")),
        Series::from_rows("largest use of any limit (1: at it)", rows, col("t"), col("ratio")),
        Series::line(format!("1 - margin = {use_limit}"), vec![(t0, use_limit), (t1, use_limit)]),
    ];
    // The path in four speed bands, each a line with gaps elsewhere.
    let bands = 4;
    let path: Vec<Series> = (0..bands)
        .map(|k| {
            let (lo, hi) = (peak * k as f64 / bands as f64, peak * (k + 1) as f64 / bands as f64);
            let points = plan
                .samples
                .iter()
                .map(|s| {
                    let inside = s.v >= lo && (s.v < hi || k + 1 == bands);
                    if inside {
                        (s.pose.x, s.pose.y)
                    } else {
                        (f64::NAN, f64::NAN)
                    }
                })
                .collect();
            Series::line(format!("v in [{lo:.2}, {hi:.2}] m/s"), points)
        })
        .collect();
    let charts = [
        ("speed.svg", "arc length s [m]", "speed [m/s]", &speed),
        ("use.svg", "time [s]", "use [1]", &uses),
        ("path_speed.svg", "x [m]", "y [m]", &path),
    ];
    for (file, x_label, y_label, series) in charts {
        let title = crate::plot::humanised(std::path::Path::new(file));
        let chart = Chart::new(&title, x_label, y_label, series);
        let chart = if file == "path_speed.svg" { chart.equal_scale() } else { chart };
        plot::draw_chart(&dir.join(file), &chart)?;
    }
    Ok(charts.iter().map(|c| c.0.to_owned()).collect())
}
