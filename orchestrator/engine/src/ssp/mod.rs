//! SSP 1.0 (System Structure and Parameterization, Modelica Association):
//! the form other tools exchange co-simulation systems in, read into the
//! same [`crate::system::System`] as the TOML form (DESIGN section 6), and
//! written from it.
//!
//! What is read: `.ssp` archives, directories with `SystemStructure.ssd`
//! and `.ssd` files; FMU components (Co-Simulation) with their connectors
//! (types and units); connections, also to and from the connectors of the
//! systems, with nested systems flattened into one graph ([`read`]);
//! parameter bindings inline or in `.ssv` files, renamed and transformed by
//! `.ssm` mappings ([`parameters`]); the SSD's Units with unit conversion
//! on connections ([`units`]); LinearTransformation and the identity
//! BooleanMappingTransformation on connections; the DefaultExperiment; and
//! agvsim's own settings in an annotation ([`settings`]).
//!
//! What is refused, by name and line: components that are not FMUs (other
//! MIME types, nested SSPs), Model Exchange implementations, signal
//! dictionaries, parameter bindings of other types or relative to the
//! component, Enumeration and Binary parameter values, Integer and
//! Enumeration mapping transformations on connections, and a Boolean
//! mapping on a connection other than the identity (the masters transfer
//! Booleans unchanged).
//!
//! [`write`] exports a system as an archive (`agvsim export-ssp`);
//! [`archive`] unpacks and packs the zip; [`xml`] is the element tree with
//! lines that every SSP file is read into.
pub mod archive;
pub mod parameters;
pub mod read;
pub mod settings;
pub mod units;
pub mod write;
pub mod xml;

pub use read::read;

use std::path::Path;

/// Whether `path` is an SSP: an `.ssp` or `.ssd` file, or a directory with
/// a `SystemStructure.ssd`.
pub fn is_ssp(path: &Path) -> bool {
    path.extension().is_some_and(|e| e == "ssp" || e == "ssd")
        || path.join("SystemStructure.ssd").is_file()
}
