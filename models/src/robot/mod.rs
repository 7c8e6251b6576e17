//! The robot's parameter sets: one struct per physical part, grouped in [`Robot`]
//! (thesis ch. 3.4 tables 3.5–3.11, ch. 4 and Appendix A tables A.5–A.6; the
//! prototype of ch. 6.2, table 6.3 and eq. 6.7–6.9).
//!
//! # Parts
//!
//! The Newton–Euler model (table A.3) splits the robot into four rigid parts:
//! the robot base, the two driving wheels and the upper volume (everything the
//! base carries: bearing structure, battery, motors, reducers, PLC, scanners).
//! The four castors (two front, two rear) are merged into one front and one
//! rear castor on the longitudinal axis; only one of them touches the ground at
//! a time (ch. 4.1 item 2). The castors take no part in the mass balance of the
//! Newton–Euler model (their 2 × 0.2 kg are the difference between the Adams
//! and the mathematical model in test 1), but the forward multibody model has
//! them.
//!
//! # Frames (table A.1, A.4)
//!
//! ```text
//! R_a  logic centre: midpoint of the driving-wheel axle, at axle height
//!      h_a = R above the ground; x forward, y along the axle to the left
//!      wheel, z up.
//! R_b  base mass centre, at t_b^a = [d, 0, −h_b] in R_a.
//! R_m  upper-volume mass centre, at t_m^b = [x_m, y_m, z_m] in R_b.
//! R_1  left wheel centre at [0, +b1, 0] in R_a;  R_2  right wheel at [0, −b1, 0].
//! R_3  castor joint, at x = −L1 from the base mass centre (see below).
//! R_L  tow point (rod tip): x_L, y_L from R_b (A.4's t_L^b), but z_L above
//!      the ground, not above R_b, unless hitch.z_L_from_base says it is
//!      A.4's (see [`Hitch::z_L`], [`Hitch::z_L_above_ground`]).
//! ```
//!
//! "Forward" is +x: table 3.10's mass centre `x_m0 = +1.23 cm` is "in the
//! front", and test 1 finds the front castor loaded. "Left" is +y: the left
//! wheel is at `+b1` (eq. 4.8, A.4) and `y_m0 = −0.73 cm` is "to the right".
//!
//! ## Castor sign convention
//!
//! Table A.3's pitch balance of the base contains `+L1 f_t3z`. The moment of a
//! vertical force `f_t3z` applied at `x_3` from the base mass centre is
//! `−x_3 f_t3z`, so `x_3 = −L1`: a positive `L1` puts the castor behind the
//! axle. This agrees with ch. 4.4: "If L1 = 22.75 cm the robot has the castor
//! wheel in the back, while if L1 = −22.75 cm the castor is in the front."
//! (A.4's `t_3^b = [L, 0, h_3]` has the opposite sign and no value for `h_3`;
//! A.3 and the text agree, so A.3 wins.) [`Castor::L1`] is the distance
//! `0.2275 m` (table A.6); [`Castor::L1_signed`] gives A.3's signed `L1` of
//! the rear (`+L1`) or front (`−L1`) sub-model, [`Castor::x`] the position.
//!
//! ## Heights
//!
//! Table A.3 uses `z_m` as the height of the upper-volume mass centre above
//! the base mass centre (it is the arm of `f_tmy` in the base's roll balance),
//! and ch. 6.2 gives the prototype's `[x_m, y_m, z_m]` "with respect to the
//! robot base mass centre". The design value `z_m = 12.29 cm` comes from eq. 3.8
//! with table 3.9's positions, which are given in `R_a`, i.e. from the axle
//! height, `h_b = 5.3 cm` higher. The thesis uses the number for both; this
//! module keeps it and uses it as A.3 does.
//!
//!
//! # Two sets
//!
//! [`Robot::design`] (= `Default`) is the robot of the CAD design (tables
//! 3.5–3.11, A.5, A.6, 3.10); [`Robot::prototype`] the built prototype (table
//! 6.3, eq. 6.7–6.9): another upper volume and the refined gearbox friction of
//! eq. 6.9, everything else as designed. Both load from and save to TOML
//! ([`Robot::from_toml`], [`Robot::to_toml`]); a partial file changes only the
//! keys it names.
//!
//! # One description for every unit
//!
//! The workspace's `robots/design.toml` and `robots/prototype.toml` are the
//! two sets as files, every quantity with its unit and source; the tests
//! check that they read back as [`Robot::design`] and [`Robot::prototype`]
//! and hold every quantity. [`QUANTITIES`] names each quantity by its path
//! in the file (`transmission.left.f_visc`), and the FMU units use those
//! names for their parameters, so a robot file binds to all of them by name.
//! The code keeps the thesis's values with their tables (and unit
//! conversions, as table 3.11's), the files the SI numbers users edit.
//!
//! The parts are in `parts/`, the upper volume from its components in
//! `mass.rs`, the TOML file format in `file.rs`, the named quantities in
//! `quantities.rs`.

