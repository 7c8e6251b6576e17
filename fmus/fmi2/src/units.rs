//! The units our FMUs declare, each with its SI base-unit exponents, so that
//! `modelDescription.xml` gets a `UnitDefinitions` entry for every unit a
//! variable names (FMI 2.0 ch. 2.2.2). Names follow the SI symbols with `.`
//! for a product, as the FMI examples spell them (`N.m`, `rad/s`).
use crate::schema::{BaseUnit, Unit};

/// Exponents of `kg, m, s, A, rad` (the only base units our units use).
const fn si(kg: i32, m: i32, s: i32, a: i32, rad: i32) -> BaseUnit {
    BaseUnit { kg, m, s, a, k: 0, mol: 0, cd: 0, rad, factor: 1.0, offset: 0.0 }
}

/// Every unit a variable table may name.
pub const SI_UNITS: &[(&str, BaseUnit)] = &[
    ("s", si(0, 0, 1, 0, 0)),
    ("m", si(0, 1, 0, 0, 0)),
    ("kg", si(1, 0, 0, 0, 0)),
    ("rad", si(0, 0, 0, 0, 1)),
    ("m/s", si(0, 1, -1, 0, 0)),
    ("m/s2", si(0, 1, -2, 0, 0)),
    ("rad/s", si(0, 0, -1, 0, 1)),
    ("rad/s2", si(0, 0, -2, 0, 1)),
    ("m/s3", si(0, 1, -3, 0, 0)),
    ("rad/s3", si(0, 0, -3, 0, 1)),
    ("N", si(1, 1, -2, 0, 0)),
    ("N.m", si(1, 2, -2, 0, 0)),
    ("N.m.s/rad", si(1, 2, -1, 0, -1)),
    ("N.m/rad", si(1, 2, -2, 0, -1)),
    ("N/m", si(1, 0, -2, 0, 0)),
    ("N.s/m", si(1, 0, -1, 0, 0)),
    ("m.s/rad", si(0, 1, 1, 0, -1)),
    ("kg.m2", si(1, 2, 0, 0, 0)),
    ("W", si(1, 2, -3, 0, 0)),
    ("A", si(0, 0, 0, 1, 0)),
    ("V", si(1, 2, -3, -1, 0)),
    ("Ohm", si(1, 2, -3, -2, 0)),
    ("H", si(1, 2, -2, -2, 0)),
    ("N.m/A", si(1, 2, -2, -1, 0)),
    ("V.s/rad", si(1, 2, -2, -1, -1)),
    ("V/rad", si(1, 2, -3, -1, -1)),
];

/// The `Unit` definition of `name`, or `None` if it is not in [`SI_UNITS`].
pub fn definition(name: &str) -> Option<Unit> {
    SI_UNITS.iter().find(|(n, _)| *n == name).map(|(n, base)| Unit {
        name: (*n).to_owned(),
        base_unit: Some(*base),
        display_units: Vec::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derived_units_are_products_of_their_factors() {
        let exps = |name: &str| {
            let b = definition(name).unwrap().base_unit.unwrap();
            [b.kg, b.m, b.s, b.a, b.rad]
        };
        let add = |x: [i32; 5], y: [i32; 5]| std::array::from_fn::<i32, 5, _>(|i| x[i] + y[i]);
        let sub = |x: [i32; 5], y: [i32; 5]| std::array::from_fn::<i32, 5, _>(|i| x[i] - y[i]);
        // W = V.A, V = Ohm.A, N.m = (N.m/A).A, N.m.s/rad = N.m / (rad/s), H = Ohm.s,
        // N.m/rad = N.m / rad
        assert_eq!(exps("W"), add(exps("V"), exps("A")));
        assert_eq!(exps("V"), add(exps("Ohm"), exps("A")));
        assert_eq!(exps("N.m"), add(exps("N.m/A"), exps("A")));
        assert_eq!(exps("N.m.s/rad"), sub(exps("N.m"), exps("rad/s")));
        assert_eq!(exps("N.m/rad"), sub(exps("N.m"), exps("rad")));
        assert_eq!(exps("H"), add(exps("Ohm"), exps("s")));
        assert_eq!(exps("V.s/rad"), sub(exps("V"), exps("rad/s")));
        assert_eq!(exps("V/rad"), sub(exps("V"), exps("rad")));
        assert_eq!(exps("N.m"), add(exps("N"), exps("m")));
        // Jerks: accelerations per second.
        assert_eq!(exps("m/s3"), sub(exps("m/s2"), exps("s")));
        assert_eq!(exps("rad/s3"), sub(exps("rad/s2"), exps("s")));
    }

    #[test]
    fn unknown_units_have_no_definition() {
        assert!(definition("furlong").is_none());
    }
}
