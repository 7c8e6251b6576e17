//! Tests of the inverse model: test 1's normal forces with and without the
//! castors, the balances of the whole robot at rest and in motion, and how
//! turns, braking, a tow and the bearing friction move the load and the
//! torques.

use super::*;
use crate::environment::{Slope, Tow};
use crate::kinematics::Motion;
use crate::robot::{BearingFriction, Robot};

const FLAT: [f64; 3] = [0.0, 0.0, -9.81];

fn model() -> InverseModel {
    InverseModel::new(&Robot::design())
}

fn motion(v: f64, v_dot: f64, omega: f64, omega_dot: f64) -> Motion {
    Motion { v, v_dot, omega, omega_dot }
}

fn at_rest(m: &InverseModel) -> Solution {
    m.solve(&motion(0.0, 0.0, 0.0, 0.0), FLAT, &Tow::default())
}

#[test]
fn test_1_normal_forces_at_rest_without_the_castors_are_the_thesiss() {
    // Ch. 5 test 1 of the mathematical model, which leaves the castors
    // out, as DESIGN section 8 reproduces it: 296.26 / 312.84 / 30.71 N
    // on the front castor, 639.81 N in all (the thesis prints 296.3 /
    // 312.8 / 30.75 N). The thesis's model is level; the contacts'
    // penetrations pitch ours by 0.2 mrad, which moves 0.02 N.
    let s = at_rest(&InverseModel::new(&Robot::design().with_point_castors()));
    let f = &s.forces;
    assert!(s.castor_front, "the mass centre is ahead of the logic centre");
    assert!((f.f_c1[2] - 296.26).abs() < 0.04, "{}", f.f_c1[2]);
    assert!((f.f_c2[2] - 312.84).abs() < 0.04, "{}", f.f_c2[2]);
    assert!((f.f_t3z - 30.71).abs() < 0.04, "{}", f.f_t3z);
    assert!((f.f_c1[2] + f.f_c2[2] + f.f_t3z - 639.81).abs() < 0.02);
    for (thesis, ours) in [(296.3, f.f_c1[2]), (312.8, f.f_c2[2]), (30.75, f.f_t3z)] {
        assert!((thesis - ours).abs() < 0.5);
    }
    assert!(s.safe && s.tau_L.abs() < 1e-12 && s.tau_R.abs() < 1e-12);
}

#[test]
fn test_1_normal_forces_at_rest_with_the_castors_are_adamss() {
    // The Adams model of test 1 carries the castors: 296.72 / 313.29 /
    // 33.5 N, 643.51 N in all (65.6 kg). With their 0.4 kg, their trail
    // and the rest pitch onto the front castor, the inverse model moves
    // from its 296.26 / 312.84 / 30.71 N to within half a newton of each.
    let robot = Robot::design();
    let s = at_rest(&model());
    let f = &s.forces;
    assert!(s.castor_front);
    for (adams, ours) in [(296.72, f.f_c1[2]), (313.29, f.f_c2[2]), (33.5, f.f_t3z)] {
        assert!((adams - ours).abs() < 0.5, "{adams} vs {ours}");
    }
    let weight = robot.M_with_castors() * robot.g;
    assert!((f.f_c1[2] + f.f_c2[2] + f.f_t3z - weight).abs() < 1e-9);
    // The castors' masses sit a trail behind their swivels, so they
    // take load off the front castor; the trail shortens its arm from
    // L1 to L1 - b_c and the rest pitch moves the mass centre ahead:
    // both put load on it.
    let c = robot.castor;
    // The level robot of table A.3 (massless castors, rigid contacts).
    let mut level = InverseModel::new(&robot.with_point_castors());
    level.castors.wheel_contact.k *= 1e9;
    level.castors.castor_contact.k *= 1e9;
    let massless = at_rest(&level);
    let arm = c.L1 - c.b_c;
    let castor_moment = c.m_c * robot.g * ((c.L1 - c.b_c) + (-c.L1 - c.b_c));
    let untilted = (massless.forces.f_t3z * c.L1 + castor_moment) / arm;
    // Pitched by θ onto the castor, the weight M g at the mass centre's
    // height z_G above the axle (Robot::mass_centre, with the castors'
    // wheel centres) moves θ z_G ahead, and the castor's contact, under
    // its wheel centre at z_c, θ z_c. θ is the lift less the wheels'
    // static penetration plus the castor's, over the arm.
    let (wc, cc) = (robot.wheel_contact, robot.castor_contact);
    let delta_w = 0.5 * (wc.static_penetration(f.f_c1[2]) + wc.static_penetration(f.f_c2[2]));
    let theta = (c.lift - delta_w + cc.static_penetration(f.f_t3z)) / arm;
    let z_c = -robot.driving_wheel.R + c.r_c + c.lift;
    let weight_height = robot.g * (robot.M() * robot.mass_centre()[2] + 2.0 * c.m_c * z_c);
    let tilted = (untilted * arm + theta * weight_height) / (arm + theta * z_c);
    // 2.72 mrad (the lift's 2.35, the contacts' 0.37) of 643.7 N at
    // 56.6 mm over the 212.5 mm arm: 0.47 N; the arm 0.2 mm shorter:
    // 0.03 N more.
    assert!((tilted - untilted - 0.50).abs() < 0.01, "{}", tilted - untilted);
    assert!((f.f_t3z - tilted).abs() < 0.005, "{} vs {tilted}", f.f_t3z);
}

