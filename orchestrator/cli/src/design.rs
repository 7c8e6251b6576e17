//! `agvsim design`: the speed-controller design of thesis ch. 7.3-7.4 as a
//! command. It analyses a controller `C(s) = K/s prod (1 + s/z_i)/(1 +
//! s/p_i)` (eq. 7.29, eq. 7.30 or a controller file) on the motor plant of
//! eq. 7.18, in continuous time and sampled at `Ts` (Tustin controller,
//! held plant), against the requirements of eq. 7.22-7.28, or, with
//! `--synthesize`, searches one that meets them all in the sampled loop with
//! the widest worst margin (`agv_models::loop_design::synthesis`), and says
//! which lag frequency, if any, the search range clamps. `--plant robot`
//! analyses the loop around the co-simulated robot instead (`RobotPlant`:
//! AgvBody, the motors and gearboxes linearised at cruise).
//!
//! The report's table gives each figure's margin to its requirement, the
//! slack relative to the limit (`loop_design::report`), and each loop's
//! worst. It writes into `--out`: `report.md` (also printed), `bode.svg`,
//! `nichols.svg` (with the `S_p` and `T_p` loci), `step.svg`, `ramp.svg`,
//! and `controller.toml`, the SpeedController's parameters, which
//! `--controller` reads back and a system file can copy.
use agv_models::loop_design::frequency::BodePoint;
use agv_models::loop_design::report::LoopReport;
use agv_models::loop_design::synthesis::{at_search_bound, synthesise, OMEGA_RANGE};
use agv_models::loop_design::{Plant, PlantForm, PlantModel, RobotPlant, Specification};
use agv_models::speed_controller::{Controller, Discretisation, Implementation};
use std::fmt::Write;
use std::path::{Path, PathBuf};

use crate::plot::{draw_chart, Chart, Series};

/// The command line of `agvsim design`.
#[derive(Debug, Clone, clap::Args)]
pub struct DesignOptions {
    /// The controller: `eq7.29`, `eq7.30`, or a controller TOML file
    /// (the `controller.toml` this command writes).
    #[arg(long, default_value = "eq7.30")]
    pub controller: String,
    /// Sample period Ts [s] of the sampled loop.
    #[arg(long, default_value_t = 0.05)]
    pub ts: f64,
    /// Search a controller that meets every requirement in the sampled
    /// loop (instead of analysing `--controller`).
    #[arg(long)]
    pub synthesize: bool,
    /// The plant: `circuit` (eq. 7.18 as printed), `factored` ((1 + tau_mec
    /// s)(1 + tau_arm s), behind tables 7.2-7.3's margins) or `robot` (the
    /// drive train of systems/closed_loop.toml's robot linearised at 1 m/s
    /// cruise: the co-simulation's plant, with the chassis's pitch mode).
    #[arg(long, default_value = "circuit")]
    pub plant: String,
    /// Output directory.
    #[arg(long, default_value = "design")]
    pub out: PathBuf,
}

/// Runs `agvsim design`.
pub fn run(o: &DesignOptions) -> Result<(), String> {
    let spec = Specification { Ts: o.ts, ..Specification::default() };
    spec.validate().map_err(|e| format!("--ts: {e}"))?;
    let form = match o.plant.as_str() {
        "circuit" => PlantForm::Circuit,
        "factored" => PlantForm::Factored,
        "robot" if o.synthesize => {
            return Err(
                "--synthesize searches on the circuit or factored plant, not the robot".into()
            )
        }
        "robot" => {
            let plant = RobotPlant::closed_loop_cruise()?;
            let line = robot_line(&plant);
            let (controller, _) = controller(&o.controller)?;
            return finish(String::new(), &LoopReport::new(plant, controller, spec)?, &line, o);
        }
        other => return Err(format!("--plant {other}: expected circuit, factored or robot")),
    };
    let plant = Plant { form, ..Plant::default() };
    let mut text = String::new();
    let report = if o.synthesize {
        let s = synthesise(&plant, &spec)?;
        if s.met() {
            let _ = writeln!(text, "Synthesis at Ts = {} s: every requirement met.", o.ts);
        } else {
            let _ = writeln!(
                text,
                "Synthesis at Ts = {} s: cannot meet {}.",
                o.ts,
                s.failing.join(", ")
            );
            match &s.feasible {
                Some(f) => {
                    let _ = writeln!(
                        text,
                        "Every requirement can be met at Ts = {:.4} s (its controller is reported below; controller.toml has its exact Ts).",
                        f.spec.Ts
                    );
                }
                None => {
                    let _ = writeln!(text, "No sample period tried meets them all.");
                }
            }
        }
        let chosen = s.feasible.or(s.best).ok_or("the synthesis found no stable controller")?;
        synthesis_notes(&mut text, &chosen);
        chosen
    } else {
        let (controller, _) = controller(&o.controller)?;
        LoopReport::new(plant, controller, spec)?
    };
    let line = format!(
        "Plant (eq. 7.18-7.19, {} form): 1/K_w = {:.4} rad/(V s), tau_mec = {:.3} ms, tau_arm = {:.3} ms.",
        if form == PlantForm::Circuit { "circuit" } else { "factored" },
        1.0 / plant.K_w,
        1e3 * plant.tau_mec,
        1e3 * plant.tau_arm
    );
    finish(text, &report, &line, o)
}

