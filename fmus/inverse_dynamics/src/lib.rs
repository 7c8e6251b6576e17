//! The `InverseDynamics` FMU: the Newton-Euler inverse dynamics of the robot
//! (thesis ch. 4, table A.3, eq. 4.3-4.5, 4.24; [`agv_models::inverse`]):
//! from the reference motion `v, v_dot, omega, omega_dot` and the heading
//! `psi` to the wheel and motor torques, the ground forces on the wheels,
//! the castor's load and which castor carries it, and the friction-circle
//! check of eq. 4.3.
//!
//! It is stateless: its outputs are functions of its inputs (all five feed
//! every output through), computed when they are read. Gravity in the robot
//! frame comes from the slope, fixed in the world and seen from heading
//! `psi` ([`Slope::gravity`], ch. 4.1 item 6); a towed cart (eq. 4.25-4.26,
//! [`Cart::tow`]) adds its load at the hitch, and `m_L = I_Lzz = 0` (the
//! default) means no cart, so no tow. The cart's parameters (`m_L`,
//! `I_Lzz`, `x_mL`, `y_mL`, and its castors' `h_L`, `x_cL`, `y_cL`, `a_cL`,
//! `b_cL`, checked so that it stands on them) are AgvBody's docked truck's
//! by name ([`agv_models::cart::FIELDS`]): one binding sets both.
//!
//! # Parameters
//!
//! The robot's quantities are parameters named as in the robot file, the
//! ones [`InverseModel::new`] reads: `g`; the driving wheel's `R`, `m_w`,
//! `I_wxx`, `b1`; the base's `m_b`, `I_bzz`, `d`, `h_b`; the whole
//! `upper_volume`; the castors' `m_c`, `r_c`, `b_c`, `L1` and `lift`
//! (their mass and where they touch, as AgvBody has them); the whole
//! `hitch`; the whole `transmission` (ratio, stiction zone, rotor inertias
//! behind the spin inertia `J_spin = J_w + n^2 (J_mot + J_rid)` of eq.
//! 4.18, each line's friction of eq. 6.6 for `tau_mL`, `tau_mR`, and the
//! drive's layout `coaxial_drive`, which decides where the rotors' reaction
//! acts on the base, as in AgvBody); the whole `vertical_friction` (test
//! 5b's slope `c`, test 5a's Coulomb `mu_coulomb` on `R_contact`); the
//! `bearing` friction of eq. 4.4-4.5, used when
//! `bearing_friction` is on; the stiffness `k` and exponent `e` of both
//! contacts (their static penetrations pitch the robot onto its castor);
//! and the safety check's friction coefficient, the driving wheel's
//! `wheel_contact.mu_s` (0.6). So one robot description binds this unit and
//! the others alike. The unit's own parameters are the rest of the safety
//! check (`margin`, `tau_m_max`), the slope, the cart and
//! `bearing_friction`. After a set the unit rebuilds its [`InverseModel`]
//! from them ([`CoSimModel::on_parameter_change`]), so for the same values
//! the FMU gives the library's numbers.

//! Each output getter solves the model again: a closed-form elimination of
//! about 120 ns (release build), about 1.1 us with `bearing_friction` on (a
//! fixed-point iteration inside the solve). Reading all 17 outputs costs
//! about 2 us (20 us), small against a step of the co-simulation, and there
//! is no cache to go stale.
//!
//! Friction-circle use is infinite for a wheel that lifts off (`f_cz <= 0`);
//! FMI outputs must be finite, so `use_L`, `use_R` are clamped to `1e6`, and
//! `lift_L`, `lift_R` say which wheel lifts.
#![allow(non_snake_case)]

use std::f64::consts::FRAC_PI_2;
use std::sync::LazyLock;

use agv_models::cart::Cart;
use agv_models::environment::Slope;
use agv_models::inverse::{InverseModel, Solution};
use agv_models::kinematics::Motion;
use agv_models::robot::Robot;
use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The largest friction-circle use reported: a lifted wheel's (infinite)
/// use reads as this.
pub const USE_MAX: f64 = 1e6;

