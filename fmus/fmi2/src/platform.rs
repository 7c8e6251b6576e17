//! The FMI 2.0 platforms (ch. 2.3: the folders under `binaries/`) and the
//! one this build runs on: where the packager puts a unit's library, where
//! the importer looks for it and what `cargo xtask fmus --merge` accepts.
//!
//! The standard names a platform by operating system and word size only,
//! so an arm64 Mac is `darwin64` and an aarch64 Linux `linux64`, as FMPy
//! and the reference FMUs have it.

/// One `binaries/<name>/` folder and the extension of its libraries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Platform {
    pub name: &'static str,
    pub library_extension: &'static str,
}

impl Platform {
    /// The file name of the library of the unit `model_identifier`.
    pub fn library_file(&self, model_identifier: &str) -> String {
        format!("{model_identifier}.{}", self.library_extension)
    }

    /// Its archive entry (zip names are always `/`-separated).
    pub fn library_entry(&self, model_identifier: &str) -> String {
        format!("binaries/{}/{}", self.name, self.library_file(model_identifier))
    }
}

/// Every platform FMI 2.0 names.
pub const PLATFORMS: &[Platform] = &[
    Platform { name: "win32", library_extension: "dll" },
    Platform { name: "win64", library_extension: "dll" },
    Platform { name: "linux32", library_extension: "so" },
    Platform { name: "linux64", library_extension: "so" },
    Platform { name: "darwin32", library_extension: "dylib" },
    Platform { name: "darwin64", library_extension: "dylib" },
];

const OS: &str = if cfg!(target_os = "windows") {
    "win"
} else if cfg!(target_os = "macos") {
    "darwin"
} else {
    "linux"
};
const BITS: &str = if cfg!(target_pointer_width = "64") { "64" } else { "32" };

#[cfg(not(any(target_os = "windows", target_os = "macos", target_os = "linux")))]
compile_error!("FMI 2.0 names no binaries/ folder for this operating system");

/// The platform this build runs on.
pub fn this() -> Platform {
    let name = format!("{OS}{BITS}");
    *PLATFORMS.iter().find(|p| p.name == name).expect("every OS and word size above is listed")
}

/// The file name cargo gives the `cdylib` of `crate_name` on this platform
/// (`libgain.so`, `gain.dll`, `libgain.dylib`).
pub fn cargo_library_name(crate_name: &str) -> String {
    use std::env::consts::{DLL_PREFIX, DLL_SUFFIX};
    format!("{DLL_PREFIX}{crate_name}{DLL_SUFFIX}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn this_platform_is_the_one_of_the_build() {
        let expected = if cfg!(all(target_os = "linux", target_pointer_width = "64")) {
            ("linux64", "so")
        } else if cfg!(all(target_os = "windows", target_pointer_width = "64")) {
            ("win64", "dll")
        } else if cfg!(all(target_os = "macos", target_pointer_width = "64")) {
            ("darwin64", "dylib")
        } else {
            return;
        };
        let this = this();
        assert_eq!((this.name, this.library_extension), expected);
        assert_eq!(this.library_extension, std::env::consts::DLL_EXTENSION);
        assert_eq!(
            this.library_entry("Gain"),
            format!("binaries/{}/Gain.{}", expected.0, expected.1)
        );
    }
}
