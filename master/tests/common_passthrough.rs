// Systems of C Passthrough FMUs (y_i = gain u_i, direct feedthrough), for the algebraic-loop
// test and the master-overhead benchmark.
use cosim::ssp::{Component, Connection, Connector, ConnectorKind, System, write_ssp};
use std::path::{Path, PathBuf};

/// Components `names` and every signal i = 1..3 of each link `(from, to)`; components that
/// are no link's target get no input connectors. Written as `dir/<name>.ssp`.
pub fn passthrough_system(
    dir: &Path,
    name: &str,
    names: &[&str],
    links: &[(&str, &str)],
) -> PathBuf {
    let mut sys = System::new(name);
    for n in names {
        let fed = links.iter().any(|(_, to)| to == n);
        let mut c = Component::fmu(*n, "resources/Passthrough.fmu");
        for i in 1..=3 {
            if fed {
                c.connectors
                    .push(Connector::real(format!("u_{i}"), ConnectorKind::Input));
            }
            c.connectors
                .push(Connector::real(format!("y_{i}"), ConnectorKind::Output));
        }
        sys.components.push(c);
    }
    for (from, to) in links {
        for i in 1..=3 {
            sys.connections.push(Connection::new(
                *from,
                format!("y_{i}"),
                *to,
                format!("u_{i}"),
            ));
        }
    }
    let path = dir.join(format!("{name}.ssp"));
    write_ssp(
        &path,
        &sys,
        &[("resources/Passthrough.fmu", env!("PASSTHROUGH_FMU"))],
        &[],
    )
    .expect("ssp written");
    path
}
