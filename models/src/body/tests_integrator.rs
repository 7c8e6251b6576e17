//! The integrator against an independent one: the same model and
//! communication steps integrated by Hairer's DOPRI5 (the `ode_solvers`
//! crate, the body's integrator before `bogacki_shampine`) at tight
//! tolerances. Test 4's end point, driven by the inverse model's torques
//! as in the body benchmark, for each model option the benchmark runs.

use nalgebra::{SVector, Vector3};
use ode_solvers::{Dopri5, OutputType, System};

use super::castor::CastorLayout;
use super::dynamics::Model;
use super::state::with_len;
use super::tests::H;
use super::*;
use crate::cart::Cart;
use crate::environment::{Slope, Tow};
use crate::inverse::InverseModel;
use crate::kinematics::Pose;
use crate::robot::Robot;
use crate::testing::assert_rel;
use crate::trajectory::Profile;

/// The model's right-hand side as `ode_solvers` sees it (`T`: a towed
/// truck's states).
struct Rhs<'a, const T: bool> {
    model: &'a Model,
    inputs: BodyInputs,
}

impl<const S: usize, const T: bool> System<f64, SVector<f64, S>> for Rhs<'_, T> {
    fn system(&self, _t: f64, y: &SVector<f64, S>, dy: &mut SVector<f64, S>) {
        *dy = self.model.evaluate::<S, T>(y, &self.inputs).rates.to_vector::<S, T>();
    }
}

/// One communication step of `h` by DOPRI5 at `rtol = 1e-10`, `atol =
/// 1e-12`, then the body's own refresh (renormalisation, castor headings,
/// outputs), as `Body::step` does with its integrator.
fn dopri5_step(body: &mut Body, inputs: BodyInputs, h: f64) {
    fn integrate<const S: usize, const T: bool>(body: &Body, inputs: BodyInputs, h: f64) -> State {
        let rhs = Rhs::<T> { model: &body.model, inputs };
        let y0: SVector<f64, S> = body.state.to_vector::<S, T>();
        let (t, t_end) = (body.t, body.t + h);
        let mut solver = Dopri5::from_param(
            rhs,
            t,
            t_end,
            h,
            y0,
            1e-10,
            1e-12,
            0.9,
            0.04,
            0.2,
            10.0,
            h,
            h,
            100_000,
            u32::MAX,
            OutputType::Sparse,
        );
        solver.integrate().unwrap();
        State::from_vector::<S, T>(solver.y_out().last().unwrap())
    }
    let m = &body.model;
    body.state = with_len!(m.castors.layout, m.has_springs(), m.towed.is_some(), S, T => {
        integrate::<S, T>(body, inputs, h)
    });
    body.t += h;
    body.refresh(&inputs).unwrap();
}

/// Test 4 (24.49 s) under the inverse model's torques, each communication
/// step by `step`; the end point of the logic centre \[m\].
fn test_4(params: BodyParameters, step: impl Fn(&mut Body, BodyInputs)) -> Pose {
    let profile = Profile::test4();
    let inverse = InverseModel::new(&Robot::design());
    let mut body = Body::new(&Robot::design(), params, Pose::default()).unwrap();
    let steps = (profile.duration() / H).round() as usize;
    for k in 0..steps {
        let t = k as f64 * H;
        let g = Slope::default().gravity(9.81, profile.pose(t).psi);
        let s = inverse.solve(&profile.motion(t), g, &Tow::default());
        step(&mut body, BodyInputs { tau_L: s.tau_L, tau_R: s.tau_R, mu_scale: 1.0 });
    }
    body.pose()
}

#[test]
fn test_4_ends_where_dopri5_at_tight_tolerances_ends() {
    let springs = UpperVolumeSprings { enabled: true, ..Default::default() };
    let cases = [
        ("merged castors", BodyParameters::default()),
        (
            "four castors",
            BodyParameters { castor_layout: CastorLayout::Four, ..Default::default() },
        ),
        ("castor friction", BodyParameters { castor_friction: true, ..Default::default() }),
        ("upper volume springs", BodyParameters { springs, ..Default::default() }),
        (
            "260 kg truck",
            BodyParameters {
                cart: Cart { m_L: 260.0, I_Lzz: 45.07, ..Cart::NONE },
                ..Default::default()
            },
        ),
    ];
    for (name, params) in cases {
        let ours = test_4(params, |body, u| body.step(u, H).unwrap());
        let reference = test_4(params, |body, u| dopri5_step(body, u, H));
        let apart = (ours.x - reference.x).hypot(ours.y - reference.y);
        println!(
            "{name}: end ({:.6}, {:.6}) m, {apart:.2e} m from DOPRI5's, heading {:.2e} rad apart",
            ours.x,
            ours.y,
            ours.psi - reference.psi
        );
        // The bound for the new integrator: 1e-6 m.
        assert!(apart < 1e-6, "{name}: {apart} m");
        assert!((ours.psi - reference.psi).abs() < 1e-6, "{name}");
    }
}

/// The first stage of a step reuses the last step's end loads (module doc
/// of `integration`): they must be those a fresh evaluation finds at the
/// new start, and be refused where they no longer hold.
#[test]
fn the_loads_kept_from_the_last_step_are_those_at_the_next_start() {
    let close = |a: &Vector3<f64>, b: &Vector3<f64>| (a - b).norm() <= 1e-12 * b.norm().max(1.0);
    for castor_friction in [false, true] {
        let params = BodyParameters { castor_friction, ..Default::default() };
        let mut body = Body::new(&Robot::design(), params, Pose::default()).unwrap();
        let inputs = BodyInputs { tau_L: 3.0, tau_R: 2.0, mu_scale: 1.0 };
        for _ in 0..300 {
            body.step(inputs, H).unwrap();
        }
        let fresh = body.model.evaluate_state(&body.state, &inputs);
        let last = body.last.unwrap();
        let (wheels, castors) = last.holding(&body.state, 1.0);
        let wheels = wheels.expect("the refresh does not move the wheels");
        assert!(
            close(&wheels.force, &fresh.wheels.force)
                && close(&wheels.moment, &fresh.wheels.moment)
        );
        for i in 0..2 {
            assert_rel(wheels.M_axle[i], fresh.wheels.M_axle[i], 1e-12);
        }
        match castors {
            // Nothing but the integration turns a castor with friction.
            Some(c) => {
                assert!(castor_friction);
                assert!(
                    close(&c.force, &fresh.castors.force)
                        && close(&c.moment, &fresh.castors.moment)
                );
            }
            // The refresh turned the kinematic castors of a moving robot.
            None => assert!(!castor_friction && body.v() > 0.05, "v = {}", body.v()),
        }
        // Another grip, or a state set from outside: computed anew.
        assert!(last.holding(&body.state, 0.5).0.is_none());
        let mut moved = body.state;
        moved.r.x += 1e-9;
        assert_eq!(last.holding(&moved, 1.0), (None, None));
    }
}
