//! The docked truck in the forward model (`truck` module): statics by a
//! force and moment balance written here, the pull of eq. 4.25 under a
//! measured acceleration, and ch. 5 test 4 with a 260 kg truck driven by
//! the inverse model's torques.

use super::tests::{design_body, H};
use super::*;
use crate::cart::Cart;
use crate::environment::Slope;
use crate::inverse::InverseModel;
use crate::kinematics::Motion;
use crate::robot::Robot;
use crate::testing::{assert_close, assert_rel};

/// About four times the robot's 65.6 kg (ch. 8.1), its mass centre 0.5 m
/// behind the rod, centred on its 1.2 m × 0.8 m castors: `I_Lzz` of a
/// uniform 1.2 m × 0.8 m plate, `m (l² + w²) / 12`.
const TRUCK: Cart =
    Cart { m_L: 260.0, I_Lzz: 260.0 * (1.44 + 0.64) / 12.0, x_mL: -0.5, ..Cart::NONE };

/// The same truck with its mass centre on the rod over the logic centre
/// (ch. 8.1's remedy, "placing the truck above the robot"): the open loop
/// is then as stable in yaw as the robot alone.
const OVER_THE_AXLE: Cart = Cart { x_mL: 0.0, ..TRUCK };

/// Drives `body` with the inverse model's torques for `motion(t)` and the
/// truck `cart`, sampled at the start of each step of `H`, for `t_end`.
fn drive_towing(body: &mut Body, cart: &Cart, motion: impl Fn(f64) -> Motion, t_end: f64) {
    let inverse = InverseModel::new(&Robot::design());
    let slope = body.model.params.slope;
    let t0 = body.time();
    for k in 0..(t_end / H).round() as usize {
        let m = motion(t0 + k as f64 * H);
        let (s, _) = inverse.solve_towing(&m, &slope, body.psi(), Some(cart));
        body.step(BodyInputs { tau_L: s.tau_L, tau_R: s.tau_R, mu_scale: 1.0 }, H).unwrap();
    }
}

/// Held on a 3° slope facing downhill: the truck's weight along the slope
/// pushes the rod forward at `z_L`, which moves load from the driving
/// wheels to the front castor by the moment balance about the wheels'
/// contact line, `ΔN x_c = z_L f_tLx`; the truck's castors carry its weight,
/// the front pair more, as its own balance says.
#[test]
fn the_docked_trucks_statics_balance_on_a_slope() {
    let robot = Robot::design();
    let slope = Slope { angle: 3f64.to_radians(), fall_direction: 0.0 };
    let params = BodyParameters { slope, ..Default::default() };
    let hold = |cart: Cart| {
        let mut body = design_body(BodyParameters { cart, ..params });
        drive_towing(&mut body, &cart, |_| Motion::default(), 1.0);
        body
    };
    let (alone, towing) = (hold(Cart::NONE), hold(TRUCK));
    assert!(towing.has_truck() && !alone.has_truck());
    let (sin, cos) = slope.angle.sin_cos();
    let pull = TRUCK.m_L * robot.g * sin;
    let [f_x, f_y] = towing.f_tL();
    assert_rel(f_x, pull, 1e-3);
    // Sideways only what the upper volume's offset y_m and the creep give.
    assert!(f_y.abs() < 0.05 && towing.tau_tLz().abs() < 0.05, "{f_y} {}", towing.tau_tLz());

    // The robot: the same total load, moved to the front castor.
    let x_c = robot.base.d + robot.castor.L1 - robot.castor.b_c;
    let z_L = robot.hitch.z_L_above_ground(robot.driving_wheel.R, robot.base.h_b);
    let moved = z_L * pull / x_c;
    assert!(alone.Fz_front() > 0.0 && alone.Fz_rear() == 0.0);
    // Level and rigid, the balance is exact; the robot pitches 19 mrad on
    // its soft castor contact, which moves its weight 1.8 % further.
    assert_rel(towing.Fz_front() - alone.Fz_front(), moved, 0.03);
    let wheels = |b: &Body| b.Fz_L() + b.Fz_R();
    assert_rel(wheels(&alone) - wheels(&towing), moved, 0.03);
    // The inverse model, which pitches the robot onto its castor too,
    // agrees closely.
    let inverse = InverseModel::new(&robot);
    let (s, _) = inverse.solve_towing(&Motion::default(), &slope, 0.0, Some(&TRUCK));
    assert_rel(towing.Fz_front(), s.forces.f_t3z, 1e-3);
    assert_rel(towing.Fz_L() + towing.Fz_R(), s.forces.f_c1[2] + s.forces.f_c2[2], 1e-3);
    let total = |b: &Body| wheels(b) + b.Fz_front();
    assert_rel(total(&towing), total(&alone), 1e-4);

    // The truck: its weight on its castors. Its weight's pull down the slope
    // (forward) at h_L and the rod's hold at z_L below it are a couple that
    // tips it forward, answered by its castor pairs a ahead and behind:
    // a (N_front − N_rear) = (h_L − z_L) m_L g sin α.
    let N = towing.truck_Fz();
    let weight = TRUCK.m_L * robot.g * cos;
    assert_rel(N.iter().sum::<f64>(), weight, 1e-9);
    let (front, rear) = (N[0] + N[1], N[2] + N[3]);
    let arm = TRUCK.h_L - z_L;
    assert_rel(front - rear, arm * pull / TRUCK.a_cL, 1e-3);
    assert_close(N[0], N[1], 1e-3);
    // Its mass centre 0.5 m behind the rod, at the robot's heading; the rod
    // leans forward with the robot's pitch, its tip 0.3 m above the axle.
    let pose = towing.truck_pose();
    let lean = (z_L - robot.driving_wheel.R) * towing.pitch().sin();
    assert_close(pose.x - towing.x(), TRUCK.x_mL + lean, 1e-3);
    assert_close(pose.y - towing.y(), 0.0, 1e-4);
}

