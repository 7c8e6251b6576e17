//! The four-castor layout (`castor` module) against statics, the merged
//! layout and kinematics; the figures print with `-- --nocapture`.

use super::outputs::wrap;
use super::tests::{accelerating, design_body, drive, spin_up, H};
use super::*;
use crate::environment::Tow;
use crate::inverse::InverseModel;
use crate::kinematics::Motion;
use crate::kinematics::Pose;
use crate::robot::Robot;
use crate::testing::{assert_close, assert_rel};

fn four() -> BodyParameters {
    BodyParameters { castor_layout: CastorLayout::Four, ..Default::default() }
}

/// Test 1 with four castors: the front pair carries what the merged front
/// castor does, shared as the rigid chassis on compliant contacts dictates.
#[test]
fn at_rest_the_front_pair_shares_the_merged_castors_load() {
    let mut body = design_body(four());
    drive(&mut body, |_| Motion::default(), 1.0, 1.5, H);
    let mut merged = design_body(BodyParameters::default());
    drive(&mut merged, |_| Motion::default(), 1.0, 1.5, H);
    let &[FL, FR, RL, RR] = body.castor_Fz() else { panic!("four castors") };
    println!(
        "four castors at rest: Fz_L {:.2}, Fz_R {:.2}, FL {FL:.3}, FR {FR:.3} N (pair {:.3} N, \
         merged {:.3} N); roll {:.3e}, pitch {:.3e} rad",
        body.Fz_L(),
        body.Fz_R(),
        body.Fz_front(),
        merged.Fz_front(),
        body.roll(),
        body.pitch()
    );
    // The front pair touches, the rear pair hangs, as the merged castors do.
    assert!(FL > 0.0 && FR > 0.0 && RL == 0.0 && RR == 0.0);
    assert_eq!((body.Fz_front(), body.Fz_rear()), (FL + FR, 0.0));
    assert_eq!(body.Fz_castors(), [FL, FR, RL, RR]);
    // All the contacts carry the whole weight.
    let robot = Robot::design();
    let sum = body.Fz_L() + body.Fz_R() + FL + FR;
    assert_rel(sum, robot.M_with_castors() * robot.g, 1e-6);
    // The pair carries the merged castor's 33.10 N within 1 %.
    assert_rel(body.Fz_front(), merged.Fz_front(), 0.01);
    assert_rel(body.Fz_L(), merged.Fz_L(), 0.005);
    assert_rel(body.Fz_R(), merged.Fz_R(), 0.005);
    // The mass centre is right of the axis (y_m < 0): the right castor is the
    // more loaded, by a few per cent.
    assert!(FR > FL && (FR - FL) / (FR + FL) < 0.05, "{FL} {FR}");
    // Hyperstatic, shared by compliance: the rigid chassis's roll φ and
    // pitch θ set each contact's static penetration δ = (F/k)^(1/e), at
    // chassis point (x, y) δ = δ_0 + θ x − φ y (first order). The wheels give
    // φ; the castors' difference follows from it and from their contact
    // points (the trailing wheel centres at the swivel angles reached).
    let (wc, cc) = (robot.wheel_contact, robot.castor_contact);
    let b1 = robot.driving_wheel.b1;
    let roll =
        (wc.static_penetration(body.Fz_R()) - wc.static_penetration(body.Fz_L())) / (2.0 * b1);
    assert_rel(roll, body.roll(), 1e-3);
    let g = &body.model.castors;
    let [(left, _), (right, _)] = [0, 1].map(|j| g.wheel(j, body.swivel()[j]));
    let expected = body.pitch() * (right.x - left.x) - roll * (right.y - left.y);
    let difference = cc.static_penetration(FR) - cc.static_penetration(FL);
    println!("castor penetrations differ by {difference:.4e} m, rigid chassis {expected:.4e} m");
    assert_rel(difference, expected, 0.005);
}

