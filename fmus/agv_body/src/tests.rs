//! The unit through its variable table: its parameters, inputs and outputs
//! against the model, bad values refused by name, and a clone and a serde
//! round trip stepping bit for bit.
use super::*;

fn get(m: &AgvBodyFmu, name: &str) -> f64 {
    fmi2::model::get_real(m, name).unwrap()
}

fn get_bool(m: &AgvBodyFmu, name: &str) -> bool {
    fmi2::model::get_boolean(m, name).unwrap()
}

fn set(m: &mut AgvBodyFmu, name: &str, value: f64) {
    fmi2::model::set_real(m, name, value).unwrap()
}

fn steps(m: &mut AgvBodyFmu, n: usize, h: f64) {
    let mut warnings = Vec::new();
    let t0 = m.body.time();
    for i in 0..n {
        m.do_step(t0 + i as f64 * h, h, &mut warnings).unwrap();
    }
}

/// All outputs, bit for bit.
fn outputs(m: &AgvBodyFmu) -> Vec<u64> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == fmi2::schema::Causality::Output)
        .map(|v| match v.type_name() {
            "Boolean" => u64::from(get_bool(m, v.name)),
            _ => get(m, v.name).to_bits(),
        })
        .collect()
}

#[test]
fn table_is_valid() {
    fmi2::model::check_table::<AgvBodyFmu>().unwrap();
}

#[test]
fn at_rest_the_normal_forces_are_the_adams_models() {
    let mut m = AgvBodyFmu::default();
    m.initialize().unwrap();
    steps(&mut m, 1000, 1e-3);
    // Ch. 5 test 1: the Adams model, with the castors, has 296.72 /
    // 313.29 / 33.5 N.
    for (name, adams) in [("Fz_L", 296.72), ("Fz_R", 313.29), ("Fz_front", 33.5)] {
        assert!((get(&m, name) - adams).abs() < 0.5, "{name} = {}", get(&m, name));
    }
    assert!(get(&m, "v").abs() < 1e-4 && get(&m, "x").abs() < 1e-4);
    assert!(!get_bool(&m, "wheel_lifted") && !get_bool(&m, "tipped_over"));
}

/// The prototype set through the unit's parameters stands as the
/// inverse model with the same robot says: the castor that touches is
/// the rear one (table 6.3's mass centre is 4.3 mm behind the base's),
/// trailing outward, at L1 + b_c, and the 0.5 mm lift tilts the robot
/// back onto it, less the contacts' static penetrations. The models
/// share the masses and that geometry; what the inverse model lacks is
/// the wheels' width (about 0.1 N, the body module's statics test).
#[test]
fn the_prototype_through_the_parameters_stands_as_the_inverse_model_says() {
    use agv_models::environment::{Slope, Tow};
    use agv_models::inverse::InverseModel;
    use agv_models::kinematics::Motion;
    use agv_models::robot::QUANTITIES;

    let proto = Robot::prototype();
    let mut m = AgvBodyFmu::default();
    let mut count = 0;
    for q in QUANTITIES {
        if fmi2::model::variable::<AgvBodyFmu>(q.name).is_ok() {
            set(&mut m, q.name, (q.get)(&proto));
            count += 1;
        }
    }
    // g; the driving wheel's 6; the castor's 10; the base's 6; the upper
    // volume's 5; the hitch's 3; the ratio and 3 inertias; the vertical
    // friction's 3; two contacts of 8.
    assert_eq!(count, 1 + 6 + 10 + 6 + 5 + 3 + 4 + 3 + 2 * 8);
    m.initialize().unwrap();
    steps(&mut m, 1000, 1e-3);

    let rest = InverseModel::new(&proto).solve(
        &Motion::default(),
        Slope::default().gravity(proto.g, 0.0),
        &Tow::default(),
    );
    let f = rest.forces;
    let (fz_l, fz_r, fz_rear) = (get(&m, "Fz_L"), get(&m, "Fz_R"), get(&m, "Fz_rear"));
    assert!((fz_l - f.f_c1[2]).abs() < 0.1, "{fz_l} vs {}", f.f_c1[2]);
    assert!((fz_r - f.f_c2[2]).abs() < 0.1, "{fz_r} vs {}", f.f_c2[2]);
    assert!(!rest.castor_front);
    assert_eq!(get(&m, "Fz_front"), 0.0);
    assert!((fz_rear - f.f_t3z).abs() < 0.05, "{fz_rear} vs {}", f.f_t3z);

    // Nose up (pitch is positive nose down) by the lift and the contacts'
    // static penetrations over the rear castor's arm.
    let (c, wc, cc) = (proto.castor, proto.wheel_contact, proto.castor_contact);
    let delta_w = 0.5 * (wc.static_penetration(fz_l) + wc.static_penetration(fz_r));
    let theta = (c.lift - delta_w + cc.static_penetration(fz_rear)) / (c.L1 + c.b_c);
    let pitch = -get(&m, "pitch");
    assert!((pitch / theta - 1.0).abs() < 0.05, "{pitch} vs {theta}");
    // The whole weight, castors included.
    let weight = proto.M_with_castors() * proto.g;
    assert!((fz_l + fz_r + fz_rear - weight).abs() < 0.01);
}

