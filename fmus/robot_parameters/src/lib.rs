//! The robot description's quantities as FMU parameters.
//!
//! Every unit whose physics depends on the robot holds a whole [`Robot`]
//! and exposes the quantities it uses as parameters named as in the robot
//! file ([`agv_models::robot::QUANTITIES`]: `driving_wheel.R`,
//! `transmission.n`, …, Reals; [`agv_models::robot::SWITCHES`]:
//! `transmission.coaxial_drive`, Booleans). The names, units and
//! descriptions live once, in those tables; this crate turns the rows a
//! unit names into rows of its variable table, each table's rows served by
//! one accessor pair ([`fmi2::Access::RealAt`], [`fmi2::Access::BooleanAt`]). So a robot file binds by name to every unit,
//! and two units can never call the same quantity by different names.
//!
//! A set changes the unit's robot; the unit checks the robot as a whole
//! ([`Robot::validate`], which names the bad quantity) when it initializes.
pub use agv_models::cart::Cart;
pub use agv_models::robot::Robot;

use agv_models::cart::FIELDS;

use agv_models::robot::{QUANTITIES, SWITCHES};
use fmi2::Variable;

/// A unit that holds a robot description.
pub trait HoldsRobot {
    fn robot(&self) -> &Robot;
    fn robot_mut(&mut self) -> &mut Robot;
}

/// `impl HoldsRobot for $unit` through its field `$field: Robot`.
#[macro_export]
macro_rules! holds_robot {
    ($unit:ty, $field:ident) => {
        impl $crate::HoldsRobot for $unit {
            fn robot(&self) -> &$crate::Robot {
                &self.$field
            }
            fn robot_mut(&mut self) -> &mut $crate::Robot {
                &mut self.$field
            }
        }
    };
}

/// Whether quantity `name` lies under `part`: the part itself
/// (`transmission.n`) or a group or subgroup of it (`castor`,
/// `transmission.inertia`).
fn under(name: &str, part: &str) -> bool {
    name.strip_prefix(part).is_some_and(|rest| rest.is_empty() || rest.starts_with('.'))
}

/// The robot quantities under `parts`, in the robot file's order, as fixed
/// Real parameters of `M`, then the switches under `parts` as fixed Boolean
/// ones.
///
/// # Panics
///
/// If a part names no quantity: a unit's table is wrong, which its table
/// test finds.
pub fn parameters<M: HoldsRobot>(parts: &[&str]) -> Vec<Variable<M>> {
    for part in parts {
        assert!(
            QUANTITIES.iter().any(|q| under(q.name, part))
                || SWITCHES.iter().any(|q| under(q.name, part)),
            "the robot description has no quantity under '{part}'"
        );
    }
    let selected = |name: &str| parts.iter().any(|part| under(name, part));
    let reals = QUANTITIES.iter().enumerate().filter(|(_, q)| selected(q.name)).map(|(i, q)| {
        let v = Variable::parameter_at(
            q.name,
            q.unit,
            q.description,
            i,
            |m: &M, i| (QUANTITIES[i].get)(m.robot()),
            |m: &mut M, i, v| (QUANTITIES[i].set)(m.robot_mut(), v),
        );
        at_least(v, q.min)
    });
    let switches = SWITCHES.iter().enumerate().filter(|(_, q)| selected(q.name)).map(|(i, q)| {
        Variable::boolean_parameter_at(
            q.name,
            q.description,
            i,
            |m: &M, i| (SWITCHES[i].get)(m.robot()),
            |m: &mut M, i, v| (SWITCHES[i].set)(m.robot_mut(), v),
        )
    });
    reals.chain(switches).collect()
}

/// `v` with the lower bound `min`, if the row has one.
fn at_least<M>(v: Variable<M>, min: Option<f64>) -> Variable<M> {
    match min {
        Some(min) => v.min(min),
        None => v,
    }
}

