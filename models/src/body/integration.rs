//! One communication step of the forward model, and its errors.
//!
//! [`Body::step`] holds the inputs over a communication step `h` and
//! integrates with the Bogacki–Shampine 3(2) pair of `bogacki_shampine`
//! (why that method, and why by hand, is in its module doc). The contacts
//! make the problem mildly stiff: the stiction branch of the friction law is
//! a damper of `1.5 μ_s F_n / v_s ≈ 27 kN·s/m` at each driving wheel, which
//! couples spin and chassis at about −2100 1/s, and the contact's vertical
//! modes are at −130…−200 1/s (contact module). The pair is stable to `h |λ|
//! ≈ 2.5`, i.e. to steps of 0.9–1.2 ms as the wheel loads vary, so a 1 ms
//! communication step takes one or two internal steps (1.4 on test 4).
//! With castor friction on, the swivel's stiction (`1.5 μ_s F_n b_c² /
//! (v_s I_czz) ≈ 7400 1/s`, the same with four castors: each has half the
//! load and half the inertia) brings the steps down to about 0.32 ms. The
//! step size is carried from one communication step to the next. The attitude
//! quaternion is renormalised after every communication step, and the
//! right-hand side uses the normalised quaternion for the rotation (its
//! norm's drift inside a step has no effect on the physics).
//!
//! A communication step costs the first stage at its start (the inputs
//! have changed) and three evaluations per internal step; the last of them
//! is at the end state, and the outputs are read from it, so no evaluation
//! is made for them (`Body::refresh_with`).
//!
//! Tolerances ([`BodyParameters::rtol`], [`BodyParameters::atol`]):
//! `rtol = 1e-6`, `atol = 1e-8` (positions in m, velocities in m/s, angles
//! in rad). The steps they allow are longer than those the communication
//! step (`h_max = h`) and stability already impose, so the results hardly
//! depend on them: halving both moves the end pose of a 10 s run of ch. 5
//! test 4 (1 ms steps, inverse-model torques) by 4e-13 m, and test 4's
//! end point is within a few nanometres of Hairer's DOPRI5's at tight
//! tolerances (`tests_integrator`).
//!
//! `step` counts accepted and rejected steps and right-hand-side
//! evaluations ([`Body::stats`]), the first stage of each communication
//! step included.
//!
//! # Errors
//!
//! A non-finite input or step size, a failed integration (which a NaN in
//! the right-hand side causes), a non-finite state after a step, or a
//! penetration beyond [`BodyParameters::max_penetration`] (5 cm, a hundred
//! times the static ones) is an `Err` that names the quantity and the time;
//! the body then keeps the state it had before the step, so its outputs are
//! never garbage.

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use super::bogacki_shampine::{self, Tolerances};
use super::dynamics::Eval;
use super::ground_loads::{CastorLoads, WheelLoads};
use super::state::{self, with_len};
use super::{Body, State};

/// Most internal steps in one communication step before it is an error.
const MAX_STEPS: u32 = 100_000;

/// The inputs, held over a communication step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct BodyInputs {
    /// Torque on the left wheel \[N·m\] (wheel side), positive forward.
    pub tau_L: f64,
    /// Torque on the right wheel \[N·m\].
    pub tau_R: f64,
    /// Scale of the driving wheels' friction \[1\] (1: table 3.11's).
    pub mu_scale: f64,
}

impl Default for BodyInputs {
    /// No torque, full grip.
    fn default() -> Self {
        Self { tau_L: 0.0, tau_R: 0.0, mu_scale: 1.0 }
    }
}

impl BodyInputs {
    /// Finite torques, `mu_scale` finite and `>= 0`; the error names the
    /// input and the time `t` \[s\].
    fn validate(&self, t: f64) -> Result<(), String> {
        for (name, value) in [("tau_L", self.tau_L), ("tau_R", self.tau_R)] {
            if !value.is_finite() {
                return Err(format!("input {name} = {value} at t = {t} s is not finite"));
            }
        }
        if !(self.mu_scale.is_finite() && self.mu_scale >= 0.0) {
            return Err(format!(
                "input mu_scale = {} at t = {t} s must be finite and >= 0",
                self.mu_scale
            ));
        }
        Ok(())
    }
}

/// The ground loads at the end of the last communication step, for the
/// next step's first stage: the inputs change between steps, the loads
/// need not. The refresh after a step renormalises the quaternion (which
/// moves nothing, `Model::rotation`) and turns kinematic castors to their
/// new headings; so the wheels' loads hold at the next start unless
/// `mu_scale` changed, the castors' unless they were turned (always with
/// castor friction on, where nothing turns them but the integration). Any
/// other change of the state fails the comparison, and the loads are
/// computed anew; a snapshot keeps them with its state, so a restored one
/// steps as the original did.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub(super) struct LastLoads {
    /// The state they were computed at, its quaternion normalised.
    at: State,
    mu_scale: f64,
    wheels: WheelLoads,
    castors: CastorLoads,
}

