use super::outputs::wrap;
use super::*;
use crate::environment::{Slope, Tow};
use crate::inverse::InverseModel;
use crate::kinematics::Motion;
use crate::kinematics::Pose;
use crate::robot::Robot;
use crate::testing::{assert_close, assert_rel};

pub(super) const H: f64 = 1e-3;

pub(super) fn design_body(params: BodyParameters) -> Body {
    Body::new(&Robot::design(), params, Pose::default()).unwrap()
}

/// Drives `body` open loop with the inverse model's torques for `motion(t)`
/// sampled at the start of each communication step of `h`, for `t_end`.
pub(super) fn drive(
    body: &mut Body,
    motion: impl Fn(f64) -> Motion,
    mu_scale: f64,
    t_end: f64,
    h: f64,
) {
    drive_with(&InverseModel::new(&Robot::design()), body, motion, mu_scale, t_end, h);
}

/// [`drive`] with the torques of `inverse`.
pub(super) fn drive_with(
    inverse: &InverseModel,
    body: &mut Body,
    motion: impl Fn(f64) -> Motion,
    mu_scale: f64,
    t_end: f64,
    h: f64,
) {
    let robot = Robot::design();
    let slope = body.model.params.slope;
    let t0 = body.time();
    let steps = (t_end / h).round() as usize;
    for k in 0..steps {
        let t = t0 + k as f64 * h;
        let s = inverse.solve(&motion(t), slope.gravity(robot.g, body.psi()), &Tow::default());
        body.step(BodyInputs { tau_L: s.tau_L, tau_R: s.tau_R, mu_scale }, h).unwrap();
    }
}

/// Spin in place from rest, the yaw rate ramping at `alpha` [rad/s²], for
/// `t_end` [s] with the inverse model's torques.
pub(super) fn spin_up(body: &mut Body, alpha: f64, t_end: f64) {
    let motion = |t| Motion { omega: alpha * t, omega_dot: alpha, ..Motion::default() };
    drive(body, motion, 1.0, t_end, H);
}

pub(super) fn accelerating(a: f64) -> impl Fn(f64) -> Motion {
    move |t| Motion { v: a * t, v_dot: a, omega: 0.0, omega_dot: 0.0 }
}

/// The inverse model's static solution for the design robot at heading 0.
pub(super) fn inverse_at_rest(slope: Slope) -> crate::inverse::Solution {
    let robot = Robot::design();
    InverseModel::new(&robot).solve(
        &Motion::default(),
        slope.gravity(robot.g, 0.0),
        &Tow::default(),
    )
}

#[test]
fn starts_at_the_inverse_models_static_loads() {
    let body = design_body(BodyParameters::default());
    let f = inverse_at_rest(Slope::default()).forces;
    assert_rel(body.Fz_L(), f.f_c1[2], 1e-9);
    assert_rel(body.Fz_R(), f.f_c2[2], 1e-9);
    assert_rel(body.Fz_front(), f.f_t3z, 1e-9);
    assert_eq!(body.Fz_rear(), 0.0);
    // On its front castor: nose down by (ℓ − δ_w + δ_c)/(L1 − b_c), the
    // wheels' and the castor's static penetrations δ at their loads.
    let robot = Robot::design();
    let (wc, cc, c) = (robot.wheel_contact, robot.castor_contact, robot.castor);
    let delta_w = 0.5 * (wc.static_penetration(f.f_c1[2]) + wc.static_penetration(f.f_c2[2]));
    let lift = Robot::design().castor.lift;
    let pitch = (lift - delta_w + cc.static_penetration(f.f_t3z)) / (c.L1 - c.b_c);
    assert_rel(body.pitch(), pitch, 0.02);
    // The heavier right wheel sinks deeper: left side up.
    assert!(body.roll() > 0.0 && body.roll() < 1e-4, "{}", body.roll());
    for output in [body.x(), body.y(), body.psi(), body.v(), body.omega()] {
        assert_close(output, 0.0, 1e-15);
    }
    assert!(!body.wheel_lifted() && !body.tipped_over());
}