/// Sum of the external forces on the robot: ground on both wheels, the
/// castor, the tow and gravity on every mass.
fn external(m: &InverseModel, s: &Solution, g: [f64; 3], tow: &Tow) -> [f64; 3] {
    let mass = m.m_b + m.M_m + 2.0 * m.m_w + 2.0 * m.castors.m_c;
    let f = &s.forces;
    let castor = [0.0, 0.0, f.f_t3z];
    let tow = [tow.f_tLx, tow.f_tLy, 0.0];
    std::array::from_fn(|i| f.f_c1[i] + f.f_c2[i] + castor[i] + tow[i] + mass * g[i])
}

#[test]
fn at_rest_on_a_slope_the_contact_forces_balance_the_weight() {
    let m = model();
    let slope = Slope { angle: 8f64.to_radians(), fall_direction: 0.4 };
    let g = slope.gravity(9.81, 1.1);
    assert!((g[0].hypot(g[1]) - 9.81 * 8f64.to_radians().sin()).abs() < 1e-12);
    let s = m.solve(&motion(0.0, 0.0, 0.0, 0.0), g, &Tow::default());
    for residual in external(&m, &s, g, &Tow::default()) {
        assert!(residual.abs() < 1e-9, "{residual}");
    }
    // Holding still on a slope takes torque.
    assert!(s.tau_L.abs() > 1.0 && s.tau_R.abs() > 1.0);
}

#[test]
fn newtons_second_law_holds_for_the_whole_robot_in_any_motion() {
    let m = model();
    let tow = Tow { f_tLx: -40.0, f_tLy: 7.0, tau_tLz: 3.0 };
    let g = Slope { angle: 0.05, fall_direction: 2.0 }.gravity(9.81, 0.7);
    let (v, v_dot, w, w_dot) = (0.8, 0.6, 0.4, -0.9);
    let s = m.solve(&motion(v, v_dot, w, w_dot), g, &tow);
    // Sum of m a over the four bodies (eq. 4.13-4.14) and the two
    // castors' masses at their trailing wheel centres; the wheels' b1
    // terms cancel between left and right.
    let xm = m.d + m.x_m;
    let c = &m.castors;
    let x_c = [m.d + c.L1 - c.b_c, m.d - c.L1 - c.b_c];
    let ma = [
        m.m_b * (v_dot - m.d * w * w)
            + m.m_w * 2.0 * v_dot
            + m.M_m * (v_dot - m.y_m * w_dot - xm * w * w)
            + x_c.iter().map(|x| c.m_c * (v_dot - x * w * w)).sum::<f64>(),
        m.m_b * (v * w + m.d * w_dot)
            + m.m_w * 2.0 * v * w
            + m.M_m * (v * w - m.y_m * w * w + xm * w_dot)
            + x_c.iter().map(|x| c.m_c * (v * w + x * w_dot)).sum::<f64>(),
        0.0,
    ];
    let f = external(&m, &s, g, &tow);
    for i in 0..3 {
        assert!((f[i] - ma[i]).abs() < 1e-9, "axis {i}: {} vs {}", f[i], ma[i]);
    }
}

