use nalgebra::DMatrix;

use super::*;
use crate::loop_design::analysis::Loop;
use crate::loop_design::plant::Plant;
use crate::loop_design::report::LoopReport;
use crate::loop_design::requirements::Specification;
use crate::loop_design::response::StepFigures;
use crate::loop_design::sampled::SampledLoop;
use crate::loop_design::state_space::zoh;
use crate::speed_controller::{Controller, DiscreteController, Discretisation};
use crate::testing::{assert_close, assert_rel};

/// The gearbox of systems/closed_loop.toml.
fn gearbox() -> GearboxParameters {
    let mut g = GearboxParameters::default();
    g.friction.omega_t = 0.3;
    g
}

fn body() -> Linearisation {
    let params = BodyParameters { castor_friction: true, ..BodyParameters::default() };
    Body::cruising(&Robot::design(), params, 1.0).unwrap().linearise().unwrap()
}

/// The sampled step figures of eq. 7.30 at Ts = 50 ms on `plant`.
fn sampled_step(plant: impl PlantModel) -> StepFigures {
    let report = LoopReport::new(plant, Controller::eq7_30(), Specification::default()).unwrap();
    report.sampled.figures.step
}

/// `lin` with the coordinates `frozen` held at the cruise (their rows and
/// columns removed).
fn freeze(lin: &Linearisation, frozen: &[usize]) -> Linearisation {
    let keep: Vec<usize> = (0..lin.A.nrows()).filter(|i| !frozen.contains(i)).collect();
    let m = keep.len();
    let at = |i: usize| keep.iter().position(|&k| k == i).unwrap();
    Linearisation {
        cruise: lin.cruise,
        A: DMatrix::from_fn(m, m, |i, j| lin.A[(keep[i], keep[j])]),
        B: DMatrix::from_fn(m, 2, |i, j| lin.B[(keep[i], j)]),
        names: keep.iter().map(|&i| lin.names[i].clone()).collect(),
        spin: lin.spin.map(at),
    }
}

#[test]
fn static_gain_is_eq_7_18_s_lowered_by_the_friction_slope() {
    let p = RobotPlant::closed_loop_cruise().unwrap();
    let m = MotorParameters::default();
    assert_rel(p.omega_m0, 250.0, 1e-4);
    assert_rel(p.f_v, 0.0042, 1e-9);
    // 10.309 rad/(V·s) against eq. 7.18's 1/K_w = 10.526.
    assert_rel(p.K_pw(), 1.0 / (m.K_w + m.R_a * 0.0042 / m.K_m), 1e-3);
    assert_rel(p.response(0.0).re, p.K_pw(), 1e-9);
    // Without the friction slope it is eq. 7.18's 1/K_w.
    let mut g = gearbox();
    g.friction.f_visc = 0.0;
    let frictionless = RobotPlant::from_body(&body(), &m, &g).unwrap();
    assert_rel(frictionless.K_pw(), 1.0 / m.K_w, 1e-3);
}

#[test]
fn every_pole_is_stable_and_the_slowest_pair_is_the_pitch() {
    let lin = body();
    let p = RobotPlant::from_body(&lin, &MotorParameters::default(), &gearbox()).unwrap();
    let worst = p.poles().iter().map(|l| l.re).fold(f64::NEG_INFINITY, f64::max);
    assert!(worst < 0.0, "slowest pole {worst} 1/s");
    // Of the body's coordinates, its eigenvector is mostly the chassis's
    // pitch rate ω_y (the currents, in A, come after them).
    let slowest = *p.poles().iter().min_by(|a, b| a.norm().total_cmp(&b.norm())).unwrap();
    let ss = p.state_space().unwrap();
    let n = ss.A.nrows();
    let shifted = ss.A.map(Complex::from) - DMatrix::identity(n, n) * slowest;
    let svd = shifted.svd(false, true);
    let k = svd.singular_values.imin();
    let body = lin.spin[1] + 1;
    let mode = svd.v_t.unwrap().row(k).columns(0, body).transpose().map(|c| c.norm());
    let omega_y = lin.names.iter().position(|s| s == "body angular velocity y [rad/s]").unwrap();
    assert_eq!(mode.imax(), omega_y, "slowest pole {slowest}: mode {}", mode.transpose());
}

