//! The forward multibody model of the robot with wheel–ground contact (thesis
//! ch. 3.4, the Adams model): the stand-in for the real robot, in which slip,
//! lateral slide, castor lift and tip-over happen when the physics says so.
//! The inverse model's wheel torques drive it open loop in ch. 5 (fig. 5.1).
//!
//! # Bodies and degrees of freedom
//!
//! ```text
//! chassis         6   base + upper volume + the wheels' and castors' masses, one rigid body
//! driving wheels  2   spin θ1', θ2' (L, R) on revolute joints along the chassis y axis
//! castors       2 / 4 swivel β about vertical joints (friction on; else kinematic):
//!                     front, rear (merged, the default) or FL, FR, RL, RR (four)
//! ```
//!
//! The state ([`State`], 19 numbers with the merged castors, 23 with four)
//! is the chassis mass-centre position `r_G` and velocity `v_G` in the world
//! frame, the unit quaternion of its attitude, its angular velocity `ω` in
//! the chassis frame, the two spin rates, and the castors' swivel angles and
//! rates. The integrator works on a vector of exactly the layout's length
//! (the right-hand side is generic over it, `dynamics`), so the merged
//! layout's results do not depend on the other layout's existence.
//!
//! # Frames and signs
//!
//! World: the ground plane is `z = 0`, `n = e_z` its normal; a slope is a
//! rotated gravity `g = Slope::gravity(g, 0)` (the plane frame's x axis is
//! the heading `psi = 0`, so the fall direction means what it means to the
//! inverse model). Chassis: origin at the logic centre (midpoint of the
//! wheel centres), x forward, y left, z up (robot module, table A.1); L is
//! the left wheel at `+b1`, R the right at `−b1`; `tau > 0` and `θ' > 0`
//! drive forward. `pitch > 0` is nose down (a right-hand turn about y, the
//! left), `roll > 0` left side up (about x).
//!
//! # Chassis
//!
//! Mass, mass centre and inertia tensor come from the robot set's parts by
//! the parallel-axis theorem (see `chassis`): 65.62 kg for the design robot
//! (`Robot::M_with_castors`). Newton–Euler about the mass centre:
//!
//! ```text
//! m v_G'            = Σ F + m g
//! I ω' + ω × I ω    = Σ M_G            (chassis frame)
//! q'                = ½ q ⊗ (0, ω)
//! ```
//!
//! # Driving wheels (eq. 4.18–4.23)
//!
//! Each wheel's spin rate `θ'` is relative to the chassis, with the whole
//! transmission line's inertia `J_tot = J_w + n² (J_mot + J_rid)`
//! (`Robot::J_tot`, eq. 4.18) in its spin equation only:
//!
//! ```text
//! J_tot θ'' = tau + M_c · a            (eq. 4.19 with M_c · a = −R f_cx on flat ground)
//! ```
//!
//! `M_c` is the ground's moment about the wheel centre, `a` the axle. The
//! chassis carries the wheel's mass and radial inertia and receives the
//! contact force, the part of `M_c` normal to the axle, the drive's reaction
//! `−tau a` (motor stator and gearbox housing are fixed to the base: eq.
//! 4.23 with the full torque, as the inverse model applies it), and the
//! wheel's own gyroscopic moment `−I_wyy θ' ω × a` (A.3's `I_wyy ω θ'` in the
//! roll balance). The reflected rotor inertia has no gyroscopic or pitch
//! term (DESIGN §5, table A.3), and the spin equation leaves out the
//! chassis's pitch acceleration (zero but for the contacts' transients). No
//! bearing friction: the Gearbox unit has the transmission losses.
//!
//! # Wheel–ground contact
//!
//! See `wheel_contact`: the lowest points of the two rim edges of each
//! cylinder (radius `R`, length `s_w`; a rolled wheel touches with an edge),
//! the normal force of eq. 3.1 ([`crate::robot::Contact::normal_force`],
//! table 3.11's driving-wheel set) shared by the edges, Coulomb friction
//! with stiction on the full 2-D slip of the contact point scaled by the
//! input `mu_scale`, and the vertical friction torque of test 5b about `n`
//! from the robot's yaw rate.
//!
//! # Castors
//!
//! See `castor`. [`BodyParameters::castor_layout`] chooses between the
//! thesis's merged castors (the default: one front and one rear on the
//! longitudinal axis at `±L1`, table 3.6) and the real robot's four, a pair
//! at each end at `(d ± L1, ±castor_y)` (default `castor_y = 0.19 m`, from
//! the base's size), each with half a merged castor's mass and inertias so
//! that the chassis weighs the same 65.62 kg. Each castor has the trail
//! `b_c` and table 3.11's castor contact, and is lifted `castor_lift` above
//! the plane of the driving wheels, so that the front castors and the rear
//! ones never touch together. With four castors the robot stands on four
//! contacts, the two driving wheels and the lower pair: hyperstatic for
//! rigid bodies, shared here by the contacts' compliance, so both castors
//! of the pair touch unless the chassis rolls by about 1.4 mrad (the lift
//! is the same for both and does not separate them). Castor friction
//! ([`BodyParameters::castor_friction`]) is lateral only (the wheel rolls
//! freely) and self-aligns each castor through the trail; off (ch. 5, the
//! default) a castor carries only its normal force and trails the motion of
//! its mount kinematically.
//!
//! # Initial state
//!
//! [`Body::new`] puts the robot at rest at a pose on the plane with the
//! static loads of the inverse model (`InverseModel::solve` at rest, with
//! the slope's gravity at that heading): each contact at
//! `Contact::static_penetration` of its load, solved for the chassis
//! height, roll and pitch on the model's own geometry (Newton iteration),
//! the castors trailing; with four castors the pair's mean penetration is
//! that of half the merged castor's load (three unknowns cannot set four
//! contacts: the roll shares the pair). What remains to settle is the
//! difference of the two models (the castors' 0.4 kg, the trail, the
//! pair's share): about 2 N, settled
//! within 0.5 s (the chassis's pitch on the soft castor contact is the
//! slowest mode).
//!
//! # Integration
//!
//! [`Body::step`] holds the inputs over a communication step `h` and
//! integrates with the embedded Dormand–Prince 5(4) pair with PI step-size
//! control of the `ode_solvers` crate (0.6, `Dopri5`, Hairer's DOPRI5: error
//! norm `√(mean((err_i/(atol + rtol |y_i|))²)) <= 1`), without its
//! stiffness detection. The contacts make the problem mildly stiff: the
//! stiction branch of the friction law is a damper of `1.5 μ_s F_n / v_s ≈
//! 27 kN·s/m` at each driving wheel, which couples spin and chassis at about
//! −2100 1/s, and the contact's vertical modes are at −130…−200 1/s (contact
//! module). DOPRI5 is stable to `h |λ| ≈ 3.3`, i.e. to steps of about 1.5
//! ms (with 10 ms communication steps it takes about 1.25 ms), so a 1 ms
//! communication step is usually one internal step. With castor friction
//! on, the swivel's stiction (`1.5 μ_s F_n b_c² / (v_s I_czz) ≈ 7400 1/s`,
//! the same with four castors: each has half the load and half the
//! inertia) brings the steps down to about 0.6 ms. The step size is carried
//! from one communication step to the next. The crate has no hook to change
//! the state between accepted steps, so the attitude quaternion is
//! renormalised after every communication step, and the right-hand side
//! uses the normalised quaternion for the rotation (its norm's drift inside
//! a step has no effect on the physics).
//!
//! Tolerances ([`BodyParameters::rtol`], [`BodyParameters::atol`]):
//! `rtol = 1e-6`, `atol = 1e-8` (positions in m, velocities in m/s, angles
//! in rad). The steps they allow are longer than those the communication
//! step (`h_max = h`) and stability already impose, so the results hardly
//! depend on them: halving both moves the end pose of a 10 s run of ch. 5
//! test 4 (1 ms steps, inverse-model torques) by 3e-12 m, and of the tests'
//! 0.5 s acceleration by 3e-16 m; even `rtol = 1e-4`, `atol = 1e-6` stays
//! within 4e-10 m of `1e-9`/`1e-11`, and with 10 ms communication steps
//! (stability-bound internal steps of about 1.25 ms) within 4e-9 m. The
//! issue asks for under 1 mm.
//!
//! `step` counts accepted and rejected steps and right-hand-side
//! evaluations ([`Body::stats`]); each communication step also evaluates the
//! forces once at its end for the outputs.
//!
//! # Errors
//!
//! A non-finite input or step size, a failed integration (which a NaN in
//! the right-hand side causes), a non-finite state after a step, or a
//! penetration beyond [`BodyParameters::max_penetration`] (5 cm, a hundred
//! times the static ones) is an `Err` that names the quantity and the time;
//! the body then keeps the state it had before the step, so its outputs are
//! never garbage.
//!
//! # Outputs
//!
//! Wheel spin rates, the planar pose `(x, y, psi)` of the logic centre (psi
//! continuous, not wrapped), its forward speed `v` along the heading and the
//! yaw rate `omega` about `n`, the normal forces `Fz_L`, `Fz_R`,
//! `Fz_front`, `Fz_rear` (the pairs' totals with four castors), each
//! castor's ([`Body::castor_Fz`]) and the real robot's four castors'
//! ([`Body::Fz_castors`]: with the merged layout half a merged castor's on
//! each castor of its pair), the slip speeds `slip_L`, `slip_R` (magnitude of
//! the contact point's slip velocity), pitch and roll, and two Booleans:
//! a driving wheel has lifted off (zero normal force), the robot has tipped
//! over (tilt of the chassis z axis from `n` beyond
//! [`BodyParameters::tip_angle`]). The first time of each is kept
//! ([`Body::lift_off_time`], [`Body::tip_over_time`]).
//!
//! # Statics of the design robot (test 1)
//!
//! Settled at rest on flat ground (`tests::statics_agree_with_the_inverse_model`),
//! against the inverse model (`InverseModel::solve` at rest):
//!
//! ```text
//!                 body [N]    inverse [N]   difference
//! Fz_L            297.10      296.26        +0.28 %
//! Fz_R            313.53      312.84        +0.22 %
//! Fz_front         33.10       30.71        +7.8 %  (32.91 N at the body's contact: +0.58 %)
//! Fz_rear           0           —           hangs clear
//! sum             643.73      639.81        = M_with_castors g = 65.62 · 9.81
//! ```
//!
//! The front castor touches, trailing inward: its contact is `b_c` behind
//! its swivel axis, 21.23 cm ahead of the wheels' contacts (21.25 cm less
//! the pitch's share), so the inverse model's moment gives `30.71 · L1 /
//! 0.2123 = 32.91 N`, the issue's "about 32.9 N". The body's castor carries
//! 0.58 % more: the chassis pitches 2.72 mrad nose down onto it, which
//! moves the mass centre (57 mm above the axle) 0.15 mm forward, less the
//! castors' own 0.4 kg trailing behind their axes. The wheels carry the
//! castors' 3.9 N that the inverse model leaves out. The chassis rolls 41
//! µrad (the heavier right wheel sinks deeper). The castor lift sets the
//! pitch: with 1 mm it is 5.1 mrad and the castor carries 33.54 N (+1.8 %),
//! hence the default of 0.5 mm (see `castor`).
//!
//! With four castors (`tests_four_castors`) the front pair carries 32.90 N
//! (−0.61 % on the merged castor's 33.10 N), 15.94 N on the left and 16.96
//! N on the right castor: the mass centre is 6.4 mm right of the axis, and
//! the chassis's roll, which sets the driving wheels' difference, presses
//! the right castor deeper than the left, as a rigid chassis on compliant
//! contacts must. The wheels carry 297.58 and 313.25 N; the sum is the
//! weight. With castor friction off a castor keeps its heading while its
//! mount moves slower than `align_speed`, so the settling robot's µm/s
//! creep leaves it trailing.
//!
//! # Open loop against the inverse model (ch. 5)
//!
//! Driven by the inverse model's torques (systems/validation_ch5.toml, the
//! orchestrator's `validation_ch5` tests), the body ends tests 2 and 3
//! 0.37 % short of the nominal distance and tests 4 and 6a-6d 0.22-0.27 %
//! off with the heading 0.21-0.22° behind. The shortfall is the castors'
//! 0.4 kg, which the body carries and the inverse model leaves out (test
//! 1's 65.6 against 65.2 kg): the straight-line inertia `m + 2 J_tot/R²` is
//! 107.4 kg against 107.0 kg, and the castors at `±L1` add 0.7 % to the
//! yaw inertia the turn needs. The trailing castor's longer arm moves its
//! load by 2 N (above). None of these is a defect of either model; a closed
//! loop (issue 6) removes them.
//!
//! # Linearisation
//!
//! [`Body::cruising`] and [`Body::linearise`] (`linear`): the straight
//! cruise at zero torque and the right-hand side's Jacobian about it in a
//! minimal set of coordinates, for the analysis of the speed loop around
//! the robot (`control::robot_plant`).
//!
//! # Left out
//!
//! The revolute-joint friction of eq. 3.4, the castor wheels' spin and rolling
//! resistance, a towed cart (DESIGN §5 lists one among AgvBody's
//! parameters), and the upper volume's springs of ch. 4.1 item 4 (rigid
//! here, as in the thesis's Adams model).

