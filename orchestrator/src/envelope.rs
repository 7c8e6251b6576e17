//! `agvsim envelope`: the safe acceleration and speed limits of the robot
//! alone, with a towed cart and on slopes (thesis ch. 8.1), found on the
//! exact inverse model ([`InverseModel::solve`]'s `safe`: both wheels
//! loaded, both inside the friction circle by the margin, both motors
//! within their limit).
//!
//! Every limit is the largest `r >= 0` along a ray of motions that is
//! still safe, found by bisection: `[0, hi]` with `hi` doubled from 1 until
//! unsafe (at most [`CAP`]), then halved until the bracket is no wider
//! than the tolerance; the safe end is reported, so a solve at the limit
//! is safe and one a tolerance above it is not. Along each ray the unsafe
//! motions form one half-line (the friction use is a convex function over
//! a concave normal force for the straight rays), so the bracket holds the
//! only crossing.
//!
//! The rays, for each load case (cart mass, slope, `mu`) and heading on the
//! slope (uphill, downhill, across with the fall to the robot's right):
//! - forward acceleration from rest (`v = 0, v_dot = r`) and at cruise
//!   (`v = cruise`), braking from cruise (`v_dot = -r`);
//! - yaw acceleration from rest (`omega_dot = +-r`);
//! - lateral acceleration `v omega = +-r` in a steady turn at cruise;
//! - speed on a turn of the given radius (`v = r, omega = +-r/R`).
//!
//! The turning limits are searched both ways (left and right) and the
//! smaller is the limit; the CSV has both.
// The clap help texts (doc comments) give units in brackets, like [kg].
#![allow(rustdoc::broken_intra_doc_links)]
use crate::inverse_run::{load_robot, CartGeometry, ModelOptions};
use crate::output::{self, Chart, Series};
use crate::recorder::write_number;
use agv_models::cart::Cart;
use agv_models::inverse::{InverseModel, Slope, Tow};
use agv_models::robot::Hitch;
use agv_models::trajectory::Motion;
use std::cell::Cell;
use std::f64::consts::TAU;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The largest limit searched [m/s^2, rad/s^2 or m/s].
pub const CAP: f64 = 100.0;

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

/// How a search ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Bisected to the tolerance.
    Found,
    /// Unsafe even at `r = 0`: the limit is reported as 0.
    UnsafeAtZero,
    /// Still safe at [`CAP`]: the limit is reported as the cap.
    Capped,
}

/// A limit and how it was found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    pub value: f64,
    pub status: Status,
}

impl Limit {
    /// The smaller of two (left and right).
    fn min(self, other: Self) -> Self {
        if other.value < self.value {
            other
        } else {
            self
        }
    }

    /// For the table: `0*` unsafe at zero, `>=100` capped.
    fn show(&self) -> String {
        match self.status {
            Status::Found => format!("{:.4}", self.value),
            Status::UnsafeAtZero => "0*".into(),
            Status::Capped => format!(">={CAP}"),
        }
    }
}

/// The largest `r` in `[0, cap]` with `safe(r)`, to `tolerance` (see the
/// module doc).
pub fn bisect(mut safe: impl FnMut(f64) -> bool, tolerance: f64, cap: f64) -> Limit {
    if !safe(0.0) {
        return Limit { value: 0.0, status: Status::UnsafeAtZero };
    }
    let (mut lo, mut hi) = (0.0, 1.0f64.min(cap));
    while safe(hi) {
        if hi >= cap {
            return Limit { value: cap, status: Status::Capped };
        }
        lo = hi;
        hi = (2.0 * hi).min(cap);
    }
    while hi - lo > tolerance {
        let mid = 0.5 * (lo + hi);
        if safe(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Limit { value: lo, status: Status::Found }
}

/// The robot's heading on the slope.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Orientation {
    Uphill,
    Downhill,
    Across,
}

impl Orientation {
    pub const ALL: [Self; 3] = [Self::Uphill, Self::Downhill, Self::Across];

    pub fn name(self) -> &'static str {
        match self {
            Self::Uphill => "uphill",
            Self::Downhill => "downhill",
            Self::Across => "across",
        }
    }

    /// Heading relative to the fall direction [deg]: across has the fall
    /// to the robot's right.
    pub fn heading_deg(self) -> f64 {
        match self {
            Self::Uphill => 180.0,
            Self::Downhill => 0.0,
            Self::Across => 90.0,
        }
    }
}

/// One load case at one heading: what a safety query needs.
pub struct Problem {
    pub model: InverseModel,
    /// Gravity in the robot frame.
    pub g: [f64; 3],
    pub cart: Option<Cart>,
    pub hitch: Hitch,
    solves: Cell<u64>,
}

impl Problem {
    pub fn new(model: InverseModel, g: [f64; 3], cart: Option<Cart>, hitch: Hitch) -> Self {
        Self { model, g, cart, hitch, solves: Cell::new(0) }
    }

    /// Whether `m` is safe (with the cart's tow, if any).
    pub fn safe(&self, m: Motion) -> bool {
        self.solves.set(self.solves.get() + 1);
        let tow = self.cart.map_or(Tow::default(), |c| c.tow(&m, self.g, &self.hitch));
        self.model.solve(&m, self.g, &tow).safe
    }
}

/// The limits of one load case and heading; turning limits left and right.
#[derive(Debug, Clone, Copy)]
pub struct Limits {
    pub accel_rest: Limit,
    pub accel_cruise: Limit,
    pub braking: Limit,
    pub yaw_accel: [Limit; 2],
    pub lateral_accel: [Limit; 2],
    pub turn_speed: [Limit; 2],
}

