//! The forward model linearised about straight cruise on flat ground: `ξ' =
//! A δξ + B δτ` in a minimal set of coordinates `ξ`, for the analysis of
//! the loops that drive the body (`loop_design::robot_plant`).
//!
//! # Cruise
//!
//! Straight at a constant speed `v` the body needs no torque: nothing
//! resists the motion (no rolling resistance, no bearing friction, the
//! castor's friction is lateral only), so the equilibrium is the robot
//! rolling at `v` with `τ_L = τ_R = 0`. [`Body::cruising`] starts it at rest
//! (`Body::new`), sets the velocity and the spins `v/R`, and lets the
//! remaining transient (the static solve's 2 N, the rolling radius's
//! slip) settle under zero torque.
//!
//! # Coordinates
//!
//! The full state has 19 numbers (merged castors), among them a unit
//! quaternion and the planar position and heading, which the physics does
//! not see on flat ground. The linearisation uses
//!
//! ```text
//! ξ = [z_G, φ (roll), θ (pitch), v_h (3), ω (3), θ1', θ2', β (castors), β' (castors), δ (3), δ' (3)]
//! ```
//!
//! with `q = R_z(ψ) R_y(θ) R_x(φ)` (nalgebra's Euler angles: `θ > 0` nose
//! down, as the outputs) and `v_h = R_z(ψ)ᵀ v_G` the mass-centre velocity in
//! the heading frame, which turns with the robot:
//!
//! ```text
//! φ' = p + tan θ (sin φ q + cos φ r)
//! θ' = cos φ q − sin φ r
//! ψ' = (sin φ q + cos φ r) / cos θ
//! v_h' = R_z(ψ)ᵀ v_G' − ψ' e_z × v_h
//! ```
//!
//! `x_G`, `y_G` and `ψ` are left out: the rates do not depend on them (flat
//! ground is invariant under planar motion), so they are neutral, integrating
//! states that nothing else sees. Without castor friction the swivel angles
//! are not dynamic (the castors trail their mounts kinematically) and are
//! left out too. With the upper volume on its springs its deflection and
//! rate (chassis frame, as in the state) come last. What remains is stable
//! once the drive train's friction holds the speed.
//!
//! # Finite differences
//!
//! Central differences of the right-hand side, `(f(ξ + h e_i) − f(ξ − h
//! e_i)) / 2h` with `h = 1e-7` in the units of each coordinate (m, rad, m/s,
//! rad/s): far inside the smallest nonlinearity's range (the stiction
//! branches of the contacts' friction are linear to slips of mm/s, the
//! static penetrations are 0.1 mm) and far above the rounding of states of
//! order 1.

// A, B and the thesis symbols (J_tot, F_n) keep their capitals.
#![allow(non_snake_case)]

use nalgebra::{DMatrix, DVector, Matrix3, UnitQuaternion, Vector3};

use super::{Body, BodyInputs, BodyParameters, CastorLayout, State};
use crate::kinematics::Pose;
use crate::robot::Robot;

/// Time \[s\] the cruise is left to settle at zero torque: four times the
/// slowest transient (the chassis's pitch on the castor, 0.5 s).
const SETTLE_TIME: f64 = 2.0;
/// Communication step \[s\] of the settling run.
const SETTLE_STEP: f64 = 0.01;
/// Factor on the tolerances while it settles: the equilibrium's stiff
/// components (the swivels' stiction, 7400 1/s) are then settled to far
/// below the integrator's usual noise in them (about `atol`).
const SETTLE_TOLERANCE: f64 = 1e-3;
/// Finite-difference step in each coordinate's unit (module doc).
const DELTA: f64 = 1e-7;

/// Index of the left wheel's spin rate `θ1' = omega_L` in `ξ`; the right's is
/// the next one.
const SPIN: usize = 9;

