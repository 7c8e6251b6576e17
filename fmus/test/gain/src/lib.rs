//! The `Gain` FMU, a test unit for the orchestrator: the static gain
//! `y = K u`, with direct feedthrough (its output depends on its input at
//! the same instant, which the orchestrator must order for and detect in
//! algebraic loops). It has no state; a step does nothing. `output.bias`
//! (default 0) is added to `y`: a parameter with a structured name that
//! FirstOrder has too, for the orchestrator's shared-parameter tests.
#![allow(non_snake_case)]

use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The unit's state: the input `u` and the gain `K`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Gain {
    /// Input `u`.
    u: f64,
    /// Gain `K`.
    K: f64,
    /// Output bias `output.bias`.
    bias: f64,
}

impl Default for Gain {
    fn default() -> Self {
        Self { u: 0.0, K: 1.0, bias: 0.0 }
    }
}

type V = Variable<Gain>;

static VARIABLES: [V; 4] = [
    V::input("u", "", "input", |m| m.u, |m, v| m.u = v),
    V::output("y", "", "output y = K u + bias (direct feedthrough)", |m| m.K * m.u + m.bias)
        .depends_on(&["u"]),
    V::parameter("K", "", "gain", |m| m.K, |m, v| m.K = v),
    V::parameter("output.bias", "", "bias added to y", |m| m.bias, |m, v| m.bias = v),
];

impl CoSimModel for Gain {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Gain",
        description: "Test unit for the orchestrator: the static gain y = K u (direct feedthrough)",
        default_experiment: (0.0, 1.0, 0.01),
        equations: "y = K u + bias   (direct feedthrough, no state)",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    fn do_step(&mut self, _t: f64, _h: f64, _warnings: &mut Vec<String>) -> Result<(), String> {
        Ok(())
    }
}

fmi2::export_fmu!(Gain);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_valid() {
        fmi2::model::check_table::<Gain>().unwrap();
    }

    #[test]
    fn output_is_gain_times_input() {
        let mut m = Gain { u: 1.5, K: -4.0, bias: 0.0 };
        let fmi2::Access::Real(get_y, None) = VARIABLES[1].access else {
            panic!("y is a Real output");
        };
        assert_eq!(get_y(&m), -6.0);
        m.do_step(0.0, 0.1, &mut Vec::new()).unwrap();
        assert_eq!(get_y(&m), -6.0);
    }
}
