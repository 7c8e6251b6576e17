//! The upper volume on its springs (`upper_volume` module), against what a
//! spring-mass system does by hand: the static deflections at rest, on a
//! slope and under a steady acceleration, the repartition of the weight
//! that soft horizontal springs bring, the frequency of the free
//! two-body oscillation, and ch. 5 test 4.

use nalgebra::{Matrix3, Vector3};

use super::tests::{accelerating, design_body, drive, H};
use super::*;
use crate::environment::Slope;
use crate::kinematics::Motion;
use crate::robot::Robot;
use crate::testing::{assert_close, assert_rel};

fn on_springs(springs: UpperVolumeSprings) -> BodyParameters {
    BodyParameters {
        springs: UpperVolumeSprings { enabled: true, ..springs },
        ..Default::default()
    }
}

/// The default springs, on.
fn stiff() -> BodyParameters {
    on_springs(UpperVolumeSprings::default())
}

/// `body` with the upper volume put back at its rigid place, at rest
/// relative to the chassis: what follows does not lean on the static
/// deflection `Body::new` sets.
fn undeflected(mut body: Body) -> Body {
    body.state.delta = Vector3::zeros();
    body.state.delta_rate = Vector3::zeros();
    body
}

/// The design robot's upper volume \[kg\] (table 3.10).
#[allow(non_upper_case_globals)]
const M_m: f64 = 57.9;

/// At rest on flat ground the springs carry the upper volume's weight,
/// `δ_z = −M_m g / k_z`, and the contacts carry what they do when rigid.
#[test]
fn at_rest_the_springs_deflect_by_the_weight_and_the_loads_stay_the_rigid_ones() {
    let g = Robot::design().g;
    let k = UpperVolumeSprings::default();
    let mut body = undeflected(design_body(stiff()));
    let mut rigid = design_body(BodyParameters::default());
    for b in [&mut body, &mut rigid] {
        drive(b, |_| Motion::default(), 1.0, 1.5, H);
    }
    let [dx, dy, dz] = body.delta();
    println!("at rest on the springs: delta = [{dx:.4e}, {dy:.4e}, {dz:.4e}] m");
    assert_rel(dz, -M_m * g / k.k_z, 1e-3);
    assert_close(dz, -1.136e-3, 1e-6);
    // Pitched nose down onto the castor: the weight leans forward on the
    // chassis, by g sin(pitch).
    assert_rel(dx, M_m * g * body.pitch().sin() / k.k_x, 0.01);
    assert!(dy.abs() < 0.1 * dx.abs(), "{dy}");
    for (name, on, off) in [
        ("Fz_L", body.Fz_L(), rigid.Fz_L()),
        ("Fz_R", body.Fz_R(), rigid.Fz_R()),
        ("Fz_front", body.Fz_front(), rigid.Fz_front()),
    ] {
        assert!((on - off).abs() < 0.1, "{name}: {on} on the springs, {off} rigid");
    }
    assert_eq!(body.Fz_rear(), 0.0);
    assert_close(body.mass(), rigid.mass(), 1e-12);
    // Body::new starts at that deflection.
    let fresh = design_body(stiff());
    assert_rel(fresh.delta()[2], -M_m * g / k.k_z, 1e-5);
    assert_eq!(rigid.delta(), [0.0; 3]);
}

/// On a 5° slope, facing downhill and held by the inverse model's torques:
/// `δ_x = M_m g sin(α + pitch) / k_x`, `δ_z = −M_m g cos(α + pitch) / k_z`.
#[test]
fn on_a_slope_the_upper_volume_leans_downhill_by_the_weights_component() {
    let slope = Slope { angle: 5f64.to_radians(), fall_direction: 0.0 };
    let params = BodyParameters { slope, ..stiff() };
    let mut body = undeflected(design_body(params));
    drive(&mut body, |_| Motion::default(), 1.0, 1.0, H);
    let (g, k) = (Robot::design().g, UpperVolumeSprings::default());
    let tilt = slope.angle + body.pitch();
    let [dx, _, dz] = body.delta();
    println!("5 deg slope: delta_x = {dx:.4e} m, delta_z = {dz:.4e} m");
    assert_rel(dx, M_m * g * tilt.sin() / k.k_x, 0.005);
    assert_rel(dz, -M_m * g * tilt.cos() / k.k_z, 1e-3);
    // The chassis's own pitch onto the castor (5.4 mrad here) adds 6 % to
    // the slope's 5°.
    assert_rel(dx, M_m * g * slope.angle.sin() / k.k_x, 0.08);
}

