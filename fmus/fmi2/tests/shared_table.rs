//! Variables that are rows of a table the model holds ([`Access::RealAt`]),
//! as a robot description shared by several units is, and the
//! [`CoSimModel::on_parameter_change`] hook that rebuilds what a model
//! derives from its parameters.
use fmi2::abi::*;
use fmi2::export;
use fmi2::model::{check_table, model_description};
use fmi2::schema::ModelDescription;
use fmi2::{Access, CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};
use std::sync::LazyLock;

/// A table of named values, as a parameter set shared by several units is.
const ROWS: [(&str, f64); 3] = [("part.a", 1.0), ("part.b", 2.0), ("other.c", 4.0)];

/// `sum` = a + b + c, derived from the table only when a parameter changes.
#[derive(Clone, Serialize, Deserialize)]
struct Table {
    values: [f64; 3],
    sum: f64,
    rebuilds: u32,
}

impl Default for Table {
    fn default() -> Self {
        let values = ROWS.map(|(_, v)| v);
        Self { values, sum: values.iter().sum(), rebuilds: 0 }
    }
}

/// The table's rows as parameters, built once: one accessor pair for all.
static VARIABLES: LazyLock<Vec<Variable<Table>>> = LazyLock::new(|| {
    let mut table: Vec<Variable<Table>> = vec![Variable::output("sum", "", "a + b + c", |m| m.sum)];
    table.extend(ROWS.iter().enumerate().map(|(i, (name, _))| {
        let get = |m: &Table, i: usize| m.values[i];
        Variable::parameter_at(name, "m", "a row", i, get, |m, i, v| m.values[i] = v)
    }));
    table
});

impl CoSimModel for Table {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Table",
        description: "shared-table test",
        default_experiment: (0.0, 1.0, 0.1),
        equations: "sum = a + b + c",
    };
    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }
    fn on_parameter_change(&mut self) {
        self.sum = self.values.iter().sum();
        self.rebuilds += 1;
    }
    fn do_step(&mut self, _t: f64, _h: f64, _w: &mut Vec<String>) -> Result<(), String> {
        Ok(())
    }
}

#[test]
fn rows_are_real_parameters_with_their_start_values() {
    check_table::<Table>().unwrap();
    let md = ModelDescription::from_xml(&model_description::<Table>().unwrap().to_xml()).unwrap();
    for (name, start) in ROWS {
        let v = md.variable(name).unwrap();
        let real = v.real.as_ref().expect("a Real");
        assert_eq!((real.start, real.unit.as_deref()), (Some(start), Some("m")), "{name}");
    }
    assert!(matches!(VARIABLES[2].access, Access::RealAt(1, ..)));
}

#[test]
fn a_set_through_the_c_interface_reaches_the_row_and_calls_the_hook() {
    let callbacks = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let guid = std::ffi::CString::new(fmi2::model::guid::<Table>()).unwrap();
    unsafe {
        let c = export::instantiate::<Table>(
            c"t".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
        );
        // Value references 1..=3 are the rows (0 is `sum`).
        let (vrs, values) = ([1, 3], [10.0, 40.0]);
        assert_eq!(export::set_real::<Table>(c, vrs.as_ptr(), 2, values.as_ptr()), fmi2Status::OK);
        assert_eq!(export::enter_initialization_mode::<Table>(c), fmi2Status::OK);
        let mut got = [0.0; 4];
        assert_eq!(
            export::get_real::<Table>(c, [0, 1, 2, 3].as_ptr(), 4, got.as_mut_ptr()),
            fmi2Status::OK
        );
        // 10 + 2 + 40: the hook ran after the set.
        assert_eq!(got, [52.0, 10.0, 2.0, 40.0]);
        export::free_instance::<Table>(c);
    }
}

#[test]
fn the_by_name_helpers_call_the_hook_for_parameters() {
    let mut m = Table::default();
    fmi2::model::set_real(&mut m, "other.c", 0.5).unwrap();
    assert_eq!((m.sum, m.rebuilds), (3.5, 1));
    assert_eq!(fmi2::model::get_real(&m, "part.b").unwrap(), 2.0);
    assert!(fmi2::model::set_real(&mut m, "sum", 1.0).is_err());
    assert_eq!(m.rebuilds, 1);
}
