//! What the forward model needs beyond the robot set: the ground's slope, the
//! castor layout and friction, and the integrator's tolerances and limits.

use serde::{Deserialize, Serialize};

use super::CastorLayout;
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
            upper_volume_height: 0.372,
            align_speed: 1e-3,
            rtol: 1e-6,
            atol: 1e-8,
            max_penetration: 0.05,
            tip_angle: 30f64.to_radians(),
        }
    }
}

impl BodyParameters {
    /// Checks the slope, positive castor spacing, height, speed,
    /// tolerances and limits (tip angle in (0, π/2]); the error names the
    /// parameter.
    pub fn validate(&self) -> Result<(), String> {
        self.slope.validate()?;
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