// Thesis symbols (R, M_m, I_mzz, J_mot, …) keep their capitals.
#![allow(non_snake_case)]

mod file;
mod mass;
mod parts;
mod quantities;

use serde::{Deserialize, Serialize};

pub use crate::contact::{Contact, VerticalFriction};
use crate::motor::MotorParameters;
pub use mass::{
    design_components, mass, mass_centre, prototype_battery_I_zz, prototype_components,
    vertical_inertia, Component,
};
pub use parts::{
    Base, BearingFriction, Castor, CastorSide, DrivingWheel, FrictionLine, Hitch, Supply,
    Transmission, UpperVolume, Wheel,
};
pub use quantities::{quantity, switch, Quantity, Switch, QUANTITIES, SWITCHES};

/// Gravitational acceleration `g` [m/s²] (test 1 reproduces with 9.81).
pub const G: f64 = 9.81;

/// The robot's full parameter set: every part, the drive train, the friction
/// and contact data, and gravity.
///
/// `Default` is [`Robot::design`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Robot {
    /// Magnitude of the gravitational acceleration `g` [m/s²]. Its direction in
    /// the robot frame (A.3's `g1, g2, g3`, inclined ground, ch. 4.1 item 6)
    /// belongs to the load case, not to the robot.
    pub g: f64,
    /// Each of the two driving wheels.
    pub driving_wheel: DrivingWheel,
    /// Each of the two merged castors.
    pub castor: Castor,
    /// The robot base.
    pub base: Base,
    /// The upper volume.
    pub upper_volume: UpperVolume,
    /// The tow point.
    pub hitch: Hitch,
    /// Both transmission lines.
    pub transmission: Transmission,
    /// Wheel-bearing friction of the design model (eq. 4.4–4.5).
    pub bearing: BearingFriction,
    /// Vertical friction torque at the driving wheels' contacts (tests 5a-5b).
    pub vertical_friction: VerticalFriction,
    /// Driving wheel–ground contact (table 3.11).
    pub wheel_contact: Contact,
    /// Castor–ground contact (table 3.11).
    pub castor_contact: Contact,
    /// Each of the two driving motors' electrical data (table 7.1).
    pub motor: MotorParameters,
    /// The drive's supply.
    pub supply: Supply,
}

impl Default for Robot {
    fn default() -> Self {
        Self::design()
    }
}

impl Robot {
    /// The designed robot: tables 3.5–3.11, A.5, A.6, 3.10 (with DESIGN §8's
    /// corrections); drive train friction eq. 6.5 (both lines), the measured
    /// average of the motors and gearboxes the design uses.
    pub fn design() -> Self {
        Self {
            g: G,
            driving_wheel: DrivingWheel::default(),
            castor: Castor::default(),
            base: Base::default(),
            upper_volume: UpperVolume::default(),
            hitch: Hitch::default(),
            transmission: Transmission::default(),
            bearing: BearingFriction::default(),
            vertical_friction: VerticalFriction::default(),
            wheel_contact: Contact::driving_wheel(),
            castor_contact: Contact::castor(),
            motor: MotorParameters::default(),
            supply: Supply::default(),
        }
    }

