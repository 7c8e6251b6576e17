//! `cargo xtask truck`: the robot pulling a loaded truck in closed loop,
//! the thesis's first open question (ch. 8.1): does the decentralised PI +
//! lag speed loop of eq. 7.30, designed for the robot alone, cope with a
//! docked truck four times the robot's weight whose mass centre sits behind
//! it?
//!
//! It runs `systems/closed_loop_truck.toml` (260 kg) and, for reference,
//! `systems/closed_loop.toml` (the robot alone) on three scenarios (test
//! 4, the ch. 7.4 ramp, a start uphill) with the release `agvsim`, and
//! reports what the demo reports plus the speed error; then it bisects over
//! the truck's mass on the ch. 7.4 ramp for the first mass at which the
//! loop misses a requirement of the speed loop's specification (ch. 7.3,
//! `agvsim design`'s) that it meets alone, and the first at which a
//! driving wheel slips (its contact slides faster than the friction law's
//! stiction speed `v_s`) or lifts. Everything goes to `target/truck/`:
//! `report.md` and each scenario's run (results.csv, plots).
//!
//! The truck's yaw inertia follows its mass as a uniform 1.2 m × 0.8 m
//! plate's, `m (1.2² + 0.8²) / 12`; its mass centre stays 0.5 m behind the
//! rod.

use std::fmt::Write as _;
use std::path::Path;
use std::process::Command;

use agv_models::loop_design::measured::{ramp_figures, RampFigures};
use agv_models::loop_design::Specification;
use agv_models::robot::Robot;

use crate::results::Results;

mod tow_bar;

/// The truck closed loop and the robot-alone one, relative to the root.
const TRUCK: &str = "systems/closed_loop_truck.toml";
const ALONE: &str = "systems/closed_loop.toml";

/// The truck's mass the file has, and the range of the bisections \[kg\].
const MASS: f64 = 260.0;
const MASS_RANGE: (f64, f64) = (0.0, 1000.0);

/// A scenario: a name and its `--set`s and `--stop` on either system.
struct Scenario {
    name: &'static str,
    title: &'static str,
    sets: &'static [&'static str],
    stop: Option<f64>,
}

const TEST_4: Scenario =
    Scenario { name: "test4", title: "test 4 (90 degree turn, 24.5 s)", sets: &[], stop: None };
const RAMP: Scenario = Scenario {
    name: "ramp",
    title: "ch. 7.4 ramp (1 m/s2 to 0.5 m/s, straight)",
    sets: &["traj.turn_angle=0", "traj.v_max=0.5", "traj.a_max=1"],
    stop: Some(12.5),
};
const UPHILL: Scenario = Scenario {
    name: "uphill",
    title: "start uphill on a 3 degree slope (straight, test 4's ramps)",
    sets: &["body.slope_angle=0.05236", "body.slope_direction=3.14159", "traj.turn_angle=0"],
    stop: Some(12.0),
};

/// Runs the study with the FMUs in `fmus` and the release `agvsim`, into
/// `out`, prints the report and writes it to `out/report.md`.
pub fn run(root: &Path, fmus: &Path, agvsim: &Path, out: &Path) -> Result<(), String> {
    let study = Study { root, fmus, agvsim, out };
    let mut report = String::new();
    let _ = writeln!(
        report,
        "# The robot pulling a {MASS} kg truck in closed loop (eq. 7.30 unchanged)\n\n\
         `cargo xtask truck`: `{TRUCK}` against `{ALONE}` (the robot alone). Speed errors are \
         the loops' `ctrl_L.error`, `ctrl_R.error` (reference minus measured motor speed, held \
         over each 50 ms sample): the peak of both, the RMS of the left; peaks and minima over \
         the samples recorded every 10 ms.\n"
    );
    let _ = writeln!(
        report,
        "| scenario | system | max/RMS speed error [rad/s] | end point [mm] | max path error [mm] \
         | peak current [A] | peak voltage [V] (supply 48) | lowest wheel load [N] | worst friction use |"
    );
    let _ = writeln!(report, "|---|---|---|---|---|---|---|---|---|");
    for scenario in [&TEST_4, &RAMP, &UPHILL] {
        for (label, system) in [("alone", ALONE), ("truck", TRUCK)] {
            let dir = out.join(format!("{}_{label}", scenario.name));
            let m = study.metrics(system, scenario, &[], &dir)?;
            let _ = writeln!(
                report,
                "| {} | {label} | {:.2} / {:.2} | {:.1} | {:.1} | {:.2} | {:.2} | {:.1} | {:.3} |",
                scenario.title,
                m.e_max,
                m.e_rms,
                1e3 * m.end_error,
                1e3 * m.path_error,
                m.i_peak,
                m.v_peak,
                m.fz_min,
                m.use_max
            );
        }
    }
    study.inverse_check(&mut report)?;
    study.bisections(&mut report)?;
    study.feedforward(&mut report)?;
    study.s_curve(&mut report)?;
    study.tow_bar(&mut report)?;
    let _ = writeln!(
        report,
        "\n## Plots\n\n\
         Test 4 with the truck: the path (nominal, robot, truck) and the friction use\n\n\
         ![path](test4_truck/path.svg)\n![friction use](test4_truck/friction_use.svg)\n\n\
         The ch. 7.4 ramp with the truck: speed errors, (a) eq. 7.30 alone, (b) with the \
         feedforward, (d) one sample ahead\n\n\
         ![(a)](ff_ramp_truck_a/speed_errors.svg)\n![(b)](ff_ramp_truck_b/speed_errors.svg)\n\
         ![(d)](ff_ramp_truck_d/speed_errors.svg)"
    );
    print!("{report}");
    let path = out.join("report.md");
    std::fs::write(&path, &report).map_err(|e| format!("{}: {e}", path.display()))?;
    println!("\nreport and runs in {}", out.display());
    Ok(())
}

