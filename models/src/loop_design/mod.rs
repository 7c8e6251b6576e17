//! Speed-controller design on the simplified motor model (thesis ch.
//! 7.2–7.4, eq. 7.18–7.30): the plant, the requirement figures of the
//! specification, and the analysis and synthesis of a controller in
//! continuous time and sampled at `Ts`.
//!
//! # Map
//!
//! ```text
//! plant_model   what the analysis needs of a plant (V_a → φ' as a SISO state space)
//! plant         G_w(s) of eq. 7.18–7.19 (circuit form, or the factored form of tables 7.2–7.3)
//! robot_plant   the co-simulated drive train (motors, gearboxes, AgvBody) linearised at cruise
//! requirements  Specification (eq. 7.20–7.23) → Requirements (eq. 7.22, 7.25–7.28)
//! continuous    L(s) = C(s) G_w(s) and its closed loop
//! sampled       C(z) by Tustin at Ts, G_w(z) by zero-order hold, the motor between samples
//! analysis      the figures of a loop: frequency, step, ramp
//! frequency     crossover, margins, |S| and |T| peaks, Bode data
//! response      exact time responses and their figures
//! measured      the same figures read off a recorded run (a co-simulation's rows)
//! nichols       the |S| = S_p and |T| = T_p loci
//! report        continuous and sampled side by side, pass/fail, margins, Markdown table
//! synthesis     the controller of widest worst margin when sampled, or the Ts that allows one
//! state_space   SISO state-space operations (feedback, ZOH, polynomials)
//! bracket, simplex   the one-dimensional searches and Nelder–Mead they use
//! ```
//!
//! The controller itself, `C(s) = K/s · Π (1 + s/z_i)/(1 + s/p_i)`, its
//! realisation and its discretisation are [`crate::speed_controller`]'s.
//!
//! # Thesis against this module (tables 7.2–7.3)
//!
//! Continuous loop, `J_t = 8.077·10⁻⁴ kg·m²`, table 7.1 (tests in `tests`):
//!
//! ```text
//!                         thesis    eq. 7.18 (circuit)   factored plant
//! eq. 7.29  overshoot     51.7 %    52.25 %              45.8 %
//!           rise 0–100 %  0.009 s   0.0092 s             0.0108 s
//!           settling 2 %  0.122 s   0.1225 s             0.0833 s
//!           S_p           8.54 dB   12.72 dB             8.60 dB
//!           T_p           6.86 dB   11.22 dB             6.87 dB
//!           ω_c           181 rad/s 240.7 rad/s          180.9 rad/s
//!           GM            7.8 dB    3.33 dB              7.80 dB
//!           PM            27.5°     20.3°                27.5°
//! eq. 7.30  overshoot     0.02 %    0.0210 %             0.0210 %
//!           rise 0–100 %  0.511 s   0.5110 s             0.4865 s
//!           rise 10–90 %  -         0.1308 s             0.1251 s
//!           settling 2 %  0.237 s   0.2377 s             0.2284 s
//!           S_p           0.71 dB   0.585 dB             0.712 dB
//!           T_p           0.0018 dB 0.00179 dB           0.00180 dB
//!           ω_c           15.6 rad/s 15.64 rad/s         15.58 rad/s
//!           GM            31.9 dB   27.41 dB             31.89 dB
//!           PM            83.9°     86.36°               83.95°
//!           ramp error    -         15.95 rad/s after 1 s, 1 rad/s steady (R0 K_w / K)
//! ```
//!
//! Why they differ:
//!
//! - The thesis's step figures come from the motor circuit, eq. 7.18 as
//!   printed (its Simscape model), and they reproduce: eq. 7.30's settling
//!   and 0–100 % rise times within 0.3 %, eq. 7.29's overshoot within 1.1 %.
//! - Its margins, peaks and crossovers come from the factored plant `(1/K_w)
//!   / ((1 + τ_mec s)(1 + τ_arm s))` (the textbook form for `τ_mec ≫ τ_arm`,
//!   which is not the case here: 4.0 against 2.7 ms), and they reproduce on
//!   it to the printed digits but for eq. 7.29's `S_p` (8.60 against 8.54 dB,
//!   a grid reading in the thesis, we presume). On eq. 7.18 itself they are
//!   the middle column. The crossover and `T_p` of eq. 7.30 do not depend on
//!   the plant form.
//! - Eq. 7.30's overshoot, 0.0210 %, is printed with one digit (0.02
//!   covers 0.015–0.025). It is the creep of the lags' dipoles, closed-loop
//!   poles at 0.004 and 0.0004 rad/s next to the zeros, amplitude about `(z −
//!   p)/ω_c`; it peaks after 1 s and lasts hours, and does not depend on the
//!   plant.
//! - Table 7.3's rise time 0.511 s is 0–100 % (DESIGN §8), and it misses the
//!   0.2 s of eq. 7.23, which eq. 7.25 defines as a 0–100 % time; the
//!   10–90 % time, 0.131 s, would meet it.
//!
//! # Sampled at 50 ms
//!
//! The thesis checks the sampling rate only against Shannon (ch. 7.3). The
//! sampled loop of eq. 7.30 (Tustin, zero-order hold) has PM 47.3°, GM 8.2
//! dB, `S_p` 5.8 dB and 27 % overshoot (25 % at the samples): the motor
//! settles within a sample, so the held plant is a one-sample delay. No
//! controller of this form meets every requirement at 50 ms; the synthesis
//! finds the largest `Ts` that allows it, about 21 ms (see `synthesis`).
//!
//! # On the robot
//!
//! The co-simulated robot is not eq. 7.18's rigid drive: its chassis
//! pitches on the castor under the drives' reaction, and the encoders
//! measure the wheels relative to it. [`RobotPlant`], the drive trains on
//! the forward model linearised at cruise, gives the sampled loop of eq.
//! 7.30 25.6 % overshoot and 0.50 s settling (eq. 7.18: 27.1 %, 0.354 s),
//! which the co-simulation reproduces within 3 % and 9 % (see
//! `robot_plant`).

pub mod analysis;
mod bracket;
pub mod continuous;
pub mod frequency;
pub mod measured;
pub mod nichols;
pub mod plant;
pub mod plant_model;
pub mod report;
pub mod requirements;
pub mod response;
pub mod robot_plant;
pub mod sampled;
mod simplex;
pub mod state_space;
pub mod synthesis;

pub use analysis::{analyse, Loop, LoopAnalysis, LoopFigures};
pub use continuous::ContinuousLoop;
pub use plant::{Plant, PlantForm};
pub use plant_model::PlantModel;
pub use report::LoopReport;
pub use requirements::{Requirements, RiseTime, Specification};
pub use robot_plant::RobotPlant;
pub use sampled::SampledLoop;
pub use synthesis::{synthesise, Synthesis};

#[cfg(test)]
mod tests;
