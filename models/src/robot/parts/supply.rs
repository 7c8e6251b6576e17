//! The drive's electrical supply: the largest armature voltage, the speed
//! controller's saturation.

use serde::{Deserialize, Serialize};

/// The drive's electrical supply.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Supply {
    /// Largest armature voltage the drive applies `V_max` \[V\]: the
    /// speed controller's saturation (1 m/s needs 24.35 V); `0` means no
    /// limit, as `motor.i_max = 0` does for the current.
    pub V_max: f64,
}

impl Supply {
    /// The 48 V drive.
    pub const DESIGN: Self = Self { V_max: 48.0 };

    /// Checks `V_max` finite and `>= 0`.
    pub fn validate(&self) -> Result<(), String> {
        crate::non_negative("V_max", self.V_max)
    }
}

impl Default for Supply {
    /// [`Self::DESIGN`].
    fn default() -> Self {
        Self::DESIGN
    }
}
