//! `agvsim fit`: the transmission friction fit of thesis ch. 6.1 as a
//! command ([`agv_models::fit`]). It fits each wheel's line `tau_a = f_visc
//! omega_m + f_coul` through lifted-wheel tests (tables 6.1-6.2 by default,
//! built into the binary, or a team's own CSV with the columns of
//! `agv_models::fit`), prints it beside eq. 6.4-6.5, and writes into
//! `--out`: `friction.toml`, the two `[transmission.*]` tables of a robot
//! file, and `friction.svg`, the points and the lines.
// The clap help texts (doc comments) give units in brackets, like [rad/s].
#![allow(rustdoc::broken_intra_doc_links)]
use agv_models::fit::{fit_wheels, read_csv, LineFit, THESIS_DATA};
use agv_models::gearbox::TransmissionFriction;
use agv_models::robot::Wheel;
use std::fmt::Write;
use std::path::PathBuf;

use crate::plot::{draw_chart, Chart, Series};

/// The command line of `agvsim fit`.
#[derive(Debug, Clone, clap::Args)]
pub struct FitOptions {
    /// Lifted-wheel tests as CSV (columns wheel, omega_m [rad/s], tau_a
    /// [N m]); default: the thesis's tables 6.1-6.2.
    pub file: Option<PathBuf>,
    /// Output directory.
    #[arg(long, default_value = "fit")]
    pub out: PathBuf,
}

/// Runs `agvsim fit`.
pub fn run(o: &FitOptions) -> Result<(), String> {
    let (name, text) = match &o.file {
        None => ("data/friction_ch6.csv (built in)".to_owned(), THESIS_DATA.to_owned()),
        Some(path) => {
            let name = path.display().to_string();
            let text = std::fs::read_to_string(path).map_err(|e| format!("{name}: {e}"))?;
            (name, text)
        }
    };
    let source = match o.file {
        None => format!("the thesis's tables 6.1-6.2, {name}"),
        Some(_) => name.clone(),
    };
    let samples = read_csv(&text, &name)?;
    let (left, right) = fit_wheels(&samples).map_err(|e| format!("{name}: {e}"))?;
    print!("{}", report(&source, &left, &right, o.file.is_none()));

    std::fs::create_dir_all(&o.out).map_err(|e| format!("{}: {e}", o.out.display()))?;
    let path = o.out.join("friction.toml");
    std::fs::write(&path, robot_tables(&source, &left, &right))
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let points =
        |wheel| samples.iter().filter(|s| s.wheel == wheel).map(|s| (s.omega_m, s.tau_a)).collect();
    let series = [
        Series::markers("left wheel, tests", points(Wheel::Left)),
        Series::line("left wheel, fit", line_points(&left)),
        Series::markers("right wheel, tests", points(Wheel::Right)),
        Series::line("right wheel, fit", line_points(&right)),
    ];
    let chart = Chart::new(
        "Transmission friction: the tests and the fitted lines (eq. 6.6)",
        "motor speed omega_m [rad/s]",
        "motor torque tau_a [N m]",
        &series,
    );
    draw_chart(&o.out.join("friction.svg"), &chart)?;
    println!(
        "friction.toml and friction.svg in {}. `--robot {}` (inverse, envelope) reads it over the \
         design robot as is; for `run --robot`, paste its [transmission.left] and \
         [transmission.right] keys (f_visc, f_coul) into a whole robot file.",
        o.out.display(),
        path.display()
    );
    Ok(())
}

/// The fitted line from speed 0 to the data's largest speed.
fn line_points(fit: &LineFit) -> Vec<(f64, f64)> {
    let l = fit.line;
    [0.0, fit.omega_max].iter().map(|&x| (x, l.f_visc * x + l.f_coul)).collect()
}

/// The fitted lines beside eq. 6.4-6.5 as printed.
fn report(source: &str, left: &LineFit, right: &LineFit, thesis: bool) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "Friction fit (thesis ch. 6.1) of {source}: tau_a = f_visc omega_m + f_coul at the motor side, least squares."
    );
    let printed = [
        ("left", left, TransmissionFriction::EQ6_4_LEFT),
        ("right", right, TransmissionFriction::EQ6_4_RIGHT),
    ];
    for (wheel, fit, eq) in printed {
        let _ = writeln!(
            out,
            "{wheel:>5}: f_visc = {:.5} N.m.s/rad, f_coul = {:.4} N.m (eq. 6.4: {} x + {}); \
             RMS residual {:.4} N.m over {} tests; valid for |omega_m| <= {} rad/s",
            fit.line.f_visc,
            fit.line.f_coul,
            eq.f_visc,
            eq.f_coul,
            fit.rms,
            fit.residuals.len(),
            fit.omega_max
        );
    }
    let avg = TransmissionFriction::EQ6_5_AVERAGE;
    let _ = writeln!(
        out,
        " mean: {:.5} x + {:.4} (eq. 6.5: {} x + {})",
        (left.line.f_visc + right.line.f_visc) / 2.0,
        (left.line.f_coul + right.line.f_coul) / 2.0,
        avg.f_visc,
        avg.f_coul
    );
    if thesis {
        out.push_str(
            "The printed eq. 6.4 is the fit rounded, except the right intercept: the table gives \
             0.2085, the thesis prints 0.2082. Eq. 6.5 is the mean of the printed lines.\n",
        );
    }
    out
}

/// The two `[transmission.*]` tables of a robot file, with units and source.
fn robot_tables(source: &str, left: &LineFit, right: &LineFit) -> String {
    let mut out = format!(
        "# Transmission friction at the motor side, tau = f_visc omega_m + f_coul (eq. 6.6\n\
         # above the stiction zone), fitted by `agvsim fit` (least squares, thesis\n\
         # ch. 6.1) from {source}.\n\
         # Valid for |omega_m| <= {} rad/s, the fastest test.\n",
        left.omega_max.max(right.omega_max)
    );
    for (wheel, fit) in [("left", left), ("right", right)] {
        let _ = write!(
            out,
            "\n[transmission.{wheel}]\nf_visc = {:?}  # N.m.s/rad\nf_coul = {:?}  # N.m\n",
            fit.line.f_visc, fit.line.f_coul
        );
    }
    out
}