// Thesis symbols (J_tot, I_wyy, F_n, …) keep their capitals.
#![allow(non_snake_case)]

mod castor;
mod chassis;
mod dynamics;
pub mod linear;
mod state;
mod wheel_contact;

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_four_castors;

pub use castor::CastorLayout;
pub use linear::Linearisation;
pub use state::State;

use nalgebra::{SVector, UnitQuaternion, Vector3};
use ode_solvers::{Dopri5, OutputType};
use serde::{Deserialize, Serialize};

use castor::MAX_CASTORS;
use dynamics::{Model, Rhs};

use crate::inverse::{InverseModel, Slope, Tow};
use crate::kinematics::Pose;
use crate::robot::{CastorSide, Robot};
use crate::trajectory::Motion;

/// Most internal steps in one communication step before it is an error.
const MAX_STEPS: u32 = 100_000;

/// What the forward model needs beyond the robot set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BodyParameters {
    /// The ground plane's slope (angle and world fall direction).
    pub slope: Slope,
    /// The castors: the thesis's merged pair (default) or the real robot's
    /// four (`castor` module).
    pub castor_layout: CastorLayout,
    /// Lateral half-spacing `y_c` \[m\] of each pair of the four-castor
    /// layout: the castors' swivel axes at `y = ±castor_y` (`castor` module).
    pub castor_y: f64,
    /// Castor friction (lateral, self-aligning) on. Ch. 5 has it off.
    pub castor_friction: bool,
    /// Castor lift `ℓ` \[m\]: clearance of a castor above the plane of the
    /// undeformed driving wheels with the chassis level (`castor` module).
    pub castor_lift: f64,
    /// Height `H` \[m\] of the column that approximates the upper volume's
    /// roll and pitch inertia (`chassis` module): table 3.8's `L_BS`.
    pub upper_volume_height: f64,
    /// Speed `v_a` \[m/s\] below which a castor without friction keeps its
    /// heading (`castor` module).
    pub align_speed: f64,
    /// Relative tolerance of the integrator \[1\].
    pub rtol: f64,
    /// Absolute tolerance of the integrator (SI units of each state).
    pub atol: f64,
    /// Penetration \[m\] beyond which a contact has run away (an error).
    pub max_penetration: f64,
    /// Tilt \[rad\] of the chassis beyond which the robot has tipped over.
    pub tip_angle: f64,
}

