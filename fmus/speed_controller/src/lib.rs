//! The `SpeedController` FMU: the velocity-loop controller of thesis ch. 7.4
//! (eq. 7.30 by default) sampled at `Ts`, with the voltage limit `V_max`,
//! anti-windup and the feedforward `u_ff` ([`agv_models::speed_controller`]).
//!
//! # Sampling
//!
//! The samples are at `t_k = t_0 + k Ts`, `t_0` the start time of
//! `fmi2SetupExperiment` (the drive's clock starts with the experiment), `k`
//! an integer counter, with the tolerance and the rules of
//! [`agv_models::speed_controller::clock`]:
//!
//! - Sample `k` is taken in the `fmi2DoStep` that starts at `t_c = t_k`, from
//!   the inputs set for `t_c`: `e[k] = omega_ref − omega_meas` and `u_ff`.
//!   `V_a[k]` is output from `t_k` on and held until `t_{k+1}`.
//! - While the unit sits on a sample instant it has not taken yet (right
//!   after `fmi2ExitInitializationMode`, at `t_0`, and after a step that ends
//!   on `t_k`), its outputs are that sample previewed from the current inputs:
//!   `V_a` is a direct feedthrough there, declared in `ModelStructure`. A
//!   master that reads the outputs before the first step gets `V_a[0]`, and
//!   one that sets the inputs for `t_k` and then reads gets `V_a[k]`.
//! - Between samples the outputs are held and do not depend on the inputs.
//! - A step may start anywhere but must end on or before the next sample
//!   instant. A step with a sample strictly inside it (`t_c < t_k < t_c + h`)
//!   cannot take that sample from the inputs at `t_k`, which the master has
//!   not set, and is refused with `fmi2Error` naming `t_c`, `h` and `Ts`: use
//!   `h = Ts` or an integer fraction of it.
//!
//! # Parameters
//!
//! The voltage limit is the robot's `supply.V_max` (as in the robot file;
//! `0` = no limit), so one robot description binds this unit and the
//! others alike; the controller and its sampling are the unit's own.
//! Parameters are fixed: the controller is rebuilt, at rest, whenever one is
//! set ([`CoSimModel::on_parameter_change`]), so the outputs in
//! initialization mode already use them.
#![allow(non_snake_case)]

use std::sync::LazyLock;

use agv_models::robot::Robot;
use agv_models::speed_controller::{
    Controller, DiscreteController, Discretisation, Sample, SampleClock,
};
use fmi2::schema::Variability;
use fmi2::{CoSimModel, Enumeration, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The unit's state: parameters, inputs, the running controller and its clock.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SpeedControllerFmu {
    /// Velocity constant `K` \[V/rad\] (eq. 7.22, 7.30).
    K: f64,
    /// Lag pairs `(z_i, p_i)` [rad/s] (eq. 7.30); `(0, 0)` is absent.
    z1: f64,
    p1: f64,
    z2: f64,
    p2: f64,
    /// Sample period `Ts` \[s\].
    Ts: f64,
    method: Discretisation,
    /// The robot: its `supply.V_max` is the limit.
    robot: Robot,
    /// Reference and measured motor speed [rad/s], feedforward voltage \[V\].
    omega_ref: f64,
    omega_meas: f64,
    u_ff: f64,
    /// The controller the parameters give, or why they give none.
    controller: Result<DiscreteController, String>,
    /// The sample clock and the sample last taken.
    clock: SampleClock,
}

impl Default for SpeedControllerFmu {
    /// Eq. 7.30 at `Ts = 0.05 s`, Tustin, on the design robot (`V_max = 48 V`).
    fn default() -> Self {
        let c = Controller::eq7_30();
        let mut m = Self {
            K: c.K,
            z1: c.lags[0].z,
            p1: c.lags[0].p,
            z2: c.lags[1].z,
            p2: c.lags[1].p,
            Ts: agv_models::speed_controller::parameters::DEFAULT_TS,
            method: Discretisation::Tustin,
            robot: Robot::design(),
            omega_ref: 0.0,
            omega_meas: 0.0,
            u_ff: 0.0,
            controller: Err(String::new()),
            clock: SampleClock::new(fmi2::TIME_TOLERANCE),
        };
        m.on_parameter_change();
        m
    }
}