/// Test 1: settled at rest on flat ground, the body carries the inverse
/// model's loads: the same masses (the castors' too), the castor touching a
/// trail behind its swivel, the robot pitched onto it by the lift.
#[test]
fn statics_agree_with_the_inverse_model() {
    let settled = |robot: &Robot| {
        let mut body = Body::new(robot, BodyParameters::default(), Pose::default()).unwrap();
        drive_with(&InverseModel::new(robot), &mut body, |_| Motion::default(), 1.0, 1.5, H);
        let f = InverseModel::new(robot)
            .solve(&Motion::default(), [0.0, 0.0, -robot.g], &Tow::default())
            .forces;
        let body_loads = [body.Fz_L(), body.Fz_R(), body.Fz_front()];
        let gaps = [body.Fz_L() - f.f_c1[2], body.Fz_R() - f.f_c2[2], body.Fz_front() - f.f_t3z];
        eprintln!("body {body_loads:?}, body - inverse {gaps:?}, pitch {}", body.pitch());
        assert_eq!(body.Fz_rear(), 0.0);
        assert!(body.x().hypot(body.y()) < 1e-6, "drift {} {}", body.x(), body.y());
        assert!(body.psi().abs() < 1e-6 && body.v().abs() < 1e-6);
        assert!(body.lift_off_time().is_none() && body.tip_over_time().is_none());
        gaps
    };
    // The whole weight and the castor to 10 mN: the inverse model pitches
    // the robot onto the castor by the lift and the contacts' static
    // penetrations, as the body settles. What is left is the wheels' width,
    // which the inverse model does not have: the right wheel, 17 N heavier,
    // sinks deeper, the body rolls 41 µrad, and both wheels' pressure
    // centres move 0.07 mm across their 5 cm width (the two-edge patch of
    // `wheel_contact`): 0.04 N·m of roll, 0.07 N from the right wheel to
    // the left.
    let design = Robot::design();
    let [l, r, c] = settled(&design);
    assert!((l + r + c).abs() < 0.01, "total {}", l + r + c);
    assert!(c.abs() < 0.01, "castor {c}");
    assert!(l.abs() < 0.1 && r.abs() < 0.1, "wheels {l} {r}");
    // A wheel a hundredth as wide takes the roll's share away: then each
    // wheel agrees to 0.02 N.
    let mut narrow = design;
    narrow.driving_wheel.s_w /= 100.0;
    let [l, r, c] = settled(&narrow);
    assert!(l.abs() < 0.02 && r.abs() < 0.02 && c.abs() < 0.01, "{l} {r} {c}");
}

/// The sum of the normal forces carries the whole weight.
#[test]
fn normal_forces_balance_the_weight() {
    let mut body = design_body(BodyParameters::default());
    drive(&mut body, |_| Motion::default(), 1.0, 1.0, H);
    let weight = Robot::design().M_with_castors() * Robot::design().g;
    let sum = body.Fz_L() + body.Fz_R() + body.Fz_front() + body.Fz_rear();
    assert_rel(sum, weight, 1e-3);
    assert_close(body.mass(), 65.62, 1e-12);
    // At rest the balance is much better than the test asks.
    assert_rel(sum, weight, 1e-6);
}

/// Test 2's start: the inverse model's torques reach the nominal speed.
#[test]
fn driving_straight_with_the_inverse_torques_reaches_the_nominal_speed() {
    let mut body = design_body(BodyParameters::default());
    drive(&mut body, accelerating(0.25), 1.0, 0.5, H);
    let nominal = 0.25 * 0.5;
    assert_rel(body.v(), nominal, 0.01);
    let R = Robot::design().driving_wheel.R;
    assert_rel(body.omega_L(), nominal / R, 0.01);
    assert_rel(body.omega_R(), nominal / R, 0.01);
    // About straight: y_m's asymmetry is in both models' torques.
    assert!(body.psi().abs() < 1e-3 && body.y().abs() < 1e-4, "{} {}", body.psi(), body.y());
    assert_rel(body.x(), 0.5 * 0.25 * 0.5 * 0.5, 0.01);
    // Creeping in the stiction branch, not sliding.
    assert!(body.slip_L() < 1e-3 && body.slip_R() < 1e-3);
    assert!(body.Fz_front() > 0.0 && body.Fz_rear() == 0.0);
}

