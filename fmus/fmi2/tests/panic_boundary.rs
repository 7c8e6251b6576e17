//! A panic inside a model never crosses into the host: the entry point
//! answers fmi2Error with the panic's message logged, and the instance is
//! in the error state until it is reset. Other instances are untouched.
use fmi2::abi::*;
use fmi2::export;
use fmi2::{CoSimModel, ModelInfo, Variable};
use serde::{Deserialize, Serialize};
use std::ffi::{c_void, CStr};
use std::ptr::null;
use std::sync::Mutex;

/// Doubles its input, and panics when asked to step with a negative one.
#[derive(Clone, Default, Serialize, Deserialize)]
struct Fragile {
    u: f64,
    y: f64,
}

static VARIABLES: [Variable<Fragile>; 2] = [
    Variable::input("u", "", "input", |m| m.u, |m, v| m.u = v),
    Variable::output("y", "", "2 u at the last step", |m| m.y),
];

impl CoSimModel for Fragile {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Fragile",
        description: "panics on negative input",
        default_experiment: (0.0, 1.0, 0.1),
        equations: "y = 2 u",
    };
    fn variables() -> &'static [Variable<Self>] {
        &VARIABLES
    }
    fn do_step(&mut self, _t: f64, _h: f64, _w: &mut Vec<String>) -> Result<(), String> {
        // The `%` checks that the glue escapes it and the host's formatting
        // logger turns `%%` back into one `%`.
        assert!(self.u >= 0.0, "u = {} is negative (0 % of it allowed)", self.u);
        self.y = 2.0 * self.u;
        Ok(())
    }
}

unsafe extern "C" fn logger(
    env: *mut c_void,
    _: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    msg: fmi2String,
) {
    let sink = &*(env as *const Mutex<Vec<(fmi2Status, String, String)>>);
    let text = |s: fmi2String| CStr::from_ptr(s).to_string_lossy().into_owned();
    sink.lock().unwrap().push((status, text(category), text(msg)));
}

#[test]
fn a_panicking_step_is_an_error_not_a_crash() {
    let log: Mutex<Vec<(fmi2Status, String, String)>> = Mutex::new(Vec::new());
    let target = fmi2::import::LogTarget::new(logger, &log as *const _ as *const c_void);
    let callbacks = target.callbacks();
    let guid = std::ffi::CString::new(fmi2::model::guid::<Fragile>()).unwrap();
    unsafe {
        let start = |name: &CStr, u: f64| {
            let c = export::instantiate::<Fragile>(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &callbacks,
                0,
            );
            assert!(!c.is_null());
            assert_eq!(export::setup_experiment::<Fragile>(c, 0, 0.0, 0.0), fmi2Status::OK);
            assert_eq!(export::set_real::<Fragile>(c, &0, 1, &u), fmi2Status::OK);
            assert_eq!(export::enter_initialization_mode::<Fragile>(c), fmi2Status::OK);
            assert_eq!(export::exit_initialization_mode::<Fragile>(c), fmi2Status::OK);
            c
        };
        let bad = start(c"bad", -1.0);
        let good = start(c"good", 3.0);

        let hook = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {})); // keep the test output clean
        let status = export::do_step::<Fragile>(bad, 0.0, 0.1);
        std::panic::set_hook(hook);
        assert_eq!(status, fmi2Status::ERROR);
        let logged = log.lock().unwrap().clone();
        assert!(
            logged.iter().any(|(s, cat, m)| *s == fmi2Status::ERROR
                && cat == "logStatusError"
                && m.contains("internal error: u = -1 is negative (0 % of it allowed)")),
            "{logged:?}"
        );
        assert_eq!(
            export::do_step::<Fragile>(bad, 0.0, 0.1),
            fmi2Status::ERROR,
            "in the error state until reset"
        );

        // The other instance steps on.
        assert_eq!(export::do_step::<Fragile>(good, 0.0, 0.1), fmi2Status::OK);
        let mut y = 0.0;
        assert_eq!(export::get_real::<Fragile>(good, &1, 1, &mut y), fmi2Status::OK);
        assert_eq!(y, 6.0);

        // Reset recovers the failed one.
        assert_eq!(export::reset::<Fragile>(bad), fmi2Status::OK);
        assert_eq!(export::set_real::<Fragile>(bad, &0, 1, &1.0), fmi2Status::OK);
        assert_eq!(
            export::get_real::<Fragile>(bad, null(), 0, std::ptr::null_mut()),
            fmi2Status::ERROR,
            "no get in Instantiated"
        );

        export::free_instance::<Fragile>(bad);
        export::free_instance::<Fragile>(good);
    }
}
