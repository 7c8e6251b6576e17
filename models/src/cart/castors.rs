//! The cart's four castors: where they stand, how they share its weight,
//! and what their rolling resistance costs.
//!
//! # Loads
//!
//! The cart does not roll or pitch: its castors' normal forces balance its
//! weight and the moments about the ground under its mass centre of its
//! inertial force `f = m_L (a − g_h)` at its mass-centre height `h_L`, of
//! the hitch's pull on it `f_L = f − F_rr` at the hitch height `z_L`, and
//! of the castors' rolling forces `F_rr` at the ground. With `ρ_i` the
//! castors' positions from the mass centre:
//!
//! ```text
//! Σ N_i        = m_L g_⊥
//! Σ ρ_ix N_i   = −(h_L − z_L) f_x − z_L F_rr,x      (accelerating forward loads the rear)
//! Σ ρ_iy N_i   = −(h_L − z_L) f_y − z_L F_rr,y
//! ```
//!
//! Four castors and three equations: the rigid rectangle is hyperstatic.
//! The loads taken are those of four equal springs under a rigid base, the
//! least-squares (minimum-norm) solution, linear in the positions, which
//! for a load at rest is the lever rule along each side.
//!
//! # Rolling resistance
//!
//! A self-aligned castor rolls along its contact's velocity `v_i = v_C + r
//! e_z × ρ_i` and resists with `c_rr N_i` against it, regularised below
//! [`V_ROLL`] so that a cart at rest feels none:
//!
//! ```text
//! F_i = −c_rr N_i v_i / sqrt(|v_i|² + V_ROLL²)
//! ```
//!
//! The loads depend on the rolling forces and these on the loads; with
//! `c_rr z_L / a_cL` about 1e-2 the fixed point converges tenfold per pass,
//! and [`Cart::ground`] takes [`PASSES`] of it (1e-12 of the forces for
//! the default cart at `c_rr = 0.02`). The swivel friction of a castor
//! turning on its axis is not modelled: self-aligned instantly, the castors
//! do not swivel against it.

// Thesis symbols (N_i, F_rr, …) keep their capitals.
#![allow(non_snake_case)]

use super::Cart;

/// Speed \[m/s\] below which a castor's rolling resistance fades out.
pub const V_ROLL: f64 = 1e-3;

/// Passes of the loads' and rolling forces' fixed point (module doc).
pub const PASSES: usize = 6;

/// What the ground gives the cart through its castors.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Ground {
    /// Normal forces \[N\] of the castors, [`super::CASTORS`]' order.
    pub N: [f64; 4],
    /// Total rolling force `F_rr` \[N\], cart axes.
    pub drag: [f64; 2],
    /// Its moment about the mass centre [N·m].
    pub moment: f64,
}

impl Cart {
    /// The castors' contacts `ρ_i` \[m\] from the ground under the mass
    /// centre, cart (= robot) axes, in [`super::CASTORS`]' order.
    pub fn castor_positions(&self) -> [[f64; 2]; 4] {
        let (ex, ey) = (self.x_cL, self.y_cL);
        let (a, b) = (self.a_cL, self.b_cL);
        [[ex + a, ey + b], [ex + a, ey - b], [ex - a, ey + b], [ex - a, ey - b]]
    }