/// The unit's own part of the safety check and the bearing-friction switch.
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
struct Settings {
    /// Margin kept below the friction circle, in [0, 1).
    margin: f64,
    /// Motor torque limit [N.m]; 0 = none.
    tau_m_max: f64,
    /// Bearing friction of eq. 4.4-4.5 on.
    bearing_friction: bool,
}

/// The unit's state: the robot, the settings, the inverse model built from
/// them, the slope, the cart and the five inputs.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct InverseDynamicsFmu {
    robot: Robot,
    settings: Settings,
    /// Built from `robot` and `settings` when a parameter is set.
    model: InverseModel,
    slope: Slope,
    cart: Cart,
    /// `v`, `v_dot`, `omega`, `omega_dot`.
    motion: Motion,
    /// Heading `psi` \[rad\] in the world.
    psi: f64,
}

impl Default for InverseDynamicsFmu {
    /// The design robot on flat ground, no cart, at rest.
    fn default() -> Self {
        let robot = Robot::design();
        let model = InverseModel::new(&robot);
        let settings = Settings {
            margin: model.margin,
            tau_m_max: model.tau_m_max,
            bearing_friction: model.bearing.is_some(),
        };
        Self {
            robot,
            settings,
            model,
            slope: Slope::default(),
            cart: Cart::default(),
            motion: Motion::default(),
            psi: 0.0,
        }
    }
}

robot_parameters::holds_robot!(InverseDynamicsFmu, robot);
robot_parameters::holds_cart!(InverseDynamicsFmu, cart);

impl InverseDynamicsFmu {
    /// Table A.3 solved for the inputs and parameters.
    pub fn solution(&self) -> Solution {
        self.model.solve_towing(&self.motion, &self.slope, self.psi, Some(&self.cart)).0
    }
}

/// The inputs every output depends on.
const INPUTS: &[&str] = &["v", "v_dot", "omega", "omega_dot", "psi"];

type V = Variable<InverseDynamicsFmu>;

