//! What the domain commands (`inverse`, `envelope`, `design`) share from
//! the command line: the robot set, the profile, the cart and the safety
//! settings of the inverse model; and `--open`, which every command that
//! writes a report.html has.
// The clap help texts (doc comments) give units in brackets, like [kg].
#![allow(rustdoc::broken_intra_doc_links)]
use agv_models::cart::Cart;
use agv_models::environment::Slope;
use agv_models::inverse::InverseModel;
use agv_models::robot::Robot;
use agv_models::trajectory::Profile;
use std::path::Path;

/// `--open`, flattened into each command that writes a report.html.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct OpenReport {
    /// Open the report.html written into --out in the browser (a browser
    /// that cannot be started is a warning: the files are all written).
    #[arg(long)]
    pub open: bool,
}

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

/// `Ok` when `value` is finite and `ok`; otherwise an error naming the flag
/// and its `rule`.
pub fn check(flag: &str, value: f64, ok: bool, rule: &str) -> Result<(), String> {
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
    #[arg(long, default_value_t = 0.0, value_name = "NM", visible_alias = "tau-max")]
    pub tau_m_max: f64,
    /// Resolve the wheel-bearing friction of eq. 4.4-4.5 in the solve (off
    /// by default: the Gearbox unit carries the transmission losses).
    #[arg(long)]
    pub bearing_friction: bool,
}

/// The robot's hitch height for a report, with the convention it is
/// measured in (`hitch.z_L_from_base`).
pub fn hitch_line(robot: &Robot) -> String {
    format!("hitch {}", robot.hitch.describe_z_L(robot.driving_wheel.R, robot.base.h_b))
}

impl ModelOptions {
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

/// One load case of the inverse model (`inverse`, `plan`): the floor's
/// grip, a towed cart and the slope.
#[derive(Debug, Clone, Copy, clap::Args)]
pub struct LoadCase {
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
}

impl LoadCase {
    /// The cart, if `--cart-mass` is given; its other options need it.
    pub fn cart(&self) -> Result<Option<Cart>, String> {
        match self.cart_mass {
            Some(mass) => self.cart.cart(mass).map(Some),
            None if !self.cart.is_default() => {
                Err("--cart-inertia, --cart-x, --cart-y and --cart-c-rr need --cart-mass".into())
            }
            None => Ok(None),
        }
    }

    /// The ground of `--slope-deg` and `--slope-direction-deg`.
    pub fn slope(&self) -> Result<Slope, String> {
        slope(self.slope_deg, self.slope_direction_deg)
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
    /// Rolling resistance coefficient of the cart's castors [1] (0: the
    /// thesis's frictionless castors).
    #[arg(long, default_value_t = 0.0, value_name = "C", allow_negative_numbers = true)]
    pub cart_c_rr: f64,
}

impl CartGeometry {
    /// The cart of mass `mass` [kg], checked.
    pub fn cart(&self, mass: f64) -> Result<Cart, String> {
        let cart = Cart {
            m_L: mass,
            I_Lzz: self.cart_inertia,
            x_mL: self.cart_x,
            y_mL: self.cart_y,
            c_rr: self.cart_c_rr,
            ..Cart::NONE
        };
        cart.validate().map_err(|e| {
            let flag = |field: &str| match field {
                "cart.m_L" => "--cart-mass",
                "cart.I_Lzz" => "--cart-inertia",
                "cart.x_mL" => "--cart-x",
                "cart.y_mL" => "--cart-y",
                "cart.c_rr" => "--cart-c-rr",
                _ => "the cart's defaults",
            };
            let field = e.split_whitespace().next().unwrap_or_default();
            format!("{} ({field}){}", flag(field), &e[field.len()..])
        })?;
        Ok(cart)
    }

    pub fn is_default(&self) -> bool {
        self.cart_inertia == 0.0
            && self.cart_x == 0.0
            && self.cart_y == 0.0
            && self.cart_c_rr == 0.0
    }
}

/// The slope of the ground from the command line, in degrees.
pub fn slope(angle_deg: f64, fall_direction_deg: f64) -> Result<Slope, String> {
    check("--slope-deg", angle_deg, (0.0..90.0).contains(&angle_deg), "in [0, 90)")?;
    check("--slope-direction-deg", fall_direction_deg, true, "")?;
    Ok(Slope { angle: angle_deg.to_radians(), fall_direction: fall_direction_deg.to_radians() })
}
