//! The robot's parts, one parameter struct each (thesis tables 3.5–3.11,
//! A.5, A.6; prototype table 6.3): the driving wheels, the merged castors,
//! the base, the upper volume, the hitch, the transmission lines, the bearing
//! and vertical friction and the ground contacts.
//!
//! The vertical friction and the ground contacts live with their laws in
//! `crate::contact` (`robot` re-exports them); the other parts are here, one
//! module per group: the driving wheels and the merged castors
//! (`wheels.rs`), the base, the upper volume and the hitch on the base
//! (`bodies.rs`), the transmission lines (`transmission.rs`), the bearing
//! friction of the design model (`bearing.rs`) and the drive's supply
//! (`supply.rs`).

// Thesis symbols (R, M_m, I_bzz, …) keep their capitals.
#![allow(non_snake_case)]

mod bearing;
mod bodies;
mod supply;
mod transmission;
mod wheels;

pub use bearing::BearingFriction;
pub use bodies::{Base, Hitch, UpperVolume};
pub use supply::Supply;
pub use transmission::{FrictionLine, Transmission};
pub use wheels::{Castor, CastorSide, DrivingWheel, Wheel};
