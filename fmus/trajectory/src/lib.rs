//! The `Trajectory` FMU: the reference motion of the logic centre as a
//! function of time, the nine-phase profile of thesis ch. 5 (test 4, table
//! 5.1; [`agv_models::trajectory::TurnTest`]), its nominal pose (eq. 5.2)
//! and the wheel and motor speed references (eq. 5.1, 4.17).
//!
//! It has no inputs: every output is a function of the FMU's time `t` only
//! (no direct feedthrough). The model keeps `t`, `0` until the first step
//! and `t + h` after a step from `t`, and evaluates the profile there:
//! `v`, `v_dot`, `omega`, `omega_dot` from [`Profile::motion`], `x`, `y`,
//! `psi` from [`Profile::pose`] (heading exact; position exact on arcs and by
//! 8-point Gauss-Legendre quadrature, to rounding, on the ramps), the wheel
//! speeds `(v -+ b1 omega)/R` and accelerations `(v_dot -+ b1 omega_dot)/R`
//! (eq. 5.1, left at `+b1` first) and the motor speeds `n` times the wheel's
//! (eq. 4.17). Before the profile starts (`t < 0`) it rests at the origin;
//! after its end `v` and `omega` are held (zero for this family; to a few
//! 1e-17 with jerk limits, the rounding of the ramps' pieces).
//!
//! # The family and the thesis tests
//!
//! The parameters are a `TurnTest`'s: the turn is given by its angle
//! (`turn_angle`, negative turns right); `turn_angle = 0` is the straight run
//! (tests 2, 3) whose single cruise lasts `2 t_cruise`. Checked against
//! `Profile`:
//!
//! | test | parameters (others = test 4) | same profile as |
//! |---|---|---|
//! | 4 (and 5a, 5b, which drive test 4's path) | defaults | `Profile::test4()` |
//! | 6a | `omega_max = 0.05` | `Profile::test6a()` |
//! | 6b | `v_max = 0.5` | `Profile::test6b()` |
//! | 6c | `a_max = 2` | `Profile::test6c()` |
//! | 6d | `alpha_max = 1.4` | `Profile::test6d()` |
//! | 7 (spin in place) | `v_max = 0`, `t_cruise = 0` | `Profile::test7()` |
//! | 2 (straight) | `turn_angle = 0`, `v_max = 0.1`, `t_cruise = 3` | `Profile::test2()` |
//! | 3 (straight) | `turn_angle = 0`, `v_max = 1.0`, `t_cruise = 3` | `Profile::test3()` |
//!
//! The family, its straight run at `turn_angle = 0` and the checks are
//! [`agv_models::trajectory::nine_phase_profile`]'s. Not in the family: the
//! lap of ch. 6.3 (`Lap`).
//!
//! # Jerk limits
//!
//! `j_max` \[m/s³\] and `j_omega_max` \[rad/s³\] limit the jerk of the `v`
//! and `ω` ramps: each becomes the third-degree ramp of ch. 8.2 (the
//! acceleration rises at the jerk limit, holds `a_max` or `alpha_max`, and
//! falls back), so `v_dot` and `omega_dot` are continuous. A ramp by `Δv`
//! lasts `Δv/a_max + a_max/j_max`, or `2 sqrt(Δv/j_max)` when `Δv <
//! a_max²/j_max` and the acceleration peaks at `sqrt(Δv j_max)` below
//! `a_max`. The pose stays exact and the turn still ends at `turn_angle` (the
//! constant turn is shorter by what the longer `ω` ramps add). `0`, the
//! default, keeps the thesis's trapezoids bit for bit; with `turn_angle = 0`,
//! `j_max = 0.25`, `v_max = 1`, `t_cruise = 3` the unit runs ch. 8.2's
//! third-degree straight (`StraightTest::JERK_LIMITED`). The two limits are
//! separate parameters because `v` and `ω` have separate acceleration
//! limits. The default stop time stays test 4's: a jerk-limited run lasts
//! longer, by `2 a_max/j_max + alpha_max/j_omega_max` when both ramps reach
//! their accelerations (each `v` ramp gains `a_max/j_max`; the `ω` ramps'
//! gain comes off the constant turn but for `alpha_max/j_omega_max`).
//!
//! # Reference step
//!
//! `step_size` \[rad/s\] ([`ReferenceStep`]) is added to both motor-speed references
//! `omega_mL_ref`, `omega_mR_ref` from `step_time` on: the speed loop's
//! step test of ch. 7.4 (fig. 7.6), here on top of the profile so that it
//! can start from cruise. The nominal motion, pose and wheel references
//! are the profile's alone. Put `step_time` on a sample instant `k Ts` of
//! the speed controllers to compare with the sampled-loop analysis.
//!
//! # Look-ahead
//!
//! The `*_ahead` outputs (`v_ahead`, `v_dot_ahead`, `omega_ahead`,
//! `omega_dot_ahead`, `psi_ahead`, `omega_mL_ahead`, `omega_mR_ahead`) are
//! the same quantities `preview` \[s\] later (0, the default: now). A
//! feedforward through a sampled speed controller wants them one sample
//! `Ts` ahead: the controller holds the feedforward voltage over its
//! sample, and the motor, a few ms fast, settles to the speed that voltage
//! asks for within it, so a voltage computed for the reference at the
//! sample's end meets the reference there instead of lagging it by one
//! sample's rise (`systems/closed_loop_ff.toml`).
//!
//! # Parameters and time
//!
//! The wheel radius, the half track and the gear ratio are the robot's
//! (`driving_wheel.R`, `driving_wheel.b1`, `transmission.n`, as in the robot
//! file), so one robot description binds this unit and the others alike;
//! the profile and the reference step are the unit's own.
//!
//! The profile is built from the parameters in `fmi2ExitInitializationMode`
//! ([`CoSimModel::initialize`]), which refuses a bad combination by naming
//! the parameter. Each parameter set also rebuilds it when the values so far
//! form a valid profile ([`CoSimModel::on_parameter_change`]), so outputs
//! read in initialization mode (at the start time of `fmi2SetupExperiment`)
//! already follow the parameters; before any set they are the test-4
//! profile's.
#![allow(non_snake_case)]

