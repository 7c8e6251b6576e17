//! The observer of a run: writes each recorded row to `results.csv` as it
//! comes (header `time` then `component.variable`, full f64 precision), so
//! a run that fails keeps every row before the failure, and keeps the rows
//! in memory when plots will need them.
use std::fmt::Write as _;
use std::fs::File;
use std::io::BufWriter;
use std::path::Path;

pub struct Recorder {
    csv: csv::Writer<BufWriter<File>>,
    /// Reused for formatting, so a row allocates nothing.
    field: String,
    kept: Option<Vec<Vec<f64>>>,
}

impl Recorder {
    /// Creates `path` with its header; `keep` holds the rows in memory too.
    pub fn create(path: &Path, names: &[String], keep: bool) -> Result<Self, String> {
        let file = File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut csv = csv::Writer::from_writer(BufWriter::with_capacity(1 << 16, file));
        csv.write_field("time")
            .and_then(|_| csv.write_record(names))
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(Self { csv, field: String::new(), kept: keep.then(Vec::new) })
    }

    /// One row: the time and the recorded values, each as [`write_number`]
    /// formats it.
    pub fn row(&mut self, t: f64, values: &[f64]) -> Result<(), String> {
        for v in std::iter::once(&t).chain(values) {
            self.field.clear();
            write_number(&mut self.field, *v);
            self.csv.write_field(&self.field).map_err(|e| e.to_string())?;
        }
        self.csv.write_record(None::<&[u8]>).map_err(|e| e.to_string())?;
        if let Some(rows) = &mut self.kept {
            rows.push(std::iter::once(t).chain(values.iter().copied()).collect());
        }
        Ok(())
    }

    /// Flushes the file and returns the rows kept in memory (time first).
    pub fn finish(mut self) -> Result<Vec<Vec<f64>>, String> {
        self.csv.flush().map_err(|e| e.to_string())?;
        Ok(self.kept.unwrap_or_default())
    }
}

/// Appends `v` to `out` with the fewest digits that read back to the same
/// f64 (Rust's `{}` and `{:e}`), in exponent form when very small or large:
/// the number format of every CSV the crate writes.
pub fn write_number(out: &mut String, v: f64) {
    let _ = if v != 0.0 && !(1e-5..1e16).contains(&v.abs()) {
        write!(out, "{v:e}")
    } else {
        write!(out, "{v}")
    };
}
