//! The plots a system's description asks for (`[[plots]]`), labelled from
//! the FMUs: each axis says what it shows and its unit as the FMU's
//! modelDescription declares it (`gear_L.omega_m [rad/s]`). Series of two
//! units share the plot on two y axes; a third unit is refused with the
//! variables and their units named, never mixed silently.
use super::{draw_chart, Chart, Series};
use agvsim_engine::system::{Endpoint, Plot};
use std::path::Path;

/// Draws each plot of the system into `dir` from the recorded `rows`
/// (time first, then the columns named `names`), with the unit of each
/// variable from `unit_of` (`None`: it has none, or is not a Real).
pub fn draw_plots(
    dir: &Path,
    plots: &[Plot],
    names: &[String],
    rows: &[&[f64]],
    unit_of: &dyn Fn(&Endpoint) -> Option<String>,
) -> Result<(), String> {
    let column = |e: &Endpoint| {
        let name = e.to_string();
        names
            .iter()
            .position(|n| *n == name)
            .map(|i| i + 1)
            .ok_or_else(|| format!("'{name}' was not recorded"))
    };
    for p in plots {
        let path = dir.join(&p.file);
        let fail = |e: &dyn std::fmt::Display| format!("{}: plot {}: {e}", p.at, path.display());
        // Validation keeps `file` inside `dir`; its subdirectories are made here.
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent).map_err(|e| fail(&e))?;
        }
        let labels = Labels::of(p, unit_of).map_err(|m| fail(&m))?;
        let series = (p.y.iter().enumerate())
            .map(|(i, e)| {
                let x = p.x_of(i).map_or(Ok(0), column)?;
                let name = match p.x.len() {
                    0 | 1 => e.to_string(),
                    _ => format!("{e} vs {}", p.x[i]),
                };
                let mut series = Series::from_rows(name, rows.iter(), x, column(e)?);
                series.secondary = labels.secondary[i];
                Ok(series)
            })
            .collect::<Result<Vec<_>, String>>()
            .map_err(|m| fail(&m))?;
        // An equal-scale plot of a system is of paths on the plane.
        let chart = Chart {
            title: &labels.title,
            x_label: &labels.x,
            y_label: &labels.y,
            y2_label: &labels.y2,
            series: &series,
            equal_scale: p.equal_scale,
            paths: p.equal_scale,
        };
        draw_chart(&path, &chart).map_err(|m| format!("{}: {m}", p.at))?;
    }
    Ok(())
}

/// A plot's title and axis labels, and which series go on the second axis.
struct Labels {
    title: String,
    x: String,
    y: String,
    y2: String,
    secondary: Vec<bool>,
}

impl Labels {
    fn of(p: &Plot, unit_of: &dyn Fn(&Endpoint) -> Option<String>) -> Result<Self, String> {
        let title = p.title.clone().unwrap_or_else(|| humanised(&p.file));
        let units: Vec<Option<String>> = p.y.iter().map(unit_of).collect();
        let mut distinct: Vec<&Option<String>> = Vec::new();
        for u in &units {
            if !distinct.contains(&u) {
                distinct.push(u);
            }
        }
        if distinct.len() > 2 {
            let listed: Vec<String> =
                p.y.iter().zip(&units).map(|(e, u)| format!("{e} [{}]", shown(u))).collect();
            return Err(format!(
                "its y variables have {} units ({}); a plot takes two at most (the second on a \
                 right-hand axis): split it",
                distinct.len(),
                listed.join(", ")
            ));
        }
        let axis = |unit: &Option<String>| {
            let on: Vec<&Endpoint> =
                p.y.iter().zip(&units).filter(|(_, u)| *u == unit).map(|(e, _)| e).collect();
            label(&on, unit, p.equal_scale.then_some("y"), &title)
        };
        let y = axis(distinct.first().copied().unwrap_or(&None));
        let y2 = distinct.get(1).map_or(String::new(), |u| axis(u));
        let secondary = units.iter().map(|u| distinct.len() == 2 && u == distinct[1]).collect();
        let x = match p.x.as_slice() {
            [] => "time [s]".to_owned(),
            xs => {
                let x_units: Vec<Option<String>> = xs.iter().map(unit_of).collect();
                let unit =
                    if x_units.iter().all(|u| *u == x_units[0]) { &x_units[0] } else { &None };
                let on: Vec<&Endpoint> = xs.iter().collect();
                label(&on, unit, p.equal_scale.then_some("x"), &title)
            }
        };
        Ok(Self { title, x, y, y2, secondary })
    }
}

