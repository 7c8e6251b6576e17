//! Keeps in memory the recorded columns that plots draw, so they can be
//! drawn when the run is over.
use super::Observer;
use crate::execution::RunReport;
use crate::system::Plot;

pub struct PlotCollector {
    /// The kept columns: their positions among the recorded values…
    columns: Vec<usize>,
    /// …and their names.
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl PlotCollector {
    /// Keeps the columns of `recorded` (column names) that `plots` draw.
    pub fn new(plots: &[Plot], recorded: &[String]) -> Self {
        let drawn: Vec<String> =
            plots.iter().flat_map(|p| p.x.iter().chain(&p.y)).map(|e| e.to_string()).collect();
        let (columns, names) = recorded
            .iter()
            .enumerate()
            .filter(|(_, n)| drawn.contains(n))
            .map(|(i, n)| (i, n.clone()))
            .unzip();
        Self { columns, names, rows: Vec::new() }
    }

    /// The names of the kept columns.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The kept rows: the time, then the kept columns in the order of
    /// [`Self::names`].
    pub fn rows(&self) -> &[Vec<f64>] {
        &self.rows
    }
}

impl Observer for PlotCollector {
    fn row(&mut self, t: f64, values: &[f64]) -> Result<(), String> {
        if !self.columns.is_empty() {
            self.rows
                .push(std::iter::once(t).chain(self.columns.iter().map(|&i| values[i])).collect());
        }
        Ok(())
    }

    fn finish(&mut self, _report: Option<&RunReport>) -> Result<(), String> {
        Ok(())
    }
}
