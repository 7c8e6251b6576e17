//! The robot as a TOML file: read over a base set key by key, written whole.

use super::Robot;

impl Robot {
    /// Reads a robot from TOML; keys not in `text` keep the design robot's
    /// values, at any depth (see [`Self::from_toml_over`]).
    pub fn from_toml(text: &str) -> Result<Self, String> {
        Self::from_toml_over(&Self::design(), text)
    }

    /// Reads a robot from TOML over `base`: every key in `text` replaces the
    /// one in `base`, every other key keeps `base`'s value. Unknown keys,
    /// wrong types and impossible values (see [`Self::validate`]) are errors
    /// that name the key.
    ///
    /// The merge is done on the TOML tables, not through serde's defaults:
    /// `[castor_contact]` with only `k` keeps the castor's friction data, not
    /// those of `Contact::default()` (the driving wheel's).
    pub fn from_toml_over(base: &Self, text: &str) -> Result<Self, String> {
        let error = |e: &dyn std::fmt::Display| format!("robot TOML: {e}");
        // Parsed once alone for the diagnostics: syntax, unknown keys and
        // types are reported with the key and line of `text`.
        toml::from_str::<Self>(text).map_err(|e| error(&e))?;
        let over: toml::Table = toml::from_str(text).map_err(|e| error(&e))?;
        let mut merged = toml::Table::try_from(base).map_err(|e| error(&e))?;
        merge(&mut merged, over);
        let robot: Self = merged.try_into().map_err(|e| error(&e))?;
        robot.validate()?;
        Ok(robot)
    }

    /// Writes the whole set as TOML; [`Self::from_toml`] reads it back equal.
    pub fn to_toml(&self) -> String {
        toml::to_string(self).expect("a struct of numbers always serialises to TOML")
    }
}

/// Recursively writes `over` into `base`: tables merge key by key, any other
/// value replaces.
fn merge(base: &mut toml::Table, over: toml::Table) {
    for (key, value) in over {
        match (base.get_mut(&key), value) {
            (Some(toml::Value::Table(inner)), toml::Value::Table(value)) => merge(inner, value),
            (_, value) => {
                base.insert(key, value);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot::{UpperVolume, QUANTITIES};

    /// The robot files users edit and systems name (`robots/` at the
    /// workspace root).
    const DESIGN_FILE: &str = include_str!("../../../robots/design.toml");
    const PROTOTYPE_FILE: &str = include_str!("../../../robots/prototype.toml");

    #[test]
    fn the_robot_files_are_the_two_sets_and_complete() {
        for (file, robot) in [(DESIGN_FILE, Robot::design()), (PROTOTYPE_FILE, Robot::prototype())]
        {
            assert_eq!(Robot::from_toml(file), Ok(robot));
            // Complete: read over another robot, the file still gives its set.
            let mut other = robot;
            for q in QUANTITIES {
                (q.set)(&mut other, (q.get)(&robot) + 1.0);
            }
            assert_eq!(Robot::from_toml_over(&other, file), Ok(robot));
        }
    }

    #[test]
    fn toml_round_trip_is_exact() {
        for robot in [Robot::design(), Robot::prototype()] {
            let text = robot.to_toml();
            assert_eq!(Robot::from_toml(&text), Ok(robot), "{text}");
        }
        assert!(Robot::design().to_toml().contains("[transmission.left]"));
    }

    #[test]
    fn partial_toml_keeps_the_other_values() {
        let text = "
            g = 9.80665
            [upper_volume]
            M_m = 60          # an integer is a number too
            [castor_contact]
            k = 1.0e5
            [transmission.right]
            f_visc = 0.005
        ";
        let r = Robot::from_toml(text).unwrap();
        let mut expected = Robot::design();
        expected.g = 9.80665;
        expected.upper_volume.M_m = 60.0;
        expected.castor_contact.k = 1.0e5;
        expected.transmission.right.f_visc = 0.005;
        assert_eq!(r, expected);
        // The castor's friction stays the castor's, not Contact::default()'s.
        assert_eq!(r.castor_contact.mu_s, 0.2);

        assert_eq!(Robot::from_toml(""), Ok(Robot::design()));
        let over = Robot::from_toml_over(&Robot::prototype(), "[base]\nm_b = 6.0").unwrap();
        assert_eq!(over.upper_volume, UpperVolume::prototype());
        assert_eq!(over.base.m_b, 6.0);
    }

    #[test]
    fn toml_errors_name_the_key() {
        let err = Robot::from_toml("[driving_wheel]\nr = 0.1").unwrap_err();
        assert!(err.contains("unknown field `r`"), "{err}");
        let err = Robot::from_toml("[base]\nm_b = \"heavy\"").unwrap_err();
        assert!(err.contains("m_b"), "{err}");
        let err = Robot::from_toml("[driving_wheel]\nR = 0.0").unwrap_err();
        assert_eq!(err, "driving_wheel.R must be finite and > 0, got 0");
        let err = Robot::from_toml("[driving_wheel\nR = 1").unwrap_err();
        assert!(err.starts_with("robot TOML:"), "{err}");
    }
}
