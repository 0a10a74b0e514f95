//! `cargo xtask <command>`: build and pack the FMUs, run everything CI checks.
//!
//! - `fmu`:  build in release, regenerate modelDescription/*.xml, pack target/fmu/*.fmu
//! - `test`: cargo tests, FMU packing and symbol check, Python tests (fmpy, fmutool) in a venv
//!   made from tests/python/requirements.txt, and the `fmi`-crate importer test
//! - `md`:   only regenerate modelDescription/*.xml from the variable tables

use anyhow::{Context, Result, bail};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

/// An FMU of the workspace: cargo package, modelIdentifier.
struct FmuCrate {
    package: &'static str,
    model_identifier: &'static str,
}

const FMUS: &[FmuCrate] = &[FmuCrate { package: "sync-controller", model_identifier: "SyncController" }];

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap().to_path_buf()
}

fn cargo() -> Command {
    let mut c = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    c.current_dir(root());
    c
}

fn run(cmd: &mut Command) -> Result<()> {
    eprintln!("xtask: running {cmd:?}");
    let st = cmd.status().with_context(|| format!("could not start {cmd:?}"))?;
    if !st.success() {
        bail!("{cmd:?} failed with {st}");
    }
    Ok(())
}

fn output(cmd: &mut Command) -> Result<String> {
    let out = cmd.output().with_context(|| format!("could not start {cmd:?}"))?;
    if !out.status.success() {
        bail!("{cmd:?} failed with {}:\n{}", out.status, String::from_utf8_lossy(&out.stderr));
    }
    Ok(String::from_utf8(out.stdout)?)
}

fn description(f: &FmuCrate, what: &str) -> Result<String> {
    output(cargo().args(["run", "--quiet", "--release", "-p", f.package, "--bin", "fmu-description", "--", what]))
}

/// Regenerate modelDescription/<id>.xml; returns whether a file changed.
fn model_descriptions() -> Result<bool> {
    let mut changed = false;
    for f in FMUS {
        let xml = description(f, "xml")?;
        let path = root().join("modelDescription").join(format!("{}.xml", f.model_identifier));
        if std::fs::read_to_string(&path).ok().as_deref() != Some(xml.as_str()) {
            std::fs::create_dir_all(path.parent().unwrap())?;
            std::fs::write(&path, &xml)?;
            eprintln!("xtask: updated {} (commit it)", path.display());
            changed = true;
        }
    }
    Ok(changed)
}

