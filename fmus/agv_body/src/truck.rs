//! The truck's rows of AgvBody's variable table ([`agv_models::body`]'s
//! `truck` and `tow_bar` modules): the cart's parameters, by the names the
//! InverseDynamics unit gives them (`m_L`, `I_Lzz`, `x_mL`, …,
//! [`agv_models::cart::FIELDS`]); the tow bar's (`tow_bar` off, the
//! default: the truck is docked), which are AgvBody's own (the inverse
//! model takes the truck as docked); and what the truck exchanges with the
//! robot: the hitch's force and torque on the robot (eq. 4.26, robot
//! frame), the truck's four castor loads and its pose. `m_L = 0` (the
//! default): no truck, and the outputs are zero (the pose the robot's).

use fmi2::Variable;

use crate::AgvBodyFmu;

type V = Variable<AgvBodyFmu>;

/// The truck's parameters and outputs.
pub(crate) fn variables() -> Vec<V> {
    let mut rows = robot_parameters::cart_parameters();
    rows.extend([
        V::boolean_parameter(
            "tow_bar",
            "the truck on a compliant tow bar behind the robot; off: docked, rigid in the plane",
            |m| m.params.tow_bar.enabled,
            |m, on| m.params.tow_bar.enabled = on,
        ),
        fmi2::field!(
            V::parameter,
            "k_tow",
            "N/m",
            "tow bar's stiffness in the plane k_t, between the hitch and the truck's eye",
            params.tow_bar.k
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "zeta_tow",
            "",
            "tow bar's damping ratio on the truck's mass: c_t = 2 zeta_tow sqrt(k_t m_L)",
            params.tow_bar.zeta
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "k_tow_psi",
            "N.m/rad",
            "tow bar's yaw stiffness k_psi; 0: a pin, the truck free in yaw",
            params.tow_bar.k_psi
        )
        .min(0.0),
        fmi2::field!(
            V::parameter,
            "zeta_tow_psi",
            "",
            "tow bar's yaw damping ratio: c_psi = 2 zeta_tow_psi sqrt(k_psi I_Lzz)",
            params.tow_bar.zeta_psi
        )
        .min(0.0),
    ]);
    rows.extend([
        V::output(
            "f_tLx",
            "N",
            "truck's force on the robot at the hitch, along its heading (eq. 4.26)",
            |m| m.body.f_tL()[0],
        ),
        V::output(
            "f_tLy",
            "N",
            "truck's force on the robot at the hitch, leftward (eq. 4.26)",
            |m| m.body.f_tL()[1],
        ),
        V::output("tau_tLz", "N.m", "truck's vertical torque on the robot (eq. 4.26)", |m| {
            m.body.tau_tLz()
        }),
        V::output("Fz_truck_FL", "N", "normal force on the truck's front-left castor", |m| {
            m.body.truck_Fz()[0]
        }),
        V::output("Fz_truck_FR", "N", "normal force on the truck's front-right castor", |m| {
            m.body.truck_Fz()[1]
        }),
        V::output("Fz_truck_RL", "N", "normal force on the truck's rear-left castor", |m| {
            m.body.truck_Fz()[2]
        }),
        V::output("Fz_truck_RR", "N", "normal force on the truck's rear-right castor", |m| {
            m.body.truck_Fz()[3]
        }),
        V::output("x_truck", "m", "truck's mass centre x on the plane", |m| m.body.truck_pose().x),
        V::output("y_truck", "m", "truck's mass centre y on the plane", |m| m.body.truck_pose().y),
        V::output(
            "psi_truck",
            "rad",
            "truck's heading (docked: the robot's; towed: its own)",
            |m| m.body.truck_pose().psi,
        ),
    ]);
    rows
}

#[cfg(test)]
mod tests {
    use fmi2::model::{get_real, set_boolean, set_real};
    use fmi2::CoSimModel;

    use crate::AgvBodyFmu;

    fn get(m: &AgvBodyFmu, name: &str) -> f64 {
        get_real(m, name).unwrap()
    }