/// The body linearised about straight cruise (module doc).
#[derive(Debug, Clone)]
pub struct Linearisation {
    /// The cruise state it is taken about.
    pub cruise: State,
    /// `∂ξ'/∂ξ` [1/s in the coordinates' units].
    pub A: DMatrix<f64>,
    /// `∂ξ'/∂(τ_L, τ_R)`: two columns [per N·m].
    pub B: DMatrix<f64>,
    /// Name and unit of each coordinate of `ξ`.
    pub names: Vec<String>,
    /// Indices in `ξ` of the spin rates `omega_L`, `omega_R` relative to the
    /// chassis [rad/s].
    pub spin: [usize; 2],
}

impl Body {
    /// The robot rolling straight at `v` \[m/s\] along the x axis on flat
    /// ground at zero torque, settled (module doc).
    pub fn cruising(robot: &Robot, params: BodyParameters, v: f64) -> Result<Body, String> {
        crate::require(v.is_finite(), "cruise speed v", v, "finite")?;
        crate::require(
            params.slope.angle == 0.0,
            "slope angle",
            params.slope.angle,
            "0 (the cruise is on flat ground)",
        )?;
        let tight = BodyParameters {
            rtol: params.rtol * SETTLE_TOLERANCE,
            atol: params.atol * SETTLE_TOLERANCE,
            ..params
        };
        let mut body = Body::new(robot, tight, Pose::default())?;
        let rot = super::dynamics::Model::rotation(&body.state);
        // The logic centre at v, the mass centre carried along with it.
        body.state.v = rot * Vector3::new(v, 0.0, 0.0);
        body.state.spin = [v / body.model.R; 2];
        let zero = BodyInputs::default();
        for _ in 0..(SETTLE_TIME / SETTLE_STEP).round() as usize {
            body.step(zero, SETTLE_STEP)?;
        }
        body.model.params = params;
        Ok(body)
    }

    /// The linearisation about this body's state, which should be a
    /// straight cruise ([`Body::cruising`]) on flat ground.
    pub fn linearise(&self) -> Result<Linearisation, String> {
        if self.is_towing() {
            return Err("tow_bar: the linearisation has no towed truck's states; dock the truck \
                        (tow_bar off) or leave it out"
                .to_string());
        }
        let frame = Frame::new(self);
        let xi0 = frame.coordinates(&self.state);
        let n = xi0.len();
        let rates = |xi: &DVector<f64>, u: &BodyInputs| {
            let s = frame.state(xi);
            frame.rates(&s, &self.model.evaluate_state(&s, u).rates)
        };
        let u0 = BodyInputs::default();
        let mut A = DMatrix::zeros(n, n);
        for i in 0..n {
            let mut plus = xi0.clone();
            let mut minus = xi0.clone();
            plus[i] += DELTA;
            minus[i] -= DELTA;
            A.set_column(i, &((rates(&plus, &u0) - rates(&minus, &u0)) / (2.0 * DELTA)));
        }
        let mut B = DMatrix::zeros(n, 2);
        for i in 0..2 {
            let torque = |sign: f64| {
                let tau = sign * DELTA;
                if i == 0 {
                    BodyInputs { tau_L: tau, ..u0 }
                } else {
                    BodyInputs { tau_R: tau, ..u0 }
                }
            };
            let d = (rates(&xi0, &torque(1.0)) - rates(&xi0, &torque(-1.0))) / (2.0 * DELTA);
            B.set_column(i, &d);
        }
        if let Some(i) = A.iter().chain(B.iter()).position(|x| !x.is_finite()) {
            return Err(format!("linearisation: entry {i} is not finite"));
        }
        Ok(Linearisation { cruise: self.state, A, B, names: frame.names(), spin: [SPIN, SPIN + 1] })
    }
}

/// The heading frame of the cruise and the map between `ξ` and the state.
struct Frame {
    /// The state the neutral coordinates (`x_G`, `y_G`, `ψ`) are taken from.
    cruise: State,
    /// `R_z(ψ)` of the cruise heading.
    heading: Matrix3<f64>,
    psi: f64,
    layout: CastorLayout,
    /// Whether the swivel angles and rates are states (castor friction on).
    swivel: bool,
    /// Whether the upper volume's deflection and rate are states.
    springs: bool,
}

