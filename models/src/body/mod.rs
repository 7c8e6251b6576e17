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
//! upper volume    0 / 3 rigid in the chassis (the default), or on three springs:
//!                     translation δ relative to the chassis, rotation locked
//! ```
//!
//! The state ([`State`], 19 numbers with the merged castors, 23 with four,
//! 6 more with the springs) is the chassis mass-centre position `r_G` and
//! velocity `v_G` in the world frame, the unit quaternion of its attitude,
//! its angular velocity `ω` in the chassis frame, the two spin rates, the
//! castors' swivel angles and rates, and the upper volume's deflection and
//! its rate. The integrator works on a vector of exactly the layout's
//! length (the right-hand side is generic over it, `dynamics`), so the
//! rigid merged layout's results do not depend on the other layouts'
//! existence: bit for bit those it gave before the springs were added.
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
//! whole contact load (force and `M_c`); each transmission line's angular
//! momentum relative to the chassis, `k θ'` with `k` from
//! [`Transmission::drive_momentum`](crate::robot::Transmission::drive_momentum),
//! changes at `k θ'' + ω × k θ'`, and the chassis supplies that:
//!
//! ```text
//! M_G += −k θ'' − ω × k θ'        per line, chassis frame
//! k    = [±n J_r, I_wyy, 0]       angular drive (the default): rotor axis x, mirrored
//! k    = [0, J_tot, 0]            coaxial_drive: the rotor lumped on the axle (Adams)
//! ```
//!
//! With `k = [0, J_tot, 0]` the pitch part is the full drive torque of eq.
//! 4.23 (`−τ − M_c·a`), as the Adams model has it; the angular drive's rotor
//! reacts about x instead (roll, cancelling for equal accelerations). `ω ×
//! k θ'` holds the wheel's gyroscopic moment (A.3's `I_wyy ω θ'` in the roll
//! balance) and the rotor's. So the chassis's and lines' total angular
//! momentum changes only by the external moments (`tests`' conservation
//! test). The spin equation leaves out the chassis's own angular
//! acceleration about `a` (and the rotor's about its axis), which is zero
//! but for the contacts' transients. No bearing friction: the Gearbox unit
//! has the transmission losses.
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
//! `b_c` and table 3.11's castor contact, and is lifted `castor.lift` above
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
//! # The upper volume's springs (ch. 4.1 item 4)
//!
//! See `upper_volume`. [`BodyParameters::springs`] (off by default) puts
//! the upper volume on three translational springs `k_x`, `k_y`, `k_z` with
//! dampers: its mass leaves the chassis (which keeps its rotational
//! inertia) and moves by `δ` against the springs. The defaults (5e5 N/m,
//! `ζ = 0.2`) put it 1.14 mm low at rest (`M_m g / k_z`) and 0.12 mm back
//! under 1 m/s²; test 4 ends 35 µm from the rigid body's end. With the same
//! stiffness on every axis the weight's repartition does not change in a
//! steady acceleration (the deflection lies along the apparent gravity);
//! a softer `k_x` moves load from the castor to the wheels, by the lever
//! rule (`tests_springs`).
//!
//! # The docked truck (ch. 4.5, 8.1)
//!
//! See `truck`. [`BodyParameters::cart`] (no mass by default: no truck)
//! docks the thesis's library or truck ([`crate::cart::Cart`]) on the
//! robot's rod: rigid in the plane, so its mass and yaw inertia join the
//! chassis's equations of motion through the rod's tip (Kane's method, a
//! 6 × 6 solve per evaluation), its weight on its own four frictionless,
//! self-aligning castors, whose loads follow from its balance. The inverse
//! model takes the same cart at the hitch (eq. 4.25): docked on a slope
//! the two agree on every load to 1e-3, and test 4 with a 260 kg truck
//! over the axle ends 27 mm from the nominal pose (`tests_truck`). With the
//! truck's mass centre behind the axle the robot under fixed torques is
//! unstable in yaw, as a Chaplygin sleigh driven backwards: a yaw
//! disturbance grows as `e^{σt}`, `σ = m a v / I` (1.1/s at 1 m/s with
//! 260 kg 0.5 m behind), so ch. 5's open-loop runs need the truck over the
//! axle; the closed loop holds it through the wheels.
//!
//! # The towed truck
//!
//! See `tow_bar`. With [`BodyParameters::tow_bar`] on, the same cart is a
//! planar body of its own (six more states) pulled through a spring-damper
//! between the robot's hitch and its eye, with an optional yaw spring (0:
//! a pin). The hitch must then stand off the robot. A stiff bar reproduces
//! the docked truck to 1 %, a soft undamped one rings at the two-mass
//! frequency, and a pinned truck with rolling resistance trails its robot
//! out of a turn (`tests_tow_bar`).
//!
//! # What the contacts' compliance shows
//!
//! The contacts are the thesis's Adams law (eq. 3.1, table 3.11): a driving
//! wheel under its own load is damped about critically, but the chassis
//! pitching on the soft castor contact is under-damped. After a torque step
//! the castor's load rings at about 5 Hz with a damping ratio of 0.22: it
//! overshoots its new level by half the step and settles to 10 % within
//! 0.3 s (the closed form of one damped contact, which `tests_ringing`
//! checks the body against). Test 4's start (1.3 N·m on each wheel) swings
//! it from 33 N to 7.5 N and back to 20 N before it settles at 15.5 N. A
//! step that leaves the castor less than about 5 N rings longer, as the
//! damping ramps to zero over the last `d = 0.1 mm` of penetration. The
//! wheels' loads and the path hardly feel it; a rigid contact would step
//! once.
//!
//! # Linearisation
//!
//! [`Body::cruising`] and [`Body::linearise`] (`linear`): the straight
//! cruise at zero torque and the right-hand side's Jacobian about it in a
//! minimal set of coordinates, for the analysis of the speed loop around
//! the robot (`loop_design::robot_plant`).
//!
//! # Left out
//!
//! The revolute-joint friction of eq. 3.4, the robot's castor wheels' spin
//! and rolling resistance, the truck's castors' swivel (they align
//! instantly, so nothing resists their turning), and, with the springs on,
//! the upper volume's rocking: its springs are translational and its
//! rotation is locked to the chassis's.
//!
//! # Validation
//!
//! The statics of test 1 and the open-loop runs of ch. 5 against the
//! inverse model are reported in the docs page `docs/body_validation.md`.
//!
//! # Layout
//!
//! The parameters beyond the robot set are in `parameters.rs`, the rest
//! state in `initialisation.rs`, the step and its errors in
//! `integration.rs`, the outputs in `outputs.rs`; the physics in `chassis`,
//! `wheel_contact`, `castor`, `upper_volume`, `truck`, `tow_bar` and
//! `dynamics`.