    /// The castors' normal forces \[N\] (module doc) for the inertial force
    /// `f = m_L (a − g_h)` \[N\] and the rolling force `drag` \[N\] (cart
    /// axes), gravity `g_z` \[m/s²\] along the cart's z axis (negative) and
    /// the hitch at `z_L` \[m\] above the ground.
    ///
    /// The minimum-norm solution in closed form: about the rectangle's
    /// centre the castors' offsets `(±a, ±b)` make the three equations'
    /// columns orthogonal (norms `4`, `4 a²`, `4 b²`), so each castor takes
    /// a quarter of the weight plus its share of the two moments about the
    /// centre, `N_i = W/4 + u_i M_x / 4a² + v_i M_y / 4b²`.
    pub fn castor_loads(&self, f: [f64; 2], drag: [f64; 2], g_z: f64, z_L: f64) -> [f64; 4] {
        let arm = self.h_L - z_L;
        let weight = -self.m_L * g_z;
        // Σ ρ N about the mass centre, then about the rectangle's centre.
        let about_mass_centre = [0, 1].map(|i| -arm * f[i] - z_L * drag[i]);
        let (a, b) = (self.a_cL, self.b_cL);
        let m_x = about_mass_centre[0] - self.x_cL * weight;
        let m_y = about_mass_centre[1] - self.y_cL * weight;
        let (front, left) = (m_x / (4.0 * a), m_y / (4.0 * b));
        let quarter = 0.25 * weight;
        // `CASTORS` order: (+a, +b), (+a, −b), (−a, +b), (−a, −b).
        [
            quarter + front + left,
            quarter + front - left,
            quarter - front + left,
            quarter - front - left,
        ]
    }

    /// The castors' rolling forces for the loads `N` with the mass centre
    /// moving at `v_C` \[m/s\] (cart axes) and the cart turning at `r`
    /// \[rad/s\]: their total \[N\] and moment about the mass centre [N·m].
    pub fn rolling(&self, v_C: [f64; 2], r: f64, N: &[f64; 4]) -> ([f64; 2], f64) {
        let (mut drag, mut moment) = ([0.0; 2], 0.0);
        for (rho, N) in self.castor_positions().iter().zip(N) {
            let v = [v_C[0] - r * rho[1], v_C[1] + r * rho[0]];
            let scale = -self.c_rr * N / (v[0] * v[0] + v[1] * v[1] + V_ROLL * V_ROLL).sqrt();
            let F = [scale * v[0], scale * v[1]];
            drag[0] += F[0];
            drag[1] += F[1];
            moment += rho[0] * F[1] - rho[1] * F[0];
        }
        (drag, moment)
    }

    /// The castors' loads and rolling forces together (module doc) for the
    /// inertial force `f` \[N\], the mass centre's velocity `v_C` \[m/s\] and
    /// yaw rate `r` \[rad/s\] (cart axes), gravity `g_z` and the hitch height
    /// `z_L`. Without rolling resistance, the loads alone.
    pub fn ground(&self, f: [f64; 2], v_C: [f64; 2], r: f64, g_z: f64, z_L: f64) -> Ground {
        self.ground_with(|_| f, v_C, r, g_z, z_L)
    }

