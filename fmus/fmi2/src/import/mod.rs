//! The importer: loads any FMI 2.0 Co-Simulation `.fmu` and calls it
//! through a safe API. The orchestrator and every test host use it, so
//! there is one importer.
//!
//! Loading reads `modelDescription.xml` from the archive with the tolerant
//! [`crate::schema`] (which refuses what breaks the standard) and checks
//! the archive lists the platform's binary ([`FmuArchive`], all a check
//! of a system needs), then unzips the
//! archive into a cache directory named by the SHA-256 of its bytes (reused
//! across runs; bounded in size, and renamed into place whole, so runs that
//! start at once never see half of one: see `unpack`), opens
//! the platform's `binaries/linux64/<modelIdentifier>.so` (`win64/….dll`,
//! `darwin64/….dylib`) with libloading and resolves
//! every common and Co-Simulation `fmi2*` function up front, naming all that
//! are missing.
//!
//! The logger: FMI declares it variadic (`message` is a printf format, and
//! FMUs of Dymola, OpenModelica and others pass arguments), and stable Rust
//! cannot define a variadic function. So the logger is a few lines of C
//! (`format_logger.c`, built by `build.rs` with the `cc` crate) that format
//! the message with `vsnprintf`, sized in a first pass so nothing is cut,
//! and hand the text to a Rust [`MessageSink`] through a [`LogTarget`]; the
//! other Rust hosts in the repository (tests that call an FMU's C functions
//! directly) use the same pair. As with every C host, a message whose
//! conversions do not match its arguments is the FMU's undefined behaviour;
//! a literal `%` must be written `%%` (our export glue does).
mod fmu;
mod functions;
mod instance;
mod logger;
mod unpack;

pub use fmu::{read_model_description, Fmu, FmuArchive};
pub use functions::Functions;
pub use instance::{CallError, FmuState, Instance};
pub use logger::{LogRecord, LogTarget, MessageSink};
pub use unpack::{
    cache_root, unpack_cached, unpack_cached_with_limit, unpack_limit, DEFAULT_UNPACK_LIMIT,
    UNPACK_LIMIT_VARIABLE,
};

/// Why an FMU could not be loaded.
#[derive(Debug)]
pub struct LoadError(pub String);

impl std::fmt::Display for LoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for LoadError {}
