//! `agvsim envelope`: the safe acceleration and speed limits of
//! [`agv_models::envelope`] for every load case (cart mass, slope, `mu`)
//! and heading of the command line, into `envelope.csv`, a table, and one
//! SVG of the safe region per load case. The CSV has the turning limits
//! left and right; the table the smaller of the two.
// The clap help texts (doc comments) give units in brackets, like [kg].
#![allow(rustdoc::broken_intra_doc_links)]
use crate::options::{hitch_line, load_robot, CartGeometry, ModelOptions};
use crate::plot::{self, Chart, Series};
use agv_models::envelope::{
    boundary, limits, Boundary, Limit, Limits, Orientation, Problem, Status, CAP,
};
use agv_models::environment::Slope;
use agv_models::robot::Robot;
use agvsim_engine::observer::write_number;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// `agvsim envelope`.
#[derive(Debug, Clone, clap::Args)]
pub struct EnvelopeOptions {
    #[command(flatten)]
    pub model: ModelOptions,
    /// Cart masses [kg]; 0: no cart.
    #[arg(long, value_delimiter = ',', default_value = "0,100,300", value_name = "KG,..")]
    pub cart_mass: Vec<f64>,
    #[command(flatten)]
    pub cart: CartGeometry,
    /// Slope inclinations [deg].
    #[arg(long, value_delimiter = ',', default_value = "0,3,6", value_name = "DEG,..")]
    pub slope_deg: Vec<f64>,
    /// Static friction coefficients wheel-floor (eq. 4.3).
    #[arg(long, value_delimiter = ',', default_value = "0.4,0.6,0.8", value_name = "MU,..")]
    pub mu: Vec<f64>,
    /// Cruise speed [m/s] of the limits at cruise and of the safe region.
    #[arg(long, default_value_t = 1.0, value_name = "M/S")]
    pub cruise: f64,
    /// Turn radius [m] of the turning-speed limit.
    #[arg(long, default_value_t = 1.0, value_name = "M")]
    pub radius: f64,
    /// Bisection tolerance, in the limit's unit.
    #[arg(long, default_value_t = 1e-4)]
    pub tolerance: f64,
    /// Rays of the safe region in the (longitudinal, lateral) acceleration plane.
    #[arg(long, default_value_t = 72)]
    pub directions: usize,
    /// Output directory.
    #[arg(long, default_value = "out", value_name = "DIR")]
    pub out: PathBuf,
}

/// One row of the envelope.
struct Row {
    cart_mass: f64,
    slope_deg: f64,
    mu: f64,
    orientation: Orientation,
    limits: Limits,
}

impl Row {
    fn safe_at_rest(&self) -> bool {
        self.limits.accel_rest.status != Status::UnsafeAtZero
    }

    fn safe_at_cruise(&self) -> bool {
        self.limits.braking.status != Status::UnsafeAtZero
    }

    fn notes(&self) -> String {
        let l = &self.limits;
        let mut notes = Vec::new();
        if !self.safe_at_rest() {
            notes.push("unsafe at rest".to_owned());
        }
        if !self.safe_at_cruise() {
            notes.push("unsafe at cruise".to_owned());
        }
        let named = [
            ("accel_from_rest", l.accel_rest),
            ("accel_at_cruise", l.accel_cruise),
            ("braking", l.braking),
            ("yaw_accel_left", l.yaw_accel[0]),
            ("yaw_accel_right", l.yaw_accel[1]),
            ("lateral_accel_left", l.lateral_accel[0]),
            ("lateral_accel_right", l.lateral_accel[1]),
            ("turn_speed_left", l.turn_speed[0]),
            ("turn_speed_right", l.turn_speed[1]),
        ];
        for (name, limit) in named {
            if limit.status == Status::Capped {
                notes.push(format!("{name} capped at {CAP}"));
            }
        }
        notes.join("; ")
    }
}

fn check_list(
    flag: &str,
    values: &[f64],
    ok: impl Fn(f64) -> bool,
    rule: &str,
) -> Result<(), String> {
    if values.is_empty() {
        return Err(format!("{flag}: give at least one value"));
    }
    match values.iter().find(|v| !(v.is_finite() && ok(**v))) {
        Some(v) => Err(format!("{flag} values must be finite and {rule}, got {v}")),
        None => Ok(()),
    }
}

