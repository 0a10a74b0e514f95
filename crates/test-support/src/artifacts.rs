//! The packed FMUs and SSP that `cargo xtask fmu` and `cargo xtask ssp` build into `target/`.
//!
//! Plain `cargo test` does not build them: a test that needs a missing one returns early, and
//! the test binary says so once, on the terminal (not captured), naming the command that builds
//! it. Under `cargo xtask test`, which builds them and sets `SYNCFMU_REQUIRE_ARTIFACTS=1`, a
//! missing artifact is a failure, never a skip.
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Once;

static NOTICE: Once = Once::new();

/// `path` if it exists; else None after the one-line notice (or a panic under `cargo xtask test`).
fn require(path: PathBuf, built_by: &str) -> Option<PathBuf> {
    if path.is_file() {
        return Some(path);
    }
    if std::env::var_os("SYNCFMU_REQUIRE_ARTIFACTS").is_some() {
        panic!(
            "{} not found although `cargo xtask test` should have built it ({built_by})",
            path.display()
        );
    }
    NOTICE.call_once(|| {
        let exe = std::env::current_exe().ok();
        let name = exe
            .as_deref()
            .and_then(Path::file_stem)
            .map_or("?".into(), |s| s.to_string_lossy().into_owned());
        // The test binary's name without cargo's hash suffix.
        let name = name.rsplit_once('-').map_or(name.as_str(), |(n, _)| n);
        let _ = writeln!(
            std::io::stderr(),
            "SKIPPED the tests of {name} that need {}: not built; run `{built_by}` first (or `cargo xtask test`, which runs everything)",
            path.display()
        );
    });
    None
}

/// `$FMU_DIR/<id>.fmu`, `FMU_DIR` defaulting to `<repo>/target/fmu`.
pub fn fmu(id: &str) -> Option<PathBuf> {
    let dir =
        std::env::var_os("FMU_DIR").map_or_else(|| crate::root().join("target/fmu"), PathBuf::from);
    require(dir.join(format!("{id}.fmu")), "cargo xtask fmu")
}

/// `target/ssp/PrrTriangle.ssp`.
pub fn triangle_ssp() -> Option<PathBuf> {
    require(
        crate::root().join("target/ssp/PrrTriangle.ssp"),
        "cargo xtask ssp",
    )
}

/// `target/ssp/<name>.ssp`, one of the systems `cargo xtask ssp` packs (e.g.
/// `HexapodCircle_pid`).
pub fn ssp(name: &str) -> Option<PathBuf> {
    require(
        crate::root().join(format!("target/ssp/{name}.ssp")),
        "cargo xtask ssp",
    )
}

/// `target/ssp/PrrTriangle3.ssp`: the triangle through the FMI 3.0 FMUs.
pub fn triangle3_ssp() -> Option<PathBuf> {
    require(
        crate::root().join("target/ssp/PrrTriangle3.ssp"),
        "cargo xtask ssp",
    )
}
