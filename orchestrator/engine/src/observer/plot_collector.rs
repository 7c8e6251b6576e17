//! Keeps the recorded columns that plots draw, so they can be drawn when
//! the run is over, within [`PLOT_MEMORY`]: past it the rows are
//! decimated ([`super::decimate`]), keeping each bucket's extremes, while
//! results.csv keeps every row.
use super::decimate::Decimator;
use super::Observer;
use crate::execution::RunReport;
use crate::system::Plot;

/// The most memory the kept rows take \[bytes\]. 32 MiB holds every row of
/// the shipped systems' runs (the closed loop's 24.5 s recorded every
/// 10 ms are 2451 rows of 23 values, 0.45 MB), and, decimated, thousands
/// of buckets per plot: more than a plot has pixels across.
pub const PLOT_MEMORY: usize = 32 << 20;

pub struct PlotCollector {
    /// The kept columns: their positions among the recorded values…
    columns: Vec<usize>,
    /// …and their names.
    names: Vec<String>,
    rows: Decimator,
    /// Reused for the row being kept.
    row: Vec<f64>,
}

impl PlotCollector {
    /// Keeps the columns of `recorded` (column names) that `plots` draw,
    /// within [`PLOT_MEMORY`].
    pub fn new(plots: &[Plot], recorded: &[String]) -> Self {
        Self::with_budget(plots, recorded, PLOT_MEMORY)
    }

    /// As [`Self::new`], within `bytes`.
    pub fn with_budget(plots: &[Plot], recorded: &[String], bytes: usize) -> Self {
        let drawn: Vec<String> =
            plots.iter().flat_map(|p| p.x.iter().chain(&p.y)).map(|e| e.to_string()).collect();
        let (columns, names): (Vec<usize>, Vec<String>) = recorded
            .iter()
            .enumerate()
            .filter(|(_, n)| drawn.contains(n))
            .map(|(i, n)| (i, n.clone()))
            .unzip();
        let width = 1 + columns.len();
        let budget = bytes / (width * std::mem::size_of::<f64>());
        Self { rows: Decimator::new(width, budget), row: Vec::with_capacity(width), columns, names }
    }

    /// The names of the kept columns.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The kept rows: the time, then the kept columns in the order of
    /// [`Self::names`].
    pub fn rows(&self) -> impl Iterator<Item = &[f64]> {
        self.rows.rows()
    }
}

impl Observer for PlotCollector {
    fn row(&mut self, t: f64, values: &[f64], _texts: &[String]) -> Result<(), String> {
        if !self.columns.is_empty() {
            self.row.clear();
            self.row.push(t);
            self.row.extend(self.columns.iter().map(|&i| values[i]));
            self.rows.push(&self.row);
        }
        Ok(())
    }

    fn finish(&mut self, _report: &RunReport) -> Result<(), String> {
        Ok(())
    }
}
