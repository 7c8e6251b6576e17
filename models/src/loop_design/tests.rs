//! The thesis's figures (tables 7.2–7.3), each against an independent
//! check; the synthesis and the margins in `synthesis`.

// Thesis symbols (Ts, V_a) keep their capitals.
#![allow(non_snake_case)]

use std::f64::consts::PI;

use nalgebra::{Complex, DMatrix};

use super::frequency::dB;
use super::response::{Reference, Response};
use super::*;
use crate::motor::{Motor, MotorParameters, J_T};
use crate::speed_controller::{Controller, DiscreteController, Discretisation};
use crate::testing::{assert_close, assert_rel};

mod synthesis;

fn continuous(controller: Controller, form: PlantForm) -> LoopAnalysis {
    let plant = Plant { form, ..Plant::default() };
    analyse(&ContinuousLoop::new(plant, controller).unwrap(), &Specification::default()).unwrap()
}

fn sampled(controller: Controller, Ts: f64) -> LoopAnalysis {
    let spec = Specification { Ts, ..Default::default() };
    analyse(&SampledLoop::tustin(Plant::default(), controller, Ts).unwrap(), &spec).unwrap()
}

#[test]
fn eq_7_30_continuous_step_figures_of_table_7_3() {
    let f = continuous(Controller::eq7_30(), PlantForm::Circuit).figures;
    assert_rel(f.step.t_s.unwrap(), 0.237, 0.01);
    assert_rel(f.step.t_100.unwrap(), 0.511, 0.01);
    assert_rel(f.frequency.omega_c.unwrap(), 15.6, 0.01);
    assert_rel(dB(f.frequency.T_p), 0.0018, 0.01);
    // 0.02105 %: 5 % above the printed 0.02, which has one digit (it
    // covers 0.015–0.025); the dipoles of the lags set it, not the plant.
    assert_eq!(format!("{:.2}", f.step.overshoot_pct), "0.02");
    assert_rel(f.step.overshoot_pct, 0.02105, 1e-3);
    // Beside the thesis's 0-100 %: 10-90 % (DESIGN §8).
    assert_rel(f.step.t_r_10_90().unwrap(), 0.1308, 1e-3);
}

#[test]
fn eq_7_29_continuous_step_figures_of_table_7_2() {
    let f = continuous(Controller::eq7_29(), PlantForm::Circuit).figures;
    assert_rel(f.step.overshoot_pct, 52.0, 0.01);
    assert_rel(f.step.t_s.unwrap(), 0.122, 0.01);
    // Table 7.2's rise time 0.009 s is 0-100 % too.
    assert_eq!(format!("{:.3}", f.step.t_100.unwrap()), "0.009");
}

#[test]
fn eq_7_29_step_response_is_its_partial_fractions() {
    // T(s) = k/(a2 s³ + a1 s² + s + k), k = K K_pw: the step response is
    // 1 + Σ N/(p D'(p)) e^{p t} over the roots of D, found here from the
    // polynomial's companion matrix, not from the loop's realisation.
    let p = Plant::default();
    let [a2, a1, _] = p.denominator();
    let k = 23.75 * p.K_pw();
    let d = [a2, a1, 1.0, k];
    let companion = DMatrix::from_row_slice(
        3,
        3,
        &[-d[1] / d[0], -d[2] / d[0], -d[3] / d[0], 1.0, 0.0, 0.0, 0.0, 1.0, 0.0],
    );
    let roots: Vec<Complex<f64>> = companion.complex_eigenvalues().iter().copied().collect();
    let y = |t: f64| {
        roots.iter().fold(Complex::from(1.0), |acc, &r| {
            let dd = (r * 3.0 * d[0] + 2.0 * d[1]) * r + d[2];
            acc + Complex::from(k) / (r * dd) * (r * t).exp()
        })
    };
    let step = continuous(Controller::eq7_29(), PlantForm::Circuit).step;
    for t in [0.002, 0.0093, 0.0146, 0.05, 0.3] {
        let (_, got) = step.value_at(t).unwrap();
        assert_close(got, y(t).re, 1e-10);
    }
}