impl Default for BodyParameters {
    /// Flat ground, the merged castors (`castor_y = 0.19 m` for the four),
    /// castor friction off (ch. 5), 0.5 mm lift, `H = 0.372 m`, `v_a = 1
    /// mm/s`, `rtol = 1e-6`, `atol = 1e-8` (module doc), 5 cm, 30°.
    fn default() -> Self {
        Self {
            slope: Slope::default(),
            castor_layout: CastorLayout::Merged,
            castor_y: 0.19,
            castor_friction: false,
            castor_lift: 0.5e-3,
            upper_volume_height: 0.372,
            align_speed: 1e-3,
            rtol: 1e-6,
            atol: 1e-8,
            max_penetration: 0.05,
            tip_angle: 30f64.to_radians(),
        }
    }
}

impl BodyParameters {
    /// Checks the slope, positive castor spacing, lift, height, speed,
    /// tolerances and limits (tip angle in (0, π/2]); the error names the
    /// parameter.
    pub fn validate(&self) -> Result<(), String> {
        self.slope.validate()?;
        crate::positive("castor_y", self.castor_y)?;
        crate::positive("castor_lift", self.castor_lift)?;
        crate::positive("upper_volume_height", self.upper_volume_height)?;
        crate::positive("align_speed", self.align_speed)?;
        crate::positive("rtol", self.rtol)?;
        crate::positive("atol", self.atol)?;
        crate::positive("max_penetration", self.max_penetration)?;
        crate::require(
            self.tip_angle > 0.0 && self.tip_angle <= std::f64::consts::FRAC_PI_2,
            "tip_angle",
            self.tip_angle,
            "in (0, pi/2]",
        )
    }
}

