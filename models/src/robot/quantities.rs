//! Every quantity of a [`Robot`] by name: the rows of the robot description.
//!
//! A quantity's name is its path in the robot file (`robots/*.toml`):
//! `transmission.n` is the key `n` of the table `[transmission]`. The units
//! use the same names for their parameters (FMI structured names), so one
//! robot file binds by name to every unit that has the quantity, and a
//! system whose units disagree on a quantity can be found by name. The
//! tests check the table against the file form both ways: every number the
//! file holds is a row, and every row reads and writes that number.
//!
//! Units are the FMI unit names of the `fmi2` crate's unit table. A contact
//! stiffness `k` has the unit N/m^e, which depends on its exponent, so it
//! carries none.

// Thesis symbols (R, M_m, I_mzz, J_mot, …) keep their capitals.
#![allow(non_snake_case)]

use super::Robot;

/// One quantity of the robot description.
#[derive(Debug, Clone, Copy)]
pub struct Quantity {
    /// Path in the robot file and FMU parameter name, e.g. `driving_wheel.R`.
    pub name: &'static str,
    /// FMI unit name; empty for a number without one.
    pub unit: &'static str,
    /// Symbol, meaning and source (thesis table or equation).
    pub description: &'static str,
    /// Smallest value: 0 for every quantity that is a size, a mass, an
    /// inertia, a coefficient or a limit; none for the signed offsets and
    /// positions. [`Robot::validate`] has the full rules (strictly
    /// positive, `v_d > v_s`, …).
    pub min: Option<f64>,
    pub get: fn(&Robot) -> f64,
    pub set: fn(&mut Robot, f64),
}

impl Quantity {
    /// Which part of the robot it belongs to: `transmission` for
    /// `transmission.left.f_visc`, `g` for `g`.
    pub fn group(&self) -> &'static str {
        self.name.split('.').next().unwrap_or(self.name)
    }
}

/// A row: the path is written once, as Rust field access, and becomes the
/// name. A row is `>= 0` unless marked `signed`.
macro_rules! quantity {
    (signed $first:ident $(. $rest:ident)*, $unit:literal, $description:literal) => {
        Quantity { min: None, ..quantity!($first $(. $rest)*, $unit, $description) }
    };
    ($first:ident $(. $rest:ident)*, $unit:literal, $description:literal) => {
        Quantity {
            name: concat!(stringify!($first) $(, ".", stringify!($rest))*),
            unit: $unit,
            description: $description,
            min: Some(0.0),
            get: |r| r.$first $(. $rest)*,
            set: |r, v| r.$first $(. $rest)* = v,
        }
    };
}

