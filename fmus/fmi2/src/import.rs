//! The importer: loads any FMI 2.0 Co-Simulation `.fmu` and calls it
//! through a safe API. The orchestrator and every test host use it, so
//! there is one importer.
//!
//! Loading unzips the archive into a cache directory named by the SHA-256
//! of its bytes (reused across runs; an extraction is renamed into place
//! whole, so runs that start at once never see half of one), reads
//! `modelDescription.xml` with the tolerant [`crate::schema`], opens
//! `binaries/linux64/<modelIdentifier>.so` with libloading and resolves
//! every common and Co-Simulation `fmi2*` function up front, naming all that
//! are missing.
//!
//! The logger: FMI declares it variadic (`message` is a printf format), and
//! stable Rust cannot define a variadic function. The host logger here is a
//! plain `extern "C"` function with the five fixed arguments, which the
//! x86-64 System V calling convention makes safe to call as the variadic
//! type (ctypes hosts such as FMPy do the same). It therefore sees the
//! format string, not its arguments: messages of FMUs that use `%s`
//! arguments show the format. Our FMUs format in Rust and escape `%`, so
//! their messages arrive whole.
use crate::abi::*;
use crate::schema::ModelDescription;
use std::ffi::{c_void, CStr, CString};
use std::path::Path;
use std::sync::{Arc, Mutex};

/// Why an FMU could not be loaded.
#[derive(Debug)]
pub struct LoadError(pub String);

impl std::fmt::Display for LoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for LoadError {}

/// Declares [`Functions`] and how each field is resolved.
macro_rules! functions {
    ($($field:ident: $ty:ident = $symbol:literal,)*) => {
        /// Every common and Co-Simulation function of an FMI 2.0 FMU.
        #[allow(non_snake_case)]
        pub struct Functions {
            $(pub $field: $ty,)*
        }

        impl Functions {
            /// Resolves every symbol, or names all that are missing.
            ///
            /// # Safety
            /// The library's symbols of these names have the FMI 2.0 types.
            unsafe fn resolve(lib: &libloading::Library) -> Result<Self, Vec<&'static str>> {
                let mut missing = Vec::new();
                $(let $field = lib.get::<$ty>(concat!($symbol, "\0").as_bytes()).map(|s| *s).map_err(|_| missing.push($symbol));)*
                match ($($field,)*) {
                    ($(Ok($field),)*) => Ok(Self { $($field,)* }),
                    _ => Err(missing),
                }
            }
        }
    };
}

