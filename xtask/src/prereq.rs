//! Prerequisites of `cargo xtask test`: how each is found, and `cargo xtask doctor`.
//!
//! A prerequisite is found by what its user actually loads or runs, never by a loose file-name
//! match: libclang is the library bindgen (clang-sys) opens, `libclang.so`, `libclang.so.<N>` or
//! `libclang-<N>.so[.<M>...]`, so `libclang-cpp.so.14` (the C++ library) does not count.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::cmd::which;

/// Directories clang-sys searches on Linux when `LIBCLANG_PATH` is unset (besides
/// `llvm-config --libdir`, which Debian does not ship without the -dev package).
const LIBCLANG_DIRS: &[&str] = &[
    "/usr/lib",
    "/usr/lib64",
    "/usr/local/lib",
    "/usr/local/lib64",
    "/usr/lib/x86_64-linux-gnu",
    "/usr/lib/aarch64-linux-gnu",
];

/// Is `name` a libclang that bindgen loads: `libclang.so`, `libclang.so.<N>[.<M>...]` or
/// `libclang-<N>[.<M>...].so[.<K>...]`, with numeric version parts?
pub fn is_libclang_name(name: &str) -> bool {
    let numeric = |s: &str| {
        !s.is_empty()
            && s.split('.')
                .all(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()))
    };
    if name == "libclang.so" {
        return true;
    }
    if let Some(v) = name.strip_prefix("libclang.so.") {
        return numeric(v);
    }
    let Some(rest) = name.strip_prefix("libclang-") else {
        return false;
    };
    let Some(at) = rest.find(".so") else {
        return false;
    };
    let (version, suffix) = (&rest[..at], &rest[at + 3..]);
    numeric(version) && (suffix.is_empty() || suffix.strip_prefix('.').is_some_and(numeric))
}

/// The first libclang in `dir` (not recursive), if any.
pub fn libclang_in(dir: &Path) -> Option<PathBuf> {
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .ok()?
        .flatten()
        .filter(|e| is_libclang_name(&e.file_name().to_string_lossy()))
        .map(|e| e.path())
        .collect();
    found.sort();
    found.into_iter().next()
}

/// Where bindgen would find libclang: `LIBCLANG_PATH` (a directory or the file itself), else
/// the system directories and `/usr/lib/llvm-*/lib`.
pub fn find_libclang() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("LIBCLANG_PATH") {
        let p = PathBuf::from(p);
        return if p.is_dir() {
            libclang_in(&p)
        } else {
            p.is_file().then_some(p)
        };
    }
    let mut dirs: Vec<PathBuf> = LIBCLANG_DIRS.iter().map(PathBuf::from).collect();
    if let Ok(rd) = std::fs::read_dir("/usr/lib") {
        let mut llvm: Vec<PathBuf> = rd
            .flatten()
            .filter(|e| e.file_name().to_string_lossy().starts_with("llvm-"))
            .map(|e| e.path().join("lib"))
            .collect();
        llvm.sort();
        dirs.extend(llvm);
    }
    dirs.iter().find_map(|d| libclang_in(d))
}

/// The first line a command prints with `args`, or None if it cannot run or fails.
fn version_of(program: &str, args: &[&str]) -> Option<String> {
    let out = Command::new(program).args(args).output().ok()?;
    if !out.status.success() {
        return None;
    }
    let text =
        String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr);
    text.lines().next().map(|l| l.trim().to_string())
}

/// cmake on PATH, else the pinned one in the test venv.
pub fn find_cmake(venv: Option<&Path>) -> Option<PathBuf> {
    which("cmake").or_else(|| venv.map(|v| v.join("bin/cmake")).filter(|p| p.is_file()))
}

/// One prerequisite's state: found (with where/version) or missing (with what to do).
pub struct Check {
    pub name: &'static str,
    pub needed_for: &'static str,
    pub result: Result<String, String>,
}

impl Check {
    fn line(&self) -> String {
        match &self.result {
            Ok(found) => format!("ok       {:<9} {found}", self.name),
            Err(fix) => format!(
                "MISSING  {:<9} needed for {}; {fix}",
                self.name, self.needed_for
            ),
        }
    }
}

fn program(name: &'static str, needed_for: &'static str, args: &[&str], fix: &str) -> Check {
    let result = match (which(name), version_of(name, args)) {
        (Some(p), Some(v)) => Ok(format!("{} ({v})", p.display())),
        _ => Err(fix.to_string()),
    };
    Check {
        name,
        needed_for,
        result,
    }
}

/// python3 with the `venv` and `ensurepip` modules (the pinned test venv is made with them).
fn python() -> Check {
    let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    let fix = "install: sudo apt-get install python3 python3-venv".to_string();
    let result = match version_of(&python, &["--version"]) {
        None => Err(fix),
        Some(v) => {
            let ok = Command::new(&python)
                .args(["-c", "import venv, ensurepip"])
                .output()
                .is_ok_and(|o| o.status.success());
            let at = which(&python).map_or(python.clone(), |p| p.display().to_string());
            if ok {
                Ok(format!("{at} ({v}, venv and ensurepip)"))
            } else {
                Err(format!("{at} ({v}) lacks venv/ensurepip; {fix}"))
            }
        }
    };
    Check {
        name: "python3",
        needed_for: "the fmpy/fmutool tests (venv)",
        result,
    }
}

