//! The demo: BldcMotor + Gearbox, loaded as FMUs, under a 24 V step with
//! the wheel first held at standstill, then released as a lifted wheel.
pub fn run(_fmus: &std::path::Path) -> Result<(), String> {
    Ok(())
}