use std::sync::LazyLock;

use agv_models::kinematics::Motion;
use agv_models::kinematics::{DriveGeometry, Wheels};
use agv_models::robot::Robot;
use agv_models::trajectory::{nine_phase_profile, Profile, ReferenceStep, TurnTest};
use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The unit's state: the profile's parameters and the profile built from
/// them, the robot and the drive geometry built from it, and the time.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct TrajectoryFmu {
    /// The nine-phase profile's parameters (`turn_angle = 0`: straight).
    test: TurnTest,
    /// The profile of `test`, rebuilt when a parameter is set.
    profile: Profile,
    /// The robot: `driving_wheel.R`, `driving_wheel.b1` and
    /// `transmission.n` (eq. 5.1, 4.17) are parameters.
    robot: Robot,
    /// Wheel radius `R` and half track `b1` of `robot` for eq. 5.1.
    geometry: DriveGeometry,
    /// The FMU's time \[s\]: 0 until the first step, `t + h` after one.
    t: f64,
    /// Reference step: `size` \[rad/s\] added to both motor-speed references
    /// from `time` \[s\] on (see the crate doc).
    step: ReferenceStep,
    /// How far ahead \[s\] the `*_ahead` outputs look (see the crate doc).
    preview: f64,
}

impl Default for TrajectoryFmu {
    /// Test 4 on the design robot (`R = 0.1 m`, `b1 = 0.25 m`, `n = 25`).
    fn default() -> Self {
        let mut unit = Self {
            test: TurnTest::TEST4,
            profile: Profile::test4(),
            robot: Robot::design(),
            geometry: DriveGeometry::default(),
            t: 0.0,
            step: ReferenceStep::default(),
            preview: 0.0,
        };
        unit.on_parameter_change();
        unit
    }
}

robot_parameters::holds_robot!(TrajectoryFmu, robot);

impl TrajectoryFmu {
    /// The reference motion at the FMU's time.
    fn motion(&self) -> Motion {
        self.profile.motion(self.t)
    }

    /// The reference motion `preview` ahead of the FMU's time.
    fn motion_ahead(&self) -> Motion {
        self.profile.motion(self.t + self.preview)
    }

    /// Wheel speeds [rad/s] (eq. 5.1).
    fn wheels(&self) -> Wheels {
        let m = self.motion();
        self.geometry.wheel_speeds(m.v, m.omega)
    }

    /// Motor-speed references [rad/s] (eq. 4.17) with the reference step,
    /// at time `t`.
    fn motor_references_at(&self, t: f64) -> Wheels {
        let m = self.profile.motion(t);
        let w = self.geometry.wheel_speeds(m.v, m.omega).to_motor(self.robot.transmission.n);
        let step = self.step.at(t);
        Wheels { left: w.left + step, right: w.right + step }
    }

    /// Motor-speed references at the FMU's time.
    fn motor_references(&self) -> Wheels {
        self.motor_references_at(self.t)
    }