static VARIABLES: LazyLock<Vec<V>> = LazyLock::new(|| {
    let mut own = vec![
        fmi2::field!(V::input, "v", "m/s", "longitudinal speed of the logic centre", motion.v),
        fmi2::field!(V::input, "v_dot", "m/s2", "longitudinal acceleration", motion.v_dot),
        fmi2::field!(V::input, "omega", "rad/s", "yaw rate, counter-clockwise", motion.omega),
        fmi2::field!(V::input, "omega_dot", "rad/s2", "yaw acceleration", motion.omega_dot),
        fmi2::field!(
            V::input,
            "psi",
            "rad",
            "heading in the world (for a slope fixed in the world)",
            psi
        ),
        V::output(
            "tau_L",
            "N.m",
            "torque to deliver at the left wheel, -tau_t1y (as AgvBody takes it)",
            |m| m.solution().tau_L,
        )
        .depends_on(INPUTS),
        V::output(
            "tau_R",
            "N.m",
            "torque to deliver at the right wheel, -tau_t2y (as AgvBody takes it)",
            |m| m.solution().tau_R,
        )
        .depends_on(INPUTS),
        V::output(
            "tau_mL",
            "N.m",
            "left motor torque tau_L/n + transmission friction (eq. 6.6)",
            |m| m.solution().tau_mL,
        )
        .depends_on(INPUTS),
        V::output(
            "tau_mR",
            "N.m",
            "right motor torque tau_R/n + transmission friction (eq. 6.6)",
            |m| m.solution().tau_mR,
        )
        .depends_on(INPUTS),
        V::output("Fx_L", "N", "ground on the left wheel, forward (traction) f_c1x", |m| {
            m.solution().forces.f_c1[0]
        })
        .depends_on(INPUTS),
        V::output("Fy_L", "N", "ground on the left wheel, leftward (lateral) f_c1y", |m| {
            m.solution().forces.f_c1[1]
        })
        .depends_on(INPUTS),
        V::output("Fz_L", "N", "ground on the left wheel, upward (normal) f_c1z", |m| {
            m.solution().forces.f_c1[2]
        })
        .depends_on(INPUTS),
        V::output("Fx_R", "N", "ground on the right wheel, forward (traction) f_c2x", |m| {
            m.solution().forces.f_c2[0]
        })
        .depends_on(INPUTS),
        V::output("Fy_R", "N", "ground on the right wheel, leftward (lateral) f_c2y", |m| {
            m.solution().forces.f_c2[1]
        })
        .depends_on(INPUTS),
        V::output("Fz_R", "N", "ground on the right wheel, upward (normal) f_c2z", |m| {
            m.solution().forces.f_c2[2]
        })
        .depends_on(INPUTS),
        V::output("Fz_castor", "N", "normal force of the castor in contact, f_t3z", |m| {
            m.solution().forces.f_t3z
        })
        .depends_on(INPUTS),
        V::boolean_output(
            "castor_front",
            "the castor in contact is the front one (else the rear)",
            |m| m.solution().castor_front,
        )
        .depends_on(INPUTS),
        V::output(
            "use_L",
            "",
            "left friction-circle use sqrt(Fx^2 + Fy^2)/(mu_s Fz) (eq. 4.3), at most 1e6",
            |m| m.solution().use_L.min(USE_MAX),
        )
        .depends_on(INPUTS),
        V::output(
            "use_R",
            "",
            "right friction-circle use sqrt(Fx^2 + Fy^2)/(mu_s Fz) (eq. 4.3), at most 1e6",
            |m| m.solution().use_R.min(USE_MAX),
        )
        .depends_on(INPUTS),
        V::boolean_output(
            "safe",
            "both wheels on the ground with use <= 1 - margin, and both motors within tau_m_max",
            |m| m.solution().safe,
        )
        .depends_on(INPUTS),
        V::boolean_output("lift_L", "the left wheel lifts off (Fz_L <= 0)", |m| {
            m.solution().lift().0
        })
        .depends_on(INPUTS),
        V::boolean_output("lift_R", "the right wheel lifts off (Fz_R <= 0)", |m| {
            m.solution().lift().1
        })
        .depends_on(INPUTS),
        // ---- the safety check ----
        fmi2::field!(
            V::parameter,
            "margin",
            "",
            "margin below the friction circle: safe needs use <= 1 - margin, in [0, 1)",
            settings.margin
        )
        .min(0.0)
        .max(1.0),
        fmi2::field!(
            V::parameter,
            "tau_m_max",
            "N.m",
            "motor torque limit for safe; 0 = no limit",
            settings.tau_m_max
        )
        .min(0.0),
        // ---- the slope ----
        fmi2::field!(V::parameter, "slope_angle", "rad", "inclination of the ground", slope.angle)
            .min(-FRAC_PI_2)
            .max(FRAC_PI_2),
        fmi2::field!(
            V::parameter,
            "slope_direction",
            "rad",
            "world direction the slope falls toward (0 = world x)",
            slope.fall_direction
        ),
        V::boolean_parameter(
            "bearing_friction",
            "bearing friction of eq. 4.4-4.5 on (off when tau_L, tau_R feed AgvBody + Gearbox)",
            |m| m.settings.bearing_friction,
            |m, on| m.settings.bearing_friction = on,
        ),
    ];
    // The cart (eq. 4.25), by the names AgvBody's docked truck has too.
    own.extend(robot_parameters::cart_parameters());
    robot_parameters::table(
        own,
        &[
            "g",
            "driving_wheel.R",
            "driving_wheel.m_w",
            "driving_wheel.I_wxx",
            "driving_wheel.b1",
            "castor.m_c",
            "castor.r_c",
            "castor.b_c",
            "castor.L1",
            "castor.lift",
            "base.m_b",
            "base.I_bzz",
            "base.d",
            "base.h_b",
            "upper_volume",
            "hitch",
            "transmission",
            "bearing",
            "vertical_friction",
            "wheel_contact.k",
            "wheel_contact.e",
            "wheel_contact.mu_s",
            "castor_contact.k",
            "castor_contact.e",
        ],
    )
});

