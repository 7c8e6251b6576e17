//! `AGVSIM_FMU_UNPACK_LIMIT` sets the limit of a process (its own test
//! binary, as the variable is process-wide).
mod common;

#[test]
fn the_variable_sets_the_limit_and_a_bad_value_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let md = common::description("Gain", "");
    let fmu = common::zip(
        dir.path(),
        "Small.fmu",
        &[("modelDescription.xml", md.as_bytes()), ("resources/data.bin", &[7u8; 4096])],
    );
    let root = dir.path().join("cache");
    std::env::remove_var("AGVSIM_FMU_UNPACK_LIMIT");
    assert_eq!(fmi2::import::unpack_limit(), Ok(fmi2::import::DEFAULT_UNPACK_LIMIT));
    std::env::set_var("AGVSIM_FMU_UNPACK_LIMIT", "4000");
    let e = fmi2::import::unpack_cached(&fmu, &root).unwrap_err();
    assert!(e.contains("limit of 4000 bytes"), "{e}");
    std::env::set_var("AGVSIM_FMU_UNPACK_LIMIT", "4 GB");
    let e = fmi2::import::unpack_cached(&fmu, &root).unwrap_err();
    assert!(e.contains("AGVSIM_FMU_UNPACK_LIMIT=\"4 GB\" is not a number of bytes"), "{e}");
    std::env::set_var("AGVSIM_FMU_UNPACK_LIMIT", "100000");
    assert!(fmi2::import::unpack_cached(&fmu, &root).is_ok());
}