impl Frame {
    fn new(body: &Body) -> Self {
        let (_, _, psi) = UnitQuaternion::from_quaternion(body.state.q).euler_angles();
        let heading =
            *UnitQuaternion::from_euler_angles(0.0, 0.0, psi).to_rotation_matrix().matrix();
        Self {
            cruise: body.state,
            heading,
            psi,
            layout: body.model.castors.layout,
            swivel: body.model.params.castor_friction,
            springs: body.model.has_springs(),
        }
    }

    fn swivels(&self) -> usize {
        if self.swivel {
            self.layout.count()
        } else {
            0
        }
    }

    /// `ξ` of the state `s`.
    fn coordinates(&self, s: &State) -> DVector<f64> {
        let (roll, pitch, _) = UnitQuaternion::from_quaternion(s.q).euler_angles();
        let v_h = self.heading.transpose() * s.v;
        let k = self.swivels();
        let mut xi = vec![s.r.z, roll, pitch, v_h.x, v_h.y, v_h.z, s.w.x, s.w.y, s.w.z];
        xi.extend_from_slice(&s.spin);
        xi.extend_from_slice(&s.swivel[..k]);
        xi.extend_from_slice(&s.swivel_rate[..k]);
        if self.springs {
            xi.extend(s.delta.iter().chain(&s.delta_rate));
        }
        DVector::from_vec(xi)
    }

    /// The state at `ξ`, with the cruise's `x_G`, `y_G`, `ψ`.
    fn state(&self, xi: &DVector<f64>) -> State {
        let k = self.swivels();
        let mut s = self.cruise;
        s.r.z = xi[0];
        s.q = UnitQuaternion::from_euler_angles(xi[1], xi[2], self.psi).into_inner();
        s.v = self.heading * Vector3::new(xi[3], xi[4], xi[5]);
        s.w = Vector3::new(xi[6], xi[7], xi[8]);
        s.spin = [xi[SPIN], xi[SPIN + 1]];
        s.swivel[..k].copy_from_slice(&xi.as_slice()[SPIN + 2..SPIN + 2 + k]);
        s.swivel_rate[..k].copy_from_slice(&xi.as_slice()[SPIN + 2 + k..SPIN + 2 + 2 * k]);
        if self.springs {
            let at = SPIN + 2 + 2 * k;
            s.delta = Vector3::new(xi[at], xi[at + 1], xi[at + 2]);
            s.delta_rate = Vector3::new(xi[at + 3], xi[at + 4], xi[at + 5]);
        }
        s
    }

    /// `ξ'` at the state `s` whose rates are `d` (module doc).
    fn rates(&self, s: &State, d: &State) -> DVector<f64> {
        let (roll, pitch, _) = UnitQuaternion::from_quaternion(s.q).euler_angles();
        let (sin_r, cos_r) = roll.sin_cos();
        let w = s.w;
        let yaw_part = sin_r * w.y + cos_r * w.z;
        let psi_dot = yaw_part / pitch.cos();
        let v_h = self.heading.transpose() * s.v;
        let v_h_dot = self.heading.transpose() * d.v - Vector3::z().cross(&v_h) * psi_dot;
        let k = self.swivels();
        let mut xi = vec![
            d.r.z,
            w.x + pitch.tan() * yaw_part,
            cos_r * w.y - sin_r * w.z,
            v_h_dot.x,
            v_h_dot.y,
            v_h_dot.z,
            d.w.x,
            d.w.y,
            d.w.z,
        ];
        xi.extend_from_slice(&d.spin);
        xi.extend_from_slice(&d.swivel[..k]);
        xi.extend_from_slice(&d.swivel_rate[..k]);
        if self.springs {
            xi.extend(d.delta.iter().chain(&d.delta_rate));
        }
        DVector::from_vec(xi)
    }