robot_parameters::holds_robot!(SpeedControllerFmu, robot);

impl SpeedControllerFmu {
    /// The speed error `omega_ref − omega_meas` [rad/s].
    fn error(&self) -> f64 {
        self.omega_ref - self.omega_meas
    }

    /// What the outputs show now (crate doc); NaN while the parameters give
    /// no controller (initialization mode only: leaving it then fails).
    fn now(&self) -> Sample {
        match &self.controller {
            Ok(c) => self.clock.now(c, self.error(), self.u_ff),
            Err(_) => Sample { V_a: f64::NAN, error: f64::NAN, saturated: false },
        }
    }
}

/// The `method` parameter's items, in [`Discretisation::ALL`]'s order.
static METHOD: Enumeration = Enumeration {
    name: "Discretisation",
    description: "how the continuous controller is sampled",
    items: &[
        ("tustin", "bilinear s = (2/Ts)(z - 1)/(z + 1), no prewarping"),
        ("zoh", "zero-order hold: step invariant"),
        ("forward-euler", "s = (z - 1)/Ts"),
        ("backward-euler", "s = (z - 1)/(z Ts)"),
    ],
};

fn method_value(m: &SpeedControllerFmu) -> i32 {
    Discretisation::ALL.iter().position(|d| *d == m.method).expect("ALL lists every method") as i32
        + 1
}

type V = Variable<SpeedControllerFmu>;

const INPUTS: &[&str] = &["omega_ref", "omega_meas", "u_ff"];

static VARIABLES: LazyLock<Vec<V>> = LazyLock::new(|| {
    let own = vec![
        fmi2::field!(V::input, "omega_ref", "rad/s", "reference motor speed", omega_ref),
        fmi2::field!(V::input, "omega_meas", "rad/s", "measured motor speed", omega_meas),
        fmi2::field!(V::input, "u_ff", "V", "feedforward voltage, added before the limit", u_ff),
        // Piecewise constant between samples: discrete, not continuous.
        V {
            variability: Variability::Discrete,
            ..V::output(
                "V_a",
                "V",
                "armature voltage of the last sample, held until the next",
                |m| m.now().V_a,
            )
            .depends_on(INPUTS)
        },
        V {
            variability: Variability::Discrete,
            ..V::output(
                "error",
                "rad/s",
                "speed error omega_ref - omega_meas of the last sample",
                |m| m.now().error,
            )
            .depends_on(&["omega_ref", "omega_meas"])
        },
        V::boolean_output("saturated", "V_a sits at the limit +-V_max", |m| m.now().saturated)
            .depends_on(INPUTS),
        fmi2::field!(V::parameter, "K", "V/rad", "velocity constant K_cw (eq. 7.22, 7.30)", K)
            .min(0.0),
        fmi2::field!(
            V::parameter,
            "z1",
            "rad/s",
            "zero of lag 1 (eq. 7.30); z1 = p1 = 0: absent",
            z1
        )
        .min(0.0),
        fmi2::field!(V::parameter, "p1", "rad/s", "pole of lag 1 (eq. 7.30)", p1).min(0.0),
        fmi2::field!(
            V::parameter,
            "z2",
            "rad/s",
            "zero of lag 2 (eq. 7.30); z2 = p2 = 0: absent",
            z2
        )
        .min(0.0),
        fmi2::field!(V::parameter, "p2", "rad/s", "pole of lag 2 (eq. 7.30)", p2).min(0.0),
        fmi2::field!(V::parameter, "Ts", "s", "sample period (ch. 7.3)", Ts).min(0.0),
        V::enumeration_parameter("method", "discretisation", &METHOD, method_value, |m, v| {
            m.method = Discretisation::ALL[v as usize - 1]
        }),
    ];
    robot_parameters::table(own, &["supply.V_max"])
});