/// The robot description's quantities, in the order of the file.
pub static QUANTITIES: &[Quantity] = &[
    quantity!(g, "m/s2", "gravitational acceleration g (test 1 reproduces with 9.81)"),
    // ---- driving wheels (tables 3.5, A.5, A.6) ----
    quantity!(driving_wheel.R, "m", "driving-wheel radius R = h_a (table 3.5, A.6)"),
    quantity!(driving_wheel.m_w, "kg", "driving-wheel mass m_w (table 3.5, A.5)"),
    quantity!(driving_wheel.h_w, "m", "driving-wheel width h_w (table 3.5)"),
    quantity!(
        driving_wheel.s_w,
        "m",
        "length s_w of the driving wheel's contact cylinder (table 3.5)"
    ),
    quantity!(
        driving_wheel.I_wxx,
        "kg.m2",
        "driving wheel's radial inertia I_wxx (table A.5, axes swapped)"
    ),
    quantity!(
        driving_wheel.b1,
        "m",
        "half track b1: each wheel's distance from the logic centre (table A.6)"
    ),
    // ---- the merged castors (tables 3.6, A.6) ----
    quantity!(castor.m_c, "kg", "castor mass m_c (table 3.6)"),
    quantity!(castor.r_c, "m", "castor wheel radius r_c (table 3.6)"),
    quantity!(castor.h_c, "m", "castor wheel width h_c (table 3.6)"),
    quantity!(castor.s_c, "m", "length s_c of the castor's contact cylinder (table 3.6)"),
    quantity!(castor.b_c, "m", "castor trail b_c behind the swivel axis (table 3.6)"),
    quantity!(castor.I_cxx, "kg.m2", "castor wheel's radial inertia J_cx (table 3.6)"),
    quantity!(castor.I_cyy, "kg.m2", "castor wheel's axial inertia J_cy (table 3.6)"),
    quantity!(castor.I_czz, "kg.m2", "castor's vertical inertia J_cz about the swivel (table 3.6)"),
    quantity!(
        castor.L1,
        "m",
        "distance L1 of each castor's swivel from the base mass centre (table A.6)"
    ),
    quantity!(castor.lift, "m", "castor's clearance above the driving wheels' contact plane"),
    // ---- the base (tables 3.7, A.5, A.6) ----
    quantity!(base.m_b, "kg", "base mass m_b (table A.5)"),
    quantity!(base.I_bxx, "kg.m2", "base's longitudinal inertia J_bx (table 3.7)"),
    quantity!(base.I_byy, "kg.m2", "base's transversal inertia J_by (table 3.7)"),
    quantity!(base.I_bzz, "kg.m2", "base's vertical inertia I_bzz (table 3.7)"),
    quantity!(
        signed base.d,
        "m",
        "forward offset d of the base mass centre from the logic centre (eq. 4.8)"
    ),
    quantity!(signed base.h_b, "m", "depth h_b of the base mass centre below the axle (table A.6)"),
    // ---- the upper volume (tables 3.10, 6.3) ----
    quantity!(upper_volume.M_m, "kg", "upper volume's mass M_m (eq. 3.7, table 3.10)"),
    quantity!(
        signed upper_volume.x_m,
        "m",
        "upper volume's mass centre ahead of the base's, x_m (table 3.10)"
    ),
    quantity!(
        signed upper_volume.y_m,
        "m",
        "upper volume's mass centre left of the base's, y_m (table 3.10)"
    ),
    quantity!(
        signed upper_volume.z_m,
        "m",
        "upper volume's mass centre above the base's, z_m (table 3.10)"
    ),
    quantity!(
        upper_volume.I_mzz,
        "kg.m2",
        "upper volume's vertical inertia I_mzz about its mass centre (eq. 3.9)"
    ),
    // ---- the tow point (table A.6) ----
    quantity!(signed hitch.x_L, "m", "tow point ahead of the base mass centre, x_L (A.4)"),
    quantity!(signed hitch.y_L, "m", "tow point left of the base mass centre, y_L (A.4)"),
    quantity!(
        signed hitch.z_L,
        "m",
        "tow point's height z_L above the ground, or the base mass centre with hitch.z_L_from_base (table A.6)"
    ),
    // ---- the transmission lines (ch. 4.3, eq. 6.6) ----
    quantity!(transmission.n, "", "gear ratio n of both lines (eq. 4.17)"),
    quantity!(
        transmission.omega_t,
        "rad/s",
        "half-width omega_t of the friction's stiction zone at the motor side (eq. 6.6)"
    ),
    quantity!(
        transmission.inertia.J_w,
        "kg.m2",
        "wheel's axial inertia J_w = I_wyy (table 3.5, ch. 4.3)"
    ),
    quantity!(
        transmission.inertia.J_mot,
        "kg.m2",
        "motor rotor inertia J_mot at the motor shaft (ch. 4.3)"
    ),
    quantity!(
        transmission.inertia.J_rid,
        "kg.m2",
        "gearbox inertia J_rid at its input shaft (ch. 4.3)"
    ),
    quantity!(
        transmission.left.f_visc,
        "N.m.s/rad",
        "left line's viscous friction f_visc at the motor side (eq. 6.5, 6.9)"
    ),
    quantity!(
        transmission.left.f_coul,
        "N.m",
        "left line's Coulomb friction f_coul at the motor side (eq. 6.5, 6.9)"
    ),
    quantity!(
        transmission.right.f_visc,
        "N.m.s/rad",
        "right line's viscous friction f_visc at the motor side (eq. 6.5, 6.9)"
    ),
    quantity!(
        transmission.right.f_coul,
        "N.m",
        "right line's Coulomb friction f_coul at the motor side (eq. 6.5, 6.9)"
    ),
    // ---- wheel-bearing friction of the design model (eq. 4.4-4.5) ----
    quantity!(bearing.R_arm, "m", "bearing friction arm R_arm (eq. 4.4)"),
    quantity!(bearing.R_pin, "m", "bearing pin radius R_pin (eq. 4.4)"),
    quantity!(bearing.mu_d, "", "bearing dynamic coefficient mu_d (eq. 4.5)"),
    quantity!(bearing.mu_s, "", "bearing static coefficient mu_s (eq. 4.5)"),
    quantity!(bearing.v_t, "rad/s", "bearing friction's tanh velocity scale v_t (eq. 4.5)"),
    quantity!(bearing.v_sp, "rad/s", "wheel speed v_sp of the bearing's stiction peak (eq. 4.5)"),
    // ---- vertical friction at the driving wheels (tests 5a, 5b) ----
    quantity!(
        vertical_friction.c,
        "m.s/rad",
        "slope c of the vertical friction arm mu_v = c omega + mu_C R_contact s(omega) (test 5b)"
    ),
    quantity!(
        vertical_friction.mu_coulomb,
        "",
        "Coulomb coefficient mu_C of the vertical friction arm (test 5a: mu_d = 0.1; 0: off)"
    ),
    quantity!(
        vertical_friction.R_contact,
        "m",
        "radius R_contact of the circular contact patch, the Coulomb arm's lever (test 5b)"
    ),
    // ---- contacts (table 3.11) ----
    quantity!(
        wheel_contact.k,
        "",
        "driving wheel's contact stiffness k [N/m^e] (eq. 3.1, table 3.11)"
    ),
    quantity!(wheel_contact.e, "", "driving wheel's contact exponent e (eq. 3.1, table 3.11)"),
    quantity!(
        wheel_contact.c_max,
        "N.s/m",
        "driving wheel's maximum contact damping c_max (table 3.11)"
    ),
    quantity!(
        wheel_contact.d,
        "m",
        "penetration d of full damping at the driving wheel (table 3.11)"
    ),
    quantity!(
        wheel_contact.mu_s,
        "",
        "driving wheel's static friction coefficient mu_s (table 3.11)"
    ),
    quantity!(
        wheel_contact.mu_d,
        "",
        "driving wheel's dynamic friction coefficient mu_d (table 3.11)"
    ),
    quantity!(
        wheel_contact.v_s,
        "m/s",
        "driving wheel's stiction transition speed v_s (table 3.11)"
    ),
    quantity!(
        wheel_contact.v_d,
        "m/s",
        "driving wheel's friction transition speed v_d (table 3.11)"
    ),
    quantity!(castor_contact.k, "", "castor's contact stiffness k [N/m^e] (eq. 3.1, table 3.11)"),
    quantity!(castor_contact.e, "", "castor's contact exponent e (eq. 3.1, table 3.11)"),
    quantity!(castor_contact.c_max, "N.s/m", "castor's maximum contact damping c_max (table 3.11)"),
    quantity!(castor_contact.d, "m", "penetration d of full damping at the castor (table 3.11)"),
    quantity!(castor_contact.mu_s, "", "castor's static friction coefficient mu_s (table 3.11)"),
    quantity!(castor_contact.mu_d, "", "castor's dynamic friction coefficient mu_d (table 3.11)"),
    quantity!(castor_contact.v_s, "m/s", "castor's stiction transition speed v_s (table 3.11)"),
    quantity!(castor_contact.v_d, "m/s", "castor's friction transition speed v_d (table 3.11)"),
    // ---- the motors (table 7.1) and their supply ----
    quantity!(motor.R_a, "Ohm", "armature resistance R_a (table 7.1)"),
    quantity!(motor.L_a, "H", "armature inductance L_a (table 7.1)"),
    quantity!(motor.K_m, "N.m/A", "torque constant K_m (table 7.1)"),
    quantity!(motor.K_w, "V.s/rad", "back-EMF constant K_w (table 7.1)"),
    quantity!(motor.i_max, "A", "drive's current limit i_max (0: none)"),
    quantity!(supply.V_max, "V", "largest armature voltage V_max the drive can apply (0: none)"),
];

