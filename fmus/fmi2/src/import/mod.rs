//! The importer: loads any FMI 2.0 Co-Simulation `.fmu` and calls it
//! through a safe API. The orchestrator and every test host use it, so
//! there is one importer.
//!
//! Loading unzips the archive into a cache directory named by the SHA-256
//! of its bytes (reused across runs; an extraction is renamed into place
//! whole, so runs that start at once never see half of one), reads
//! `modelDescription.xml` with the tolerant [`crate::schema`], opens
//! `binaries/linux64/<modelIdentifier>.so` with libloading and resolves
//! every common and Co-Simulation `fmi2*` function up front, naming all that
//! are missing.
//!
//! The logger: FMI declares it variadic (`message` is a printf format), and
//! stable Rust cannot define a variadic function. The host logger here is a
//! plain `extern "C"` function with the five fixed arguments, which the
//! x86-64 System V calling convention makes safe to call as the variadic
//! type (ctypes hosts such as FMPy do the same). It therefore sees the
//! format string, not its arguments: messages of FMUs that use `%s`
//! arguments show the format. Our FMUs format in Rust and escape `%`, so
//! their messages arrive whole.
mod fmu;
mod functions;
mod instance;
mod logger;
mod unpack;

pub use fmu::{read_model_description, Fmu};
pub use functions::Functions;
pub use instance::{CallError, FmuState, Instance};
pub use logger::{logger, FixedArgumentLogger, LogRecord};
pub use unpack::{cache_root, unpack_cached};

/// Why an FMU could not be loaded.
#[derive(Debug)]
pub struct LoadError(pub String);

impl std::fmt::Display for LoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for LoadError {}
