//! The `AgvBody` FMU: the forward multibody model of the robot with
//! wheel-ground contact ([`agv_models::body`], thesis ch. 3.4), the stand-in
//! for the real robot that the inverse model's wheel torques drive open loop
//! in ch. 5 (fig. 5.1).
//!
//! Inputs `tau_L`, `tau_R` \[N.m\] (wheel side, positive forward) and the
//! driving wheels' friction scale `mu_scale` \[1\] (start 1) are held over a
//! communication step; [`Body::step`] integrates it with the Bogacki–Shampine 3(2) pair at the
//! tolerances `rtol`, `atol`. The outputs are those of DESIGN section 5
//! (`omega_L`, `omega_R`, `x`, `y`, `psi`, `v`, `omega`, `Fz_L`, `Fz_R`,
//! `Fz_front`, `Fz_rear`, `slip_L`, `slip_R`) plus `pitch`, `roll`, the
//! friction-circle use `use_L`, `use_R` (as the inverse model's, of the
//! grip `mu_scale μ_s F_n` left), the Booleans `wheel_lifted`, `tipped_over`, and the normal forces of the real
//! robot's four castors `Fz_FL`, `Fz_FR`, `Fz_RL`, `Fz_RR`; they are the
//! state's at the end of the last step (no direct feedthrough).
//!
//! # Castors
//!
//! The Boolean parameter `four_castors` chooses the castor layout
//! ([`CastorLayout`]): off (the default), the thesis's merged front and rear
//! castors on the longitudinal axis; on, the real robot's four at `(±L1,
//! ±castor_y)` (`castor_y` \[m\], default 0.19 m from the base's size), each
//! with half a merged castor's mass. `Fz_front` and `Fz_rear` are the merged
//! castors' forces or the pairs' totals. `Fz_FL` … `Fz_RR` are the four
//! castors' own forces, or, with the merged layout, half of the merged
//! castor's on each castor of its pair (the symmetric pair the thesis
//! merges), so `Fz_FL + Fz_FR = Fz_front` in both layouts.
//!
//! # The upper volume's springs
//!
//! The Boolean parameter `upper_volume_springs` (off by default: rigid, the
//! thesis's ch. 3-5 model) puts the upper volume on the three springs of
//! ch. 4.1 item 4 ([`agv_models::body::UpperVolumeSprings`]): `k_x`, `k_y`,
//! `k_z` \[N/m\] along the chassis axes (default 5e5 N/m each, the 57.9 kg
//! upper volume at 14.8 Hz on a fixed base) with dampers of ratio
//! `zeta_spring` (default 0.2). They are the unit's own, not robot
//! quantities: the inverse model has no springs. The outputs `delta_x`,
//! `delta_y`, `delta_z` \[m\] are the upper volume's deflection from its
//! rigid place (chassis frame; zero when rigid).
//!
//! # The docked truck
//!
//! The cart parameters `m_L`, `I_Lzz`, `x_mL`, `y_mL`, `h_L`, `x_cL`,
//! `y_cL`, `a_cL`, `b_cL` (the same names and meanings as the
//! InverseDynamics unit's, [`agv_models::cart::FIELDS`]) dock a truck on
//! the robot's rod (the robot's `hitch.*`): rigid in the plane, its weight
//! on its own four frictionless castors (the thesis's library, ch. 4.5).
//! `m_L = 0`, the default, is no truck; with one, the rod must stand on
//! the robot (`|hitch.x_L| <= castor.L1`, `|hitch.y_L| <= driving_wheel.b1`)
//! and the truck's mass centre inside its castors, or initialization names
//! the parameter. Outputs (module `truck`): the
//! truck's force and torque on the robot `f_tLx`, `f_tLy`, `tau_tLz`
//! (eq. 4.26, along and left of the robot's heading), its castors' loads
//! `Fz_truck_FL` … `Fz_truck_RR`, and its pose `x_truck`, `y_truck`,
//! `psi_truck`. With the truck's mass centre behind the axle the robot
//! driven by fixed torques is unstable in yaw (a Chaplygin sleigh driven
//! backwards); a speed loop holds it.
//!
//! # Initialization and errors
//!
//! The body is built in `fmi2ExitInitializationMode`
//! ([`CoSimModel::initialize`]) from its robot, the slope, the castor
//! layout and castor friction, the tolerances and the initial pose `x0`,
//! `y0`, `psi0`, settled at rest; a bad value is refused by name. Before
//! that the outputs are those of the design robot at rest at the origin on
//! flat ground.
//!
//! # The robot
//!
//! Every robot quantity the body uses is a parameter named as in the robot
//! file (`upper_volume.M_m`, `driving_wheel.R`, `castor.b_c`,
//! `wheel_contact.k`, `transmission.n`, `transmission.inertia.J_mot`, …):
//! gravity, the driving wheels, the castors, the base, the upper volume,
//! the transmission's ratio and inertias (the rotors' inertia reflected to
//! the wheel, eq. 4.18) and its layout (the Boolean
//! `transmission.coaxial_drive`: false, the default, the angular drive of
//! ch. 4.3 whose rotors react about the robot's x axis; true, the rotors
//! lumped on the wheel axles as in the thesis's Adams model), the vertical
//! friction and both contacts. It has
//! no transmission friction (the Gearbox unit's), no bearing friction and
//! no motor data. The defaults are the design robot's.
//!
//! A step the body refuses (non-finite input, failed integration, runaway
//! penetration) is the step's error: fmi2Error with the reason, the body
//! keeping its state before the step. The first step after which a driving
//! wheel has lifted off, and the first after which the robot has tipped
//! over, each log one warning.
#![allow(non_snake_case)]

