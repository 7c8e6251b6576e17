//! The transmission friction fit of thesis ch. 6.1: a least-squares line
//! through each wheel's lifted-wheel tests.
//!
//! With a wheel off the ground at constant motor speed, the motor torque
//! `tau_a` is the whole friction of its line at the motor side. Above the
//! stiction zone eq. 6.6 is the line `tau_a = f_visc omega_m + f_coul`, so
//! the ordinary least-squares line through a wheel's `(omega_m, tau_a)`
//! points gives its [`FrictionLine`]: slope `f_visc`, intercept `f_coul`
//! (the keys of `[transmission.left]` / `[transmission.right]` in a robot
//! file). The data are valid up to the largest `|omega_m|` measured
//! ([`LineFit::omega_max`]); ch. 6.1 gives the thesis model as valid in
//! +-166.4 rad/s, the right wheel's fastest test.
//!
//! The data are a CSV ([`read_csv`]); [`THESIS_DATA`] is tables 6.1 and 6.2
//! as printed (`data/friction_ch6.csv`). Lines starting with `#` are
//! comments. The header names the columns, in any order:
//! - `wheel`: `left` or `right` (both wheels need rows);
//! - `omega_m`: the motor speed [rad/s];
//! - `tau_a`: the motor torque [N.m] (from the current through `K_m`);
//!
//! any other column (the thesis's `I_m`, the current \[A\]) is ignored.
//!
//! The fit is the two normal equations, solved on the centred data (no
//! crate: two sums over a handful of points).
//!
//! Against eq. 6.4: the tables give left `0.00431 x + 0.2066` and right
//! `0.00413 x + 0.2085`. The thesis prints `0.0043 x + 0.2065` and
//! `0.0041 x + 0.2082`: the slopes and the left intercept are these rounded,
//! the right intercept is not (the table gives 0.2085). Eq. 6.5's average
//! `0.0042 x + 0.207` is the mean of the printed lines; the fitted lines'
//! mean intercept is 0.2075.

use crate::robot::{FrictionLine, Wheel};

/// Tables 6.1 (left) and 6.2 (right) of the thesis as printed.
pub const THESIS_DATA: &str = include_str!("../../data/friction_ch6.csv");

/// One lifted-wheel test: a wheel at constant motor speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub wheel: Wheel,
    /// Motor speed `omega_m` [rad/s].
    pub omega_m: f64,
    /// Motor torque `tau_a` [N·m], the line's whole friction.
    pub tau_a: f64,
}

/// Reads lifted-wheel tests from CSV `text` (columns in the module doc);
/// errors name `file` and the line.
pub fn read_csv(text: &str, file: &str) -> Result<Vec<Sample>, String> {
    let mut reader = csv::ReaderBuilder::new()
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    let fail = |e: &dyn std::fmt::Display| format!("{file}: {e}");
    let headers = reader.headers().map_err(|e| fail(&e))?.clone();
    let column = |name: &str| {
        headers.iter().position(|h| h == name).ok_or_else(|| {
            fail(&format!("no column '{name}' (wheel, omega_m and tau_a are needed)"))
        })
    };
    let (wheel, omega_m, tau_a) = (column("wheel")?, column("omega_m")?, column("tau_a")?);
    let mut samples = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| fail(&e))?;
        let line = record.position().map_or(0, csv::Position::line);
        let at = |what: String| format!("{file}: line {line}: {what}");
        let field = |i: usize| record.get(i).unwrap_or_default();
        let number = |i: usize, name: &str| {
            let text = field(i);
            match text.parse::<f64>() {
                Ok(x) if x.is_finite() => Ok(x),
                _ => Err(at(format!("{name} '{text}' is not a finite number"))),
            }
        };
        let wheel = match field(wheel) {
            "left" => Wheel::Left,
            "right" => Wheel::Right,
            other => return Err(at(format!("wheel '{other}': expected left or right"))),
        };
        samples.push(Sample {
            wheel,
            omega_m: number(omega_m, "omega_m")?,
            tau_a: number(tau_a, "tau_a")?,
        });
    }
    Ok(samples)
}

