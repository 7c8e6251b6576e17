//! The right-hand side: every force and torque on the chassis, the wheels
//! and the castors at one state, and the rates they give (the equations of
//! the `body` module doc, the contacts of `wheel_contact` and `castor`).
//!
//! It is generic over the length `S` of the state vector, which fixes the
//! number of castors and whether the upper volume is on its springs
//! (`State::layout`): each layout's right-hand side is compiled for its own
//! castor count, with its loops over the castors unrolled, the rigid ones
//! without a trace of the springs, and no allocation.

// Thesis symbols (J_tot, I_wyy, F_n, …) keep their capitals.
#![allow(non_snake_case)]

use nalgebra::{Matrix3, Quaternion, SVector, UnitQuaternion, Vector3};

use super::castor::{CastorGeometry, MAX_CASTORS};
use super::chassis::{Chassis, ChassisMotion, UPPER_VOLUME};
use super::ground_loads::{CastorLoads, WheelLoads};
use super::state::{with_len, Blocks, State};
use super::tow_bar::TowedTruck;
use super::truck::{Accelerations, DockedTruck, TruckLoad};
use super::upper_volume::Springs;
use super::{BodyInputs, BodyParameters};
use crate::contact::{Contact, VerticalFriction};
use crate::robot::{Robot, Wheel};

/// The constants of one body model, gathered once.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) struct Model {
    pub(super) params: BodyParameters,
    pub(super) chassis: Chassis,
    pub(super) castors: CastorGeometry,
    /// Wheel centres `[0, ±b1, 0]` \[m\], chassis frame.
    pub(super) wheel_centres: [Vector3<f64>; 2],
    /// Wheel radius `R` and half contact length `s_w/2` \[m\].
    pub(super) R: f64,
    pub(super) half_width: f64,
    /// Spin inertia `J_tot` (eq. 4.18) \[kg·m²\].
    pub(super) J_tot: f64,
    /// Each transmission line's angular momentum relative to the chassis
    /// per unit wheel speed, `k` [kg·m²] in the chassis frame
    /// ([`Transmission::drive_momentum`](crate::robot::Transmission::drive_momentum)).
    pub(super) drive_momentum: [Vector3<f64>; 2],
    pub(super) wheel_contact: Contact,
    pub(super) castor_contact: Contact,
    pub(super) vertical: VerticalFriction,
    /// Gravity \[m/s²\] in the world (plane) frame.
    pub(super) gravity: Vector3<f64>,
    /// The upper volume on its springs, if they are on; then `chassis`
    /// has its inertia but not its mass (`upper_volume` module).
    pub(super) springs: Option<Springs>,
    /// The docked truck, if the parameters' cart has a mass and the tow
    /// bar is off (`truck`).
    pub(super) truck: Option<DockedTruck>,
    /// The truck on the tow bar, if it is on (`tow_bar`).
    pub(super) towed: Option<TowedTruck>,
}

/// One evaluation of the model: the rates and what the outputs need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Eval {
    pub(super) rates: State,
    pub(super) wheels: WheelLoads,
    pub(super) castors: CastorLoads,
    /// What the truck exchanges with the robot (zero without one).
    pub(super) truck: TruckLoad,
}

impl Eval {
    /// Deepest penetration \[m\] of the left and right wheel, then of each
    /// of `castors` castors.
    pub(super) fn depths(&self, castors: usize) -> impl Iterator<Item = f64> + '_ {
        self.wheels.depth.iter().chain(&self.castors.depth[..castors]).copied()
    }
}

