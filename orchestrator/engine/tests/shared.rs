//! The shared parameter set (`robot =` in the TOML form, `--robot`): bound
//! by name below a component's parameters and `--set`, refused when
//! components disagree unless `allow_differing` lists the name, and kept
//! through an SSP export and import. FirstOrder and Gain both have the
//! Real parameter `output.bias`.
use agvsim_engine::load::{load, Overrides};
use agvsim_engine::plan::Plan;
use agvsim_engine::system::Value;
use agvsim_engine::validate;
use std::path::{Path, PathBuf};

fn fmu(id: &str) -> String {
    // A relative $AGVSIM_FMU_DIR is relative to the workspace.
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let dir = root.join(std::env::var_os("AGVSIM_FMU_DIR").unwrap_or("target/fmus".into()));
    let path = dir.join(format!("{id}.fmu"));
    assert!(path.exists(), "{} is missing: run `cargo xtask fmus`", path.display());
    path.canonicalize().unwrap().to_string_lossy().into_owned()
}

const ROBOT: &str = "[output]\nbias = 0.5\n[unused]\nm = 3\n";

/// A FirstOrder `a` driving a Gain `g`; `head` goes at the top of the
/// system file and `g_parameters` into g's table; robot.toml is `ROBOT`.
fn system(head: &str, g_parameters: &str) -> (tempfile::TempDir, PathBuf) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("robot.toml"), ROBOT).unwrap();
    let text = format!(
        "{head}\n[experiment]\nstop = 0.1\nstep = 0.05\n\n[components.a]\nfmu = \"{}\"\n\n[components.g]\nfmu = \"{}\"\nparameters = {{ {g_parameters} }}\n\nconnections = [\"a.y -> g.u\"]\n",
        fmu("FirstOrder"),
        fmu("Gain")
    );
    let path = dir.path().join("system.toml");
    std::fs::write(&path, text).unwrap();
    (dir, path)
}

fn plan(path: &Path, overrides: &Overrides) -> Result<Plan, String> {
    let system = load(path, overrides).map_err(|e| e.to_string())?;
    validate::plan(&system).map_err(|e| e.to_string())
}

/// The error of a system that must not validate.
fn refused(path: &Path, overrides: &Overrides) -> String {
    plan(path, overrides).err().expect("the system is refused")
}

/// The start value `plan` gives to `component.variable`.
fn start(plan: &Plan, name: &str) -> Option<Value> {
    let c = plan.components.iter().position(|c| name.starts_with(&format!("{}.", c.name)))?;
    plan.components[c]
        .settings
        .iter()
        .find(|(v, _)| plan.name_of(*v) == name)
        .map(|(_, x)| x.clone())
}

fn set(s: &[&str]) -> Overrides {
    Overrides { set: s.iter().map(|s| s.to_string()).collect(), ..Default::default() }
}

#[test]
fn the_robot_binds_below_parameters_and_set() {
    let allow = "robot = \"robot.toml\"\nallow_differing = [\"output.bias\"]";
    let (_d, path) = system(allow, "K = 2.0");
    let p = plan(&path, &Overrides::default()).unwrap();
    assert_eq!(start(&p, "a.output.bias"), Some(Value::Real(0.5)));
    assert_eq!(start(&p, "g.output.bias"), Some(Value::Real(0.5)));
    assert_eq!(p.unused_shared, ["unused.m"]);
    // The component's parameters win, in both TOML spellings...
    for spelling in ["output.bias = 0.25", "\"output.bias\" = 0.25"] {
        let (_d, path) = system(allow, spelling);
        let p = plan(&path, &Overrides::default()).unwrap();
        assert_eq!(start(&p, "g.output.bias"), Some(Value::Real(0.25)), "{spelling}");
        assert_eq!(start(&p, "a.output.bias"), Some(Value::Real(0.5)));
        // ...and --set wins over them.
        let p = plan(&path, &set(&["g.output.bias=0.125"])).unwrap();
        assert_eq!(start(&p, "g.output.bias"), Some(Value::Real(0.125)));
    }
    // Without a robot the FMUs' defaults apply: no start value is set.
    let (_d, path) = system("", "K = 2.0");
    assert_eq!(start(&plan(&path, &Overrides::default()).unwrap(), "a.output.bias"), None);
}

