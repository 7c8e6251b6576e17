//! What the forward model shows after each step.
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

use serde::{Deserialize, Serialize};

use super::castor::MAX_CASTORS;
use super::dynamics::{Eval, Model};
use super::truck::TruckLoad;
use super::{state, wheel_contact, Body, BodyInputs, BodyStats, CastorLayout, State};
use crate::kinematics::Pose;
use crate::robot::CastorSide;

/// The outputs at the end of the last step.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub(super) struct Outputs {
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
    /// What the docked truck exchanges with the robot (`truck` module).
    pub(super) truck: TruckLoad,
    /// The truck's mass centre on the ground \[m\], world.
    pub(super) truck_position: [f64; 2],
}

/// `a` wrapped into `[−π, π)`.
pub(super) fn wrap(a: f64) -> f64 {
    use std::f64::consts::{PI, TAU};
    (a + PI).rem_euclid(TAU) - PI
}

impl Outputs {
    /// The outputs before the first refresh: everything zero but the heading.
    pub(super) fn at_heading(psi: f64) -> Self {
        Self { psi, ..Self::default() }
    }
}

impl Body {
    /// After a step: renormalises the quaternion, holds the kinematic
    /// castors' headings, checks the state, and computes the outputs.
    pub(super) fn refresh(&mut self, inputs: &BodyInputs) -> Result<(), String> {
        let e = self.model.evaluate_state(&self.state, inputs);
        self.refresh_with(inputs, &e)
    }

    /// [`Self::refresh`] with the evaluation `e` at the current state
    /// already made (the integrator's last). The quaternion's norm does not
    /// enter the forces (`Model::rotation`), so `e` holds before and after
    /// the renormalisation.
    pub(super) fn refresh_with(&mut self, inputs: &BodyInputs, e: &Eval) -> Result<(), String> {
        let t = self.t;
        let (castors, blocks) = (self.model.castors, self.model.blocks());
        let n = blocks.len();
        let mut y = [0.0; state::MAX_LEN];
        self.state.write(&mut y[..n], blocks);
        if let Some(i) = y[..n].iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "state {} = {} at t = {t} s is not finite",
                state::name(castors.layout, blocks, i),
                y[i]
            ));
        }
        let mut s = self.state;
        s.q = s.q.normalize();
        if !self.model.params.castor_friction {
            // Below the align speed the castor keeps its heading: following
            // the µm/s creep of a settling robot would swing it round.
            let align = self.model.params.align_speed;
            for j in (0..castors.count()).filter(|&j| e.castors.mount_speed[j] >= align) {
                let [c, sin] = e.castors.heading[j];
                s.swivel[j] += wrap(sin.atan2(c) - s.swivel[j]);
            }
        }
        self.state = s;
        for (i, depth) in e.depths(castors.count()).enumerate() {
            if depth.is_nan() || depth > self.model.params.max_penetration {
                let name = match i {
                    0 => "left wheel",
                    1 => "right wheel",
                    _ => castors.layout.name(i - 2),
                };
                return Err(format!(
                    "runaway penetration of the {name}: {depth} m (limit {} m) at t = {t} s",
                    self.model.params.max_penetration
                ));
            }
        }
        let pair_Fz = |side| castors.layout.pair(side).iter().map(|&j| e.castors.F_n[j]).sum();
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
                e.wheels.wheel[0].F_n,
                e.wheels.wheel[1].F_n,
                pair_Fz(CastorSide::Front),
                pair_Fz(CastorSide::Rear),
            ],
            castor_Fz: e.castors.F_n,
            slip: [e.wheels.wheel[0].slip, e.wheels.wheel[1].slip],
            friction_use: e.wheels.wheel.map(|w| {
                let grip = inputs.mu_scale * self.model.wheel_contact.mu_s * w.F_n;
                let traction = (w.force - wheel_contact::normal() * w.F_n).norm();
                if grip > 0.0 {
                    traction / grip
                } else {
                    0.0
                }
            }),
            truck: e.truck,
            truck_position: match (&self.model.truck, &self.model.towed) {
                (Some(docked), _) => docked.position(&s.r, &rot, &self.model.chassis.centre),
                (None, Some(_)) => [s.truck[0], s.truck[1]],
                (None, None) => [r_O.x, r_O.y],
            },
        };
        if self.wheel_lifted() && self.lift_off_time.is_none() {
            self.lift_off_time = Some(t);
        }
        if self.tipped_over() && self.tip_over_time.is_none() {
            self.tip_over_time = Some(t);
        }
        Ok(())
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

    /// Total mass \[kg\] (everything: `Robot::M_with_castors`, with the
    /// upper volume on its springs too).
    pub fn mass(&self) -> f64 {
        self.model.mass()
    }

    /// Deflection `[δ_x, δ_y, δ_z]` \[m\] of the upper volume's mass centre
    /// from its rigid place, chassis frame (`upper_volume` module); zero
    /// when rigid.
    pub fn delta(&self) -> [f64; 3] {
        self.state.delta.into()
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