/// Under a steady ramp at 1 m/s² the upper volume lags by `M_m a / k_x`,
/// less the weight's lean `g sin(pitch)`: `δ = K⁻¹ Rᵀ M_m (g − a)`.
#[test]
fn under_a_steady_acceleration_the_upper_volume_lags_by_m_a_over_k() {
    let a = 1.0;
    let mut body = design_body(stiff());
    drive(&mut body, accelerating(a), 1.0, 0.5, H);
    let (g, k) = (Robot::design().g, UpperVolumeSprings::default());
    let [dx, _, dz] = body.delta();
    let expected = M_m * (g * body.pitch().sin() - a) / k.k_x;
    println!("1 m/s2: delta_x = {dx:.4e} m (expected {expected:.4e}), delta_z = {dz:.4e} m");
    assert_rel(dx, expected, 0.03);
    assert_rel(dz, -M_m * g / k.k_z, 1e-3);
    assert_rel(body.v(), a * 0.5, 0.01);
}

/// The thesis's point: "during acceleration and deceleration phases the
/// position of the centre of mass of the upper volume can slightly change,
/// changing the repartition of the total weight on the contact points".
/// With the same stiffness on every axis it does not: `δ` is parallel to
/// the apparent gravity `g − a`, so the upper volume's apparent weight
/// acts along the same line as when rigid. Soft horizontal springs break
/// that: the pitch balance about the wheels' contact line moves
/// `ΔF_c = M_m (g δ_x − a δ_z) / x_c` from the castor (at `x_c`) to the
/// wheels.
#[test]
fn soft_horizontal_springs_move_weight_off_the_castor_while_accelerating() {
    // Test 4's ramp; at twice it the rigid robot's castor lifts.
    let a = 0.25;
    let run = |params: BodyParameters| {
        let mut body = design_body(params);
        drive(&mut body, accelerating(a), 1.0, 1.0, H);
        body
    };
    // Well damped: the soft axis's 4.7 Hz is near the castor's 5 Hz pitch.
    let springs = |k_x: f64| {
        on_springs(UpperVolumeSprings { k_x, zeta: 0.5, ..UpperVolumeSprings::default() })
    };
    let rigid = run(BodyParameters::default());
    let even = run(springs(5e5));
    let soft = run(springs(5e4));
    let x_c = {
        let robot = Robot::design();
        let castors = castor::CastorGeometry::new(&robot, CastorLayout::Merged, 0.19);
        castors.wheel(0, 0.0).0.x
    };
    let g = Robot::design().g;
    let shift = |b: &Body| {
        let [dx, _, dz] = b.delta();
        M_m * (g * dx - a * dz) / x_c
    };
    let (d_even, d_soft) = (even.Fz_front() - rigid.Fz_front(), soft.Fz_front() - rigid.Fz_front());
    println!(
        "castor load at 0.25 m/s2: rigid {:.3} N; even springs {d_even:+.3} N (lever rule {:+.3}); soft k_x {d_soft:+.3} N (lever rule {:+.3})",
        rigid.Fz_front(),
        shift(&even),
        shift(&soft)
    );
    assert!(shift(&even).abs() < 0.05 && d_even.abs() < 0.1, "{d_even}");
    assert!(d_soft < -0.3, "{d_soft}");
    assert_rel(d_soft, shift(&soft), 0.1);
    // The whole weight stays on the contacts: the wheels take it.
    let sum = |b: &Body| b.Fz_L() + b.Fz_R() + b.Fz_front();
    assert_close(sum(&soft), sum(&rigid), 0.05);
}

