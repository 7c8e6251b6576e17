//! `agvsim inverse`: the inverse dynamics of [`agv_models::inverse`] along
//! a reference profile (thesis ch. 5): the 23 joint and contact forces,
//! the wheel and motor torques, the friction-circle use and the safety
//! verdict at every sample, into `inverse.csv` and five SVG plots.
// The clap help texts (doc comments) give units in brackets, like [kg].
#![allow(rustdoc::broken_intra_doc_links)]
use crate::options::{check, hitch_line, load_profile, load_robot, LoadCase, ModelOptions};
use crate::plot::{self, Chart, Series};
use agv_models::environment::Tow;
use agv_models::inverse::Solution;
use agv_models::kinematics::{Motion, Pose};
use agvsim_engine::observer::{CsvWriter, Observer};
use std::path::{Path, PathBuf};

/// `agvsim inverse`.
#[derive(Debug, Clone, clap::Args)]
pub struct InverseOptions {
    /// test2, test3, test4, test6a..test6d, test7, lap, jerk-limited, or a
    /// profile TOML file.
    #[arg(long, value_name = "NAME|FILE.toml")]
    pub profile: String,
    #[command(flatten)]
    pub model: ModelOptions,
    #[command(flatten)]
    pub load: LoadCase,
    /// Sample interval [s]; the last sample is at the profile's end.
    #[arg(long, default_value_t = 0.01, value_name = "S")]
    pub dt: f64,
    /// Output directory.
    #[arg(long, default_value = "out", value_name = "DIR")]
    pub out: PathBuf,
}

/// The columns of `inverse.csv` after `time`.
pub const COLUMNS: &[&str] = &[
    "x",
    "y",
    "psi",
    "v",
    "v_dot",
    "omega",
    "omega_dot",
    // The 23 unknowns of eq. 4.24.
    "f_c1x",
    "f_c1y",
    "f_c1z",
    "f_c2x",
    "f_c2y",
    "f_c2z",
    "f_t1x",
    "f_t1y",
    "f_t1z",
    "tau_t1x",
    "tau_t1y",
    "tau_t1z",
    "f_t2x",
    "f_t2y",
    "f_t2z",
    "tau_t2x",
    "tau_t2y",
    "tau_t2z",
    "f_t3z",
    "f_tmx",
    "f_tmy",
    "f_tmz",
    "tau_tmz",
    // What they mean.
    "tau_L",
    "tau_R",
    "tau_mL",
    "tau_mR",
    "use_L",
    "use_R",
    "castor_front",
    "safe",
    // The cart's load on the robot at the hitch (eq. 4.26).
    "f_tLx",
    "f_tLy",
    "tau_tLz",
];

/// One row of `inverse.csv` after `time`, in the order of [`COLUMNS`].
fn row(pose: &Pose, m: &Motion, s: &Solution, tow: &Tow) -> Vec<f64> {
    let f = &s.forces;
    let flag = |b: bool| if b { 1.0 } else { 0.0 };
    let mut row = Vec::with_capacity(COLUMNS.len());
    row.extend([pose.x, pose.y, pose.psi, m.v, m.v_dot, m.omega, m.omega_dot]);
    for v in [&f.f_c1, &f.f_c2, &f.f_t1, &f.tau_t1, &f.f_t2, &f.tau_t2] {
        row.extend_from_slice(v);
    }
    row.push(f.f_t3z);
    row.extend_from_slice(&f.f_tm);
    row.push(f.tau_tmz);
    row.extend([s.tau_L, s.tau_R, s.tau_mL, s.tau_mR, s.use_L, s.use_R]);
    row.extend([flag(s.castor_front), flag(s.safe)]);
    row.extend([tow.f_tLx, tow.f_tLy, tow.tau_tLz]);
    debug_assert_eq!(row.len(), COLUMNS.len());
    row
}

/// `0, dt, 2 dt, ...` (from an integer counter), ending exactly at `duration`.
pub fn sample_times(duration: f64, dt: f64) -> Result<Vec<f64>, String> {
    check("--dt", dt, dt > 0.0, "> 0")?;
    let count = duration / dt;
    if count > 1e7 {
        return Err(format!("--dt {dt} s gives {count:.0} samples over {duration} s: at most 1e7"));
    }
    let mut times = Vec::with_capacity(count as usize + 2);
    for k in 0u64.. {
        let t = k as f64 * dt;
        if t >= duration - 1e-9 * dt {
            times.push(duration);
            break;
        }
        times.push(t);
    }
    Ok(times)
}

/// The extreme of one quantity over the run: value, time and which part.
#[derive(Debug, Clone, Copy)]
struct Extreme {
    value: f64,
    time: f64,
    which: &'static str,
}

impl Extreme {
    fn new(value: f64) -> Self {
        Self { value, time: f64::NAN, which: "" }
    }

    fn max(&mut self, value: f64, time: f64, which: &'static str) {
        if value > self.value {
            *self = Self { value, time, which };
        }
    }

    fn min(&mut self, value: f64, time: f64, which: &'static str) {
        if value < self.value {
            *self = Self { value, time, which };
        }
    }
}

