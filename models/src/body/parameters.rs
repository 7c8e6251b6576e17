//! What the forward model needs beyond the robot set: the ground's slope, the
//! castor layout and friction, the upper volume's springs, the truck and
//! its tow bar, and the integrator's tolerances and limits.

use serde::{Deserialize, Serialize};

use super::CastorLayout;
use crate::cart::Cart;
use crate::environment::Slope;

/// What the forward model needs beyond the robot set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BodyParameters {
    /// The ground plane's slope (angle and world fall direction).
    pub slope: Slope,
    /// The castors: the thesis's merged pair (default) or the real robot's
    /// four (`castor` module).
    pub castor_layout: CastorLayout,
    /// Lateral half-spacing `y_c` \[m\] of each pair of the four-castor
    /// layout: the castors' swivel axes at `y = ±castor_y` (`castor` module).
    pub castor_y: f64,
    /// Castor friction (lateral, self-aligning) on. Ch. 5 has it off.
    pub castor_friction: bool,
    /// The springs between the upper volume and the base (ch. 4.1 item 4;
    /// off by default: rigid).
    pub springs: UpperVolumeSprings,
    /// Height `H` \[m\] of the column that approximates the upper volume's
    /// roll and pitch inertia (`chassis` module): table 3.8's `L_BS`.
    pub upper_volume_height: f64,
    /// Speed `v_a` \[m/s\] below which a castor without friction keeps its
    /// heading (`castor` module).
    pub align_speed: f64,
    /// Relative tolerance of the integrator \[1\].
    pub rtol: f64,
    /// Absolute tolerance of the integrator (SI units of each state).
    pub atol: f64,
    /// Penetration \[m\] beyond which a contact has run away (an error).
    pub max_penetration: f64,
    /// Tilt \[rad\] of the chassis beyond which the robot has tipped over.
    pub tip_angle: f64,
    /// The truck on the robot's hitch, docked (`truck` module) or on the
    /// tow bar; the default has no mass: no truck.
    pub cart: Cart,
    /// The compliant tow bar (`tow_bar` module); off: the truck is docked.
    pub tow_bar: TowBar,
}

impl Default for BodyParameters {
    /// Flat ground, the merged castors (`castor_y = 0.19 m` for the four),
    /// castor friction off (ch. 5), `H = 0.372 m`, `v_a = 1
    /// mm/s`, `rtol = 1e-6`, `atol = 1e-8` (module doc), 5 cm, 30°.
    fn default() -> Self {
        Self {
            slope: Slope::default(),
            castor_layout: CastorLayout::Merged,
            castor_y: 0.19,
            castor_friction: false,
            springs: UpperVolumeSprings::default(),
            upper_volume_height: 0.372,
            align_speed: 1e-3,
            rtol: 1e-6,
            atol: 1e-8,
            max_penetration: 0.05,
            tip_angle: 30f64.to_radians(),
            cart: Cart::NONE,
            tow_bar: TowBar::default(),
        }
    }
}

impl BodyParameters {
    /// Checks the slope, positive castor spacing, the springs, the cart and
    /// the tow bar, height,
    /// speed, tolerances and limits (tip angle in (0, π/2]); the error
    /// names the parameter.
    pub fn validate(&self) -> Result<(), String> {
        self.slope.validate()?;
        self.springs.validate()?;
        self.cart.validate()?;
        self.tow_bar.validate()?;
        crate::positive("castor_y", self.castor_y)?;
        crate::positive("upper_volume_height", self.upper_volume_height)?;
        crate::positive("align_speed", self.align_speed)?;
        crate::positive("rtol", self.rtol)?;
        crate::positive("atol", self.atol)?;
        crate::positive("max_penetration", self.max_penetration)?;
        crate::require(
            self.tip_angle > 0.0 && self.tip_angle <= std::f64::consts::FRAC_PI_2,
            "tip_angle",
            self.tip_angle,
            "in (0, pi/2]",
        )
    }
}

/// The three translational springs `k_x`, `k_y`, `k_z` between the upper
/// volume and the base, with their dampers (`upper_volume` module). The
/// inverse model has none: these are the forward model's, not the robot
/// set's.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct UpperVolumeSprings {
    /// The upper volume on its springs; off, it is part of the rigid
    /// chassis (the thesis's ch. 3-5 model).
    pub enabled: bool,
    /// Stiffness \[N/m\] along the chassis x, y and z axes.
    pub k_x: f64,
    pub k_y: f64,
    pub k_z: f64,
    /// Damping ratio `ζ` \[1\] of each axis on the upper volume's mass:
    /// `c_i = 2 ζ √(k_i M_m)`.
    pub zeta: f64,
}

impl Default for UpperVolumeSprings {
    /// Off; when on, 5e5 N/m on each axis (the 57.9 kg upper volume at
    /// 14.8 Hz, 1.14 mm static deflection) and `ζ = 0.2` (`upper_volume`
    /// module).
    fn default() -> Self {
        Self { enabled: false, k_x: 5e5, k_y: 5e5, k_z: 5e5, zeta: 0.2 }
    }
}

impl UpperVolumeSprings {
    /// Stiffnesses finite and > 0, damping ratio finite and >= 0, by the
    /// AgvBody unit's names (`k_x`, …, `zeta_spring`).
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("k_x", self.k_x)?;
        crate::positive("k_y", self.k_y)?;
        crate::positive("k_z", self.k_z)?;
        crate::non_negative("zeta_spring", self.zeta)
    }
}

/// The compliant tow bar of a towed truck (`tow_bar` module): a
/// spring-damper in the plane between the robot's hitch and the truck's
/// eye, and a spring in yaw. Like the springs, the forward model's own:
/// the inverse model takes the truck as docked.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TowBar {
    /// The truck on the tow bar; off, it is docked rigidly.
    pub enabled: bool,
    /// Stiffness `k_t` \[N/m\] in the plane, both axes.
    pub k: f64,
    /// Damping ratio `ζ_t` \[1\] on the truck's mass: `c_t = 2 ζ_t √(k_t m_L)`.
    pub zeta: f64,
    /// Yaw stiffness `k_ψ` [N·m/rad]; 0: a pin, free in yaw.
    pub k_psi: f64,
    /// Yaw damping ratio `ζ_ψ` \[1\]: `c_ψ = 2 ζ_ψ √(k_ψ I_Lzz)`.
    pub zeta_psi: f64,
}

impl Default for TowBar {
    /// Off; when on, 1e5 N/m (a 260 kg truck at 3.1 Hz, stretched 2.6 mm by
    /// a 1 m/s² pull), `ζ_t = 0.5`, a pin (`k_ψ = 0`), `ζ_ψ = 0.5`.
    fn default() -> Self {
        Self { enabled: false, k: 1e5, zeta: 0.5, k_psi: 0.0, zeta_psi: 0.5 }
    }
}

impl TowBar {
    /// Stiffness finite and > 0, yaw stiffness and damping ratios finite
    /// and >= 0, by the AgvBody unit's names (`k_tow`, …).
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("k_tow", self.k)?;
        crate::non_negative("zeta_tow", self.zeta)?;
        crate::non_negative("k_tow_psi", self.k_psi)?;
        crate::non_negative("zeta_tow_psi", self.zeta_psi)
    }
}
