//! The wheels of the Python package `cosim` (tools/cosim-py), each one abi3 wheel for
//! manylinux2014 linked by zig, built by maturin into target/cross/wheels: the x86_64 one (run
//! from a fresh venv and installed into the test venv by the caller) and the aarch64 one,
//! checked, never run (no aarch64 Python here): its tags, and its extension module an AArch64
//! ELF shared object with the same `PyInit_*` export as the x86_64 wheel's, only system
//! libraries and no GLIBC version above 2.17 ([`platforms::check_binary`]).
//!
//! `cosim` for aarch64 Linux (run under qemu, see `crossrun`) is built in the wheels' target
//! folder with the aarch64 wheel's zig wrappers ([`build_aarch64_cosim`]): cargo fingerprints
//! the linker and the C compiler's environment, so with these every unit but the binary is
//! the wheel's (a build of its own was the master and its dependencies a second time).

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

/// The target folder of both wheels' builds: their own, so that they build while other cargo
/// builds run (cargo locks a target folder, and a cross build also its host folder).
fn target_dir() -> PathBuf {
    root().join("target/cross/wheels")
}

/// The manylinux policy of the wheels (glibc 2.17, the FMU binaries' baseline).
pub const POLICY: &str = "manylinux2014";

/// Where maturin's zig (cargo-zigbuild as a library) writes its wrappers, for
/// [`build_aarch64_cosim`] to find them (`CARGO_ZIGBUILD_CACHE_DIR`).
fn zig_cache() -> PathBuf {
    root().join("target/cross/zig-cache")
}

/// `maturin build` in tools/cosim-py with the venv's zig, into the wheels' target folder.
fn maturin(venv: &Path) -> Command {
    let mut c = Command::new(venv.join("bin/maturin"));
    c.current_dir(root().join("tools/cosim-py"))
        .args(["build", "--release", "--quiet", "--zig"])
        .env("CARGO_TARGET_DIR", target_dir())
        .env("CARGO_ZIGBUILD_CACHE_DIR", zig_cache())
        .env("PATH", venv_path(venv));
    c
}

/// Build the x86_64 wheel into target/wheels: one abi3 wheel (CPython >= 3.9, pyo3's
/// abi3-py39) for glibc 2.17 and later (manylinux2014), linked by zig from the venv; maturin
/// checks the manylinux policy. Returns the wheel.
pub fn build_host(venv: &Path) -> Result<PathBuf> {
    let wheels = root().join("target/wheels");
    if wheels.exists() {
        std::fs::remove_dir_all(&wheels)?;
    }
    run(maturin(venv)
        .args(["--compatibility", POLICY, "--interpreter"])
        .arg(venv.join("bin/python"))
        .arg("--out")
        .arg(&wheels))?;
    let wheel = find(&wheels)?;
    let name = file_name(&wheel);
    if !(name.contains("-cp39-abi3-") && name.contains(POLICY)) {
        bail!(
            "the wheel {name} is not tagged cp39-abi3 and {POLICY} (tools/cosim-py: pyo3's abi3-py39 feature, maturin --compatibility)"
        );
    }
    eprintln!("xtask: built the wheel {name}");
    Ok(wheel)
}