/// Equal torques from rest on flat ground: the truck resists with its
/// inertia, eq. 4.25's `f_tLx = −m_L v'`, and the wheels' traction (from
/// their spin equation, `R F_x = τ − J_tot θ''`) accelerates robot and
/// truck together: `F_xL + F_xR = (M + m_L) v'`. Means over 2 s, after the
/// start's pitch transient (slower than the robot's alone: the truck's mass
/// at the rod's height adds to the chassis's pitch inertia).
#[test]
fn the_truck_takes_its_share_of_the_traction_as_eq_4_25_says() {
    let robot = Robot::design();
    let cart = OVER_THE_AXLE;
    let mut body = design_body(BodyParameters { cart, ..Default::default() });
    let tau = 4.0;
    let step = |body: &mut Body| {
        body.step(BodyInputs { tau_L: tau, tau_R: tau, mu_scale: 1.0 }, H).unwrap();
    };
    for _ in 0..1000 {
        step(&mut body);
    }
    // The truck's speed from its positions one step apart.
    let truck_speed = |body: &mut Body| {
        let x = body.truck_pose().x;
        step(body);
        (body.truck_pose().x - x) / H
    };
    let (v0, w0) = (truck_speed(&mut body), body.omega_L());
    let mut pull = 0.0;
    for _ in 0..1999 {
        step(&mut body);
        pull += body.f_tL()[0] / 2000.0;
    }
    pull += body.f_tL()[0] / 2000.0;
    let a = (truck_speed(&mut body) - v0) / 2.0;
    let theta_ddot = (body.omega_L() - w0) / 2.0;
    let traction = 2.0 * (tau - robot.J_tot() * theta_ddot) / robot.driving_wheel.R;
    assert!(a > 0.1, "{a}");
    assert_rel(pull, -cart.m_L * a, 2e-3);
    assert_rel(traction, (body.mass() + cart.m_L) * a, 2e-3);
}

/// A docked truck whose mass centre is behind the driving wheels makes the
/// robot a Chaplygin sleigh going the wrong way: with the torques fixed (open
/// loop) a yaw disturbance grows as `e^{σ t}`, `σ = m a v / I`: `m` the
/// robot's and truck's mass, `a` their mass centre behind the axle, `I`
/// the yaw inertia about the logic centre with the wheels' share `2 J_tot
/// (b1/R)²` (turning the robot spins them apart). Derived here from the
/// robot set (the castors' 0.2 kg left out: 1e-3 of `I`). The wheels are
/// not an ideal constraint: their lateral creep (the regularised friction's
/// cornering stiffness) lets the axle drift and lowers the rate by ~5 %.
#[test]
fn with_the_truck_behind_the_axle_the_open_loop_is_unstable_in_yaw() {
    let robot = Robot::design();
    let (u, b, w) = (&robot.upper_volume, &robot.base, &robot.driving_wheel);
    let M = robot.M_with_castors();
    let m = M + TRUCK.m_L;
    let a = (TRUCK.m_L * -TRUCK.x_mL - u.M_m * (b.d + u.x_m)) / m;
    let I_robot =
        b.I_bzz + u.I_mzz + u.M_m * (b.d + u.x_m).powi(2) + 2.0 * (w.I_wxx + w.m_w * w.b1 * w.b1);
    let I_truck = TRUCK.I_Lzz + TRUCK.m_L * TRUCK.x_mL * TRUCK.x_mL;
    let I = I_robot + I_truck + 2.0 * robot.J_tot() * (w.b1 / w.R).powi(2);
    let v = 1.0;
    let sigma = m * a * v / I;

    // Up to 1 m/s at 0.25 m/s², a 0.1 s nudge of the right wheel, cruise.
    let mut body = design_body(BodyParameters { cart: TRUCK, ..Default::default() });
    let cruise = |t: f64| Motion {
        v: (0.25 * t).min(v),
        v_dot: if t < 4.0 { 0.25 } else { 0.0 },
        ..Motion::default()
    };
    drive_towing(&mut body, &TRUCK, cruise, 5.0);
    let inverse = InverseModel::new(&robot);
    let (s, _) = inverse.solve_towing(&cruise(5.0), &Slope::default(), 0.0, Some(&TRUCK));
    for _ in 0..100 {
        body.step(BodyInputs { tau_L: s.tau_L, tau_R: s.tau_R + 0.5, mu_scale: 1.0 }, H).unwrap();
    }
    drive_towing(&mut body, &TRUCK, cruise, 1.0);
    let r0 = body.omega();
    drive_towing(&mut body, &TRUCK, cruise, 1.0);
    let growth = (body.omega() / r0).ln();
    println!(
        "yaw rate {r0:.3e} -> {:.3e} rad/s in 1 s: σ = {growth:.4}/s, Chaplygin {sigma:.4}/s",
        body.omega()
    );
    assert_rel(growth, sigma, 0.08);
    assert!(growth < sigma, "the creep can only slow it");
}