#[test]
fn four_castors_share_the_merged_front_castors_load() {
    let mut merged = AgvBodyFmu::default();
    merged.initialize().unwrap();
    steps(&mut merged, 1000, 1e-3);
    // Merged: each real castor of the front pair reads half.
    let front = get(&merged, "Fz_front");
    assert_eq!(get(&merged, "Fz_FL"), 0.5 * front);
    assert_eq!(get(&merged, "Fz_FR"), 0.5 * front);
    assert_eq!((get(&merged, "Fz_RL"), get(&merged, "Fz_RR")), (0.0, 0.0));

    let mut m = AgvBodyFmu::default();
    fmi2::model::set_boolean(&mut m, "four_castors", true).unwrap();
    assert!(get_bool(&m, "four_castors"));
    assert_eq!(get(&m, "castor_y"), 0.19);
    m.initialize().unwrap();
    steps(&mut m, 1000, 1e-3);
    let (fl, fr) = (get(&m, "Fz_FL"), get(&m, "Fz_FR"));
    assert_eq!(get(&m, "Fz_front"), fl + fr);
    assert_eq!((get(&m, "Fz_RL"), get(&m, "Fz_RR"), get(&m, "Fz_rear")), (0.0, 0.0, 0.0));
    // The right one carries more (y_m < 0); the pair what the merged
    // castor does, within 1 % (the pair pitches the chassis less).
    assert!(fr > fl && fl > 15.0, "{fl} {fr}");
    assert!(((fl + fr) / front - 1.0).abs() < 0.01, "{} vs {front}", fl + fr);
    let weight = 65.62 * 9.81;
    let sum = get(&m, "Fz_L") + get(&m, "Fz_R") + fl + fr;
    assert!((sum / weight - 1.0).abs() < 1e-5, "{sum}");
}

#[test]
fn the_initial_pose_is_a_parameter() {
    let mut m = AgvBodyFmu::default();
    set(&mut m, "x0", 1.5);
    set(&mut m, "y0", -2.0);
    set(&mut m, "psi0", 0.7);
    // Before initialization: the default body at the origin.
    assert!(get(&m, "x").abs() < 1e-12);
    m.initialize().unwrap();
    assert!((get(&m, "x") - 1.5).abs() < 1e-9);
    assert!((get(&m, "y") + 2.0).abs() < 1e-9);
    assert!((get(&m, "psi") - 0.7).abs() < 1e-9);
}

#[test]
fn bad_parameters_are_refused_by_name() {
    let bad = [
        ("rtol", 0.0),
        ("atol", -1.0),
        ("upper_volume.M_m", -1.0),
        ("x0", f64::NAN),
        ("castor_y", 0.0),
        ("k_x", 0.0),
        ("k_z", f64::INFINITY),
        ("zeta_spring", -0.1),
    ];
    for (name, value) in bad {
        let mut m = AgvBodyFmu::default();
        set(&mut m, name, value);
        let err = m.initialize().unwrap_err();
        assert!(err.contains(name), "{name}: {err}");
    }
}

#[test]
fn a_bad_input_is_the_steps_error() {
    let mut m = AgvBodyFmu::default();
    m.initialize().unwrap();
    set(&mut m, "tau_L", f64::NAN);
    let err = m.do_step(0.0, 1e-3, &mut Vec::new()).unwrap_err();
    assert!(err.contains("tau_L"), "{err}");
    assert_eq!(m.body.time(), 0.0);
}