// Thesis symbols (J_tot, I_wyy, F_n, …) keep their capitals.
#![allow(non_snake_case)]

mod bogacki_shampine;
mod castor;
mod chassis;
mod dynamics;
mod ground_loads;
mod initialisation;
mod integration;
pub mod linear;
mod outputs;
mod parameters;
mod state;
mod tow_bar;
mod truck;
mod upper_volume;
mod wheel_contact;

#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_drive;
#[cfg(test)]
mod tests_four_castors;
#[cfg(test)]
mod tests_integrator;
#[cfg(test)]
mod tests_ringing;
#[cfg(test)]
mod tests_springs;
#[cfg(test)]
mod tests_tow_bar;
#[cfg(test)]
mod tests_truck;

pub use castor::CastorLayout;
pub use integration::{BodyInputs, BodyStats};
pub use linear::Linearisation;
pub use parameters::{BodyParameters, TowBar, UpperVolumeSprings};
pub use state::State;

use serde::{Deserialize, Serialize};

use dynamics::Model;
use outputs::Outputs;

/// The forward multibody model (module doc). `Clone` is a snapshot.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Body {
    model: Model,
    state: State,
    t: f64,
    /// Step size to try first in the next communication step \[s\].
    h_next: f64,
    out: Outputs,
    /// The ground loads at the end of the last step (`integration`). Part
    /// of a snapshot: loads computed anew at the restored state differ from
    /// them in the last bits (the state's quaternion is normalised once
    /// more), and a restored snapshot steps as the original, bit for bit.
    last: Option<integration::LastLoads>,
    stats: BodyStats,
    lift_off_time: Option<f64>,
    tip_over_time: Option<f64>,
}
