//! The `BldcMotor` FMU: the BLDC motor as its DC-equivalent armature circuit
//! (thesis eq. 7.17, table 7.1), integrated exactly over each communication
//! step with `V_a` and `omega_m` held ([`agv_models::motor`]).
#![allow(non_snake_case)]

use std::sync::LazyLock;

use agv_models::motor::Motor;
use agv_models::robot::Robot;
use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The unit's state: the robot it belongs to (its `motor` quantities are
/// the parameters), the motor and its two inputs.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct BldcMotorFmu {
    robot: Robot,
    motor: Motor,
    /// Armature voltage `V_a` \[V\].
    V_a: f64,
    /// Motor shaft speed `omega_m` [rad/s].
    omega_m: f64,
}

impl Default for BldcMotorFmu {
    fn default() -> Self {
        let robot = Robot::design();
        Self { robot, motor: Motor::new(robot.motor), V_a: 0.0, omega_m: 0.0 }
    }
}

robot_parameters::holds_robot!(BldcMotorFmu, robot);

type V = Variable<BldcMotorFmu>;

static VARIABLES: LazyLock<Vec<V>> = LazyLock::new(|| {
    let own = vec![
        fmi2::field!(V::input, "V_a", "V", "armature voltage", V_a),
        fmi2::field!(V::input, "omega_m", "rad/s", "motor shaft speed (held over a step)", omega_m),
        V::output("i_a", "A", "armature current (eq. 7.17)", |m| m.motor.i_a()),
        V::output("tau_m", "N.m", "motor torque tau_m = K_m i_a (eq. 7.17)", |m| m.motor.tau_m()),
        V::output("emf", "V", "back EMF E = K_w omega_m (eq. 7.17)", |m| m.motor.emf(m.omega_m))
            .depends_on(&["omega_m"]),
        V::boolean_output("limited", "the current sits at the drive's limit i_max", |m| {
            m.motor.is_limited()
        }),
    ];
    robot_parameters::table(own, &["motor"])
});

impl CoSimModel for BldcMotorFmu {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "BldcMotor",
        description: "BLDC motor of the Agilino AGV as a DC-equivalent RL circuit (thesis eq. 7.17, table 7.1), exact for held inputs",
        default_experiment: (0.0, 0.1, 1e-3),
        equations: "tau_m = K_m i_a                               (eq. 7.17)\n\
                    E     = K_w omega_m                           (eq. 7.17)\n\
                    L_a di_a/dt = V_a - R_a i_a - E               (eq. 7.17)\n\
                    over a step h with V_a, omega_m held (exact):\n\
                    i_ss = (V_a - K_w omega_m) / R_a\n\
                    i_a(t+h) = i_ss + (i_a(t) - i_ss) exp(-h R_a / L_a)\n\
                    with i_max > 0: i_a clamped to [-i_max, i_max]\n\
                    time constant tau_arm = L_a / R_a   (eq. 7.19)",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    fn on_parameter_change(&mut self) {
        self.motor.params = self.robot.motor;
    }

    fn initialize(&mut self) -> Result<(), String> {
        self.robot.motor.validate().map_err(|e| format!("motor.{e}"))
    }

    #[inline]
    fn do_step(&mut self, _t: f64, h: f64, _warnings: &mut Vec<String>) -> Result<(), String> {
        self.motor.step(self.V_a, self.omega_m, h);
        Ok(())
    }
}

fmi2::export_fmu!(BldcMotorFmu);