struct Study<'a> {
    root: &'a Path,
    fmus: &'a Path,
    agvsim: &'a Path,
    out: &'a Path,
}

/// What one run shows.
struct Metrics {
    e_max: f64,
    e_rms: f64,
    end_error: f64,
    path_error: f64,
    i_peak: f64,
    v_peak: f64,
    fz_min: f64,
    use_max: f64,
    slip_max: f64,
    ramp: Option<RampFigures>,
}

impl Study<'_> {
    /// Runs `system` on `scenario` with the `--set`s `sets` into `dir` and
    /// measures it.
    fn metrics(
        &self,
        system: &str,
        scenario: &Scenario,
        sets: &[String],
        dir: &Path,
    ) -> Result<Metrics, String> {
        let copy = crate::demo::localise(self.root, self.fmus, system, dir)?;
        let mut cmd = Command::new(self.agvsim);
        cmd.arg("run").arg(&copy).arg("--out").arg(dir).arg("--quiet");
        for set in scenario.sets.iter().map(|s| s.to_string()).chain(sets.iter().cloned()) {
            cmd.arg("--set").arg(set);
        }
        if let Some(stop) = scenario.stop {
            cmd.arg("--stop").arg(stop.to_string());
        }
        let output = cmd.output().map_err(|e| format!("{}: {e}", self.agvsim.display()))?;
        if !output.status.success() {
            return Err(format!(
                "agvsim run {} failed: {}",
                copy.display(),
                String::from_utf8_lossy(&output.stderr)
            ));
        }
        measure(&Results::read(&dir.join("results.csv"))?)
    }

    /// What the inverse model says of test 4 with the same truck (`agvsim
    /// inverse`'s summary line): a second opinion on the wheels' grip.
    fn inverse_check(&self, report: &mut String) -> Result<(), String> {
        let dir = self.out.join("inverse_test4");
        let output = Command::new(self.agvsim)
            .args(["inverse", "--profile", "test4", "--cart-x", "-0.5"])
            .args(["--cart-mass", &MASS.to_string()])
            .args(["--cart-inertia", &plate_inertia(MASS).to_string()])
            .arg("--out")
            .arg(&dir)
            .output()
            .map_err(|e| format!("{}: {e}", self.agvsim.display()))?;
        let text = String::from_utf8_lossy(&output.stdout);
        if !output.status.success() {
            return Err(format!(
                "agvsim inverse failed: {}",
                String::from_utf8_lossy(&output.stderr)
            ));
        }
        let line = text.lines().last().unwrap_or_default();
        let _ = writeln!(
            report,
            "\nThe inverse model on test 4 with the same truck (`agvsim inverse`):\n\n> {line}"
        );
        Ok(())
    }

    /// The bisections over the truck's mass on the ch. 7.4 ramp.
    fn bisections(&self, report: &mut String) -> Result<(), String> {
        let spec = Specification::default();
        let v_s = Robot::design().wheel_contact.v_s;
        let dir = self.out.join("bisection");
        let at = |m: f64| self.metrics(TRUCK, &RAMP, &truck("body", m), &dir);
        let alone = at(0.0)?;
        let figures = |m: &Metrics| m.ramp.as_ref().map(|r| [r.error, r.overshoot_pct, r.settling]);
        let bounds = [spec.e_bar, spec.overshoot_pct, spec.t_s];
        let names = ["ramp error [rad/s]", "overshoot [%]", "settling time (2 %) [s]"];
        let base = figures(&alone).ok_or("the ramp scenario has no ramp")?;
        let _ = writeln!(
            report,
            "\n## The specification on the ch. 7.4 ramp\n\n\
             | requirement | bound | robot alone | with {MASS} kg |\n|---|---|---|---|"
        );
        let with = figures(&at(MASS)?).ok_or("the ramp scenario has no ramp")?;
        for i in 0..3 {
            let _ = writeln!(
                report,
                "| {} | <= {} | {:.3} | {:.3} |",
                names[i], bounds[i], base[i], with[i]
            );
        }
        let kept: Vec<usize> = (0..3).filter(|&i| base[i] <= bounds[i]).collect();
        let _ = writeln!(report);
        if kept.is_empty() {
            let _ = writeln!(report, "The robot alone misses every requirement on this test.");
        } else {
            let missed: Vec<&str> =
                (0..3).filter(|i| !kept.contains(i)).map(|i| names[i]).collect();
            if !missed.is_empty() {
                let _ = writeln!(
                    report,
                    "The robot alone already misses: {} (the bisection watches the others).",
                    missed.join(", ")
                );
            }
            let fails = |m: f64| -> Result<bool, String> {
                let f = figures(&at(m)?).ok_or("no ramp")?;
                Ok(kept.iter().any(|&i| f[i] > bounds[i]))
            };
            let _ = writeln!(
                report,
                "{}",
                first_failure("the loop first misses the specification", fails)?
            );
        }
        let slips = |m: f64| -> Result<bool, String> {
            let r = at(m)?;
            Ok(r.slip_max > v_s || r.fz_min <= 0.0)
        };
        let _ = writeln!(
            report,
            "{}",
            first_failure(
                &format!("a driving wheel first slips (slip speed > v_s = {v_s} m/s) or lifts"),
                slips
            )?
        );
        Ok(())
    }
}

