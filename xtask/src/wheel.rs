//! The aarch64 Linux wheel of the Python package `cosim`: built like the x86_64 one (one abi3
//! wheel, manylinux2014, linked by zig) and checked, never run (no aarch64 Python here): its
//! tags, and its extension module an AArch64 ELF shared object with the same `PyInit_*` export
//! as the x86_64 wheel's, only system libraries and no GLIBC version above 2.17
//! ([`platforms::check_binary`]).

use anyhow::{Context, Result, bail};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::cmd::{root, run, venv_path};
use crate::platforms::{self, Platform};

/// The extension module inside the wheel.
const MODULE: &str = "cosim/_cosim.abi3.so";
/// The target of the aarch64 wheel.
const TARGET: &str = "aarch64-unknown-linux-gnu";

/// Build and check the aarch64 wheel next to `host_wheel` (the x86_64 one), or say in one line
/// why not (the aarch64 platform is not among `platforms`: its toolchain is missing).
pub fn aarch64(
    venv: &Path,
    host_wheel: &Path,
    platforms: &[&Platform],
    policy: &str,
) -> Result<()> {
    let Some(p) = platforms.iter().find(|p| p.triple == TARGET) else {
        eprintln!(
            "xtask: skipped the aarch64 Linux wheel: its platform's toolchain is missing (cargo xtask doctor)"
        );
        return Ok(());
    };
    let out = root().join("target/wheels-aarch64");
    if out.exists() {
        std::fs::remove_dir_all(&out)?;
    }
    run(Command::new(venv.join("bin/maturin"))
        .current_dir(root().join("tools/cosim-py"))
        .args(["build", "--release", "--quiet", "--zig", "--target", TARGET])
        .args(["--compatibility", policy, "--out"])
        .arg(&out)
        .env("PATH", venv_path(venv)))?;
    let wheel = find(&out)?;
    let name = wheel
        .file_name()
        .unwrap_or_default()
        .to_string_lossy()
        .to_string();
    if !name.contains(&format!("-cp39-abi3-{policy}_aarch64")) {
        bail!("the aarch64 wheel {name} is not tagged cp39-abi3 and {policy}_aarch64");
    }
    let arm = extract(&wheel, &out.join("aarch64.so"))?;
    let host = extract(host_wheel, &out.join("x86_64.so"))?;
    platforms::check_binary(p, "cosim wheel", &arm, &host, "PyInit")?;
    eprintln!("xtask: built and checked the wheel {name} (not run: no aarch64 Python here)");
    Ok(())
}

/// The wheel maturin wrote into `dir`.
pub fn find(dir: &Path) -> Result<PathBuf> {
    std::fs::read_dir(dir)?
        .flatten()
        .map(|e| e.path())
        .find(|p| p.extension().is_some_and(|e| e == "whl"))
        .with_context(|| format!("maturin wrote no wheel into {}", dir.display()))
}

/// Copy the extension module out of `wheel` to `to`.
fn extract(wheel: &Path, to: &Path) -> Result<PathBuf> {
    let file = std::fs::File::open(wheel).with_context(|| format!("{}", wheel.display()))?;
    let mut zip =
        zip::ZipArchive::new(file).with_context(|| format!("{}: not a zip", wheel.display()))?;
    let mut entry = zip
        .by_name(MODULE)
        .with_context(|| format!("{}: no {MODULE}", wheel.display()))?;
    let mut data = Vec::new();
    entry.read_to_end(&mut data)?;
    std::fs::write(to, data)?;
    Ok(to.to_path_buf())
}
