//! Enumeration variables: their type is declared in `TypeDefinitions`, they
//! are read and written by item value through `fmi2Get/SetInteger`, and a
//! value that is not an item is refused by name.
use fmi2::abi::*;
use fmi2::export;
use fmi2::model::{check_table, model_description};
use fmi2::schema::{ModelDescription, VariableType};
use fmi2::{CoSimModel, Enumeration, ModelInfo, Variable};
use serde::{Deserialize, Serialize};
use std::ptr::null;
use std::sync::Mutex;

static SHAPE: Enumeration = Enumeration {
    name: "Shape",
    description: "waveform",
    items: &[("square", "±1"), ("triangle", ""), ("sine", "sin(2 pi t)")],
};

/// `y` is the item value of `shape` times `u`.
#[derive(Clone, Serialize, Deserialize)]
struct Wave {
    shape: i32,
    u: f64,
}

impl Default for Wave {
    fn default() -> Self {
        Self { shape: 2, u: 1.0 }
    }
}

static VARIABLES: [Variable<Wave>; 3] = [
    Variable::enumeration_parameter(
        "shape",
        "the waveform",
        &SHAPE,
        |m| m.shape,
        |m, v| m.shape = v,
    ),
    Variable::input("u", "", "input", |m| m.u, |m, v| m.u = v),
    Variable::output("y", "", "shape u", |m| m.shape as f64 * m.u),
];

impl CoSimModel for Wave {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Wave",
        description: "enumeration test",
        default_experiment: (0.0, 1.0, 0.1),
        equations: "y = shape u",
    };
    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }
    fn do_step(&mut self, _t: f64, _h: f64, _w: &mut Vec<String>) -> Result<(), String> {
        Ok(())
    }
}

#[test]
fn the_description_declares_the_type_and_the_start_item() {
    check_table::<Wave>().unwrap();
    let xml = model_description::<Wave>().unwrap().to_xml();
    let md = ModelDescription::from_xml(&xml).unwrap();
    let types = md.type_definitions.as_ref().expect("TypeDefinitions");
    let shape = types.simple_types[0].enumeration.as_ref().unwrap();
    let items: Vec<(&str, i32)> = shape.items.iter().map(|i| (i.name.as_str(), i.value)).collect();
    assert_eq!(items, [("square", 1), ("triangle", 2), ("sine", 3)]);
    assert_eq!(types.simple_types[0].name, "Shape");
    let v = md.variable("shape").unwrap();
    assert_eq!(v.kind(), Some(VariableType::Enumeration));
    let e = v.enumeration.as_ref().unwrap();
    assert_eq!((e.declared_type.as_deref(), e.start), (Some("Shape"), Some(2)));

    let html = fmi2::package::documentation_html::<Wave>();
    assert!(html.contains("2 (triangle)") && html.contains("1 = square, 2 = triangle, 3 = sine"));
}

#[test]
fn items_are_set_and_got_by_value_and_others_refused() {
    let log = Mutex::new(Vec::<String>::new());
    let target = fmi2::import::LogTarget::collecting(&log);
    let callbacks = target.callbacks();
    let guid = std::ffi::CString::new(fmi2::model::guid::<Wave>()).unwrap();
    unsafe {
        let c = export::instantiate::<Wave>(
            c"w".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
        );
        assert_eq!(export::set_integer::<Wave>(c, &0, 1, &3), fmi2Status::OK);
        assert_eq!(export::enter_initialization_mode::<Wave>(c), fmi2Status::OK);
        let (mut shape, mut y) = (0, 0.0);
        assert_eq!(export::get_integer::<Wave>(c, &0, 1, &mut shape), fmi2Status::OK);
        assert_eq!(export::get_real::<Wave>(c, &2, 1, &mut y), fmi2Status::OK);
        assert_eq!((shape, y), (3, 3.0));

        // Not an item: refused, and nothing changed.
        assert_eq!(export::set_integer::<Wave>(c, &0, 1, &4), fmi2Status::ERROR);
        let refused = log.lock().unwrap().pop().unwrap();
        assert_eq!(
            refused,
            "fmi2SetInteger: 'shape' = 4 is not an item of Shape (1 = square, 2 = triangle, 3 = sine)"
        );
        assert_eq!(export::get_integer::<Wave>(c, &0, 1, &mut shape), fmi2Status::OK);
        assert_eq!(shape, 3);
        export::free_instance::<Wave>(c);

        // A Real through fmi2GetInteger, and a fixed parameter after initialization.
        let c = export::instantiate::<Wave>(
            c"w2".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
        );
        assert_eq!(
            export::get_integer::<Wave>(c, null(), 0, std::ptr::null_mut()),
            fmi2Status::ERROR
        );
        export::reset::<Wave>(c);
        assert_eq!(export::enter_initialization_mode::<Wave>(c), fmi2Status::OK);
        assert_eq!(export::get_integer::<Wave>(c, &1, 1, &mut shape), fmi2Status::ERROR);
        assert!(log.lock().unwrap().pop().unwrap().contains("'u', a Real variable"));
        export::reset::<Wave>(c);
        assert_eq!(export::enter_initialization_mode::<Wave>(c), fmi2Status::OK);
        assert_eq!(export::exit_initialization_mode::<Wave>(c), fmi2Status::OK);
        assert_eq!(export::set_integer::<Wave>(c, &0, 1, &1), fmi2Status::ERROR);
        assert!(log.lock().unwrap().pop().unwrap().contains("parameter 'shape' is fixed"));
        export::free_instance::<Wave>(c);
    }
}

#[test]
fn a_start_value_that_is_no_item_is_a_table_error() {
    /// Starts at 0, which no enumeration item has.
    #[derive(Clone, Default, Serialize, Deserialize)]
    struct Bad(i32);
    static BAD: [Variable<Bad>; 1] =
        [Variable::enumeration_parameter("shape", "", &SHAPE, |m| m.0, |m, v| m.0 = v)];
    impl CoSimModel for Bad {
        const INFO: ModelInfo = ModelInfo {
            model_identifier: "Bad",
            description: "",
            default_experiment: (0.0, 1.0, 0.1),
            equations: "",
        };
        fn variables() -> &'static [Variable<Self>] {
            &BAD
        }
        fn do_step(&mut self, _t: f64, _h: f64, _w: &mut Vec<String>) -> Result<(), String> {
            Ok(())
        }
    }
    let err = check_table::<Bad>().unwrap_err();
    assert_eq!(err, "Bad: variable 'shape' starts at 0, which is not an item of Shape (1 = square, 2 = triangle, 3 = sine)");
}
