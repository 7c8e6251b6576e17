//! `results.csv` of an `agvsim run`, read back for the xtask reports.
use std::path::Path;

/// `results.csv`: the header and the rows.
pub struct Results {
    header: Vec<String>,
    rows: Vec<Vec<f64>>,
}

impl Results {
    pub fn read(path: &Path) -> Result<Self, String> {
        let fail = |e: &dyn std::fmt::Display| format!("{}: {e}", path.display());
        let mut reader = csv::Reader::from_path(path).map_err(|e| fail(&e))?;
        let header = reader.headers().map_err(|e| fail(&e))?.iter().map(str::to_owned).collect();
        let rows = reader
            .records()
            .map(|r| {
                let r = r.map_err(|e| fail(&e))?;
                r.iter().map(|f| f.parse::<f64>().map_err(|e| fail(&e))).collect()
            })
            .collect::<Result<_, String>>()?;
        Ok(Self { header, rows })
    }

    pub fn column(&self, name: &str) -> Result<Vec<f64>, String> {
        let i = self
            .header
            .iter()
            .position(|h| h == name)
            .ok_or_else(|| format!("results.csv has no column {name}"))?;
        Ok(self.rows.iter().map(|r| r[i]).collect())
    }

    pub fn last(&self, name: &str) -> Result<f64, String> {
        self.column(name)?.last().copied().ok_or_else(|| "results.csv has no rows".into())
    }

    /// The largest `|value|` of `name` and its time.
    pub fn peak(&self, name: &str) -> Result<(f64, f64), String> {
        let t = self.column("time")?;
        let v = self.column(name)?;
        Ok(v.iter().zip(&t).fold(
            (0.0, 0.0),
            |best, (v, t)| {
                if v.abs() > best.0 {
                    (v.abs(), *t)
                } else {
                    best
                }
            },
        ))
    }

    /// The smallest value of `name` and its time.
    pub fn minimum(&self, name: &str) -> Result<(f64, f64), String> {
        let t = self.column("time")?;
        let v = self.column(name)?;
        Ok(v.iter().zip(&t).fold(
            (f64::INFINITY, 0.0),
            |best, (v, t)| {
                if *v < best.0 {
                    (*v, *t)
                } else {
                    best
                }
            },
        ))
    }
}
