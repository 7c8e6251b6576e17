//! The test host: packages this crate's freshly built library with the
//! project's packager and loads it with the project's importer, so every
//! test goes through the exported C functions as any other host would.
//! Each test binary uses a part of it.
#![allow(dead_code)]
use fmi2::import::{Fmu, Instance};
use std::path::PathBuf;
use std::sync::OnceLock;

/// `SpeedController.fmu`, packaged once per test binary.
pub fn fmu() -> Fmu {
    static PATH: OnceLock<PathBuf> = OnceLock::new();
    let path = PATH.get_or_init(|| fmi2::package::package_built_unit("speed_controller").unwrap());
    Fmu::load(path).unwrap()
}

/// The value reference of `name`.
pub fn vr(fmu: &Fmu, name: &str) -> u32 {
    fmu.model_description().variable(name).unwrap().value_reference
}

/// An instance at t = 0 with the Real parameters `params` set, still in
/// initialization mode.
pub fn initializing(fmu: &Fmu, name: &str, params: &[(&str, f64)]) -> Instance {
    let mut inst = fmu.instantiate(name, false).unwrap();
    inst.setup_experiment(None, 0.0, None).unwrap();
    let vrs: Vec<u32> = params.iter().map(|(n, _)| vr(fmu, n)).collect();
    let values: Vec<f64> = params.iter().map(|(_, v)| *v).collect();
    inst.set_real(&vrs, &values).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst
}

/// As [`initializing`], then in step mode.
pub fn running(fmu: &Fmu, name: &str, params: &[(&str, f64)]) -> Instance {
    let mut inst = initializing(fmu, name, params);
    inst.exit_initialization_mode().unwrap();
    inst
}

/// Sets the three inputs.
pub fn set_inputs(fmu: &Fmu, inst: &mut Instance, omega_ref: f64, omega_meas: f64, u_ff: f64) {
    let vrs = [vr(fmu, "omega_ref"), vr(fmu, "omega_meas"), vr(fmu, "u_ff")];
    inst.set_real(&vrs, &[omega_ref, omega_meas, u_ff]).unwrap();
}

/// Reads one Real.
pub fn get(fmu: &Fmu, inst: &mut Instance, name: &str) -> f64 {
    let mut v = [0.0];
    inst.get_real(&[vr(fmu, name)], &mut v).unwrap();
    v[0]
}