/// Dropped clear of the ground with the undamped springs at their static
/// deflection, the upper volume and the chassis oscillate about each other
/// with gravity gone from their relative motion. Linearised (`ω = 0`),
/// with the chassis's mass `m'` and inertia `I'` about its mass centre and
/// the upper volume at `ρ` from it: `δ'' = −W K δ`,
/// `W = (1/M_m + 1/m') E − [ρ]× I'⁻¹ [ρ]×`, so `ω² = k eig(W)` for equal
/// springs. The vertical mode has the effective mass `1/W_zz`, about the
/// reduced mass `M_m m' / (M_m + m')` (6.8 kg: the 7.7 kg chassis moves
/// as much as the upper volume): 43 Hz, not the 14.8 Hz of the upper
/// volume on a fixed base.
#[test]
fn in_free_fall_the_two_bodies_oscillate_at_the_reduced_mass_frequency() {
    let params = on_springs(UpperVolumeSprings { zeta: 0.0, ..UpperVolumeSprings::default() });
    let mut body = design_body(params);
    body.state.r.z += 1.0;
    let k = params.springs.k_z;
    let (chassis, springs) = (body.model.chassis, body.model.springs.unwrap());
    assert_close(chassis.mass, 65.62 - M_m, 1e-9);
    let rho = springs.rest - chassis.centre;
    let cross = rho.cross_matrix();
    let W = Matrix3::identity() * (1.0 / M_m + 1.0 / chassis.mass)
        - cross * chassis.inertia_inv * cross;
    let eig = W.symmetric_eigen();
    let vertical = eig.eigenvectors.column_iter().map(|v| v.z.abs()).enumerate();
    let (i, _) = vertical.max_by(|a, b| a.1.total_cmp(&b.1)).unwrap();
    let f_expected = (k * eig.eigenvalues[i]).sqrt() / std::f64::consts::TAU;
    let reduced = M_m * chassis.mass / (M_m + chassis.mass);
    let f_reduced = (k / reduced).sqrt() / std::f64::consts::TAU;
    let M_eff = 1.0 / W[(2, 2)];

    // Upward zero crossings of δ_z, linearly interpolated.
    let steps = 300;
    let mut trace = Vec::with_capacity(steps);
    for _ in 0..steps {
        body.step(BodyInputs::default(), H).unwrap();
        trace.push(body.delta()[2]);
    }
    assert!(body.Fz_L() == 0.0 && body.Fz_front() == 0.0, "clear of the ground");
    let ups: Vec<f64> = (1..steps)
        .filter(|&j| trace[j - 1] < 0.0 && trace[j] >= 0.0)
        .map(|j| (j as f64 + trace[j - 1] / (trace[j - 1] - trace[j])) * H)
        .collect();
    let f = (ups.len() - 1) as f64 / (ups[ups.len() - 1] - ups[0]);
    let amplitude = trace.iter().fold(0.0f64, |m, d| m.max(d.abs()));
    println!(
        "free fall: {f:.3} Hz over {} periods; expected {f_expected:.3} Hz (M_eff = {M_eff:.3} kg), reduced mass {reduced:.3} kg: {f_reduced:.3} Hz; amplitude {amplitude:.3e} m",
        ups.len() - 1
    );
    assert_rel(f, f_expected, 0.005);
    assert_rel(f_expected, f_reduced, 0.05);
    // Undamped, the swing keeps the static deflection's size.
    assert_rel(amplitude, M_m * Robot::design().g / k, 0.02);
}

/// Ch. 5 test 4 (24.49 s, the inverse model's torques open loop) with the
/// default springs ends within the bounds of the ch. 5 agreement
/// (`orchestrator/cli/tests/validation_ch5.rs`: 10 mm, 0.02°), next to the
/// rigid body's end.
#[test]
fn test_4_on_the_springs_ends_within_the_ch5_bounds() {
    let profile = crate::trajectory::Profile::test4();
    let end = |params: BodyParameters| {
        let mut body = design_body(params);
        drive(&mut body, |t| profile.motion(t), 1.0, profile.duration(), H);
        body
    };
    let nominal = profile.pose(profile.duration());
    let (rigid, springs) = (end(BodyParameters::default()), end(stiff()));
    let error = |b: &Body| (b.x() - nominal.x).hypot(b.y() - nominal.y);
    let heading = |b: &Body| (b.psi() - nominal.psi).to_degrees().abs();
    let apart = (rigid.x() - springs.x()).hypot(rigid.y() - springs.y());
    println!(
        "test 4: rigid ends {:.4e} m, {:.4e} deg off; on the springs {:.4e} m, {:.4e} deg; {apart:.3e} m apart",
        error(&rigid),
        heading(&rigid),
        error(&springs),
        heading(&springs)
    );
    assert!(error(&springs) <= 0.010 && heading(&springs) <= 0.02);
    // Stiff springs change the path by far less than the budget's terms.
    assert!(apart < 1e-3, "{apart}");
}