/// The least-squares line through a wheel's points.
#[derive(Debug, Clone, PartialEq)]
pub struct LineFit {
    /// The fitted line: slope `f_visc`, intercept `f_coul`.
    pub line: FrictionLine,
    /// `tau_a - (f_visc omega_m + f_coul)` per point [N·m], in data order.
    pub residuals: Vec<f64>,
    /// Root mean square of the residuals [N·m].
    pub rms: f64,
    /// The largest `|omega_m|` of the data [rad/s]: the fit's validity range.
    pub omega_max: f64,
}

impl LineFit {
    /// Fits `tau_a = f_visc omega_m + f_coul` through `(omega_m, tau_a)`
    /// points; at least two distinct speeds are needed.
    pub fn new(points: &[(f64, f64)]) -> Result<Self, String> {
        let Some(&(first, _)) = points.first() else {
            return Err("no points to fit".into());
        };
        if points.iter().all(|&(x, _)| x == first) {
            return Err(format!(
                "a line needs at least two distinct speeds, got only omega_m = {first} rad/s"
            ));
        }
        let n = points.len() as f64;
        let x_mean = points.iter().map(|p| p.0).sum::<f64>() / n;
        let y_mean = points.iter().map(|p| p.1).sum::<f64>() / n;
        let sxx: f64 = points.iter().map(|p| (p.0 - x_mean).powi(2)).sum();
        let sxy: f64 = points.iter().map(|p| (p.0 - x_mean) * (p.1 - y_mean)).sum();
        let f_visc = sxy / sxx;
        let f_coul = y_mean - f_visc * x_mean;
        let residuals: Vec<f64> = points.iter().map(|&(x, y)| y - (f_visc * x + f_coul)).collect();
        let rms = (residuals.iter().map(|r| r * r).sum::<f64>() / n).sqrt();
        let omega_max = points.iter().map(|p| p.0.abs()).fold(0.0, f64::max);
        Ok(Self { line: FrictionLine { f_visc, f_coul }, residuals, rms, omega_max })
    }
}