/// Build the aarch64 wheel into target/wheels-aarch64, or say in one line why not (the aarch64
/// platform is not among `platforms`: its toolchain is missing). Returns its platform and the
/// wheel, for [`check_aarch64`].
pub fn build_aarch64(
    venv: &Path,
    platforms: &[&'static Platform],
) -> Result<Option<(&'static Platform, PathBuf)>> {
    let Some(p) = platforms.iter().find(|p| p.triple == TARGET) else {
        eprintln!(
            "xtask: skipped the aarch64 Linux wheel: its platform's toolchain is missing (cargo xtask doctor)"
        );
        return Ok(None);
    };
    let out = root().join("target/wheels-aarch64");
    if out.exists() {
        std::fs::remove_dir_all(&out)?;
    }
    run(maturin(venv)
        .args(["--target", TARGET, "--compatibility", POLICY, "--out"])
        .arg(&out))?;
    Ok(Some((*p, find(&out)?)))
}

/// `cosim` for aarch64 Linux, built after the aarch64 wheel ([`build_aarch64`], which it runs
/// first where the wrappers are not there yet) with the environment maturin gave cargo for
/// that target: its zig wrappers as the linker, C and C++ compiler, `ar` and `ranlib`, and the
/// cmake toolchain file. `-p cosim-py` beside `-p cosim` resolves the wheel's features. Returns
/// the executable.
pub fn build_aarch64_cosim(venv: &Path, platforms: &[&'static Platform]) -> Result<PathBuf> {
    let env = match zig_wrappers(venv)? {
        Some(env) => env,
        None => {
            eprintln!("xtask: the aarch64 wheel first: its zig wrappers link cosim for aarch64");
            build_aarch64(venv, platforms)?;
            zig_wrappers(venv)?.with_context(|| {
                format!(
                    "maturin left no zig wrappers for {TARGET} under {}",
                    zig_cache().display()
                )
            })?
        }
    };
    let mut c = crate::cmd::cargo();
    c.args(["build", "--release", "--quiet", "--target", TARGET])
        .args(["-p", "cosim", "-p", "cosim-py", "--bin", "cosim"])
        .env("CARGO_TARGET_DIR", target_dir())
        .envs(env);
    run(&mut c)?;
    let exe = target_dir().join(TARGET).join("release/cosim");
    if !exe.is_file() {
        bail!(
            "{} not found after the aarch64 build of cosim",
            exe.display()
        );
    }
    Ok(exe)
}

/// The environment maturin's zig sets for [`TARGET`] (cargo-zigbuild's `apply_command_env`),
/// from the wrappers the venv's maturin wrote under [`zig_cache`] (one folder per maturin
/// executable and version; maturin rewrites them on every build, so the newest is the last
/// wheel's), or None where it has written none.
fn zig_wrappers(venv: &Path) -> Result<Option<Vec<(String, PathBuf)>>> {
    let maturin = venv.join("bin/maturin").to_string_lossy().to_string();
    let entries = |d: &Path| -> Vec<PathBuf> {
        std::fs::read_dir(d)
            .map(|r| r.flatten().map(|e| e.path()).collect())
            .unwrap_or_default()
    };
    // <cache>/cargo-zigbuild/<version>/wrappers/<exe hash>/zigcc-<target>.<glibc>-<hash>.sh
    let mut wrappers: Vec<(std::time::SystemTime, PathBuf)> =
        entries(&zig_cache().join("cargo-zigbuild"))
            .into_iter()
            .flat_map(|v| entries(&v.join("wrappers")))
            .flat_map(|d| entries(&d))
            .filter_map(|p| Some((p.metadata().ok()?.modified().ok()?, p)))
            .collect();
    wrappers.sort_by_key(|w| std::cmp::Reverse(w.0));
    for (_, cc) in wrappers {
        let name = file_name(&cc);
        let ours = name.starts_with(&format!("zigcc-{TARGET}."))
            && name.ends_with(".sh")
            && std::fs::read_to_string(&cc)?.contains(&format!("\"{maturin}\" zig cc"));
        if !ours {
            continue;
        }
        let dir = cc.parent().context("a wrapper has a folder")?.to_path_buf();
        let cxx = dir.join(file_name(&cc).replacen("zigcc-", "zigcxx-", 1));
        let t = TARGET.replace('-', "_");
        return Ok(Some(vec![
            (
                format!("CARGO_TARGET_{}_LINKER", t.to_uppercase()),
                cc.clone(),
            ),
            (format!("CC_{t}"), cc),
            (format!("CXX_{t}"), cxx),
            (format!("AR_{t}"), dir.join("ar")),
            (format!("RANLIB_{t}"), dir.join("zigranlib.sh")),
            (
                format!("CMAKE_TOOLCHAIN_FILE_{t}"),
                dir.join(format!("cmake/{TARGET}-toolchain.cmake")),
            ),
        ]));
    }
    Ok(None)
}

/// Check the aarch64 wheel `wheel` of platform `p` against `host_wheel` (the x86_64 one): its
/// tags, and its module's format, architecture, exports and libraries.
pub fn check_aarch64(p: &Platform, wheel: &Path, host_wheel: &Path) -> Result<()> {
    let name = file_name(wheel);
    if !name.contains(&format!("-cp39-abi3-{POLICY}_aarch64")) {
        bail!("the aarch64 wheel {name} is not tagged cp39-abi3 and {POLICY}_aarch64");
    }
    let out = wheel.parent().unwrap_or(wheel);
    let arm = extract(wheel, &out.join("aarch64.so"))?;
    let host = extract(host_wheel, &out.join("x86_64.so"))?;
    platforms::check_binary(p, "cosim wheel", &arm, &host, "PyInit")?;
    eprintln!("xtask: built and checked the wheel {name} (not run: no aarch64 Python here)");
    Ok(())
}

/// The file name of `path`.
fn file_name(path: &Path) -> String {
    path.file_name()
        .unwrap_or_default()
        .to_string_lossy()
        .to_string()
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
