//! The feedforward of issue 14 in closed loop: systems/closed_loop_ff.toml
//! (InverseDynamics and two Feedforward units giving the controllers the
//! armature voltage of eq. 7.17 in steady state) against
//! systems/closed_loop.toml (feedback alone), both on the ch. 7.4 ramp
//! (straight, 1 m/s2 to 0.5 m/s and back), run through `agvsim`.
mod common;

use std::sync::OnceLock;

use common::{project_system, run, Results, RAMP_7_4};

/// The controllers' sample period Ts [s] (eq. 7.30, ch. 7.3).
const TS: f64 = 0.05;

/// The reference's rise over one sample at the motor on the ramp [rad/s]:
/// `n a Ts / R` with n = 25, a = 1 m/s2, R = 0.1 m (robots/design.toml).
const RISE_PER_SAMPLE: f64 = 25.0 * 1.0 * TS / 0.1;

/// Runs `systems/<file>` on the ramp with the extra `args`.
fn ramp(file: &str, args: &[&str]) -> Results {
    let (_dir, path) = project_system(file, &[("every = 10", "every = 1")]);
    let (out, dir) = run(&path, &[&RAMP_7_4[..], args].concat());
    assert!(out.status.success(), "{file}: {}", common::stderr(&out));
    Results::read(&dir.join("results.csv"))
}

/// Feedback alone, then with the feedforward (run once for all tests).
fn runs() -> &'static (Results, Results) {
    static RUNS: OnceLock<(Results, Results)> = OnceLock::new();
    RUNS.get_or_init(|| (ramp("closed_loop.toml", &[]), ramp("closed_loop_ff.toml", &[])))
}

/// The rows of a ramp, where `traj.v_dot` has the sign `sign`, and of the
/// five samples after it, where the loop answers the ramp's end.
fn ramp_rows(r: &Results, sign: f64) -> std::ops::Range<usize> {
    let (t, v_dot) = (r.column("time"), r.column("traj.v_dot"));
    let on: Vec<usize> = (0..t.len()).filter(|&k| v_dot[k] * sign > 0.0).collect();
    let (first, last) = (on[0], *on.last().unwrap());
    let end = (last..t.len()).find(|&k| t[k] > t[last] + 5.0 * TS).unwrap_or(t.len());
    first..end
}