#[test]
fn eq_7_30_margins_hold_at_the_reported_frequencies() {
    let plant = Plant::default();
    let c = Controller::eq7_30();
    let f = continuous(c.clone(), PlantForm::Circuit).figures.frequency;
    let l = |w: f64| c.response(w) * plant.response(w);
    assert_close(l(f.omega_c.unwrap()).norm(), 1.0, 1e-10);
    assert_close(l(f.omega_c.unwrap()).arg().to_degrees() + 180.0, f.PM_deg, 1e-8);
    let pc = l(f.omega_pc.unwrap());
    assert_close(pc.im / pc.norm(), 0.0, 1e-10);
    assert!(pc.re < 0.0);
    assert_rel(1.0 / pc.norm(), f.GM, 1e-10);
    // PM 86.4°, GM 27.4 dB at 301 rad/s: not table 7.3's 83.9° and 31.9 dB
    // (see the factored plant).
    assert_rel(f.PM_deg, 86.36, 1e-3);
    assert_rel(dB(f.GM), 27.41, 1e-3);
}

#[test]
fn factored_plant_gives_the_margins_of_tables_7_2_and_7_3() {
    let f = continuous(Controller::eq7_29(), PlantForm::Factored).figures.frequency;
    assert_rel(f.omega_c.unwrap(), 181.0, 0.01);
    assert_rel(dB(f.GM), 7.8, 0.01);
    assert_rel(f.PM_deg, 27.5, 0.01);
    assert_rel(dB(f.T_p), 6.86, 0.01);
    assert_rel(dB(f.S_p), 8.54, 0.01);
    let f = continuous(Controller::eq7_30(), PlantForm::Factored).figures.frequency;
    assert_rel(f.omega_c.unwrap(), 15.6, 0.01);
    assert_rel(dB(f.GM), 31.9, 0.01);
    assert_rel(f.PM_deg, 83.9, 0.01);
    assert_rel(dB(f.S_p), 0.71, 0.01);
    assert_rel(dB(f.T_p), 0.0018, 0.01);
    // ... while the circuit form of eq. 7.18 does not (S_p 0.585 dB, 181 → 241 rad/s).
    let c = continuous(Controller::eq7_29(), PlantForm::Circuit).figures.frequency;
    assert_rel(c.omega_c.unwrap(), 240.74, 1e-3);
}

#[test]
fn ramp_error_follows_the_final_value_theorem() {
    // Type 1: e_ss = R0 / K_v = R0 K_w / K (eq. 7.22), 1 rad/s at K = K_cw.
    let c = Controller { K: 30.0, ..Controller::eq7_30() };
    let e_ss = 250.0 * 0.095 / 30.0;
    for a in [continuous(c.clone(), PlantForm::Circuit), sampled(c, 0.05)] {
        assert_rel(a.figures.ramp_error_ss, e_ss, 1e-9);
    }
    assert_rel(
        continuous(Controller::eq7_29(), PlantForm::Circuit).figures.ramp_error_ss,
        1.0,
        1e-9,
    );
    // Eq. 7.29 sampled at 50 ms is unstable (a pole outside the unit
    // circle): no steady state.
    let l = SampledLoop::tustin(Plant::default(), Controller::eq7_29(), 0.05).unwrap();
    assert!(l.poles().iter().any(|p| p.norm() > 1.0));
    let f = sampled(Controller::eq7_29(), 0.05).figures;
    assert!(f.decay_rate < 0.0 && f.ramp_error_ss == f64::INFINITY);
    // The long ramp response gets there: eq. 7.30's slowest poles sit next
    // to the lag zeros, and the tail runs ten time constants of the slowest.
    let l = ContinuousLoop::new(Plant::default(), Controller::eq7_30()).unwrap();
    let mut slow: Vec<f64> = l.poles().iter().filter(|p| p.re > -1.0).map(|p| -p.re).collect();
    slow.sort_by(f64::total_cmp);
    assert_rel(slow[0], 4e-4, 1e-5);
    assert_rel(slow[1], 4e-3, 1e-3);
    let a = continuous(Controller::eq7_30(), PlantForm::Circuit);
    assert!(a.ramp.t_end() > 2.5e4, "{}", a.ramp.t_end());
    assert_rel(a.ramp.final_error(), 1.0, 1e-3);
    // After 1 s the lags have not yet recovered it (fig. 7.7): about R0/ω_c.
    let e1 = a.figures.ramp_error_1s.unwrap();
    assert_rel(e1, 15.954, 1e-4);
}

/// The sampled step response by another route: the controller as the drive
/// runs it (`DiscreteController`) and the motor circuit of eq. 7.17
/// (`Motor`, exact RL steps) with `J_t φ'' = K_m i` on fine sub-steps. The
/// speed at each sample instant.
fn drive_simulation(controller: &Controller, Ts: f64, samples: usize) -> Vec<f64> {
    let trace = drive_trace(controller, Ts, samples, DRIVE_SUBSTEPS);
    trace.iter().step_by(DRIVE_KEEP).take(samples).map(|p| p.1).collect()
}

