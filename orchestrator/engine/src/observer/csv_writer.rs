//! Writes each row to a CSV file as it comes (header `time` then the
//! column names, full f64 precision).
use super::Observer;
use crate::execution::RunReport;
use std::fmt::Write as _;
use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

pub struct CsvWriter {
    csv: csv::Writer<BufWriter<File>>,
    /// The file's name, for messages.
    name: String,
    /// Reused for formatting, so a row allocates nothing.
    field: String,
}

impl CsvWriter {
    /// Creates `path` with its header.
    pub fn create(path: &Path, names: &[String]) -> Result<Self, String> {
        let file = File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut csv = csv::Writer::from_writer(BufWriter::with_capacity(1 << 16, file));
        csv.write_field("time")
            .and_then(|_| csv.write_record(names))
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let name = path
            .file_name()
            .map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
        Ok(Self { csv, name, field: String::new() })
    }

    /// Writes out what is buffered: whole rows, as every row is written
    /// whole into the buffer.
    pub fn flush(&mut self) -> Result<(), String> {
        self.csv.flush().map_err(|e| format!("{}: {e}", self.name))
    }
}

impl Observer for CsvWriter {
    /// The time and the values, each as [`write_number`] formats it.
    fn row(&mut self, t: f64, values: &[f64]) -> Result<(), String> {
        let fail = |e: csv::Error| format!("{}: {e}", self.name);
        for v in std::iter::once(&t).chain(values) {
            self.field.clear();
            write_number(&mut self.field, *v);
            self.csv.write_field(&self.field).map_err(fail)?;
        }
        self.csv.write_record(None::<&[u8]>).map_err(fail)
    }

    /// Flushes the file, whether or not the run reached its end.
    fn finish(&mut self, _report: &RunReport) -> Result<(), String> {
        self.flush()
    }
}

/// Appends `v` to `out` with the fewest digits that read back to the same
/// f64 (Rust's `{}` and `{:e}`), in exponent form when very small or large:
/// the number format of every CSV agvsim writes.
pub fn write_number(out: &mut String, v: f64) {
    let _ = if v != 0.0 && !(1e-5..1e16).contains(&v.abs()) {
        write!(out, "{v:e}")
    } else {
        write!(out, "{v}")
    };
}
