//! The orchestrator: loads FMI 2.0 Co-Simulation FMUs (any tool's, through
//! [`fmi2::import`]) and runs systems of them (DESIGN section 6).
//!
//! The pieces, in the order a run uses them: a description is read into
//! one [`system::System`] ([`system_toml`]); [`validate`] checks it against
//! the FMUs' model descriptions and resolves every name to a value
//! reference; [`graph`] orders the components and finds algebraic loops;
//! [`execution`] instantiates, initializes and steps them with a master
//! algorithm, handing each recorded row to the [`recorder`]; [`output`]
//! writes the summary and the plots.
//!
//! The domain commands work on [`agv_models`] directly, without FMUs:
//! [`inverse_run`] (`agvsim inverse`, the inverse dynamics along a
//! profile), [`envelope`] (`agvsim envelope`, the safe limits) and
//! [`design`] (`agvsim design`, the speed controller of ch. 7).
pub mod commands;
pub mod design;
pub mod envelope;
pub mod execution;
pub mod graph;
pub mod inspect;
pub mod inverse_run;
pub mod output;
pub mod recorder;
pub mod ssp;
pub mod system;
pub mod system_toml;
pub mod validate;
