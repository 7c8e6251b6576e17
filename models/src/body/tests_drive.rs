//! The drive's layout ([`Transmission::drive_momentum`]): what the chassis
//! feels of the rotors, against conservation and closed forms, and the same
//! law in the inverse model.
//!
//! [`Transmission::drive_momentum`]: crate::robot::Transmission::drive_momentum

use nalgebra::{UnitQuaternion, Vector3};

use super::tests::{accelerating, drive_with, H};
use super::*;
use crate::environment::Tow;
use crate::inverse::InverseModel;
use crate::kinematics::{Motion, Pose};
use crate::robot::Robot;
use crate::testing::{assert_close, assert_rel};

fn robot(coaxial: bool) -> Robot {
    let mut robot = Robot::design();
    robot.transmission.coaxial_drive = coaxial;
    robot
}

/// The total angular momentum about the mass centre \[N·m·s\], world axes:
/// the chassis's `I ω` and each line's relative `k θ'`.
fn angular_momentum(body: &Body) -> Vector3<f64> {
    let (s, m) = (&body.state, &body.model);
    let lines = m.drive_momentum[0] * s.spin[0] + m.drive_momentum[1] * s.spin[1];
    Model::rotation(s) * (m.chassis.inertia * s.w + lines)
}

/// No ground, no gravity: the motors' torques are internal, so the
/// angular momentum stays what it was while the wheels spin up at
/// different rates and the chassis tumbles (and the lines' own share of it
/// grows to a few per cent, which a wrong reaction would leave unbalanced).
#[test]
fn in_free_flight_the_angular_momentum_is_kept_while_the_motors_spin_up() {
    for coaxial in [false, true] {
        let d = BodyParameters::default();
        let params = BodyParameters { rtol: 1e-10, atol: 1e-12, ..d };
        let mut body = Body::new(&robot(coaxial), params, Pose::default()).unwrap();
        body.model.gravity = Vector3::zeros();
        body.state.r.z += 1.0;
        body.state.q = *UnitQuaternion::from_euler_angles(0.3, -0.2, 0.5).quaternion();
        body.state.v = Vector3::zeros();
        body.state.w = Vector3::new(0.4, -0.3, 0.8);
        body.state.spin = [0.0; 2];
        let before = angular_momentum(&body);
        let inputs = BodyInputs { tau_L: 2.0, tau_R: -1.0, mu_scale: 1.0 };
        for _ in 0..1000 {
            body.step(inputs, H).unwrap();
        }
        let after = angular_momentum(&body);
        let s = body.state;
        let lines = (body.model.drive_momentum[0] * s.spin[0]).norm();
        println!(
            "coaxial {coaxial}: |H| {:.4}, line L {lines:.4}, drift {:.2e}",
            before.norm(),
            (after - before).norm()
        );
        assert!(lines > 0.01 * before.norm(), "the left line holds {lines}");
        assert!((after - before).norm() < 1e-8 * before.norm(), "{before} -> {after}");
        // Nothing touched: the motors alone spun the wheels, θ' = τ t / J_tot.
        assert_rel(s.spin[0], 2.0 * 1.0 / Robot::design().J_tot(), 1e-6);
    }
}

/// At rest nothing spins or accelerates: both layouts stand alike, in both
/// models.
#[test]
fn at_rest_both_layouts_stand_alike() {
    let [angular, coaxial] = [false, true].map(|c| {
        let body = Body::new(&robot(c), BodyParameters::default(), Pose::default()).unwrap();
        let rest = InverseModel::new(&robot(c)).solve(
            &Motion::default(),
            [0.0, 0.0, -Robot::design().g],
            &Tow::default(),
        );
        ([body.Fz_L(), body.Fz_R(), body.Fz_front(), body.pitch()], rest.forces)
    });
    for (a, c) in angular.0.iter().zip(&coaxial.0) {
        assert_close(*a, *c, 1e-12 * a.abs().max(1.0));
    }
    assert_eq!(angular.1, coaxial.1);
}

/// From rest at 1 m/s², `θ'' = 10 rad/s²` on both wheels: the coaxial
/// base's pitch balance has the rotors' reflected inertia torque `2 n² J_r
/// θ''` (4.1 N·m) more nose up than the angular drive's, whose rotors'
/// roll reactions cancel. The robot leans back onto its rear castor, whose
/// wheel trails at `x = L1 + b_c − d` behind the axle, and that castor and
/// the wheels share the extra moment: the castor carries `2 n² J_r θ'' / x`
/// (17 N) more. Both models, with the same (inverse) torques in the forward
/// model, which rings out within the first second.
#[test]
fn under_1_m_s2_the_castor_feels_the_rotors_reflected_inertia_only_if_coaxial() {
    let design = Robot::design();
    let (t, c) = (design.transmission, design.castor);
    let J_r = t.inertia.J_mot + t.inertia.J_rid;
    let theta_ddot = 1.0 / design.driving_wheel.R;
    let x = c.L1 + c.b_c - design.base.d;
    let expected = 2.0 * t.n * t.n * J_r * theta_ddot / x;

    // The contacts' static penetrations grow with the castor's load and
    // tilt the robot a little further back, which moves the weights' arms
    // (see the inverse module doc): 1 % more with the design's contacts.
    // Contacts 10⁴ times as stiff leave only the lift's tilt (1e-3).
    let mut stiff = design;
    stiff.wheel_contact.k *= 1e4;
    stiff.castor_contact.k *= 1e4;
    let inverse = |base: &Robot, coaxial: bool| {
        let mut r = *base;
        r.transmission.coaxial_drive = coaxial;
        let motion = Motion { v: 0.0, v_dot: 1.0, omega: 0.0, omega_dot: 0.0 };
        let s = InverseModel::new(&r).solve(&motion, [0.0, 0.0, -design.g], &Tow::default());
        assert!(!s.castor_front, "coaxial {coaxial}: on the front castor");
        (s.forces.f_t3z, s.tau_L)
    };
    let (angular, coaxial) = (inverse(&design, false), inverse(&design, true));
    println!(
        "inverse: rear castor {:.3} N angular, {:.3} N coaxial; expected gap {expected:.3} N",
        angular.0, coaxial.0
    );
    assert_rel(coaxial.0 - angular.0, expected, 0.015);
    let gap_stiff = inverse(&stiff, true).0 - inverse(&stiff, false).0;
    assert_rel(gap_stiff, expected, 2e-3);
    // The drive torque is the same: the spin equation keeps J_tot.
    assert_eq!(angular.1, coaxial.1);

    let forward = |coaxial: bool| {
        let r = robot(coaxial);
        let mut body = Body::new(&r, BodyParameters::default(), Pose::default()).unwrap();
        drive_with(&InverseModel::new(&r), &mut body, accelerating(1.0), 1.0, 1.0, H);
        assert_eq!(body.Fz_front(), 0.0, "coaxial {coaxial}");
        body.Fz_rear()
    };
    let (f_angular, f_coaxial) = (forward(false), forward(true));
    println!("forward: rear castor {f_angular:.3} N angular, {f_coaxial:.3} N coaxial");
    assert_rel(f_coaxial - f_angular, expected, 0.02);
}
