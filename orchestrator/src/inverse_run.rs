//! `agvsim inverse`: the inverse dynamics of [`agv_models::inverse`] along
//! a reference profile (thesis ch. 5): the 23 joint and contact forces,
//! the wheel and motor torques, the friction-circle use and the safety
//! verdict at every sample, into `inverse.csv` and five SVG plots.
//!
//! Also the pieces the domain commands share: the robot set, the profile,
//! the cart and the safety settings from the command line.
// The clap help texts (doc comments) give units in brackets, like [kg].
#![allow(rustdoc::broken_intra_doc_links)]
use crate::output::{self, Chart, Series};
use crate::recorder::Recorder;
use agv_models::cart::Cart;
use agv_models::inverse::{InverseModel, Slope, Solution, Tow};
use agv_models::kinematics::Pose;
use agv_models::robot::Robot;
use agv_models::trajectory::{Motion, Profile};
use std::path::{Path, PathBuf};

/// A constructor of a named profile.
pub type NamedProfile = (&'static str, fn() -> Profile);

/// The profiles known by name.
pub const PROFILES: &[NamedProfile] = &[
    ("test2", Profile::test2),
    ("test3", Profile::test3),
    ("test4", Profile::test4),
    ("test6a", Profile::test6a),
    ("test6b", Profile::test6b),
    ("test6c", Profile::test6c),
    ("test6d", Profile::test6d),
    ("test7", Profile::test7),
    ("lap", Profile::lap),
    ("jerk-limited", Profile::jerk_limited),
];

/// A profile by name ([`PROFILES`]) or from a profile TOML file
/// ([`Profile::from_toml`]); the error names the profile or the file.
pub fn load_profile(spec: &str) -> Result<Profile, String> {
    if let Some((_, make)) = PROFILES.iter().find(|(name, _)| *name == spec) {
        return Ok(make());
    }
    if is_file_spec(spec) {
        let text =
            std::fs::read_to_string(spec).map_err(|e| format!("profile file {spec}: {e}"))?;
        return Profile::from_toml(&text).map_err(|e| format!("profile file {spec}: {e}"));
    }
    let names: Vec<&str> = PROFILES.iter().map(|(name, _)| *name).collect();
    Err(format!("unknown profile '{spec}': expected {} or a profile .toml file", names.join(", ")))
}

/// The robot set `design`, `prototype`, or a robot TOML file whose keys
/// replace the design robot's ([`Robot::from_toml`]); the error names the
/// set or the file.
pub fn load_robot(spec: &str) -> Result<Robot, String> {
    match spec {
        "design" => Ok(Robot::design()),
        "prototype" => Ok(Robot::prototype()),
        _ if is_file_spec(spec) => {
            let text =
                std::fs::read_to_string(spec).map_err(|e| format!("robot file {spec}: {e}"))?;
            Robot::from_toml(&text).map_err(|e| format!("robot file {spec}: {e}"))
        }
        _ => {
            Err(format!("unknown robot '{spec}': expected design, prototype or a robot .toml file"))
        }
    }
}

fn is_file_spec(spec: &str) -> bool {
    spec.ends_with(".toml") || Path::new(spec).is_file()
}

fn check(flag: &str, value: f64, ok: bool, rule: &str) -> Result<(), String> {
    if ok && value.is_finite() {
        Ok(())
    } else {
        Err(format!("{flag} must be finite and {rule}, got {value}"))
    }
}

/// The robot and the safety check of the inverse model (ch. 4.1 (a)).
#[derive(Debug, Clone, clap::Args)]
pub struct ModelOptions {
    /// design, prototype, or a robot TOML file (keys it leaves out keep the
    /// design robot's values).
    #[arg(long, default_value = "design", value_name = "design|prototype|FILE.toml")]
    pub robot: String,
    /// Margin kept below the friction circle: safe while the use is at most
    /// 1 - margin.
    #[arg(long, default_value_t = 0.1)]
    pub margin: f64,
    /// Motor torque limit [N m] of the safety check; 0: none.
    #[arg(long, default_value_t = 0.0, value_name = "NM")]
    pub tau_m_max: f64,
    /// Resolve the wheel-bearing friction of eq. 4.4-4.5 in the solve (off
    /// by default: the Gearbox unit carries the transmission losses).
    #[arg(long)]
    pub bearing_friction: bool,
}

impl ModelOptions {
    /// The robot and its inverse model with friction coefficient `mu`.
    pub fn build(&self, mu: f64) -> Result<(Robot, InverseModel), String> {
        let robot = load_robot(&self.robot)?;
        let model = self.model(&robot, mu)?;
        Ok((robot, model))
    }

    /// The inverse model of `robot` with these settings and friction
    /// coefficient `mu`.
    pub fn model(&self, robot: &Robot, mu: f64) -> Result<InverseModel, String> {
        check("--mu", mu, mu > 0.0, "> 0")?;
        check("--margin", self.margin, (0.0..1.0).contains(&self.margin), "in [0, 1)")?;
        check("--tau-m-max", self.tau_m_max, self.tau_m_max >= 0.0, ">= 0")?;
        let mut model = InverseModel::new(robot);
        model.mu_s = mu;
        model.margin = self.margin;
        model.tau_m_max = self.tau_m_max;
        if self.bearing_friction {
            model.bearing = Some(robot.bearing);
        }
        Ok(model)
    }
}

/// The towed cart's inertia and mass centre (its mass is given apart).
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct CartGeometry {
    /// Cart's vertical inertia about its mass centre [kg m^2].
    #[arg(long, default_value_t = 0.0, value_name = "KGM2")]
    pub cart_inertia: f64,
    /// Cart's mass centre ahead of the hitch [m] (negative: behind).
    #[arg(long, default_value_t = 0.0, value_name = "M", allow_negative_numbers = true)]
    pub cart_x: f64,
    /// Cart's mass centre left of the hitch [m].
    #[arg(long, default_value_t = 0.0, value_name = "M", allow_negative_numbers = true)]
    pub cart_y: f64,
}

impl CartGeometry {
    /// The cart of mass `mass` [kg], checked.
    pub fn cart(&self, mass: f64) -> Result<Cart, String> {
        let cart =
            Cart { m_L: mass, I_Lzz: self.cart_inertia, x_mL: self.cart_x, y_mL: self.cart_y };
        cart.validate().map_err(|e| {
            let flag = |field: &str| match field {
                "cart.m_L" => "--cart-mass",
                "cart.I_Lzz" => "--cart-inertia",
                "cart.x_mL" => "--cart-x",
                _ => "--cart-y",
            };
            let field = e.split_whitespace().next().unwrap_or_default();
            format!("{} ({field}){}", flag(field), &e[field.len()..])
        })?;
        Ok(cart)
    }

    fn is_default(&self) -> bool {
        self.cart_inertia == 0.0 && self.cart_x == 0.0 && self.cart_y == 0.0
    }
}

/// The slope of the ground from the command line, in degrees.
pub fn slope(angle_deg: f64, fall_direction_deg: f64) -> Result<Slope, String> {
    check("--slope-deg", angle_deg, (0.0..90.0).contains(&angle_deg), "in [0, 90)")?;
    check("--slope-direction-deg", fall_direction_deg, true, "")?;
    Ok(Slope { angle: angle_deg.to_radians(), fall_direction: fall_direction_deg.to_radians() })
}

/// `agvsim inverse`.
#[derive(Debug, Clone, clap::Args)]
pub struct InverseOptions {
    /// test2, test3, test4, test6a..test6d, test7, lap, jerk-limited, or a
    /// profile TOML file.
    #[arg(long, value_name = "NAME|FILE.toml")]
    pub profile: String,
    #[command(flatten)]
    pub model: ModelOptions,
    /// Static friction coefficient wheel-floor (eq. 4.3).
    #[arg(long, default_value_t = 0.6)]
    pub mu: f64,
    /// Mass of a towed cart [kg]; without it, no cart.
    #[arg(long, value_name = "KG")]
    pub cart_mass: Option<f64>,
    #[command(flatten)]
    pub cart: CartGeometry,
    /// Inclination of the ground [deg].
    #[arg(long, default_value_t = 0.0, value_name = "DEG")]
    pub slope_deg: f64,
    /// World heading the ground falls toward [deg] (0: world x).
    #[arg(long, default_value_t = 0.0, value_name = "DEG", allow_negative_numbers = true)]
    pub slope_direction_deg: f64,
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
    let (robot, model) = o.model.build(o.mu)?;
    let cart = match o.cart_mass {
        Some(mass) => Some(o.cart.cart(mass)?),
        None if !o.cart.is_default() => {
            return Err("--cart-inertia, --cart-x and --cart-y need --cart-mass".into())
        }
        None => None,
    };
    let slope = slope(o.slope_deg, o.slope_direction_deg)?;
    let duration = profile.duration();
    let times = sample_times(duration, o.dt)?;

    std::fs::create_dir_all(&o.out).map_err(|e| format!("{}: {e}", o.out.display()))?;
    let csv = o.out.join("inverse.csv");
    let names: Vec<String> = COLUMNS.iter().map(|&c| c.to_owned()).collect();
    let mut recorder = Recorder::create(&csv, &names, true)?;
    let mut left_use = Extreme::new(f64::NEG_INFINITY);
    let mut right_use = Extreme::new(f64::NEG_INFINITY);
    let mut normal = Extreme::new(f64::INFINITY);
    let mut torque = Extreme::new(f64::NEG_INFINITY);
    let mut first_unsafe = None;
    for &t in &times {
        let pose = profile.pose(t);
        let motion = profile.motion(t);
        let g = slope.gravity(robot.g, pose.psi);
        let tow = cart.map_or(Tow::default(), |c| c.tow(&motion, g, &robot.hitch));
        let s = model.solve(&motion, g, &tow);
        recorder.row(t, &row(&pose, &motion, &s, &tow))?;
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
    let rows = recorder.finish()?;
    plot(&o.out, &rows, 1.0 - model.margin)?;

    let verdict = match first_unsafe {
        None => "safe at every sample".to_owned(),
        Some(t) => format!("UNSAFE from t = {t:.3} s"),
    };
    println!(
        "{}: {duration:.3} s, {} samples; worst friction use left {:.4} at {:.3} s, right {:.4} at \
         {:.3} s (limit {}); min normal force {:.2} N ({}) at {:.3} s; peak |tau_m| {:.4} N m ({}) \
         at {:.3} s; {verdict}; results in {}",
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
    Ok(())
}

/// The five plots of `agvsim inverse` from the rows of `inverse.csv`.
fn plot(dir: &Path, rows: &[Vec<f64>], use_limit: f64) -> Result<(), String> {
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
    friction.push(Series {
        name: format!("1 - margin = {use_limit}"),
        points: vec![(t0, use_limit), (t1, use_limit)],
    });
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
        let chart = Chart { x_label, y_label, series, equal_scale: *file == "path.svg" };
        output::draw_chart(&dir.join(file), &chart)?;
    }
    Ok(())
}