    fn names(&self) -> Vec<String> {
        let mut names: Vec<String> = [
            "mass-centre height z [m]",
            "roll [rad]",
            "pitch [rad]",
            "forward velocity v_h,x [m/s]",
            "lateral velocity v_h,y [m/s]",
            "vertical velocity v_h,z [m/s]",
            "body angular velocity x [rad/s]",
            "body angular velocity y [rad/s]",
            "body angular velocity z [rad/s]",
            "left wheel spin rate omega_L [rad/s]",
            "right wheel spin rate omega_R [rad/s]",
        ]
        .map(String::from)
        .to_vec();
        // The swivel angles, then their rates, named as in the full state.
        let (k, first) = (self.swivels(), super::state::len(0, false, false));
        let n = self.layout.count();
        let swivel = (0..k).chain(n..n + k);
        let springs = if self.springs { 2 * n..2 * n + 6 } else { 0..0 };
        let blocks = super::state::Blocks { castors: n, springs: self.springs, towed: false };
        let name = |j| super::state::name(self.layout, blocks, first + j);
        names.extend(swivel.chain(springs).map(name));
        names
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::environment::Slope;
    use crate::testing::{assert_close, assert_rel};

    fn cruise() -> (Body, Linearisation) {
        let params = BodyParameters { castor_friction: true, ..BodyParameters::default() };
        let body = Body::cruising(&Robot::design(), params, 1.0).unwrap();
        let lin = body.linearise().unwrap();
        (body, lin)
    }

    #[test]
    fn the_cruise_is_an_equilibrium_at_zero_torque() {
        let (body, lin) = cruise();
        let frame = Frame::new(&body);
        let s = body.state();
        let rates = frame.rates(&s, &body.model.evaluate_state(&s, &BodyInputs::default()).rates);
        // Against the cruise's 10 rad/s and 1 m/s, less than 1e-5 per
        // second is left of the settling (the yaw rate's, 4e-5 rad/s, decays
        // slowly), but for the hanging rear castor (below).
        let rear = lin.names.iter().position(|n| n == "rear castor swivel angle [rad]").unwrap();
        let seen = rates.iter().enumerate().filter(|(i, _)| *i != rear && *i != rear + 2);
        let worst = seen.map(|(_, r)| r.abs()).fold(0.0, f64::max);
        assert!(worst < 1e-4, "rates at cruise {rates}");
        assert_rel(body.v(), 1.0, 1e-4);
        assert_rel(s.spin[0] + s.spin[1], 2.0 / Robot::design().driving_wheel.R, 1e-4);
        assert_eq!(lin.names[lin.spin[0]], "left wheel spin rate omega_L [rad/s]");
        // The rear castor hangs clear: its swivel angle feeds nothing.
        assert_eq!(lin.A.column(rear).amax(), 0.0);
    }

    #[test]
    fn torque_enters_the_spin_and_the_chassis_as_the_equations_say() {
        let (body, lin) = cruise();
        let robot = Robot::design();
        // J_tot θ'' = τ + M_c·a (eq. 4.19): 1/J_tot per N·m on its own wheel only.
        assert_rel(lin.B[(lin.spin[0], 0)], 1.0 / robot.J_tot(), 1e-6);
        assert_rel(lin.B[(lin.spin[1], 1)], 1.0 / robot.J_tot(), 1e-6);
        assert_eq!((lin.B[(lin.spin[0], 1)], lin.B[(lin.spin[1], 0)]), (0.0, 0.0));
        // The drive's reaction −k θ'' on the chassis, θ'' = τ / J_tot: with
        // the angular drive ω' = −I⁻¹ [n J_r, I_wyy, 0] / J_tot per N·m on
        // the left wheel (the rotor's momentum along +x, module doc).
        let t = &robot.transmission;
        let J_r = t.inertia.J_mot + t.inertia.J_rid;
        let k = Vector3::new(t.n * J_r, robot.I_wyy(), 0.0);
        let reaction = -body.model.chassis.inertia_inv * k / robot.J_tot();
        for (k, expected) in reaction.iter().enumerate() {
            assert_close(lin.B[(6 + k, 0)], *expected, 1e-6 * reaction.norm());
        }
        // Coaxial: the whole torque about the axle, ω' = −I⁻¹ e_y per N·m.
        let mut coaxial = robot;
        coaxial.transmission.coaxial_drive = true;
        let lin =
            Body::cruising(&coaxial, BodyParameters::default(), 1.0).unwrap().linearise().unwrap();
        let reaction = -body.model.chassis.inertia_inv * Vector3::y();
        for (k, expected) in reaction.iter().enumerate() {
            assert_close(lin.B[(6 + k, 0)], *expected, 1e-6 * reaction.norm());
        }
    }

    #[test]
    fn a_neighbouring_cruise_is_an_equilibrium_too() {
        // δv = R_e δθ' on both wheels, R_e = v/θ' the cruise's rolling
        // radius (R less the penetration), rolls on without slip: no rate,
        // where the speed alone (wheels skidding) brings the stiction.
        let (body, lin) = cruise();
        let s = body.state();
        let R_e = body.v() / (0.5 * (s.spin[0] + s.spin[1]));
        let mut d = DVector::zeros(lin.A.nrows());
        d[3] = R_e;
        // The chassis and wheel rows: the castor's swivel feels the speed
        // through what is left of its angle (1e-5 rad) and its stiction.
        let chassis = |d: &DVector<f64>| (&lin.A * d).rows(0, SPIN + 2).norm();
        let skid = chassis(&d);
        (d[lin.spin[0]], d[lin.spin[1]]) = (1.0, 1.0);
        let roll = chassis(&d);
        assert!(roll < 1e-6 * skid, "rolling {roll}, skidding {skid}");
    }

    /// With the upper volume on its springs, its deflection and rate come
    /// last. The contacts do not feel a deflection at once, only the
    /// springs do, and the upper volume's weight `M_m g` (which they
    /// carry) acts at the displaced point: `∂δ''/∂δ_j = −W K e_j + ρ × I⁻¹
    /// (e_j × M_m g)`, with the chassis's mass and inertia (`W` of
    /// `tests_springs`'s free fall). The weight's term is 3e-4 of the
    /// springs'.
    #[test]
    fn the_springs_add_their_deflection_and_its_rate() {
        let springs = super::super::UpperVolumeSprings { enabled: true, ..Default::default() };
        let params = BodyParameters { springs, ..BodyParameters::default() };
        let body = Body::cruising(&Robot::design(), params, 1.0).unwrap();
        let lin = body.linearise().unwrap();
        let n = lin.A.nrows();
        assert_eq!(n, SPIN + 2 + 6);
        assert_eq!(lin.names[n - 6], "upper volume deflection x [m]");
        assert_eq!(lin.names[n - 1], "upper volume deflection rate z [m/s]");
        let (chassis, k) = (body.model.chassis, Vector3::new(5e5, 5e5, 5e5));
        // ρ at the cruise's deflection (δ_z = −1.1 mm moves it by 1 %).
        let rho = body.model.springs.unwrap().rest + body.state.delta - chassis.centre;
        let cross = rho.cross_matrix();
        let W = Matrix3::identity() * (1.0 / 57.9 + 1.0 / chassis.mass)
            - cross * chassis.inertia_inv * cross;
        let rot = super::super::dynamics::Model::rotation(&body.state);
        let weight = rot.transpose() * body.model.gravity * 57.9;
        for j in 0..3 {
            // δ' is the rate of δ.
            assert_close(lin.A[(n - 6 + j, n - 3 + j)], 1.0, 1e-6);
            let e_j = Vector3::ith(j, 1.0);
            let pendulum = rho.cross(&(chassis.inertia_inv * e_j.cross(&weight)));
            let expected = -W.column(j) * k[j] + pendulum;
            for i in 0..3 {
                assert_close(lin.A[(n - 3 + i, n - 6 + j)], expected[i], 1e-6 * k[j] * W[(2, 2)]);
            }
        }
    }

    #[test]
    fn cruise_on_a_slope_is_refused() {
        let slope = Slope { angle: 0.05, fall_direction: 0.0 };
        let params = BodyParameters { slope, ..BodyParameters::default() };
        let err = Body::cruising(&Robot::design(), params, 1.0).unwrap_err();
        assert!(err.starts_with("slope angle ") && err.contains("flat ground"), "{err}");
        let err = Body::cruising(&Robot::design(), BodyParameters::default(), f64::NAN);
        assert!(err.unwrap_err().starts_with("cruise speed v "));
    }
}