/// Sub-steps of a sample in [`drive_trace`], and the points kept of them.
const DRIVE_SUBSTEPS: usize = 20_000;
const DRIVE_KEEP: usize = 1000;

/// The speed `(t, φ')` of [`drive_simulation`] at [`DRIVE_KEEP`] points per
/// sample of `sub` sub-steps (a multiple of it), from `t = 0` to `samples
/// Ts`.
fn drive_trace(controller: &Controller, Ts: f64, samples: usize, sub: usize) -> Vec<(f64, f64)> {
    let mut c = DiscreteController::new(controller, Discretisation::Tustin, Ts, 0.0).unwrap();
    let p = MotorParameters::default();
    let mut motor = Motor::new(p);
    let mut omega = 0.0;
    let h = Ts / sub as f64;
    let mut y = Vec::new();
    for k in 0..samples {
        let V_a = c.sample(1.0 - omega, 0.0);
        for j in 0..sub {
            if j % (sub / DRIVE_KEEP) == 0 {
                y.push(((k * sub + j) as f64 * h, omega));
            }
            // Midpoint in the speed: the current step holds it.
            let i0 = motor.i_a();
            motor.step(V_a, omega + h / 2.0 * p.K_m * i0 / J_T, h);
            omega += h * p.K_m * (i0 + motor.i_a()) / 2.0 / J_T;
        }
    }
    y.push((samples as f64 * Ts, omega));
    y
}

#[test]
fn sampled_step_response_matches_the_drive_and_motor_simulation() {
    let c = Controller::eq7_30();
    let a = sampled(c.clone(), 0.05);
    let expected = drive_simulation(&c, 0.05, 12);
    for (p, y) in a.step.sample_points().zip(expected) {
        assert_close(p.y, y, 1e-4);
    }
}

#[test]
fn eq_7_30_sampled_at_50_ms_loses_its_margins() {
    let c = Controller::eq7_30();
    let a = sampled(c.clone(), 0.05);
    let f = a.figures;
    // The held motor is nearly a one-sample delay: PM 86° → 47°, 27 % overshoot.
    assert_rel(f.frequency.PM_deg, 47.31, 1e-3);
    assert_rel(dB(f.frequency.GM), 8.163, 1e-3);
    assert_rel(f.frequency.omega_pc.unwrap(), PI / (2.0 * 0.05), 1e-3);
    assert_rel(f.step.overshoot_pct, 27.07, 1e-3);
    assert_rel(f.overshoot_samples_pct.unwrap(), 25.01, 1e-3);
    // The margins at the reported frequencies, from the sampled controller's
    // own frequency response and the held plant's.
    let l = SampledLoop::tustin(Plant::default(), c, 0.05).unwrap();
    let at = |w: f64| {
        let z = Complex::new(0.0, w * 0.05).exp();
        let plant = state_space::zoh(&Plant::default().state_space().unwrap(), 0.05).unwrap();
        l.controller_d().response(w) * state_space::response(&plant, z)
    };
    assert_close(at(f.frequency.omega_c.unwrap()).norm(), 1.0, 1e-9);
    assert_rel(1.0 / at(f.frequency.omega_pc.unwrap()).norm(), f.frequency.GM, 1e-9);
}

#[test]
fn sampled_sensitivity_obeys_bode_s_integral() {
    // ∫₀^π ln|S(e^{jθ})| dθ = 0 for a stable loop with a strictly proper
    // L(z) and no unstable open-loop pole (the synthesis module's argument),
    // here on the sampled loop's own frequency response; midpoint rule,
    // ln θ integrable at 0.
    let Ts = 0.05;
    let l = SampledLoop::tustin(Plant::default(), Controller::eq7_30(), Ts).unwrap();
    let n = 400_000;
    let integral: f64 = (0..n)
        .map(|i| {
            let theta = PI * (i as f64 + 0.5) / n as f64;
            -(1.0 + l.loop_response(theta / Ts)).norm().ln() * PI / n as f64
        })
        .sum();
    assert_close(integral, 0.0, 1e-4);
}

#[test]
fn sampled_loop_tends_to_the_continuous_one() {
    // As Ts → 0 the sampled figures approach the continuous ones.
    let c = Controller::eq7_30();
    let fc = continuous(c.clone(), PlantForm::Circuit).figures;
    let fs = sampled(c, 1e-4).figures;
    assert_rel(fs.frequency.omega_c.unwrap(), fc.frequency.omega_c.unwrap(), 1e-3);
    assert_rel(fs.step.t_s.unwrap(), fc.step.t_s.unwrap(), 2e-3);
    assert_rel(fs.step.overshoot_pct, fc.step.overshoot_pct, 1e-2);
}