/// Euler's law for the yaw of the whole robot, about the logic centre: the
/// moments of the ground's, the tow's and gravity's forces, and the
/// vertical friction and tow torques, change the angular momentum of the
/// point masses (`m (x a_y - y a_x)`) and turn the bodies' own yaw
/// inertias (`I_bzz`, `I_mzz`, each wheel's `I_wxx`). On a level robot (no
/// lift, stiff contacts): pitched by θ, every part would sit θ z further
/// forward.
#[test]
fn the_yaw_moments_balance_for_the_whole_robot_in_any_motion() {
    let mut m = model();
    m.castors.lift = 0.0;
    m.castors.wheel_contact.k *= 1e12;
    m.castors.castor_contact.k *= 1e12;
    // Both arms of the vertical friction (test 5b's linear, test 5a's Coulomb).
    m.vertical_friction.mu_coulomb = 0.1;
    let tow = Tow { f_tLx: -40.0, f_tLy: 7.0, tau_tLz: 3.0 };
    let g = Slope { angle: 0.05, fall_direction: 2.0 }.gravity(9.81, 0.7);
    let (v, v_dot, w, w_dot) = (0.8, 0.6, 0.4, -0.9);
    let s = m.solve(&motion(v, v_dot, w, w_dot), g, &tow);
    let f = &s.forces;
    let c = &m.castors;
    // Point masses at (x, y) from the logic centre.
    let masses = [
        (m.m_b, m.d, 0.0),
        (m.M_m, m.d + m.x_m, m.y_m),
        (m.m_w, 0.0, m.b1),
        (m.m_w, 0.0, -m.b1),
        (c.m_c, m.d + c.L1 - c.b_c, 0.0),
        (c.m_c, m.d - c.L1 - c.b_c, 0.0),
    ];
    let angular = |(mass, x, y): (f64, f64, f64)| {
        let a = [v_dot - w_dot * y - w * w * x, v * w + w_dot * x - w * w * y];
        mass * (x * a[1] - y * a[0])
    };
    let change: f64 =
        masses.into_iter().map(angular).sum::<f64>() + (m.I_bzz + m.I_mzz + 2.0 * m.I_wxx) * w_dot;
    let gravity: f64 = masses.into_iter().map(|(mass, x, y)| mass * (x * g[1] - y * g[0])).sum();
    let (x_h, y_h) = (m.d + m.x_L, m.y_L);
    let vf = m.vertical_friction;
    let arm = vf.c * w + vf.mu_coulomb * vf.R_contact * (w / 0.01).tanh();
    let vertical_friction = -arm * (f.f_c1[2] + f.f_c2[2]);
    let moments = m.b1 * (f.f_c2[0] - f.f_c1[0]) + vertical_friction + x_h * tow.f_tLy
        - y_h * tow.f_tLx
        + tow.tau_tLz
        + gravity;
    assert!((moments - change).abs() < 1e-9, "{moments} vs {change}");
}

/// Test 5a's law (`c = 0`, the Coulomb arm with `mu_d = 0.1` on `R_contact
/// = 0.02 m`) in a steady turn of a robot with every mass on the axle line
/// (no `x_m`, `y_m`, point castors, stiff contacts, the rotors on the axles
/// so their gyroscopic moment rolls and does not pitch): nothing loads the
/// castor, the wheels carry the whole weight `M g` = 639.81 N (DESIGN
/// section 8), and the only yaw moments are the traction forces' and the
/// vertical friction's, the constant `mu_d R_contact f_cz` at each wheel.
#[test]
fn test_5a_coulomb_friction_is_constant_in_a_turn() {
    let mut robot = Robot::design().with_point_castors();
    robot.transmission.coaxial_drive = true;
    let mut m = InverseModel::new(&robot);
    (m.x_m, m.y_m) = (0.0, 0.0);
    m.castors.wheel_contact.k *= 1e12;
    m.castors.castor_contact.k *= 1e12;
    m.vertical_friction = VerticalFriction::test_5a(robot.wheel_contact.mu_d);
    assert_eq!((m.vertical_friction.c, m.vertical_friction.mu_coulomb), (0.0, 0.1));
    let weight = 65.22 * 9.81;
    for (v, omega) in [(1.0, 0.35), (0.5, 0.25), (0.2, -0.3)] {
        let f = m.solve(&motion(v, 0.0, omega, 0.0), FLAT, &Tow::default()).forces;
        assert!(f.f_t3z.abs() < 1e-9, "{}", f.f_t3z);
        assert!((f.f_c1[2] + f.f_c2[2] - weight).abs() < 1e-9);
        // Each wheel's yaw (I_wxx omega_dot = 0): tau_tiz = tau_ciz.
        for (tau, f_cz) in [(f.tau_t1[2], f.f_c1[2]), (f.tau_t2[2], f.f_c2[2])] {
            let constant = -omega.signum() * 0.1 * 0.02 * f_cz;
            assert!((tau - constant).abs() < 1e-12, "{tau} vs {constant} at {omega} rad/s");
        }
        // The base's yaw: the traction forces hold 0.002 m · 639.81 N.
        let held = m.b1 * (f.f_c2[0] - f.f_c1[0]);
        assert!((held - omega.signum() * 0.002 * weight).abs() < 1e-9, "{held}");
    }
}