functions! {
    get_types_platform: fmi2GetTypesPlatformTYPE = "fmi2GetTypesPlatform",
    get_version: fmi2GetVersionTYPE = "fmi2GetVersion",
    set_debug_logging: fmi2SetDebugLoggingTYPE = "fmi2SetDebugLogging",
    instantiate: fmi2InstantiateTYPE = "fmi2Instantiate",
    free_instance: fmi2FreeInstanceTYPE = "fmi2FreeInstance",
    setup_experiment: fmi2SetupExperimentTYPE = "fmi2SetupExperiment",
    enter_initialization_mode: fmi2EnterInitializationModeTYPE = "fmi2EnterInitializationMode",
    exit_initialization_mode: fmi2ExitInitializationModeTYPE = "fmi2ExitInitializationMode",
    terminate: fmi2TerminateTYPE = "fmi2Terminate",
    reset: fmi2ResetTYPE = "fmi2Reset",
    get_real: fmi2GetRealTYPE = "fmi2GetReal",
    get_integer: fmi2GetIntegerTYPE = "fmi2GetInteger",
    get_boolean: fmi2GetBooleanTYPE = "fmi2GetBoolean",
    get_string: fmi2GetStringTYPE = "fmi2GetString",
    set_real: fmi2SetRealTYPE = "fmi2SetReal",
    set_integer: fmi2SetIntegerTYPE = "fmi2SetInteger",
    set_boolean: fmi2SetBooleanTYPE = "fmi2SetBoolean",
    set_string: fmi2SetStringTYPE = "fmi2SetString",
    get_fmu_state: fmi2GetFMUstateTYPE = "fmi2GetFMUstate",
    set_fmu_state: fmi2SetFMUstateTYPE = "fmi2SetFMUstate",
    free_fmu_state: fmi2FreeFMUstateTYPE = "fmi2FreeFMUstate",
    serialized_fmu_state_size: fmi2SerializedFMUstateSizeTYPE = "fmi2SerializedFMUstateSize",
    serialize_fmu_state: fmi2SerializeFMUstateTYPE = "fmi2SerializeFMUstate",
    deserialize_fmu_state: fmi2DeSerializeFMUstateTYPE = "fmi2DeSerializeFMUstate",
    get_directional_derivative: fmi2GetDirectionalDerivativeTYPE = "fmi2GetDirectionalDerivative",
    set_real_input_derivatives: fmi2SetRealInputDerivativesTYPE = "fmi2SetRealInputDerivatives",
    get_real_output_derivatives: fmi2GetRealOutputDerivativesTYPE = "fmi2GetRealOutputDerivatives",
    do_step: fmi2DoStepTYPE = "fmi2DoStep",
    cancel_step: fmi2CancelStepTYPE = "fmi2CancelStep",
    get_status: fmi2GetStatusTYPE = "fmi2GetStatus",
    get_real_status: fmi2GetRealStatusTYPE = "fmi2GetRealStatus",
    get_integer_status: fmi2GetIntegerStatusTYPE = "fmi2GetIntegerStatus",
    get_boolean_status: fmi2GetBooleanStatusTYPE = "fmi2GetBooleanStatus",
    get_string_status: fmi2GetStringStatusTYPE = "fmi2GetStringStatus",
}

/// A loaded FMU; cheap to clone, shared by its instances.
#[derive(Clone)]
pub struct Fmu(Arc<Loaded>);

struct Loaded {
    functions: Functions,
    model_description: ModelDescription,
    resources_uri: CString,
    _library: libloading::Library,
}

/// Where unpacked FMUs are kept: `$AGVSIM_CACHE`, else
/// `$XDG_CACHE_HOME/agvsim/fmus`, else `~/.cache/agvsim/fmus`.
pub fn cache_root() -> std::path::PathBuf {
    let var = |name| std::env::var_os(name).filter(|v| !v.is_empty()).map(std::path::PathBuf::from);
    var("AGVSIM_CACHE")
        .or_else(|| var("XDG_CACHE_HOME").map(|d| d.join("agvsim").join("fmus")))
        .or_else(|| var("HOME").map(|d| d.join(".cache").join("agvsim").join("fmus")))
        .unwrap_or_else(|| std::env::temp_dir().join("agvsim-fmus"))
}

/// Reads the model description of the `.fmu` at `path` (unpacking it into
/// the cache) without opening its library: what `agvsim inspect` needs.
pub fn read_model_description(path: &Path) -> Result<ModelDescription, LoadError> {
    unpack_description(path).map(|(md, _)| md)
}

fn unpack_description(path: &Path) -> Result<(ModelDescription, std::path::PathBuf), LoadError> {
    let at = |what: &dyn std::fmt::Display| LoadError(format!("{}: {what}", path.display()));
    let dir = unpack(path).map_err(|e| at(&e))?;
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml"))
        .map_err(|e| at(&format!("modelDescription.xml: {e}")))?;
    let md =
        ModelDescription::from_xml(&xml).map_err(|e| at(&format!("modelDescription.xml: {e}")))?;
    Ok((md, dir))
}

/// An error with the chain of its causes (the dynamic loader's reason, for
/// one, is the source of libloading's "dlopen failed").
fn with_causes(e: &dyn std::error::Error) -> String {
    let mut text = e.to_string();
    let mut cause = e.source();
    while let Some(c) = cause {
        text.push_str(&format!(": {c}"));
        cause = c.source();
    }
    text
}

