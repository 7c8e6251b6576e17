//! The upper volume on its springs (ch. 4.1 item 4): "the upper body is
//! connected to the robot base through three springs `[k_x, k_y, k_z]`",
//! so that its mass centre shifts a little under acceleration and braking
//! and changes the share of the weight on the contacts. Off by default
//! ([`super::UpperVolumeSprings`]): the upper volume is then part of the
//! rigid chassis, as in the thesis's ch. 3-5 model.
//!
//! # Model
//!
//! On, the upper volume's mass `M_m` is a body of its own that translates
//! relative to the chassis by `δ` (chassis frame, zero at its rigid place
//! `p_m` of the `chassis` module's table) but turns with it: the springs
//! are translational, the rotation locked, so its own rotational inertia
//! stays in the chassis's tensor and only its mass leaves the chassis
//! (which is then the base, the wheels' and the castors' masses and the
//! upper volume's inertia: 7.72 kg for the design robot). The springs and
//! their dampers act along the chassis axes:
//!
//! ```text
//! F_s       = −R (K δ + C δ')          on the upper volume, from the base
//! K         = diag(k_x, k_y, k_z),  C = diag(2 ζ √(k_i M_m))
//! M_m a_m   = M_m g + F_s
//! chassis   : −F_s at the upper volume's mass centre r_m = r_G + R ρ,  ρ = p_m + δ − c_G
//! δ''       = Rᵀ(a_m − a_G) − ω' × ρ − ω × (ω × ρ) − 2 ω × δ'    (chassis frame)
//! ```
//!
//! with `c_G`, `r_G`, `a_G` the chassis's (without the upper volume's
//! mass) and `ω` in the chassis frame. The reaction at `r_m` is what the
//! potential `½ δᵀ K δ` gives (its derivative in the chassis's attitude is
//! the moment `ρ × F_s` of the chassis's `−F_s`), so the springs store and
//! the dampers dissipate, `δ'ᵀ C δ' >= 0`, and nothing else. The forces
//! depend on the state only, so the accelerations follow explicitly: the
//! chassis's first, then `δ''`.
//!
//! # Defaults
//!
//! The thesis gives no values. 5e5 N/m on each axis put the 57.9 kg upper
//! volume at `√(k/M_m)/2π = 14.8 Hz` on a fixed base, a stiff bolted
//! structure: 1.14 mm of static deflection, 0.12 mm under the 1 m/s² of a
//! hard start. `ζ = 0.2` is a frame on damped mounts, more than a bolted
//! steel frame's 0.02-0.1: on a fixed base its rings decay to a tenth
//! within `ln 10/(ζ ω) = 0.12 s`. Less is not always sound with the
//! kinematic castors of ch. 5 (castor friction off): held on a 5° slope,
//! creeping at 0.4 mm/s, the upper volume's fore-aft mode (31 Hz: it
//! swings against the chassis and the rolling wheels) disturbed by 0.1 mm
//! swings the speed through the castors' align speed (1 mm/s); at `ζ =
//! 0.1` each flip of their heading kicks it again, a limit cycle of ±20
//! µm and ±7 N on the castor; at 0.15 it dies out. With castor friction
//! on, even 0.05 settles.
//!
//! # At rest
//!
//! `Body::new` sets `δ` to its static value `K⁻¹ Rᵀ M_m g` at the rest
//! attitude (`δ_z = −M_m g / k_z` on flat ground), so the robot starts at
//! rest on its springs as it does on its contacts.

// Thesis symbols (M_m) keep their capitals.
#![allow(non_snake_case)]

use nalgebra::{Matrix3, Vector3};

use super::UpperVolumeSprings;

/// The upper volume and its springs, gathered once.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, serde::Deserialize)]
pub(super) struct Springs {
    /// Upper volume's mass `M_m` \[kg\].
    pub(super) mass: f64,
    /// Its mass centre's rigid place `p_m` \[m\], chassis frame.
    pub(super) rest: Vector3<f64>,
    /// Stiffness `K` \[N/m\] and damping `C` \[N·s/m\] along the chassis axes.
    pub(super) k: Vector3<f64>,
    pub(super) c: Vector3<f64>,
}

/// What the chassis feels from the upper volume at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Reaction {
    /// `ρ`: the upper volume's mass centre from the chassis's \[m\],
    /// chassis frame.
    pub(super) rho: Vector3<f64>,
    /// `F_s` \[N\], world frame: on the upper volume; the chassis gets `−F_s`.
    pub(super) force: Vector3<f64>,
}

impl Springs {
    /// The springs of `params` on an upper volume of `mass` \[kg\] whose
    /// mass centre's rigid place is `rest` \[m\] (chassis frame).
    pub(super) fn new(params: &UpperVolumeSprings, mass: f64, rest: Vector3<f64>) -> Self {
        let k = Vector3::new(params.k_x, params.k_y, params.k_z);
        let c = k.map(|k| 2.0 * params.zeta * (k * mass).sqrt());
        Self { mass, rest, k, c }
    }

