//! Writes each row to a CSV file as it comes (header `time` then the
//! column names, full f64 precision; a String as it is, quoted by the csv
//! crate where it must be).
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
    /// The positions of the String columns, ascending.
    texts: Vec<usize>,
}

impl CsvWriter {
    /// Creates `path` with its header; the columns at `texts` (ascending
    /// positions among `names`) are Strings.
    pub fn create(path: &Path, names: &[String], texts: &[usize]) -> Result<Self, String> {
        let file = File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let mut csv = csv::Writer::from_writer(BufWriter::with_capacity(1 << 16, file));
        csv.write_field("time")
            .and_then(|_| csv.write_record(names))
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let name = path
            .file_name()
            .map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
        Ok(Self { csv, name, field: String::new(), texts: texts.to_vec() })
    }

    /// Writes out what is buffered: whole rows, as every row is written
    /// whole into the buffer.
    pub fn flush(&mut self) -> Result<(), String> {
        self.csv.flush().map_err(|e| format!("{}: {e}", self.name))
    }
}

impl Observer for CsvWriter {
    /// The time and the values, each number as [`write_number`] formats it.
    fn row(&mut self, t: f64, values: &[f64], texts: &[String]) -> Result<(), String> {
        let fail = |e: csv::Error| format!("{}: {e}", self.name);
        let mut number = |csv: &mut csv::Writer<_>, v: f64| {
            self.field.clear();
            write_number(&mut self.field, v);
            csv.write_field(&self.field)
        };
        number(&mut self.csv, t).map_err(fail)?;
        if self.texts.is_empty() {
            for v in values {
                number(&mut self.csv, *v).map_err(fail)?;
            }
        } else {
            let mut strings = self.texts.iter().zip(texts).peekable();
            for (i, v) in values.iter().enumerate() {
                match strings.next_if(|(p, _)| **p == i) {
                    Some((_, text)) => self.csv.write_field(text),
                    None => number(&mut self.csv, *v),
                }
                .map_err(fail)?;
            }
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