mod truck;

use std::f64::consts::FRAC_PI_2;
use std::sync::LazyLock;

use agv_models::body::{Body, BodyInputs, BodyParameters, CastorLayout};
use agv_models::kinematics::Pose;
use agv_models::robot::Robot;
use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The unit's state: the body, its parameters, its inputs, and which
/// warnings have been given.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct AgvBodyFmu {
    body: Body,
    params: BodyParameters,
    robot: Robot,
    /// Initial pose `x0`, `y0`, `psi0`.
    start: Pose,
    inputs: BodyInputs,
    warned_lift: bool,
    warned_tip: bool,
}

impl Default for AgvBodyFmu {
    /// The design robot at rest at the origin on flat ground, castor
    /// friction off.
    fn default() -> Self {
        let robot = Robot::design();
        let params = BodyParameters::default();
        let start = Pose::default();
        Self {
            body: Body::new(&robot, params, start).expect("the design robot builds"),
            params,
            robot,
            start,
            inputs: BodyInputs::default(),
            warned_lift: false,
            warned_tip: false,
        }
    }
}

robot_parameters::holds_robot!(AgvBodyFmu, robot);
robot_parameters::holds_cart!(AgvBodyFmu, params.cart);

/// The robot quantities the body uses (see the module doc).
const ROBOT_PARTS: &[&str] = &[
    "g",
    "driving_wheel",
    "castor",
    "base",
    "upper_volume",
    "hitch",
    "transmission.n",
    "transmission.inertia",
    "transmission.coaxial_drive",
    "vertical_friction",
    "wheel_contact",
    "castor_contact",
];

type V = Variable<AgvBodyFmu>;

