//! The chassis as one rigid body: its mass, mass centre and inertia tensor
//! built from the robot set's parts (parallel-axis theorem), and its rigid
//! motion (where a chassis point is, how fast it moves).
//!
//! # Parts (chassis frame: origin at the logic centre, x forward, y left, z up, z = 0 at the axle)
//!
//! ```text
//! part            mass      position                         own inertia (x, y, z)
//! base            m_b       [d, 0, −h_b]                      I_bxx, I_byy, I_bzz          (table 3.7)
//! upper volume    M_m       [d + x_m, y_m, z_m − h_b]         I_m⊥, I_m⊥, I_mzz            (table 3.10)
//! wheel L / R     m_w       [0, ±b1, 0]                       I_wxx, 0, I_wxx              (table 3.5)
//! castors         m_c       trailing wheel centres            I_cxx, I_cyy, 0              (table 3.6, halved for four)
//! ```
//!
//! - The upper volume's position is `Robot::mass_centre`'s (A.3's use of
//!   `z_m` as the height above the base mass centre, see `robot`).
//! - Its roll and pitch inertia is not in the thesis (A.3 is planar). The
//!   robot set carries no heights of the components, so it is approximated:
//!   for a body symmetric about its vertical axis `Σ m x² = Σ m y² = I_zz/2`,
//!   and a uniform column of height `H` adds `M H²/12`:
//!
//!   ```text
//!   I_m⊥ = I_mzz/2 + M_m H²/12
//!   ```
//!
//!   `H` is [`super::BodyParameters::upper_volume_height`], by default the
//!   bearing structure's length `L_BS = 37.2 cm` (table 3.8), for which the
//!   formula reproduces table 3.8's own `I_BSx = 1.5 kg·m²` from `I_BSz`.
//!   For the design robot it gives 2.56 kg·m²; the point masses of table
//!   3.9 with their heights and `I_BSx` give `I_mxx = 2.26`, `I_myy = 2.59`.
//! - A wheel's axial inertia `I_wyy` is not here: it is in the spin equation
//!   with the reflected rotor inertia (`J_tot`, eq. 4.18).
//! - A castor's mass sits at its trailing wheel centre (swivel angle 0), its
//!   vertical inertia `I_czz` belongs to the swivel joint. The merged front
//!   and rear castors each have table 3.6's mass and inertias; the four
//!   castors of the real layout half of them each (`castor` module), so the
//!   mass and the mass centre are the same in both layouts.

// Thesis symbols (I_bxx, M_m, …) keep their capitals.
#![allow(non_snake_case)]

use nalgebra::{Matrix3, Vector3};

use super::castor::CastorGeometry;
use crate::robot::Robot;

/// Mass, mass centre and central inertia of the chassis.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Chassis {
    /// Total mass `m` \[kg\]: `Robot::M_with_castors`.
    pub mass: f64,
    /// Mass centre `c_G` \[m\] in the chassis frame.
    pub centre: Vector3<f64>,
    /// Inertia tensor \[kg·m²\] about the mass centre, chassis axes.
    pub inertia: Matrix3<f64>,
    /// Its inverse \[1/(kg·m²)\].
    pub inertia_inv: Matrix3<f64>,
}

/// A part: mass \[kg\], mass-centre position \[m\] in the chassis frame, and
/// principal inertias \[kg·m²\] about its own mass centre along the chassis
/// axes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Part {
    pub m: f64,
    pub r: Vector3<f64>,
    pub I: Vector3<f64>,
}

/// Index of the upper volume in [`Chassis::parts`].
pub const UPPER_VOLUME: usize = 1;

impl Chassis {
    /// The parts of the module doc's table, for `robot` with the castors of
    /// `castors` and an upper volume of height `H` \[m\].
    pub fn parts(robot: &Robot, castors: &CastorGeometry, H: f64) -> Vec<Part> {
        let (b, u, w) = (&robot.base, &robot.upper_volume, &robot.driving_wheel);
        let I_m = 0.5 * u.I_mzz + u.M_m * H * H / 12.0;
        let [I_cxx, I_cyy] = castors.I_horizontal;
        let castor = |j| Part {
            m: castors.m,
            r: castors.wheel(j, 0.0).0,
            I: Vector3::new(I_cxx, I_cyy, 0.0),
        };
        let wheel = |y: f64| Part {
            m: w.m_w,
            r: Vector3::new(0.0, y, 0.0),
            I: Vector3::new(w.I_wxx, 0.0, w.I_wxx),
        };
        let mut parts = vec![
            Part {
                m: b.m_b,
                r: Vector3::new(b.d, 0.0, -b.h_b),
                I: Vector3::new(b.I_bxx, b.I_byy, b.I_bzz),
            },
            Part {
                m: u.M_m,
                r: Vector3::new(b.d + u.x_m, u.y_m, u.z_m - b.h_b),
                I: Vector3::new(I_m, I_m, u.I_mzz),
            },
            wheel(w.b1),
            wheel(-w.b1),
        ];
        parts.extend((0..castors.count()).map(castor));
        parts
    }

