//! The demo: the BldcMotor and Gearbox FMUs, loaded with the project's
//! importer, under a 24 V step. The wheel is held at standstill for 20 ms
//! (the current rises to the stall value V_a/R_a), then released as a
//! lifted wheel (ch. 6.1): it spins up against the friction of eq. 6.6 to
//! the free-running speed, which the demo also computes in closed form.
//!
//! The coupling is a minimal fixed-step master written out by hand (the
//! orchestrator will run such systems from a description): Gauss-Seidel
//! order motor -> gearbox -> wheel at h = 0.1 ms, the wheel's inertia
//! J_tot of eq. 4.18 integrated with explicit Euler from the gearbox torque.
#![allow(non_snake_case)]

use agv_models::gearbox::{GearboxParameters, TransmissionInertia};
use agv_models::motor::MotorParameters;
use fmi2::import::{Fmu, Instance};
use std::path::Path;

const V_A: f64 = 24.0;
const H: f64 = 1e-4;
const RELEASE: f64 = 0.02;
const STOP: f64 = 0.2;

/// An instance in step mode with the given start values.
fn start(fmu: &Fmu, name: &str, values: &[(&str, f64)]) -> Result<Unit, String> {
    let md = fmu.model_description();
    let vr = |n: &str| {
        md.variable(n).map(|v| v.value_reference).ok_or(format!("{} has no {n}", md.model_name))
    };
    let mut inst = fmu.instantiate(name, true).map_err(|e| e.to_string())?;
    let (names, starts): (Vec<&str>, Vec<f64>) = values.iter().copied().unzip();
    let vrs = names.iter().map(|n| vr(n)).collect::<Result<Vec<_>, _>>()?;
    (|| {
        inst.setup_experiment(None, 0.0, Some(STOP))?;
        inst.set_real(&vrs, &starts)?;
        inst.enter_initialization_mode()?;
        inst.exit_initialization_mode()
    })()
    .map_err(|e| e.to_string())?;
    let names =
        md.model_variables.variables.iter().map(|v| (v.name.clone(), v.value_reference)).collect();
    Ok(Unit { inst, names })
}

/// An instance addressed by variable name.
struct Unit {
    inst: Instance,
    names: Vec<(String, u32)>,
}

impl Unit {
    fn vr(&self, name: &str) -> u32 {
        self.names
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, vr)| *vr)
            .expect("variable of the demo's units")
    }
    fn get(&mut self, name: &str) -> Result<f64, String> {
        let mut v = [0.0];
        self.inst.get_real(&[self.vr(name)], &mut v).map_err(|e| e.to_string())?;
        Ok(v[0])
    }
    fn set(&mut self, name: &str, value: f64) -> Result<(), String> {
        self.inst.set_real(&[self.vr(name)], &[value]).map(|_| ()).map_err(|e| e.to_string())
    }
    fn step(&mut self, t: f64) -> Result<(), String> {
        self.inst.do_step(t, H).map(|_| ()).map_err(|e| e.to_string())
    }
}

pub fn run(fmus: &Path) -> Result<(), String> {
    let load = |id: &str| Fmu::load(&fmus.join(format!("{id}.fmu"))).map_err(|e| e.to_string());
    let gear_params = GearboxParameters::default();
    let n = gear_params.n;
    let J = TransmissionInertia::default().J_tot(n);
    // The lifted wheel is J_eff; omega_t is widened to the stable bound at H.
    let omega_t = 0.1;
    let mut motor = start(&load("BldcMotor")?, "motor", &[("V_a", V_A)])?;
    let mut gear = start(&load("Gearbox")?, "gear", &[("J_eff", J), ("omega_t", omega_t)])?;

    println!("BldcMotor + Gearbox: V_a = {V_A} V step; wheel held until {} ms, then free (lifted, J_tot = {J:.4} kg.m2)", RELEASE * 1e3);
    println!(
        "{:>8} {:>10} {:>10} {:>10} {:>10} {:>10} {:>10}",
        "t [ms]", "i_a [A]", "tau_m", "tau_f", "tau_w", "omega_m", "omega_w"
    );
    let report =
        [0.0, 1e-3, 2e-3, 5e-3, 0.01, 0.02, 0.021, 0.022, 0.025, 0.03, 0.04, 0.06, 0.1, 0.15, 0.2];
    let steps = (STOP / H).round() as u64;
    let mut omega_w = 0.0;
    let mut i_stall = 0.0;
    for k in 0..=steps {
        let t = k as f64 * H;
        // Gauss-Seidel exchange: wheel -> gearbox -> motor -> gearbox.
        gear.set("omega_w", omega_w)?;
        motor.set("omega_m", gear.get("omega_m")?)?;
        gear.set("tau_m", motor.get("tau_m")?)?;
        let tau_w = gear.get("tau_w")?;
        if report.iter().any(|r| (r / H).round() as u64 == k) {
            println!(
                "{:>8.1} {:>10.3} {:>10.4} {:>10.4} {:>10.3} {:>10.3} {:>10.4}",
                t * 1e3,
                motor.get("i_a")?,
                motor.get("tau_m")?,
                gear.get("tau_f")?,
                tau_w,
                gear.get("omega_m")?,
                omega_w
            );
        }
        if k == steps {
            break;
        }
        let release = (RELEASE / H).round() as u64;
        if k == release {
            i_stall = motor.get("i_a")?;
        }
        if k >= release {
            omega_w += H * tau_w / J;
        }
        motor.step(t)?;
        gear.step(t)?;
    }

    // Closed forms: stall current, and the free-running speed where the
    // motor torque K_m (V_a - K_w w)/R_a equals f_coul + f_visc (w - omega_t).
    let m = MotorParameters::default();
    let f = gear_params.friction;
    let omega_free =
        (m.K_m * V_A / m.R_a - f.f_coul + f.f_visc * omega_t) / (m.K_m * m.K_w / m.R_a + f.f_visc);
    println!();
    let i_rl = V_A / m.R_a * (1.0 - (-RELEASE / m.tau_arm()).exp());
    println!(
        "current at {} ms, wheel held: {i_stall:.6} A (RL step V_a/R_a (1 - exp(-t/tau_arm)) = {i_rl:.6} A; stall V_a/R_a = {:.3} A)",
        RELEASE * 1e3,
        V_A / m.R_a
    );
    println!(
        "free-running motor speed at {} ms: {:.3} rad/s (closed form {omega_free:.3} rad/s)",
        STOP * 1e3,
        n * omega_w
    );
    println!(
        "time constants: electrical tau_arm = {:.2} ms, mechanical (lifted wheel) tau_mec = {:.2} ms (eq. 7.19)",
        m.tau_arm() * 1e3,
        m.tau_mec(J / (n * n)) * 1e3
    );
    println!("note: the free speed lies beyond the friction fit's validity range (|omega_m| <= 166.4 rad/s, ch. 6.1)");
    Ok(())
}