    /// The prototype (ch. 6.2–6.3): the upper volume of table 6.3 with the
    /// built `I_mzz` ([`UpperVolume::prototype`]) and the per-wheel friction of
    /// eq. 6.9 ([`Transmission::prototype`]); the text reports no other change.
    pub fn prototype() -> Self {
        Self {
            upper_volume: UpperVolume::prototype(),
            transmission: Transmission::prototype(),
            ..Self::design()
        }
    }

    /// This robot with its castors as table A.3 has them: massless (`m_c`
    /// and the castor inertias 0), touching the ground under their swivels
    /// (`b_c = 0`), level with the driving wheels (`lift = 0`). Both models
    /// then leave the castors' mass and geometry out: for the design robot,
    /// the thesis's mathematical model of ch. 5 test 1 (65.2 kg against
    /// Adams's 65.6 kg).
    pub fn with_point_castors(mut self) -> Self {
        let c = &mut self.castor;
        (c.m_c, c.I_cxx, c.I_cyy, c.I_czz, c.b_c, c.lift) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        self
    }

    /// Checks every part; the error names the first bad field by its path,
    /// e.g. `driving_wheel.R must be finite and > 0, got 0`.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("g", self.g)?;
        within("driving_wheel", self.driving_wheel.validate())?;
        within("castor", self.castor.validate())?;
        within("base", self.base.validate())?;
        within("upper_volume", self.upper_volume.validate())?;
        within("hitch", self.hitch.validate())?;
        within("transmission", self.transmission.validate())?;
        within("bearing", self.bearing.validate())?;
        within("vertical_friction", self.vertical_friction.validate())?;
        within("wheel_contact", self.wheel_contact.validate())?;
        within("castor_contact", self.castor_contact.validate())?;
        within("motor", self.motor.validate())?;
        within("supply", self.supply.validate())
    }

    /// Total mass `M = M_m + m_b + 2 m_w` \[kg\] of the robot without cart and
    /// castors: the four parts of table A.3 (ch. 4.2; test 1: 65.2 kg,
    /// against Adams's 65.6 kg with the castors, [`Self::M_with_castors`]).
    pub fn M(&self) -> f64 {
        self.upper_volume.M_m + self.base.m_b + 2.0 * self.driving_wheel.m_w
    }

    /// Mass \[kg\] with the two merged castors: the Adams model's total (test 1).
    pub fn M_with_castors(&self) -> f64 {
        self.M() + 2.0 * self.castor.m_c
    }

    /// Mass centre \[m\] of the four parts of [`Self::M`] in `R_a` (eq. 4.8 and
    /// A.4: base at `[d, 0, −h_b]`, upper volume at `[d + x_m, y_m, z_m −
    /// h_b]`, wheels at `[0, ±b1, 0]`).
    pub fn mass_centre(&self) -> [f64; 3] {
        let (b, m) = (&self.base, &self.upper_volume);
        let M = self.M();
        [
            (b.m_b * b.d + m.M_m * (b.d + m.x_m)) / M,
            m.M_m * m.y_m / M,
            (-b.m_b * b.h_b + m.M_m * (m.z_m - b.h_b)) / M,
        ]
    }

    /// Vertical inertia `J` [kg·m²] of the four parts of [`Self::M`] about the
    /// vertical axis through the logic centre (parallel-axis theorem):
    ///
    /// ```text
    /// J = I_mzz + M_m ((d + x_m)² + y_m²) + I_bzz + m_b d² + 2 (I_wxx + m_w b1²)
    /// ```
    ///
    /// This is the complete robot's; ch. 7 uses the upper volume's `I_mzz`
    /// alone (see [`crate::joint_inertia`]).
    pub fn J(&self) -> f64 {
        let (b, m, w) = (&self.base, &self.upper_volume, &self.driving_wheel);
        let x = b.d + m.x_m;
        m.I_mzz
            + m.M_m * (x * x + m.y_m * m.y_m)
            + b.I_bzz
            + b.m_b * b.d * b.d
            + 2.0 * (w.I_wxx + w.m_w * w.b1 * w.b1)
    }

    /// Vertical inertia [kg·m²] of the same four parts about the vertical axis
    /// through their mass centre: `J − M (x² + y²)`, the `J` of eq. 7.1.
    pub fn J_mass_centre(&self) -> f64 {
        let [x, y, _] = self.mass_centre();
        self.J() - self.M() * (x * x + y * y)
    }

    /// Gear ratio `n` \[1\] (eq. 4.17).
    pub fn n(&self) -> f64 {
        self.transmission.n
    }

    /// The wheel's axial inertia `I_wyy = J_w` [kg·m²] (table 3.5, ch. 4.3).
    pub fn I_wyy(&self) -> f64 {
        self.transmission.inertia.J_w
    }

    /// Total inertia of a transmission line at the wheel `J_tot = I_wyy + n²
    /// (J_mot + J_rid)` [kg·m²] (eq. 4.18; the bracket of A.3's wheel-spin
    /// equations).
    pub fn J_tot(&self) -> f64 {
        self.transmission.inertia.J_tot(self.n())
    }
}