/// The truck's yaw inertia \[kg m²\] for its mass `m` \[kg\]: a uniform 1.2 m ×
/// 0.8 m plate's, `m (1.2² + 0.8²) / 12` (module doc).
fn plate_inertia(m: f64) -> f64 {
    m * (1.44 + 0.64) / 12.0
}

/// The `--set`s that give component `of` a truck of mass `m` \[kg\]
/// (its yaw inertia [`plate_inertia`]).
fn truck(of: &str, m: f64) -> Vec<String> {
    vec![format!("{of}.m_L={m}"), format!("{of}.I_Lzz={}", plate_inertia(m))]
}

impl Study<'_> {
    /// Item 3 of the question: the feedforward of eq. 7.17 from the
    /// inverse model, with the right truck mass and with it wrong by ±50 %,
    /// against eq. 7.30 alone, on test 4 and the ramp, with and without
    /// the truck.
    fn feedforward(&self, report: &mut String) -> Result<(), String> {
        let _ = writeln!(
            report,
            "\n## Feedforward from the model (eq. 7.17 + eq. 6.6)\n\n\
             (a) eq. 7.30 alone; (b) with the feedforward of `systems/closed_loop_ff.toml` / \
             `closed_loop_truck_ff.toml`, the truck's mass known; (c) the mass believed 50 % \
             low / high; (d) (b) with the references one 50 ms sample ahead \
             (`traj.preview`: the controller holds the feedforward over its sample).\n\n\
             | scenario | truck | controller | max / RMS speed error [rad/s] | end point [mm] | peak current [A] |\n\
             |---|---|---|---|---|---|"
        );
        let off = vec!["ff_L.gain=0".to_string(), "ff_R.gain=0".to_string()];
        let ahead = vec!["traj.preview=0.05".to_string()];
        for scenario in [&TEST_4, &RAMP] {
            let alone = "systems/closed_loop_ff.toml";
            let towing = "systems/closed_loop_truck_ff.toml";
            let cases: [(&str, &str, &str, &str, Vec<String>); 8] = [
                ("alone_a", "none", "(a) eq. 7.30", alone, off.clone()),
                ("alone_b", "none", "(b) + feedforward", alone, vec![]),
                ("alone_d", "none", "(d) one sample ahead", alone, ahead.clone()),
                ("truck_a", "260 kg", "(a) eq. 7.30", towing, off.clone()),
                ("truck_b", "260 kg", "(b) + feedforward", towing, vec![]),
                ("truck_c_low", "260 kg", "(c) believed 130 kg", towing, truck("inv", 0.5 * MASS)),
                ("truck_c_high", "260 kg", "(c) believed 390 kg", towing, truck("inv", 1.5 * MASS)),
                ("truck_d", "260 kg", "(d) one sample ahead", towing, ahead.clone()),
            ];
            for (id, load, controller, system, sets) in &cases {
                let dir = self.out.join(format!("ff_{}_{id}", scenario.name));
                let m = self.metrics(system, scenario, sets, &dir)?;
                let _ = writeln!(
                    report,
                    "| {} | {load} | {controller} | {:.2} / {:.2} | {:.1} | {:.2} |",
                    scenario.title,
                    m.e_max,
                    m.e_rms,
                    1e3 * m.end_error,
                    m.i_peak
                );
            }
        }
        Ok(())
    }

    /// Item 4: test 4 with the truck, the trapezoids against the S-curve
    /// of the Trajectory's jerk limits.
    fn s_curve(&self, report: &mut String) -> Result<(), String> {
        let _ = writeln!(
            report,
            "\n## S-curve profiles with the truck (test 4)\n\n\
             Jerk limits `j_max = {J_MAX} m/s3`, `j_omega_max = {J_OMEGA_MAX} rad/s3`: \
             test 4's 0.25 m/s2 and 0.35 rad/s2 reached in 0.5 s.\n\n\
             | profile | peak current [A] | max speed error [rad/s] | worst friction use | end point [mm] |\n\
             |---|---|---|---|---|"
        );
        let jerk = vec![format!("traj.j_max={J_MAX}"), format!("traj.j_omega_max={J_OMEGA_MAX}")];
        for (k, (name, sets)) in [("trapezoids", vec![]), ("S-curve", jerk)].iter().enumerate() {
            let m = self.metrics(TRUCK, &TEST_4, sets, &self.out.join(format!("scurve_{k}")))?;
            let _ = writeln!(
                report,
                "| {name} | {:.2} | {:.2} | {:.3} | {:.1} |",
                m.i_peak,
                m.e_max,
                m.use_max,
                1e3 * m.end_error
            );
        }
        Ok(())
    }
}

