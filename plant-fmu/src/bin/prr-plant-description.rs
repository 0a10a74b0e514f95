//! Prints the PrrPlant modelDescription.xml, documentation or README table (used by
//! `cargo xtask fmu`): `prr-plant-description xml|html|markdown|check` for FMI 2.0,
//! `prr-plant-description fmi3 xml` for FMI 3.0.
fn main() -> std::process::ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.iter().map(String::as_str).collect::<Vec<_>>()[..] {
        ["fmi3", what] => fmi3::description::description_main::<PrrPlant::fmu3::PrrPlant3>(what),
        [what] => fmi2::description::description_main::<PrrPlant::PrrPlant>(what),
        _ => {
            eprintln!("usage: prr-plant-description [fmi3] xml|html|markdown|check");
            std::process::ExitCode::from(2)
        }
    }
}