/// Unpacks the archive at `path` into the FMU cache (once per content) and
/// returns its directory.
fn unpack(path: &Path) -> Result<std::path::PathBuf, String> {
    unpack_cached(path, &cache_root())
}

/// Unpacks the zip archive at `path` into `root/<SHA-256 of its bytes>`
/// once per content and returns that directory (FMUs here, SSP archives in
/// the orchestrator). The file is streamed, never held in memory whole, and
/// each unpack is renamed into place in one step, so concurrent runs never
/// see a half-written directory.
pub fn unpack_cached(path: &Path, root: &Path) -> Result<std::path::PathBuf, String> {
    use sha2::Digest;
    let mut file = std::fs::File::open(path).map_err(|e| e.to_string())?;
    let mut hasher = sha2::Sha256::new();
    std::io::copy(&mut file, &mut hasher).map_err(|e| e.to_string())?;
    let hash = hasher.finalize();
    let dir = root.join(hash.iter().map(|b| format!("{b:02x}")).collect::<String>());
    if dir.exists() {
        return Ok(dir);
    }
    std::fs::create_dir_all(root).map_err(|e| format!("cache {}: {e}", root.display()))?;
    let partial = tempfile::Builder::new()
        .prefix(".unpacking-")
        .tempdir_in(root)
        .map_err(|e| format!("cache {}: {e}", root.display()))?;
    let mut archive = zip::ZipArchive::new(std::io::BufReader::new(file))
        .map_err(|e| format!("not a zip archive ({e})"))?;
    archive.extract(partial.path()).map_err(|e| format!("cannot unzip ({e})"))?;
    match std::fs::rename(partial.path(), &dir) {
        Ok(()) => Ok(dir),
        // Another run renamed the same content into place first.
        Err(_) if dir.exists() => Ok(dir),
        Err(e) => Err(format!("cache {}: {e}", dir.display())),
    }
}

impl Fmu {
    /// Unpacks (into the cache), reads and opens the `.fmu` at `path`.
    pub fn load(path: &Path) -> Result<Self, LoadError> {
        let at = |what: &dyn std::fmt::Display| LoadError(format!("{}: {what}", path.display()));
        let (model_description, dir) = unpack_description(path)?;
        let id = &model_description
            .co_simulation
            .as_ref()
            .ok_or_else(|| at(&"not a Co-Simulation FMU (no <CoSimulation> element)"))?
            .model_identifier;
        let binary = dir.join("binaries").join(crate::package::PLATFORM).join(format!("{id}.so"));
        if !binary.exists() {
            return Err(at(&format!(
                "no binary for {} (expected binaries/{}/{id}.so)",
                crate::package::PLATFORM,
                crate::package::PLATFORM
            )));
        }
        // SAFETY: opening a shared library runs its initialisers; an FMU's
        // are the FMU author's responsibility, as in every FMI host.
        let library =
            unsafe { libloading::Library::new(&binary) }.map_err(|e| at(&with_causes(&e)))?;
        // SAFETY: these symbols are the FMI 2.0 functions of that name.
        let functions = unsafe { Functions::resolve(&library) }
            .map_err(|missing| at(&format!("{id}.so lacks {}", missing.join(", "))))?;
        let resources_uri = CString::new(file_uri(&dir.join("resources"))).map_err(|e| at(&e))?;
        Ok(Self(Arc::new(Loaded {
            functions,
            model_description,
            resources_uri,
            _library: library,
        })))
    }

    pub fn model_description(&self) -> &ModelDescription {
        &self.0.model_description
    }

    /// The raw C functions, for hosts that test the FMU's answers to misuse.
    pub fn functions(&self) -> &Functions {
        &self.0.functions
    }

