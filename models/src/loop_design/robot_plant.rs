//! The plant of the speed loop as the co-simulation has it: both drive
//! trains (motor, gearbox) on the forward model of the robot
//! ([`crate::body`]), linearised about straight cruise, in common mode.
//!
//! # Model
//!
//! Per wheel `j` (L, R), about the cruise at motor speed `ω_m0 = n θ_j'0`:
//!
//! ```text
//! L_a δi_j'  = δV_a − R_a δi_j − K_w n δθ_j'          (eq. 7.17, ω_m = n θ')
//! δτ_j       = n (K_m δi_j − f_v n δθ_j')             (gearbox: τ_w = n (τ_m − τ_f(ω_m)))
//! δξ'        = A_b δξ + B_b (δτ_L, δτ_R)              (body, `body::linear`)
//! y          = n (δθ_L' + δθ_R') / 2                  (the mean measured motor speed)
//! ```
//!
//! with `f_v = ∂τ_f/∂ω_m` at `ω_m0` (eq. 6.6's `f_visc` there: the Coulomb
//! part is constant at cruise). The input is the same `δV_a` on both
//! motors, the output the mean of what the encoders measure, which is the
//! wheel's spin relative to the chassis: a pitching chassis moves it. The
//! state is `[δξ; δi_L; δi_R]`.
//!
//! At zero frequency the body takes no torque (nothing resists the cruise),
//! so `K_m δi = f_v δω_m` and `δV_a = R_a δi + K_w δω_m`: the static gain is
//! `1/(K_w + R_a f_v/K_m)`, eq. 7.18's `1/K_w` lowered by the friction's
//! slope. The linearisation is only as good as the cruise stays inside the
//! branches it was taken on: a current within `i_max`, the gearbox outside
//! its stiction zone, every contact on its stiction branch and touching.
//!
//! The states the output cannot see are removed
//! (`state_space::without_unseen_states`): the rear castor hangs clear of
//! the ground at cruise, and its swivel is neutral.
//!
//! # At the co-simulation's cruise (1 m/s, 250 rad/s at the motors)
//!
//! [`RobotPlant::closed_loop_cruise`], with eq. 7.30 sampled by Tustin at
//! 50 ms (tests in `tests`; the co-simulation in the orchestrator's
//! `closed_loop` tests):
//!
//! ```text
//!                        eq. 7.18   robot     coaxial   pitch frozen   f_visc = 0   co-simulation, 0.25 ms
//! static gain [rad/Vs]   10.526     10.309    10.309    10.309         10.526
//! overshoot              27.07 %    25.31 %   25.64 %   24.48 %        26.61 %      25.80-25.95 %
//! settling 2 %           0.354 s    0.454 s   0.500 s   0.353 s        0.455 s      0.453-0.454 s
//! ```
//!
//! "robot" is the angular drive (the default robot), "coaxial" the same
//! robot with `transmission.coaxial_drive` (the rotor lumped on the axle,
//! the Adams model's layout); the other columns are the angular drive's.
//! The slowest poles, −5.2 ± 25.7j 1/s (4.1 Hz, damping 0.20), are the
//! chassis pitching on the castor's contact: the drives' reaction torque
//! excites it (the coaxial drive's, `J_tot θ''` about the axle, more than
//! the angular drive's `I_wyy θ''`), and the measured spin, relative to the chassis, carries its
//! pitch rate. It alone lengthens the settling: frozen (pitch and pitch
//! rate removed from `ξ`), the settling is eq. 7.18's again. The friction
//! slope lowers the gain and the overshoot by 1.3 points. With the pitch
//! frozen and no friction slope 25.75 % is left against 27.07 %: the full
//! robot mass (an equivalent `J_t = 8.59·10⁻⁴ kg·m²`, 6 % above eq. 7.16's,
//! gives 26.83 % on eq. 7.18) and the remaining couplings of the contacts
//! (wheel slip, lateral and vertical motion; not separated here). The
//! fastest pole, −7430 1/s, is the front castor's swivel stiction.

// The thesis symbols (K_w, K_m, R_a, L_a) and A, B, C keep their capitals.
#![allow(non_snake_case)]

use nalgebra::{Complex, DMatrix, DVector, RowDVector};

use super::plant_model::PlantModel;
use super::state_space::{self, StateSpace};
use crate::body::{Body, BodyParameters, Linearisation};
use crate::gearbox::{Gearbox, GearboxParameters};
use crate::motor::MotorParameters;
use crate::robot::Robot;

/// Half-width \[rad/s\] of the central difference of the friction torque.
const FRICTION_DELTA: f64 = 1e-3;

/// The linearised drive train on the robot (module doc).
#[derive(Debug, Clone)]
pub struct RobotPlant {
    /// Cruise motor speed `ω_m0` [rad/s] (mean of both).
    pub omega_m0: f64,
    /// Friction slope `f_v` at `ω_m0` [N·m·s/rad], motor side.
    pub f_v: f64,
    /// The realisation `δV_a → y`.
    ss: StateSpace,
    poles: Vec<Complex<f64>>,
    K_pw: f64,
}