#[test]
fn a_centred_mass_accelerates_straight_with_equal_torques() {
    let robot = Robot::design();
    let mut m = InverseModel::new(&robot);
    m.x_m = 0.0;
    m.y_m = 0.0;
    let s = m.solve(&motion(0.5, 0.8, 0.0, 0.0), FLAT, &Tow::default());
    assert!((s.tau_L - s.tau_R).abs() < 1e-12 * s.tau_L.abs(), "{} {}", s.tau_L, s.tau_R);
    assert!(s.tau_L > 0.0);
    // With the thesis's y_m = -7.3 mm the right wheel needs more (ch. 5 test 3).
    let s = model().solve(&motion(0.5, 0.8, 0.0, 0.0), FLAT, &Tow::default());
    assert!(s.tau_R > s.tau_L);
}

#[test]
fn a_steady_left_turn_moves_load_from_the_left_wheel_to_the_right() {
    let m = model();
    let rest = at_rest(&m);
    let turn = m.solve(&motion(1.0, 0.0, 0.35, 0.0), FLAT, &Tow::default());
    assert!(turn.forces.f_c1[2] < rest.forces.f_c1[2]);
    assert!(turn.forces.f_c2[2] > rest.forces.f_c2[2]);
    // The lateral force points to the centre of the turn (left, +y).
    assert!(turn.forces.f_c1[1] > 0.0 && turn.forces.f_c1[1] == turn.forces.f_c2[1]);
}

#[test]
fn braking_loads_the_front_castor_and_a_hard_start_moves_it_to_the_rear() {
    let m = model();
    let rest = at_rest(&m).forces.f_t3z;
    let braking = m.solve(&motion(0.5, -0.25, 0.0, 0.0), FLAT, &Tow::default());
    let accelerating = m.solve(&motion(0.5, 0.25, 0.0, 0.0), FLAT, &Tow::default());
    assert!(braking.castor_front && braking.forces.f_t3z > rest);
    assert!(accelerating.castor_front && accelerating.forces.f_t3z < rest);
    // Test 6c's 2 m/s^2 tips the load onto the rear castor.
    let hard = m.solve(&motion(0.5, 2.0, 0.0, 0.0), FLAT, &Tow::default());
    assert!(!hard.castor_front && hard.forces.f_t3z > 0.0);
}

#[test]
fn a_tow_at_ground_height_changes_traction_but_not_load() {
    // Braking with a cart that pushes on the hitch (f_tLx > 0), on
    // contacts so stiff that the load does not change the pitch.
    let mut m = model();
    m.castors.wheel_contact.k *= 1e9;
    m.castors.castor_contact.k *= 1e9;
    let stop = motion(0.5, -0.3, 0.0, 0.0);
    let alone = m.solve(&stop, FLAT, &Tow::default());
    let pushed =
        |z_L| InverseModel { z_L, ..m }.solve(&stop, FLAT, &Tow { f_tLx: 60.0, ..Tow::default() });
    let traction = |s: &Solution| s.forces.f_c1[0] + s.forces.f_c2[0];
    let low = pushed(0.0);
    assert!((traction(&low) - traction(&alone) + 60.0).abs() < 1e-9);
    let loads = |s: &Solution| [s.forces.f_c1[2], s.forces.f_c2[2], s.forces.f_t3z];
    for (a, b) in loads(&alone).iter().zip(loads(&low)) {
        assert!((a - b).abs() < 1e-9, "{a} {b}");
    }
    // At z_L = 0.4 m the moment z_L f_tLx moves load onto the (front)
    // castor: x df_t3z = z_L f_tLx, taken from the driving wheels, with
    // x the castor's arm: its trailing wheel centre L1 - b_c ahead of
    // the axle, and θ z_c less for the pitch θ = ℓ/(L1 - b_c) of the
    // lift on stiff contacts.
    let high = pushed(0.4);
    assert!(high.castor_front && alone.castor_front);
    let shift = high.forces.f_t3z - alone.forces.f_t3z;
    let c = m.castors;
    let x = m.d + c.L1 - c.b_c;
    let arm = x + c.lift / x * c.z_c;
    assert!((shift - 0.4 * 60.0 / arm).abs() < 1e-6, "{shift}");
    let wheels = |s: &Solution| s.forces.f_c1[2] + s.forces.f_c2[2];
    assert!((wheels(&high) - wheels(&alone) + shift).abs() < 1e-9);
}

#[test]
fn bearing_friction_is_resolved_inside_the_solve_and_opposes_the_motion() {
    let mut m = model();
    let cruise = motion(0.5, 0.0, 0.0, 0.0);
    let without = m.solve(&cruise, FLAT, &Tow::default());
    m.bearing = Some(BearingFriction::default());
    let with = m.solve(&cruise, FLAT, &Tow::default());
    assert!(with.tau_L > without.tau_L + 0.1 && with.tau_R > without.tau_R + 0.1);
    // At cruise the traction forces stay zero (ch. 5 test 3): the torque
    // only overcomes the bearing friction.
    assert!(with.forces.f_c1[0].abs() < 1e-9, "{}", with.forces.f_c1[0]);
}