    /// [`Self::ground`] for an inertial force that depends on the rolling
    /// force `F_rr`, `f(F_rr)`: a towed cart's is its pull plus the drag
    /// (`body::tow_bar`). The same fixed point, [`PASSES`] of it.
    pub fn ground_with(
        &self,
        f: impl Fn([f64; 2]) -> [f64; 2],
        v_C: [f64; 2],
        r: f64,
        g_z: f64,
        z_L: f64,
    ) -> Ground {
        let mut g =
            Ground { N: self.castor_loads(f([0.0; 2]), [0.0; 2], g_z, z_L), ..Ground::default() };
        if self.c_rr == 0.0 {
            return g;
        }
        for _ in 0..PASSES {
            (g.drag, g.moment) = self.rolling(v_C, r, &g.N);
            g.N = self.castor_loads(f(g.drag), g.drag, g_z, z_L);
        }
        (g.drag, g.moment) = self.rolling(v_C, r, &g.N);
        g
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// At rest with the mass centre `u` behind the rectangle's centre and
    /// `v` left of it, four equal springs under a rigid base deflect on a
    /// plane, so the loads are linear in the castors' positions `(±a, ±b)`
    /// from the centre: `N = W/4 (1 ∓ u/a ± v/b)`, the lever rule along
    /// each side (front pair `W (a − u) / 2a`).
    #[test]
    fn at_rest_the_castors_share_the_weight_by_the_lever_rule() {
        let (u, v) = (0.2, 0.1);
        let cart = Cart { m_L: 250.0, x_cL: u, y_cL: -v, ..Cart::NONE };
        let (a, b, w) = (cart.a_cL, cart.b_cL, 250.0 * 9.81);
        let n = cart.castor_loads([0.0, 0.0], [0.0, 0.0], -9.81, 0.4);
        let load = |front: f64, left: f64| w / 4.0 * (1.0 - front * u / a + left * v / b);
        let want = [load(1.0, 1.0), load(1.0, -1.0), load(-1.0, 1.0), load(-1.0, -1.0)];
        for (got, want) in n.iter().zip(want) {
            assert!((got - want).abs() < 1e-9, "{n:?} {want}");
        }
        assert!((n[0] + n[1] - w * (a - u) / (2.0 * a)).abs() < 1e-9);
        // Accelerating, with the hitch at the mass centre's height: no
        // transfer; 0.2 m below it: f (h_L − z_L) / 2a more on each rear.
        let level = cart.castor_loads([500.0, 0.0], [0.0, 0.0], -9.81, cart.h_L);
        assert!(level.iter().zip(n).all(|(l, r)| (l - r).abs() < 1e-9));
        let low = cart.castor_loads([500.0, 0.0], [0.0, 0.0], -9.81, cart.h_L - 0.2);
        let shift = 500.0 * 0.2 / (2.0 * a) / 2.0;
        assert!((low[2] - n[2] - shift).abs() < 1e-9 && (low[0] - n[0] + shift).abs() < 1e-9);
    }

    /// Rolling straight at constant speed, the castors resist with `c_rr`
    /// of the weight, and the pull at the hitch above the ground against
    /// the drag at the ground tips the cart forward: `a (N_front − N_rear)
    /// = z_L c_rr m_L g` for a cart centred on its castors.
    #[test]
    fn rolling_straight_the_drag_is_c_rr_of_the_weight_and_loads_the_front() {
        let cart = Cart { m_L: 300.0, c_rr: 0.02, ..Cart::NONE };
        let (w, z_L) = (300.0 * 9.81, 0.4);
        let g = cart.ground([0.0, 0.0], [0.5, 0.0], 0.0, -9.81, z_L);
        let drag = -0.02 * w * 0.5 / (0.25f64 + V_ROLL * V_ROLL).sqrt();
        assert!((g.drag[0] - drag).abs() < 1e-9 && g.drag[1].abs() < 1e-12, "{g:?}");
        assert!(g.moment.abs() < 1e-9, "{g:?}");
        let (front, rear) = (g.N[0] + g.N[1], g.N[2] + g.N[3]);
        assert!((front - rear + z_L * g.drag[0] / cart.a_cL).abs() < 1e-9, "{g:?}");
        assert!((front + rear - w).abs() < 1e-9);
        // At rest, nothing.
        let still = cart.ground([0.0, 0.0], [0.0, 0.0], 0.0, -9.81, z_L);
        assert_eq!((still.drag, still.moment), ([0.0; 2], 0.0));
    }

    /// Turning in place about its own mass centre, every castor rolls
    /// across its radius: the drag cancels and the moment is `−c_rr` times
    /// each load times its radius `sqrt(a² + b²)`, all four.
    #[test]
    fn turning_in_place_the_castors_resist_with_a_moment() {
        let cart = Cart { m_L: 200.0, c_rr: 0.015, ..Cart::NONE };
        let g = cart.ground([0.0, 0.0], [0.0, 0.0], 0.5, -9.81, 0.4);
        let radius = (cart.a_cL.powi(2) + cart.b_cL.powi(2)).sqrt();
        let speed = 0.5 * radius;
        let moment =
            -0.015 * 200.0 * 9.81 * radius * speed / (speed * speed + V_ROLL * V_ROLL).sqrt();
        assert!((g.moment - moment).abs() < 1e-9 && g.drag.iter().all(|d| d.abs() < 1e-9), "{g:?}");
    }
}