impl CoSimModel for SpeedControllerFmu {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "SpeedController",
        description: "Speed controller of the Agilino AGV's drives (thesis eq. 7.30) sampled at Ts, with voltage limit, anti-windup and feedforward",
        default_experiment: (0.0, 1.0, 0.05),
        equations: "C(s) = K/s (1 + s/z1)/(1 + s/p1) (1 + s/z2)/(1 + s/p2)   (eq. 7.29-7.30)\n\
                    sampled at t_k = t_0 + k Ts by method (Tustin without prewarping by default):\n\
                    x[k+1] = x[k] + Psi x[k] + Gamma e[k],  u[k] = C x[k] + D e[k],  e = omega_ref - omega_meas\n\
                    V_a[k] = clamp(u[k] + u_ff[k], -V_max, V_max), held until t_(k+1); V_max: supply.V_max (0 = no limit)\n\
                    anti-windup: the integrator state is set so that u[k] = V_a[k] - u_ff[k], and at the limit\n\
                    an update that would move the output further out is skipped\n\
                    a step must end on or before the next sample instant",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    /// Builds the controller from the parameters, at rest.
    fn on_parameter_change(&mut self) {
        self.controller = Controller::from_pairs(self.K, &[(self.z1, self.p1), (self.z2, self.p2)])
            .and_then(|c| {
                DiscreteController::new(&c, self.method, self.Ts, self.robot.supply.V_max)
            });
    }

    fn set_start_time(&mut self, start: f64) {
        self.clock.start(start);
    }

    fn initialize(&mut self) -> Result<(), String> {
        self.controller.as_ref().map(|_| ()).map_err(Clone::clone)
    }

    #[inline]
    fn do_step(&mut self, t: f64, h: f64, _warnings: &mut Vec<String>) -> Result<(), String> {
        let (e, u_ff) = (self.error(), self.u_ff);
        let c = self.controller.as_mut().expect("fmi2ExitInitializationMode checked it");
        self.clock.step(c, t, h, e, u_ff)
    }
}

fmi2::export_fmu!(SpeedControllerFmu);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_valid_and_the_items_are_the_methods() {
        fmi2::model::check_table::<SpeedControllerFmu>().unwrap();
        let names: Vec<&str> = METHOD.items.iter().map(|(n, _)| *n).collect();
        let methods: Vec<&str> = Discretisation::ALL.iter().map(|d| d.name()).collect();
        assert_eq!(names, methods);
    }

    #[test]
    fn the_robots_supply_limits_the_voltage() {
        use fmi2::model::{get_boolean, get_real, set_real, variable};
        // The prototype through the parameters: its 48 V supply.
        let proto = Robot::prototype();
        let mut m = SpeedControllerFmu::default();
        let mut count = 0;
        for q in agv_models::robot::QUANTITIES {
            if variable::<SpeedControllerFmu>(q.name).is_ok() {
                set_real(&mut m, q.name, (q.get)(&proto)).unwrap();
                count += 1;
            }
        }
        assert_eq!(count, 1);
        m.initialize().unwrap();
        // At rest V_a[0] = b0 e + u_ff: a feedforward alone beyond the
        // supply sits at +-supply.V_max, one within it passes as it is.
        let V_a = |m: &mut SpeedControllerFmu, u_ff: f64| {
            set_real(m, "u_ff", u_ff).unwrap();
            (get_real(m, "V_a").unwrap(), get_boolean(m, "saturated").unwrap())
        };
        assert_eq!(V_a(&mut m, 60.0), (proto.supply.V_max, true));
        assert_eq!(V_a(&mut m, -60.0), (-proto.supply.V_max, true));
        assert_eq!(V_a(&mut m, 30.0), (30.0, false));
        // A 24 V supply.
        set_real(&mut m, "supply.V_max", 24.0).unwrap();
        m.initialize().unwrap();
        assert_eq!(V_a(&mut m, 30.0), (24.0, true));
        assert_eq!(V_a(&mut m, 20.0), (20.0, false));
    }
}