impl CoSimModel for InverseDynamicsFmu {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "InverseDynamics",
        description: "Newton-Euler inverse dynamics of the Agilino AGV (thesis ch. 4, table A.3): wheel and motor torques, ground forces, castor load and the friction-circle check for a reference motion, on a slope and with a towed cart",
        default_experiment: (0.0, 1.0, 1e-3),
        equations: "table A.3 (23 unknowns of eq. 4.24) solved in closed form, block by block:\n\
                    upper volume: M_m a_m = M_m g - f_tm, I_mzz omega_dot = -tau_tmz; accelerations eq. 4.13-4.14\n\
                    base x, y: sums of the wheels' traction and lateral forces; lateral force shared equally (f_c1y = f_c2y)\n\
                    base pitch: castor force f_t3z (front castor if it comes out >= 0, else rear), touching b_c behind its swivel at +-L1, trailing the motion\n\
                    castors: mass m_c each at its trailing wheel centre; rest pitch theta = (lift - delta_w + delta_c) / x_c onto the castor (eq. 3.1 at rest)\n\
                    base z and roll: Fz_L, Fz_R; base yaw: the split of the traction forces (vertical friction -(c omega + mu_coulomb R_contact tanh(omega / 0.01)) Fz)\n\
                    wheel spin (eq. 4.22): tau_i = J_spin theta_ddot_i + R f_cix + tau_ai,  J_spin = J_w + n^2 (J_mot + J_rid) (eq. 4.18)\n\
                    tau_mi = tau_i / n + tau_f(n theta_dot_i)   (eq. 6.6 friction at the motor side)\n\
                    bearing friction tau_ai (eq. 4.4-4.5), if on: fixed point inside the solve\n\
                    gravity in the robot frame: g sin(slope_angle) [cos(slope_direction - psi), sin(slope_direction - psi)], -g cos(slope_angle)\n\
                    cart (eq. 4.25-4.26): f_tL = -m_L (a_cart - g), tau_tLz = -(I_Lzz omega_dot + x_mL f_Ly - y_mL f_Lx)\n\
                    use_i = sqrt(Fx_i^2 + Fy_i^2) / (mu_s Fz_i)   (eq. 4.3; 1e6 if Fz_i <= 0)\n\
                    safe = use_L, use_R <= 1 - margin and |tau_mL|, |tau_mR| <= tau_m_max (if > 0)\n\
                    robot quantities as the robot file names them: c = vertical_friction.c, mu_s = wheel_contact.mu_s, n, J_* = transmission.*, ...",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    /// Rebuilds the inverse model from the robot and the settings.
    fn on_parameter_change(&mut self) {
        let Settings { margin, tau_m_max, bearing_friction } = self.settings;
        self.model = InverseModel {
            margin,
            tau_m_max,
            bearing: bearing_friction.then_some(self.robot.bearing),
            ..InverseModel::new(&self.robot)
        };
    }

    fn initialize(&mut self) -> Result<(), String> {
        self.robot.validate()?;
        // The robot allows a zero wheel_contact.mu_s; the check divides by it.
        self.model.validate().map_err(|e| {
            if e.starts_with("mu_s") {
                format!("wheel_contact.{e}")
            } else {
                e
            }
        })?;
        self.cart.validate()?;
        self.slope.validate()
    }

    fn do_step(&mut self, _t: f64, _h: f64, _warnings: &mut Vec<String>) -> Result<(), String> {
        Ok(())
    }
}

fmi2::export_fmu!(InverseDynamicsFmu);

#[cfg(test)]
mod tests {
    use super::*;
    use agv_models::gearbox::TransmissionInertia;

    fn get(m: &InverseDynamicsFmu, name: &str) -> f64 {
        fmi2::model::get_real(m, name).unwrap()
    }

    fn get_bool(m: &InverseDynamicsFmu, name: &str) -> bool {
        fmi2::model::get_boolean(m, name).unwrap()
    }

    fn set(m: &mut InverseDynamicsFmu, name: &str, value: f64) {
        fmi2::model::set_real(m, name, value).unwrap()
    }

