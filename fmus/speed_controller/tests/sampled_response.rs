//! The unit's sampled response through the packaged FMU equals the Tustin
//! difference equation of eq. 7.30, written here by hand from its
//! first-order factors, to 1e-12, whatever the communication step:
//! `h = Ts` and `h = Ts/50` give the same samples, `h = 2 Ts` is refused.
mod common;

use common::{fmu, get, running, set_inputs, vr};
use fmi2::import::{Fmu, Instance};

const TS: f64 = 0.05;
const K: f64 = 23.75;

/// The inputs as functions of time: a unit step of the reference, a
/// measured speed that moves, a feedforward that moves. Each is set at
/// every communication point, so the unit must sample them at t_k.
fn omega_ref(_t: f64) -> f64 {
    1.0
}
fn omega_meas(t: f64) -> f64 {
    0.5 * (3.0 * t).sin()
}
fn u_ff(t: f64) -> f64 {
    2.0 * t.cos()
}

/// Tustin of one factor, `s = (2/Ts)(1 − q)/(1 + q)` with `q = z⁻¹`, as the
/// section `(b0 + b1 q)/(1 + a1 q)`:
/// a lag `(1 + s/z)/(1 + s/p)` gives `((1 + c/z) + (1 − c/z) q)/((1 + c/p) +
/// (1 − c/p) q)` with `c = 2/Ts`; the integrator `K/s` gives `K Ts/2 (1 +
/// q)/(1 − q)`.
fn sections() -> [(f64, f64, f64); 3] {
    let c = 2.0 / TS;
    let lag = |z: f64, p: f64| {
        let d0 = 1.0 + c / p;
        ((1.0 + c / z) / d0, (1.0 - c / z) / d0, (1.0 - c / p) / d0)
    };
    [lag(0.004, 0.001), lag(0.0004, 0.0001), (K * TS / 2.0, K * TS / 2.0, -1.0)]
}

/// The sections in cascade on the error sequence `e`, from rest.
fn cascade(mut signal: Vec<f64>) -> Vec<f64> {
    for (b0, b1, a1) in sections() {
        let (mut x_prev, mut y_prev) = (0.0, 0.0);
        for v in signal.iter_mut() {
            let y = b0 * *v + b1 * x_prev - a1 * y_prev;
            (x_prev, y_prev) = (*v, y);
            *v = y;
        }
    }
    signal
}

/// `V_a[k]` for `k < n`: the cascade on `e[k]`, plus `u_ff[k]`.
fn expected(n: usize) -> Vec<f64> {
    let t = |k: usize| k as f64 * TS;
    let u = cascade((0..n).map(|k| omega_ref(t(k)) - omega_meas(t(k))).collect());
    u.iter().enumerate().map(|(k, u)| u + u_ff(t(k))).collect()
}

/// An instance of the defaults (eq. 7.30, Tustin, Ts = 0.05 s) with the
/// inputs of t = 0 set before initialization ends.
fn start(fmu: &Fmu, name: &str) -> Instance {
    let mut inst = common::initializing(fmu, name, &[]);
    set_inputs(fmu, &mut inst, omega_ref(0.0), omega_meas(0.0), u_ff(0.0));
    inst.exit_initialization_mode().unwrap();
    inst
}

/// Steps over 10 s with communication step `h`: at every point the inputs
/// are set and `V_a` read, then the unit stepped. Returns the largest
/// deviation from the held sample `V_a[⌊t/Ts⌋]` relative to `max(1, |V_a|)`.
fn deviation(h: f64) -> f64 {
    let fmu = fmu();
    let mut inst = start(&fmu, "response");
    let per_sample = (TS / h).round() as usize;
    let n = 200;
    let want = expected(n);
    let mut worst: f64 = 0.0;
    for i in 0..n * per_sample {
        let t = i as f64 * h;
        set_inputs(&fmu, &mut inst, omega_ref(t), omega_meas(t), u_ff(t));
        let v = get(&fmu, &mut inst, "V_a");
        let w = want[i / per_sample];
        worst = worst.max((v - w).abs() / w.abs().max(1.0));
        inst.do_step(t, h).unwrap();
    }
    // The values reach ~17 V: a real range for the relative check.
    assert!(want[n - 1] > 10.0, "{}", want[n - 1]);
    worst
}

