//! Prints a SyncController modelDescription.xml, documentation or README table (used by
//! `cargo xtask fmu`): `sync-controller-description [n2|n4|n6] xml|html|markdown|check` for
//! FMI 2.0 (n = 3, or SyncController2/4/6), `sync-controller-description fmi3 xml` for FMI 3.0.
//! A build for one FMU (an export feature on) prints that FMU's only.
#[cfg(any(fmu = "fmi2", fmu = "n2", fmu = "n4", fmu = "n6"))]
use SyncController::SyncControllerN;
#[cfg(any(fmu = "fmi2", fmu = "n2", fmu = "n4", fmu = "n6"))]
use fmi2::description::description_main as fmi2_main;

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        #[cfg(fmu = "fmi3")]
        ["fmi3", what] => {
            fmi3::description::description_main::<SyncController::fmu3::SyncController3>(what)
        }
        #[cfg(fmu = "n2")]
        ["n2", what] => fmi2_main::<SyncControllerN<2>>(what),
        #[cfg(fmu = "n4")]
        ["n4", what] => fmi2_main::<SyncControllerN<4>>(what),
        #[cfg(fmu = "n6")]
        ["n6", what] => fmi2_main::<SyncControllerN<6>>(what),
        #[cfg(fmu = "fmi2")]
        [what] => fmi2_main::<SyncControllerN<3>>(what),
        _ => {
            eprintln!("usage: sync-controller-description [n2|n4|n6|fmi3] xml|html|markdown|check");
            std::process::ExitCode::from(2)
        }
    }
}
