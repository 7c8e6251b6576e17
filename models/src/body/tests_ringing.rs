//! The castor load rings after a torque step: the chassis pitching on the
//! castor's compliant contact is one damped contact (eq. 3.1 with table
//! 3.11's `k`, `e`, `c_max`, `d`), and the body's response is that
//! contact's closed-form one, not an artefact of the integration.
//!
//! # The closed form
//!
//! Linearised about its static load `F_0`, the castor's contact is a
//! spring `k_eq = e F_0/δ_0` (`δ_0` the static penetration) with the full
//! damper `c_max` (`δ_0` is about five times the ramp `d`). The chassis
//! pitches about the driving wheels' axle, whose contacts are ten times
//! stiffer, so the castor at `x_c` ahead of it carries the mass `m_eff =
//! J_A / x_c²`, `J_A` the chassis's pitch inertia about the axle:
//!
//! ```text
//! ω_n = √(k_eq / m_eff),   ζ = c_max / (2 √(k_eq m_eff)),   ω_d = ω_n √(1 − ζ²)
//! F(t) − F_∞ ∝ e^(−ζ ω_n t) cos(ω_d t + φ)
//! ```
//!
//! For the design robot that is 5.0 Hz at ζ = 0.23 (the body rings at 4.9
//! Hz, ζ = 0.22): the load swings past its new level by half the step, and
//! the swing decays by e in 0.14 s, to 10 % in 0.3 s.
//!
//! # What the test neglects
//!
//! The pitch moves the mass centre (57 mm above the axle) fore and aft,
//! which the wheels' rolling resists; the wheels' own contacts give a
//! little. Both shift the pitch mode by a few per cent, inside the bounds.

use super::chassis::Chassis;
use super::tests::{design_body, H};
use super::*;
use crate::robot::Robot;

/// The body's front castor load every `H` for `t_end` \[s\] after a torque
/// step of `tau` \[N·m\] on both wheels at rest.
fn castor_load_after_a_step(params: BodyParameters, tau: f64, t_end: f64) -> Vec<f64> {
    let mut body = design_body(params);
    let steps = (t_end / H).round() as usize;
    (0..steps)
        .map(|_| {
            body.step(BodyInputs { tau_L: tau, tau_R: tau, mu_scale: 1.0 }, H).unwrap();
            body.Fz_front()
        })
        .collect()
}

/// Times \[s\] and values of the local extrema of `trace` (sampled every
/// `H`, starting at `H`), by a parabola through each extreme sample and
/// its neighbours.
fn extrema(trace: &[f64]) -> Vec<(f64, f64)> {
    (1..trace.len() - 1)
        .filter(|&k| (trace[k] - trace[k - 1]) * (trace[k + 1] - trace[k]) < 0.0)
        .map(|k| {
            let (a, b, c) = (trace[k - 1], trace[k], trace[k + 1]);
            let curvature = a - 2.0 * b + c;
            let shift = 0.5 * (a - c) / curvature;
            ((k as f64 + 1.0 + shift) * H, b - 0.25 * (a - c) * shift)
        })
        .collect()
}

/// The closed form of the module doc: `(ω_d [rad/s], ζ)` for the design
/// robot's front castor at load `F_0` \[N\].
fn one_damped_contact(F_0: f64) -> (f64, f64) {
    let robot = Robot::design();
    let params = BodyParameters::default();
    let castors = castor::CastorGeometry::new(&robot, params.castor_layout, params.castor_y);
    let chassis =
        Chassis::from_parts(&Chassis::parts(&robot, &castors, params.upper_volume_height)).unwrap();
    let c_G = chassis.centre;
    let J_A = chassis.inertia[(1, 1)] + chassis.mass * (c_G.x * c_G.x + c_G.z * c_G.z);
    let x_c = castors.wheel(0, 0.0).0.x;
    let contact = robot.castor_contact;
    let delta_0 = contact.static_penetration(F_0);
    assert!(delta_0 > contact.d, "the damper is at c_max");
    let k_eq = contact.e * F_0 / delta_0;
    let m_eff = J_A / (x_c * x_c);
    let omega_n = (k_eq / m_eff).sqrt();
    let zeta = contact.c_max / (2.0 * (k_eq * m_eff).sqrt());
    (omega_n * (1.0 - zeta * zeta).sqrt(), zeta)
}

#[test]
#[allow(non_snake_case)]
fn the_castor_load_rings_as_one_damped_contact() {
    // A step small enough to keep the contact linear.
    let tau = 0.5;
    let trace = castor_load_after_a_step(BodyParameters::default(), tau, 0.6);
    let peaks = extrema(&trace);
    assert!(peaks.len() >= 5, "{peaks:?}");
    // Half periods between successive extrema, and the decay of the swing
    // from one extreme to the next over half a period: the ratio of
    // successive swings is e^(−δ/2), δ the logarithmic decrement.
    let half_period = (peaks[3].0 - peaks[0].0) / 3.0;
    let omega_d = std::f64::consts::PI / half_period;
    let swings: Vec<f64> = peaks.windows(2).map(|p| (p[1].1 - p[0].1).abs()).collect();
    let ratio = swings[2] / swings[0];
    let decrement = -ratio.ln();
    let zeta = decrement / (4.0 * std::f64::consts::PI.powi(2) + decrement * decrement).sqrt();
    let settled = 0.5 * (peaks[3].1 + peaks[4].1);

    let (omega_d_closed, zeta_closed) = one_damped_contact(settled);
    println!(
        "castor load after a {tau} N·m step: settles at {settled:.2} N, extrema {peaks:.3?}; \
         ringing at {:.2} Hz, ζ = {zeta:.3}; one damped contact: {:.2} Hz, ζ = {zeta_closed:.3}",
        omega_d / std::f64::consts::TAU,
        omega_d_closed / std::f64::consts::TAU
    );
    assert!((omega_d / omega_d_closed - 1.0).abs() < 0.1, "{omega_d} vs {omega_d_closed}");
    assert!((zeta / zeta_closed - 1.0).abs() < 0.15, "{zeta} vs {zeta_closed}");
    // Under-damped, as eq. 3.1 with table 3.11's c_max makes it: it rings.
    assert!(zeta_closed > 0.15 && zeta_closed < 0.35, "{zeta_closed}");

    // Not the integrator's: a hundred times tighter tolerances give the same
    // trace to a hundredth of the swing.
    let tight = BodyParameters { rtol: 1e-8, atol: 1e-10, ..BodyParameters::default() };
    let again = castor_load_after_a_step(tight, tau, 0.6);
    let swing = swings[0];
    let moved = trace.iter().zip(&again).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(moved < 0.01 * swing, "{moved} N against a swing of {swing} N");
}