/// Prefixes an error with the path of the part it comes from.
fn within(part: &str, result: Result<(), String>) -> Result<(), String> {
    result.map_err(|e| format!("{part}.{e}"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gearbox::TransmissionFriction;
    use crate::testing::assert_close;

    #[test]
    fn design_set_has_the_appendix_values() {
        let r = Robot::design();
        assert_eq!(r, Robot::default());
        let w = r.driving_wheel;
        assert_eq!((w.R, w.m_w, w.b1, w.I_wxx), (0.1, 0.8, 0.25, 0.0022));
        assert_eq!(r.I_wyy(), 0.004);
        assert_eq!((r.base.m_b, r.base.d, r.base.h_b), (5.72, 0.0, 0.053));
        assert_eq!((r.castor.L1, r.hitch.z_L, r.g), (0.2275, 0.4, 9.81));
        assert_eq!(r.n(), 25.0);
        let i = r.transmission.inertia;
        assert_eq!((i.J_mot, i.J_rid), (1.890e-4, 1.387e-4));
        assert_eq!(r.vertical_friction.c, 0.009);
        // Table A.5 rounds the base's vertical inertia of table 3.7.
        assert_eq!(format!("{:.3}", r.base.I_bzz), "0.338");
        assert_eq!(r.validate(), Ok(()));
    }

    #[test]
    fn static_balance_reproduces_test_1() {
        // Robot at rest on the front castor (A.3 with L1 = −0.2275 m).
        let r = Robot::design();
        let (b, m, w) = (r.base, r.upper_volume, r.driving_wheel);
        let x_3 = r.castor.x(CastorSide::Front);
        assert!(x_3 > 0.0, "the front castor is ahead of the axle");
        let weight = r.M() * r.g;
        // Moments about the axle and about the longitudinal axis.
        let f_3 = r.g * (b.m_b * b.d + m.M_m * (b.d + m.x_m)) / x_3;
        let f_1_minus_f_2 = r.g * m.M_m * m.y_m / w.b1;
        let f_1 = (weight - f_3 + f_1_minus_f_2) / 2.0;
        let f_2 = (weight - f_3 - f_1_minus_f_2) / 2.0;
        // DESIGN §8: 296.26 / 312.84 / 30.71 N, total 639.81 N.
        assert_eq!(format!("{f_1:.2}"), "296.26");
        assert_eq!(format!("{f_2:.2}"), "312.84");
        assert_eq!(format!("{f_3:.2}"), "30.71");
        assert_eq!(format!("{weight:.2}"), "639.81");
    }

    #[test]
    fn derived_masses_and_inertias() {
        let r = Robot::design();
        assert_close(r.M(), 65.22, 1e-12);
        // Test 1 text: 65.2 kg in the model, 65.6 kg in Adams (castors).
        assert_eq!(format!("{:.1}", r.M()), "65.2");
        assert_eq!(format!("{:.1}", r.M_with_castors()), "65.6");
        let expected_J = 3.78
            + 57.9 * (0.0123f64.powi(2) + 0.0073f64.powi(2))
            + 0.3382
            + 2.0 * (0.0022 + 0.8 * 0.0625);
        assert_close(r.J(), expected_J, 1e-12);
        let [x, y, _] = r.mass_centre();
        assert_close(x, 57.9 * 0.0123 / 65.22, 1e-15);
        assert_close(y, -57.9 * 0.0073 / 65.22, 1e-15);
        assert!(r.J_mass_centre() < r.J());
        assert_close(r.J() - r.J_mass_centre(), r.M() * (x * x + y * y), 1e-12);
        // Eq. 4.18 at n = 25.
        assert_close(r.J_tot(), 0.2088125, 1e-12);
    }

    #[test]
    fn prototype_set_changes_only_upper_volume_and_friction() {
        let p = Robot::prototype();
        assert_eq!(p.validate(), Ok(()));
        assert_eq!(p.transmission.friction(Wheel::Left), TransmissionFriction::EQ6_9_LEFT);
        assert_eq!(p.transmission.friction(Wheel::Right), TransmissionFriction::EQ6_9_RIGHT);
        assert_eq!(p.n(), 25.0);
        let back_to_design = Robot {
            upper_volume: UpperVolume::default(),
            transmission: Transmission::default(),
            ..p
        };
        assert_eq!(back_to_design, Robot::design());
        assert_close(p.M(), 62.22 + 5.72 + 1.6, 1e-12);
    }

    #[test]
    fn validate_names_the_field_path_and_value() {
        let check = |edit: fn(&mut Robot), prefix: &str, value: &str| {
            let mut r = Robot::design();
            edit(&mut r);
            let err = r.validate().unwrap_err();
            assert!(err.starts_with(prefix) && err.contains(value), "{err}");
        };
        check(|r| r.driving_wheel.R = 0.0, "driving_wheel.R ", "got 0");
        check(|r| r.base.m_b = -1.0, "base.m_b ", "-1");
        check(|r| r.upper_volume.x_m = f64::NAN, "upper_volume.x_m ", "NaN");
        check(|r| r.upper_volume.I_mzz = f64::INFINITY, "upper_volume.I_mzz ", "inf");
        check(|r| r.castor.L1 = -0.2275, "castor.L1 ", "-0.2275");
        check(|r| r.hitch.z_L = f64::NAN, "hitch.z_L ", "NaN");
        check(|r| r.g = 0.0, "g ", "0");
        check(|r| r.transmission.n = 0.0, "transmission.n ", "0");
        check(|r| r.transmission.omega_t = 0.0, "transmission.omega_t ", "0");
        check(|r| r.transmission.right.f_visc = -1.0, "transmission.right.f_visc ", "-1");
        check(|r| r.motor.L_a = 0.0, "motor.L_a ", "0");
        check(|r| r.supply.V_max = f64::NAN, "supply.V_max ", "NaN");
        check(|r| r.transmission.inertia.J_w = 0.0, "transmission.inertia.J_w ", "0");
        check(|r| r.bearing.v_sp = 0.0, "bearing.v_sp ", "0");
        check(|r| r.vertical_friction.c = -0.009, "vertical_friction.c ", "-0.009");
        check(|r| r.wheel_contact.v_d = 0.01, "wheel_contact.v_d ", "v_s = 0.01");
        check(|r| r.castor_contact.k = 0.0, "castor_contact.k ", "0");
    }
}
