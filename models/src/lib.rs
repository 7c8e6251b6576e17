//! Physics of the AGV drive train as plain Rust (no FMI); the FMU crates wrap it.
//!
//! One module per physical part. All quantities are SI (V, A, Ω, H, N·m,
//! rad/s, kg·m², s). Names are the thesis symbols (`R_a`, `K_m`, `tau_w`, …),
//! and each formula cites the thesis equation it comes from.

pub mod body;
pub mod cart;
pub mod contact;
pub mod envelope;
pub mod environment;
pub mod fit;
pub mod gearbox;
pub mod inverse;
pub mod joint_inertia;
pub mod kinematics;
pub mod loop_design;
pub mod motor;
pub mod path;
pub mod plan;
pub mod robot;
pub mod speed_controller;
pub mod trajectory;

/// `Ok` when `value` is finite and `> 0`; otherwise an error naming the parameter.
fn positive(name: &str, value: f64) -> Result<(), String> {
    require(value.is_finite() && value > 0.0, name, value, "finite and > 0")
}

/// `Ok` when `value` is finite and `>= 0`; otherwise an error naming the parameter.
fn non_negative(name: &str, value: f64) -> Result<(), String> {
    require(value.is_finite() && value >= 0.0, name, value, "finite and >= 0")
}

fn require(ok: bool, name: &str, value: f64, rule: &str) -> Result<(), String> {
    if ok {
        Ok(())
    } else {
        Err(format!("{name} must be {rule}, got {value}"))
    }
}

/// Assertions the unit tests share.
#[cfg(test)]
mod testing {
    /// `actual` within relative `rel` of `expected`.
    pub fn assert_rel(actual: f64, expected: f64, rel: f64) {
        let err = (actual - expected).abs() / expected.abs();
        assert!(err <= rel, "{actual} vs {expected}: relative error {err:e}");
    }

    /// `actual` within `tol` of `expected`.
    pub fn assert_close(actual: f64, expected: f64, tol: f64) {
        let err = (actual - expected).abs();
        assert!(err <= tol, "{actual} vs {expected}: error {err:e}");
    }
}