#[test]
fn the_sampled_step_is_the_loop_simulated_sample_by_sample() {
    // An independent run: the drive's own controller (difference equation)
    // on the plant integrated by RK4 at 10 µs (h |λ| <= 0.08), read on
    // that grid over 2 s.
    let p = RobotPlant::closed_loop_cruise().unwrap();
    let analysis = sampled_step(p.clone());
    let ss = p.state_space().unwrap();
    let Ts = 0.05;
    let sub = 5000;
    let h = Ts / sub as f64;
    let mut c =
        DiscreteController::new(&Controller::eq7_30(), Discretisation::Tustin, Ts, 0.0).unwrap();
    let mut x = DVector::zeros(ss.B.len());
    let (mut peak, mut last_out) = (0.0f64, 0.0);
    for k in 0..40 {
        let V_a = c.sample(1.0 - (&ss.C * &x)[0], 0.0);
        let f = |x: &DVector<f64>| &ss.A * x + &ss.B * V_a;
        for j in 1..=sub {
            let k1 = f(&x);
            let k2 = f(&(&x + &k1 * (h / 2.0)));
            let k3 = f(&(&x + &k2 * (h / 2.0)));
            let k4 = f(&(&x + &k3 * h));
            x += (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (h / 6.0);
            let y = (&ss.C * &x)[0];
            peak = peak.max(y);
            if (y - 1.0).abs() > 0.02 {
                last_out = (k * sub + j) as f64 * h;
            }
        }
    }
    let overshoot = 100.0 * (peak - 1.0);
    println!(
        "robot plant, sampled: overshoot {:.3} % (simulated {overshoot:.3} %), settling {:.4} s (simulated {last_out:.4} s)",
        analysis.overshoot_pct,
        analysis.t_s.unwrap()
    );
    assert_rel(overshoot, analysis.overshoot_pct, 1e-3);
    assert_close(last_out, analysis.t_s.unwrap(), 2.0 * h);
}

#[test]
fn freezing_the_pitch_gives_back_the_rigid_drive_s_settling() {
    let (m, g) = (MotorParameters::default(), gearbox());
    let rigid = sampled_step(Plant::default()).t_s.unwrap();
    let settling = |coaxial: bool| {
        let mut robot = Robot::design();
        robot.transmission.coaxial_drive = coaxial;
        let params = BodyParameters { castor_friction: true, ..BodyParameters::default() };
        let lin = Body::cruising(&robot, params, 1.0).unwrap().linearise().unwrap();
        let free = sampled_step(RobotPlant::from_body(&lin, &m, &g).unwrap()).t_s.unwrap();
        let at = |name: &str| lin.names.iter().position(|s| s == name).unwrap();
        let pitch = [at("pitch [rad]"), at("body angular velocity y [rad/s]")];
        let frozen = sampled_step(RobotPlant::from_body(&freeze(&lin, &pitch), &m, &g).unwrap());
        (free, frozen.t_s.unwrap())
    };
    let (angular, angular_frozen) = settling(false);
    let (coaxial, coaxial_frozen) = settling(true);
    println!(
        "settling: eq. 7.18 {rigid:.4} s, robot {angular:.4} s (coaxial {coaxial:.4} s), pitch frozen {angular_frozen:.4} s ({coaxial_frozen:.4} s)"
    );
    // The pitch mode lengthens the settling; frozen, it is eq. 7.18's again.
    assert!(angular > 1.2 * rigid, "{angular} s against {rigid} s");
    assert_rel(angular_frozen, rigid, 0.01);
    assert_rel(coaxial_frozen, rigid, 0.01);
    // The coaxial drive's reaction about the axle (J_tot θ'' against the
    // angular drive's I_wyy θ'') excites the pitch mode more.
    assert!(coaxial > angular + 0.02, "coaxial {coaxial} s, angular {angular} s");
}

#[test]
fn the_sampled_loop_function_is_the_held_plant_s() {
    // SampledLoop reads G_w(z) from its polynomials; here the linear solve
    // of the held model, at frequencies from the pitch mode to Nyquist.
    let p = RobotPlant::closed_loop_cruise().unwrap();
    let l = SampledLoop::tustin(p.clone(), Controller::eq7_30(), 0.05).unwrap();
    let held = zoh(&p.state_space().unwrap(), 0.05).unwrap();
    for w in [0.5, 15.0, 25.7, 60.0] {
        let z = Complex::new(0.0, w * 0.05).exp();
        let expected = l.controller_d().response(w) * state_space::response(&held, z);
        assert_rel((l.loop_response(w) - expected).norm() + expected.norm(), expected.norm(), 1e-6);
    }
}

#[test]
fn a_cruise_in_the_gearbox_s_stiction_zone_is_refused() {
    let mut g = gearbox();
    g.friction.omega_t = 300.0;
    let err = RobotPlant::from_body(&body(), &MotorParameters::default(), &g).unwrap_err();
    assert!(err.contains("stiction zone") && err.contains("omega_t = 300"), "{err}");
    g.n = -25.0;
    let err = RobotPlant::from_body(&body(), &MotorParameters::default(), &g).unwrap_err();
    assert!(err.starts_with("n must be"), "{err}");
}