/// A drop of grip: the wheels spin and the robot falls behind.
#[test]
fn low_friction_makes_the_wheels_spin() {
    let mut body = design_body(BodyParameters::default());
    drive(&mut body, accelerating(1.0), 0.1, 0.5, H);
    let nominal = 0.5;
    assert!(body.slip_L() > 0.05 && body.slip_R() > 0.05, "{} {}", body.slip_L(), body.slip_R());
    assert!(body.v() < 0.5 * nominal, "{}", body.v());
    // The wheels turn faster than the robot rolls.
    let R = Robot::design().driving_wheel.R;
    assert!(body.omega_L() * R > body.v() + 0.05);
    // Sliding: the contacts use between μ_d/μ_s of the scaled grip (beyond
    // v_d) and all of it (at v_s).
    let c = Robot::design().wheel_contact;
    for u in [body.use_L(), body.use_R()] {
        assert!(u >= c.mu_d / c.mu_s - 1e-9 && u < 1.0, "{u}");
    }
    // With full grip the same torques track, each wheel pushing about half
    // of M a against its μ_s F_n.
    let mut grip = design_body(BodyParameters::default());
    drive(&mut grip, accelerating(1.0), 1.0, 0.5, H);
    assert_rel(grip.v(), nominal, 0.01);
    assert!(grip.slip_L() < 0.01);
    let half = 0.5 * grip.mass() * 1.0;
    assert_rel(grip.use_L(), half / (c.mu_s * grip.Fz_L()), 0.1);
    assert_rel(grip.use_R(), half / (c.mu_s * grip.Fz_R()), 0.1);
}

/// Halving the tolerances changes the end pose by far less than 1 mm.
#[test]
fn halving_the_tolerances_changes_the_pose_by_less_than_a_millimetre() {
    let run = |scale: f64| {
        let d = BodyParameters::default();
        let p = BodyParameters { rtol: d.rtol * scale, atol: d.atol * scale, ..d };
        let mut body = design_body(p);
        drive(&mut body, accelerating(0.25), 1.0, 0.5, H);
        body.pose()
    };
    let (a, b) = (run(1.0), run(0.5));
    let moved = (a.x - b.x).hypot(a.y - b.y);
    println!("0.5 s at 0.25 m/s²: halving the tolerances moves the pose by {moved:.2e} m");
    assert!(moved < 1e-3, "{moved}");
    // The steps are bound by the communication step and by stability, not
    // by accuracy: the pose agrees to about 1e-11 m.
    assert!(moved < 1e-9, "{moved}");
    assert!((a.psi - b.psi).abs() < 1e-9);
}

/// Ch. 5 test 4 for 10 s: the convergence figure of the module doc (the
/// figure prints with `-- --nocapture`).
#[test]
fn test_4_for_10_s_converges() {
    let profile = crate::trajectory::Profile::test4();
    let run = |scale: f64| {
        let d = BodyParameters::default();
        let p = BodyParameters { rtol: d.rtol * scale, atol: d.atol * scale, ..d };
        let mut body = design_body(p);
        drive(&mut body, |t| profile.motion(t), 1.0, 10.0, H);
        body.pose()
    };
    let (a, b) = (run(1.0), run(0.5));
    let moved = (a.x - b.x).hypot(a.y - b.y);
    println!("test 4, 10 s: end pose {a:?}; halving the tolerances moves it by {moved:.2e} m");
    println!("nominal {:?}", profile.pose(10.0));
    // Issue 16's bound for any integrator of the body: the steps are those
    // of stability and the communication step, not of the tolerances.
    assert!(moved < 1e-9, "{moved}");
}

