//! The robot at rest at a pose: the initial state of the forward model.
//!
//! [`Body::new`] puts the robot at rest at a pose on the plane with the
//! static loads of the inverse model (`InverseModel::solve` at rest, with
//! the slope's gravity at that heading): each contact at
//! `Contact::static_penetration` of its load, solved for the chassis
//! height, roll and pitch on the model's own geometry (Newton iteration),
//! the castors trailing; with four castors the pair's mean penetration is
//! that of half the merged castor's load (three unknowns cannot set four
//! contacts: the roll shares the pair). The two models carry the same
//! masses and castor geometry, so what remains to settle is what the
//! inverse model does not have (the wheels' width, 0.07 N; with four
//! castors, the pair's share), settled within 0.5 s (the chassis's pitch on
//! the soft castor contact is the slowest mode).

use nalgebra::{UnitQuaternion, Vector3};

use super::castor::MAX_CASTORS;
use super::dynamics::Model;
use super::{Body, BodyInputs, BodyParameters, BodyStats, Outputs, State};
use crate::inverse::InverseModel;
use crate::kinematics::Motion;
use crate::kinematics::Pose;
use crate::robot::{CastorSide, Robot};

impl Body {
    /// The robot at rest at `start` on the slope of `params`, settled at the
    /// static penetrations of the inverse model's loads (module doc), at
    /// time 0.
    pub fn new(robot: &Robot, params: BodyParameters, start: Pose) -> Result<Self, String> {
        robot.validate()?;
        params.validate()?;
        let model = Model::new(robot, params)?;
        // The docked truck's weight along the slope pulls at the hitch.
        let cart = params.cart.is_present().then_some(&params.cart);
        let (rest, _) = InverseModel::new(robot).solve_towing(
            &Motion::default(),
            &params.slope,
            start.psi,
            cart,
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
            let castor: f64 = pair.iter().map(|&j| cc.static_penetration(e.castors.F_n[j])).sum();
            let now = [
                wc.static_penetration(e.wheels.wheel[0].F_n),
                wc.static_penetration(e.wheels.wheel[1].F_n),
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
            out: Outputs::at_heading(start.psi),
            last: None,
            stats: BodyStats::default(),
            lift_off_time: None,
            tip_over_time: None,
        };
        body.refresh(&BodyInputs::default())?;
        Ok(body)
    }

    /// The state at rest with the logic centre at `start` (x, y) and height
    /// `h` \[m\], heading `start.psi`, roll and pitch \[rad\], castors trailing.
    /// With the springs, the upper volume rests at its static deflection;
    /// a towed truck rests behind the hitch on its stretched bar.
    fn rest_state(model: &Model, start: Pose, h: f64, roll: f64, pitch: f64) -> State {
        let q = UnitQuaternion::from_euler_angles(roll, pitch, start.psi);
        let r_O = Vector3::new(start.x, start.y, h);
        let rot = q.to_rotation_matrix().into_inner();
        let delta =
            model.springs.map_or(Vector3::zeros(), |s| s.static_deflection(&rot, &model.gravity));
        let r = r_O + q * model.chassis.centre;
        let truck = model.towed.map_or([0.0; 3], |towed| {
            let hitch = r + rot * (towed.hitch - model.chassis.centre);
            towed.rest(&hitch, start.psi, &model.gravity)
        });
        State {
            r,
            q: q.into_inner(),
            v: Vector3::zeros(),
            w: Vector3::zeros(),
            spin: [0.0; 2],
            swivel: [0.0; MAX_CASTORS],
            swivel_rate: [0.0; MAX_CASTORS],
            delta,
            delta_rate: Vector3::zeros(),
            truck,
            truck_rate: [0.0; 3],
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
                "set_swivel: {} angles for the {} castors of castor_layout {layout:?}",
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
}
