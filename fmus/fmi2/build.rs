//! Builds the host's variadic logger (`src/import/format_logger.c`): stable
//! Rust cannot define a C variadic function, so this one is C.
fn main() {
    println!("cargo:rerun-if-changed=src/import/format_logger.c");
    cc::Build::new()
        .file("src/import/format_logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("agvsim_fmi2_format_logger");
}