#[test]
fn a_nan_torque_is_an_error_and_the_body_keeps_its_state() {
    let mut body = design_body(BodyParameters::default());
    body.step(BodyInputs::default(), H).unwrap();
    let before = body.clone();
    let err = body.step(BodyInputs { tau_L: f64::NAN, ..BodyInputs::default() }, H).unwrap_err();
    assert!(err.contains("tau_L") && err.contains("NaN") && err.contains("t = 0.001"), "{err}");
    assert_eq!(body, before);
    let err = body.step(BodyInputs { mu_scale: -1.0, ..BodyInputs::default() }, H).unwrap_err();
    assert!(err.contains("mu_scale"), "{err}");
    let err = body.step(BodyInputs::default(), f64::NAN).unwrap_err();
    assert!(err.contains("step size"), "{err}");
    let err = body.step(BodyInputs { tau_R: f64::INFINITY, ..BodyInputs::default() }, H);
    assert!(err.unwrap_err().contains("tau_R"));
    // It goes on from where it was.
    body.step(BodyInputs::default(), H).unwrap();
    assert_close(body.time(), 2e-3, 1e-15);
}

#[test]
fn a_runaway_penetration_is_an_error() {
    // Contacts a thousand times too soft would carry the robot only at
    // 0.2 m penetration: it cannot even start.
    let mut robot = Robot::design();
    robot.wheel_contact.k *= 1e-3;
    robot.castor_contact.k *= 1e-3;
    let err = Body::new(&robot, BodyParameters::default(), Pose::default()).unwrap_err();
    assert!(
        err.contains("runaway penetration of the left wheel") && err.contains("t = 0 s"),
        "{err}"
    );
    // Started sound, the ground going soft lets it sink through the limit.
    let mut body = design_body(BodyParameters::default());
    body.model.wheel_contact.k *= 1e-3;
    body.model.castor_contact.k *= 1e-3;
    body.last = None; // loads of the stiffer contacts
    let err = (0..2000).find_map(|_| body.step(BodyInputs::default(), H).err());
    let err = err.expect("a penetration of decimetres");
    assert!(err.contains("runaway penetration") && err.contains("limit 0.05 m"), "{err}");
    // The body stays at its last sound state, within the limit.
    let e = body.model.evaluate_state(&body.state, &BodyInputs::default());
    let depth: Vec<f64> = e.depths(2).collect();
    assert!(depth.iter().all(|&d| d <= 0.05) && depth[0] > 0.02, "{depth:?}");
}

#[test]
fn a_nan_in_the_right_hand_side_is_reported_with_the_quantity() {
    // A NaN contact stiffness passes no validation here, so build the body
    // sound and break the model behind it.
    let mut body = design_body(BodyParameters::default());
    body.model.wheel_contact.k = f64::NAN;
    body.last = None;
    let err = body.step(BodyInputs::default(), H).unwrap_err();
    assert!(err.contains("integration failed") && err.contains("rate of the"), "{err}");
    assert_eq!(body.time(), 0.0);
}

/// Spin in place: the torques of a left turn turn it left at the nominal
/// rate, and the kinematic castors swing round to trail the motion.
#[test]
fn spinning_in_place_follows_the_nominal_yaw_rate() {
    let mut body = design_body(BodyParameters::default());
    let alpha = 0.35;
    spin_up(&mut body, alpha, 0.5);
    let nominal = alpha * 0.5;
    assert_rel(body.omega(), nominal, 0.01);
    assert_rel(body.psi(), 0.5 * alpha * 0.25, 0.01);
    assert!(body.x().hypot(body.y()) < 1e-3);
    assert!(body.omega_R() > 0.0 && body.omega_L() < 0.0);
    // No forward speed, no centrifugal load transfer: both wheels stay down.
    assert!(!body.wheel_lifted());
    let &[front, rear] = body.swivel() else { panic!("two merged castors") };
    assert_close(front, std::f64::consts::FRAC_PI_2, 0.05);
    assert_close(rear, -std::f64::consts::FRAC_PI_2, 0.05);
}