    /// The motion inputs v, v_dot, omega, omega_dot.
    fn set_motion(m: &mut InverseDynamicsFmu, motion: &Motion) {
        let Motion { v, v_dot, omega, omega_dot } = *motion;
        for (name, value) in
            [("v", v), ("v_dot", v_dot), ("omega", omega), ("omega_dot", omega_dot)]
        {
            set(m, name, value);
        }
    }

    fn with(params: &[(&str, f64)]) -> InverseDynamicsFmu {
        let mut m = InverseDynamicsFmu::default();
        for (name, value) in params {
            set(&mut m, name, *value);
        }
        m.initialize().unwrap();
        m
    }

    fn library() -> InverseModel {
        InverseModel::new(&Robot::design())
    }

    const FLAT: [f64; 3] = [0.0, 0.0, -9.81];

    #[test]
    fn table_is_valid_and_defaults_are_the_design_robot() {
        fmi2::model::check_table::<InverseDynamicsFmu>().unwrap();
        let m = InverseDynamicsFmu::default();
        assert_eq!(m.model, library());
        assert_eq!(m.model.J_spin, Robot::design().J_tot());
        assert_eq!(m.model.d, 0.0);
    }

    #[test]
    fn at_rest_the_forces_are_test_1s() {
        // With the castors: within 0.5 N of the Adams model's 296.72 /
        // 313.29 / 33.5 N (ch. 5 test 1).
        let m = with(&[]);
        for (name, adams) in [("Fz_L", 296.72), ("Fz_R", 313.29), ("Fz_castor", 33.5)] {
            assert!((get(&m, name) - adams).abs() < 0.5, "{name} = {}", get(&m, name));
        }
        // Without them, as table A.3: the mathematical model's 296.26 /
        // 312.84 / 30.71 N (DESIGN section 8), to the 0.02 N that the
        // contacts' penetrations move by pitching the robot 0.2 mrad.
        let m = with(&[("castor.m_c", 0.0), ("castor.b_c", 0.0), ("castor.lift", 0.0)]);
        assert!((get(&m, "Fz_L") - 296.26).abs() < 0.04, "{}", get(&m, "Fz_L"));
        assert!((get(&m, "Fz_R") - 312.84).abs() < 0.04, "{}", get(&m, "Fz_R"));
        assert!((get(&m, "Fz_castor") - 30.71).abs() < 0.04);
        assert!(get_bool(&m, "castor_front"));
        assert!(get_bool(&m, "safe"));
        assert!(!get_bool(&m, "lift_L") && !get_bool(&m, "lift_R"));
        for name in ["tau_L", "tau_R", "Fx_L", "Fy_L", "Fx_R", "Fy_R", "use_L"] {
            assert!(get(&m, name).abs() < 1e-9, "{name} = {}", get(&m, name));
        }
    }

    #[test]
    fn outputs_equal_the_library_for_the_same_motion() {
        let mut m = with(&[]);
        let motion = Motion { v: 0.8, v_dot: 0.25, omega: 0.35, omega_dot: -0.2 };
        set_motion(&mut m, &motion);
        set(&mut m, "psi", 1.3);
        let s = library().solve(&motion, FLAT, &Default::default());
        let f = s.forces;
        for (name, value) in [
            ("tau_L", s.tau_L),
            ("tau_R", s.tau_R),
            ("tau_mL", s.tau_mL),
            ("tau_mR", s.tau_mR),
            ("Fx_L", f.f_c1[0]),
            ("Fy_L", f.f_c1[1]),
            ("Fz_L", f.f_c1[2]),
            ("Fx_R", f.f_c2[0]),
            ("Fy_R", f.f_c2[1]),
            ("Fz_R", f.f_c2[2]),
            ("Fz_castor", f.f_t3z),
            ("use_L", s.use_L),
            ("use_R", s.use_R),
        ] {
            assert_eq!(get(&m, name), value, "{name}");
        }
        assert_eq!(get_bool(&m, "castor_front"), s.castor_front);
        assert_eq!(get_bool(&m, "safe"), s.safe);
    }