    /// `fmi2Instantiate` a Co-Simulation instance named `name`. With
    /// `echo`, every message the instance logs is also printed to stderr
    /// with the instance name.
    pub fn instantiate(&self, name: &str, echo: bool) -> Result<Instance, CallError> {
        let sink =
            Box::new(LogSink { name: name.to_owned(), echo, records: Mutex::new(Vec::new()) });
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: logger(host_logger),
            allocateMemory: Some(allocate),
            freeMemory: Some(free),
            stepFinished: None,
            componentEnvironment: &*sink as *const LogSink as *mut c_void,
        });
        let c_name = CString::new(name).unwrap_or_default();
        let guid = CString::new(self.0.model_description.guid.as_str()).unwrap_or_default();
        // SAFETY: all pointers are valid and outlive the instance (the
        // boxes move into it).
        let component = unsafe {
            (self.0.functions.instantiate)(
                c_name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                self.0.resources_uri.as_ptr(),
                &*callbacks,
                fmi2False,
                fmi2False,
            )
        };
        if component.is_null() {
            return Err(CallError {
                instance: name.to_owned(),
                function: "fmi2Instantiate",
                status: fmi2Status::ERROR,
                messages: sink.take().into_iter().map(|r| r.message).collect(),
            });
        }
        Ok(Instance {
            fmu: self.clone(),
            component,
            fatal: false,
            _callbacks: callbacks,
            log: sink,
        })
    }
}

/// `file://` URI of a path, percent-encoding what a URI may not hold.
fn file_uri(path: &Path) -> String {
    let mut uri = String::from("file://");
    for byte in path.to_string_lossy().bytes() {
        match byte {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'/' | b'-' | b'_' | b'.' | b'~' => {
                uri.push(byte as char)
            }
            _ => uri.push_str(&format!("%{byte:02X}")),
        }
    }
    uri.push('/');
    uri
}

/// One message an instance logged.
#[derive(Debug, Clone, PartialEq)]
pub struct LogRecord {
    pub status: fmi2Status,
    pub category: String,
    pub message: String,
}

/// Where an instance's messages go; its address is the instance's
/// `componentEnvironment`.
struct LogSink {
    name: String,
    echo: bool,
    records: Mutex<Vec<LogRecord>>,
}

impl LogSink {
    fn take(&self) -> Vec<LogRecord> {
        std::mem::take(&mut self.records.lock().unwrap_or_else(|p| p.into_inner()))
    }
}

/// A logger with the five fixed arguments of `fmi2CallbackLogger`.
pub type FixedArgumentLogger =
    unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);

/// `f` as the standard's variadic logger type, for a host written in Rust
/// (see the module doc: stable Rust cannot define a variadic function; on
/// x86-64 System V a callee that ignores the variadic part is called
/// correctly through the variadic type, as ctypes hosts rely on too).
pub fn logger(f: FixedArgumentLogger) -> fmi2CallbackLogger {
    // SAFETY: the two types differ only in the trailing `...`, which the
    // callee never reads; the calling convention is the same.
    Some(unsafe {
        std::mem::transmute::<
            FixedArgumentLogger,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(f)
    })
}

unsafe extern "C" fn host_logger(
    environment: fmi2ComponentEnvironment,
    _instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let text = |s: fmi2String| {
        if s.is_null() {
            String::new()
        } else {
            CStr::from_ptr(s).to_string_lossy().into_owned()
        }
    };
    let Some(sink) = (environment as *const LogSink).as_ref() else {
        return;
    };
    let record =
        LogRecord { status, category: text(category), message: text(message).replace("%%", "%") };
    if sink.echo {
        eprintln!("[{}] {:?} {}: {}", sink.name, record.status, record.category, record.message);
    }
    sink.records.lock().unwrap_or_else(|p| p.into_inner()).push(record);
}

extern "C" {
    fn calloc(nobj: usize, size: usize) -> *mut c_void;
    #[link_name = "free"]
    fn c_free(obj: *mut c_void);
}

unsafe extern "C" fn allocate(nobj: usize, size: usize) -> *mut c_void {
    calloc(nobj, size)
}

unsafe extern "C" fn free(obj: *mut c_void) {
    c_free(obj)
}

