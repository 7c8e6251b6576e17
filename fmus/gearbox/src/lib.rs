//! The `Gearbox` FMU: the transmission line between a motor and its wheel,
//! an ideal ratio `n` with the regularised Coulomb + viscous friction of
//! thesis eq. 6.6 at the motor side ([`agv_models::gearbox`], eq. 4.15-4.18).
//!
//! It is stateless: its outputs are functions of its inputs. On each step
//! it checks that the stiction zone `omega_t` is wide enough for the
//! communication step and `J_eff` (explicit coupling holds the wheel speed
//! over a step, and a zone too stiff for that makes a wheel at standstill
//! chatter) and logs a warning once per step size when it is not. It also
//! logs, once, when the motor speed first leaves the range of the friction
//! data (`omega_fit`: the lifted-wheel tests of ch. 6.1 reach 166.4 rad/s,
//! and the eq. 6.4-6.5 lines are only valid within it).
//!
//! # Parameters
//!
//! The ratio, the stiction zone and both lines' friction are the robot's
//! (`transmission.n`, `transmission.omega_t`, `transmission.left.f_visc`,
//! … as in the robot file), so one robot description binds every gearbox
//! alike; the Enumeration `wheel` says which line this instance is. `J_eff`
//! is the co-simulation's, not the robot's: the wheel-side inertia the
//! stability check assumes.
#![allow(non_snake_case)]

use std::sync::LazyLock;

use agv_models::gearbox::{Gearbox, GearboxParameters};
use agv_models::robot::{Robot, Wheel};
use fmi2::{CoSimModel, Enumeration, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The unit's state: the robot whose transmission it is, which line, the
/// gearbox built from them, its two inputs, and the step size last warned
/// about.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct GearboxFmu {
    robot: Robot,
    wheel: Wheel,
    gearbox: Gearbox,
    /// Motor torque `tau_m` [N.m].
    tau_m: f64,
    /// Wheel speed `omega_w` [rad/s].
    omega_w: f64,
    /// The communication step the stability warning was last given for.
    warned_for_h: Option<f64>,
    /// The largest motor speed |omega_m| of the friction data [rad/s].
    omega_fit: f64,
    /// Whether leaving `omega_fit` was warned about.
    warned_beyond_fit: bool,
}

/// The fastest lifted-wheel test of ch. 6.1 (table 6.2): eq. 6.4-6.5 hold
/// for |omega_m| <= 166.4 rad/s.
const OMEGA_FIT_CH6: f64 = 166.4;

impl Default for GearboxFmu {
    fn default() -> Self {
        let mut unit = Self {
            robot: Robot::design(),
            wheel: Wheel::Left,
            gearbox: Gearbox::new(GearboxParameters::default()),
            tau_m: 0.0,
            omega_w: 0.0,
            warned_for_h: None,
            omega_fit: OMEGA_FIT_CH6,
            warned_beyond_fit: false,
        };
        unit.on_parameter_change();
        unit
    }
}

robot_parameters::holds_robot!(GearboxFmu, robot);

static WHEEL: Enumeration = Enumeration {
    name: "Wheel",
    description: "which driving wheel's transmission line",
    items: &[("left", "wheel 1, at +b1"), ("right", "wheel 2, at -b1")],
};

type V = Variable<GearboxFmu>;

