//! The Modelica Reference FMUs, built from the third-party source snapshot in
//! `../shared/reference-fmus` (BSD-2; test data, never copied into the project) for the
//! master's conformance tests.
//!
//! `cargo xtask test` builds FMI 2.0 and FMI 3.0 with cmake into
//! `target/reference-fmus/{2.0,3.0}/<Model>.fmu` and hands the directory to the tests in the
//! environment variable `REFERENCE_FMUS`. Where the source or cmake is absent it says so in one
//! line and the tests that need the FMUs skip.

use crate::prereq::find_cmake;
use anyhow::{Context, Result, bail};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The environment variable that tells the tests where the built FMUs are.
pub const ENV: &str = "REFERENCE_FMUS";

/// The source snapshot: `$REFERENCE_FMUS_SRC`, else `../shared/reference-fmus` next to the root.
fn source(root: &Path) -> PathBuf {
    std::env::var_os("REFERENCE_FMUS_SRC")
        .map(PathBuf::from)
        .unwrap_or_else(|| root.join("../shared/reference-fmus"))
}

/// Build both FMI versions; returns `target/reference-fmus`, or None (with the one-line reason
/// printed) where the source or cmake is absent.
pub fn build(root: &Path, venv: Option<&Path>) -> Result<Option<PathBuf>> {
    let src = source(root);
    if !src.join("CMakeLists.txt").is_file() {
        eprintln!(
            "xtask: SKIPPED the Reference FMU conformance tests: no source at {} (set REFERENCE_FMUS_SRC)",
            src.display()
        );
        return Ok(None);
    }
    let Some(cmake) = find_cmake(venv) else {
        eprintln!(
            "xtask: SKIPPED the Reference FMU conformance tests: cmake not found (Debian: sudo apt-get install cmake)"
        );
        return Ok(None);
    };
    let out = root.join("target/reference-fmus");
    for version in [2, 3] {
        build_version(&cmake, &src, &out, version)?;
    }
    Ok(Some(out))
}

fn build_version(cmake: &Path, src: &Path, out: &Path, version: u32) -> Result<()> {
    let build = out.join(format!("build-{version}"));
    let dest = out.join(format!("{version}.0"));
    let mut configure = Command::new(cmake);
    configure
        .arg("-S")
        .arg(src)
        .arg("-B")
        .arg(&build)
        .arg(format!("-DFMI_VERSION={version}"))
        .arg("-DCMAKE_BUILD_TYPE=Release")
        // gcc 12 warns about Resource/model.c's strncpy; the snapshot builds with -Werror.
        .arg("-DCMAKE_C_FLAGS=-Wno-error=stringop-truncation");
    quiet(&mut configure)
        .with_context(|| format!("configuring the FMI {version}.0 Reference FMUs"))?;
    let mut make = Command::new(cmake);
    make.arg("--build")
        .arg(&build)
        .args(["--config", "Release", "-j2"]);
    quiet(&mut make).with_context(|| format!("building the FMI {version}.0 Reference FMUs"))?;
    std::fs::create_dir_all(&dest)?;
    let mut n = 0;
    for e in std::fs::read_dir(build.join("fmus"))?.flatten() {
        let p = e.path();
        if p.extension().is_some_and(|x| x == "fmu") {
            std::fs::copy(&p, dest.join(e.file_name()))?;
            n += 1;
        }
    }
    eprintln!(
        "xtask: built {n} FMI {version}.0 Reference FMUs into {}",
        dest.display()
    );
    Ok(())
}

/// Run a command, showing its output only when it fails.
fn quiet(cmd: &mut Command) -> Result<()> {
    let out = cmd
        .output()
        .with_context(|| format!("could not start {cmd:?}"))?;
    if !out.status.success() {
        bail!(
            "{cmd:?} failed with {}:\n{}{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    Ok(())
}