/// Ch. 5 test 4 (the 90° turn, 24.5 s) pulling the 260 kg truck, driven
/// open loop by the inverse model's torques with the same truck: the end
/// point within 2 % of the distance travelled and the heading within 1°
/// of the nominal, as for the robot alone. The truck's mass centre is over
/// the axle: behind it the open loop is unstable (test above) and only a
/// closed loop can drive test 4.
#[test]
fn test_4_with_a_260_kg_truck_ends_on_the_nominal_pose() {
    let profile = crate::trajectory::Profile::test4();
    let cart = OVER_THE_AXLE;
    let mut body = design_body(BodyParameters { cart, ..Default::default() });
    let t_end = profile.duration();
    drive_towing(&mut body, &cart, |t| profile.motion(t), t_end);
    let (end, nominal) = (body.pose(), profile.pose(t_end));
    // The nominal path's length, ∫ v dt (midpoint rule on the 1 ms grid).
    let steps = (t_end / H).round() as usize;
    let distance: f64 = (0..steps).map(|k| profile.motion((k as f64 + 0.5) * H).v * H).sum();
    let miss = (end.x - nominal.x).hypot(end.y - nominal.y);
    println!("test 4 with {} kg: end {end:?}, nominal {nominal:?}, miss {miss:.4} m", cart.m_L);
    assert!(miss < 0.02 * distance, "{miss} m of {distance} m");
    assert!((end.psi - nominal.psi).abs() < 1f64.to_radians(), "{} {}", end.psi, nominal.psi);
    assert!(body.truck_Fz().iter().all(|&n| n > 0.0));
}

#[test]
fn a_truck_outside_its_castors_or_a_rod_off_the_robot_is_refused_by_name() {
    let cart = Cart { x_cL: 0.7, ..TRUCK };
    let err = Body::new(
        &Robot::design(),
        BodyParameters { cart, ..Default::default() },
        Default::default(),
    )
    .unwrap_err();
    assert!(err.contains("cart.x_cL") && err.contains("cart.a_cL"), "{err}");
    let mut robot = Robot::design();
    robot.hitch.x_L = -0.6;
    let err =
        Body::new(&robot, BodyParameters { cart: TRUCK, ..Default::default() }, Default::default())
            .unwrap_err();
    assert!(err.contains("hitch.x_L") && err.contains("-0.6"), "{err}");
    let cart = Cart { m_L: -5.0, ..TRUCK };
    let err = Body::new(
        &Robot::design(),
        BodyParameters { cart, ..Default::default() },
        Default::default(),
    )
    .unwrap_err();
    assert!(err.contains("cart.m_L"), "{err}");
}

/// With rolling resistance (`c_rr = 0.02`) the truck at a steady 0.5 m/s
/// drags on the rod with `c_rr m_L g` (all four castors rolling straight),
/// and the inverse model's torques, which know the drag, keep the robot at
/// the nominal speed: both models take the same castor law.
#[test]
fn the_trucks_rolling_resistance_drags_on_the_rod_in_both_models() {
    let robot = Robot::design();
    let cart = Cart { c_rr: 0.02, ..OVER_THE_AXLE };
    let mut body = design_body(BodyParameters { cart, ..Default::default() });
    let ramp = |t: f64| Motion {
        v: (0.25 * t).min(0.5),
        v_dot: if t < 2.0 { 0.25 } else { 0.0 },
        ..Motion::default()
    };
    drive_towing(&mut body, &cart, ramp, 5.0);
    let drag = cart.c_rr * cart.m_L * robot.g;
    let inverse = InverseModel::new(&robot);
    let (_, tow) = inverse.solve_towing(&ramp(5.0), &Slope::default(), 0.0, Some(&cart));
    assert_rel(-body.f_tL()[0], drag, 2e-3);
    assert_rel(tow.f_tLx, -drag, 1e-5);
    // Open loop, the speed keeps what the start cost: the body's wheels
    // creep into motion a few ms behind the nominal start, when the inverse
    // model's torques already pay the full drag (about 51 N for 0.03 s:
    // 5 mm/s on the 326 kg).
    assert_close(body.v(), 0.5, 0.01);
    // The pull at the rod's height against the drag at the ground loads
    // the truck's front castors: a (N_front − N_rear) = z_L c_rr m_L g.
    let N = body.truck_Fz();
    let z_L = robot.hitch.z_L_above_ground(robot.driving_wheel.R, robot.base.h_b);
    assert_rel(N[0] + N[1] - N[2] - N[3], z_L * drag / cart.a_cL, 0.02);
}