/// `agvsim envelope`: see the module doc.
pub fn run(o: &EnvelopeOptions) -> Result<(), String> {
    let began = Instant::now();
    check_list("--cart-mass", &o.cart_mass, |m| m >= 0.0, ">= 0")?;
    check_list("--slope-deg", &o.slope_deg, |s| (0.0..90.0).contains(&s), "in [0, 90)")?;
    check_list("--mu", &o.mu, |mu| mu > 0.0, "> 0")?;
    check_list("--cruise", &[o.cruise], |v| v > 0.0, "> 0")?;
    check_list("--radius", &[o.radius], |r| r > 0.0, "> 0")?;
    check_list("--tolerance", &[o.tolerance], |t| t > 0.0, "> 0")?;
    if o.directions < 3 {
        return Err(format!("--directions must be at least 3, got {}", o.directions));
    }
    let robot = load_robot(&o.model.robot)?;

    let mut rows = Vec::new();
    let mut regions = Vec::new();
    let mut solves = 0;
    for &cart_mass in &o.cart_mass {
        let cart = (cart_mass > 0.0).then(|| o.cart.cart(cart_mass)).transpose()?;
        for &slope_deg in &o.slope_deg {
            for &mu in &o.mu {
                let model = o.model.model(&robot, mu)?;
                let slope = Slope { angle: slope_deg.to_radians(), fall_direction: 0.0 };
                let mut region = Vec::new();
                for orientation in Orientation::ALL {
                    let psi = orientation.heading_deg().to_radians();
                    let problem = Problem::new(model, slope, psi, cart);
                    let limits = limits(&problem, o.cruise, o.radius, o.tolerance);
                    region.push((
                        orientation,
                        boundary(&problem, o.cruise, o.tolerance, o.directions),
                    ));
                    solves += problem.solves();
                    rows.push(Row { cart_mass, slope_deg, mu, orientation, limits });
                }
                regions.push(((cart_mass, slope_deg, mu), region));
            }
        }
    }
    let searched = began.elapsed();

    std::fs::create_dir_all(&o.out).map_err(|e| format!("{}: {e}", o.out.display()))?;
    write_csv(&o.out.join("envelope.csv"), &rows, o.tolerance)?;
    let mut files = Vec::new();
    for ((cart_mass, slope_deg, mu), region) in &regions {
        let file = format!("envelope_cart{cart_mass}kg_slope{slope_deg}deg_mu{mu}.svg");
        let title =
            format!("Safe accelerations: cart {cart_mass} kg, slope {slope_deg} deg, mu {mu}");
        draw_region(&o.out.join(&file), &title, region, o.cruise)?;
        files.push(file);
    }
    let mut text = table(o, &robot_label(&o.model, &robot), &rows);
    let _ = writeln!(
        text,
        "{} load cases x 3 headings, {solves} solves: searched in {:.1} ms, {:.1} ms in all; \
         envelope.csv and {} SVGs (envelope_cart*_slope*_mu*.svg) in {}",
        regions.len(),
        searched.as_secs_f64() * 1e3,
        began.elapsed().as_secs_f64() * 1e3,
        files.len(),
        o.out.display()
    );
    print!("{text}");
    files.push("envelope.csv".to_owned());
    crate::report::command_page(&o.out, "agvsim envelope", &text, &files)
}

fn robot_label(m: &ModelOptions, robot: &Robot) -> String {
    let drive = match robot.transmission.coaxial_drive {
        false => "angular drive (rotors along x)",
        true => "coaxial drive (rotors on the axles)",
    };
    let mut label =
        format!("robot {} with the {drive} ({}), margin {}", m.robot, hitch_line(robot), m.margin);
    if m.tau_m_max > 0.0 {
        label += &format!(", |tau_m| <= {} N m", m.tau_m_max);
    }
    if m.bearing_friction {
        label += ", bearing friction";
    }
    label
}

/// The CSV header of `envelope.csv`.
pub const CSV_COLUMNS: &[&str] = &[
    "cart_mass",
    "slope_deg",
    "mu",
    "orientation",
    "heading_from_fall_deg",
    "safe_at_rest",
    "safe_at_cruise",
    "accel_from_rest",
    "accel_at_cruise",
    "braking_decel",
    "yaw_accel",
    "lateral_accel",
    "turn_speed",
    "yaw_accel_left",
    "yaw_accel_right",
    "lateral_accel_left",
    "lateral_accel_right",
    "turn_speed_left",
    "turn_speed_right",
    "tolerance",
    "notes",
];