/// The S-curve's jerk limits (module doc of [`Study::s_curve`]).
const J_MAX: f64 = 0.5;
const J_OMEGA_MAX: f64 = 0.7;

/// The first mass of [`MASS_RANGE`] at which `fails`, to 1 kg: a scan in
/// steps of [`SCAN`] finds the first failing mass (what fails need not stay
/// failing: a slipping wheel makes the settling time jump about), then a
/// bisection between it and the last good one. The sentence says what it
/// found.
fn first_failure(
    what: &str,
    mut fails: impl FnMut(f64) -> Result<bool, String>,
) -> Result<String, String> {
    let (lo, hi) = MASS_RANGE;
    if fails(lo)? {
        return Ok(format!("- {what}: already without a truck."));
    }
    let mut good = lo;
    let mut bad = None;
    while good + SCAN <= hi {
        if fails(good + SCAN)? {
            bad = Some(good + SCAN);
            break;
        }
        good += SCAN;
    }
    let Some(mut bad) = bad else {
        return Ok(format!("- {what}: not up to {hi} kg (scanned every {SCAN} kg)."));
    };
    while bad - good > 1.0 {
        let mid = 0.5 * (good + bad);
        if fails(mid)? {
            bad = mid;
        } else {
            good = mid;
        }
    }
    Ok(format!(
        "- {what}: at {bad:.0} kg (fine at {good:.0} kg; scanned every {SCAN} kg from 0, then bisected)."
    ))
}

/// The scan's step over the truck's mass \[kg\].
const SCAN: f64 = 25.0;

/// The figures of one run's results.
fn measure(r: &Results) -> Result<Metrics, String> {
    let col = |name: &str| r.column(name);
    let (t, e) = (col("time")?, col("ctrl_L.error")?);
    let e_rms = (e.iter().map(|e| e * e).sum::<f64>() / e.len() as f64).sqrt();
    let (tx, ty, bx, by) = (col("traj.x")?, col("traj.y")?, col("body.x")?, col("body.y")?);
    let miss: Vec<f64> = (0..t.len()).map(|i| (bx[i] - tx[i]).hypot(by[i] - ty[i])).collect();
    let max = |names: &[&str]| -> Result<f64, String> {
        names.iter().try_fold(0.0f64, |m, n| Ok(m.max(r.peak(n)?.0)))
    };
    let fz_min = r.minimum("body.Fz_L")?.0.min(r.minimum("body.Fz_R")?.0);
    Ok(Metrics {
        e_max: max(&["ctrl_L.error", "ctrl_R.error"])?,
        e_rms,
        end_error: *miss.last().ok_or("no rows")?,
        path_error: miss.iter().copied().fold(0.0, f64::max),
        i_peak: max(&["motor_L.i_a", "motor_R.i_a"])?,
        v_peak: max(&["ctrl_L.V_a", "ctrl_R.V_a"])?,
        fz_min,
        use_max: max(&["body.use_L", "body.use_R"])?,
        slip_max: max(&["body.slip_L", "body.slip_R"])?,
        ramp: ramp_figures(
            &t,
            &col("traj.v_dot")?,
            &e,
            &col("gear_L.omega_m")?,
            &col("traj.omega_mL_ref")?,
            Specification::default().alpha,
        ),
    })
}