impl Model {
    pub(super) fn new(robot: &Robot, params: BodyParameters) -> Result<Self, String> {
        if params.castor_friction && robot.castor.I_czz <= 0.0 {
            return Err(format!(
                "castor.I_czz = {}: castor friction swivels each castor, which needs its vertical inertia > 0",
                robot.castor.I_czz
            ));
        }
        let castors = CastorGeometry::new(robot, params.castor_layout, params.castor_y);
        let mut parts = Chassis::parts(robot, &castors, params.upper_volume_height);
        let springs = params.springs.enabled.then(|| {
            let upper = &mut parts[UPPER_VOLUME];
            let springs = Springs::new(&params.springs, upper.m, upper.r);
            upper.m = 0.0;
            springs
        });
        let w = &robot.driving_wheel;
        let (truck, towed) = match params.tow_bar.enabled {
            false => (DockedTruck::new(robot, &params.cart)?, None),
            true => (None, TowedTruck::new(robot, &params.cart, &params.tow_bar)?),
        };
        Ok(Self {
            params,
            chassis: Chassis::from_parts(&parts)?,
            castors,
            wheel_centres: [Vector3::new(0.0, w.b1, 0.0), Vector3::new(0.0, -w.b1, 0.0)],
            R: w.R,
            half_width: 0.5 * w.s_w,
            J_tot: robot.J_tot(),
            drive_momentum: [Wheel::Left, Wheel::Right]
                .map(|w| Vector3::from(robot.transmission.drive_momentum(w))),
            wheel_contact: robot.wheel_contact,
            castor_contact: robot.castor_contact,
            vertical: robot.vertical_friction,
            gravity: Vector3::from(params.slope.gravity(robot.g, 0.0)),
            springs,
            truck,
            towed,
        })
    }

    /// The chassis-to-world rotation of state `s` (normalised quaternion).
    #[inline]
    pub(super) fn rotation(s: &State) -> Matrix3<f64> {
        UnitQuaternion::from_quaternion(s.q).to_rotation_matrix().into_inner()
    }

    /// Whether the upper volume is on its springs (the state has theirs).
    #[inline]
    pub(super) fn has_springs(&self) -> bool {
        self.springs.is_some()
    }

    /// What the state vector holds beyond the chassis and the wheels.
    #[inline]
    pub(super) fn blocks(&self) -> Blocks {
        let (castors, springs) = (self.castors.count(), self.has_springs());
        Blocks { castors, springs, towed: self.towed.is_some() }
    }

    /// Total mass \[kg\]: the chassis's and the upper volume's on its
    /// springs (not the truck's: its weight is on its castors).
    pub(super) fn mass(&self) -> f64 {
        self.chassis.mass + self.springs.map_or(0.0, |s| s.mass)
    }

    /// [`Self::evaluate`] at the named state `s`, on its layout's vector.
    pub(super) fn evaluate_state(&self, s: &State, u: &BodyInputs) -> Eval {
        with_len!(self.castors.layout, self.has_springs(), self.towed.is_some(), S, T => {
            self.evaluate::<S, T>(&s.to_vector::<S, T>(), u)
        })
    }

    /// Forces, torques and rates at state `y` under inputs `u`: the
    /// right-hand side. No allocation.
    #[inline(always)]
    pub(super) fn evaluate<const S: usize, const T: bool>(
        &self,
        y: &SVector<f64, S>,
        u: &BodyInputs,
    ) -> Eval {
        self.evaluate_reusing::<S, T>(y, u, None, None)
    }