    /// Wheel accelerations [rad/s2] (eq. 5.1 differentiated).
    fn wheel_accelerations(&self) -> Wheels {
        let m = self.motion();
        self.geometry.wheel_accelerations(m.v_dot, m.omega_dot)
    }
}

type V = Variable<TrajectoryFmu>;

const TURN_ANGLE: &str = "total turn, negative turns right; 0 = straight (tests 2, 3), \
     else |turn_angle| >= what the omega ramps turn (omega_max^2/alpha_max for j_omega_max = 0)";
const J_MAX: &str = "jerk limit |v''| of the v ramps (ch. 8.2 third-degree ramps); 0 = trapezoidal";
const J_OMEGA_MAX: &str =
    "jerk limit |omega''| of the omega ramps (ch. 8.2 third-degree ramps); 0 = trapezoidal";
const PREVIEW: &str = "how far ahead the *_ahead outputs look: one sample Ts for a feedforward \
     through a sampled controller; 0 = now";
const STEP_SIZE: &str =
    "motor-speed reference step added to omega_mL_ref and omega_mR_ref from step_time on; 0 = none";

static VARIABLES: LazyLock<Vec<V>> = LazyLock::new(|| {
    let own = vec![
        V::output("v", "m/s", "longitudinal speed of the logic centre", |m| m.motion().v),
        V::output("v_dot", "m/s2", "longitudinal acceleration", |m| m.motion().v_dot),
        V::output("omega", "rad/s", "yaw rate, counter-clockwise", |m| m.motion().omega),
        V::output("omega_dot", "rad/s2", "yaw acceleration", |m| m.motion().omega_dot),
        V::output("x", "m", "nominal position x = q_1 (eq. 5.2)", |m| m.profile.pose(m.t).x),
        V::output("y", "m", "nominal position y = q_2 (eq. 5.2)", |m| m.profile.pose(m.t).y),
        V::output("psi", "rad", "nominal heading psi = q_3, not wrapped (eq. 5.2)", |m| {
            m.profile.pose(m.t).psi
        }),
        V::output("omega_L_ref", "rad/s", "left wheel speed (v - b1 omega)/R (eq. 5.1)", |m| {
            m.wheels().left
        }),
        V::output("omega_R_ref", "rad/s", "right wheel speed (v + b1 omega)/R (eq. 5.1)", |m| {
            m.wheels().right
        }),
        V::output(
            "omega_mL_ref",
            "rad/s",
            "left motor speed n omega_L_ref (eq. 4.17), plus the reference step",
            |m| m.motor_references().left,
        ),
        V::output(
            "omega_mR_ref",
            "rad/s",
            "right motor speed n omega_R_ref (eq. 4.17), plus the reference step",
            |m| m.motor_references().right,
        ),
        V::output(
            "omega_L_dot_ref",
            "rad/s2",
            "left wheel acceleration (v_dot - b1 omega_dot)/R",
            |m| m.wheel_accelerations().left,
        ),
        V::output(
            "omega_R_dot_ref",
            "rad/s2",
            "right wheel acceleration (v_dot + b1 omega_dot)/R",
            |m| m.wheel_accelerations().right,
        ),
        fmi2::field!(
            V::parameter,
            "v_max",
            "m/s",
            "cruise and turn speed; 0 = spin in place (test 7)",
            test.v_max
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "a_max",
            "m/s2",
            "longitudinal acceleration and deceleration |v_dot| (> 0)",
            test.a_max
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "omega_max",
            "rad/s",
            "yaw rate of the constant turn (> 0)",
            test.omega_max
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "alpha_max",
            "rad/s2",
            "yaw acceleration and deceleration |omega_dot| (> 0)",
            test.alpha_max
        )
        .min(0.0),
        fmi2::field!(V::parameter, "j_max", "m/s3", J_MAX, test.j_max).min(0.0),
        fmi2::field!(V::parameter, "j_omega_max", "rad/s3", J_OMEGA_MAX, test.j_omega_max).min(0.0),
        fmi2::field!(V::parameter, "turn_angle", "rad", TURN_ANGLE, test.turn_angle),
        fmi2::field!(
            V::parameter,
            "t_rest",
            "s",
            "rest at the start and at the end (phases 1 and 9)",
            test.t_rest
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "t_cruise",
            "s",
            "cruise before and after the turn (phases 3 and 7)",
            test.t_cruise
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "step_time",
            "s",
            "time of the motor-speed reference step (ch. 7.4 test signal)",
            step.time
        ),
        fmi2::field!(V::parameter, "step_size", "rad/s", STEP_SIZE, step.size),
        fmi2::field!(V::parameter, "preview", "s", PREVIEW, preview).min(0.0),
        V::output("v_ahead", "m/s", "v at t + preview", |m| m.motion_ahead().v),
        V::output("v_dot_ahead", "m/s2", "v_dot at t + preview", |m| m.motion_ahead().v_dot),
        V::output("omega_ahead", "rad/s", "omega at t + preview", |m| m.motion_ahead().omega),
        V::output("omega_dot_ahead", "rad/s2", "omega_dot at t + preview", |m| {
            m.motion_ahead().omega_dot
        }),
        V::output("psi_ahead", "rad", "psi at t + preview", |m| {
            m.profile.pose(m.t + m.preview).psi
        }),
        V::output("omega_mL_ahead", "rad/s", "omega_mL_ref at t + preview", |m| {
            m.motor_references_at(m.t + m.preview).left
        }),
        V::output("omega_mR_ahead", "rad/s", "omega_mR_ref at t + preview", |m| {
            m.motor_references_at(m.t + m.preview).right
        }),
    ];
    robot_parameters::table(own, &["driving_wheel.R", "driving_wheel.b1", "transmission.n"])
});