/// A unit's whole variable table: its own rows, then the robot quantities
/// under `parts` ([`parameters`]).
pub fn table<M: HoldsRobot>(own: Vec<Variable<M>>, parts: &[&str]) -> Vec<Variable<M>> {
    let mut table = own;
    table.extend(parameters(parts));
    table
}

/// A unit that holds the description of a towed or docked cart (the
/// thesis's library or truck, [`agv_models::cart`]).
pub trait HoldsCart {
    fn cart(&self) -> &Cart;
    fn cart_mut(&mut self) -> &mut Cart;
}

/// `impl HoldsCart for $unit` through its field path `$field: Cart`.
#[macro_export]
macro_rules! holds_cart {
    ($unit:ty, $($field:ident).+) => {
        impl $crate::HoldsCart for $unit {
            fn cart(&self) -> &$crate::Cart {
                &self.$($field).+
            }
            fn cart_mut(&mut self) -> &mut $crate::Cart {
                &mut self.$($field).+
            }
        }
    };
}

/// The cart's fields ([`agv_models::cart::FIELDS`]: `m_L`, `I_Lzz`, …) as
/// fixed Real parameters of `M`: the inverse and the forward model's units
/// call the cart's quantities by the same names, so one set of bindings
/// puts the same cart behind both.
pub fn cart_parameters<M: HoldsCart>() -> Vec<Variable<M>> {
    FIELDS
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let v = Variable::parameter_at(
                f.name,
                f.unit,
                f.description,
                i,
                |m: &M, i| (FIELDS[i].get)(m.cart()),
                |m: &mut M, i, v| (FIELDS[i].set)(m.cart_mut(), v),
            );
            at_least(v, f.min)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Default)]
    struct Unit {
        robot: Robot,
    }
    holds_robot!(Unit, robot);

    #[test]
    fn parts_select_groups_subgroups_and_single_quantities() {
        let names = |parts: &[&str]| -> Vec<&str> {
            parameters::<Unit>(parts).iter().map(|v| v.name).collect()
        };
        assert_eq!(
            names(&["transmission.n", "transmission.inertia"]),
            [
                "transmission.n",
                "transmission.inertia.J_w",
                "transmission.inertia.J_mot",
                "transmission.inertia.J_rid"
            ]
        );
        assert_eq!(names(&["g"]), ["g"]);
        // `base` is not a prefix of `bearing`, nor `castor` of `castor_contact`.
        assert!(names(&["castor"]).iter().all(|n| n.starts_with("castor.")));
    }

    #[test]
    fn a_row_reads_and_writes_the_units_robot() {
        let table = parameters::<Unit>(&["driving_wheel"]);
        let radius = table.iter().find(|v| v.name == "driving_wheel.R").unwrap();
        let mut unit = Unit::default();
        assert_eq!(radius.read_real(&unit), Some(0.1));
        assert!(radius.write_real(&mut unit, 0.125));
        assert_eq!(unit.robot.driving_wheel.R, 0.125);
        assert_eq!(radius.unit, "m");
    }

    #[test]
    fn a_switch_is_a_boolean_parameter_of_the_units_robot() {
        let table = parameters::<Unit>(&["transmission"]);
        let last = table.last().unwrap();
        assert_eq!((last.name, last.type_name()), ("transmission.coaxial_drive", "Boolean"));
        let mut unit = Unit::default();
        assert_eq!(last.read_boolean(&unit), Some(false));
        assert!(last.write_boolean(&mut unit, true));
        assert!(unit.robot.transmission.coaxial_drive);
        assert_eq!(last.read_real(&unit), None);
        let only = parameters::<Unit>(&["transmission.coaxial_drive"]);
        assert_eq!(only.iter().map(|v| v.name).collect::<Vec<_>>(), ["transmission.coaxial_drive"]);
    }

    #[test]
    #[should_panic(expected = "no quantity under 'wheel'")]
    fn an_unknown_part_is_a_table_error() {
        parameters::<Unit>(&["wheel"]);
    }
}