/// A yes/no choice of the robot description, such as the drive's layout:
/// an FMI Boolean parameter in every unit that has it, as a [`Quantity`] is
/// a Real one.
#[derive(Debug, Clone, Copy)]
pub struct Switch {
    /// Path in the robot file and FMU parameter name.
    pub name: &'static str,
    /// What `true` means, and the source.
    pub description: &'static str,
    pub get: fn(&Robot) -> bool,
    pub set: fn(&mut Robot, bool),
}

/// A switch row, as [`quantity!`] writes a quantity row.
macro_rules! switch {
    ($first:ident $(. $rest:ident)*, $description:literal) => {
        Switch {
            name: concat!(stringify!($first) $(, ".", stringify!($rest))*),
            description: $description,
            get: |r| r.$first $(. $rest)*,
            set: |r, v| r.$first $(. $rest)* = v,
        }
    };
}

/// The robot description's switches, in the order of the file.
pub static SWITCHES: &[Switch] = &[
    switch!(
        hitch.z_L_from_base,
        "true: z_L is measured from the base mass centre (table A.4's t_L^b, R - h_b above the ground); false: from the ground"
    ),
    switch!(
        transmission.coaxial_drive,
        "true: each rotor lumped on its wheel's axle (the Adams model, ch. 7.4); false: the angular drive of ch. 4.3, rotor axis along x"
    ),
];

