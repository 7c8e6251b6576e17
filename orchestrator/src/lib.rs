//! The orchestrator: loads FMI 2.0 Co-Simulation FMUs (any tool's, through
//! [`fmi2::import`]) and runs systems of them.
//!
//! So far it inspects an FMU; system descriptions (TOML, SSP) and the
//! master algorithms are to come (DESIGN section 6).
pub mod inspect;