    /// Sums `parts`: total mass, mass centre, and the inertia about it by the
    /// parallel-axis theorem `I_G = Σ (I_i + m_i (|ρ_i|² E − ρ_i ρ_iᵀ))`,
    /// `ρ_i = r_i − c_G`. Errors if the tensor is not invertible.
    pub fn from_parts(parts: &[Part]) -> Result<Self, String> {
        let mass: f64 = parts.iter().map(|p| p.m).sum();
        let centre = parts.iter().map(|p| p.r * p.m).sum::<Vector3<f64>>() / mass;
        let inertia = parts
            .iter()
            .map(|p| {
                let rho = p.r - centre;
                Matrix3::from_diagonal(&p.I)
                    + (Matrix3::identity() * rho.norm_squared() - rho * rho.transpose()) * p.m
            })
            .sum::<Matrix3<f64>>();
        let inertia_inv = inertia
            .try_inverse()
            .ok_or_else(|| format!("chassis inertia tensor is singular: {inertia}"))?;
        Ok(Self { mass, centre, inertia, inertia_inv })
    }
}

/// The chassis's rigid motion at one instant, in the world frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChassisMotion {
    /// Chassis-to-world rotation.
    pub rot: Matrix3<f64>,
    /// Mass-centre position `r_G` \[m\].
    pub r: Vector3<f64>,
    /// Mass-centre velocity `v_G` \[m/s\].
    pub v: Vector3<f64>,
    /// Angular velocity `ω` \[rad/s\], world axes.
    pub w: Vector3<f64>,
    /// Mass centre `c_G` \[m\] in the chassis frame.
    pub centre: Vector3<f64>,
}

impl ChassisMotion {
    /// World position of the chassis point at `p` \[m\] in the chassis frame.
    #[inline]
    pub fn point(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.r + self.rot * (p - self.centre)
    }