/// Test 2's start with four castors: the inverse torques reach the nominal
/// speed, the robot on its front pair.
#[test]
fn driving_straight_with_four_castors_reaches_the_nominal_speed() {
    let mut body = design_body(four());
    drive(&mut body, accelerating(0.25), 1.0, 0.5, H);
    let nominal = 0.25 * 0.5;
    println!("four castors, 0.5 s at 0.25 m/s²: v = {:.6} m/s (nominal {nominal})", body.v());
    assert_rel(body.v(), nominal, 0.01);
    let R = Robot::design().driving_wheel.R;
    assert_rel(body.omega_L(), nominal / R, 0.01);
    assert_rel(body.omega_R(), nominal / R, 0.01);
    assert_rel(body.x(), 0.5 * 0.25 * 0.5 * 0.5, 0.01);
    assert!(body.psi().abs() < 1e-3 && body.y().abs() < 1e-4, "{} {}", body.psi(), body.y());
    // Lightened by the acceleration (ch. 5 test 3), both front castors stay
    // down and trail straight.
    let &[FL, FR, RL, RR] = body.castor_Fz() else { panic!("four castors") };
    assert!(FL > 0.0 && FR > 0.0 && RL == 0.0 && RR == 0.0, "{:?}", body.castor_Fz());
    assert!(body.swivel().iter().all(|b| wrap(*b).abs() < 1e-3), "{:?}", body.swivel());
}

/// With castor friction on, both front castors turned 170° from trailing
/// (mirror images) realign within 0.3 m, as the merged castor does.
#[test]
fn swivelled_front_castors_realign_with_friction_on() {
    let params = BodyParameters { castor_friction: true, ..four() };
    let mut body = design_body(params);
    let turned = 170f64.to_radians();
    body.set_swivel(&[turned, -turned, 0.0, 0.0]).unwrap();
    let mut aligned_at = [None; 2];
    let robot = Robot::design();
    let inverse = InverseModel::new(&robot);
    for k in 0..1000 {
        let t = k as f64 * H;
        let s = inverse.solve(&accelerating(0.25)(t), [0.0, 0.0, -robot.g], &Tow::default());
        body.step(BodyInputs { tau_L: s.tau_L, tau_R: s.tau_R, mu_scale: 1.0 }, H).unwrap();
        for (j, at) in aligned_at.iter_mut().enumerate() {
            if at.is_none() && wrap(body.swivel()[j]).abs() < 5f64.to_radians() {
                *at = Some(body.x());
            }
        }
    }
    let [left, right] = aligned_at.map(|at| at.expect("the castor realigns"));
    println!(
        "front castors realigned after {left:.4} m (FL), {right:.4} m (FR); {:?}",
        body.stats()
    );
    // The kinematic estimate of the merged test: s = b_c ln(tan 85°/tan 2.5°).
    let b_c = robot.castor.b_c;
    let kinematic = b_c * (85f64.to_radians().tan() / 2.5f64.to_radians().tan()).ln();
    for travel in [left, right] {
        assert!(travel < 0.3, "aligned after {travel} m");
        assert_rel(travel, kinematic, 0.1);
    }
    // Mirror images on a nearly symmetric robot: nearly the same distance.
    assert_close(left, right, 0.1 * kinematic);
    assert!(body.swivel().iter().all(|b| wrap(*b).abs() < 5f64.to_radians()));
    assert!(body.psi().abs() < 0.01, "{}", body.psi());
}

/// Spin in place: each kinematic castor trails its mount's velocity `ω × r`,
/// at `atan2(x, −y)` for a left turn about the logic centre.
#[test]
fn spinning_in_place_turns_each_castor_across_its_own_radius() {
    let mut body = design_body(four());
    let alpha = 0.35;
    spin_up(&mut body, alpha, 0.5);
    assert_rel(body.omega(), alpha * 0.5, 0.01);
    let g = body.model.castors;
    for (j, &beta) in body.swivel().iter().enumerate() {
        let [x, y] = g.axis[j];
        assert_close(wrap(beta), x.atan2(-y), 0.05);
    }
    // FL points back-left at 129.9°, FR forward-left at 50.1°.
    assert_close(wrap(body.swivel()[0]).to_degrees(), 129.9, 3.0);
    assert_close(wrap(body.swivel()[1]).to_degrees(), 50.1, 3.0);
}

#[test]
fn bad_swivels_and_spacing_are_named() {
    let mut body = design_body(four());
    let err = body.set_swivel(&[0.0, 0.0]).unwrap_err();
    assert!(err.contains("2 angles") && err.contains("4 castors"), "{err}");
    let err = body.set_swivel(&[0.0, 0.0, f64::NAN, 0.0]).unwrap_err();
    assert!(err.contains("rear-left castor swivel"), "{err}");
    let bad = BodyParameters { castor_y: -0.1, ..four() };
    let err = Body::new(&Robot::design(), bad, Pose::default()).unwrap_err();
    assert!(err.contains("castor_y"), "{err}");
}
