//! Prints a SyncController modelDescription.xml, documentation or README table (used by
//! `cargo xtask fmu`): `sync-controller-description [n2|n4|n6] xml|html|markdown|check` for
//! FMI 2.0 (n = 3, or SyncController2/4/6), `sync-controller-description fmi3 xml` for FMI 3.0.
use SyncController::{SyncControllerN, fmu3::SyncController3};
use fmi2::description::description_main as fmi2_main;

fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        ["fmi3", what] => fmi3::description::description_main::<SyncController3>(what),
        ["n2", what] => fmi2_main::<SyncControllerN<2>>(what),
        ["n4", what] => fmi2_main::<SyncControllerN<4>>(what),
        ["n6", what] => fmi2_main::<SyncControllerN<6>>(what),
        [what] => fmi2_main::<SyncControllerN<3>>(what),
        _ => {
            eprintln!("usage: sync-controller-description [n2|n4|n6|fmi3] xml|html|markdown|check");
            std::process::ExitCode::from(2)
        }
    }
}