static VARIABLES: LazyLock<Vec<V>> = LazyLock::new(|| {
    let mut own = vec![
        fmi2::field!(
            V::input,
            "tau_L",
            "N.m",
            "torque on the left wheel (wheel side), positive forward",
            inputs.tau_L
        ),
        fmi2::field!(
            V::input,
            "tau_R",
            "N.m",
            "torque on the right wheel (wheel side), positive forward",
            inputs.tau_R
        ),
        fmi2::field!(
            V::input,
            "mu_scale",
            "",
            "scale of the driving wheels' friction (1: table 3.11's)",
            inputs.mu_scale
        )
        .min(0.0),
        V::output("omega_L", "rad/s", "left wheel spin rate relative to the chassis", |m| {
            m.body.omega_L()
        }),
        V::output("omega_R", "rad/s", "right wheel spin rate relative to the chassis", |m| {
            m.body.omega_R()
        }),
        V::output("x", "m", "logic centre's position x on the plane", |m| m.body.x()),
        V::output("y", "m", "logic centre's position y on the plane", |m| m.body.y()),
        V::output("psi", "rad", "heading on the plane, continuous (not wrapped)", |m| m.body.psi()),
        V::output("v", "m/s", "forward speed of the logic centre along the heading", |m| {
            m.body.v()
        }),
        V::output("omega", "rad/s", "yaw rate about the plane normal", |m| m.body.omega()),
        V::output("Fz_L", "N", "normal force on the left wheel", |m| m.body.Fz_L()),
        V::output("Fz_R", "N", "normal force on the right wheel", |m| m.body.Fz_R()),
        V::output(
            "Fz_front",
            "N",
            "normal force on the front castor (pair total with four castors)",
            |m| m.body.Fz_front(),
        ),
        V::output(
            "Fz_rear",
            "N",
            "normal force on the rear castor (pair total with four castors)",
            |m| m.body.Fz_rear(),
        ),
        V::output("slip_L", "m/s", "slip speed of the left wheel's contact point", |m| {
            m.body.slip_L()
        }),
        V::output("slip_R", "m/s", "slip speed of the right wheel's contact point", |m| {
            m.body.slip_R()
        }),
        V::output(
            "use_L",
            "",
            "friction-circle use |F_t|/(mu_scale mu_s F_n) of the left wheel",
            |m| m.body.use_L(),
        ),
        V::output(
            "use_R",
            "",
            "friction-circle use |F_t|/(mu_scale mu_s F_n) of the right wheel",
            |m| m.body.use_R(),
        ),
        V::output("pitch", "rad", "chassis pitch, positive nose down", |m| m.body.pitch()),
        V::output("roll", "rad", "chassis roll, positive left side up", |m| m.body.roll()),
        V::boolean_output("wheel_lifted", "a driving wheel has no normal force", |m| {
            m.body.wheel_lifted()
        }),
        V::boolean_output("tipped_over", "the chassis is tilted beyond 30 degrees", |m| {
            m.body.tipped_over()
        }),
        V::output(
            "Fz_FL",
            "N",
            "normal force on the front-left castor (merged: half the front)",
            |m| m.body.Fz_castors()[0],
        ),
        V::output(
            "Fz_FR",
            "N",
            "normal force on the front-right castor (merged: half the front)",
            |m| m.body.Fz_castors()[1],
        ),
        V::output(
            "Fz_RL",
            "N",
            "normal force on the rear-left castor (merged: half the rear)",
            |m| m.body.Fz_castors()[2],
        ),
        V::output(
            "Fz_RR",
            "N",
            "normal force on the rear-right castor (merged: half the rear)",
            |m| m.body.Fz_castors()[3],
        ),
        V::output(
            "delta_x",
            "m",
            "upper volume's deflection on its springs along the chassis x axis (0 when rigid)",
            |m| m.body.delta()[0],
        ),
        V::output(
            "delta_y",
            "m",
            "upper volume's deflection on its springs along the chassis y axis (0 when rigid)",
            |m| m.body.delta()[1],
        ),
        V::output(
            "delta_z",
            "m",
            "upper volume's deflection on its springs along the chassis z axis (0 when rigid)",
            |m| m.body.delta()[2],
        ),
        // ---- the ground ----
        fmi2::field!(
            V::parameter,
            "slope_angle",
            "rad",
            "inclination of the ground",
            params.slope.angle
        )
        .min(-FRAC_PI_2)
        .max(FRAC_PI_2),
        fmi2::field!(
            V::parameter,
            "slope_direction",
            "rad",
            "world direction the slope falls toward (0 = world x)",
            params.slope.fall_direction
        ),
        V::boolean_parameter(
            "castor_friction",
            "castor friction (lateral, self-aligning) on; ch. 5 has it off",
            |m| m.params.castor_friction,
            |m, on| m.params.castor_friction = on,
        ),
        V::boolean_parameter(
            "four_castors",
            "the real robot's four castors at (+-L1, +-castor_y); off: the merged pair on the axis",
            |m| m.params.castor_layout == CastorLayout::Four,
            |m, on| {
                m.params.castor_layout = if on { CastorLayout::Four } else { CastorLayout::Merged }
            },
        ),
        fmi2::field!(
            V::parameter,
            "castor_y",
            "m",
            "lateral half-spacing of each castor pair with four_castors (from the base's size)",
            params.castor_y
        )
        .min(0.0),
        // ---- the upper volume's springs (ch. 4.1 item 4) ----
        V::boolean_parameter(
            "upper_volume_springs",
            "the upper volume on three springs k_x, k_y, k_z (ch. 4.1 item 4); off: rigid",
            |m| m.params.springs.enabled,
            |m, on| m.params.springs.enabled = on,
        ),
        fmi2::field!(
            V::parameter,
            "k_x",
            "N/m",
            "upper volume's spring stiffness along the chassis x axis",
            params.springs.k_x
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "k_y",
            "N/m",
            "upper volume's spring stiffness along the chassis y axis",
            params.springs.k_y
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "k_z",
            "N/m",
            "upper volume's spring stiffness along the chassis z axis",
            params.springs.k_z
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "zeta_spring",
            "",
            "damping ratio of the upper volume's springs: c_i = 2 zeta sqrt(k_i M_m)",
            params.springs.zeta
        )
        .min(0.0),
        // ---- the initial pose ----
        fmi2::field!(V::parameter, "x0", "m", "initial position x of the logic centre", start.x),
        fmi2::field!(V::parameter, "y0", "m", "initial position y of the logic centre", start.y),
        fmi2::field!(V::parameter, "psi0", "rad", "initial heading", start.psi),
        // ---- the solver ----
        fmi2::field!(
            V::parameter,
            "rtol",
            "",
            "relative tolerance of the integrator (Bogacki-Shampine 3(2))",
            params.rtol
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "atol",
            "",
            "absolute tolerance of the integrator (SI units of each state)",
            params.atol
        )
        .min(0.0),
    ];
    own.extend(truck::variables());
    robot_parameters::table(own, ROBOT_PARTS)
});