/// Peak and RMS of `name` over `rows`.
fn peak_rms(r: &Results, name: &str, rows: std::ops::Range<usize>) -> (f64, f64) {
    let x = &r.column(name)[rows];
    let peak = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    (peak, (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt())
}

/// On a ramp the motor-speed reference rises at `n a / R` = 250 rad/s2.
/// Without the feedforward the controller must build the whole armature
/// voltage, the back EMF `K_w omega_m` (11.9 V at 125 rad/s) above all, out
/// of the speed error it samples, and the error grows to about 21 rad/s.
/// With it the voltage is given and the error is what the hold leaves: the
/// controller samples `u_ff` at `t_k` and holds it until `t_(k+1)`, and the
/// motor, whose mechanical time constant `J_t R_a / (K_w K_m)` = 4 ms is
/// short against Ts = 50 ms, settles within the sample to the speed of the
/// held voltage. So at the ramp's corners the sampled error is about the
/// reference's rise over one sample, `n a Ts / R` = 12.5 rad/s (at the
/// first sample of the ramp, and as the overshoot once the integrator,
/// which has learnt to lead the staircase by a sample, meets the ramp's
/// end): no feedforward of the sampled reference held over a sample does
/// better at the corners. In between, the integrator no longer carries
/// the ramp and the error drops toward zero. Hence the bounds: the peak
/// within 0.8 to 1.1 times one sample's rise and at least 1.5 times
/// smaller than without (measured: 11.6 against 21.3 rad/s accelerating,
/// 11.4 against 20.4 decelerating), the RMS over the ramp at least 2 times
/// smaller (measured: 5.1 against 14.0 and 4.9 against 13.8 rad/s).
#[test]
fn the_feedforward_cuts_the_sampled_speed_error_on_both_ramps() {
    let (fb, ff) = runs();
    for (ramp, sign) in [("accelerating", 1.0), ("decelerating", -1.0)] {
        for side in ["L", "R"] {
            let error = format!("ctrl_{side}.error");
            let (fb_peak, fb_rms) = peak_rms(fb, &error, ramp_rows(fb, sign));
            let (ff_peak, ff_rms) = peak_rms(ff, &error, ramp_rows(ff, sign));
            let current = format!("motor_{side}.i_a");
            let (fb_i, _) = peak_rms(fb, &current, ramp_rows(fb, sign));
            let (ff_i, _) = peak_rms(ff, &current, ramp_rows(ff, sign));
            // Between samples too (not asserted): the staircase of the held
            // voltage, with the motor's jump at each sample, keeps this peak
            // where it is without the feedforward (about 21 rad/s).
            let between = |r: &Results| {
                let (reference, speed) = (
                    r.column(&format!("traj.omega_m{side}_ref")),
                    r.column(&format!("gear_{side}.omega_m")),
                );
                ramp_rows(r, sign).map(|k| (reference[k] - speed[k]).abs()).fold(0.0, f64::max)
            };
            println!(
                "{ramp} ramp, omega_m{side}_ref - omega_m at every step: peak {:.2} rad/s alone, {:.2} with",
                between(fb),
                between(ff)
            );
            println!(
                "{ramp} ramp, {error}: feedback alone peak {fb_peak:.2} rms {fb_rms:.2} rad/s, \
                 |i_a| <= {fb_i:.1} A; with the feedforward peak {ff_peak:.2} rms {ff_rms:.2} rad/s, \
                 |i_a| <= {ff_i:.1} A"
            );
            let held = ff_peak / RISE_PER_SAMPLE;
            assert!((0.8..=1.1).contains(&held), "{ramp} {error}: {ff_peak} rad/s");
            assert!(1.5 * ff_peak <= fb_peak, "{ramp} {error}: {ff_peak} against {fb_peak}");
            assert!(2.0 * ff_rms <= fb_rms, "{ramp} {error}: rms {ff_rms} against {fb_rms}");
        }
    }
}

/// Both runs end at rest on the reference: the motors within 0.01 rad/s
/// of 0 and the robot within 1 cm of the nominal end point (4.75 m ahead:
/// two cruises of 4.5 s and two half ramps at 0.5 m/s).
#[test]
fn both_end_on_the_reference() {
    let (fb, ff) = runs();
    for (name, r) in [("feedback alone", fb), ("with the feedforward", ff)] {
        assert!((r.last("traj.x") - 4.75).abs() < 1e-9, "{name}: {}", r.last("traj.x"));
        let end = (r.last("body.x") - r.last("traj.x")).hypot(r.last("body.y") - r.last("traj.y"));
        println!("{name}: end point {:.2} mm from the nominal", 1e3 * end);
        assert!(end < 0.01, "{name}: {end} m");
        for side in ["L", "R"] {
            let speed = r.last(&format!("gear_{side}.omega_m"));
            let error = r.last(&format!("traj.omega_m{side}_ref")) - speed;
            println!("{name}: motor {side} ends {error:.2e} rad/s off its reference");
            assert!(error.abs() < 0.01, "{name} {side}: {error} rad/s");
        }
    }
}

/// With both gains 0 the feedforward system is the feedback one: the same
/// speeds, errors and currents, bit for bit (the inverse dynamics feeds
/// nothing but the Feedforward units).
#[test]
fn with_the_gains_at_0_it_is_the_feedback_loop() {
    let (fb, _) = runs();
    let off = ramp("closed_loop_ff.toml", &["--set", "ff_L.gain=0", "--set", "ff_R.gain=0"]);
    for name in ["ctrl_L.error", "ctrl_R.V_a", "gear_L.omega_m", "motor_R.i_a", "body.x"] {
        assert!(off.column(name) == fb.column(name), "{name} differs");
    }
    assert!(off.column("ff_L.V_ff").iter().all(|&v| v == 0.0));
}

/// The feedforward one sample ahead (`traj.preview = Ts`: InverseDynamics
/// and the Feedforward units read the Trajectory's `*_ahead` outputs). The
/// voltage held over a sample is then the one the reference at the
/// sample's end asks for, and the motor, settled within the sample (4 ms
/// against 50 ms), meets the reference there: the sampled error loses the
/// one sample's rise the hold left (12.5 rad/s) but for what the models
/// miss (the castors' friction, the armature's 2.7 ms lag). Bound: the
/// sampled peak below a quarter of one sample's rise, and at least 5 times
/// below feedback alone.
#[test]
fn one_sample_ahead_the_feedforward_meets_the_sampled_reference() {
    let (fb, _) = runs();
    let ahead = ramp("closed_loop_ff.toml", &["--set", "traj.preview=0.05"]);
    for (ramp, sign) in [("accelerating", 1.0), ("decelerating", -1.0)] {
        for side in ["L", "R"] {
            let error = format!("ctrl_{side}.error");
            let (fb_peak, _) = peak_rms(fb, &error, ramp_rows(fb, sign));
            let (peak, rms) = peak_rms(&ahead, &error, ramp_rows(&ahead, sign));
            println!("{ramp} ramp, {error} one sample ahead: peak {peak:.2} rms {rms:.2} rad/s");
            assert!(peak < 0.25 * RISE_PER_SAMPLE, "{ramp} {error}: {peak} rad/s");
            assert!(5.0 * peak <= fb_peak, "{ramp} {error}: {peak} against {fb_peak}");
        }
    }
}