/// Test 4's duration \[s\]: the default stop time.
const TEST4_DURATION: f64 = {
    let p = TurnTest::TEST4;
    2.0 * (p.t_rest + p.v_max / p.a_max + p.t_cruise)
        + p.turn_angle / p.omega_max
        + p.omega_max / p.alpha_max
};

impl CoSimModel for TrajectoryFmu {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Trajectory",
        description: "Reference trajectory of the Agilino AGV: the nine-phase profile of thesis ch. 5 (tests 2-4, 6, 7), its nominal pose (eq. 5.2) and the wheel and motor speed references (eq. 5.1)",
        default_experiment: (0.0, TEST4_DURATION, 0.01),
        equations: "phases: rest t_rest | v: 0 -> v_max at a_max | cruise t_cruise | omega: 0 -> omega_max at alpha_max |\n\
                    turn |turn_angle|/omega_max - omega_max/alpha_max | omega -> 0 | cruise t_cruise | v -> 0 | rest t_rest   (test 4, table 5.1)\n\
                    turn_angle = 0: straight run with one cruise of 2 t_cruise (tests 2, 3); v_max = 0: spin in place (test 7)\n\
                    j_max, j_omega_max > 0: each ramp jerk-limited (ch. 8.2), |v''| <= j_max, |omega''| <= j_omega_max, accelerations continuous\n\
                    x' = v cos psi,  y' = v sin psi,  psi' = omega   (eq. 5.2: psi exact, x, y exact on arcs, Gauss-Legendre on ramps)\n\
                    omega_L_ref = (v - b1 omega)/R,  omega_R_ref = (v + b1 omega)/R   (eq. 5.1; L = left at +b1)\n\
                    omega_mL_ref = n omega_L_ref,  omega_mR_ref = n omega_R_ref   (eq. 4.17), each + step_size for t >= step_time\n\
                    R, b1: driving_wheel.*; n: transmission.n (the robot's)\n\
                    omega_L_dot_ref = (v_dot - b1 omega_dot)/R,  omega_R_dot_ref = (v_dot + b1 omega_dot)/R\n\
                    outputs at the FMU's time t (0 before the first step); at rest before t = 0, held after the end\n\
                    *_ahead: v, v_dot, omega, omega_dot, psi, omega_mL_ref, omega_mR_ref at t + preview",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    /// Rebuilds the geometry, and the profile if the parameters so far make
    /// a valid one ([`CoSimModel::initialize`] reports it otherwise).
    fn on_parameter_change(&mut self) {
        let w = &self.robot.driving_wheel;
        self.geometry = DriveGeometry { R: w.R, b1: w.b1 };
        if let Ok(p) = nine_phase_profile(&self.test) {
            self.profile = p;
        }
    }

    fn initialize(&mut self) -> Result<(), String> {
        self.robot.validate()?;
        self.step.validate()?;
        if !(self.preview.is_finite() && self.preview >= 0.0) {
            return Err(format!("preview = {}: must be finite and >= 0", self.preview));
        }
        self.profile = nine_phase_profile(&self.test)?;
        Ok(())
    }

    fn set_start_time(&mut self, start: f64) {
        self.t = start;
    }

    fn do_step(&mut self, t: f64, h: f64, _warnings: &mut Vec<String>) -> Result<(), String> {
        self.t = t + h;
        Ok(())
    }
}

fmi2::export_fmu!(TrajectoryFmu);

#[cfg(test)]
mod tests;