/// Searches every limit of the module doc.
pub fn limits(p: &Problem, cruise: f64, radius: f64, tolerance: f64) -> Limits {
    let m = |v, v_dot, omega, omega_dot| Motion { v, v_dot, omega, omega_dot };
    let find = |ray: &dyn Fn(f64) -> Motion| bisect(|r| p.safe(ray(r)), tolerance, CAP);
    let sides = |ray: &dyn Fn(f64, f64) -> Motion| [1.0, -1.0].map(|side| find(&|r| ray(r, side)));
    Limits {
        accel_rest: find(&|r| m(0.0, r, 0.0, 0.0)),
        accel_cruise: find(&|r| m(cruise, r, 0.0, 0.0)),
        braking: find(&|r| m(cruise, -r, 0.0, 0.0)),
        yaw_accel: sides(&|r, side| m(0.0, 0.0, 0.0, side * r)),
        lateral_accel: sides(&|r, side| m(cruise, 0.0, side * r / cruise, 0.0)),
        turn_speed: sides(&|r, side| m(r, 0.0, side * r / radius, 0.0)),
    }
}

/// A closed boundary polygon, or `None` where the origin is unsafe.
pub type Boundary = Option<Vec<(f64, f64)>>;

/// The boundary of the safe region at `v = cruise` in the plane of the
/// longitudinal acceleration `v_dot` and the lateral acceleration `v omega`,
/// along `directions` rays from the origin; `None` when the origin (steady
/// cruise) is unsafe. The polygon is closed (first point repeated).
pub fn boundary(p: &Problem, cruise: f64, tolerance: f64, directions: usize) -> Boundary {
    let mut points = Vec::with_capacity(directions + 1);
    for k in 0..directions {
        let (s, c) = (TAU * k as f64 / directions as f64).sin_cos();
        let ray =
            |r: f64| Motion { v: cruise, v_dot: r * c, omega: r * s / cruise, omega_dot: 0.0 };
        let limit = bisect(|r| p.safe(ray(r)), tolerance, CAP);
        if limit.status == Status::UnsafeAtZero {
            return None;
        }
        points.push((limit.value * c, limit.value * s));
    }
    points.push(points[0]);
    Some(points)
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
                    let g = slope.gravity(robot.g, orientation.heading_deg().to_radians());
                    let problem = Problem::new(model, g, cart, robot.hitch);
                    let limits = limits(&problem, o.cruise, o.radius, o.tolerance);
                    region.push((
                        orientation,
                        boundary(&problem, o.cruise, o.tolerance, o.directions),
                    ));
                    solves += problem.solves.get();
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
        draw_region(&o.out.join(&file), region, o.cruise)?;
        files.push(file);
    }
    print_table(o, &robot_label(&o.model), &rows);
    println!(
        "{} load cases x 3 headings, {solves} solves: searched in {:.1} ms, {:.1} ms in all; \
         envelope.csv and {} SVGs (envelope_cart*_slope*_mu*.svg) in {}",
        regions.len(),
        searched.as_secs_f64() * 1e3,
        began.elapsed().as_secs_f64() * 1e3,
        files.len(),
        o.out.display()
    );
    Ok(())
}

fn robot_label(m: &ModelOptions) -> String {
    let mut label = format!("robot {}, margin {}", m.robot, m.margin);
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

fn print_table(o: &EnvelopeOptions, robot: &str, rows: &[Row]) {
    let g = &o.cart;
    println!(
        "safe envelope: {robot}; cruise {} m/s, turn radius {} m; cart mass centre {} m ahead, \
         {} m left of the hitch, I_Lzz {} kg m^2",
        o.cruise, o.radius, g.cart_x, g.cart_y, g.cart_inertia
    );
    println!(
        "limits by bisection on the exact inverse model to {} (in each limit's unit); turns: the \
         smaller of left and right; 0* unsafe even at zero, >={CAP} capped",
        o.tolerance
    );
    let header = [
        "cart", "slope", "mu", "heading", "a_rest", "a_cruise", "braking", "yaw_acc", "a_lat",
        "v_turn",
    ];
    let units = ["kg", "deg", "", "", "m/s^2", "m/s^2", "m/s^2", "rad/s^2", "m/s^2", "m/s"];
    let line = |cells: &[String]| {
        println!(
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
        )
    };
    line(&header.map(str::to_owned));
    line(&units.map(str::to_owned));
    for (i, r) in rows.iter().enumerate() {
        if i > 0 && r.orientation == Orientation::ALL[0] {
            println!();
        }
        let l = &r.limits;
        line(&[
            r.cart_mass.to_string(),
            r.slope_deg.to_string(),
            r.mu.to_string(),
            r.orientation.name().to_owned(),
            l.accel_rest.show(),
            l.accel_cruise.show(),
            l.braking.show(),
            l.yaw_accel[0].min(l.yaw_accel[1]).show(),
            l.lateral_accel[0].min(l.lateral_accel[1]).show(),
            l.turn_speed[0].min(l.turn_speed[1]).show(),
        ]);
    }
}

/// The safe region of one load case: one closed polygon per heading.
fn draw_region(path: &Path, region: &[(Orientation, Boundary)], cruise: f64) -> Result<(), String> {
    let series: Vec<Series> = region
        .iter()
        .map(|(orientation, points)| match points {
            Some(points) => Series { name: orientation.name().to_owned(), points: points.clone() },
            None => Series {
                name: format!("{} (unsafe at {cruise} m/s cruise)", orientation.name()),
                points: Vec::new(),
            },
        })
        .collect();
    let x_label = format!("longitudinal acceleration v_dot [m/s^2] at v = {cruise} m/s");
    output::draw_chart(
        path,
        &Chart {
            x_label: &x_label,
            y_label: "lateral acceleration v omega [m/s^2]",
            series: &series,
            equal_scale: true,
        },
    )
}
