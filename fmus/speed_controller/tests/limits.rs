//! The voltage limit through the packaged FMU: `V_a` is clamped to
//! `±V_max` after the feedforward is added, `saturated` says so, and after a
//! long saturation the output leaves the limit on the first sample after the
//! error changes sign (anti-windup).
#![allow(non_snake_case)]
mod common;

use common::{fmu, get, running, set_inputs, vr};
use fmi2::import::{Fmu, Instance};

const TS: f64 = 0.05;

fn saturated(fmu: &Fmu, inst: &mut Instance) -> bool {
    let mut b = [false];
    inst.get_boolean(&[vr(fmu, "saturated")], &mut b).unwrap();
    b[0]
}

/// Runs `n` samples at one step per sample from sample `k0`, returning `V_a`
/// of each.
fn samples(fmu: &Fmu, inst: &mut Instance, k0: usize, n: usize) -> Vec<f64> {
    (k0..k0 + n)
        .map(|k| {
            let v = get(fmu, inst, "V_a");
            inst.do_step(k as f64 * TS, TS).unwrap();
            v
        })
        .collect()
}

#[test]
fn the_limit_applies_after_the_feedforward_and_is_flagged() {
    let fmu = fmu();
    let mut inst = running(&fmu, "limit", &[("supply.V_max", 12.0)]);
    // The feedforward alone exceeds the limit.
    set_inputs(&fmu, &mut inst, 0.0, 0.0, 20.0);
    assert_eq!(get(&fmu, &mut inst, "V_a"), 12.0);
    assert!(saturated(&fmu, &mut inst));
    set_inputs(&fmu, &mut inst, 0.0, 0.0, -20.0);
    assert_eq!(get(&fmu, &mut inst, "V_a"), -12.0);
    // Within the limit the feedforward is added as it is: V_a[0] = b0 e + u_ff.
    set_inputs(&fmu, &mut inst, 0.0, 0.0, 5.0);
    assert_eq!(get(&fmu, &mut inst, "V_a"), 5.0);
    assert!(!saturated(&fmu, &mut inst));

    // A large error drives V_a to the limit and holds it there.
    set_inputs(&fmu, &mut inst, 300.0, 0.0, 0.0);
    let v = samples(&fmu, &mut inst, 0, 100);
    assert!(v[0] < 12.0 && v[99] == 12.0, "{} {}", v[0], v[99]);
    assert!(saturated(&fmu, &mut inst));
}

#[test]
fn after_a_long_saturation_the_output_leaves_the_limit_at_once() {
    let fmu = fmu();
    let V_max = 12.0;
    let mut inst = running(&fmu, "windup", &[("supply.V_max", V_max)]);
    // 20 s at the limit: unprotected, the integrator would reach ~1500 V.
    set_inputs(&fmu, &mut inst, 100.0, 0.0, 0.0);
    let pushed = samples(&fmu, &mut inst, 0, 400);
    assert!(pushed[300..].iter().all(|&v| v == V_max));
    // The motor overshoots: the error turns negative.
    set_inputs(&fmu, &mut inst, 100.0, 105.0, 0.0);
    let after = samples(&fmu, &mut inst, 400, 3);
    assert!(after[0] < V_max && after[1] < after[0] && after[2] < after[1], "{after:?}");
    assert!(!saturated(&fmu, &mut inst));
}

#[test]
fn without_a_limit_the_integrator_winds_as_the_linear_controller() {
    let fmu = fmu();
    let mut inst = running(&fmu, "free", &[("supply.V_max", 0.0)]);
    set_inputs(&fmu, &mut inst, 100.0, 0.0, 0.0);
    let v = samples(&fmu, &mut inst, 0, 400);
    // At 1 s, far above the lags' corners and far below 1/p, the slope is
    // K (p1/z1)(p2/z2) e Ts = 23.75/16 · 100 · 0.05 V per sample (lag 1 has
    // moved by p1 t = 0.1 %).
    let slope = v[21] - v[20];
    let expected = 23.75 / 16.0 * 100.0 * TS;
    assert!((slope / expected - 1.0).abs() < 0.005, "{slope} vs {expected}");
    assert!(v[399] > 48.0 && !saturated(&fmu, &mut inst));
}
