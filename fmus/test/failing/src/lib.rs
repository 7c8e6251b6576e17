//! The `Failing` FMU, a test unit for the orchestrator: it passes its input
//! through (`y = u`, direct feedthrough) and fails on purpose, with
//! `fmi2Error`, on the first step that would end after `t_fail`. It lets
//! the orchestrator's tests check how a failing unit is reported.
use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};

/// The unit's state: the input `u` and the failure time `t_fail`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Failing {
    /// Input `u`.
    u: f64,
    /// The time \[s\] no step may go past.
    t_fail: f64,
}

impl Default for Failing {
    fn default() -> Self {
        Self { u: 0.0, t_fail: 1.0 }
    }
}

type V = Variable<Failing>;

static VARIABLES: [V; 3] = [
    V::input("u", "", "input", |m| m.u, |m, v| m.u = v),
    V::output("y", "", "output y = u (direct feedthrough)", |m| m.u).depends_on(&["u"]),
    V::parameter(
        "t_fail",
        "s",
        "a step ending after t_fail fails",
        |m| m.t_fail,
        |m, v| m.t_fail = v,
    ),
];

impl CoSimModel for Failing {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Failing",
        description: "Test unit for the orchestrator: y = u, and any step ending after t_fail fails on purpose",
        default_experiment: (0.0, 2.0, 0.1),
        equations: "y = u   (direct feedthrough, no state)\n\
                    fmi2DoStep(t, h) returns fmi2Error if t + h > t_fail",
    };

    fn variables() -> &'static [V] {
        &VARIABLES
    }

    fn do_step(&mut self, t: f64, h: f64, _warnings: &mut Vec<String>) -> Result<(), String> {
        let t_fail = self.t_fail;
        // A tiny tolerance, so that a master accumulating h still reaches
        // t_fail itself.
        if t + h > t_fail + 1e-12 * t_fail.abs().max(1.0) {
            return Err(format!("failing on purpose at t = {t} s (t_fail = {t_fail} s)"));
        }
        Ok(())
    }
}

fmi2::export_fmu!(Failing);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn table_is_valid() {
        fmi2::model::check_table::<Failing>().unwrap();
    }

    #[test]
    fn steps_succeed_up_to_t_fail_and_fail_after() {
        let mut m = Failing::default();
        let h = 0.1;
        let mut t = 0.0;
        for _ in 0..10 {
            m.do_step(t, h, &mut Vec::new()).unwrap();
            t += h; // accumulates to 0.9999999999999999
        }
        let e = m.do_step(t, h, &mut Vec::new()).unwrap_err();
        assert!(e.contains("failing on purpose"), "{e}");
        assert!(e.contains("t_fail = 1 s"), "{e}");
    }

    #[test]
    fn output_passes_the_input_through() {
        let m = Failing { u: 2.5, ..Failing::default() };
        let fmi2::Access::Real(get_y, None) = VARIABLES[1].access else {
            panic!("y is a Real output");
        };
        assert_eq!(get_y(&m), 2.5);
    }
}
