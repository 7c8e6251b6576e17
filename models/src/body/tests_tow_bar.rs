//! The truck on the compliant tow bar (`tow_bar` module): a stiff bar is
//! the docked truck, a soft one rings at the two-mass frequency derived
//! here, the bar carries the weight along a slope, a pinned truck trails
//! its robot, and bad hitches are refused by name.

use super::tests::H;
use super::*;
use crate::cart::Cart;
use crate::environment::Slope;
use crate::kinematics::Pose;
use crate::robot::Robot;
use crate::testing::{assert_close, assert_rel};

/// About four times the robot (ch. 8.1), its mass centre 0.5 m behind the
/// hitch, `I_Lzz` of a uniform 1.2 m × 0.8 m plate.
const TRUCK: Cart =
    Cart { m_L: 260.0, I_Lzz: 260.0 * (1.44 + 0.64) / 12.0, x_mL: -0.5, ..Cart::NONE };

/// The design robot with its hitch at the back edge of its footprint
/// (`x_L = −L1`), where a rod may stand (docked) and a bar may hang
/// (towed), so the two can be compared.
fn robot_hitched_behind() -> Robot {
    let mut robot = Robot::design();
    robot.hitch.x_L = -robot.castor.L1;
    robot
}

fn body(robot: &Robot, params: BodyParameters) -> Body {
    Body::new(robot, params, Pose::default()).unwrap()
}

fn towed(k: f64, zeta: f64, k_psi: f64) -> TowBar {
    TowBar { enabled: true, k, zeta, k_psi, zeta_psi: 0.7 }
}

fn run(body: &mut Body, tau: [f64; 2], t: f64) {
    let u = BodyInputs { tau_L: tau[0], tau_R: tau[1], mu_scale: 1.0 };
    for _ in 0..(t / H).round() as usize {
        body.step(u, H).unwrap();
    }
}

/// A bar ten thousand times the default stiffness with a stiff yaw spring
/// holds the truck as the docked model's Kane equations do: the same pull,
/// the same turn, the same castor loads, to within what the bar's give and
/// its damping leave (< 1 %).
#[test]
fn a_stiff_tow_bar_is_the_docked_truck() {
    let robot = robot_hitched_behind();
    let docked = BodyParameters { cart: TRUCK, ..Default::default() };
    let stiff = BodyParameters { tow_bar: towed(1e8, 0.7, 1e7), ..docked };
    let (mut a, mut b) = (body(&robot, docked), body(&robot, stiff));
    assert!(b.is_towing() && !a.is_towing() && a.has_truck());
    for (tau, t) in [([4.0, 4.0], 1.5), ([2.0, 6.0], 1.5)] {
        run(&mut a, tau, t);
        run(&mut b, tau, t);
        let (fa, fb) = (a.f_tL(), b.f_tL());
        assert_rel(fb[0], fa[0], 1e-2);
        assert_close(fb[1], fa[1], 0.01 * fa[0].abs());
        assert_close(b.tau_tLz(), a.tau_tLz(), 0.01 * fa[0].abs() * TRUCK.x_mL.abs());
        assert_rel(b.v(), a.v(), 1e-3);
        assert_close(b.omega(), a.omega(), 1e-3 * a.omega().abs().max(1e-2));
        let (pa, pb) = (a.truck_pose(), b.truck_pose());
        assert_close(pb.x, pa.x, 1e-3);
        assert_close(pb.y, pa.y, 1e-3);
        assert_close(pb.psi, pa.psi, 1e-3);
        for (nb, na) in b.truck_Fz().iter().zip(a.truck_Fz()) {
            assert_rel(*nb, na, 1e-2);
        }
    }
    // The turn was a real one: the truck swung with the robot.
    assert!(a.psi() > 0.05, "{}", a.psi());
}

/// Without damping, equal torques `τ` from rest pull the bar like a
/// two-mass oscillator: the robot's mass with its wheels' spin inertia,
/// `m_1 = M + 2 J_tot / R²`, driven by `F = 2 τ / R`, the truck `m_L` on a
/// spring `k_t`. The bar's force swings about `m_L F / (m_1 + m_L)` with
/// amplitude equal to its mean (it starts slack), at `ω = √(k_t (1/m_1 +
/// 1/m_L))`: the first peak is twice the mean, at `π / ω`. The hitch is at
/// the axle's height, where the chassis's pitch on its soft castor contact
/// hardly moves it: higher, that pitch is a second spring in series (at the
/// design's 0.4 m the bar rings 25 % slower).
#[test]
fn an_undamped_tow_bar_rings_at_the_two_mass_frequency() {
    let mut robot = robot_hitched_behind();
    robot.hitch.z_L = robot.driving_wheel.R;
    let k = 1e4;
    let params = BodyParameters { cart: TRUCK, tow_bar: towed(k, 0.0, 0.0), ..Default::default() };
    let mut b = body(&robot, params);
    let (R, tau) = (robot.driving_wheel.R, 2.0);
    let m_1 = b.mass() + 2.0 * robot.J_tot() / (R * R);
    let mean = TRUCK.m_L * 2.0 * tau / R / (m_1 + TRUCK.m_L);
    let omega = (k * (1.0 / m_1 + 1.0 / TRUCK.m_L)).sqrt();
    let u = BodyInputs { tau_L: tau, tau_R: tau, mu_scale: 1.0 };
    let (mut peak, mut at) = (0.0, 0.0);
    for _ in 0..(std::f64::consts::PI / omega * 1.5 / H) as usize {
        b.step(u, H).unwrap();
        // The robot pulls the truck: the truck pulls back on the robot.
        if -b.f_tL()[0] > peak {
            (peak, at) = (-b.f_tL()[0], b.time());
        }
    }
    assert_rel(peak, 2.0 * mean, 0.01);
    assert_close(at, std::f64::consts::PI / omega, 2.0 * H);
}

