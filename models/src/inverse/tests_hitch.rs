//! Tests of the hitch height's two conventions: from the ground (the
//! default) and from the base's mass centre (table A.4's `t_L^b`, the
//! thesis's), with table A.3's balances evaluated literally and the
//! envelope's 300 kg cart.

use super::*;
use crate::cart::Cart;
use crate::envelope::{limits, Problem, Status};
use crate::environment::{Slope, Tow};
use crate::kinematics::Motion;
use crate::robot::Hitch;

/// The envelope's 300 kg cart (`agvsim envelope --cart-mass 300`, its mass
/// centre at the hitch), here with an inertia so the turn loads it too.
const CART: Cart = Cart { m_L: 300.0, I_Lzz: 20.0, ..Cart::NONE };

/// Table A.3's robot (point castors, the rotors on the axles as A.3's spin
/// equations have them) on contacts so stiff that it stands level, with
/// table A.6's `z_L = 0.4 m` measured from the base's mass centre
/// (`from_base`) or from the ground.
fn table_a3_robot(from_base: bool) -> Robot {
    let mut r = Robot::design().with_point_castors();
    r.transmission.coaxial_drive = true;
    r.wheel_contact.k *= 1e12;
    r.castor_contact.k *= 1e12;
    r.hitch.z_L = 0.4;
    r.hitch.z_L_from_base = from_base;
    r
}

/// Table A.3's pitch and roll balances (rows 4-5), evaluated literally
/// with the hitch height `z_L` for the forces of a solve: their residuals.
/// The drives' reaction `tau_tiy` stands where A.3 writes `-R f_cix` (the
/// module doc's choice; checked separately).
fn a3_pitch_and_roll(r: &Robot, s: &Solution, tow: &Tow, z_L: f64) -> [f64; 2] {
    let f = &s.forces;
    let (b, u, b1) = (r.base, r.upper_volume, r.driving_wheel.b1);
    // A.3's `L1 f_t3z` with the signed L1: +L1 for the rear castor.
    let L1 = if s.castor_front { -r.castor.L1 } else { r.castor.L1 };
    let pitch = f.tau_t1[1] + f.tau_t2[1] + L1 * f.f_t3z + b.d * (f.f_t1[2] + f.f_t2[2])
        - u.x_m * f.f_tm[2]
        + b.h_b * (f.f_t1[0] + f.f_t2[0])
        + z_L * tow.f_tLx
        + u.z_m * f.f_tm[0];
    let roll = f.tau_t1[0] + f.tau_t2[0] + b1 * (f.f_t1[2] - f.f_t2[2])
        - b.h_b * (f.f_t1[1] + f.f_t2[1])
        + u.y_m * f.f_tm[2]
        - z_L * tow.f_tLy
        - u.z_m * f.f_tm[1];
    [pitch, roll]
}

#[test]
fn a_robot_file_says_which_convention_it_uses() {
    let thesis = Robot::from_toml("[hitch]\nz_L_from_base = true\n").unwrap();
    assert!(thesis.hitch.z_L_from_base && !Robot::design().hitch.z_L_from_base);
    assert!(thesis.to_toml().contains("z_L_from_base = true"));
    assert!(Robot::design().to_toml().contains("z_L_from_base = false"));
    let switch = crate::robot::switch("hitch.z_L_from_base").unwrap();
    assert!((switch.get)(&thesis) && !(switch.get)(&Robot::design()));
    assert_eq!(Robot::from_toml(&thesis.to_toml()), Ok(thesis));
    let err = Robot::from_toml("[hitch]\nz_L_from_base = 1\n").unwrap_err();
    assert!(err.contains("line 2") && err.contains("expected a boolean"), "{err}");
}

#[test]
fn z_L_from_the_base_is_table_a4s_and_balances_table_a3_literally() {
    let (thesis, ground) = (table_a3_robot(true), table_a3_robot(false));
    // Table A.6's 0.4 m above the base's mass centre, which is R - h_b =
    // 0.100 - 0.053 m above the ground.
    assert!((thesis.hitch.z_L_above_ground(0.1, 0.053) - 0.447).abs() < 1e-15);
    assert_eq!(ground.hitch.z_L_above_ground(0.1, 0.053), 0.4);
    assert!((InverseModel::new(&thesis).z_L - 0.447).abs() < 1e-15);
    let flat = Slope::default();
    // Speeding up and starting a left turn (no yaw rate, so no rotor's
    // gyroscopic moment): the cart, its mass centre 0.8 m behind the
    // hitch, pulls back and swings right.
    let turn = Motion { v: 0.6, v_dot: 0.3, omega: 0.0, omega_dot: 0.2 };
    let cart = Cart { x_mL: -0.8, ..CART };
    for robot in [thesis, ground] {
        let m = InverseModel::new(&robot);
        let (s, tow) = m.solve_towing(&turn, &flat, 0.0, Some(&cart));
        assert!(tow.f_tLx < -50.0 && tow.f_tLy > 10.0, "{tow:?}");
        // The drives' reaction: A.3's -R f_cix and the spin inertia's.
        let f = &s.forces;
        let th_ddot = [turn.v_dot - m.b1 * turn.omega_dot, turn.v_dot + m.b1 * turn.omega_dot]
            .map(|a| a / m.R);
        let drives = -m.R * (f.f_c1[0] + f.f_c2[0]) - m.J_spin * (th_ddot[0] + th_ddot[1]);
        assert!((f.tau_t1[1] + f.tau_t2[1] - drives).abs() < 1e-9);
        if robot.hitch.z_L_from_base {
            // The thesis's convention: A.3 holds with its z_L = 0.4 m.
            for residual in a3_pitch_and_roll(&robot, &s, &tow, 0.4) {
                assert!(residual.abs() < 1e-9, "{residual}");
            }
        } else {
            // The ground's: A.3 holds with the height above the base's mass
            // centre, 47 mm less, and 0.4 m misses by 47 mm times the tow.
            for residual in a3_pitch_and_roll(&robot, &s, &tow, 0.4 - 0.047) {
                assert!(residual.abs() < 1e-9, "{residual}");
            }
            let [pitch, roll] = a3_pitch_and_roll(&robot, &s, &tow, 0.4);
            assert!((pitch - 0.047 * tow.f_tLx).abs() < 1e-9, "{pitch}");
            assert!((roll + 0.047 * tow.f_tLy).abs() < 1e-9, "{roll}");
        }
    }
}

#[test]
fn the_300_kg_cart_limit_with_z_L_from_the_base_is_the_ground_limit_47_mm_higher() {
    // The envelope's level case with mu = 0.6 on the design robot.
    let limit = |hitch: Hitch| {
        let robot = Robot { hitch, ..Robot::design() };
        let problem = Problem::new(InverseModel::new(&robot), Slope::default(), 0.0, Some(CART));
        let found = limits(&problem, 1.0, 1.0, 1e-6).accel_rest;
        assert_eq!(found.status, Status::Found);
        found.value
    };
    let thesis = limit(Hitch { z_L_from_base: true, ..Hitch::default() });
    let ground = limit(Hitch::default());
    let higher = limit(Hitch { z_L: 0.447, ..Hitch::default() });
    println!("300 kg cart, accel from rest: {thesis:.4} m/s^2 (z_L from the base), {ground:.4} m/s^2 (from the ground)");
    assert!((thesis - higher).abs() < 2e-6, "{thesis} vs {higher}");
    assert!((thesis - ground).abs() > 1e-3, "{thesis} vs {ground}");
}