/// cmake on PATH, else the pinned one that the test venv gets from tests/python/requirements.txt.
fn cmake() -> Check {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let venv = manifest.parent().unwrap_or(manifest).join("target/venv");
    let result = match find_cmake(Some(&venv)) {
        Some(p) => {
            let v = version_of(&p.to_string_lossy(), &["--version"]).unwrap_or_default();
            Ok(format!("{} ({v})", p.display()))
        }
        None => Err("install: sudo apt-get install cmake (or run `cargo xtask test` once: the venv it makes has the pinned cmake)".into()),
    };
    Check {
        name: "cmake",
        needed_for: "building the Reference FMUs (conformance tests)",
        result,
    }
}

fn libclang() -> Check {
    let result = find_libclang().map(|p| p.display().to_string()).ok_or_else(|| {
        "install: sudo apt-get install libclang-dev (or set LIBCLANG_PATH to the directory of libclang.so)"
            .to_string()
    });
    Check {
        name: "libclang",
        needed_for: "the `fmi`-crate importer test (bindgen)",
        result,
    }
}

/// libtbb.so.12, which the pinned `ecospy` (Ecos, one of the other masters of
/// tests/python/test_interop_masters.py) loads.
fn libtbb() -> Check {
    let found = [
        "/usr/lib/x86_64-linux-gnu",
        "/usr/lib/aarch64-linux-gnu",
        "/usr/lib",
        "/usr/local/lib",
    ]
    .iter()
    .map(|d| Path::new(d).join("libtbb.so.12"))
    .find(|p| p.exists());
    Check {
        name: "libtbb12",
        needed_for: "the Ecos interop tests (ecospy)",
        result: found
            .map(|p| p.display().to_string())
            .ok_or_else(|| "install: sudo apt-get install libtbb12".into()),
    }
}

/// Every prerequisite, in the order `cargo xtask test` meets them.
pub fn checks() -> Vec<Check> {
    vec![
        program(
            "cargo",
            "everything",
            &["--version"],
            "install Rust with rustup: https://rustup.rs",
        ),
        program(
            "cc",
            "the C test FMUs and the Reference FMUs",
            &["--version"],
            "install: sudo apt-get install gcc",
        ),
        program(
            "nm",
            "the exported-symbol check",
            &["--version"],
            "install: sudo apt-get install binutils",
        ),
        python(),
        cmake(),
        libclang(),
        libtbb(),
    ]
    .into_iter()
    .chain(cross())
    .collect()
}

/// One line per other platform (its Rust target and linker), and per runner (Wine, qemu-user).
fn cross() -> Vec<Check> {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let venv = manifest.parent().unwrap_or(manifest).join("target/venv");
    let mut checks = Vec::new();
    for p in crate::platforms::PLATFORMS {
        let linker = match p.linker {
            crate::platforms::Linker::Zig => format!("cargo-zigbuild of {}", venv.display()),
            crate::platforms::Linker::Mingw => crate::platforms::MINGW_GCC.to_string(),
        };
        checks.push(Check {
            name: p.triple,
            needed_for: "the FMU binaries of that platform (cargo xtask fmu)",
            result: match p.missing(Ok(&venv)) {
                None => Ok(format!("{}: Rust target and {linker}", p.label)),
                Some(fix) => Err(format!(
                    "install {fix} (`cargo xtask test` makes the venv with cargo-zigbuild and zig)"
                )),
            },
        });
        if p.runner != crate::platforms::Runner::None {
            checks.push(Check {
                name: match p.runner {
                    crate::platforms::Runner::Wine => "wine64",
                    _ => "qemu-aarch64",
                },
                needed_for: "running cosim and the FMUs of that platform in the tests",
                result: crate::crossrun::runner(p)
                    .map(|r| format!("{} (runs the {} binaries)", r.display(), p.label))
                    .map_err(|fix| format!("install: {fix}")),
            });
        }
    }
    checks
}

/// `cargo xtask doctor`: one line per prerequisite; returns whether all are found.
pub fn doctor() -> bool {
    let checks = checks();
    for c in &checks {
        println!("{}", c.line());
    }
    let missing = checks.iter().filter(|c| c.result.is_err()).count();
    if missing == 0 {
        println!("all prerequisites found: `cargo xtask test` runs every test");
    } else {
        println!(
            "{missing} missing: `cargo xtask test` skips what needs them, with one line each (`bash .ci/run` installs them on Debian)"
        );
    }
    missing == 0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_bindgen_loads() {
        for yes in [
            "libclang.so",
            "libclang.so.1",
            "libclang.so.14.0.6",
            "libclang-14.so",
            "libclang-14.so.1",
            "libclang-14.0.6.so",
            "libclang-17.so.17.0.1",
        ] {
            assert!(is_libclang_name(yes), "{yes} is a libclang");
        }
        for no in [
            "libclang-cpp.so.14",
            "libclang-cpp.so",
            "libclang_rt.asan.so",
            "libclang.a",
            "libclang-14.a",
            "libclangBasic.a",
            "libclang-.so",
            "libclang.so.",
            "libclang-14.so.x",
            "libclang-14.sox",
        ] {
            assert!(!is_libclang_name(no), "{no} is not a libclang");
        }
    }

    #[test]
    fn a_directory_with_only_libclang_cpp_has_no_libclang() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("libclang-cpp.so.14"), b"").unwrap();
        assert_eq!(libclang_in(dir.path()), None);
        std::fs::write(dir.path().join("libclang-14.so.1"), b"").unwrap();
        assert_eq!(
            libclang_in(dir.path()),
            Some(dir.path().join("libclang-14.so.1"))
        );
    }
}