/// `agvsim inverse`: see the module doc.
pub fn run(o: &InverseOptions) -> Result<(), String> {
    let profile = load_profile(&o.profile)?;
    let robot = load_robot(&o.model.robot)?;
    let model = o.model.model(&robot, o.load.mu)?;
    let (cart, slope) = (o.load.cart()?, o.load.slope()?);
    let duration = profile.duration();
    let times = sample_times(duration, o.dt)?;

    std::fs::create_dir_all(&o.out).map_err(|e| format!("{}: {e}", o.out.display()))?;
    let csv = o.out.join("inverse.csv");
    let names: Vec<String> = COLUMNS.iter().map(|&c| c.to_owned()).collect();
    let mut writer = CsvWriter::create(&csv, &names, &[])?;
    let mut rows = Vec::with_capacity(times.len());
    let mut left_use = Extreme::new(f64::NEG_INFINITY);
    let mut right_use = Extreme::new(f64::NEG_INFINITY);
    let mut normal = Extreme::new(f64::INFINITY);
    let mut torque = Extreme::new(f64::NEG_INFINITY);
    let mut first_unsafe = None;
    for &t in &times {
        let pose = profile.pose(t);
        let motion = profile.motion(t);
        let (s, tow) = model.solve_towing(&motion, &slope, pose.psi, cart.as_ref());
        let values = row(&pose, &motion, &s, &tow);
        writer.row(t, &values, &[])?;
        rows.push(std::iter::once(t).chain(values).collect());
        left_use.max(s.use_L, t, "left");
        right_use.max(s.use_R, t, "right");
        normal.min(s.forces.f_c1[2], t, "left wheel");
        normal.min(s.forces.f_c2[2], t, "right wheel");
        torque.max(s.tau_mL.abs(), t, "left motor");
        torque.max(s.tau_mR.abs(), t, "right motor");
        if !s.safe && first_unsafe.is_none() {
            first_unsafe = Some(t);
        }
    }
    writer.flush()?;
    let mut files = plot(&o.out, &rows, 1.0 - model.margin)?;

    let verdict = match first_unsafe {
        None => "safe at every sample".to_owned(),
        Some(t) => format!("UNSAFE from t = {t:.3} s"),
    };
    let text = format!(
        "robot {}: {}\n{}: {duration:.3} s, {} samples; worst friction use left {:.4} at {:.3} s, right {:.4} at \
         {:.3} s (limit {}); min normal force {:.2} N ({}) at {:.3} s; peak |tau_m| {:.4} N m ({}) \
         at {:.3} s; {verdict}; results in {}\n",
        o.model.robot,
        hitch_line(&robot),
        o.profile,
        times.len(),
        left_use.value,
        left_use.time,
        right_use.value,
        right_use.time,
        1.0 - model.margin,
        normal.value,
        normal.which,
        normal.time,
        torque.value,
        torque.which,
        torque.time,
        o.out.display()
    );
    print!("{text}");
    files.push("inverse.csv".to_owned());
    crate::report::command_page(
        &o.out,
        &format!("agvsim inverse --profile {}", o.profile),
        &text,
        &files,
    )
}

/// The five plots of `agvsim inverse` from the rows of `inverse.csv`; their
/// file names.
fn plot(dir: &Path, rows: &[Vec<f64>], use_limit: f64) -> Result<Vec<String>, String> {
    let column = |name: &str| {
        1 + COLUMNS.iter().position(|c| *c == name).expect("the plots name columns of inverse.csv")
    };
    let against_time = |names: &[(&str, &str)]| -> Vec<Series> {
        names
            .iter()
            .map(|(c, label)| Series::from_rows(format!("{c} {label}"), rows, 0, column(c)))
            .collect()
    };
    let mut friction = against_time(&[("use_L", "left wheel"), ("use_R", "right wheel")]);
    let (t0, t1) = (rows.first().map_or(0.0, |r| r[0]), rows.last().map_or(0.0, |r| r[0]));
    friction.push(Series::line(
        format!("1 - margin = {use_limit}"),
        vec![(t0, use_limit), (t1, use_limit)],
    ));
    let time = "time [s]";
    let charts = [
        (
            "normal_forces.svg",
            time,
            "normal force [N]",
            against_time(&[("f_c1z", "left wheel"), ("f_c2z", "right wheel"), ("f_t3z", "castor")]),
        ),
        (
            "traction_forces.svg",
            time,
            "contact force [N]",
            against_time(&[
                ("f_c1x", "left, longitudinal"),
                ("f_c2x", "right, longitudinal"),
                ("f_c1y", "each wheel, lateral"),
            ]),
        ),
        (
            "torques.svg",
            time,
            "wheel torque [N m]",
            against_time(&[("tau_L", "left wheel"), ("tau_R", "right wheel")]),
        ),
        ("friction_use.svg", time, "friction-circle use [1]", friction),
        (
            "path.svg",
            "x [m]",
            "y [m]",
            vec![Series::from_rows("nominal path", rows, column("x"), column("y"))],
        ),
    ];
    for (file, x_label, y_label, series) in &charts {
        let title = crate::plot::humanised(std::path::Path::new(file));
        let chart = Chart::new(&title, x_label, y_label, series);
        let chart = if *file == "path.svg" { chart.paths() } else { chart };
        plot::draw_chart(&dir.join(file), &chart)?;
    }
    Ok(charts.iter().map(|c| c.0.to_owned()).collect())
}
