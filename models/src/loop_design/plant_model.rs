//! What the loop analysis needs of a plant: the motor speed `φ'` [rad/s]
//! over the armature voltage `V_a` \[V\] as a SISO state-space model, its
//! static gain and its corner frequencies.
//!
//! Two plants implement it: eq. 7.18's rigid drive ([`super::Plant`], the
//! thesis's design model) and the drive train of the co-simulated robot
//! linearised about cruise ([`super::RobotPlant`]). The analysis
//! ([`super::ContinuousLoop`], [`super::SampledLoop`], [`super::LoopReport`])
//! is generic over it, with eq. 7.18 as the default.

// K_pw keeps the thesis's capitals.
#![allow(non_snake_case)]

use std::fmt::Debug;

use nalgebra::Complex;

use super::plant::Plant;
use super::state_space::StateSpace;

/// A plant `V_a → φ'` for the speed loop.
pub trait PlantModel: Clone + Debug {
    /// Checks the parameters; the error names the first bad one.
    fn validate(&self) -> Result<(), String>;
    /// A strictly proper SISO realisation, input `V_a` \[V\], output `φ'`
    /// [rad/s].
    fn state_space(&self) -> Result<StateSpace, String>;
    /// Static gain `K_pw = G_w(0)` [rad/(V·s)] (eq. 7.22).
    fn K_pw(&self) -> f64;
    /// `G_w(jω)` at `omega` [rad/s].
    fn response(&self, omega: f64) -> Complex<f64>;
    /// Corner frequencies [rad/s]: where the analysis's frequency band and
    /// time steps must reach.
    fn corners(&self) -> Vec<f64>;
}

impl PlantModel for Plant {
    fn validate(&self) -> Result<(), String> {
        Plant::validate(self)
    }

    fn state_space(&self) -> Result<StateSpace, String> {
        Plant::state_space(self)
    }

    fn K_pw(&self) -> f64 {
        Plant::K_pw(self)
    }

    fn response(&self, omega: f64) -> Complex<f64> {
        Plant::response(self, omega)
    }

    /// `1/τ_mec` and `1/τ_arm` (eq. 7.19).
    fn corners(&self) -> Vec<f64> {
        vec![1.0 / self.tau_mec, 1.0 / self.tau_arm]
    }
}