/// On a 5° slope, facing downhill, under the inverse model's holding
/// torques: the loads agree and the wheels creep at the friction law's
/// creep speed, the robot slower.
///
/// The torques are the inverse model's, which carries the castors' mass as
/// the body does: with it left out, they would hold 0.6 % too little weight,
/// and the rest would accelerate the rolling robot by about 3 mm/s².
#[test]
fn holding_on_a_5_degree_slope_creeps_at_the_regularised_friction_speed() {
    let slope = Slope { angle: 5f64.to_radians(), fall_direction: 0.0 };
    let mut body = design_body(BodyParameters { slope, ..Default::default() });
    drive(&mut body, |_| Motion::default(), 1.0, 1.0, H);
    let f = inverse_at_rest(slope).forces;
    assert_rel(body.Fz_L(), f.f_c1[2], 0.01);
    assert_rel(body.Fz_R(), f.f_c2[2], 0.01);
    assert!(body.Fz_front() > 0.0 && body.Fz_rear() == 0.0);
    // The driving wheels hold the whole downhill pull (the castor has no
    // friction), so each uses μ = m g sin α / (Fz_L + Fz_R).
    let robot = Robot::design();
    let pull = body.mass() * robot.g * slope.angle.sin();
    let mu = pull / (body.Fz_L() + body.Fz_R());
    let creep = robot.wheel_contact.creep_speed(mu).unwrap();
    println!("5° slope: μ = {mu:.4}, creep speed {creep:.4e} m/s, v = {:.4e} m/s", body.v());
    assert_close(creep, 1.106e-3, 1e-6);
    // The wheels slip at that speed; the robot drifts downhill (forward)
    // slower: the slip built up while the friction rose to the pull, shared
    // between the chassis (2/m) and the wheels (R²/J_tot), so v ≈ 0.39 of it.
    assert_rel(body.slip_L(), creep, 0.05);
    assert_rel(body.slip_R(), creep, 0.05);
    let share = (2.0 / body.mass()) / (2.0 / body.mass() + 0.01 / robot.J_tot());
    assert!(body.v() > 0.0 && body.v() <= creep, "{}", body.v());
    assert_rel(body.v(), share * creep, 0.05);
    assert!(body.x() > 0.0 && body.x() < creep * 1.0);
}

/// With castor friction on, a front castor turned 170° from trailing
/// realigns within 0.3 m of travel.
#[test]
fn a_swivelled_castor_realigns_with_friction_on() {
    let params = BodyParameters { castor_friction: true, ..Default::default() };
    let mut body = design_body(params);
    body.set_swivel(&[170f64.to_radians(), 0.0]).unwrap();
    let a = 0.25;
    let mut aligned_at = None;
    let robot = Robot::design();
    let inverse = InverseModel::new(&robot);
    for k in 0..1000 {
        let t = k as f64 * H;
        let s = inverse.solve(&accelerating(a)(t), [0.0, 0.0, -robot.g], &Tow::default());
        body.step(BodyInputs { tau_L: s.tau_L, tau_R: s.tau_R, mu_scale: 1.0 }, H).unwrap();
        if aligned_at.is_none() && wrap(body.swivel()[0]).abs() < 5f64.to_radians() {
            aligned_at = Some(body.x());
        }
    }
    let travel = aligned_at.expect("the castor realigns");
    println!("castor realigned after {travel:.4} m; {:?}", body.stats());
    assert!(travel < 0.3, "aligned after {travel} m");
    // As a kinematic castor rolling without lateral slip, whose heading
    // error e obeys de/ds = −sin(e)/b_c: s = b_c ln(tan(170°/2)/tan(5°/2)).
    let b_c = robot.castor.b_c;
    let kinematic = b_c * (85f64.to_radians().tan() / 2.5f64.to_radians().tan()).ln();
    assert_rel(travel, kinematic, 0.1);
    // And it stays aligned, the robot on course.
    assert!(wrap(body.swivel()[0]).abs() < 5f64.to_radians());
    assert!(body.psi().abs() < 0.01, "{}", body.psi());
}