/// The switch named `name`, if the description has one.
pub fn switch(name: &str) -> Option<&'static Switch> {
    SWITCHES.iter().find(|q| q.name == name)
}

/// The quantity named `name`, if the description has one.
pub fn quantity(name: &str) -> Option<&'static Quantity> {
    QUANTITIES.iter().find(|q| q.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every number of a TOML table as (dotted path, value).
    fn leaves(table: &toml::Table, prefix: &str, out: &mut Vec<(String, f64)>) {
        for (key, value) in table {
            let path = if prefix.is_empty() { key.clone() } else { format!("{prefix}.{key}") };
            match value {
                toml::Value::Table(t) => leaves(t, &path, out),
                toml::Value::Float(x) => out.push((path, *x)),
                toml::Value::Integer(n) => out.push((path, *n as f64)),
                toml::Value::Boolean(b) => assert!(
                    switch(&path).is_some_and(|s| s.name == path),
                    "{path} = {b} is no switch"
                ),
                other => panic!("{path} = {other} is not a number"),
            }
        }
    }

    fn file_numbers(robot: &Robot) -> Vec<(String, f64)> {
        let mut out = Vec::new();
        leaves(&toml::from_str(&robot.to_toml()).unwrap(), "", &mut out);
        out
    }

    #[test]
    fn the_table_is_the_file_form() {
        for robot in [Robot::design(), Robot::prototype()] {
            let mut numbers = file_numbers(&robot);
            numbers.sort_by(|a, b| a.0.cmp(&b.0));
            let mut rows: Vec<(String, f64)> =
                QUANTITIES.iter().map(|q| (q.name.to_owned(), (q.get)(&robot))).collect();
            rows.sort_by(|a, b| a.0.cmp(&b.0));
            assert_eq!(rows, numbers);
        }
    }

    #[test]
    fn each_setter_changes_its_own_key_and_no_other() {
        for q in QUANTITIES {
            let mut robot = Robot::design();
            let before = file_numbers(&robot);
            (q.set)(&mut robot, 1234.5);
            let after = file_numbers(&robot);
            let changed: Vec<&str> = before
                .iter()
                .zip(&after)
                .filter(|(b, a)| b != a)
                .map(|(_, a)| a.0.as_str())
                .collect();
            assert_eq!(changed, [q.name], "{}", q.name);
            assert_eq!((q.get)(&robot), 1234.5);
        }
    }

    #[test]
    fn each_switch_is_a_boolean_of_the_file_and_flips_only_itself() {
        for q in SWITCHES {
            let mut robot = Robot::design();
            let before = robot.to_toml();
            let value = (q.get)(&robot);
            (q.set)(&mut robot, !value);
            assert_eq!((q.get)(&robot), !value);
            let table: toml::Table = toml::from_str(&robot.to_toml()).unwrap();
            let mut node = &toml::Value::Table(table);
            for key in q.name.split('.') {
                node = &node[key];
            }
            assert_eq!(node.as_bool(), Some(!value), "{}", q.name);
            (q.set)(&mut robot, value);
            assert_eq!(robot.to_toml(), before);
            assert!(quantity(q.name).is_none(), "{} is a quantity too", q.name);
        }
    }

    #[test]
    fn names_are_unique_and_found() {
        for (i, q) in QUANTITIES.iter().enumerate() {
            assert!(QUANTITIES[..i].iter().all(|p| p.name != q.name), "{} twice", q.name);
            assert_eq!(quantity(q.name).map(|p| p.name), Some(q.name));
        }
        assert_eq!(quantity("transmission.left.f_visc").unwrap().group(), "transmission");
        assert!(quantity("wheel.R").is_none());
    }

    #[test]
    fn the_lower_bounds_agree_with_validation() {
        // A value just below a row's bound is one the robot refuses, by name.
        for q in QUANTITIES.iter().filter(|q| q.min.is_some()) {
            let mut robot = Robot::design();
            (q.set)(&mut robot, -1e-9);
            let Err(err) = robot.validate() else { panic!("{} = -1e-9 passes", q.name) };
            assert!(err.starts_with(q.name), "{}: {err}", q.name);
        }
    }
}
