//! The `Feedforward` FMU: the armature voltage that holds a motor at a
//! required torque and speed, the steady state of the BLDC armature of
//! thesis eq. 7.17:
//!
//! ```text
//! V_a = R_a i_a + L_a di_a/dt + K_w omega_m,   tau_m = K_m i_a   (eq. 7.17)
//! V_ff = gain (R_a tau_m / K_m + K_w omega_m)                    (di_a/dt = 0)
//! ```
//!
//! Fed with the motor torque of the inverse dynamics (`tau_mL`, `tau_mR`,
//! which carry the transmission friction of eq. 6.6 at the motor side) and
//! the motor-speed reference, its output goes to a SpeedController's `u_ff`:
//! the feedback then only corrects what the models miss, instead of having
//! to build the whole back EMF (24 V at 250 rad/s) out of a speed error.
//!
//! # Why the inductance term is left out
//!
//! `L_a di_a/dt` matters only within the armature's time constant
//! `tau_arm = L_a / R_a = 2.7 ms` (table 7.1, eq. 7.19), a twentieth of the
//! controller's sample `Ts = 50 ms`. The controller holds each voltage for a
//! whole sample, so it could not shape the current inside one anyway; after
//! a step of the held voltage the current is at its new steady state within
//! a few `tau_arm`, long before the next sample. What leaving it out costs:
//! each jump of the required torque (the corners of a trapezoidal ramp,
//! where `di_a/dt` would be an impulse) is delivered `tau_arm` late, a lost
//! torque impulse of `tau_arm` times the jump: at the start of the ch. 7.4
//! ramp (0.43 N.m at the motor, acceleration and Coulomb friction at once)
//! 1.2 mN.m.s, 1.4 rad/s of motor speed on `J_t` = 8.1e-4 kg.m2 (eq.
//! 7.16). The hold costs more: the controller
//! samples `V_ff` at each `t_k` and keeps it until `t_(k+1)`, so on a speed
//! ramp the held back EMF trails the reference by up to one sample's rise
//! (12.5 rad/s on that ramp, 250 rad/s2 at the motor), which the feedback
//! must make up.
//!
//! # Parameters
//!
//! The motor constants are the robot's (`motor.R_a`, `motor.K_m`,
//! `motor.K_w`, as in the robot file), so one robot description binds this
//! unit and the BldcMotors it drives alike; `gain`, the fraction of the
//! feedforward applied (1: all of it, 0: off), is the unit's own.
#![allow(non_snake_case)]

use std::sync::LazyLock;

use agv_models::robot::Robot;
use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The unit's state: the robot whose motor it inverts, the gain and the
/// two inputs.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FeedforwardFmu {
    robot: Robot,
    /// Fraction of the feedforward applied, in [0, 1].
    gain: f64,
    /// Required motor torque `tau_m` [N.m].
    tau_m: f64,
    /// Motor-speed reference `omega_m` [rad/s].
    omega_m: f64,
}

impl Default for FeedforwardFmu {
    /// The design robot's motor, all of the feedforward, at rest.
    fn default() -> Self {
        Self { robot: Robot::design(), gain: 1.0, tau_m: 0.0, omega_m: 0.0 }
    }
}

robot_parameters::holds_robot!(FeedforwardFmu, robot);

impl FeedforwardFmu {
    /// `V_ff` \[V\]: eq. 7.17 in steady state, times `gain`.
    fn V_ff(&self) -> f64 {
        let m = &self.robot.motor;
        self.gain * (m.R_a * self.tau_m / m.K_m + m.K_w * self.omega_m)
    }
}

type V = Variable<FeedforwardFmu>;

static VARIABLES: LazyLock<Vec<V>> = LazyLock::new(|| {
    let own = vec![
        fmi2::field!(
            V::input,
            "tau_m",
            "N.m",
            "required motor torque (InverseDynamics' tau_mL or tau_mR)",
            tau_m
        ),
        fmi2::field!(V::input, "omega_m", "rad/s", "motor-speed reference", omega_m),
        V::output(
            "V_ff",
            "V",
            "feedforward voltage gain (R_a tau_m / K_m + K_w omega_m) (eq. 7.17, di_a/dt = 0)",
            FeedforwardFmu::V_ff,
        )
        .depends_on(&["tau_m", "omega_m"]),
        fmi2::field!(
            V::parameter,
            "gain",
            "",
            "fraction of the feedforward applied: 1 = all, 0 = off",
            gain
        )
        .min(0.0)
        .max(1.0),
    ];
    robot_parameters::table(own, &["motor.R_a", "motor.K_m", "motor.K_w"])
});

impl CoSimModel for FeedforwardFmu {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Feedforward",
        description: "Armature-voltage feedforward for the Agilino AGV's speed loop: the steady state of the BLDC armature (thesis eq. 7.17) for a required motor torque and speed",
        default_experiment: (0.0, 1.0, 1e-3),
        equations: "V_a = R_a i_a + L_a di_a/dt + K_w omega_m,  tau_m = K_m i_a   (eq. 7.17)\n\
                    V_ff = gain (R_a tau_m / K_m + K_w omega_m)                   (steady state, di_a/dt = 0)\n\
                    L_a di_a/dt left out: tau_arm = L_a / R_a = 2.7 ms, against the controller's Ts = 50 ms\n\
                    R_a, K_m, K_w: motor.* of the robot file (table 7.1)",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    fn initialize(&mut self) -> Result<(), String> {
        // The glue checks a set against [0, 1], but a NaN passes that check.
        if !(0.0..=1.0).contains(&self.gain) {
            return Err(format!("gain must be in [0, 1], got {}", self.gain));
        }
        // All of the motor's quantities, L_a and i_max too (not parameters
        // here, so the design's): K_m > 0 above all, the divisor.
        self.robot.motor.validate().map_err(|e| format!("motor.{e}"))
    }

    fn do_step(&mut self, _t: f64, _h: f64, _warnings: &mut Vec<String>) -> Result<(), String> {
        Ok(())
    }
}

fmi2::export_fmu!(FeedforwardFmu);

#[cfg(test)]
mod tests;