/// What the table does not say of a synthesised design: its worst margin
/// (the search's objective) and any parameter at the edge of the search.
fn synthesis_notes(text: &mut String, r: &LoopReport) {
    if let Some((m, name)) = r.sampled_worst_margin() {
        let _ = writeln!(
            text,
            "The design of widest worst margin found at Ts = {:.4} s: {:+.2} % ({name}).",
            r.spec.Ts,
            100.0 * m
        );
    }
    let (lo, hi) = OMEGA_RANGE;
    for (name, w) in at_search_bound(&r.controller) {
        // Tustin's image of s = -w.
        let z = (1.0 - w * r.spec.Ts / 2.0) / (1.0 + w * r.spec.Ts / 2.0);
        let _ = writeln!(
            text,
            "{name} = {w:.6} rad/s sits at the edge of the search range [{lo:e}, {hi:e}] rad/s \
             (clamped there by the search; sampled by Tustin it lies at z = {z:.4})."
        );
    }
    text.push('\n');
}

/// The robot plant in one line: its gain and its slowest poles.
fn robot_line(p: &RobotPlant) -> String {
    let slowest = p.poles().iter().copied().max_by(|a, b| a.re.total_cmp(&b.re));
    let pole = slowest.map_or(String::new(), |z| {
        format!(
            "; slowest poles {:.2} +- {:.2}j 1/s (the chassis pitching on its castor)",
            z.re,
            z.im.abs()
        )
    });
    format!(
        "Plant: the robot's drive train linearised at {:.0} rad/s motor cruise (castor friction on, gearbox slope {:.4} N.m.s/rad): K_pw = {:.4} rad/(V s), {} poles{pole}.",
        p.omega_m0,
        p.f_v,
        p.K_pw(),
        p.poles().len()
    )
}

/// Writes the report (`head` first), the plots and controller.toml.
fn finish<P: PlantModel>(
    mut text: String,
    report: &LoopReport<P>,
    plant_line: &str,
    o: &DesignOptions,
) -> Result<(), String> {
    std::fs::create_dir_all(&o.out).map_err(|e| format!("{}: {e}", o.out.display()))?;
    write_report(&mut text, report, plant_line, o);
    print!("{text}");
    let path = o.out.join("report.md");
    std::fs::write(&path, &text).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut files = plots(&o.out, report)?;
    let implementation = Implementation {
        Ts: Some(report.spec.Ts),
        method: Some(Discretisation::Tustin),
        V_max: None,
    };
    let toml = report.controller.to_toml(&implementation)?;
    let path = o.out.join("controller.toml");
    std::fs::write(&path, toml).map_err(|e| format!("{}: {e}", path.display()))?;
    println!("report, plots and controller.toml in {}", o.out.display());
    files.extend(["report.md", "controller.toml"].map(str::to_owned));
    crate::report::command_page(&o.out, "agvsim design", &text, &files)
}

/// The controller `name` names: `eq7.29`, `eq7.30` or a TOML file.
fn controller(name: &str) -> Result<(Controller, Implementation), String> {
    match name {
        "eq7.29" => Ok((Controller::eq7_29(), Implementation::default())),
        "eq7.30" => Ok((Controller::eq7_30(), Implementation::default())),
        file => {
            let text = std::fs::read_to_string(file).map_err(|e| format!("{file}: {e}"))?;
            Controller::from_toml(&text).map_err(|e| format!("{file}: {e}"))
        }
    }
}

/// The report: the loop, the requirements and the side-by-side table.
fn write_report<P: PlantModel>(
    out: &mut String,
    r: &LoopReport<P>,
    plant_line: &str,
    o: &DesignOptions,
) {
    let c = &r.controller;
    let _ = writeln!(out, "# Speed-controller design (thesis ch. 7.3-7.4)\n");
    let _ = writeln!(out, "{plant_line}");
    let g = |x: f64| format!("{x:.5}").trim_end_matches('0').trim_end_matches('.').to_owned();
    let lags: String =
        c.lags.iter().map(|l| format!(" (1 + s/{})/(1 + s/{})", g(l.z), g(l.p))).collect();
    let _ =
        writeln!(out, "Controller: C(s) = {}/s{lags} (controller.toml has every digit).", g(c.K));
    let q = &r.requirements;
    // omega_n is the larger of what the rise time and the settling time ask.
    let binding = if q.omega_nr >= q.omega_ns { "rise time" } else { "settling time" };
    let _ = writeln!(
        out,
        "Requirements (eq. 7.22-7.28): K_cw >= {:.2}, zeta >= {:.3}, omega_n >= {:.2} rad/s \
         (rise time: omega_nr >= {:.2}, settling time: omega_ns >= {:.2}; the {binding} binds), \
         omega_c >= {:.1} rad/s.\n",
        q.K_cw, q.zeta, q.omega_n, q.omega_nr, q.omega_ns, q.omega_c
    );
    out.push_str(&r.table());
    let failing: Vec<&str> = r.sampled_failures();
    let _ = writeln!(
        out,
        "\nSampled loop at Ts = {} s: {}.",
        r.spec.Ts,
        if failing.is_empty() {
            "every requirement met".to_string()
        } else if r.sampled.figures.decay_rate <= 0.0 {
            "unstable: its margins, peaks and step figures mean nothing".to_string()
        } else {
            format!("fails {}", failing.join(", "))
        }
    );
    if !o.synthesize && o.controller == "eq7.30" && o.plant == "circuit" {
        out.push_str(THESIS_NOTE);
    }
}

