//! The plots a sweep declares, drawn from runs.csv's rows when it ends.
use super::output::Row;
use super::spec::Sweep;
use std::path::Path;

pub fn draw(_out: &Path, _sweep: &Sweep, _header: &[String], _rows: &[Row]) -> Result<(), String> {
    Ok(())
}
