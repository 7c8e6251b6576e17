//! The `Relay` FMU, a test unit for the orchestrator: a Boolean input
//! passed straight to a Boolean output, `y = u` (direct feedthrough), so
//! systems can carry Booleans across connections (and their
//! BooleanMappingTransformations in SSP). It has no state.
use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The unit's state: its input `u`.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct Relay {
    u: bool,
}

type V = Variable<Relay>;

static VARIABLES: [V; 2] = [
    V::boolean_input("u", "input", |m| m.u, |m, v| m.u = v),
    V::boolean_output("y", "output y = u (direct feedthrough)", |m| m.u).depends_on(&["u"]),
];

impl CoSimModel for Relay {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Relay",
        description: "Test unit for the orchestrator: the Boolean y = u (direct feedthrough)",
        default_experiment: (0.0, 1.0, 0.01),
        equations: "y = u   (Boolean, direct feedthrough, no state)",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    fn do_step(&mut self, _t: f64, _h: f64, _warnings: &mut Vec<String>) -> Result<(), String> {
        Ok(())
    }
}

fmi2::export_fmu!(Relay);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_output_is_the_input() {
        fmi2::model::check_table::<Relay>().unwrap();
        let mut m = Relay::default();
        assert_eq!(fmi2::model::get_boolean(&m, "y"), Ok(false));
        fmi2::model::set_boolean(&mut m, "u", true).unwrap();
        assert_eq!(fmi2::model::get_boolean(&m, "y"), Ok(true));
    }
}