    /// [`Self::evaluate`], with the wheels' and the castors' loads given
    /// where they are known at this state (`ground_loads` module). Inlined,
    /// so that its `Eval` is built where the caller keeps it (as a call it
    /// is returned and copied, 2 % of test 4's instructions).
    #[inline(always)]
    pub(super) fn evaluate_reusing<const S: usize, const T: bool>(
        &self,
        y: &SVector<f64, S>,
        u: &BodyInputs,
        wheels: Option<&WheelLoads>,
        castor_loads: Option<&CastorLoads>,
    ) -> Eval {
        let blocks = Blocks::of::<S, T>();
        let (castors, with_springs) = (blocks.castors, blocks.springs);
        debug_assert_eq!(blocks, self.blocks(), "state vector of another layout");
        let s = State::from_vector::<S, T>(y);
        let rot = Self::rotation(&s);
        let m = ChassisMotion { rot, r: s.r, v: s.v, w: rot * s.w, centre: self.chassis.centre };
        let wheels = match wheels {
            Some(known) => *known,
            None => self.wheel_loads(&s, &m, u.mu_scale),
        };
        let castor_loads = match castor_loads {
            Some(known) => *known,
            None => self.castor_loads(&s, &m, castors),
        };
        let mut force = wheels.force + castor_loads.force;
        // About the mass centre, world axes.
        let mut moment = wheels.moment + castor_loads.moment;
        // The spin equation (eq. 4.19); the chassis gets the whole contact
        // load, the lines' momentum change is below.
        let tau = [u.tau_L, u.tau_R];
        let spin_acc = [0, 1].map(|i| (tau[i] + wheels.M_axle[i]) / self.J_tot);

        // The upper volume on its springs: −F_s on the chassis at its mass
        // centre (`upper_volume` module). `with_springs` is the layout's
        // constant: the rigid layouts compile without this.
        let ch = &self.chassis;
        let upper = match (with_springs, &self.springs) {
            (true, Some(springs)) => {
                let r = springs.reaction(&rot, &ch.centre, &s.delta, &s.delta_rate);
                force -= r.force;
                moment -= (rot * r.rho).cross(&r.force);
                Some((springs, r))
            }
            _ => None,
        };
        // The towed truck: the bar's pull at the hitch (`tow_bar` module).
        // `T` is the layout's constant: the other layouts compile without it.
        let towing = match (T, &self.towed) {
            (true, Some(towed)) => {
                let t = towed.towing(&s, &m, &self.gravity);
                force += t.force;
                moment += (t.hitch - s.r).cross(&t.force) + Vector3::z() * t.torque;
                Some(t)
            }
            _ => None,
        };

        // Chassis (Newton–Euler about the mass centre). Each line's relative
        // momentum k θ' changes at k θ'' + ω × k θ' (chassis frame), which
        // the chassis supplies: the drive's reaction, the wheel's and
        // rotor's gyroscopic moments.
        let drive = |i: usize| {
            let k = &self.drive_momentum[i];
            k * spin_acc[i] + s.w.cross(k) * s.spin[i]
        };
        let M_body = rot.transpose() * moment - drive(0) - drive(1);
        let euler = M_body - s.w.cross(&(ch.inertia * s.w));
        let (v_dot, w_dot, truck) = match &self.truck {
            None => {
                let load = towing.as_ref().map_or(TruckLoad::default(), |t| t.load);
                (force / ch.mass + self.gravity, ch.inertia_inv * euler, load)
            }
            Some(truck) => {
                let Accelerations { v_dot, w_dot, load } =
                    truck.accelerations(ch, &m, &force, &euler, &self.gravity);
                (v_dot, w_dot, load)
            }
        };
        let (delta, delta_rate) = match upper {
            Some((springs, r)) => {
                let g_less_a_G = self.gravity - v_dot;
                let acc = springs.deflection_acceleration(
                    &r,
                    &rot,
                    &g_less_a_G,
                    &s.w,
                    &w_dot,
                    &s.delta_rate,
                );
                (s.delta_rate, acc)
            }
            None => (Vector3::zeros(), Vector3::zeros()),
        };
        let mut swivel = [0.0; MAX_CASTORS];
        let mut swivel_rate = [0.0; MAX_CASTORS];
        if self.params.castor_friction {
            for j in 0..castors {
                swivel[j] = s.swivel_rate[j];
                swivel_rate[j] = castor_loads.M_s[j] / self.castors.I_czz - w_dot.z;
            }
        }
        let rates = State {
            r: s.v,
            q: s.q * Quaternion::from_imag(s.w) * 0.5,
            v: v_dot,
            w: w_dot,
            spin: spin_acc,
            swivel,
            swivel_rate,
            delta,
            delta_rate,
            truck: match &towing {
                Some(_) => s.truck_rate,
                None => [0.0; 3],
            },
            truck_rate: towing.map_or([0.0; 3], |t| t.acceleration),
        };
        Eval { rates, wheels, castors: castor_loads, truck }
    }
}
