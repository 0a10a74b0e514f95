//! Prints the PrrTrajectory modelDescription.xml, documentation or README table (used by
//! `cargo xtask fmu`): `prr-trajectory-description xml|html|markdown|check` for FMI 2.0,
//! `prr-trajectory-description fmi3 xml` for FMI 3.0.
fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        ["fmi3", what] => {
            fmi3::description::description_main::<PrrTrajectory::fmu3::PrrTrajectory3>(what)
        }
        [what] => fmi2::description::description_main::<PrrTrajectory::PrrTrajectory>(what),
        _ => {
            eprintln!("usage: prr-trajectory-description [fmi3] xml|html|markdown|check");
            std::process::ExitCode::from(2)
        }
    }
}
