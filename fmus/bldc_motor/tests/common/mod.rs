//! The test host: packages this crate's freshly built library with the
//! project's packager and loads it with the project's importer, so every
//! test goes through the exported C functions as any other host would.
use fmi2::import::{Fmu, Instance};
use std::path::PathBuf;
use std::sync::OnceLock;

/// `BldcMotor.fmu`, packaged once per test binary.
pub fn fmu() -> Fmu {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    let path = PATH.get_or_init(|| fmi2::package::package_built_unit("bldc_motor").unwrap());
    Fmu::load(path).unwrap()
}

/// The value reference of `name`.
pub fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.model_description().variable(name).unwrap().value_reference
}

/// An instance in step mode at t = 0 with V_a and omega_m set.
pub fn running(fmu: &Fmu, name: &str, v_a: f64, omega_m: f64) -> Instance {
    let mut inst = fmu.instantiate(name, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    inst.set_real(&[vr(fmu, "V_a"), vr(fmu, "omega_m")], &[v_a, omega_m]).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}