/// A call that did not succeed: the function, its status and what the
/// instance logged during it.
#[derive(Debug, Clone)]
pub struct CallError {
    pub instance: String,
    pub function: &'static str,
    pub status: fmi2Status,
    pub messages: Vec<String>,
}

impl std::fmt::Display for CallError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {} returned {:?}", self.instance, self.function, self.status)?;
        if !self.messages.is_empty() {
            write!(f, ": {}", self.messages.join("; "))?;
        }
        Ok(())
    }
}

impl std::error::Error for CallError {}

/// A saved FMU state, owned by the instance that made it.
pub struct FmuState(fmi2FMUstate);

/// An instance of an FMU, freed on drop.
///
/// It may move between threads: FMI 2.0 (ch. 2.1.2) lets a host call an
/// instance from any thread as long as it never calls the same instance
/// from two threads at once, which `&mut self` on every call guarantees.
pub struct Instance {
    fmu: Fmu,
    component: fmi2Component,
    fatal: bool,
    _callbacks: Box<fmi2CallbackFunctions>,
    log: Box<LogSink>,
}

// SAFETY: see the doc of `Instance`; the log sink is behind a Mutex.
unsafe impl Send for Instance {}

type CallResult<T> = std::result::Result<T, CallError>;

impl Instance {
    /// The loaded FMU's C functions and this instance's component pointer.
    pub fn raw(&self) -> (&Functions, fmi2Component) {
        (&self.fmu.0.functions, self.component)
    }

    pub fn name(&self) -> &str {
        &self.log.name
    }

    /// Messages logged since the last call of this function.
    pub fn take_log(&self) -> Vec<LogRecord> {
        self.log.take()
    }

    /// Turns a status into a result: `fmi2OK` and `fmi2Warning` succeed.
    fn check(&mut self, function: &'static str, status: fmi2Status) -> CallResult<fmi2Status> {
        if status <= fmi2Status::WARNING {
            return Ok(status);
        }
        self.fatal |= status == fmi2Status::FATAL;
        let records = self.log.records.lock().unwrap_or_else(|p| p.into_inner());
        Err(CallError {
            instance: self.log.name.clone(),
            function,
            status,
            messages: records.iter().rev().take(4).rev().map(|r| r.message.clone()).collect(),
        })
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> CallResult<fmi2Status> {
        let f = self.fmu.0.functions.setup_experiment;
        // SAFETY: a live component of this FMU.
        let s = unsafe {
            f(
                self.component,
                tolerance.is_some() as fmi2Boolean,
                tolerance.unwrap_or(0.0),
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }

    /// Calls one of the functions that take only the component.
    fn call(&mut self, function: &'static str, f: fmi2TerminateTYPE) -> CallResult<fmi2Status> {
        // SAFETY: a live component of this FMU.
        let s = unsafe { f(self.component) };
        self.check(function, s)
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult<fmi2Status> {
        self.call("fmi2EnterInitializationMode", self.fmu.0.functions.enter_initialization_mode)
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult<fmi2Status> {
        self.call("fmi2ExitInitializationMode", self.fmu.0.functions.exit_initialization_mode)
    }

    pub fn terminate(&mut self) -> CallResult<fmi2Status> {
        self.call("fmi2Terminate", self.fmu.0.functions.terminate)
    }

    pub fn reset(&mut self) -> CallResult<fmi2Status> {
        self.call("fmi2Reset", self.fmu.0.functions.reset)
    }

    /// `fmi2DoStep(t, h)`.
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult<fmi2Status> {
        // SAFETY: a live component of this FMU.
        let s = unsafe { (self.fmu.0.functions.do_step)(self.component, t, h, fmi2True) };
        self.check("fmi2DoStep", s)
    }

    /// Reads Real variables into `values` (one per value reference).
    pub fn get_real(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &mut [f64],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        // SAFETY: both slices hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.get_real)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetReal", s)
    }

    pub fn set_real(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[f64],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        // SAFETY: both slices hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.set_real)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetReal", s)
    }

    pub fn get_integer(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &mut [i32],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        // SAFETY: both slices hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.get_integer)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
            )
        };
        self.check("fmi2GetInteger", s)
    }

    pub fn set_integer(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[i32],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        // SAFETY: both slices hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.set_integer)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetInteger", s)
    }

    pub fn get_boolean(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &mut [bool],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        let mut raw = vec![fmi2False; vrs.len()];
        // SAFETY: both buffers hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.get_boolean)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                raw.as_mut_ptr(),
            )
        };
        for (v, r) in values.iter_mut().zip(raw) {
            *v = r != fmi2False;
        }
        self.check("fmi2GetBoolean", s)
    }

    pub fn set_boolean(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[bool],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        let raw: Vec<fmi2Boolean> = values.iter().map(|&b| b as fmi2Boolean).collect();
        // SAFETY: both buffers hold vrs.len() elements.
        let s = unsafe {
            (self.fmu.0.functions.set_boolean)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                raw.as_ptr(),
            )
        };
        self.check("fmi2SetBoolean", s)
    }