/// Where eq. 7.30's figures differ from table 7.3, and why.
const THESIS_NOTE: &str = "
Against table 7.3 (continuous): settling 0.237 s, 0-100 % rise 0.511 s,
crossover 15.6 rad/s and T_p 0.0018 dB follow from eq. 7.18 as printed, and
the overshoot 0.021 % prints as the table's 0.02 %. The table's margins (GM
31.9 dB, PM 83.9 deg, S_p 0.71 dB) do not: they are those of the factored
plant (1 + tau_mec s)(1 + tau_arm s) (`--plant factored`). The thesis's
rise-time requirement (0.2 s) is eq. 7.25's 0-100 % time, which eq. 7.30
misses. Sampled at Ts = 50 ms the controller loses about 40 deg of phase
(the held plant is a one-sample delay): 27 % overshoot, GM 8.2 dB; the
synthesis (`--synthesize`) finds no controller of this form that meets
every requirement at 50 ms, and one at about 21 ms.
";

/// Bode, Nichols, step and ramp plots, continuous and sampled.
fn plots<P: PlantModel>(dir: &Path, r: &LoopReport<P>) -> Result<Vec<String>, String> {
    let mut drawn = Vec::new();
    let both = [("continuous", &r.continuous), ("sampled", &r.sampled)];
    let series = |name: &str, points: Vec<(f64, f64)>| Series::line(name, points);
    // The loop function on the analysis grid, one series per loop.
    let of_l = |label: &str, xy: fn(&BodePoint) -> (f64, f64)| -> Vec<Series> {
        both.iter()
            .map(|(n, a)| series(&format!("{label} {n}"), a.bode.iter().map(xy).collect()))
            .collect()
    };
    let magnitude = of_l("|L|", |b| (b.omega.log10(), b.magnitude_dB));
    drawn.push(draw(
        dir,
        "bode_magnitude.svg",
        "Loop gain |L| of the speed loop",
        "log10 omega [rad/s]",
        "|L| [dB]",
        &magnitude,
    )?);
    let phase = of_l("arg L", |b| (b.omega.log10(), b.phase_deg));
    drawn.push(draw(
        dir,
        "bode_phase.svg",
        "Loop phase arg L of the speed loop",
        "log10 omega [rad/s]",
        "arg L [deg]",
        &phase,
    )?);
    let [s_locus, t_locus] = r.loci(200)?;
    let mut nichols = of_l("L", |b| (b.phase_deg, b.magnitude_dB));
    for (name, locus) in [("|S| = S_p", s_locus), ("|T| = T_p", t_locus)] {
        nichols.push(series(name, locus.iter().map(|p| (p.phase_deg, p.magnitude_dB)).collect()));
    }
    drawn.push(draw(
        dir,
        "nichols.svg",
        "Nichols chart: L and the S_p, T_p loci",
        "arg L [deg]",
        "|L| [dB]",
        &nichols,
    )?);
    let responses = [("step.svg", "Step response", 0), ("ramp.svg", "Ramp response", 1)];
    for (file, title, pick) in responses {
        let mut lines = Vec::new();
        for (n, a) in both {
            let response = if pick == 0 { &a.step } else { &a.ramp };
            // The fine phase: the tail runs to the slow lag poles (hours).
            let fine = || response.points().iter().filter(|p| p.t <= response.t_fine());
            lines.push(series(&format!("speed, {n}"), fine().map(|p| (p.t, p.y)).collect()));
            if n == "continuous" {
                lines.push(series("reference", fine().map(|p| (p.t, p.r)).collect()));
            }
        }
        drawn.push(draw(dir, file, title, "time [s]", "motor speed [rad/s]", &lines)?);
    }
    Ok(drawn)
}

fn draw(
    dir: &Path,
    file: &str,
    title: &str,
    x: &str,
    y: &str,
    series: &[Series],
) -> Result<String, String> {
    draw_chart(&dir.join(file), &Chart::new(title, x, y, series))?;
    Ok(file.to_owned())
}