impl CoSimModel for AgvBodyFmu {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "AgvBody",
        description: "Forward multibody model of the Agilino AGV with wheel-ground contact and friction (thesis ch. 3.4): the stand-in for the real robot, driven by wheel torques",
        default_experiment: (0.0, 1.0, 1e-3),
        equations: "chassis (6 dof): m v_G' = sum F + m g,  I w' + w x I w = sum M_G,  q' = q (0, w)/2\n\
                    driving wheels: J_tot theta'' = tau + M_c . a,  J_tot = J_w + n^2 (J_mot + J_rid)   (eq. 4.18-4.19)\n\
                    drive reaction -tau a on the chassis (eq. 4.23)\n\
                    contact normal force: impact function of eq. 3.1 (k, e, c_max, d of table 3.11)\n\
                    contact friction: Coulomb with stiction (ch. 3.1.2) on the full slip, scaled by mu_scale at the driving wheels\n\
                    castors: merged front and rear at +-L1 with trail b_c, lifted castor.lift (ch. 3.4); four_castors: the real four at (+-L1, +-castor_y), m_c/2 each\n\
                    upper_volume_springs: M_m a_m = M_m g - R (K delta + C delta'), the chassis gets the reaction at the upper volume's mass centre (ch. 4.1 item 4)\n\
                    docked truck (m_L > 0): rigid in the plane at the rod, f_L = m_L (a_C - g_h), tau_Lz = I_Lzz r' + (d x f_L)_z added to the chassis's equations (Kane), castors share its weight as four equal springs (eq. 4.25-4.26)\n\
                    towed truck (tow_bar): a planar body on F = k_t (H - E) + c_t (v_H - v_E), tau = k_psi (psi - psi_L) + c_psi (r - r_L); m_L v_C' = F + F_rr + m_L g_h, I_Lzz r_L' = ((E - C) x F)_z + tau + M_rr; the robot gets -F at the hitch and -tau\n\
                    integration: Bogacki-Shampine 3(2) with PI step control inside each communication step (rtol = 1e-6, atol = 1e-8)",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    fn initialize(&mut self) -> Result<(), String> {
        for (name, value) in [("x0", self.start.x), ("y0", self.start.y), ("psi0", self.start.psi)]
        {
            if !value.is_finite() {
                return Err(format!("AgvBody: parameter {name} = {value} must be finite"));
            }
        }
        self.body =
            Body::new(&self.robot, self.params, self.start).map_err(|e| format!("AgvBody: {e}"))?;
        self.warned_lift = false;
        self.warned_tip = false;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, warnings: &mut Vec<String>) -> Result<(), String> {
        self.body.step(self.inputs, h)?;
        let end = t + h;
        if self.body.wheel_lifted() && !self.warned_lift {
            self.warned_lift = true;
            warnings.push(format!(
                "a driving wheel lifted off at t = {end} s (Fz_L = {:.3} N, Fz_R = {:.3} N)",
                self.body.Fz_L(),
                self.body.Fz_R()
            ));
        }
        if self.body.tipped_over() && !self.warned_tip {
            self.warned_tip = true;
            warnings.push(format!(
                "the robot tipped over at t = {end} s (pitch = {:.4} rad, roll = {:.4} rad)",
                self.body.pitch(),
                self.body.roll()
            ));
        }
        Ok(())
    }
}

fmi2::export_fmu!(AgvBodyFmu);

#[cfg(test)]
mod tests;
