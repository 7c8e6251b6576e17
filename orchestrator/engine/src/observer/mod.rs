//! Observers of a run: each is handed every recorded row as it comes, and
//! told how the run ended.
//!
//! - [`CsvWriter`]: `results.csv`, row by row, so a failed run keeps every
//!   row before the failure;
//! - [`PlotCollector`]: keeps the columns the description's plots draw,
//!   for whoever draws them, within a memory budget ([`decimate`]);
//! - [`Summary`]: `summary.json`, from the run's report, whatever the end.
//!
//! [`OutDir`] holds the directory they write into for one run at a time.
mod csv_writer;
pub mod decimate;
mod out_dir;
mod plot_collector;
mod summary;

pub use csv_writer::{write_number, CsvWriter};
pub use out_dir::OutDir;
pub use plot_collector::PlotCollector;
pub use summary::Summary;

use crate::execution::RunReport;

pub trait Observer {
    /// One recorded row: the time and the recorded values, in the order of
    /// [`crate::plan::Plan::recorded`] (NaN at a String), and the Strings'
    /// values in the same order. An observer that only wants the end of
    /// the run keeps this default.
    fn row(&mut self, _t: f64, _values: &[f64], _texts: &[String]) -> Result<(), String> {
        Ok(())
    }

    /// The run ended, as `report` says.
    fn finish(&mut self, report: &RunReport) -> Result<(), String>;
}