    #[test]
    fn a_hard_start_loads_the_rear_castor() {
        let mut m = with(&[]);
        set(&mut m, "v", 0.5);
        set(&mut m, "v_dot", 2.0);
        assert!(!get_bool(&m, "castor_front"));
        assert!(get(&m, "Fz_castor") > 0.0);
        assert!(get(&m, "tau_L") > 0.0 && get(&m, "tau_R") > 0.0);
    }

    #[test]
    fn the_slope_is_fixed_in_the_world_and_seen_from_psi() {
        // 10 % uphill along world x: facing +x (psi = 0) the robot holds
        // against gravity with positive torques; facing -x (psi = pi) with
        // negative ones, the same in size.
        let angle = 0.1f64.atan();
        let mut m = with(&[("slope_angle", angle), ("slope_direction", std::f64::consts::PI)]);
        let up = (get(&m, "tau_L"), get(&m, "tau_R"));
        set(&mut m, "psi", std::f64::consts::PI);
        let down = (get(&m, "tau_L"), get(&m, "tau_R"));
        assert!(up.0 > 1.0 && up.1 > 1.0, "{up:?}");
        assert!((up.0 + down.0).abs() < 1e-9 && (up.1 + down.1).abs() < 1e-9);
        let s = library().solve(
            &Motion::default(),
            Slope { angle, fall_direction: std::f64::consts::PI }.gravity(9.81, 0.0),
            &Default::default(),
        );
        assert_eq!(up, (s.tau_L, s.tau_R));
    }

    #[test]
    fn a_cart_adds_its_inertia_at_the_hitch() {
        // A 200 kg cart on a hitch at ground height: accelerating at
        // 0.4 m/s2 takes 80 N more traction and moves no load.
        let go = [("v", 0.5), ("v_dot", 0.4)];
        let mut alone = with(&[("hitch.z_L", 0.0)]);
        let mut towing = with(&[("hitch.z_L", 0.0), ("m_L", 200.0), ("x_mL", -0.8)]);
        for (name, value) in go {
            set(&mut alone, name, value);
            set(&mut towing, name, value);
        }
        let traction = |m: &InverseDynamicsFmu| get(m, "Fx_L") + get(m, "Fx_R");
        assert!((traction(&towing) - traction(&alone) - 80.0).abs() < 1e-9);
        assert!((get(&towing, "Fz_L") - get(&alone, "Fz_L")).abs() < 1e-9);
    }

    #[test]
    fn the_hitch_height_convention_is_a_parameter() {
        // z_L = 0.4 m from the base's mass centre (table A.4) is the
        // ground's 0.4 + R - h_b = 0.447 m: the same loads as the library's.
        let mut m = InverseDynamicsFmu::default();
        fmi2::model::set_boolean(&mut m, "hitch.z_L_from_base", true).unwrap();
        for (name, value) in [("m_L", 300.0), ("v_dot", 0.4)] {
            set(&mut m, name, value);
        }
        m.initialize().unwrap();
        assert!(get_bool(&m, "hitch.z_L_from_base"));
        let ground = InverseModel { z_L: 0.4 + 0.1 - 0.053, ..library() };
        assert_eq!(m.model.z_L, ground.z_L);
        let cart = Cart { m_L: 300.0, ..Cart::default() };
        let go = Motion { v_dot: 0.4, ..Motion::default() };
        let s = ground.solve_towing(&go, &Slope::default(), 0.0, Some(&cart)).0;
        assert!((get(&m, "Fz_castor") - s.forces.f_t3z).abs() < 1e-9);
        assert!((get(&m, "Fz_L") - s.forces.f_c1[2]).abs() < 1e-9);
    }

    #[test]
    fn a_lifted_wheel_reads_the_clamped_use() {
        // A tight fast turn throws the load off the inner (left) wheel.
        let mut m = with(&[]);
        set(&mut m, "v", 5.0);
        set(&mut m, "omega", 5.0);
        assert!(get_bool(&m, "lift_L"), "Fz_L = {}", get(&m, "Fz_L"));
        assert_eq!(get(&m, "use_L"), USE_MAX);
        assert!(!get_bool(&m, "safe"));
    }

