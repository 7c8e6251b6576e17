//! A loaded FMU: its description, its library and its resolved functions.
use super::instance::Instance;
use super::logger::{allocate, free, host_logger, LogSink, LogTarget};
use super::unpack::{has_entry, read_entry, unpack, unpack_limit};
use super::{CallError, Functions, LoadError};
use crate::abi::*;
use crate::schema::ModelDescription;
use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// A loaded FMU; cheap to clone, shared by its instances.
#[derive(Clone)]
pub struct Fmu(pub(super) Arc<Loaded>);

pub(super) struct Loaded {
    pub(super) functions: Functions,
    path: PathBuf,
    model_description: Arc<ModelDescription>,
    resources_uri: CString,
    _library: libloading::Library,
}

/// Reads the model description of the `.fmu` at `path` straight from the
/// archive, unpacking nothing and opening no library: what `agvsim
/// inspect` needs, and the first thing [`Fmu::load`] does, so that a
/// description that breaks the standard is refused before anything is
/// unpacked or opened.
pub fn read_model_description(path: &Path) -> Result<ModelDescription, LoadError> {
    let at = |what: &dyn std::fmt::Display| LoadError(format!("{}: {what}", path.display()));
    let limit = unpack_limit().map_err(|e| at(&e))?;
    let xml = read_entry(path, "modelDescription.xml", limit).map_err(|e| at(&e))?;
    ModelDescription::from_xml(&xml).map_err(|e| at(&format!("modelDescription.xml: {e}")))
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

/// An `.fmu` read from its zip alone: its model description (refused if it
/// breaks the standard) and the check that it has a binary for this
/// platform, with nothing unpacked and no library opened. It is what
/// `agvsim check` needs; [`FmuArchive::load`] unpacks and opens it for a
/// run (whose loading can still find what only the library shows: a
/// missing `fmi2*` function, a library the dynamic loader refuses).
#[derive(Clone)]
pub struct FmuArchive {
    path: PathBuf,
    model_description: Arc<ModelDescription>,
}

impl FmuArchive {
    pub fn read(path: &Path) -> Result<Self, LoadError> {
        let at = |what: &dyn std::fmt::Display| LoadError(format!("{}: {what}", path.display()));
        let model_description = read_model_description(path)?;
        let id = &model_description
            .co_simulation
            .as_ref()
            .ok_or_else(|| at(&"not a Co-Simulation FMU (no <CoSimulation> element)"))?
            .model_identifier;
        let platform = crate::platform::this();
        let binary = platform.library_entry(id);
        if !has_entry(path, &binary).map_err(|e| at(&e))? {
            return Err(at(&format!("no binary for {} (expected {binary})", platform.name)));
        }
        Ok(Self { path: path.to_owned(), model_description: Arc::new(model_description) })
    }

    pub fn path(&self) -> &Path {
        &self.path
    }

    pub fn model_description(&self) -> &ModelDescription {
        &self.model_description
    }

    /// Unpacks (into the cache) and opens the archive.
    pub fn load(&self) -> Result<Fmu, LoadError> {
        let path = &self.path;
        let at = |what: &dyn std::fmt::Display| LoadError(format!("{}: {what}", path.display()));
        let dir = unpack(path).map_err(|e| at(&e))?;
        let id = &self
            .model_description
            .co_simulation
            .as_ref()
            .expect("read checks it")
            .model_identifier;
        let platform = crate::platform::this();
        let binary = dir.join("binaries").join(platform.name).join(platform.library_file(id));
        // SAFETY: opening a shared library runs its initialisers; an FMU's
        // are the FMU author's responsibility, as in every FMI host.
        let library =
            unsafe { libloading::Library::new(&binary) }.map_err(|e| at(&with_causes(&e)))?;
        // SAFETY: these symbols are the FMI 2.0 functions of that name.
        let functions = unsafe { Functions::resolve(&library) }
            .map_err(|missing| at(&format!("{} lacks {}", binary.display(), missing.join(", "))))?;
        let resources_uri = CString::new(crate::resource_uri::from_path(&dir.join("resources")))
            .map_err(|e| at(&e))?;
        Ok(Fmu(Arc::new(Loaded {
            functions,
            path: self.path.clone(),
            model_description: self.model_description.clone(),
            resources_uri,
            _library: library,
        })))
    }
}

impl Fmu {
    /// Reads ([`FmuArchive::read`]), unpacks and opens the `.fmu` at `path`.
    pub fn load(path: &Path) -> Result<Self, LoadError> {
        FmuArchive::read(path)?.load()
    }

    /// The archive it was loaded from.
    pub fn path(&self) -> &Path {
        &self.0.path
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
        let target = Box::new(LogTarget::new(host_logger, &*sink as *const LogSink as _));
        let callbacks = Box::new(fmi2CallbackFunctions {
            allocateMemory: Some(allocate),
            freeMemory: Some(free),
            ..target.callbacks()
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
            _log_target: target,
            log: sink,
        })
    }
}