#[test]
fn one_step_per_sample_gives_the_tustin_difference_equation() {
    let worst = deviation(TS);
    assert!(worst < 1e-12, "relative deviation {worst:e}");
}

#[test]
fn fifty_steps_per_sample_give_the_same_samples_held() {
    let worst = deviation(TS / 50.0);
    assert!(worst < 1e-12, "relative deviation {worst:e}");
}

#[test]
fn a_step_over_two_samples_is_refused_with_its_reason() {
    let fmu = fmu();
    let mut inst = start(&fmu, "two-samples");
    let err = inst.do_step(0.0, 2.0 * TS).unwrap_err();
    let reason = err.messages.join("; ");
    assert!(
        reason.contains("t_c = 0 s")
            && reason.contains("h = 0.1 s")
            && reason.contains("Ts = 0.05 s")
            && reason.contains("passes the sample at t = 0.05 s"),
        "{reason}"
    );

    // Starting between samples, a step may end on the next sample, not past it.
    let mut inst = start(&fmu, "between");
    inst.do_step(0.0, 0.02).unwrap();
    inst.do_step(0.02, 0.03).unwrap();
    inst.do_step(0.05, 0.01).unwrap();
    let err = inst.do_step(0.06, 0.05).unwrap_err();
    assert!(err.messages.join("").contains("passes the sample at t = 0.1 s"), "{err}");
}

#[test]
fn the_first_sample_is_readable_right_after_initialization() {
    let fmu = fmu();
    let mut inst = start(&fmu, "first");
    let first = expected(1)[0];
    assert_eq!(get(&fmu, &mut inst, "V_a"), first);
    assert_eq!(get(&fmu, &mut inst, "error"), omega_ref(0.0) - omega_meas(0.0));
    // Tustin feeds e[0] straight through: b0 = K Ts/2 Π (1 + c/z)/(1 + c/p).
    let c = 2.0 / TS;
    let b0 = K * TS / 2.0 * (1.0 + c / 0.004) / (1.0 + c / 0.001) * (1.0 + c / 0.0004)
        / (1.0 + c / 0.0001);
    assert!((first - (b0 * 1.0 + 2.0)).abs() < 1e-15, "{first}");
}

#[test]
fn between_samples_the_output_ignores_the_inputs() {
    let fmu = fmu();
    let mut inst = running(&fmu, "held", &[]);
    set_inputs(&fmu, &mut inst, 10.0, 0.0, 0.0);
    inst.do_step(0.0, 0.01).unwrap();
    let held = get(&fmu, &mut inst, "V_a");
    set_inputs(&fmu, &mut inst, -50.0, 3.0, 7.0);
    assert_eq!(get(&fmu, &mut inst, "V_a"), held);
    assert_eq!(get(&fmu, &mut inst, "error"), 10.0);
    // On the next sample instant the output previews the new inputs.
    inst.do_step(0.01, 0.04).unwrap();
    let want = cascade(vec![10.0, -53.0])[1] + 7.0;
    assert!((get(&fmu, &mut inst, "V_a") - want).abs() < 1e-14, "{want}");
    let vrs = [vr(&fmu, "saturated")];
    let mut saturated = [true];
    inst.get_boolean(&vrs, &mut saturated).unwrap();
    assert!(!saturated[0]);
}

#[test]
fn a_master_that_drifts_by_ulps_still_meets_every_sample() {
    let fmu = fmu();
    let mut inst = running(&fmu, "drift", &[]);
    set_inputs(&fmu, &mut inst, 1.0, 0.0, 0.0);
    let h = 0.001;
    let mut t = 0.0;
    let mut samples = Vec::new();
    for i in 0..2000 {
        if i % 50 == 0 {
            samples.push(get(&fmu, &mut inst, "V_a"));
        }
        inst.do_step(t, h).unwrap();
        t += h;
    }
    assert_ne!(t, 2.0, "the sum drifts from the exact time");
    let want = cascade(vec![1.0; samples.len()]);
    for (got, want) in samples.iter().zip(&want) {
        assert!((got - want).abs() < 1e-12 * want.abs().max(1.0), "{got} vs {want}");
    }
}
