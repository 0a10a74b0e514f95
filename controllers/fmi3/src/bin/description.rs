//! Prints the FMI 3.0 SyncController modelDescription.xml (used by `cargo xtask fmu`).
fn main() -> std::process::ExitCode {
    fmi3::description::description_main::<fmi3_SyncController::SyncController3>()
}