    pub fn set_string(
        &mut self,
        vrs: &[fmi2ValueReference],
        values: &[&str],
    ) -> CallResult<fmi2Status> {
        assert_eq!(vrs.len(), values.len(), "one value per value reference");
        let owned: Vec<CString> =
            values.iter().map(|v| CString::new(v.replace('\0', "")).unwrap_or_default()).collect();
        let ptrs: Vec<fmi2String> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: both buffers hold vrs.len() elements; the strings outlive the call.
        let s = unsafe {
            (self.fmu.0.functions.set_string)(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                ptrs.as_ptr(),
            )
        };
        self.check("fmi2SetString", s)
    }

    pub fn get_fmu_state(&mut self) -> CallResult<FmuState> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: `state` is a valid slot.
        let s = unsafe { (self.fmu.0.functions.get_fmu_state)(self.component, &mut state) };
        self.check("fmi2GetFMUstate", s).map(|_| FmuState(state))
    }

    pub fn set_fmu_state(&mut self, state: &FmuState) -> CallResult<fmi2Status> {
        // SAFETY: a state this instance made.
        let s = unsafe { (self.fmu.0.functions.set_fmu_state)(self.component, state.0) };
        self.check("fmi2SetFMUstate", s)
    }

    pub fn free_fmu_state(&mut self, mut state: FmuState) -> CallResult<fmi2Status> {
        // SAFETY: a state this instance made, freed once (it is moved in).
        let s = unsafe { (self.fmu.0.functions.free_fmu_state)(self.component, &mut state.0) };
        self.check("fmi2FreeFMUstate", s)
    }

    pub fn serialize_fmu_state(&mut self, state: &FmuState) -> CallResult<Vec<u8>> {
        let mut size = 0usize;
        // SAFETY: `size` is a valid slot.
        let s = unsafe {
            (self.fmu.0.functions.serialized_fmu_state_size)(self.component, state.0, &mut size)
        };
        self.check("fmi2SerializedFMUstateSize", s)?;
        let mut bytes = vec![0u8; size];
        // SAFETY: the buffer holds `size` bytes.
        let s = unsafe {
            (self.fmu.0.functions.serialize_fmu_state)(
                self.component,
                state.0,
                bytes.as_mut_ptr() as *mut fmi2Byte,
                size,
            )
        };
        self.check("fmi2SerializeFMUstate", s).map(|_| bytes)
    }

    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> CallResult<FmuState> {
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: the buffer holds bytes.len() bytes; `state` is a valid slot.
        let s = unsafe {
            (self.fmu.0.functions.deserialize_fmu_state)(
                self.component,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut state,
            )
        };
        self.check("fmi2DeSerializeFMUstate", s).map(|_| FmuState(state))
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        // After fmi2Fatal the standard allows no further call at all.
        if !self.fatal {
            // SAFETY: a live component, freed once.
            unsafe { (self.fmu.0.functions.free_instance)(self.component) };
        }
    }
}
