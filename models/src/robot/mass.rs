//! The upper volume from its components (eq. 3.7–3.9, 6.7–6.8):
//!
//! ```text
//! M_m   = Σ m_i                                     (eq. 3.7)
//! r_m0  = Σ m_i r_i / M_m                           (eq. 3.8)
//! I_mzz = Σ (I_zz,i + m_i d_i²)                     (eq. 3.9)
//! ```
//!
//! with `d_i` the horizontal distance of part `i` from the vertical axis
//! through `r_m0` and `I_zz,i` its own vertical inertia (zero for the point
//! masses; the bearing structure and, in the prototype, the battery are
//! extended bodies). Eq. 3.7 as printed counts one motor; there are two (table
//! 3.9's `r_M` is the common mass centre of both), which gives table 3.10's
//! 57.9 kg and mass centre. [`design_components`] and [`prototype_components`]
//! hold the lists; the tests check them against tables 3.10 and 6.3.

// Thesis symbols (I_zz, M_B, …) keep their capitals.
#![allow(non_snake_case)]

/// A component of the upper volume for eq. 3.7–3.9: mass, horizontal position
/// of its mass centre in the logic-centre frame `R_a`, and its own vertical
/// inertia (zero for a point mass).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Component {
    /// What it is (table 3.9 wording).
    pub name: &'static str,
    /// Mass `m` \[kg\].
    pub m: f64,
    /// Forward position `x` \[m\] in `R_a`.
    pub x: f64,
    /// Leftward position `y` \[m\] in `R_a`.
    pub y: f64,
    /// Vertical inertia `I_zz` [kg·m²] about its own mass centre.
    pub I_zz: f64,
}

impl Component {
    const fn point(name: &'static str, m: f64, x: f64, y: f64) -> Self {
        Self { name, m, x, y, I_zz: 0.0 }
    }
}

/// Table 3.9 (cm converted to m), with both motors: the design upper volume.
///
/// The bearing structure carries its own vertical inertia `I_BSz = 2.5 kg·m²`
/// (table 3.8). Table 3.9's single `r_M` is the common mass centre of the two
/// motors; both sit there, as eq. 3.8–3.9 use it.
pub fn design_components() -> Vec<Component> {
    vec![
        Component::point("motor 1", 5.1, 0.185, 0.0),
        Component::point("motor 2", 5.1, 0.185, 0.0),
        Component::point("laser scanner 1", 1.45, 0.30, 0.0),
        Component::point("laser scanner 2", 1.45, -0.30, 0.0),
        Component::point("battery", 8.0, -0.16, 0.0),
        Component::point("reducer 1", 5.3, 0.01, 0.11),
        Component::point("reducer 2", 5.3, 0.01, -0.11),
        Component::point("PLC", 1.0, 0.0, 0.315),
        Component::point("charge plate", 2.2, 0.0, -0.335),
        Component { I_zz: 2.5, ..Component::point("bearing structure", 23.0, 0.0, 0.0) },
    ]
}

/// Prototype battery `M_B` \[kg\] and its footprint `L × P` \[m\] (ch. 6.2).
const PROTOTYPE_BATTERY: (f64, f64, f64) = (27.0, 0.540, 0.250);

/// Vertical inertia `I_zB = M_B (L² + P²)/12` [kg·m²] of the prototype's
/// battery, a 540 × 260 × 250 mm box of 27 kg (eq. 6.8: 0.7967, printed 0.8).
pub fn prototype_battery_I_zz() -> f64 {
    let (m, L, P) = PROTOTYPE_BATTERY;
    m * (L * L + P * P) / 12.0
}

/// The prototype's upper volume as components: a **reconstruction**, since
/// ch. 6.2 lists masses but no new positions.
///
/// - MDF bearing structure: `m_BS = 7.52 kg`, `I_zBS = 4894.5 kg·cm²` (eq.
///   6.7), on the vertical axis through the logic centre, like the design's.
/// - Battery: 27 kg, `I_zB` of eq. 6.8. The text puts it "on top of the
///   bearing structure" without a horizontal position; it is placed where the
///   whole list reproduces table 6.3's mass centre (about 9 mm behind and
///   0.5 mm right of the axle).
/// - Motors (2 × 5.1 kg) and reducers (2 × 5.3 kg): "symmetrical with respect
///   to the vertical axis through the logic centre", so the right pair is the
///   left pair turned by 180° about that axis; their distances from it are
///   the design's (table 3.9).
/// - Laser scanners and PLC at their design positions (the PLC at y = 31.5 cm
///   alone accounts for table 6.3's `y_m = 5.1 mm`); no charge plate.
/// - The rest: table 6.3's 62.22 kg exceed the listed 59.22 kg by 3.00 kg
///   (motor drives, which the text calls negligible, and what else is not
///   itemised); lumped as a point mass at the mass centre, so it adds mass
///   but no inertia.
pub fn prototype_components() -> Vec<Component> {
    let (M_m, x_m, y_m) = (62.22, -4.3e-3, 5.1e-3);
    let mut parts = vec![
        Component {
            I_zz: 4894.5e-4,
            ..Component::point("bearing structure (MDF)", 7.52, 0.0, 0.0)
        },
        Component::point("left motor", 5.1, 0.185, 0.0),
        Component::point("right motor", 5.1, -0.185, 0.0),
        Component::point("left reducer", 5.3, 0.01, 0.11),
        Component::point("right reducer", 5.3, -0.01, -0.11),
        Component::point("laser scanner 1", 1.45, 0.30, 0.0),
        Component::point("laser scanner 2", 1.45, -0.30, 0.0),
        Component::point("PLC", 1.0, 0.0, 0.315),
    ];
    let listed = mass(&parts) + PROTOTYPE_BATTERY.0;
    parts.push(Component::point("not itemised (motor drives, ...)", M_m - listed, x_m, y_m));
    // Battery where Σ m r = M_m r_m holds (eq. 3.8 solved for r_B).
    let (m_B, ..) = PROTOTYPE_BATTERY;
    let moment = |coordinate: fn(&Component) -> f64| -> f64 {
        parts.iter().map(|p| p.m * coordinate(p)).sum()
    };
    let x_B = (M_m * x_m - moment(|p| p.x)) / m_B;
    let y_B = (M_m * y_m - moment(|p| p.y)) / m_B;
    parts.push(Component {
        I_zz: prototype_battery_I_zz(),
        ..Component::point("battery", m_B, x_B, y_B)
    });
    parts
}

