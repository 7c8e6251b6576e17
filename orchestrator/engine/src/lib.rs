//! A generic FMI 2.0 Co-Simulation engine: it loads FMUs (any tool's,
//! through [`fmi2::import`]) and runs systems of them. It knows nothing of
//! what the FMUs model.
//!
//! The pieces, in the order a run uses them:
//!
//! - describing: a description is read into one [`system::System`], from
//!   TOML ([`system_toml`]) or SSP ([`ssp`], which also writes archives),
//!   with a caller's changes on top ([`load`]), and the shared parameter
//!   set it names ([`shared`]);
//! - planning: [`validate`] checks the system against the FMUs' model
//!   descriptions and resolves every name into a [`plan::Plan`]; [`graph`]
//!   orders the components and finds algebraic loops;
//! - execution: [`execution`] owns the run: it instantiates the units
//!   ([`unit`]) and couples them ([`coupling`]), initializes them
//!   ([`initialization`]), and keeps the time loop;
//! - algorithm: what one macro step does, behind the
//!   [`algorithm::Master`] trait (Gauss-Seidel, Jacobi, multi-rate);
//! - observer: what is done with the recorded rows, behind the
//!   [`observer::Observer`] trait (`results.csv`, the rows plots need,
//!   `summary.json`).
//!
//! [`inspect`] reports what a single FMU offers.
pub mod algorithm;

/// The version of agvsim and the git commit it was built from.
pub const VERSION: &str = concat!(env!("CARGO_PKG_VERSION"), " (", env!("AGVSIM_COMMIT"), ")");

/// The git commit alone (`unknown` outside a git checkout).
pub const COMMIT: &str = env!("AGVSIM_COMMIT");

pub mod coupling;
pub mod execution;
pub mod graph;
mod initialization;
pub mod inspect;
pub mod load;
pub mod messages;
pub mod observer;
pub mod plan;
pub mod shared;
pub mod ssp;
pub mod system;
pub mod system_toml;
mod unit;
pub mod validate;
