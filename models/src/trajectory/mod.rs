//! Reference motions: piecewise-polynomial profiles of the longitudinal speed
//! `v` and the yaw rate `ω`, and the nominal pose they drive (thesis ch. 5
//! tests 2–7, ch. 6.3, ch. 8.2).
//!
//! The robot has two degrees of mobility, so a trajectory is fixed by the
//! time evolution of two velocities; the thesis chooses `v` and `ω` of the
//! logic centre (ch. 5) and this module does the same. The wheel references
//! follow from [`crate::kinematics::DriveGeometry`] (eq. 5.1).
//!
//! The module reads in four parts: the [`Profile`] of [`Phase`]s and its
//! evaluation (`profile.rs`), the pose of eq. 5.2 along a phase
//! (`pose.rs`), the thesis's scenarios and test profiles (`scenarios/`,
//! built by `builder.rs`), and the `Trajectory` unit's nine-phase family with
//! its reference step (`family.rs`).

mod builder;
mod family;
mod pose;
mod profile;
mod scenarios;
#[cfg(test)]
mod testing;

pub use family::{nine_phase_profile, ReferenceStep};
pub(crate) use pose::GAUSS_LEGENDRE_8;
pub use profile::{Phase, Profile};
pub use scenarios::{Lap, StraightTest, TurnTest};

fn finite(name: &str, value: f64) -> Result<(), String> {
    crate::require(value.is_finite(), name, value, "finite")
}
