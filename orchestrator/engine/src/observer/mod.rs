//! Observers of a run: each is handed every recorded row as it comes, and
//! told how the run ended.
//!
//! - [`CsvWriter`]: `results.csv`, row by row, so a failed run keeps every
//!   row before the failure;
//! - [`PlotCollector`]: keeps in memory the columns the description's
//!   plots draw, for whoever draws them;
//! - [`Summary`]: `summary.json`, from the run's report.
mod csv_writer;
mod plot_collector;
mod summary;

pub use csv_writer::{write_number, CsvWriter};
pub use plot_collector::PlotCollector;
pub use summary::Summary;

use crate::execution::RunReport;

pub trait Observer {
    /// One recorded row: the time and the recorded values, in the order of
    /// [`crate::plan::Plan::recorded`]. An observer that only wants the end
    /// of the run keeps this default.
    fn row(&mut self, _t: f64, _values: &[f64]) -> Result<(), String> {
        Ok(())
    }

    /// The run ended: `report` is its report when it reached the stop
    /// time, `None` when it failed.
    fn finish(&mut self, report: Option<&RunReport>) -> Result<(), String>;
}