    /// A 200 kg truck through the parameters: at rest its castors carry its
    /// weight (equal shares, centred), the rod nothing; pulled forward by
    /// 3 N·m on each wheel the rod holds it back and it keeps the heading.
    #[test]
    fn a_truck_set_by_name_stands_on_its_castors_and_is_pulled_at_the_rod() {
        let mut m = AgvBodyFmu::default();
        for (name, value) in [("m_L", 200.0), ("I_Lzz", 30.0), ("x_mL", -0.3)] {
            set_real(&mut m, name, value).unwrap();
        }
        m.initialize().unwrap();
        // (Within what the robot's settling from its start moves.)
        let weight = 200.0 * 9.81;
        let loads = ["FL", "FR", "RL", "RR"].map(|c| get(&m, &format!("Fz_truck_{c}")));
        assert!((loads.iter().sum::<f64>() - weight).abs() < 1e-9, "{loads:?}");
        assert!(loads.iter().all(|n| (n - weight / 4.0).abs() < 0.05), "{loads:?}");
        assert!(get(&m, "f_tLx").abs() < 0.5, "{}", get(&m, "f_tLx"));
        assert!((get(&m, "x_truck") + 0.3).abs() < 1e-3, "{}", get(&m, "x_truck"));
        set_real(&mut m, "tau_L", 3.0).unwrap();
        set_real(&mut m, "tau_R", 3.0).unwrap();
        let mut warnings = Vec::new();
        for k in 0..500 {
            m.do_step(k as f64 * 1e-3, 1e-3, &mut warnings).unwrap();
        }
        assert!(get(&m, "f_tLx") < -10.0, "{}", get(&m, "f_tLx"));
        assert_eq!(get(&m, "psi_truck"), get(&m, "psi"));
        // Accelerating forward with the rod (0.4 m) below the truck's mass
        // centre (0.6 m): its rear castors carry more.
        assert!(get(&m, "Fz_truck_RL") > get(&m, "Fz_truck_FL"));
    }

    #[test]
    fn a_truck_whose_mass_centre_is_off_its_castors_is_refused_by_name() {
        let mut m = AgvBodyFmu::default();
        set_real(&mut m, "m_L", 200.0).unwrap();
        set_real(&mut m, "y_cL", -0.45).unwrap();
        let err = m.initialize().unwrap_err();
        assert!(err.contains("cart.y_cL") && err.contains("cart.b_cL"), "{err}");
        set_real(&mut m, "m_L", -1.0).unwrap();
        set_real(&mut m, "y_cL", 0.0).unwrap();
        let err = m.initialize().unwrap_err();
        assert!(err.contains("cart.m_L"), "{err}");
    }

    /// The same truck on the tow bar, hitched 0.35 m behind the robot: at
    /// rest it stands on its castors behind the hitch; in a turn it keeps
    /// its own heading, lagging the robot's. A hitch inside the robot is
    /// refused by name.
    #[test]
    fn a_towed_truck_set_by_name_trails_behind_the_hitch() {
        let mut m = AgvBodyFmu::default();
        for (name, value) in [("m_L", 200.0), ("I_Lzz", 30.0), ("x_mL", -0.6)] {
            set_real(&mut m, name, value).unwrap();
        }
        set_boolean(&mut m, "tow_bar", true).unwrap();
        let err = m.initialize().unwrap_err();
        assert!(err.contains("hitch.x_L") && err.contains("inside the robot"), "{err}");
        set_real(&mut m, "hitch.x_L", -0.35).unwrap();
        m.initialize().unwrap();
        assert!((get(&m, "x_truck") + 0.95).abs() < 1e-3, "{}", get(&m, "x_truck"));
        let weight = 200.0 * 9.81;
        let loads = ["FL", "FR", "RL", "RR"].map(|c| get(&m, &format!("Fz_truck_{c}")));
        assert!((loads.iter().sum::<f64>() - weight).abs() < 1e-9, "{loads:?}");
        set_real(&mut m, "tau_L", 1.0).unwrap();
        set_real(&mut m, "tau_R", 5.0).unwrap();
        let mut warnings = Vec::new();
        for k in 0..1000 {
            m.do_step(k as f64 * 1e-3, 1e-3, &mut warnings).unwrap();
        }
        assert!(get(&m, "f_tLx") < -10.0, "{}", get(&m, "f_tLx"));
        let (psi, psi_truck) = (get(&m, "psi"), get(&m, "psi_truck"));
        assert!(psi > 0.05 && psi_truck < psi, "{psi} {psi_truck}");
    }
}