impl LastLoads {
    /// The wheels' and the castors' loads that hold at state `s` with
    /// `mu_scale`.
    pub(super) fn holding(
        &self,
        s: &State,
        mu_scale: f64,
    ) -> (Option<&WheelLoads>, Option<&CastorLoads>) {
        let a = &self.at;
        let chassis = (a.r, a.q, a.v, a.w) == (s.r, s.q, s.v, s.w);
        let wheels = chassis && a.spin == s.spin && self.mu_scale == mu_scale;
        let castors = chassis && (a.swivel, a.swivel_rate) == (s.swivel, s.swivel_rate);
        (wheels.then_some(&self.wheels), castors.then_some(&self.castors))
    }
}

/// What one communication step's integration did.
struct Counts {
    /// The step to try first in the next \[s\].
    h_next: f64,
    accepted: u32,
    rejected: u32,
    /// Right-hand-side evaluations, the first stage included.
    evaluations: u32,
}

/// Integrator work since the start.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct BodyStats {
    /// Communication steps taken.
    pub communication_steps: u64,
    /// Accepted internal steps.
    pub accepted_steps: u64,
    /// Rejected internal steps.
    pub rejected_steps: u64,
    /// Right-hand-side evaluations by the integrator.
    pub rhs_evaluations: u64,
}

impl Body {
    /// Integrates over one communication step of `h` \[s\] with `inputs`
    /// held. On error the body keeps the state it had (module doc).
    pub fn step(&mut self, inputs: BodyInputs, h: f64) -> Result<(), String> {
        inputs.validate(self.t)?;
        if !(h.is_finite() && h > 0.0) {
            return Err(format!("step size h = {h} s at t = {} s must be > 0", self.t));
        }
        let t_end = self.t + h;
        let m = &self.model;
        let (state, end, stats) = with_len!(m.castors.layout, m.has_springs(), m.towed.is_some(), S, T => {
            self.integrate::<S, T>(inputs, t_end, h)?
        });
        let saved = (self.state, self.t, self.out, self.h_next);
        self.state = state;
        self.t = t_end;
        self.h_next = stats.h_next;
        if let Err(e) = self.refresh_with(&inputs, &end) {
            (self.state, self.t, self.out, self.h_next) = saved;
            return Err(e);
        }
        let mut at = state;
        at.q = at.q.normalize(); // as `refresh_with` normalised it
        let (mu_scale, wheels, castors) = (inputs.mu_scale, end.wheels, end.castors);
        self.last = Some(LastLoads { at, mu_scale, wheels, castors });
        self.stats.communication_steps += 1;
        self.stats.accepted_steps += u64::from(stats.accepted);
        self.stats.rejected_steps += u64::from(stats.rejected);
        self.stats.rhs_evaluations += u64::from(stats.evaluations);
        Ok(())
    }

    /// The pair from the current state to `t_end` with `inputs` held and
    /// steps of at most `h` \[s\], on the state vector of length `S` (the
    /// layout's): the end state, the evaluation there, and the
    /// integrator's counts (the first stage included).
    fn integrate<const S: usize, const T: bool>(
        &self,
        inputs: BodyInputs,
        t_end: f64,
        h: f64,
    ) -> Result<(State, Eval, Counts), String> {
        let p = self.model.params;
        let y0: SVector<f64, S> = self.state.to_vector::<S, T>();
        let (wheels, castors) = match &self.last {
            Some(last) => last.holding(&self.state, inputs.mu_scale),
            None => (None, None),
        };
        let mut last = self.model.evaluate_reusing::<S, T>(&y0, &inputs, wheels, castors);
        let dy0 = last.rates.to_vector::<S, T>();
        let f = |y: &SVector<f64, S>| {
            last = self.model.evaluate::<S, T>(y, &inputs);
            last.rates.to_vector::<S, T>()
        };
        let tol = Tolerances { rtol: p.rtol, atol: p.atol, max_steps: MAX_STEPS };
        let reached =
            bogacki_shampine::integrate(f, y0, dy0, (self.t, t_end), (self.h_next, h), tol)
                .map_err(|e| self.diagnose(&inputs, &e))?;
        let counts = Counts {
            h_next: reached.h_next,
            accepted: reached.accepted,
            rejected: reached.rejected,
            evaluations: reached.evaluations + 1,
        };
        Ok((State::from_vector::<S, T>(&reached.y), last, counts))
    }

    /// The error for a failed integration from the current state: the
    /// integrator's reason and the first non-finite rate there, if any.
    fn diagnose(&self, inputs: &BodyInputs, reason: &str) -> String {
        let blocks = self.model.blocks();
        let n = blocks.len();
        let mut rates = [0.0; state::MAX_LEN];
        let e = self.model.evaluate_state(&self.state, inputs);
        e.rates.write(&mut rates[..n], blocks);
        let culprit = match rates[..n].iter().position(|v| !v.is_finite()) {
            Some(i) => {
                let name = state::name(self.model.castors.layout, blocks, i);
                format!("; the rate of the {name} is {}", rates[i])
            }
            None => String::new(),
        };
        format!("integration failed in the step from t = {} s: {reason}{culprit}", self.t)
    }
}