impl RobotPlant {
    /// The drive trains of `motor` and `gearbox` on `robot` (the body with
    /// `body`'s parameters) cruising straight at `v` \[m/s\].
    pub fn linearise(
        robot: &Robot,
        body: BodyParameters,
        motor: &MotorParameters,
        gearbox: &GearboxParameters,
        v: f64,
    ) -> Result<Self, String> {
        let lin = Body::cruising(robot, body, v)?.linearise()?;
        Self::from_body(&lin, motor, gearbox)
    }

    /// The robot of the co-simulation's closed loop (systems/closed_loop.toml:
    /// the design robot with castor friction, table 7.1's motor, eq. 6.5's
    /// gearbox with `omega_t = 0.3 rad/s`) at the cruise of 1 m/s, 250 rad/s
    /// at the motors.
    pub fn closed_loop_cruise() -> Result<Self, String> {
        let mut gearbox = GearboxParameters::default();
        gearbox.friction.omega_t = 0.3;
        let body = BodyParameters { castor_friction: true, ..BodyParameters::default() };
        Self::linearise(&Robot::design(), body, &MotorParameters::default(), &gearbox, 1.0)
    }

    /// The drive trains on the body's linearisation `lin` (module doc).
    pub fn from_body(
        lin: &Linearisation,
        motor: &MotorParameters,
        gearbox: &GearboxParameters,
    ) -> Result<Self, String> {
        motor.validate()?;
        gearbox.validate()?;
        let MotorParameters { R_a, L_a, K_m, K_w, .. } = *motor;
        let n = gearbox.n;
        let nb = lin.A.nrows();
        let spin = lin.spin;
        let omega_m0 = n * 0.5 * (lin.cruise.spin[0] + lin.cruise.spin[1]);
        let g = Gearbox::new(*gearbox);
        if g.params.friction.in_stiction_zone(omega_m0.abs() - FRICTION_DELTA) {
            return Err(format!(
                "cruise motor speed {omega_m0} rad/s must be outside the gearbox's stiction zone (omega_t = {} rad/s)",
                g.params.friction.omega_t
            ));
        }
        let f_v = (g.tau_f(omega_m0 + FRICTION_DELTA) - g.tau_f(omega_m0 - FRICTION_DELTA))
            / (2.0 * FRICTION_DELTA);
        let N = nb + 2;
        let mut A = DMatrix::zeros(N, N);
        A.view_mut((0, 0), (nb, nb)).copy_from(&lin.A);
        for (j, &s) in spin.iter().enumerate() {
            // δτ_j = n K_m δi_j − n² f_v δθ_j' into the body ...
            for r in 0..nb {
                A[(r, s)] -= lin.B[(r, j)] * n * n * f_v;
                A[(r, nb + j)] = lin.B[(r, j)] * n * K_m;
            }
            // ... and the armature circuit with the back EMF of ω_m = n θ_j'.
            A[(nb + j, s)] = -K_w * n / L_a;
            A[(nb + j, nb + j)] = -R_a / L_a;
        }
        let mut B = DVector::zeros(N);
        (B[nb], B[nb + 1]) = (1.0 / L_a, 1.0 / L_a);
        let mut C = RowDVector::zeros(N);
        (C[spin[0]], C[spin[1]]) = (0.5 * n, 0.5 * n);
        let ss = state_space::without_unseen_states(&StateSpace { A, B, C, D: 0.0 });
        let K_pw = match ss.A.clone().lu().solve(&ss.B) {
            Some(x) => -(&ss.C * x)[0],
            None => return Err("the linearised robot plant has a pole at s = 0".to_string()),
        };
        let poles = state_space::poles(&ss);
        Ok(Self { omega_m0, f_v, ss, poles, K_pw })
    }

    /// The plant's poles [1/s].
    pub fn poles(&self) -> &[Complex<f64>] {
        &self.poles
    }
}

impl PlantModel for RobotPlant {
    /// The gain and poles are finite, the poles off the origin.
    fn validate(&self) -> Result<(), String> {
        crate::require(self.K_pw.is_finite(), "K_pw", self.K_pw, "finite")?;
        match self.poles.iter().find(|p| !(p.norm().is_finite() && p.norm() > 0.0)) {
            Some(p) => Err(format!("robot plant pole {p} must be finite and nonzero")),
            None => Ok(()),
        }
    }

    fn state_space(&self) -> Result<StateSpace, String> {
        self.validate()?;
        Ok(self.ss.clone())
    }

    /// `−C A⁻¹ B`.
    fn K_pw(&self) -> f64 {
        self.K_pw
    }

    fn response(&self, omega: f64) -> Complex<f64> {
        state_space::response(&self.ss, Complex::new(0.0, omega))
    }

    /// The poles' magnitudes.
    fn corners(&self) -> Vec<f64> {
        self.poles.iter().map(|p| p.norm()).collect()
    }
}

#[cfg(test)]
mod tests;