fn pack(f: &FmuCrate) -> Result<PathBuf> {
    let so = root().join("target/release").join(format!("lib{}.so", f.model_identifier));
    if !so.exists() {
        bail!("{} not found: the release build of {} did not produce it", so.display(), f.package);
    }
    let xml = description(f, "xml")?;
    let html = description(f, "html")?;
    let out_dir = root().join("target/fmu");
    std::fs::create_dir_all(&out_dir)?;
    let fmu = out_dir.join(format!("{}.fmu", f.model_identifier));
    let file = std::fs::File::create(&fmu).with_context(|| format!("cannot create {}", fmu.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    zip.start_file("modelDescription.xml", opts)?;
    zip.write_all(xml.as_bytes())?;
    zip.start_file(format!("binaries/linux64/{}.so", f.model_identifier), opts.unix_permissions(0o755))?;
    zip.write_all(&std::fs::read(&so)?)?;
    zip.start_file("documentation/index.html", opts)?;
    zip.write_all(html.as_bytes())?;
    zip.finish()?;
    eprintln!("xtask: wrote {}", fmu.display());
    Ok(fmu)
}

/// `nm -D` of the binary must show the fmi2 functions and nothing else of ours.
fn check_symbols(f: &FmuCrate) -> Result<()> {
    let so = root().join("target/release").join(format!("lib{}.so", f.model_identifier));
    let out = match Command::new("nm").args(["-D", "--defined-only"]).arg(&so).output() {
        Ok(o) => String::from_utf8(o.stdout)?,
        Err(_) => {
            eprintln!("xtask: nm not found, symbol check of {} skipped (install binutils)", f.model_identifier);
            return Ok(());
        }
    };
    let syms: Vec<&str> = out.lines().filter_map(|l| l.split_whitespace().nth(2)).collect();
    let foreign: Vec<&&str> = syms.iter().filter(|s| !s.starts_with("fmi2")).collect();
    if !foreign.is_empty() || syms.len() != 34 {
        bail!("{}: exported symbols must be exactly the 34 fmi2 functions; found {} ({} others: {:?})", f.model_identifier, syms.len(), foreign.len(), foreign);
    }
    eprintln!("xtask: {}.so exports exactly the 34 fmi2 Co-Simulation functions", f.model_identifier);
    Ok(())
}

fn fmu() -> Result<Vec<PathBuf>> {
    let mut build = cargo();
    build.args(["build", "--release"]);
    for f in FMUS {
        build.args(["-p", f.package]);
    }
    run(&mut build)?;
    model_descriptions()?;
    FMUS.iter().map(pack).collect()
}

fn venv() -> Result<PathBuf> {
    let dir = root().join("target/venv");
    let py = dir.join("bin/python");
    let req = root().join("tests/python/requirements.txt");
    let stamp = dir.join(".requirements.txt");
    let wanted = std::fs::read_to_string(&req)?;
    if py.exists() && std::fs::read_to_string(&stamp).ok().as_deref() == Some(wanted.as_str()) {
        return Ok(dir);
    }
    let python = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
    run(Command::new(&python).args(["-m", "venv", "--clear"]).arg(&dir))
        .context("could not create the Python venv: install python3 with the venv module (Debian: python3-venv)")?;
    run(Command::new(&py).args(["-m", "pip", "install", "--quiet", "--disable-pip-version-check", "-r"]).arg(&req))?;
    std::fs::write(&stamp, wanted)?;
    Ok(dir)
}

fn libclang_available() -> bool {
    if std::env::var_os("LIBCLANG_PATH").is_some() {
        return true;
    }
    let dirs = ["/usr/lib", "/usr/lib/x86_64-linux-gnu", "/usr/local/lib", "/usr/lib64"];
    let has = |d: &Path| {
        std::fs::read_dir(d).map(|rd| rd.flatten().any(|e| e.file_name().to_string_lossy().starts_with("libclang"))).unwrap_or(false)
    };
    if dirs.iter().any(|d| has(Path::new(d))) {
        return true;
    }
    std::fs::read_dir("/usr/lib").map(|rd| rd.flatten().any(|e| e.file_name().to_string_lossy().starts_with("llvm-") && has(&e.path().join("lib")))).unwrap_or(false)
}

fn test() -> Result<()> {
    run(cargo().args(["test", "--workspace", "--release"]))?;
    let fmus = fmu()?;
    for f in FMUS {
        check_symbols(f)?;
    }
    let venv = venv()?;
    let mut pytest = Command::new(venv.join("bin/python"));
    pytest.current_dir(root()).args(["-m", "pytest", "-q", "tests/python"]).env("FMU_DIR", root().join("target/fmu"));
    pytest.env("PATH", format!("{}:{}", venv.join("bin").display(), std::env::var("PATH").unwrap_or_default()));
    run(&mut pytest)?;
    if libclang_available() {
        let mut t = cargo();
        t.args(["test", "--release", "--manifest-path", "tests/fmi-crate/Cargo.toml"]).env("FMU_DIR", root().join("target/fmu"));
        run(&mut t)?;
    } else {
        eprintln!("xtask: SKIPPED the fmi-crate importer test: libclang not found (Debian: apt install libclang-dev, or set LIBCLANG_PATH)");
    }
    eprintln!("xtask: all checks passed ({} FMUs)", fmus.len());
    Ok(())
}

fn main() -> Result<()> {
    let cmd = std::env::args().nth(1).unwrap_or_default();
    match cmd.as_str() {
        "fmu" => fmu().map(|_| ()),
        "md" => model_descriptions().map(|_| ()),
        "test" => test(),
        _ => {
            eprintln!("usage: cargo xtask <fmu|test|md>\n  fmu   build and pack target/fmu/*.fmu\n  test  everything CI checks\n  md    regenerate modelDescription/*.xml");
            std::process::exit(2);
        }
    }
}