fn write_csv(path: &Path, rows: &[Row], tolerance: f64) -> Result<(), String> {
    let fail = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
    let mut csv = csv::Writer::from_path(path).map_err(|e| fail(&e))?;
    csv.write_record(CSV_COLUMNS).map_err(|e| fail(&e))?;
    let number = |v: f64| {
        let mut s = String::new();
        write_number(&mut s, v);
        s
    };
    let flag = |b: bool| if b { "1" } else { "0" }.to_owned();
    for r in rows {
        let l = &r.limits;
        let mut record = vec![
            number(r.cart_mass),
            number(r.slope_deg),
            number(r.mu),
            r.orientation.name().to_owned(),
            number(r.orientation.heading_deg()),
            flag(r.safe_at_rest()),
            flag(r.safe_at_cruise()),
        ];
        let both = |pair: [Limit; 2]| pair[0].min(pair[1]).value;
        record.extend(
            [
                l.accel_rest.value,
                l.accel_cruise.value,
                l.braking.value,
                both(l.yaw_accel),
                both(l.lateral_accel),
                both(l.turn_speed),
                l.yaw_accel[0].value,
                l.yaw_accel[1].value,
                l.lateral_accel[0].value,
                l.lateral_accel[1].value,
                l.turn_speed[0].value,
                l.turn_speed[1].value,
                tolerance,
            ]
            .map(number),
        );
        record.push(r.notes());
        csv.write_record(&record).map_err(|e| fail(&e))?;
    }
    csv.flush().map_err(|e| fail(&e))
}

/// The table of limits `agvsim envelope` prints (and its report holds).
fn table(o: &EnvelopeOptions, robot: &str, rows: &[Row]) -> String {
    let g = &o.cart;
    let mut text = String::new();
    let _ = writeln!(
        text,
        "safe envelope: {robot}; cruise {} m/s, turn radius {} m; cart mass centre {} m ahead, \
         {} m left of the hitch, I_Lzz {} kg m^2",
        o.cruise, o.radius, g.cart_x, g.cart_y, g.cart_inertia
    );
    let _ = writeln!(
        text,
        "limits by bisection on the exact inverse model to {} (in each limit's unit); turns: the \
         smaller of left and right; 0* unsafe even at zero, >={CAP} capped",
        o.tolerance
    );
    let header = [
        "cart", "slope", "mu", "heading", "a_rest", "a_cruise", "braking", "yaw_acc", "a_lat",
        "v_turn",
    ];
    let units = ["kg", "deg", "", "", "m/s^2", "m/s^2", "m/s^2", "rad/s^2", "m/s^2", "m/s"];
    let line = |text: &mut String, cells: &[String]| {
        let _ = writeln!(
            text,
            "{:>6} {:>5} {:>4}  {:<8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8}",
            cells[0],
            cells[1],
            cells[2],
            cells[3],
            cells[4],
            cells[5],
            cells[6],
            cells[7],
            cells[8],
            cells[9]
        );
    };
    line(&mut text, &header.map(str::to_owned));
    line(&mut text, &units.map(str::to_owned));
    for (i, r) in rows.iter().enumerate() {
        if i > 0 && r.orientation == Orientation::ALL[0] {
            text.push('\n');
        }
        let l = &r.limits;
        line(
            &mut text,
            &[
                r.cart_mass.to_string(),
                r.slope_deg.to_string(),
                r.mu.to_string(),
                r.orientation.name().to_owned(),
                show(l.accel_rest),
                show(l.accel_cruise),
                show(l.braking),
                show(l.yaw_accel[0].min(l.yaw_accel[1])),
                show(l.lateral_accel[0].min(l.lateral_accel[1])),
                show(l.turn_speed[0].min(l.turn_speed[1])),
            ],
        );
    }
    text
}

/// A limit for the table: `0*` unsafe at zero, `>=100` capped.
fn show(limit: Limit) -> String {
    match limit.status {
        Status::Found => format!("{:.4}", limit.value),
        Status::UnsafeAtZero => "0*".into(),
        Status::Capped => format!(">={CAP}"),
    }
}

/// The safe region of one load case: one closed polygon per heading.
fn draw_region(
    path: &Path,
    title: &str,
    region: &[(Orientation, Boundary)],
    cruise: f64,
) -> Result<(), String> {
    let series: Vec<Series> = region
        .iter()
        .map(|(orientation, points)| match points {
            Some(points) => Series::line(orientation.name(), points.clone()),
            None => Series::line(
                format!("{} (unsafe at {cruise} m/s cruise)", orientation.name()),
                Vec::new(),
            ),
        })
        .collect();
    let x_label = format!("longitudinal acceleration v_dot [m/s^2] at v = {cruise} m/s");
    plot::draw_chart(
        path,
        &Chart::new(title, &x_label, "lateral acceleration v omega [m/s^2]", &series).equal_scale(),
    )
}