/// Facing uphill on 3°, held by the inverse model's torques for rest, the
/// bar carries the truck's weight along the slope, `m_L g sin α`, from the
/// start (the rest state stretches it by that over `k_t`), the truck hangs
/// behind the hitch by that stretch, and its castors carry its weight's
/// normal share.
#[test]
fn on_a_slope_the_bar_carries_the_trucks_weight_along_it() {
    let robot = robot_hitched_behind();
    let slope = Slope { angle: 3f64.to_radians(), fall_direction: std::f64::consts::PI };
    let params =
        BodyParameters { cart: TRUCK, tow_bar: towed(1e5, 0.5, 0.0), slope, ..Default::default() };
    let mut b = body(&robot, params);
    let start = b.truck_pose();
    let inverse = crate::inverse::InverseModel::new(&robot);
    let rest = crate::kinematics::Motion::default();
    for _ in 0..1000 {
        let (s, _) = inverse.solve_towing(&rest, &slope, b.psi(), Some(&TRUCK));
        b.step(BodyInputs { tau_L: s.tau_L, tau_R: s.tau_R, mu_scale: 1.0 }, H).unwrap();
    }
    let (sin, cos) = slope.angle.sin_cos();
    assert_rel(-b.f_tL()[0], TRUCK.m_L * robot.g * sin, 1e-3);
    let end = b.truck_pose();
    assert_close(end.y, start.y, 5e-4); // the creep under f_tLy (upper volume off-axis)
    assert_rel(b.truck_Fz().iter().sum::<f64>(), TRUCK.m_L * robot.g * cos, 1e-9);
    // 0.5 m behind the hitch, the stretch m_L g sin α / k_t = 1.3 mm more.
    let stretch = TRUCK.m_L * robot.g * sin / 1e5;
    // The rod's tip leans with the robot's pitch, as the docked truck's.
    let R = robot.driving_wheel.R;
    let z_L = robot.hitch.z_L_above_ground(R, robot.base.h_b);
    let lean = (z_L - R) * b.pitch().sin();
    let hitch_x = b.x() - robot.castor.L1 + lean;
    assert_close(end.x, hitch_x + TRUCK.x_mL - stretch, 5e-5);
}

/// On a pin, with its castors' rolling resistance behind the pin, the truck
/// trails its robot as a trailer does: after a turn, a straight run brings
/// its heading back onto the robot's.
#[test]
fn a_pinned_truck_trails_its_robot_out_of_a_turn() {
    let robot = robot_hitched_behind();
    let cart = Cart { c_rr: 0.02, ..TRUCK };
    let params = BodyParameters { cart, tow_bar: towed(1e5, 0.5, 0.0), ..Default::default() };
    let mut b = body(&robot, params);
    run(&mut b, [4.0, 4.0], 2.0);
    run(&mut b, [3.0, 5.0], 2.0);
    let turned = b.psi() - b.truck_pose().psi;
    assert!(turned > 0.05, "the truck lags in the turn: {turned}");
    run(&mut b, [2.0, 2.0], 8.0);
    let lag = b.psi() - b.truck_pose().psi;
    assert!(lag.abs() < 0.1 * turned, "the truck trails again: {lag} after {turned}");
}

/// A towed truck's hitch stands off the robot, the truck needs a mass and a
/// yaw inertia, the bar a stiffness; each refused by its name.
#[test]
fn a_hitch_inside_the_robot_or_a_bar_without_stiffness_is_refused_by_name() {
    let params =
        BodyParameters { cart: TRUCK, tow_bar: towed(1e5, 0.5, 0.0), ..Default::default() };
    let inside = Body::new(&Robot::design(), params, Pose::default()).unwrap_err();
    assert!(inside.contains("hitch.x_L") && inside.contains("inside the robot"), "{inside}");
    let robot = robot_hitched_behind();
    let no_inertia = BodyParameters { cart: Cart { I_Lzz: 0.0, ..TRUCK }, ..params };
    let err = Body::new(&robot, no_inertia, Pose::default()).unwrap_err();
    assert!(err.contains("cart.I_Lzz"), "{err}");
    let slack = BodyParameters { tow_bar: towed(0.0, 0.5, 0.0), ..params };
    let err = Body::new(&robot, slack, Pose::default()).unwrap_err();
    assert!(err.contains("k_tow"), "{err}");
    // Docked, the same hitch is fine.
    let docked = BodyParameters { tow_bar: TowBar::default(), ..params };
    assert!(Body::new(&robot, docked, Pose::default()).is_ok());
}
