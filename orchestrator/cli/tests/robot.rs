//! One robot description behind every unit, with the real FMUs: `--robot`
//! reaches every robot quantity of every unit of the shipped systems (read
//! back from the running FMUs, not from the file), and the engine refuses a
//! system whose units disagree on any quantity they share.
mod common;

use agv_models::robot::{Robot, QUANTITIES};
use agvsim_engine::load::{load, Overrides};
use common::*;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn robot_file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../robots").join(name).canonicalize().unwrap()
}

/// Per robot quantity, the components of `system` that have it as a
/// parameter (from their FMUs' model descriptions).
fn holders(system: &Path) -> BTreeMap<&'static str, Vec<String>> {
    let system = load(system, &Overrides::default()).unwrap();
    let mut holders: BTreeMap<&'static str, Vec<String>> = BTreeMap::new();
    for c in &system.components {
        let md = fmi2::import::read_model_description(&c.fmu).unwrap();
        for q in QUANTITIES {
            if md.variable(q.name).is_some() {
                holders.entry(q.name).or_default().push(c.name.clone());
            }
        }
    }
    holders
}

/// Runs `file` for one step with `--robot robots/prototype.toml`, recording
/// every robot quantity of every component, and checks each recorded value
/// is the prototype's (`Robot::prototype()`, not the file) except where the
/// system itself sets it.
fn every_unit_gets_the_prototype(file: &str, set_by_system: &[&str]) {
    // Appended to the system's recorded variables, or the first list.
    let recording_of = |list: &str, text: &str| match text.contains("variables = [\n") {
        true => ("variables = [\n".to_owned(), format!("variables = [{list},\n")),
        false => ("[recording]\n".to_owned(), format!("[recording]\nvariables = [{list}]\n")),
    };
    let (_dir, path) = project_system(file, &[]);
    let holders = holders(&path);
    let columns: Vec<String> = holders
        .iter()
        .flat_map(|(q, components)| components.iter().map(move |c| format!("{c}.{q}")))
        .collect();
    let list = columns.iter().map(|c| format!("\"{c}\"")).collect::<Vec<_>>().join(", ");
    let (from, to) = recording_of(&list, &std::fs::read_to_string(&path).unwrap());
    let (_dir, path) = project_system(file, &[(&from, &to)]);
    let prototype = robot_file("prototype.toml");
    let (out, dir) = run(&path, &["--robot", prototype.to_str().unwrap(), "--stop", "0.05"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let (header, rows) = read_csv(&dir.join("results.csv"));

    let (proto, design) = (Robot::prototype(), Robot::design());
    let mut differing_units = std::collections::BTreeSet::new();
    for q in QUANTITIES {
        for c in holders.get(q.name).into_iter().flatten() {
            let name = format!("{c}.{}", q.name);
            if set_by_system.contains(&name.as_str()) {
                continue;
            }
            let recorded = column(&header, &rows, &name)[0];
            assert_eq!(recorded, (q.get)(&proto), "{name}");
            if (q.get)(&proto) != (q.get)(&design) {
                differing_units.insert(c.clone());
            }
        }
    }
    // The prototype differs from the design in its upper volume and its
    // friction lines: the units that hold those now carry other values.
    eprintln!(
        "{file}: {} columns; units the prototype changes: {differing_units:?}",
        columns.len()
    );
    assert!(!differing_units.is_empty());
}

#[test]
fn the_prototype_reaches_every_unit_of_the_closed_loop() {
    // The gearboxes' stiction zone is the system's (0.3 rad/s, for the
    // coupling at 1 ms), not the robot's.
    every_unit_gets_the_prototype(
        "closed_loop.toml",
        &["gear_L.transmission.omega_t", "gear_R.transmission.omega_t"],
    );
}

#[test]
fn the_prototype_reaches_every_unit_of_the_ch5_system() {
    every_unit_gets_the_prototype("validation_ch5.toml", &[]);
}

/// For every quantity two or more units of the closed loop share, a
/// different value on one of them is refused before anything runs, with a
/// message naming the variable, its value and the others; `allow_differing`
/// lets it through.
#[test]
fn a_differing_shared_quantity_is_refused_for_each_quantity() {
    let (_dir, path) = project_system("closed_loop.toml", &[]);
    let shared: Vec<(&str, Vec<String>)> =
        holders(&path).into_iter().filter(|(_, c)| c.len() > 1).collect();
    // n, R, b1 (body, traj, gears); the motors' five; the supply; the
    // gearboxes' lines and zone.
    assert!(shared.len() >= 10, "{shared:?}");
    let design = Robot::design();
    for (name, components) in &shared {
        let q = QUANTITIES.iter().find(|q| q.name == *name).unwrap();
        let value = (q.get)(&design) * 1.5 + 0.125;
        let set = format!("{}.{name}={value}", components[0]);
        let out = agvsim(&["check", path.to_str().unwrap(), "--set", &set]);
        let err = stderr(&out);
        assert!(!out.status.success(), "{set} was accepted");
        assert!(err.contains(&format!("{}.{name} = {value}", components[0])), "{set}: {err}");
        assert!(err.contains(&format!("{}.{name}", components[1])), "{set}: {err}");
        assert!(err.contains("allow_differing"), "{err}");
    }
    // The issue's own example, and the escape.
    let out = agvsim(&["check", path.to_str().unwrap(), "--set", "gear_L.transmission.n=30"]);
    assert!(!out.status.success());
    assert!(stderr(&out).contains("gear_L.transmission.n = 30"), "{}", stderr(&out));
    let out = agvsim(&["check", path.to_str().unwrap(), "--set", "gear_L.n=30"]);
    assert!(stderr(&out).contains("did you mean 'transmission.n'"), "{}", stderr(&out));
    let (_dir, allowed) = project_system(
        "closed_loop.toml",
        &[("robot = ", "allow_differing = [\"transmission.n\"]\nrobot = ")],
    );
    let out = agvsim(&["check", allowed.to_str().unwrap(), "--set", "gear_L.transmission.n=30"]);
    assert!(out.status.success(), "{}", stderr(&out));
}
