//! The demo, the project's main job: the robot in closed loop (thesis ch.
//! 7.4, `systems/closed_loop.toml`) on test 4's 90 degree turn. The
//! Trajectory's motor-speed references drive the two SpeedControllers
//! (eq. 7.30 at Ts = 50 ms), BldcMotors, Gearboxes and AgvBody, run by the
//! release `agvsim` at a 1 ms macro step into `target/demo/`, with its
//! plots. The demo then prints what an engineer asks of the run: how far
//! the real path ends from the nominal one, the peak wheel torques and
//! motor currents, the lowest normal force (a wheel near lift-off), the
//! worst use of the friction circle (near slip), and the real-time factor
//! with each unit's share of the time. Peaks and minima are those of the
//! recorded samples (every 10 ms).
use serde_json::Value;
use std::path::Path;
use std::process::Command;

use crate::results::Results;

/// The system, relative to the workspace root.
const SYSTEM: &str = "systems/closed_loop.toml";

/// Runs the closed loop with the FMUs in `fmus` and the release `agvsim`
/// at `agvsim`, into `out`, and prints its summary.
pub fn run(root: &Path, fmus: &Path, agvsim: &Path, out: &Path) -> Result<(), String> {
    let system = localise(root, fmus, SYSTEM, out)?;
    crate::run(Command::new(agvsim).arg("run").arg(&system).arg("--out").arg(out))?;

    let results = Results::read(&out.join("results.csv"))?;
    let summary = std::fs::read_to_string(out.join("summary.json"))
        .map_err(|e| format!("summary.json: {e}"))
        .and_then(|t| {
            serde_json::from_str::<Value>(&t).map_err(|e| format!("summary.json: {e}"))
        })?;
    print_summary(&results, &summary)?;
    println!("plots and results.csv in {}", out.display());
    Ok(())
}

fn print_summary(r: &Results, summary: &Value) -> Result<(), String> {
    let (xn, yn, psin) = (r.last("traj.x")?, r.last("traj.y")?, r.last("traj.psi")?);
    let (x, y, psi) = (r.last("body.x")?, r.last("body.y")?, r.last("body.psi")?);
    println!();
    println!("closed loop on test 4 ({SYSTEM}):");
    println!(
        "  end point: nominal ({xn:.4}, {yn:.4}) m, real ({x:.4}, {y:.4}) m: {:.1} mm apart; heading off by {:.3} deg",
        1e3 * (x - xn).hypot(y - yn),
        (psi - psin).to_degrees()
    );
    for (what, unit, names) in [
        ("wheel torque", "N.m", ["gear_L.tau_w", "gear_R.tau_w"]),
        ("motor current", "A", ["motor_L.i_a", "motor_R.i_a"]),
        ("armature voltage", "V", ["ctrl_L.V_a", "ctrl_R.V_a"]),
    ] {
        let [(l, tl), (rr, tr)] = [r.peak(names[0])?, r.peak(names[1])?];
        println!(
            "  peak {what}: left {l:.3} {unit} at {tl:.2} s, right {rr:.3} {unit} at {tr:.2} s"
        );
    }
    let wheels = [r.minimum("body.Fz_L")?, r.minimum("body.Fz_R")?];
    let (f, t) = if wheels[0].0 <= wheels[1].0 { wheels[0] } else { wheels[1] };
    println!("  lowest driving-wheel normal force: {f:.2} N at {t:.2} s");
    let uses = [r.peak("body.use_L")?, r.peak("body.use_R")?];
    let (u, t) = if uses[0].0 >= uses[1].0 { uses[0] } else { uses[1] };
    println!("  worst friction-circle use |F_t|/(mu_s F_n): {:.1} % at {t:.2} s", 100.0 * u);
    let number = |key: &str| summary[key].as_f64().ok_or(format!("summary.json has no {key}"));
    println!(
        "  {} steps of {} s in {:.3} s: real-time factor {:.1}",
        number("steps")?,
        number("step")?,
        number("wall_time_s")?,
        number("real_time_factor")?
    );
    let wall = number("wall_time_s")?;
    let components = summary["components"].as_array().ok_or("summary.json has no components")?;
    let mut shares = Vec::new();
    let mut busy = 0.0;
    for c in components {
        let time = c["time_s"].as_f64().ok_or("summary.json: a component without time_s")?;
        busy += time;
        shares.push(format!("{} {:.0} %", c["name"].as_str().unwrap_or("?"), 100.0 * time / wall));
    }
    shares.push(format!("master {:.0} %", 100.0 * (wall - busy) / wall));
    println!("  share of the wall time: {}", shares.join(", "));
    Ok(())
}

/// Copies `systems/<file>` (`system`, relative to the workspace root) into
/// `out` with its FMUs at `fmus` and its robot in the workspace's robots/
/// (the file names them relative to systems/); returns the copy's path.
pub fn localise(
    root: &Path,
    fmus: &Path,
    system: &str,
    out: &Path,
) -> Result<std::path::PathBuf, String> {
    let source = root.join(system);
    let text =
        std::fs::read_to_string(&source).map_err(|e| format!("{}: {e}", source.display()))?;
    let robots = root.join("robots");
    let text = text
        .replace("\"../target/fmus/", &format!("\"{}/", fmus.display()))
        .replace("\"../robots/", &format!("\"{}/", robots.display()));
    std::fs::create_dir_all(out).map_err(|e| format!("{}: {e}", out.display()))?;
    let name = Path::new(system).file_name().ok_or(format!("{system}: no file name"))?;
    let copy = out.join(name);
    std::fs::write(&copy, text).map_err(|e| format!("{}: {e}", copy.display()))?;
    Ok(copy)
}
