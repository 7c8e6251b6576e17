//! The TOML form of a speed controller: a flat table in the
//! `SpeedController` unit's parameter names, what `agvsim design` writes and
//! a SpeedController component's `parameters` in a system file take.
//!
//! ```toml
//! K = 23.75          # V/rad
//! z1 = 0.004         # rad/s
//! p1 = 0.001
//! z2 = 0.0004
//! p2 = 0.0001
//! Ts = 0.05          # s, optional
//! method = "tustin"  # optional: "zoh", "forward-euler", "backward-euler"
//! "supply.V_max" = 48.0   # V, optional; 0 = no limit
//! ```
//!
//! A key left out takes the unit's default (eq. 7.30, `Ts = 0.05 s`, Tustin,
//! the design robot's `supply.V_max = 48 V`), so a file means the same controller here as in the unit.
//! A pair `z = p = 0` is absent. The unit has room for [`LAG_PAIRS`] pairs,
//! so [`Controller::to_toml`] writes every pair, zeros for the unused ones,
//! and refuses a controller with more.
#![allow(non_snake_case)]

use super::{Controller, Discretisation};
use crate::robot::Supply;
use serde::{Deserialize, Serialize};

/// The `SpeedController`'s sample period `Ts` \[s\] (thesis ch. 7.3).
pub const DEFAULT_TS: f64 = 0.05;
/// Lag pairs `(z_i, p_i)` the `SpeedController` unit has parameters for.
pub const LAG_PAIRS: usize = 2;

/// How the drive runs the controller; `None` is the unit's default.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Implementation {
    /// Sample period `Ts` \[s\].
    pub Ts: Option<f64>,
    pub method: Option<Discretisation>,
    /// Supply limit `V_max` \[V\]; `0` means no limit.
    pub V_max: Option<f64>,
}

impl Implementation {
    /// `Ts` \[s\], or the unit's default 0.05 s.
    pub fn period(&self) -> f64 {
        self.Ts.unwrap_or(DEFAULT_TS)
    }

    /// The method, or the unit's default (Tustin).
    pub fn discretisation(&self) -> Discretisation {
        self.method.unwrap_or_default()
    }

    /// `V_max` \[V\], or the unit's default, the design robot's
    /// `supply.V_max` (48 V).
    pub fn limit(&self) -> f64 {
        self.V_max.unwrap_or(Supply::DESIGN.V_max)
    }
}

/// The table as TOML holds it.
#[derive(Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct Form {
    K: f64,
    z1: f64,
    p1: f64,
    z2: f64,
    p2: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    Ts: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    method: Option<Discretisation>,
    #[serde(rename = "supply.V_max", skip_serializing_if = "Option::is_none")]
    V_max: Option<f64>,
}

impl Default for Form {
    /// The unit's defaults: eq. 7.30.
    fn default() -> Self {
        let c = Controller::eq7_30();
        let [l1, l2] = [c.lags[0], c.lags[1]];
        Self { K: c.K, z1: l1.z, p1: l1.p, z2: l2.z, p2: l2.p, Ts: None, method: None, V_max: None }
    }
}

impl Controller {
    /// Reads the TOML form (module doc). Syntax errors, unknown keys, wrong
    /// types and impossible values are errors that name the key.
    pub fn from_toml(text: &str) -> Result<(Self, Implementation), String> {
        let f: Form = toml::from_str(text).map_err(|e| format!("controller TOML: {e}"))?;
        let controller = Self::from_pairs(f.K, &[(f.z1, f.p1), (f.z2, f.p2)])?;
        if let Some(Ts) = f.Ts {
            crate::positive("Ts", Ts)?;
        }
        if let Some(V_max) = f.V_max {
            crate::non_negative("supply.V_max", V_max)?;
        }
        Ok((controller, Implementation { Ts: f.Ts, method: f.method, V_max: f.V_max }))
    }

    /// Writes the TOML form: `K`, every lag pair the unit has (zeros for the
    /// unused ones, so its defaults never fill in), and what `implementation`
    /// gives. [`Self::from_toml`] reads it back equal.
    pub fn to_toml(&self, implementation: &Implementation) -> Result<String, String> {
        self.validate()?;
        if self.lags.len() > LAG_PAIRS {
            return Err(format!(
                "the SpeedController has room for {LAG_PAIRS} lag pairs; this controller has {}",
                self.lags.len()
            ));
        }
        let pair = |i: usize| self.lags.get(i).map_or((0.0, 0.0), |l| (l.z, l.p));
        let ((z1, p1), (z2, p2)) = (pair(0), pair(1));
        let Implementation { Ts, method, V_max } = *implementation;
        let form = Form { K: self.K, z1, p1, z2, p2, Ts, method, V_max };
        Ok(toml::to_string(&form).expect("a table of numbers always serialises to TOML"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::speed_controller::Lag;

    #[test]
    fn the_thesis_controller_round_trips() {
        let text = Controller::eq7_30().to_toml(&Implementation::default()).unwrap();
        assert_eq!(text, "K = 23.75\nz1 = 0.004\np1 = 0.001\nz2 = 0.0004\np2 = 0.0001\n");
        assert_eq!(
            Controller::from_toml(&text),
            Ok((Controller::eq7_30(), Implementation::default()))
        );

        let one = Controller { K: 30.0, lags: vec![Lag { z: 0.01, p: 0.002 }] };
        let imp = Implementation {
            Ts: Some(0.01),
            method: Some(Discretisation::BackwardEuler),
            V_max: Some(24.0),
        };
        let text = one.to_toml(&imp).unwrap();
        assert!(
            text.contains("z2 = 0.0\np2 = 0.0\n") && text.contains("method = \"backward-euler\"")
        );
        assert_eq!(Controller::from_toml(&text), Ok((one, imp)));
    }

    #[test]
    fn left_out_keys_are_the_units_defaults() {
        let (c, imp) = Controller::from_toml("").unwrap();
        assert_eq!(c, Controller::eq7_30());
        assert_eq!(
            (imp.period(), imp.discretisation(), imp.limit()),
            (0.05, Discretisation::Tustin, 48.0)
        );
        let (c, _) = Controller::from_toml("K = 10.0\nz2 = 0\np2 = 0").unwrap();
        assert_eq!(c, Controller { K: 10.0, lags: vec![Lag { z: 0.004, p: 0.001 }] });
        let (c, _) = Controller::from_toml("z1 = 0.0\np1 = 0.0\nz2 = 0.0\np2 = 0.0").unwrap();
        assert_eq!(c, Controller::eq7_29());
    }

    #[test]
    fn errors_name_the_key() {
        for (text, key) in [
            ("z3 = 0.1", "z3"),
            ("K = \"big\"", "K"),
            ("p1 = -0.001", "p1"),
            ("z2 = 0.0", "z2"), // p2 keeps its default 1e-4: only a zero pair is absent
            ("Ts = 0.0", "Ts"),
            ("\"supply.V_max\" = -1.0", "supply.V_max"),
            ("method = \"euler\"", "method"),
        ] {
            let err = Controller::from_toml(text).unwrap_err();
            assert!(err.contains(key), "{text}: {err}");
        }
        let three = Controller { K: 1.0, lags: vec![Lag { z: 1.0, p: 0.5 }; 3] };
        let err = three.to_toml(&Implementation::default()).unwrap_err();
        assert!(err.contains("room for 2 lag pairs"), "{err}");
    }
}
