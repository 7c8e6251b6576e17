//! The `Gearbox` FMU: the transmission line between a motor and its wheel,
//! an ideal ratio `n` with the regularised Coulomb + viscous friction of
//! thesis eq. 6.6 at the motor side ([`agv_models::gearbox`], eq. 4.15-4.18).
//!
//! It is stateless: its outputs are functions of its inputs. On each step
//! it checks that the stiction zone `omega_t` is wide enough for the
//! communication step and `J_eff` (explicit coupling holds the wheel speed
//! over a step, and a zone too stiff for that makes a wheel at standstill
//! chatter) and logs a warning once per step size when it is not.
#![allow(non_snake_case)]

use agv_models::gearbox::{Gearbox, GearboxParameters};
use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The unit's state: the gearbox, its two inputs, and the step size last
/// warned about.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GearboxFmu {
    gearbox: Gearbox,
    /// Motor torque `tau_m` [N.m].
    tau_m: f64,
    /// Wheel speed `omega_w` [rad/s].
    omega_w: f64,
    /// The communication step the stability warning was last given for.
    warned_for_h: Option<f64>,
}

impl Default for GearboxFmu {
    fn default() -> Self {
        Self {
            gearbox: Gearbox::new(GearboxParameters::default()),
            tau_m: 0.0,
            omega_w: 0.0,
            warned_for_h: None,
        }
    }
}

type V = Variable<GearboxFmu>;

static VARIABLES: [V; 11] = [
    V::input("tau_m", "N.m", "motor torque", |m| m.tau_m, |m, v| m.tau_m = v),
    V::input("omega_w", "rad/s", "wheel speed", |m| m.omega_w, |m, v| m.omega_w = v),
    V::output("tau_w", "N.m", "torque delivered to the wheel, n (tau_m - tau_f)", |m| {
        m.gearbox.tau_w(m.tau_m, m.omega_w)
    })
    .depends_on(&["tau_m", "omega_w"]),
    V::output("omega_m", "rad/s", "motor speed, n omega_w (eq. 4.17)", |m| {
        m.gearbox.omega_m(m.omega_w)
    })
    .depends_on(&["omega_w"]),
    V::output("tau_f", "N.m", "transmission friction at the motor side (eq. 6.6)", |m| {
        m.gearbox.tau_f(m.gearbox.omega_m(m.omega_w))
    })
    .depends_on(&["omega_w"]),
    V::boolean_output(
        "stiction",
        "the motor speed is inside the stiction zone |omega_m| < omega_t",
        |m| m.gearbox.params.friction.in_stiction_zone(m.gearbox.omega_m(m.omega_w)),
    )
    .depends_on(&["omega_w"]),
    V::parameter(
        "n",
        "",
        "gear ratio omega_m / omega_w (ch. 4.3)",
        |m| m.gearbox.params.n,
        |m, v| m.gearbox.params.n = v,
    )
    .min(0.0),
    V::parameter(
        "f_visc",
        "N.m.s/rad",
        "viscous friction slope at the motor side (eq. 6.5)",
        |m| m.gearbox.params.friction.f_visc,
        |m, v| m.gearbox.params.friction.f_visc = v,
    )
    .min(0.0),
    V::parameter(
        "f_coul",
        "N.m",
        "Coulomb (breakaway) friction at the motor side (eq. 6.5)",
        |m| m.gearbox.params.friction.f_coul,
        |m, v| m.gearbox.params.friction.f_coul = v,
    )
    .min(0.0),
    V::parameter(
        "omega_t",
        "rad/s",
        "half-width of the stiction zone at the motor side (eq. 6.6)",
        |m| m.gearbox.params.friction.omega_t,
        |m, v| m.gearbox.params.friction.omega_t = v,
    )
    .min(0.0),
    V::parameter(
        "J_eff",
        "kg.m2",
        "wheel-side inertia the friction acts on (for the stability check)",
        |m| m.gearbox.params.J_eff,
        |m, v| m.gearbox.params.J_eff = v,
    )
    .min(0.0),
];

impl CoSimModel for GearboxFmu {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Gearbox",
        description: "Transmission line of the Agilino AGV: ideal gear ratio with the motor + gearbox friction of thesis eq. 6.6",
        default_experiment: (0.0, 1.0, 1e-3),
        equations: "omega_m = n omega_w                                   (eq. 4.17)\n\
                    tau_w   = n (tau_m - tau_f(omega_m))                  (eq. 4.15-4.18)\n\
                    tau_f   = (f_coul / omega_t) omega_m                  if |omega_m| < omega_t  (eq. 6.6)\n\
                    tau_f   = f_visc (omega_m - omega_t) + f_coul         if omega_m >= omega_t\n\
                    tau_f   = f_visc (omega_m + omega_t) - f_coul         if omega_m <= -omega_t\n\
                    presets: eq. 6.4 left 0.0043/0.2065, right 0.0041/0.2082; eq. 6.9 left 0.0029/0.207, right 0.0032/0.207\n\
                    explicit-coupling stability: omega_t >= h n^2 f_coul / J_eff (a warning is logged otherwise)",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    fn initialize(&mut self) -> Result<(), String> {
        self.gearbox.params.validate()
    }

    fn do_step(&mut self, _t: f64, h: f64, warnings: &mut Vec<String>) -> Result<(), String> {
        let p = &self.gearbox.params;
        let bound = p.min_stable_omega_t(h);
        if p.friction.omega_t < bound && self.warned_for_h != Some(h) {
            self.warned_for_h = Some(h);
            warnings.push(format!(
                "omega_t = {} rad/s is below h n^2 f_coul / J_eff = {bound:.4} rad/s (h = {h} s, J_eff = {} kg.m2): \
                 with explicit coupling the stiction zone makes a wheel at standstill chatter; use omega_t >= {bound:.4} rad/s",
                p.friction.omega_t, p.J_eff
            ));
        }
        Ok(())
    }
}

fmi2::export_fmu!(GearboxFmu);