/// Each wheel's line through its samples; both wheels need two distinct
/// speeds.
pub fn fit_wheels(samples: &[Sample]) -> Result<(LineFit, LineFit), String> {
    let fit = |wheel: Wheel, name: &str| {
        let points: Vec<(f64, f64)> =
            samples.iter().filter(|s| s.wheel == wheel).map(|s| (s.omega_m, s.tau_a)).collect();
        LineFit::new(&points).map_err(|e| format!("{name} wheel: {e}"))
    };
    Ok((fit(Wheel::Left, "left")?, fit(Wheel::Right, "right")?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gearbox::TransmissionFriction;
    use crate::testing::assert_close;

    /// `x` rounded to `decimals` decimals.
    fn round(x: f64, decimals: i32) -> f64 {
        let scale = 10f64.powi(decimals);
        (x * scale).round() / scale
    }

    fn thesis() -> (LineFit, LineFit) {
        fit_wheels(&read_csv(THESIS_DATA, "friction_ch6.csv").unwrap()).unwrap()
    }

    #[test]
    fn the_thesis_tables_are_read_as_printed() {
        let samples = read_csv(THESIS_DATA, "friction_ch6.csv").unwrap();
        assert_eq!(samples.len(), 8);
        assert_eq!(samples[0], Sample { wheel: Wheel::Left, omega_m: 160.3, tau_a: 0.884 });
        assert_eq!(samples[7], Sample { wheel: Wheel::Right, omega_m: 17.0, tau_a: 0.246 });
    }

    /// The expected values are the normal equations worked in exact
    /// rational arithmetic (Python's `fractions`) over the tables: left
    /// 0.0043101893 x + 0.2065680826 (RMS 0.0167142), right
    /// 0.0041296906 x + 0.2084882301 (RMS 0.0343098).
    #[test]
    fn the_tables_give_the_issues_lines_and_eq_6_4_rounded() {
        let (left, right) = thesis();
        assert_close(left.line.f_visc, 0.0043101893, 1e-10);
        assert_close(left.line.f_coul, 0.2065680826, 1e-10);
        assert_close(right.line.f_visc, 0.0041296906, 1e-10);
        assert_close(right.line.f_coul, 0.2084882301, 1e-10);
        assert_close(left.rms, 0.0167142, 1e-7);
        assert_close(right.rms, 0.0343098, 1e-7);
        // The issue's digits.
        assert_eq!(round(left.line.f_visc, 5), 0.00431);
        assert_eq!(round(left.line.f_coul, 4), 0.2066);
        assert_eq!(round(right.line.f_visc, 5), 0.00413);
        assert_eq!(round(right.line.f_coul, 4), 0.2085);
        // Eq. 6.4 as printed: the slopes and the left intercept are the
        // fit rounded; the right intercept 0.2082 is not the table's 0.2085.
        let (l, r) = (TransmissionFriction::EQ6_4_LEFT, TransmissionFriction::EQ6_4_RIGHT);
        assert_eq!(round(left.line.f_visc, 4), l.f_visc);
        assert_eq!(round(right.line.f_visc, 4), r.f_visc);
        assert_close(left.line.f_coul, l.f_coul, 1e-4);
        assert_eq!((round(right.line.f_coul, 4), r.f_coul), (0.2085, 0.2082));
        // Ch. 6.1: valid in +-166.4 rad/s, the right wheel's fastest test.
        assert_eq!((left.omega_max, right.omega_max), (160.3, 166.4));
    }

    #[test]
    fn eq_6_5_is_the_mean_of_the_lines() {
        let (left, right) = thesis();
        let avg = TransmissionFriction::EQ6_5_AVERAGE;
        let slope = (left.line.f_visc + right.line.f_visc) / 2.0;
        assert_eq!(round(slope, 4), avg.f_visc);
        // The fitted mean 0.20753 rounds to 0.208; the printed 0.207 is the
        // mean of the printed intercepts (0.2065 + 0.2082) / 2 = 0.20735.
        let intercept = (left.line.f_coul + right.line.f_coul) / 2.0;
        assert_close(intercept, 0.2075282, 1e-7);
        let (l, r) = (TransmissionFriction::EQ6_4_LEFT, TransmissionFriction::EQ6_4_RIGHT);
        assert_eq!(round((l.f_coul + r.f_coul) / 2.0, 3), avg.f_coul);
    }

    #[test]
    fn points_on_a_line_give_that_line_with_no_residual() {
        let points: Vec<(f64, f64)> =
            [-50.0, 0.0, 10.0, 120.0].iter().map(|&x| (x, 0.002 * x + 0.15)).collect();
        let fit = LineFit::new(&points).unwrap();
        assert_close(fit.line.f_visc, 0.002, 1e-15);
        assert_close(fit.line.f_coul, 0.15, 1e-14);
        assert!(fit.rms < 1e-15, "{}", fit.rms);
        assert_eq!(fit.omega_max, 120.0);
    }

    #[test]
    fn one_speed_is_not_a_line() {
        let e = LineFit::new(&[(30.0, 0.3), (30.0, 0.4)]).unwrap_err();
        assert!(e.contains("two distinct speeds"), "{e}");
        let samples =
            read_csv("wheel,omega_m,tau_a\nleft,1,0.2\nleft,2,0.3\nright,5,0.2\n", "f").unwrap();
        let e = fit_wheels(&samples).unwrap_err();
        assert!(e.starts_with("right wheel: a line needs at least two distinct speeds"), "{e}");
        assert!(fit_wheels(&samples[..2]).unwrap_err().starts_with("right wheel: no points"));
    }

    #[test]
    fn bad_rows_are_refused_with_file_and_line() {
        let text = "# a comment\nwheel,omega_m,I_m,tau_a\nleft,10,2,0.25\nright,abc,2,0.25\n";
        let e = read_csv(text, "mine.csv").unwrap_err();
        assert_eq!(e, "mine.csv: line 4: omega_m 'abc' is not a finite number");
        let e = read_csv("wheel,omega_m,tau_a\nmiddle,1,1\n", "mine.csv").unwrap_err();
        assert_eq!(e, "mine.csv: line 2: wheel 'middle': expected left or right");
        let e = read_csv("wheel,omega_m,tau_a\nleft,1,inf\n", "mine.csv").unwrap_err();
        assert_eq!(e, "mine.csv: line 2: tau_a 'inf' is not a finite number");
        let e = read_csv("wheel,speed,tau_a\n", "mine.csv").unwrap_err();
        assert!(e.starts_with("mine.csv: no column 'omega_m'"), "{e}");
        let e = read_csv("wheel,omega_m,tau_a\nleft,1\n", "mine.csv").unwrap_err();
        assert!(e.starts_with("mine.csv: ") && e.contains("line: 2"), "{e}");
    }
}
