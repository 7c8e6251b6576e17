//! What the ground exerts on the robot at one state, before the motors'
//! torques enter: the driving wheels' contact loads ([`WheelLoads`]) and
//! the castors' ([`CastorLoads`]), each summed into a force and a moment
//! about the chassis's mass centre (the contacts of `wheel_contact` and
//! `castor`).
//!
//! They are apart from the accelerations (`dynamics`) because they are
//! most of an evaluation's cost and depend on less: the wheels' on the
//! chassis's motion, the spins and `mu_scale`; the castors' on the
//! chassis's motion and the swivels. A communication step's first stage
//! reuses those of the last step's end where their arguments are unchanged
//! (`integration`).

// Thesis symbols (F_n, M_s, …) keep their capitals.
#![allow(non_snake_case)]

use nalgebra::Vector3;
use serde::{Deserialize, Serialize};

use super::castor::{trailing_heading, MAX_CASTORS};
use super::chassis::ChassisMotion;
use super::dynamics::Model;
use super::wheel_contact::{driving_wheel, normal, Rim, WheelLoad};
use super::State;

/// The ground's loads on the two driving wheels.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(super) struct WheelLoads {
    /// Left, right.
    pub(super) wheel: [WheelLoad; 2],
    /// The ground's moment about each wheel centre along its axle, `M_c · a`
    /// \[N·m\] (eq. 4.19).
    pub(super) M_axle: [f64; 2],
    /// Their sum \[N\] and moment about the mass centre \[N·m\], world axes.
    pub(super) force: Vector3<f64>,
    pub(super) moment: Vector3<f64>,
    /// Deepest penetration \[m\] of each.
    pub(super) depth: [f64; 2],
}

/// The ground's loads on the castors.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(super) struct CastorLoads {
    /// Their sum \[N\] and moment about the mass centre \[N·m\], world axes;
    /// with castor friction, without the swivels' moments (those turn the
    /// castors, `M_s` below, and reach the chassis through the swivel
    /// joints: the moment has `−M_s k` for each).
    pub(super) force: Vector3<f64>,
    pub(super) moment: Vector3<f64>,
    /// The friction's moment `M_s` \[N·m\] about each swivel axis.
    pub(super) M_s: [f64; MAX_CASTORS],
    /// Normal forces \[N\] (castor indices of the `castor` module).
    pub(super) F_n: [f64; MAX_CASTORS],
    /// Deepest penetration \[m\] of each.
    pub(super) depth: [f64; MAX_CASTORS],
    /// Headings `[cos β, sin β]` used.
    pub(super) heading: [[f64; 2]; MAX_CASTORS],
    /// Planar speed \[m/s\] of each castor's mount (castor friction off).
    pub(super) mount_speed: [f64; MAX_CASTORS],
}

impl Model {
    /// The driving wheels' contacts and spin moments at state `s` with
    /// chassis motion `m`, friction scaled by `mu_scale`.
    #[inline]
    pub(super) fn wheel_loads(&self, s: &State, m: &ChassisMotion, mu_scale: f64) -> WheelLoads {
        let axle: Vector3<f64> = m.rot.column(1).into_owned();
        let (mut force, mut moment) = (Vector3::zeros(), Vector3::zeros());
        let (mut M_axle, mut depth) = ([0.0; 2], [0.0; 2]);
        let wheel = [0, 1].map(|i| {
            let rim = Rim::new(m.point(&self.wheel_centres[i]), axle, self.R, self.half_width);
            depth[i] = rim.depth();
            let velocity = |p: &Vector3<f64>| m.velocity(p);
            let load = driving_wheel(
                &rim,
                &self.wheel_contact,
                &self.vertical,
                mu_scale,
                s.spin[i],
                &m.w,
                velocity,
            );
            let M_c = (load.point - rim.centre).cross(&load.force) + load.torque;
            M_axle[i] = M_c.dot(&axle);
            force += load.force;
            moment += (load.point - s.r).cross(&load.force) + load.torque;
            load
        });
        WheelLoads { wheel, M_axle, force, moment, depth }
    }

    /// The first `castors` castors' contacts at state `s` with chassis
    /// motion `m`: with castor friction, on the swivel angles and rates of
    /// the state; without, on the kinematic headings.
    #[inline]
    pub(super) fn castor_loads(&self, s: &State, m: &ChassisMotion, castors: usize) -> CastorLoads {
        let rot = &m.rot;
        let k: Vector3<f64> = rot.column(2).into_owned();
        let n = normal();
        let friction = self.params.castor_friction;
        let mut out = CastorLoads {
            force: Vector3::zeros(),
            moment: Vector3::zeros(),
            M_s: [0.0; MAX_CASTORS],
            F_n: [0.0; MAX_CASTORS],
            depth: [0.0; MAX_CASTORS],
            heading: [[1.0, 0.0]; MAX_CASTORS],
            mount_speed: [0.0; MAX_CASTORS],
        };
        // One castor as a closure, as the wheels are: with its body inline
        // in the loop the whole right-hand side ran 5 % slower.
        let mut castor = |j: usize| {
            let mount = m.point(&self.castors.mount(j));
            let (h, rate) = if friction {
                let (sin, cos) = s.swivel[j].sin_cos();
                ([cos, sin], s.swivel_rate[j])
            } else {
                let v_mount = rot.transpose() * m.velocity(&mount);
                out.mount_speed[j] = (v_mount.x.powi(2) + v_mount.y.powi(2)).sqrt();
                (trailing_heading(&v_mount, s.swivel[j], self.params.align_speed), 0.0)
            };
            let (centre, axle) = self.castors.wheel_at(j, h);
            let c = &self.castors;
            let rim = Rim::new(m.point(&centre), rot * axle, c.r_c, c.half_length);
            out.depth[j] = rim.depth();
            let velocity = |p: &Vector3<f64>| m.velocity(p) + k.cross(&(p - mount)) * rate;
            let patch = rim.patch(&self.castor_contact, velocity);
            out.F_n[j] = patch.F_n;
            let mut F = n * patch.F_n;
            if friction {
                let lateral = rim.axle - n * rim.axle.dot(&n);
                let lateral = lateral / lateral.norm();
                let slip = velocity(&patch.point).dot(&lateral);
                F += lateral * self.castor_contact.friction_force([0.0, slip], patch.F_n)[1];
                let M_s = (patch.point - mount).cross(&F).dot(&k);
                out.M_s[j] = M_s;
                out.moment -= k * M_s;
            }
            out.force += F;
            out.moment += (patch.point - s.r).cross(&F);
            out.heading[j] = h;
        };
        for j in 0..castors {
            castor(j);
        }
        out
    }
}