/// Total mass `Σ m_i` \[kg\] (eq. 3.7).
pub fn mass(parts: &[Component]) -> f64 {
    parts.iter().map(|p| p.m).sum()
}

/// Horizontal mass centre `[x, y] = Σ m_i [x_i, y_i] / Σ m_i` \[m\] (eq. 3.8).
pub fn mass_centre(parts: &[Component]) -> [f64; 2] {
    let m = mass(parts);
    [
        parts.iter().map(|p| p.m * p.x).sum::<f64>() / m,
        parts.iter().map(|p| p.m * p.y).sum::<f64>() / m,
    ]
}

/// Vertical inertia `Σ (I_zz,i + m_i d_i²)` [kg·m²] about the vertical axis
/// through `axis = [x, y]` \[m\] (eq. 3.9, parallel-axis theorem).
pub fn vertical_inertia(parts: &[Component], axis: [f64; 2]) -> f64 {
    parts
        .iter()
        .map(|p| {
            let (dx, dy) = (p.x - axis[0], p.y - axis[1]);
            p.I_zz + p.m * (dx * dx + dy * dy)
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::UpperVolume;
    use crate::testing::assert_close;

    /// Table 3.9's heights \[m\], in the order of `design_components`.
    const DESIGN_Z: [f64; 10] = [0.175, 0.175, 0.07, 0.07, 0.13, 0.0, 0.0, 0.225, 0.0, 0.168];

    #[test]
    fn eq_3_7_with_two_motors_gives_57_9_kg() {
        let parts = design_components();
        assert_close(mass(&parts), 57.9, 1e-12);
        assert_close(mass(&parts), UpperVolume::default().M_m, 1e-12);
        // Eq. 3.7 as printed (one motor) would give 52.8 kg.
        assert_close(mass(&parts[1..]), 52.8, 1e-12);
    }

    #[test]
    fn components_reproduce_table_3_10() {
        let parts = design_components();
        let [x, y] = mass_centre(&parts);
        let z = parts.iter().zip(DESIGN_Z).map(|(p, z)| p.m * z).sum::<f64>() / mass(&parts);
        let I_mzz = vertical_inertia(&parts, [x, y]);
        // Table 3.10 prints [1.23; −0.73; 12.29] cm and 3.78 kg·m².
        assert_eq!(format!("{:.2}", x * 100.0), "1.23");
        assert_eq!(format!("{:.2}", y * 100.0), "-0.73");
        assert_eq!(format!("{:.2}", z * 100.0), "12.29");
        assert_eq!(format!("{I_mzz:.2}"), "3.78");
        // The stored set is table 3.10, to its printed digits.
        let uv = UpperVolume::default();
        assert_close(uv.x_m, x, 5e-5);
        assert_close(uv.y_m, y, 5e-5);
        assert_close(uv.z_m, z, 5e-5);
        assert_close(uv.I_mzz, I_mzz, 5e-3);
        // A.6's rounded offsets are not what the set holds (DESIGN §8).
        assert_ne!((uv.x_m, uv.y_m), (0.012, -0.007));
    }

    #[test]
    fn prototype_upper_volume_is_table_6_3_with_built_inertia() {
        let uv = UpperVolume::prototype();
        assert_eq!((uv.M_m, uv.x_m, uv.y_m, uv.z_m), (62.22, -4.3e-3, 5.1e-3, 332.8e-3));
        // Eq. 6.8 prints 0.8 kg·m².
        assert_eq!(format!("{:.1}", prototype_battery_I_zz()), "0.8");
        assert_close(prototype_battery_I_zz(), 0.796725, 1e-12);

        let parts = prototype_components();
        assert_close(mass(&parts), 62.22, 1e-12);
        let [x, y] = mass_centre(&parts);
        assert_close(x, -4.3e-3, 1e-12);
        assert_close(y, 5.1e-3, 1e-12);
        let rest = parts.iter().find(|p| p.name.starts_with("not itemised")).unwrap();
        assert_close(rest.m, 3.0, 1e-12);
        let battery = parts.iter().find(|p| p.name == "battery").unwrap();
        assert!(battery.x.abs() < 0.01 && battery.y.abs() < 0.001, "{battery:?}");

        // Built: 0.489 + 0.797 (own) + motors 0.349 + reducers 0.129 +
        // scanners 0.261 + PLC 0.099 + battery offset ≈ 2.12 kg·m².
        assert_eq!(format!("{:.2}", uv.I_mzz), "2.12");
        assert_close(uv.I_mzz, vertical_inertia(&parts, [x, y]), 1e-12);
        // Lighter aluminium-free structure: well below the design's 3.78.
        assert!(uv.I_mzz < UpperVolume::default().I_mzz);
    }
}