/// The inputs, held over a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct BodyInputs {
    /// Torque on the left wheel \[N·m\] (wheel side), positive forward.
    pub tau_L: f64,
    /// Torque on the right wheel \[N·m\].
    pub tau_R: f64,
    /// Scale of the driving wheels' friction \[1\] (1: table 3.11's).
    pub mu_scale: f64,
}

impl Default for BodyInputs {
    /// No torque, full grip.
    fn default() -> Self {
        Self { tau_L: 0.0, tau_R: 0.0, mu_scale: 1.0 }
    }
}

impl BodyInputs {
    /// Finite torques, `mu_scale` finite and `>= 0`; the error names the
    /// input and the time `t` \[s\].
    fn validate(&self, t: f64) -> Result<(), String> {
        for (name, value) in [("tau_L", self.tau_L), ("tau_R", self.tau_R)] {
            if !value.is_finite() {
                return Err(format!("AgvBody: input {name} = {value} at t = {t} s is not finite"));
            }
        }
        if !(self.mu_scale.is_finite() && self.mu_scale >= 0.0) {
            return Err(format!(
                "AgvBody: input mu_scale = {} at t = {t} s must be finite and >= 0",
                self.mu_scale
            ));
        }
        Ok(())
    }
}

/// Integrator work since the start.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct BodyStats {
    /// Communication steps taken.
    pub communication_steps: u64,
    /// Accepted internal steps.
    pub accepted_steps: u64,
    /// Rejected internal steps.
    pub rejected_steps: u64,
    /// Right-hand-side evaluations by the integrator.
    pub rhs_evaluations: u64,
}

