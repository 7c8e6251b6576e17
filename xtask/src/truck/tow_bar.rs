//! The truck docked against the same truck towed on the compliant tow bar
//! (a pin, then with a yaw spring): a section of `cargo xtask truck`'s
//! report.

use std::fmt::Write as _;

use agv_models::robot::Robot;

use super::{Study, MASS, RAMP, TEST_4, TRUCK};
use crate::results::Results;

impl Study<'_> {
    /// The same truck docked and towed on the compliant bar (a pin, then
    /// with a yaw spring), all three hitched at the robot's back edge
    /// (`hitch.x_L = −castor.L1`, where a rod may stand and a bar may hang),
    /// its castors with rolling resistance [`C_RR`]: on frictionless
    /// castors nothing would steer a pinned truck.
    pub(super) fn tow_bar(&self, report: &mut String) -> Result<(), String> {
        let edge = format!("body.hitch.x_L={}", -Robot::design().castor.L1);
        let c_rr = format!("body.c_rr={C_RR}");
        let _ = writeln!(
            report,
            "\n## Docked or towed ({MASS} kg, hitch at the robot's back edge)\n\n\
             The tow bar: `k_tow = 1e5 N/m`, `zeta_tow = 0.5`; a pin (`k_tow_psi = 0`) or a yaw \
             spring of {K_PSI} N m/rad. The truck's castors roll with `c_rr = {C_RR}` in all \
             three. Peak hitch force `|f_tL|` and the truck's largest heading difference from \
             the robot's.\n\n\
             | scenario | hitch | max / RMS speed error [rad/s] | end point [mm] | max path error [mm] \
             | peak hitch force [N] | heading lag [deg] | worst friction use |\n\
             |---|---|---|---|---|---|---|---|"
        );
        let hitches: [(&str, Vec<String>); 3] = [
            ("docked", vec![]),
            ("towed, pin", vec!["body.tow_bar=true".into()]),
            (
                "towed, yaw spring",
                vec!["body.tow_bar=true".into(), format!("body.k_tow_psi={K_PSI}")],
            ),
        ];
        for scenario in [&TEST_4, &RAMP] {
            for (k, (name, sets)) in hitches.iter().enumerate() {
                let dir = self.out.join(format!("tow_{}_{k}", scenario.name));
                let sets: Vec<String> =
                    [edge.clone(), c_rr.clone()].into_iter().chain(sets.clone()).collect();
                let m = self.metrics(TRUCK, scenario, &sets, &dir)?;
                let r = Results::read(&dir.join("results.csv"))?;
                let (fx, fy) = (r.column("body.f_tLx")?, r.column("body.f_tLy")?);
                let force = fx.iter().zip(&fy).map(|(x, y)| x.hypot(*y)).fold(0.0, f64::max);
                let (psi, psi_truck) = (r.column("body.psi")?, r.column("body.psi_truck")?);
                let lag =
                    psi.iter().zip(&psi_truck).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
                let _ = writeln!(
                    report,
                    "| {} | {name} | {:.2} / {:.2} | {:.1} | {:.1} | {force:.1} | {:.2} | {:.3} |",
                    scenario.title,
                    m.e_max,
                    m.e_rms,
                    1e3 * m.end_error,
                    1e3 * m.path_error,
                    lag.to_degrees(),
                    m.use_max
                );
            }
        }
        Ok(())
    }
}

/// The tow bar's yaw spring in [`Study::tow_bar`]'s third case [N·m/rad].
const K_PSI: f64 = 2e4;

/// The truck's castors' rolling resistance in [`Study::tow_bar`] \[1\]: a
/// polyurethane castor's order of magnitude.
const C_RR: f64 = 0.02;