#[test]
fn disagreeing_components_are_refused_unless_allowed() {
    let (_d, path) = system("robot = \"robot.toml\"", "K = 2.0");
    let robot = path.with_file_name("robot.toml");
    let e = refused(&path, &set(&["g.output.bias=0.3"]));
    assert_eq!(
        e,
        format!("g.output.bias = 0.3 (--set) differs from the robot's value held by a.output.bias = 0.5 ({}); set it in the robot file, or list \"output.bias\" in allow_differing", robot.display())
    );
    let (_d, path) = system("robot = \"robot.toml\"", "output.bias = 0.3");
    let e = refused(&path, &Overrides::default());
    assert!(e.starts_with(&format!("g.output.bias = 0.3 ({}:11) differs", path.display())), "{e}");
    // The same value given again is no disagreement.
    assert!(plan(&path, &set(&["g.output.bias=0.5"])).is_ok());
    let (_d, path) = system("robot = \"robot.toml\"\nallow_differing = [\"output.bias\"]", "");
    assert!(plan(&path, &set(&["g.output.bias=0.3"])).is_ok());
}

#[test]
fn robot_overrides_the_systems_and_a_bad_file_is_named() {
    let (dir, path) = system("robot = \"robot.toml\"", "");
    let other = dir.path().join("other.toml");
    std::fs::write(&other, "output.bias = 2\n").unwrap();
    let p = plan(&path, &Overrides { robot: Some(other.clone()), ..Default::default() }).unwrap();
    assert_eq!(start(&p, "g.output.bias"), Some(Value::Real(2.0)));
    assert!(p.unused_shared.is_empty());
    std::fs::write(&other, "[output]\nbias = \"high\"\n").unwrap();
    let e = refused(&path, &Overrides { robot: Some(other.clone()), ..Default::default() });
    assert!(e.starts_with(&format!("{}:2: 'output.bias' is the string", other.display())), "{e}");
    let (_d, path) = system("robot = \"missing.toml\"", "");
    let e = refused(&path, &Overrides::default());
    assert!(e.contains("missing.toml"), "{e}");
}

#[test]
fn an_unknown_short_name_suggests_the_structured_one() {
    let (_d, path) = system("", "");
    let e = refused(&path, &set(&["g.bias=1"]));
    assert!(e.ends_with("Gain has no such variable; did you mean 'output.bias'?"), "{e}");
}

#[test]
fn an_ssp_round_trip_keeps_the_robot_and_its_precedence() {
    let head = "robot = \"robot.toml\"\nallow_differing = [\"output.bias\"]";
    let (dir, path) = system(head, "K = 2.0, output.bias = 0.25");
    let toml = load(&path, &Overrides::default()).unwrap();
    let archive = dir.path().join("s.ssp");
    agvsim_engine::ssp::write::export(&toml, &archive).unwrap();
    let ssp = load(&archive, &Overrides::default()).unwrap();
    assert_eq!(ssp.allow_differing, ["output.bias"]);
    let names = |s: &agvsim_engine::system::System| {
        s.shared
            .as_ref()
            .unwrap()
            .values
            .iter()
            .map(|v| (v.name.clone(), v.value.clone()))
            .collect::<Vec<_>>()
    };
    assert_eq!(names(&ssp), names(&toml));
    let (a, b) = (validate::plan(&toml).unwrap(), validate::plan(&ssp).unwrap());
    for name in ["a.output.bias", "g.output.bias", "g.K"] {
        assert_eq!(start(&a, name), start(&b, name), "{name}");
    }
    assert_eq!(start(&b, "g.output.bias"), Some(Value::Real(0.25)));
}
