//! The two transmission lines, motor – gearbox – wheel (thesis ch. 4.3,
//! 6.1): one ratio, stiction zone and set of inertias, the friction line
//! measured on each (eq. 6.4–6.6, 6.9), and the drive's layout.
//!
//! # The drive's layout and its reaction on the base
//!
//! "Between each driving motor and the corresponding wheel an angular
//! gearbox is present" (ch. 4.3): the rotor spins about an axis at right
//! angles to the wheel axle. Table 3.9 puts the motors 18.5 cm ahead of the
//! reducers; agvsim takes the rotor axis along the robot's x axis
//! (`coaxial_drive = false`, the default). The rotor and gearbox inertia
//! `J_r = J_mot + J_rid` spins at `n θ'`, so its angular momentum relative
//! to the base is `n J_r θ'` along x, and the base feels its rate of change
//! about x (roll), not about the wheel axle: angular momentum, not the
//! reflected inertia `n² J_r` of the spin equation, says what the base
//! feels. The drives are mirror images of each other across the robot's
//! x–z plane, so the left rotor's momentum points forward (+x) when its
//! wheel drives forward and the right rotor's backward (−x): equal wheel
//! accelerations cancel, different ones (a turn starting) roll the base.
//! (The other handedness flips only that roll's sign. Table 3.9's motors
//! are also 17.5 cm above the axle, which would fit an axis tilted up to
//! 45° as well; a tilt would move part of the reaction from roll to yaw.)
//!
//! `coaxial_drive = true` lumps each rotor's reflected inertia on its
//! wheel's axle, spinning with the wheel, as the thesis's Adams model does
//! (ch. 7.4): the whole `J_tot θ'` is about the axle, and the base's pitch
//! balance gets the full `R f_cx + J_tot θ''`.
//!
//! Either way the wheel's spin equation keeps `J_tot` (eq. 4.18: the energy
//! is the same), and both models take the layout from one place,
//! [`Transmission::drive_momentum`].

use serde::{Deserialize, Serialize};

use super::wheels::Wheel;
use crate::gearbox::{TransmissionFriction, TransmissionInertia};

/// The two transmission lines, motor – gearbox – wheel (thesis ch. 4.3, 6.1).
///
/// The thesis's models (eq. 5.1, 6.3, ch. 7) take one ratio `n` and one
/// stiction zone `omega_t` for both lines and one set of inertias; what
/// differs between the lines is the friction measured on each (eq. 6.4,
/// 6.9), a [`FrictionLine`] per wheel. [`Self::friction`] assembles a
/// line's whole law of eq. 6.6.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Transmission {
    /// Gear ratio `n` \[1\] of both lines (eq. 4.17).
    pub n: f64,
    /// Half-width `omega_t` [rad/s] of the linear stiction zone of eq. 6.6 at
    /// the motor side, both lines (the thesis's 0.01 rad/s).
    pub omega_t: f64,
    /// `J_w` (the wheel's axial inertia `I_wyy`), `J_mot`, `J_rid`.
    pub inertia: TransmissionInertia,
    /// Left line's friction (wheel 1).
    pub left: FrictionLine,
    /// Right line's friction (wheel 2).
    pub right: FrictionLine,
    /// The drive's layout (module doc): `false` the angular drive of ch.
    /// 4.3, rotor axis along x; `true` each rotor lumped on its wheel's
    /// axle, as the Adams model (ch. 7.4).
    pub coaxial_drive: bool,
}

/// A transmission line's friction at the motor side as ch. 6 fits it: the
/// line `f_visc omega_m + f_coul` of eq. 6.4–6.5 and 6.9.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FrictionLine {
    /// Viscous coefficient `f_visc` [N·m·s/rad].
    pub f_visc: f64,
    /// Coulomb (and breakaway) torque `f_coul` [N·m].
    pub f_coul: f64,
}

impl Default for FrictionLine {
    /// Eq. 6.5: the average of both wheels.
    fn default() -> Self {
        Self::of(TransmissionFriction::EQ6_5_AVERAGE)
    }
}

impl FrictionLine {
    /// The line of a whole friction law.
    pub const fn of(law: TransmissionFriction) -> Self {
        Self { f_visc: law.f_visc, f_coul: law.f_coul }
    }
}

impl Default for Transmission {
    /// Ch. 4.3 (`n = 25`, the inertias) and eq. 6.5 on both lines with the
    /// thesis's zone `omega_t = 0.01 rad/s`.
    fn default() -> Self {
        let law = TransmissionFriction::EQ6_5_AVERAGE;
        Self {
            n: 25.0,
            omega_t: law.omega_t,
            inertia: TransmissionInertia::default(),
            left: FrictionLine::of(law),
            right: FrictionLine::of(law),
            coaxial_drive: false,
        }
    }
}

impl Transmission {
    /// The prototype's lines: eq. 6.9's friction, refined per wheel from the
    /// path tests; ratio, zone and inertias as designed.
    pub fn prototype() -> Self {
        Self {
            left: FrictionLine::of(TransmissionFriction::EQ6_9_LEFT),
            right: FrictionLine::of(TransmissionFriction::EQ6_9_RIGHT),
            ..Self::default()
        }
    }

    /// The friction law of eq. 6.6 of one line.
    pub fn friction(&self, wheel: Wheel) -> TransmissionFriction {
        let line = match wheel {
            Wheel::Left => self.left,
            Wheel::Right => self.right,
        };
        TransmissionFriction { f_visc: line.f_visc, f_coul: line.f_coul, omega_t: self.omega_t }
    }

    /// The angular momentum of `wheel`'s transmission line relative to the
    /// base per unit wheel speed, `k` [kg·m²] in the robot frame, so that
    /// the line holds `k θ'` (module doc): `[±n J_r, J_w, 0]` (+ left, −
    /// right) for the angular drive, `[0, J_tot, 0]` coaxial. The base feels
    /// `−k θ'' − ω × k θ'` from it.
    pub fn drive_momentum(&self, wheel: Wheel) -> [f64; 3] {
        let TransmissionInertia { J_w, J_mot, J_rid } = self.inertia;
        if self.coaxial_drive {
            return [0.0, self.inertia.J_tot(self.n), 0.0];
        }
        let mirror = match wheel {
            Wheel::Left => 1.0,
            Wheel::Right => -1.0,
        };
        [mirror * self.n * (J_mot + J_rid), J_w, 0.0]
    }

    /// Checks `n > 0`, both lines' laws, `J_w > 0` and `J_mot`, `J_rid >= 0`
    /// (all finite); the error names the first bad field.
    pub fn validate(&self) -> Result<(), String> {
        crate::positive("n", self.n)?;
        for (name, wheel) in [("left", Wheel::Left), ("right", Wheel::Right)] {
            // omega_t is the transmission's, not the line's.
            self.friction(wheel).validate().map_err(|e| {
                if e.starts_with("omega_t") {
                    e
                } else {
                    format!("{name}.{e}")
                }
            })?;
        }
        let TransmissionInertia { J_w, J_mot, J_rid } = self.inertia;
        crate::positive("inertia.J_w", J_w)?;
        crate::non_negative("inertia.J_mot", J_mot)?;
        crate::non_negative("inertia.J_rid", J_rid)
    }
}
