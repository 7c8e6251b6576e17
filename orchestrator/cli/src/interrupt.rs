//! Ctrl-C and SIGTERM for the commands that stop cleanly (`run`, `sweep`).
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

/// SIGINT and SIGTERM, caught for a run or a sweep: the first sets `flag` (the
/// execution stops at the end of its step) and records which it was; a
/// second one, while the first is being handled, ends the process at once.
pub struct Interrupt {
    pub flag: Arc<AtomicBool>,
    signal: Arc<AtomicUsize>,
}

impl Interrupt {
    pub fn register() -> Result<Self, String> {
        use signal_hook::{consts, flag};
        let this = Self { flag: Arc::default(), signal: Arc::default() };
        let fail = |e: std::io::Error| format!("catching signals: {e}");
        for sig in [consts::SIGINT, consts::SIGTERM] {
            // In this order: the shutdown sees the flag as the signal before set it.
            flag::register_conditional_shutdown(sig, 128 + sig, this.flag.clone()).map_err(fail)?;
            flag::register_usize(sig, this.signal.clone(), sig as usize).map_err(fail)?;
            flag::register(sig, this.flag.clone()).map_err(fail)?;
        }
        Ok(this)
    }

    /// The signal that interrupted the run, and the exit code it gives.
    pub fn received(&self) -> (&'static str, u8) {
        let sig = self.signal.load(Ordering::Relaxed) as i32;
        let name = if sig == signal_hook::consts::SIGTERM { "SIGTERM" } else { "SIGINT" };
        (name, u8::try_from(128 + sig).unwrap_or(1))
    }
}
