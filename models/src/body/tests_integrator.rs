//! The integrator against an independent one: the same model and
//! communication steps integrated by Hairer's DOPRI5 (the `ode_solvers`
//! crate, the body's integrator before `bogacki_shampine`) at tight
//! tolerances. Test 4's end point, driven by the inverse model's torques
//! as in the body benchmark, for each model option the benchmark runs.

use nalgebra::SVector;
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
use crate::trajectory::Profile;

/// The model's right-hand side as `ode_solvers` sees it.
struct Rhs<'a> {
    model: &'a Model,
    inputs: BodyInputs,
}

impl<const S: usize> System<f64, SVector<f64, S>> for Rhs<'_> {
    fn system(&self, _t: f64, y: &SVector<f64, S>, dy: &mut SVector<f64, S>) {
        *dy = self.model.evaluate(y, &self.inputs).rates.to_vector();
    }
}

/// One communication step of `h` by DOPRI5 at `rtol = 1e-10`, `atol =
/// 1e-12`, then the body's own refresh (renormalisation, castor headings,
/// outputs), as `Body::step` does with its integrator.
fn dopri5_step(body: &mut Body, inputs: BodyInputs, h: f64) {
    fn integrate<const S: usize>(body: &Body, inputs: BodyInputs, h: f64) -> State {
        let rhs = Rhs { model: &body.model, inputs };
        let y0: SVector<f64, S> = body.state.to_vector();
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
        State::from_vector(solver.y_out().last().unwrap())
    }
    body.state = with_len!(body.model.castors.layout, body.model.has_springs(), S => {
        integrate::<S>(body, inputs, h)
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
