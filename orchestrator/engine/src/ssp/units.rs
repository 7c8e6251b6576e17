//! Units of SSP (SystemStructureCommon `Unit`): a name and its `BaseUnit`,
//! the exponents of the SI base units (kg, m, s, A, K, mol, cd, and rad)
//! with a factor and an offset: a value `x` in the unit is
//! `factor * x + offset` in SI. It is the same element as FMI 2.0's, so the
//! FMI schema's [`Unit`]/[`BaseUnit`] serve both.
//!
//! Two units are compatible when every exponent agrees (rad counts as a
//! dimension, as the standard's BaseUnit has it: rad/s does not convert to
//! 1/s). A value in unit `a` is then, in unit `b`,
//!
//! ```text
//! x_b = (f_a x_a + o_a - o_b) / f_b  =  (f_a / f_b) x_a + (o_a - o_b) / f_b
//! ```
//!
//! so mm -> m is the factor 1e-3 and degC -> K the offset 273.15.
use super::xml::Element;
use crate::system::{Location, SystemError};
pub use fmi2::schema::{BaseUnit, Unit};

/// `(factor, offset)` taking a value in `from` to `to`; an error naming
/// both when their dimensions differ. A unit to itself is exactly (1, 0),
/// so connections between equal units stay bitwise what they were.
pub fn conversion(from: &Unit, to: &Unit) -> Result<(f64, f64), String> {
    if from.name == to.name {
        return Ok((1.0, 0.0));
    }
    let base = |u: &Unit| u.base_unit.unwrap_or_default();
    let (a, b) = (base(from), base(to));
    let exponents = |u: &BaseUnit| [u.kg, u.m, u.s, u.a, u.k, u.mol, u.cd, u.rad];
    if exponents(&a) != exponents(&b) {
        return Err(format!(
            "unit '{}' ({}) does not convert to '{}' ({})",
            from.name,
            dimension(&a),
            to.name,
            dimension(&b)
        ));
    }
    Ok((a.factor / b.factor, (a.offset - b.offset) / b.factor))
}

/// The dimension of `u` in base units, e.g. "kg.m.s-2", "1" when none.
fn dimension(u: &BaseUnit) -> String {
    let named = [
        ("kg", u.kg),
        ("m", u.m),
        ("s", u.s),
        ("A", u.a),
        ("K", u.k),
        ("mol", u.mol),
        ("cd", u.cd),
        ("rad", u.rad),
    ];
    let parts: Vec<String> = named
        .iter()
        .filter(|(_, e)| *e != 0)
        .map(|(n, e)| if *e == 1 { (*n).to_owned() } else { format!("{n}{e}") })
        .collect();
    if parts.is_empty() {
        "1".into()
    } else {
        parts.join(".")
    }
}

/// Reads the `Unit` children of a `Units` element of `file`.
pub fn read(units: &Element, file: &std::path::Path) -> Result<Vec<Unit>, SystemError> {
    units
        .children_named("Unit")
        .map(|u| {
            let at = Location { file: file.to_owned(), line: u.line };
            let name = u
                .attribute("name")
                .ok_or_else(|| SystemError::at(&at, "<Unit> has no name"))?
                .to_owned();
            let b = u.first("BaseUnit");
            let int = |key: &str| -> Result<i32, SystemError> {
                b.and_then(|b| b.attribute(key)).map_or(Ok(0), |v| {
                    v.trim().parse().map_err(|_| {
                        SystemError::at(
                            &at,
                            format!("unit '{name}': {key} = '{v}' is not an integer"),
                        )
                    })
                })
            };
            let real = |key: &str, default: f64| -> Result<f64, SystemError> {
                b.and_then(|b| b.attribute(key)).map_or(Ok(default), |v| {
                    v.trim().parse().map_err(|_| {
                        SystemError::at(
                            &at,
                            format!("unit '{name}': {key} = '{v}' is not a number"),
                        )
                    })
                })
            };
            let base_unit = BaseUnit {
                kg: int("kg")?,
                m: int("m")?,
                s: int("s")?,
                a: int("A")?,
                k: int("K")?,
                mol: int("mol")?,
                cd: int("cd")?,
                rad: int("rad")?,
                factor: real("factor", 1.0)?,
                offset: real("offset", 0.0)?,
            };
            if !(base_unit.factor.is_finite() && base_unit.factor != 0.0) {
                return Err(SystemError::at(
                    &at,
                    format!(
                        "unit '{name}': factor = {} must be finite and non-zero",
                        base_unit.factor
                    ),
                ));
            }
            Ok(Unit { name, base_unit: Some(base_unit), display_units: Vec::new() })
        })
        .collect()
}

/// The `ssc:Unit` element of `u`, for writing.
pub fn element(u: &Unit) -> Element {
    let b = u.base_unit.unwrap_or_default();
    let mut base = Element::new("ssc:BaseUnit");
    for (key, e) in [
        ("kg", b.kg),
        ("m", b.m),
        ("s", b.s),
        ("A", b.a),
        ("K", b.k),
        ("mol", b.mol),
        ("cd", b.cd),
        ("rad", b.rad),
    ] {
        if e != 0 {
            base = base.with(key, e);
        }
    }
    if b.factor != 1.0 {
        base = base.with("factor", b.factor);
    }
    if b.offset != 0.0 {
        base = base.with("offset", b.offset);
    }
    Element::new("ssc:Unit").with("name", &u.name).child(base)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit(name: &str, b: BaseUnit) -> Unit {
        Unit { name: name.into(), base_unit: Some(b), display_units: Vec::new() }
    }

    #[test]
    fn scale_and_offset_convert_between_compatible_units() {
        let m = unit("m", BaseUnit { m: 1, ..BaseUnit::default() });
        let mm = unit("mm", BaseUnit { m: 1, factor: 1e-3, ..BaseUnit::default() });
        assert_eq!(conversion(&mm, &m), Ok((1e-3, 0.0)));
        assert_eq!(conversion(&m, &mm), Ok((1e3, 0.0)));
        let k = unit("K", BaseUnit { k: 1, ..BaseUnit::default() });
        let deg_c = unit("degC", BaseUnit { k: 1, offset: 273.15, ..BaseUnit::default() });
        // 20 degC = 293.15 K, and back.
        let (f, o) = conversion(&deg_c, &k).unwrap();
        assert_eq!(f * 20.0 + o, 293.15);
        let (f, o) = conversion(&k, &deg_c).unwrap();
        assert!((f * 293.15 + o - 20.0).abs() < 1e-12);
    }

    #[test]
    fn different_dimensions_are_refused_by_name() {
        let n = unit("N", BaseUnit { kg: 1, m: 1, s: -2, ..BaseUnit::default() });
        let m = unit("m", BaseUnit { m: 1, ..BaseUnit::default() });
        assert_eq!(
            conversion(&n, &m).unwrap_err(),
            "unit 'N' (kg.m.s-2) does not convert to 'm' (m)"
        );
        let rad_s = unit("rad/s", BaseUnit { s: -1, rad: 1, ..BaseUnit::default() });
        let hz = unit("Hz", BaseUnit { s: -1, ..BaseUnit::default() });
        assert!(conversion(&rad_s, &hz).is_err());
    }
}