    #[test]
    fn gear_ratio_and_rotor_inertias_update_the_spin_inertia() {
        let m = with(&[("transmission.n", 30.0), ("transmission.inertia.J_mot", 2e-4)]);
        let expected =
            TransmissionInertia { J_mot: 2e-4, ..TransmissionInertia::default() }.J_tot(30.0);
        assert_eq!(m.model.J_spin, expected);
        assert_eq!(m.model.n, 30.0);
    }

    #[test]
    fn bearing_friction_switches_on_eq_4_4() {
        let mut m = with(&[("v", 0.5)]);
        let off = get(&m, "tau_L");
        assert!(!get_bool(&m, "bearing_friction"));
        fmi2::model::set_boolean(&mut m, "bearing_friction", true).unwrap();
        assert!(get_bool(&m, "bearing_friction"));
        assert!(get(&m, "tau_L") > off + 0.1);
        fmi2::model::set_boolean(&mut m, "bearing_friction", false).unwrap();
        assert_eq!(get(&m, "tau_L"), off);
    }

    #[test]
    fn bad_parameters_are_refused_by_name() {
        for (name, value) in [
            ("upper_volume.M_m", -1.0),
            ("m_L", -1.0),
            ("driving_wheel.R", 0.0),
            ("driving_wheel.b1", 0.0),
            ("castor.L1", 0.0),
            ("wheel_contact.mu_s", 0.0),
            ("margin", 1.0),
            ("transmission.n", 0.0),
            ("g", 0.0),
            ("transmission.omega_t", 0.0),
        ] {
            let mut m = InverseDynamicsFmu::default();
            set(&mut m, name, value);
            let err = m.initialize().unwrap_err();
            assert!(err.contains(name), "{name}: {err}");
        }
    }

    #[test]
    fn the_prototype_through_the_parameters_gives_the_library_solution() {
        let proto = Robot::prototype();
        let mut m = InverseDynamicsFmu::default();
        let mut count = 0;
        for q in agv_models::robot::QUANTITIES {
            if fmi2::model::variable::<InverseDynamicsFmu>(q.name).is_ok() {
                set(&mut m, q.name, (q.get)(&proto));
                count += 1;
            }
        }
        // g; the wheel's 4; the castor's 5; the base's 4; the upper
        // volume's 5; the hitch's 3; the transmission's 9; the bearing's 6;
        // the vertical friction's 3; the wheel contact's k, e, mu_s; the
        // castor contact's k, e.
        assert_eq!(count, 1 + 4 + 5 + 4 + 5 + 3 + 9 + 6 + 3 + 3 + 2);
        m.initialize().unwrap();
        let proto_model = InverseModel::new(&proto);
        assert_eq!(m.model, proto_model);
        // At rest: the prototype's static loads, not the design's.
        let rest = proto_model.solve(&Motion::default(), FLAT, &Default::default()).forces;
        assert_eq!((get(&m, "Fz_L"), get(&m, "Fz_R")), (rest.f_c1[2], rest.f_c2[2]));
        assert_eq!(get(&m, "Fz_castor"), rest.f_t3z);
        let design = library().solve(&Motion::default(), FLAT, &Default::default()).forces;
        assert!((rest.f_c1[2] - design.f_c1[2]).abs() > 1.0, "{} {}", rest.f_c1[2], design.f_c1[2]);
        // Moving: eq. 6.9's per-line friction in the motor torques.
        let motion = Motion { v: 0.8, v_dot: 0.25, omega: 0.35, omega_dot: -0.2 };
        set_motion(&mut m, &motion);
        let s = proto_model.solve(&motion, FLAT, &Default::default());
        assert_eq!((get(&m, "tau_mL"), get(&m, "tau_mR")), (s.tau_mL, s.tau_mR));
        assert_eq!((get(&m, "use_L"), get(&m, "use_R")), (s.use_L, s.use_R));
    }
}