/// The outputs at the end of the last step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
struct Outputs {
    x: f64,
    y: f64,
    psi: f64,
    v: f64,
    omega: f64,
    pitch: f64,
    roll: f64,
    tilt: f64,
    /// Normal forces \[N\]: left and right wheel, front and rear castor pair.
    Fz: [f64; 4],
    /// Normal force \[N\] of each castor of the layout.
    castor_Fz: [f64; MAX_CASTORS],
    slip: [f64; 2],
    /// Friction-circle use of the driving wheels \[1\].
    friction_use: [f64; 2],
}

/// `a` wrapped into `[−π, π)`.
fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    (a + PI).rem_euclid(TAU) - PI
}

/// The forward multibody model (module doc). `Clone` is a snapshot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Body {
    model: Model,
    state: State,
    t: f64,
    /// Step size to try first in the next communication step \[s\].
    h_next: f64,
    out: Outputs,
    stats: BodyStats,
    lift_off_time: Option<f64>,
    tip_over_time: Option<f64>,
}

impl Body {
    /// The robot at rest at `start` on the slope of `params`, settled at the
    /// static penetrations of the inverse model's loads (module doc), at
    /// time 0.
    pub fn new(robot: &Robot, params: BodyParameters, start: Pose) -> Result<Self, String> {
        robot.validate()?;
        params.validate()?;
        let model = Model::new(robot, params)?;
        let rest = InverseModel::new(robot).solve(
            &Motion::default(),
            params.slope.gravity(robot.g, start.psi),
            &Tow::default(),
        );
        let f = &rest.forces;
        let side = if rest.castor_front { CastorSide::Front } else { CastorSide::Rear };
        // The merged castor's load, shared by the castors of its pair.
        let pair = model.castors.layout.pair(side);
        let (wc, cc) = (&model.wheel_contact, &model.castor_contact);
        let target = [
            wc.static_penetration(f.f_c1[2]),
            wc.static_penetration(f.f_c2[2]),
            cc.static_penetration(f.f_t3z / pair.len() as f64),
        ];
        let b1 = model.wheel_centres[0].y;
        let x_c = model.castors.wheel(pair[0], 0.0).0.x;
        // Logic-centre height, roll, pitch: Newton on the linearised
        // penetrations δ_L = A − h − b1 roll, δ_R = A − h + b1 roll,
        // δ_c = B − h + x_c pitch (δ_c the pair's mean), evaluated on the
        // model's own geometry.
        let (mut h, mut roll, mut pitch) = (model.R - 0.5 * (target[0] + target[1]), 0.0, 0.0);
        let mut state = Self::rest_state(&model, start, h, roll, pitch);
        for _ in 0..50 {
            let e = model.evaluate_state(&state, &BodyInputs::default());
            let castor: f64 = pair.iter().map(|&j| cc.static_penetration(e.castor_F_n[j])).sum();
            let now = [
                wc.static_penetration(e.wheels[0].F_n),
                wc.static_penetration(e.wheels[1].F_n),
                castor / pair.len() as f64,
            ];
            let err = [0, 1, 2].map(|i| target[i] - now[i]);
            if err.iter().all(|e| e.abs() < 1e-13) {
                break;
            }
            let dh = -0.5 * (err[0] + err[1]);
            h += dh;
            roll += (err[1] - err[0]) / (2.0 * b1);
            pitch += (err[2] + dh) / x_c;
            state = Self::rest_state(&model, start, h, roll, pitch);
        }
        let mut body = Self {
            model,
            state,
            t: 0.0,
            h_next: f64::INFINITY,
            out: Outputs { psi: start.psi, ..Outputs::default() },
            stats: BodyStats::default(),
            lift_off_time: None,
            tip_over_time: None,
        };
        body.refresh(&BodyInputs::default())?;
        Ok(body)
    }

