//! The co-simulation algorithms (masters): what a macro step does with the
//! coupled units. The execution ([`crate::execution`]) owns the time loop
//! and asks its master for one macro step at a time, in the style of
//! libcosim's split of execution and algorithm.
//!
//! - [`GaussSeidel`]: units step in [`crate::graph::stepping_order`], each
//!   reading the newest outputs of those before it;
//! - [`Jacobi`]: every unit steps from the previous point's outputs
//!   (optionally on a thread pool: the inputs are gathered before any unit
//!   steps, so the result is the same as serial; the pool is kept only if
//!   its first steps were faster than serial ones);
//! - [`MultiRate`]: wraps either; a unit with `every = N` steps once per
//!   N macro steps with communication step N h and holds its outputs
//!   between.
mod gauss_seidel;
mod jacobi;
mod multi_rate;

pub use gauss_seidel::GaussSeidel;
pub use jacobi::Jacobi;
pub use multi_rate::MultiRate;

use crate::coupling::Coupling;
use crate::execution::Halt;

/// A fixed-step master.
pub trait Master {
    /// Macro step `k`, from `t = t0 + k h`: steps every unit the
    /// coupling's schedule has due, over its communication step; stops at
    /// the first unit that fails or ends the run.
    fn step(&mut self, coupling: &mut Coupling, k: u64, t: f64) -> Result<(), Halt>;

    /// The units (by index) in the order they step, for the run report.
    fn order(&self) -> Vec<usize>;
}
