//! The `FirstOrder` FMU, a test unit for the orchestrator: the linear
//! first-order system
//!
//! ```text
//! x' = -k x + g u,   y = x + bias,   x(0) = x0
//! ```
//!
//! (`output.bias`, default 0, is a parameter with a structured name that
//! Gain has too, for the orchestrator's shared-parameter tests.)
//!
//! integrated exactly over each communication step with `u` held, so a
//! co-simulation of it can be checked against the analytic solution. The
//! output is the state, so it does not depend on `u` directly. Before
//! `fmi2ExitInitializationMode` the state is not set yet and `y` reads `x0`.
use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The unit's state: the state `x`, the input `u` and the parameters.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FirstOrder {
    /// State `x`, set from `x0` by [`CoSimModel::initialize`].
    x: f64,
    /// Input `u`.
    u: f64,
    /// Decay rate `k` [1/s], `k >= 0`.
    k: f64,
    /// Input gain `g` [1/s].
    g: f64,
    /// Initial state `x0`.
    x0: f64,
    /// Output bias `output.bias`.
    bias: f64,
    /// Whether `initialize` has run (until then `y` reads `x0`).
    initialized: bool,
}

impl Default for FirstOrder {
    fn default() -> Self {
        Self { x: 1.0, u: 0.0, k: 1.0, g: 0.0, x0: 1.0, bias: 0.0, initialized: false }
    }
}

type V = Variable<FirstOrder>;

static VARIABLES: [V; 6] = [
    V::input("u", "", "input (held over a step)", |m| m.u, |m, v| m.u = v),
    V::output("y", "", "output y = x + bias (x0 + bias before initialization)", |m| {
        if m.initialized {
            m.x + m.bias
        } else {
            m.x0 + m.bias
        }
    }),
    V::parameter("k", "", "decay rate [1/s] in x' = -k x + g u", |m| m.k, |m, v| m.k = v).min(0.0),
    V::parameter("g", "", "input gain [1/s] in x' = -k x + g u", |m| m.g, |m, v| m.g = v),
    V::parameter("x0", "", "initial state x(0)", |m| m.x0, |m, v| m.x0 = v),
    V::parameter("output.bias", "", "bias added to y", |m| m.bias, |m, v| m.bias = v),
];

impl CoSimModel for FirstOrder {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "FirstOrder",
        description: "Test unit for the orchestrator: the linear first-order system x' = -k x + g u, y = x, exact for held u",
        default_experiment: (0.0, 1.0, 0.01),
        equations: "x' = -k x + g u,  y = x + bias,  x(0) = x0\n\
                    over a step h with u held (exact):\n\
                    x_ss = g u / k\n\
                    x(t+h) = x_ss + (x(t) - x_ss) exp(-k h)     if k > 0\n\
                    x(t+h) = x(t) + g u h                        if k = 0\n\
                    before initialization ends: y = x0",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    fn initialize(&mut self) -> Result<(), String> {
        if !(self.k.is_finite() && self.k >= 0.0) {
            return Err(format!("k = {} is not a finite rate >= 0", self.k));
        }
        self.x = self.x0;
        self.initialized = true;
        Ok(())
    }

    fn do_step(&mut self, _t: f64, h: f64, _warnings: &mut Vec<String>) -> Result<(), String> {
        if self.k == 0.0 {
            self.x += self.g * self.u * h;
        } else {
            let x_ss = self.g * self.u / self.k;
            self.x = x_ss + (self.x - x_ss) * (-self.k * h).exp();
        }
        Ok(())
    }
}

fmi2::export_fmu!(FirstOrder);

#[cfg(test)]
mod tests {
    use super::*;

    fn y(m: &FirstOrder) -> f64 {
        match VARIABLES[1].access {
            fmi2::Access::Real(get, _) => get(m),
            _ => unreachable!(),
        }
    }

    fn model(k: f64, g: f64, x0: f64, u: f64) -> FirstOrder {
        FirstOrder { k, g, x0, u, ..FirstOrder::default() }
    }

    #[test]
    fn table_is_valid() {
        fmi2::model::check_table::<FirstOrder>().unwrap();
    }

    #[test]
    fn output_reads_x0_before_initialization() {
        let mut m = model(2.0, 0.0, 3.5, 0.0);
        m.x = -7.0;
        assert_eq!(y(&m), 3.5);
        m.initialize().unwrap();
        assert_eq!(y(&m), 3.5);
    }

    #[test]
    fn steps_match_the_analytic_solution() {
        let (k, g, x0, u, h) = (2.0, 3.0, 1.0, 0.5, 0.1);
        let mut two = model(k, g, x0, u);
        two.initialize().unwrap();
        let mut one = two.clone();
        two.do_step(0.0, h, &mut Vec::new()).unwrap();
        two.do_step(h, h, &mut Vec::new()).unwrap();
        one.do_step(0.0, 2.0 * h, &mut Vec::new()).unwrap();
        let x_ss = g * u / k;
        let exact = x_ss + (x0 - x_ss) * (-k * 2.0 * h).exp();
        assert!((y(&two) - y(&one)).abs() < 1e-15, "{} vs {}", y(&two), y(&one));
        assert!((y(&two) - exact).abs() < 1e-15, "{} vs {exact}", y(&two));
    }

    #[test]
    fn defaults_decay_as_exp_minus_t() {
        let mut m = FirstOrder::default();
        m.initialize().unwrap();
        for i in 0..10 {
            m.do_step(i as f64 * 0.1, 0.1, &mut Vec::new()).unwrap();
        }
        assert!((y(&m) - (-1.0f64).exp()).abs() < 1e-15);
    }

    #[test]
    fn zero_rate_integrates_the_input() {
        let mut m = model(0.0, 2.0, 1.0, 3.0);
        m.initialize().unwrap();
        m.do_step(0.0, 0.5, &mut Vec::new()).unwrap();
        assert_eq!(y(&m), 1.0 + 2.0 * 3.0 * 0.5);
    }

    #[test]
    fn negative_rate_is_refused() {
        assert!(model(-1.0, 0.0, 1.0, 0.0).initialize().is_err());
        assert!(model(f64::NAN, 0.0, 1.0, 0.0).initialize().is_err());
    }
}