    /// The state at rest with the logic centre at `start` (x, y) and height
    /// `h` \[m\], heading `start.psi`, roll and pitch \[rad\], castors trailing.
    fn rest_state(model: &Model, start: Pose, h: f64, roll: f64, pitch: f64) -> State {
        let q = UnitQuaternion::from_euler_angles(roll, pitch, start.psi);
        let r_O = Vector3::new(start.x, start.y, h);
        State {
            r: r_O + q * model.chassis.centre,
            q: q.into_inner(),
            v: Vector3::zeros(),
            w: Vector3::zeros(),
            spin: [0.0; 2],
            swivel: [0.0; MAX_CASTORS],
            swivel_rate: [0.0; MAX_CASTORS],
        }
    }

    /// Sets the castors' swivel angles \[rad\] (0: trailing for forward
    /// travel), one per castor of the layout in the `castor` module's order
    /// (merged: front, rear; four: FL, FR, RL, RR), and their rates to
    /// zero, e.g. to start a castor turned away.
    pub fn set_swivel(&mut self, angles: &[f64]) -> Result<(), String> {
        let layout = self.model.castors.layout;
        if angles.len() != layout.count() {
            return Err(format!(
                "AgvBody: set_swivel: {} angles for the {} castors of castor_layout {layout:?}",
                angles.len(),
                layout.count()
            ));
        }
        for (j, &value) in angles.iter().enumerate() {
            crate::require(
                value.is_finite(),
                &format!("{} swivel", layout.name(j)),
                value,
                "finite",
            )?;
        }
        self.state.swivel[..angles.len()].copy_from_slice(angles);
        self.state.swivel_rate = [0.0; MAX_CASTORS];
        self.refresh(&BodyInputs::default())
    }