static VARIABLES: LazyLock<Vec<V>> = LazyLock::new(|| {
    let own = vec![
        fmi2::field!(V::input, "tau_m", "N.m", "motor torque", tau_m),
        fmi2::field!(V::input, "omega_w", "rad/s", "wheel speed", omega_w),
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
        V::enumeration_parameter(
            "wheel",
            "which line this gearbox is: its friction is transmission.<wheel>.*",
            &WHEEL,
            |m| match m.wheel {
                Wheel::Left => 1,
                Wheel::Right => 2,
            },
            |m, v| m.wheel = if v == 2 { Wheel::Right } else { Wheel::Left },
        ),
        fmi2::field!(
            V::parameter,
            "J_eff",
            "kg.m2",
            "wheel-side inertia the friction acts on (for the stability check)",
            gearbox.params.J_eff
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "omega_fit",
            "rad/s",
            "largest |omega_m| of the friction data (ch. 6.1: 166.4); beyond it the friction is extrapolated (warned once)",
            omega_fit
        )
        .min(0.0),
    ];
    robot_parameters::table(
        own,
        &["transmission.n", "transmission.omega_t", "transmission.left", "transmission.right"],
    )
});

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
                    f_visc, f_coul: transmission.<wheel>.* (eq. 6.4-6.5, 6.9); n, omega_t: transmission.*\n\
                    explicit-coupling stability: omega_t >= h n^2 f_coul / J_eff (a warning is logged otherwise)\n\
                    friction data range: |omega_m| <= omega_fit (a warning is logged once beyond it)",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    fn on_parameter_change(&mut self) {
        let t = &self.robot.transmission;
        let p = &mut self.gearbox.params;
        p.n = t.n;
        p.friction = t.friction(self.wheel);
    }

    fn initialize(&mut self) -> Result<(), String> {
        self.robot.transmission.validate().map_err(|e| format!("transmission.{e}"))?;
        self.gearbox.params.validate()
    }

    fn do_step(&mut self, _t: f64, h: f64, warnings: &mut Vec<String>) -> Result<(), String> {
        let omega_m = self.gearbox.omega_m(self.omega_w);
        if omega_m.abs() > self.omega_fit && !self.warned_beyond_fit {
            self.warned_beyond_fit = true;
            warnings.push(format!(
                "the motor speed |omega_m| = {:.1} rad/s is beyond the friction data (|omega_m| <= omega_fit = {} rad/s): \
                 the friction line is extrapolated from here on (warned once)",
                omega_m.abs(),
                self.omega_fit
            ));
        }
        let p = &self.gearbox.params;
        let bound = p.min_stable_omega_t(h);
        // Masters pass steps that differ in the last bits (0.3 - 0.2 is not
        // 0.1): the same step within the FMI time tolerance is warned once.
        let warned =
            self.warned_for_h.is_some_and(|w| (w - h).abs() <= fmi2::TIME_TOLERANCE * w.max(h));
        if p.friction.omega_t < bound && !warned {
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

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2::model::{check_table, get_real, set_real};

    #[test]
    fn table_is_valid() {
        check_table::<GearboxFmu>().unwrap();
    }

    #[test]
    fn a_too_narrow_stiction_zone_is_warned_once_per_step_size() {
        let mut m = GearboxFmu::default();
        set_real(&mut m, "J_eff", 1e-6).unwrap();
        let warnings_for = |m: &mut GearboxFmu, h: f64| {
            let mut warnings = Vec::new();
            m.do_step(0.0, h, &mut warnings).unwrap();
            warnings.len()
        };
        assert_eq!(warnings_for(&mut m, 0.1), 1);
        // The same step as a master computes it, a few ulps off.
        let h = 0.3 - 0.2;
        assert_ne!(h, 0.1);
        assert_eq!(warnings_for(&mut m, h), 0);
        assert_eq!(warnings_for(&mut m, 0.1), 0);
        // Another step size is warned again.
        assert_eq!(warnings_for(&mut m, 0.05), 1);
    }

    #[test]
    fn a_motor_speed_beyond_the_friction_data_is_warned_once() {
        // n = 25: omega_w = 6 rad/s turns the motor at 150 rad/s, inside
        // ch. 6.1's 166.4 rad/s; 7 rad/s (175 rad/s) and -7 are beyond it.
        let mut m = GearboxFmu::default();
        let warnings_at = |m: &mut GearboxFmu, omega_w: f64| {
            set_real(m, "omega_w", omega_w).unwrap();
            let mut warnings = Vec::new();
            m.do_step(0.0, 1e-3, &mut warnings).unwrap();
            // (the stiction-zone warning may come too: not this test's)
            warnings.retain(|w| w.contains("friction data"));
            warnings
        };
        assert!(warnings_at(&mut m, 6.0).is_empty());
        let w = warnings_at(&mut m, 7.0);
        assert_eq!(w.len(), 1);
        assert!(w[0].contains("|omega_m| = 175.0 rad/s") && w[0].contains("166.4"), "{w:?}");
        assert!(warnings_at(&mut m, -7.0).is_empty());
    }

    #[test]
    fn the_wheel_picks_its_line_of_the_robot() {
        // Eq. 6.9's lines; at omega_w = 4 rad/s the motor turns at 100 rad/s,
        // outside the zone: tau_f = f_visc (100 - omega_t) + f_coul (eq. 6.6).
        let mut m = GearboxFmu::default();
        set_real(&mut m, "transmission.left.f_visc", 0.0029).unwrap();
        set_real(&mut m, "transmission.right.f_visc", 0.0032).unwrap();
        set_real(&mut m, "omega_w", 4.0).unwrap();
        let tau_f = |f_visc: f64| f_visc * (100.0 - 0.01) + 0.207;
        assert_eq!(get_real(&m, "tau_f").unwrap(), tau_f(0.0029));
        m.wheel = Wheel::Right;
        m.on_parameter_change();
        assert_eq!(get_real(&m, "tau_f").unwrap(), tau_f(0.0032));
        // One ratio for both lines.
        set_real(&mut m, "transmission.n", 30.0).unwrap();
        assert_eq!(get_real(&m, "omega_m").unwrap(), 120.0);
    }
}