/// An axis's label: the one variable on it, or, for several, the plane's
/// coordinate `coordinate` of a path plot, else their names if they fit
/// ([`NAMES_FIT`] characters), else the plot's `title`; then the unit in
/// brackets.
fn label(on: &[&Endpoint], unit: &Option<String>, coordinate: Option<&str>, title: &str) -> String {
    let what = match (on, coordinate) {
        ([one], None) => one.to_string(),
        (_, Some(c)) => c.to_owned(),
        (many, None) => {
            let names: Vec<String> = many.iter().map(|e| e.to_string()).collect();
            let names = names.join(", ");
            if names.chars().count() <= NAMES_FIT {
                names
            } else {
                title.to_owned()
            }
        }
    };
    match unit {
        Some(u) if !u.is_empty() => format!("{what} [{u}]"),
        _ => what,
    }
}

/// The longest list of names an axis label holds (the picture's height).
const NAMES_FIT: usize = 40;

/// A unit as a label shows it; a variable without one is a pure number.
fn shown(unit: &Option<String>) -> &str {
    unit.as_deref().filter(|u| !u.is_empty()).unwrap_or("1")
}

/// `motor_speeds.svg` as a title: "Motor speeds".
pub fn humanised(file: &Path) -> String {
    let stem = file.file_stem().map(|s| s.to_string_lossy().replace(['_', '-'], " "));
    let stem = stem.unwrap_or_default();
    let mut chars = stem.chars();
    match chars.next() {
        Some(first) => first.to_uppercase().chain(chars).collect(),
        None => stem,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use agvsim_engine::system::Location;

    fn plot(y: &[&str], x: &[&str], equal_scale: bool) -> Plot {
        let e = |s: &&str| Endpoint::parse(s).unwrap();
        Plot {
            file: "motor_speeds.svg".into(),
            title: None,
            x: x.iter().map(e).collect(),
            y: y.iter().map(e).collect(),
            equal_scale,
            at: Location::option("test"),
        }
    }

    fn units(e: &Endpoint) -> Option<String> {
        let unit = match e.variable.as_str() {
            "omega_m" | "omega_mL_ref" => "rad/s",
            "tau_tLz" => "N.m",
            "f_tLx" | "f_tLy" => "N",
            "x" | "y" => "m",
            "i_a" => "A",
            _ => return None,
        };
        Some(unit.to_owned())
    }

    #[test]
    fn the_axes_say_what_they_show_and_in_which_unit() {
        let one = Labels::of(&plot(&["gear_L.omega_m"], &[], false), &units).unwrap();
        assert_eq!((one.title.as_str(), one.x.as_str()), ("Motor speeds", "time [s]"));
        assert_eq!(one.y, "gear_L.omega_m [rad/s]");
        let two = Labels::of(&plot(&["traj.omega_mL_ref", "gear_L.omega_m"], &[], false), &units);
        assert_eq!(two.unwrap().y, "traj.omega_mL_ref, gear_L.omega_m [rad/s]");
        // Too many names for the axis: the plot's title says what they are.
        let four = ["traj.omega_mL_ref", "gear_L.omega_m", "traj.omega_mL_ref", "gear_R.omega_m"];
        let four = Labels::of(&plot(&four, &[], false), &units).unwrap();
        assert_eq!(four.y, "Motor speeds [rad/s]");
        let path = Labels::of(&plot(&["traj.y", "body.y"], &["traj.x", "body.x"], true), &units);
        let path = path.unwrap();
        assert_eq!((path.x.as_str(), path.y.as_str()), ("x [m]", "y [m]"));
    }

    #[test]
    fn a_second_unit_goes_on_the_right_and_a_third_is_refused_by_name() {
        let hitch = plot(&["body.f_tLx", "body.tau_tLz", "body.f_tLy"], &[], false);
        let l = Labels::of(&hitch, &units).unwrap();
        assert_eq!(
            (l.y.as_str(), l.y2.as_str()),
            ("body.f_tLx, body.f_tLy [N]", "body.tau_tLz [N.m]")
        );
        assert_eq!(l.secondary, [false, true, false]);
        let three = plot(&["body.f_tLx", "body.tau_tLz", "motor_L.i_a"], &[], false);
        let err = Labels::of(&three, &units).err().unwrap();
        assert!(err.contains("3 units") && err.contains("motor_L.i_a [A]"), "{err}");
        assert!(err.contains("body.tau_tLz [N.m]"), "{err}");
    }
}