    /// World velocity \[m/s\] of the chassis point now at world position `p`.
    #[inline]
    pub fn velocity(&self, p: &Vector3<f64>) -> Vector3<f64> {
        self.v + self.w.cross(&(p - self.r))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::body::castor::CastorLayout;
    use crate::robot::Robot;
    use crate::testing::{assert_close, assert_rel};

    fn with(layout: CastorLayout) -> (Robot, Chassis) {
        let robot = Robot::design();
        let castors = CastorGeometry::new(&robot, layout, 0.19);
        let parts = Chassis::parts(&robot, &castors, 0.372);
        (robot, Chassis::from_parts(&parts).unwrap())
    }

    fn design() -> (Robot, Chassis) {
        with(CastorLayout::Merged)
    }

    #[test]
    fn mass_and_mass_centre_are_the_robot_sets_with_castors() {
        let (robot, c) = design();
        assert_close(c.mass, robot.M_with_castors(), 1e-12);
        // Without the castors the mass centre is Robot::mass_centre().
        let castor_moment = {
            let g = CastorGeometry::new(&robot, CastorLayout::Merged, 0.19);
            (g.wheel(0, 0.0).0 + g.wheel(1, 0.0).0) * robot.castor.m_c
        };
        let without = (c.centre * c.mass - castor_moment) / robot.M();
        let expected = Vector3::from(robot.mass_centre());
        assert!((without - expected).norm() < 1e-15, "{without} vs {expected}");
        // Ahead of the axle and to the right (table 3.10).
        assert!(c.centre.x > 0.0 && c.centre.y < 0.0);
    }

    #[test]
    fn vertical_inertia_about_the_logic_centre_is_robot_J_plus_castors() {
        let (robot, c) = design();
        // I_zz about the vertical axis through the logic centre.
        let d2 = c.centre.x.powi(2) + c.centre.y.powi(2);
        let I_zz_O = c.inertia[(2, 2)] + c.mass * d2;
        let g = CastorGeometry::new(&robot, CastorLayout::Merged, 0.19);
        let castors: f64 =
            [0, 1].iter().map(|&s| robot.castor.m_c * g.wheel(s, 0.0).0.x.powi(2)).sum();
        assert_rel(I_zz_O, robot.J() + castors, 1e-12);
    }

    #[test]
    fn four_castors_keep_the_mass_and_add_their_lateral_offset_to_roll_and_yaw() {
        let (robot, merged) = design();
        let (_, four) = with(CastorLayout::Four);
        assert_close(four.mass, merged.mass, 1e-13);
        assert!((four.centre - merged.centre).norm() < 1e-15);
        // Each pair at ±y_c instead of on the axis: m_c y_c² per pair about
        // x and z, nothing about y, and no product of inertia (symmetry).
        let gain = 2.0 * robot.castor.m_c * 0.19f64.powi(2);
        let expected = Matrix3::from_diagonal(&Vector3::new(gain, 0.0, gain));
        let diff = four.inertia - merged.inertia;
        assert!((diff - expected).norm() < 1e-14, "{diff}");
        assert_close(gain, 0.01444, 1e-12);
    }

    #[test]
    fn tensor_is_symmetric_positive_and_its_inverse_inverts() {
        let (_, c) = design();
        assert!((c.inertia - c.inertia.transpose()).norm() < 1e-15);
        let eig = c.inertia.symmetric_eigenvalues();
        assert!(eig.iter().all(|&e| e > 0.0), "{eig}");
        // Triangle inequality of principal moments.
        let mut e: Vec<f64> = eig.iter().copied().collect();
        e.sort_by(f64::total_cmp);
        assert!(e[0] + e[1] >= e[2]);
        assert!((c.inertia * c.inertia_inv - Matrix3::identity()).norm() < 1e-12);
        // The mass centre's offset couples the axes a little: y_m < 0 and
        // the upper volume above it give a small I_yz.
        assert!(c.inertia[(1, 2)].abs() > 0.0 && c.inertia[(1, 2)].abs() < 0.05);
    }

    #[test]
    fn column_approximation_reproduces_table_3_8() {
        // I_BSx = I_BSz/2 + m L²/12 = 2.5/2 + 23 · 0.372²/12 = 1.52 ≈ 1.5.
        let I = 0.5 * 2.5 + 23.0 * 0.372f64.powi(2) / 12.0;
        assert_eq!(format!("{I:.1}"), "1.5");
        let (robot, _) = design();
        let castors = CastorGeometry::new(&robot, CastorLayout::Merged, 0.19);
        let upper = Chassis::parts(&robot, &castors, 0.372)[1];
        assert_close(upper.I.x, 0.5 * 3.78 + 57.9 * 0.372f64.powi(2) / 12.0, 1e-12);
        assert_eq!(format!("{:.2}", upper.I.x), "2.56");
    }

    #[test]
    fn parallel_axis_of_a_single_offset_point() {
        let parts = [
            Part { m: 2.0, r: Vector3::new(1.0, 0.0, 0.0), I: Vector3::zeros() },
            Part { m: 2.0, r: Vector3::new(-1.0, 0.0, 0.0), I: Vector3::new(0.1, 0.2, 0.3) },
        ];
        let c = Chassis::from_parts(&parts).unwrap();
        assert_eq!(c.centre, Vector3::zeros());
        assert_close(c.inertia[(0, 0)], 0.1, 1e-15);
        assert_close(c.inertia[(1, 1)], 0.2 + 4.0, 1e-15);
        assert_close(c.inertia[(2, 2)], 0.3 + 4.0, 1e-15);
        let flat = [Part { m: 1.0, r: Vector3::zeros(), I: Vector3::new(1.0, 0.0, 1.0) }];
        assert!(Chassis::from_parts(&flat).unwrap_err().contains("singular"));
    }

    #[test]
    fn chassis_points_move_rigidly() {
        let m = ChassisMotion {
            rot: Matrix3::identity(),
            r: Vector3::new(1.0, 2.0, 0.1),
            v: Vector3::new(0.5, 0.0, 0.0),
            w: Vector3::new(0.0, 0.0, 2.0),
            centre: Vector3::new(0.01, 0.0, 0.05),
        };
        let p = m.point(&Vector3::new(0.01, 1.0, 0.05));
        assert_eq!(p, Vector3::new(1.0, 3.0, 0.1));
        // One metre to the left of the mass centre, turning left at 2 rad/s.
        assert_eq!(m.velocity(&p), Vector3::new(0.5 - 2.0, 0.0, 0.0));
    }
}
