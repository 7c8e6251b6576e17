//! The state functions name themselves in their errors:
//! `fmi2SerializedFMUstateSize` with a state that is not the instance's
//! says `fmi2SerializedFMUstateSize`, not `fmi2SerializeFMUstate`.
use fmi2::abi::*;
use fmi2::export;
use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};
use std::sync::Mutex;

#[derive(Clone, Default, Serialize, Deserialize)]
struct Hold {
    u: f64,
}

static VARIABLES: [Variable<Hold>; 1] =
    [Variable::input("u", "", "input", |m| m.u, |m, v| m.u = v)];

impl CoSimModel for Hold {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Hold",
        description: "state error test",
        default_experiment: (0.0, 1.0, 0.1),
        equations: "",
    };
    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }
    fn do_step(&mut self, _t: f64, _h: f64, _w: &mut Vec<String>) -> Result<(), String> {
        Ok(())
    }
}

#[test]
fn each_state_function_names_itself() {
    let log = Mutex::new(Vec::<String>::new());
    let target = fmi2::import::LogTarget::collecting(&log);
    let callbacks = target.callbacks();
    let guid = std::ffi::CString::new(fmi2::model::guid::<Hold>()).unwrap();
    unsafe {
        let c = export::instantiate::<Hold>(
            c"hold".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
        );
        assert!(!c.is_null());
        let foreign = 0x1234usize as fmi2FMUstate; // never one of the instance's
        let mut size = 0usize;
        assert_eq!(
            export::serialized_fmu_state_size::<Hold>(c, foreign, &mut size),
            fmi2Status::ERROR
        );
        let mut bytes = [0 as fmi2Byte; 8];
        assert_eq!(
            export::serialize_fmu_state::<Hold>(c, foreign, bytes.as_mut_ptr(), bytes.len()),
            fmi2Status::ERROR
        );
        export::free_instance::<Hold>(c);
    }
    let log = log.into_inner().unwrap();
    assert_eq!(log.len(), 2, "{log:?}");
    assert!(log[0].starts_with("fmi2SerializedFMUstateSize: "), "{log:?}");
    assert!(log[0].contains("is not an FMU state of this instance"), "{log:?}");
    assert!(log[1].starts_with("fmi2SerializeFMUstate: "), "{log:?}");
}
