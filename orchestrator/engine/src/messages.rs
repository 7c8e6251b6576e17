//! What the FMUs logged at warning level or above during a run, kept for
//! its report (the echo to stderr shows every message as it comes): the
//! first [`Messages::LIMIT`] of them, the rest counted. The instances'
//! logs are drained every [`Messages::EVERY`] steps, so a chatty FMU's
//! messages at any level do not pile up over a long run.
use crate::unit::Unit;
use fmi2::abi::fmi2Status;

/// One message of a component.
#[derive(Debug, Clone, PartialEq)]
pub struct Message {
    pub component: String,
    /// `fmi2Warning`, `fmi2Error`, …
    pub status: &'static str,
    pub category: String,
    pub text: String,
}

/// The messages of a run.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Messages {
    pub kept: Vec<Message>,
    /// Those beyond [`Self::LIMIT`].
    pub dropped: usize,
}

impl Messages {
    /// Most messages kept.
    pub const LIMIT: usize = 200;
    /// Steps between two drains of the instances' logs.
    pub const EVERY: u64 = 64;

    /// Takes what `units` logged since the last call.
    pub(crate) fn collect(&mut self, units: &[Unit]) {
        for unit in units {
            for record in unit.inst.take_log() {
                if record.status < fmi2Status::WARNING {
                    continue;
                }
                if self.kept.len() == Self::LIMIT {
                    self.dropped += 1;
                    continue;
                }
                self.kept.push(Message {
                    component: unit.name.clone(),
                    status: record.status.name(),
                    category: record.category,
                    text: record.message,
                });
            }
        }
    }
}