#[test]
fn torques_drive_it_forward() {
    let mut m = AgvBodyFmu::default();
    m.initialize().unwrap();
    set(&mut m, "tau_L", 3.0);
    set(&mut m, "tau_R", 3.0);
    steps(&mut m, 200, 1e-3);
    assert!(get(&m, "v") > 0.01, "v = {}", get(&m, "v"));
    assert!(get(&m, "omega_L") > 0.1 && get(&m, "omega_R") > 0.1);
}

#[test]
fn a_clone_and_a_serde_round_trip_step_bit_identically() {
    // Both layouts (19 and 23 states), the four swivels as states.
    for four in [false, true] {
        let mut m = AgvBodyFmu::default();
        fmi2::model::set_boolean(&mut m, "four_castors", four).unwrap();
        fmi2::model::set_boolean(&mut m, "castor_friction", four).unwrap();
        m.initialize().unwrap();
        set(&mut m, "tau_L", 4.0);
        set(&mut m, "tau_R", 2.0);
        steps(&mut m, 50, 1e-3);
        let mut clone = m.clone();
        let bytes = postcard::to_stdvec(&m).unwrap();
        let mut restored: AgvBodyFmu = postcard::from_bytes(&bytes).unwrap();
        for x in [&mut m, &mut clone, &mut restored] {
            steps(x, 50, 1e-3);
        }
        assert_eq!(outputs(&m), outputs(&clone));
        assert_eq!(outputs(&m), outputs(&restored));
        assert_eq!(m.body.state(), restored.body.state());
        // Turning right: the front castors swing right, the rear ones left
        // (hanging, with friction on, only by their inertia).
        let swivel = m.body.swivel();
        let (front, rear) = swivel.split_at(swivel.len() / 2);
        assert_eq!(front.len(), if four { 2 } else { 1 });
        assert!(front.iter().all(|b| *b < -0.01) && rear.iter().all(|b| *b > 0.0), "{swivel:?}");
    }
}

/// The springs through the unit: off, the deflections read 0 and the
/// body is the rigid one bit for bit; on, the upper volume sits
/// `M_m g / k_z` low at rest, the loads those of the rigid body, and
/// a clone and a serde round trip step as the original.
#[test]
fn the_upper_volume_springs_are_an_option() {
    let settled = |springs: bool, k_z: f64| {
        let mut m = AgvBodyFmu::default();
        fmi2::model::set_boolean(&mut m, "upper_volume_springs", springs).unwrap();
        set(&mut m, "k_z", k_z);
        m.initialize().unwrap();
        steps(&mut m, 500, 1e-3);
        m
    };
    let rigid = settled(false, 2e5);
    let plain = settled(false, 5e5);
    assert_eq!(outputs(&rigid), outputs(&plain), "k_z means nothing when rigid");
    for name in ["delta_x", "delta_y", "delta_z"] {
        assert_eq!(get(&rigid, name), 0.0);
    }
    let mut m = settled(true, 2e5);
    assert!(get_bool(&m, "upper_volume_springs"));
    assert_eq!((get(&m, "k_x"), get(&m, "zeta_spring")), (5e5, 0.2));
    let expected = -57.9 * 9.81 / 2e5;
    let dz = get(&m, "delta_z");
    assert!((dz / expected - 1.0).abs() < 1e-3, "{dz} vs {expected}");
    for name in ["Fz_L", "Fz_R", "Fz_front"] {
        let (on, off) = (get(&m, name), get(&rigid, name));
        assert!((on - off).abs() < 0.1, "{name}: {on} vs {off}");
    }
    set(&mut m, "tau_L", 3.0);
    set(&mut m, "tau_R", 3.0);
    steps(&mut m, 20, 1e-3);
    let mut clone = m.clone();
    let mut restored: AgvBodyFmu = postcard::from_bytes(&postcard::to_stdvec(&m).unwrap()).unwrap();
    for x in [&mut m, &mut clone, &mut restored] {
        steps(x, 50, 1e-3);
    }
    assert_eq!(outputs(&m), outputs(&clone));
    assert_eq!(outputs(&m), outputs(&restored));
    // Accelerating forward, the upper volume lags.
    assert!(get(&m, "delta_x") < 0.0, "{}", get(&m, "delta_x"));
}
