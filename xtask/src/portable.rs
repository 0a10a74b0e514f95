//! Portable FMU binaries: built with `cargo zigbuild` against the glibc 2.17 baseline
//! (manylinux2014: RHEL 7/8, Ubuntu 18.04/20.04 and every later distribution), with zig and
//! cargo-zigbuild from the pinned venv (`tests/python/requirements.txt`). Where they cannot be
//! had the build says so in one line and falls back to the host toolchain. [`check_glibc`]
//! reads the highest GLIBC symbol version each `.so` needs (`objdump -T`).

use anyhow::{Context, Result, bail};
use std::path::{Path, PathBuf};
use std::process::Command;

/// The target triple of the FMU binaries (`binaries/linux64`).
pub const TARGET: &str = "x86_64-unknown-linux-gnu";
/// The glibc baseline: the binaries need no symbol version above it.
pub const GLIBC_BASELINE: (u32, u32) = (2, 17);

/// Where the FMU binaries were built, and whether against the baseline.
pub struct Binaries {
    /// The directory holding `lib<modelIdentifier>.so`.
    pub dir: PathBuf,
    /// Built with zig against glibc 2.17 (false: the host toolchain, the host's glibc).
    pub portable: bool,
}

/// Where the builds put the binaries (zig, host toolchain), from the root.
pub const OUTPUT_DIRS: [&str; 2] = ["target/x86_64-unknown-linux-gnu/release", "target/release"];

/// Build `packages` in release (with the cargo arguments `args`): with cargo-zigbuild from
/// `venv` (or why there is none) when it works, else (one line says why) with the host
/// toolchain.
pub fn build(
    root: &Path,
    venv: Result<&Path, String>,
    packages: &[&str],
    args: &[String],
) -> Result<Binaries> {
    let (major, minor) = GLIBC_BASELINE;
    let why = match venv.map(|v| v.join("bin/cargo-zigbuild")) {
        Ok(zigbuild) if zigbuild.exists() => {
            let bin = zigbuild.parent().unwrap();
            let mut c = Command::new(&zigbuild);
            c.current_dir(root)
                .args(["zigbuild", "--release", "--target"])
                .arg(format!("{TARGET}.{major}.{minor}"))
                // zig is the venv's `python -m ziglang`: the venv's bin first on PATH.
                .env(
                    "PATH",
                    format!(
                        "{}:{}",
                        bin.display(),
                        std::env::var("PATH").unwrap_or_default()
                    ),
                );
            for p in packages {
                c.args(["-p", p]);
            }
            c.args(args);
            eprintln!("xtask: running {c:?}");
            match c.status() {
                Ok(s) if s.success() => {
                    return Ok(Binaries {
                        dir: root.join(OUTPUT_DIRS[0]),
                        portable: true,
                    });
                }
                Ok(s) => format!("cargo zigbuild failed ({s})"),
                Err(e) => format!("cargo-zigbuild could not start ({e})"),
            }
        }
        Ok(_) => "cargo-zigbuild is not in the venv".into(),
        Err(e) => format!("no pinned venv for zig ({e})"),
    };
    eprintln!(
        "xtask: {why}: building the FMU binaries with the host toolchain instead (they need this machine's glibc, not {major}.{minor})"
    );
    let mut c = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    c.current_dir(root).args(["build", "--release"]);
    for p in packages {
        c.args(["-p", p]);
    }
    c.args(args);
    eprintln!("xtask: running {c:?}");
    if !c.status().context("could not start cargo")?.success() {
        bail!("the release build of the FMUs failed");
    }
    Ok(Binaries {
        dir: root.join(OUTPUT_DIRS[1]),
        portable: false,
    })
}

/// The highest `GLIBC_x.y` version in `objdump -T` output.
pub fn max_glibc(objdump_t: &str) -> Option<(u32, u32)> {
    objdump_t
        .split(|c: char| c.is_whitespace() || c == '(' || c == ')')
        .filter_map(|w| w.strip_prefix("GLIBC_"))
        .filter_map(|v| {
            let mut it = v.split('.');
            let major = it.next()?.parse().ok()?;
            let minor = it.next().unwrap_or("0").parse().ok()?;
            Some((major, minor))
        })
        .max()
}

/// The check of one binary: built portably, it must need no GLIBC version above the
/// baseline; a host build is reported, not checked. Skipped with one line without objdump.
pub fn check_glibc(id: &str, so: &Path, portable: bool) -> Result<()> {
    let out = match Command::new("objdump").arg("-T").arg(so).output() {
        Ok(o) if o.status.success() => String::from_utf8_lossy(&o.stdout).into_owned(),
        _ => {
            eprintln!("xtask: SKIPPED the glibc check of {id}.so: objdump not found (binutils)");
            return Ok(());
        }
    };
    let (bm, bn) = GLIBC_BASELINE;
    let need = max_glibc(&out);
    let shown = need.map_or("no GLIBC symbol".into(), |(a, b)| format!("GLIBC_{a}.{b}"));
    if !portable {
        eprintln!(
            "xtask: {id}.so needs {shown} (host toolchain build: not checked against {bm}.{bn})"
        );
        return Ok(());
    }
    if need.is_some_and(|v| v > GLIBC_BASELINE) {
        bail!(
            "{id}.so needs {shown}, above the glibc {bm}.{bn} baseline: it would not load on older distributions (objdump -T {} | grep GLIBC_)",
            so.display()
        );
    }
    eprintln!("xtask: {id}.so needs at most {shown} (baseline {bm}.{bn})");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn highest_glibc_version_of_objdump_output() {
        let out = "0000000000000000      DF *UND*  0000000000000000 (GLIBC_2.2.5) memcpy\n\
                   0000000000000000      DF *UND*  0000000000000000 (GLIBC_2.14) memmove\n\
                   0000000000000000      DF *UND*  0000000000000000  GLIBC_2.34  pthread_key_create\n\
                   0000000000000000      DF *UND*  0000000000000000 (GLIBC_2.3) __tls_get_addr\n";
        assert_eq!(max_glibc(out), Some((2, 34)));
        assert_eq!(
            max_glibc("GLIBC_2.9 GLIBC_2.17 GLIBC_PRIVATE"),
            Some((2, 17))
        );
        assert_eq!(max_glibc("no versions here"), None);
    }
}