    /// The static deflection `K⁻¹ Rᵀ M_m g` \[m\] at attitude `rot` under
    /// `gravity` \[m/s²\] (world): the springs carry the upper volume's weight.
    pub(super) fn static_deflection(
        &self,
        rot: &Matrix3<f64>,
        gravity: &Vector3<f64>,
    ) -> Vector3<f64> {
        (rot.transpose() * gravity * self.mass).component_div(&self.k)
    }

    /// The springs' force on the upper volume at deflection `delta` and
    /// rate `delta_rate` (chassis frame), for a chassis of mass centre
    /// `centre` (chassis frame) at attitude `rot`.
    #[inline]
    pub(super) fn reaction(
        &self,
        rot: &Matrix3<f64>,
        centre: &Vector3<f64>,
        delta: &Vector3<f64>,
        delta_rate: &Vector3<f64>,
    ) -> Reaction {
        let local = -(self.k.component_mul(delta) + self.c.component_mul(delta_rate));
        Reaction { rho: self.rest + delta - centre, force: rot * local }
    }

    /// `δ''` \[m/s²\] (chassis frame) for the reaction `r`, the chassis's
    /// attitude `rot`, `g − a_G` \[m/s²\] (gravity less the chassis's
    /// mass-centre acceleration, world), its angular velocity `w` and
    /// acceleration `w_dot` (chassis frame), and the deflection rate
    /// `delta_rate`.
    #[inline]
    pub(super) fn deflection_acceleration(
        &self,
        r: &Reaction,
        rot: &Matrix3<f64>,
        g_less_a_G: &Vector3<f64>,
        w: &Vector3<f64>,
        w_dot: &Vector3<f64>,
        delta_rate: &Vector3<f64>,
    ) -> Vector3<f64> {
        // a_m − a_G with a_m = g + F_s / M_m.
        rot.transpose() * (g_less_a_G + r.force / self.mass)
            - w_dot.cross(&r.rho)
            - w.cross(&w.cross(&r.rho))
            - 2.0 * w.cross(delta_rate)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::testing::assert_close;

    fn springs() -> Springs {
        let params = UpperVolumeSprings { enabled: true, k_x: 1e5, k_y: 2e5, k_z: 4e5, zeta: 0.5 };
        Springs::new(&params, 50.0, Vector3::new(0.1, 0.0, 0.3))
    }

    #[test]
    fn damping_is_the_ratio_of_critical_on_the_upper_volume() {
        // c = 2 ζ √(k M): 2 · 0.5 · √(1e5 · 50) = 2236.07 N·s/m.
        let s = springs();
        assert_close(s.c.x, 5e6f64.sqrt(), 1e-9);
        assert_close(s.c.z, 2e7f64.sqrt(), 1e-9);
        let r = s.reaction(
            &Matrix3::identity(),
            &Vector3::zeros(),
            &Vector3::new(0.0, 0.0, -1e-3),
            &Vector3::new(0.0, 0.0, 0.1),
        );
        assert_close(r.force.z, 400.0 - 0.1 * 2e7f64.sqrt(), 1e-9);
        assert_eq!(r.rho, Vector3::new(0.1, 0.0, 0.299));
    }

    #[test]
    fn the_static_deflection_carries_the_weight_in_any_attitude() {
        let s = springs();
        let rot = *nalgebra::Rotation3::from_euler_angles(0.1, -0.2, 0.7).matrix();
        let g = Vector3::new(0.0, 0.0, -9.81);
        let delta = s.static_deflection(&rot, &g);
        let r = s.reaction(&rot, &Vector3::zeros(), &delta, &Vector3::zeros());
        assert!((r.force + g * s.mass).norm() < 1e-12, "{}", r.force);
        // Level: only k_z deflects, by M g / k_z.
        let level = s.static_deflection(&Matrix3::identity(), &g);
        assert_eq!(level, Vector3::new(0.0, 0.0, -50.0 * 9.81 / 4e5));
    }

    #[test]
    fn a_deflection_held_in_a_spinning_chassis_needs_the_centripetal_force() {
        // The chassis spins at w about z, not accelerating otherwise; the
        // upper volume held at ρ on a circle: a_m = w × (w × ρ) = −w² ρ_h,
        // so δ'' = 0 when the springs give M (a_m − g).
        let s = springs();
        let w = Vector3::new(0.0, 0.0, 2.0);
        let rot = Matrix3::identity();
        let g = Vector3::new(0.0, 0.0, -9.81);
        let rho = s.rest; // chassis mass centre at the origin, δ = 0
        let needed = (w.cross(&w.cross(&rho)) - g) * s.mass;
        assert_eq!(w.cross(&w.cross(&rho)), Vector3::new(-0.4, 0.0, 0.0));
        let r = Reaction { rho, force: needed };
        let zero = Vector3::zeros();
        let acc = s.deflection_acceleration(&r, &rot, &g, &w, &zero, &zero);
        assert!(acc.norm() < 1e-12, "{acc}");
        // A relative velocity adds the Coriolis term −2 w × δ'.
        let rate = Vector3::new(0.5, 0.0, 0.0);
        let acc = s.deflection_acceleration(&r, &rot, &g, &w, &zero, &rate);
        assert!((acc - Vector3::new(0.0, -2.0, 0.0)).norm() < 1e-12, "{acc}");
    }
}