#[test]
fn a_start_pose_on_the_plane_is_kept() {
    let start = Pose { x: 1.5, y: -2.0, psi: 2.5 };
    let slope = Slope { angle: 3f64.to_radians(), fall_direction: 1.0 };
    let mut body =
        Body::new(&Robot::design(), BodyParameters { slope, ..Default::default() }, start).unwrap();
    assert_close(body.x(), 1.5, 1e-12);
    assert_close(body.y(), -2.0, 1e-12);
    assert_close(body.psi(), 2.5, 1e-12);
    // The inverse model's loads at that heading on that slope.
    let robot = Robot::design();
    let s = InverseModel::new(&robot).solve(
        &Motion::default(),
        slope.gravity(robot.g, 2.5),
        &Tow::default(),
    );
    assert_rel(body.Fz_L(), s.forces.f_c1[2], 1e-9);
    assert_rel(body.Fz_R(), s.forces.f_c2[2], 1e-9);
    // Gravity in the plane frame is the slope's at heading 0.
    assert_eq!(body.gravity(), slope.gravity(robot.g, 0.0));
    // Held by the inverse torques, it stays within a creep of its start.
    drive(&mut body, |_| Motion::default(), 1.0, 0.2, H);
    assert!((body.x() - 1.5).hypot(body.y() + 2.0) < 1e-3);
}

/// Sideways on a slope too steep to stand on (65°, beyond the 58° at which
/// the mass centre passes over the downhill wheel) and with a grip that
/// holds (μ = 3), the uphill wheel lifts first, then the robot tips over;
/// each is logged once, at its first time.
#[test]
fn lift_off_and_tip_over_are_logged_once() {
    let slope = Slope { angle: 65f64.to_radians(), fall_direction: -std::f64::consts::FRAC_PI_2 };
    let mut robot = Robot::design();
    (robot.wheel_contact.mu_s, robot.wheel_contact.mu_d) = (3.0, 3.0);
    let params = BodyParameters { slope, ..Default::default() };
    let mut body = Body::new(&robot, params, Pose::default()).unwrap();
    let mut result = Ok(());
    for _ in 0..1500 {
        result = body.step(BodyInputs::default(), H);
        if result.is_err() || body.tip_over_time().is_some() {
            break;
        }
    }
    let lifted = body.lift_off_time().expect("a wheel lifts");
    let tipped = body.tip_over_time().unwrap_or_else(|| panic!("tips over ({result:?})"));
    assert!(lifted < tipped, "{lifted} {tipped}");
    println!("lift-off at {lifted} s, tip-over at {tipped} s");
    // Falling to the right (downhill is −y): the left wheel is up.
    assert!(body.Fz_L() == 0.0 && body.roll() > 0.0, "{} {}", body.Fz_L(), body.roll());
    assert!(body.tipped_over());
}

#[test]
fn clone_is_a_snapshot() {
    let mut body = design_body(BodyParameters::default());
    drive(&mut body, accelerating(0.5), 1.0, 0.05, H);
    let snapshot = body.clone();
    drive(&mut body, accelerating(0.5), 1.0, 0.05, H);
    let mut again = snapshot.clone();
    drive(&mut again, accelerating(0.5), 1.0, 0.05, H);
    assert_eq!(again, body);
    assert!(snapshot.time() < body.time());
}

#[test]
fn bad_parameters_are_named() {
    let robot = Robot::design();
    let bad = |p: BodyParameters| Body::new(&robot, p, Pose::default()).unwrap_err();
    let d = BodyParameters::default();
    assert!(bad(BodyParameters { rtol: f64::NAN, ..d }).contains("rtol"));
    assert!(bad(BodyParameters { tip_angle: 2.0, ..d }).contains("tip_angle"));
    let steep = Slope { angle: 2.0, ..Slope::default() };
    assert!(bad(BodyParameters { slope: steep, ..d }).contains("slope"));
    let mut r = Robot::design();
    r.driving_wheel.R = -1.0;
    assert!(Body::new(&r, d, Pose::default()).unwrap_err().contains("driving_wheel.R"));
    // Massless castors (table A.3's robot) stand, but cannot swivel by friction.
    let mut massless = Robot::design();
    (massless.castor.m_c, massless.castor.I_cxx, massless.castor.I_cyy) = (0.0, 0.0, 0.0);
    massless.castor.I_czz = 0.0;
    assert!(Body::new(&massless, d, Pose::default()).is_ok());
    let swivelling = BodyParameters { castor_friction: true, ..d };
    let err = Body::new(&massless, swivelling, Pose::default()).unwrap_err();
    assert!(err.contains("castor.I_czz"), "{err}");
}