#[test]
fn figures_do_not_depend_on_the_grid() {
    // A longer fine phase changes the continuous grid step (1000 steps at
    // least) and the sampled loop's number of samples; the figures are exact
    // and must not move.
    let c = Controller::eq7_30();
    let l = ContinuousLoop::new(Plant::default(), c.clone()).unwrap();
    let s = SampledLoop::tustin(Plant::default(), c, 0.05).unwrap();
    let responses: [Box<dyn Fn(f64) -> Response>; 2] = [
        Box::new(|t| l.response(Reference::Step, t).unwrap()),
        Box::new(|t| s.response(Reference::Step, t).unwrap()),
    ];
    for response in responses {
        let (a, b) = (response(2.0).step_figures(0.02), response(3.3).step_figures(0.02));
        assert_close(a.overshoot_pct, b.overshoot_pct, 1e-9);
        assert_close(a.t_100.unwrap(), b.t_100.unwrap(), 1e-10);
        assert_close(a.t_s.unwrap(), b.t_s.unwrap(), 1e-10);
    }
}

#[test]
fn ten_to_ninety_reading_passes_eq_7_30_in_continuous_time() {
    let spec = Specification { rise: RiseTime::TenToNinety, ..Default::default() };
    let r = LoopReport::new(Plant::default(), Controller::eq7_30(), spec).unwrap();
    let bounded: Vec<&str> = r
        .continuous_checks()
        .iter()
        .filter(|c| c.name.starts_with("rise") && c.bound.is_some())
        .map(|c| c.name)
        .collect();
    assert_eq!(bounded, ["rise time 10-90 %"]);
    assert!(r.continuous_checks().iter().all(|c| c.passes() != Some(false)));
}

#[test]
fn report_table_puts_both_loops_against_the_requirements() {
    let r =
        LoopReport::new(Plant::default(), Controller::eq7_30(), Specification::default()).unwrap();
    let table = r.table();
    assert_eq!(table.lines().filter(|l| l.starts_with("| ")).count(), 14, "{table}");
    // The thesis's controller misses the 0-100 % rise time (0.511 s > 0.2 s)
    // even in continuous time; sampled at 50 ms it misses much more.
    let failed = |checks: Vec<report::Check>| -> Vec<&str> {
        checks.iter().filter(|c| c.passes() == Some(false)).map(|c| c.name).collect()
    };
    assert_eq!(failed(r.continuous_checks()), ["rise time 0-100 %"]);
    assert_eq!(
        r.sampled_failures(),
        ["overshoot", "gain margin", "phase margin", "S peak", "T peak"]
    );
    assert!(table.contains("| rise time 0-100 % | <= 0.2000 s | 0.5110 s | FAIL |"), "{table}");
    let [s_locus, t_locus] = r.loci(72).unwrap();
    let l = |p: &nichols::NicholsPoint| {
        Complex::from_polar(10f64.powf(p.magnitude_dB / 20.0), p.phase_deg.to_radians())
    };
    assert_rel((1.0 / (1.0 + l(&s_locus[5]))).norm(), r.requirements.S_p, 1e-12);
    assert_rel((l(&t_locus[5]) / (1.0 + l(&t_locus[5]))).norm(), r.requirements.T_p, 1e-12);
}

#[test]
fn bad_inputs_name_the_parameter() {
    let mut c = Controller::eq7_30();
    c.lags[0].p = -1.0;
    let err = ContinuousLoop::new(Plant::default(), c.clone()).unwrap_err();
    assert!(err.starts_with("p1 "), "{err}");
    let err = SampledLoop::tustin(Plant::default(), Controller::eq7_30(), 0.0).unwrap_err();
    assert!(err.starts_with("Ts "), "{err}");
    let spec = Specification { t_s: -1.0, ..Default::default() };
    let err = LoopReport::new(Plant::default(), Controller::eq7_30(), spec).unwrap_err();
    assert!(err.starts_with("t_s "), "{err}");
    let step = continuous(Controller::eq7_29(), PlantForm::Circuit).step;
    assert!(step.value_at(1e9).unwrap_err().starts_with("t "));
    let l = ContinuousLoop::new(Plant::default(), Controller::eq7_29()).unwrap();
    assert!(l.response(Reference::Step, 0.0).unwrap_err().starts_with("t_fine "));
}