    /// Integrates over one communication step of `h` \[s\] with `inputs`
    /// held. On error the body keeps the state it had (module doc).
    pub fn step(&mut self, inputs: BodyInputs, h: f64) -> Result<(), String> {
        inputs.validate(self.t)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("AgvBody: step size h = {h} s at t = {} s must be > 0", self.t));
        }
        let t_end = self.t + h;
        let (state, stats, h_next) = match self.model.castors.layout {
            CastorLayout::Merged => {
                self.integrate::<{ state::len(CastorLayout::Merged.count()) }>(inputs, t_end, h)?
            }
            CastorLayout::Four => {
                self.integrate::<{ state::len(CastorLayout::Four.count()) }>(inputs, t_end, h)?
            }
        };
        let saved = (self.state, self.t, self.out, self.h_next);
        self.state = state;
        self.t = t_end;
        self.h_next = h_next;
        if let Err(e) = self.refresh(&inputs) {
            (self.state, self.t, self.out, self.h_next) = saved;
            return Err(e);
        }
        self.stats.communication_steps += 1;
        self.stats.accepted_steps += u64::from(stats.accepted_steps);
        self.stats.rejected_steps += u64::from(stats.rejected_steps);
        self.stats.rhs_evaluations += u64::from(stats.num_eval);
        Ok(())
    }

    /// DOPRI5 from the current state to `t_end` with `inputs` held and steps
    /// of at most `h` \[s\], on the state vector of length `S` (the layout's):
    /// the end state, the integrator's counts, and the step to try next.
    fn integrate<const S: usize>(
        &self,
        inputs: BodyInputs,
        t_end: f64,
        h: f64,
    ) -> Result<(State, ode_solvers::dop_shared::Stats, f64), String> {
        let p = self.model.params;
        let rhs = Rhs { model: &self.model, inputs };
        let h0 = self.h_next.min(h);
        let y0: SVector<f64, S> = self.state.to_vector();
        let mut solver = Dopri5::from_param(
            rhs,
            self.t,
            t_end,
            h,
            y0,
            p.rtol,
            p.atol,
            0.9,
            0.04,
            0.2,
            10.0,
            h,
            h0,
            MAX_STEPS,
            u32::MAX,
            OutputType::Sparse,
        );
        let stats = solver.integrate().map_err(|e| self.diagnose(&inputs, &e.to_string()))?;
        let ts = solver.x_out();
        let n = ts.len();
        let last = if n >= 2 { ts[n - 1] - ts[n - 2] } else { h };
        let before = if n >= 3 { ts[n - 2] - ts[n - 3] } else { last };
        let y = solver.y_out().last().expect("the integrator stores the end state");
        Ok((State::from_vector(y), stats, 1.2 * last.max(before)))
    }

    /// After a step: renormalises the quaternion, holds the kinematic
    /// castors' headings, checks the state, and computes the outputs.
    fn refresh(&mut self, inputs: &BodyInputs) -> Result<(), String> {
        let t = self.t;
        let castors = self.model.castors;
        let n = state::len(castors.count());
        let mut y = [0.0; state::MAX_LEN];
        self.state.write(&mut y[..n], castors.count());
        if let Some(i) = y[..n].iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "AgvBody: state {} = {} at t = {t} s is not finite",
                state::name(castors.layout, i),
                y[i]
            ));
        }
        let mut s = self.state;
        s.q = s.q.normalize();
        let e = self.model.evaluate_state(&s, inputs);
        if !self.model.params.castor_friction {
            // Below the align speed the castor keeps its heading: following
            // the µm/s creep of a settling robot would swing it round.
            let align = self.model.params.align_speed;
            for j in (0..castors.count()).filter(|&j| e.mount_speed[j] >= align) {
                let [c, sin] = e.heading[j];
                s.swivel[j] += wrap(sin.atan2(c) - s.swivel[j]);
            }
        }
        self.state = s;
        for (i, depth) in e.depth[..2 + castors.count()].iter().copied().enumerate() {
            if depth.is_nan() || depth > self.model.params.max_penetration {
                let name = match i {
                    0 => "left wheel",
                    1 => "right wheel",
                    _ => castors.layout.name(i - 2),
                };
                return Err(format!(
                    "AgvBody: runaway penetration of the {name}: {depth} m (limit {} m) at t = {t} s",
                    self.model.params.max_penetration
                ));
            }
        }
        let pair_Fz = |side| castors.layout.pair(side).iter().map(|&j| e.castor_F_n[j]).sum();
        let rot = Model::rotation(&s);
        let r_O = s.r - rot * self.model.chassis.centre;
        let w = rot * s.w;
        let v_O = s.v + w.cross(&(r_O - s.r));
        let (ex, ey) = (rot[(0, 0)], rot[(1, 0)]);
        let norm = ex.hypot(ey);
        self.out = Outputs {
            x: r_O.x,
            y: r_O.y,
            psi: self.out.psi + wrap(ey.atan2(ex) - self.out.psi),
            v: (v_O.x * ex + v_O.y * ey) / norm,
            omega: w.z,
            pitch: (-rot[(2, 0)]).clamp(-1.0, 1.0).asin(),
            roll: rot[(2, 1)].atan2(rot[(2, 2)]),
            tilt: rot[(2, 2)].clamp(-1.0, 1.0).acos(),
            Fz: [
                e.wheels[0].F_n,
                e.wheels[1].F_n,
                pair_Fz(CastorSide::Front),
                pair_Fz(CastorSide::Rear),
            ],
            castor_Fz: e.castor_F_n,
            slip: [e.wheels[0].slip, e.wheels[1].slip],
            friction_use: e.wheels.map(|w| {
                let grip = inputs.mu_scale * self.model.wheel_contact.mu_s * w.F_n;
                let traction = (w.force - wheel_contact::normal() * w.F_n).norm();
                if grip > 0.0 {
                    traction / grip
                } else {
                    0.0
                }
            }),
        };
        if self.wheel_lifted() && self.lift_off_time.is_none() {
            self.lift_off_time = Some(t);
        }
        if self.tipped_over() && self.tip_over_time.is_none() {
            self.tip_over_time = Some(t);
        }
        Ok(())
    }

    /// The error for a failed integration from the current state: the
    /// integrator's reason and the first non-finite rate there, if any.
    fn diagnose(&self, inputs: &BodyInputs, reason: &str) -> String {
        let castors = self.model.castors;
        let n = state::len(castors.count());
        let mut rates = [0.0; state::MAX_LEN];
        let e = self.model.evaluate_state(&self.state, inputs);
        e.rates.write(&mut rates[..n], castors.count());
        let culprit = match rates[..n].iter().position(|v| !v.is_finite()) {
            Some(i) => {
                format!("; the rate of the {} is {}", state::name(castors.layout, i), rates[i])
            }
            None => String::new(),
        };
        format!("AgvBody: integration failed in the step from t = {} s: {reason}{culprit}", self.t)
    }

    /// Time \[s\].
    pub fn time(&self) -> f64 {
        self.t
    }

    /// The state.
    pub fn state(&self) -> State {
        self.state
    }

    /// The castor layout.
    pub fn castor_layout(&self) -> CastorLayout {
        self.model.castors.layout
    }

    /// Integrator work since the start.
    pub fn stats(&self) -> BodyStats {
        self.stats
    }

    /// Total mass of the chassis \[kg\] (everything: `Robot::M_with_castors`).
    pub fn mass(&self) -> f64 {
        self.model.chassis.mass
    }

    /// Gravity \[m/s²\] in the world (plane) frame.
    pub fn gravity(&self) -> [f64; 3] {
        self.model.gravity.into()
    }

    /// Left wheel spin rate `omega_L` \[rad/s\] relative to the chassis.
    pub fn omega_L(&self) -> f64 {
        self.state.spin[0]
    }

    /// Right wheel spin rate `omega_R` \[rad/s\].
    pub fn omega_R(&self) -> f64 {
        self.state.spin[1]
    }

    /// Logic centre's position `x` \[m\] on the plane.
    pub fn x(&self) -> f64 {
        self.out.x
    }

    /// Logic centre's position `y` \[m\] on the plane.
    pub fn y(&self) -> f64 {
        self.out.y
    }

    /// Heading `psi` \[rad\] of the chassis x axis on the plane, continuous.
    pub fn psi(&self) -> f64 {
        self.out.psi
    }

    /// The planar pose `(x, y, psi)`.
    pub fn pose(&self) -> Pose {
        Pose { x: self.out.x, y: self.out.y, psi: self.out.psi }
    }

    /// Forward speed `v` \[m/s\] of the logic centre along the heading.
    pub fn v(&self) -> f64 {
        self.out.v
    }

    /// Yaw rate `omega` \[rad/s\] about the plane normal.
    pub fn omega(&self) -> f64 {
        self.out.omega
    }

    /// Normal force `Fz_L` \[N\] on the left wheel.
    pub fn Fz_L(&self) -> f64 {
        self.out.Fz[0]
    }

    /// Normal force `Fz_R` \[N\] on the right wheel.
    pub fn Fz_R(&self) -> f64 {
        self.out.Fz[1]
    }

    /// Normal force `Fz_front` \[N\] on the front castor (the front pair's
    /// total with four castors).
    pub fn Fz_front(&self) -> f64 {
        self.out.Fz[2]
    }

    /// Normal force `Fz_rear` \[N\] on the rear castor (the rear pair's
    /// total with four castors).
    pub fn Fz_rear(&self) -> f64 {
        self.out.Fz[3]
    }

    /// Normal force \[N\] on each castor of the layout, in the `castor`
    /// module's order (merged: front, rear; four: FL, FR, RL, RR).
    pub fn castor_Fz(&self) -> &[f64] {
        &self.out.castor_Fz[..self.model.castors.count()]
    }

    /// Normal forces `[Fz_FL, Fz_FR, Fz_RL, Fz_RR]` \[N\] on the real robot's
    /// four castors: the four-castor layout's own; with the merged layout
    /// each castor of a pair carries half of its merged castor's force (the
    /// symmetric pair the thesis merges).
    pub fn Fz_castors(&self) -> [f64; 4] {
        self.model.castors.layout.real_castor_loads(&self.out.castor_Fz)
    }

    /// Slip speed `slip_L` \[m/s\] of the left wheel's contact point.
    pub fn slip_L(&self) -> f64 {
        self.out.slip[0]
    }

    /// Slip speed `slip_R` \[m/s\] of the right wheel's contact point.
    pub fn slip_R(&self) -> f64 {
        self.out.slip[1]
    }

    /// Friction-circle use `|F_t| / (mu_scale μ_s F_n)` \[1\] of the left
    /// wheel: the share of the grip the contact uses, 1 at the friction
    /// law's peak (slip speed `v_s`); 0 for a lifted wheel.
    pub fn use_L(&self) -> f64 {
        self.out.friction_use[0]
    }

    /// Friction-circle use \[1\] of the right wheel, as [`Self::use_L`].
    pub fn use_R(&self) -> f64 {
        self.out.friction_use[1]
    }

    /// Pitch \[rad\], positive nose down.
    pub fn pitch(&self) -> f64 {
        self.out.pitch
    }

    /// Roll \[rad\], positive left side up.
    pub fn roll(&self) -> f64 {
        self.out.roll
    }

    /// Swivel angles \[rad\] of the castors of the layout, in the `castor`
    /// module's order (0: trailing for forward travel).
    pub fn swivel(&self) -> &[f64] {
        &self.state.swivel[..self.model.castors.count()]
    }

    /// A driving wheel has no normal force now.
    pub fn wheel_lifted(&self) -> bool {
        self.out.Fz[0] <= 0.0 || self.out.Fz[1] <= 0.0
    }

    /// The chassis is tilted beyond `tip_angle` from the plane normal.
    pub fn tipped_over(&self) -> bool {
        self.out.tilt > self.model.params.tip_angle
    }

    /// When a driving wheel first lifted off \[s\], if it has.
    pub fn lift_off_time(&self) -> Option<f64> {
        self.lift_off_time
    }

    /// When the robot first tipped over \[s\], if it has.
    pub fn tip_over_time(&self) -> Option<f64> {
        self.tip_over_time
    }
}
