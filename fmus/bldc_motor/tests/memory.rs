//! 10,000 instantiate/free cycles leave the process's memory flat: neither
//! the glue nor the importer leaks an instance, its log or its FMU states.
//! (Its own test binary, so no other test allocates meanwhile.)
mod common;

use common::{fmu, running};
use fmi2::import::Fmu;

/// Resident set size of this process [bytes], from /proc/self/statm.
fn resident_bytes() -> usize {
    let statm = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: usize = statm.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4096
}

fn cycles(fmu: &Fmu, n: usize) {
    for i in 0..n {
        let mut inst = running(fmu, "cycle", 24.0, 10.0);
        inst.do_step(0.0, 1e-3).unwrap();
        // A state left unfreed must go with its instance.
        let _unfreed = inst.get_fmu_state().unwrap();
        if i % 2 == 0 {
            // Errors allocate messages; they must be freed too.
            assert!(inst.do_step(5.0, 1e-3).is_err());
        }
        inst.take_log();
    }
}

#[test]
fn ten_thousand_instantiate_free_cycles_leave_memory_flat() {
    // Loaded once: loading reads the archive, which is not what is measured.
    let fmu = fmu();
    cycles(&fmu, 1_000); // warm up the allocator's pools
    let before = resident_bytes();
    cycles(&fmu, 10_000);
    let growth = resident_bytes().saturating_sub(before);
    // An instance with its log and state is ~1 kB: a leak would add ~10 MB.
    assert!(growth < 1 << 20, "resident memory grew by {growth} bytes");
}
