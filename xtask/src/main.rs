//! `cargo xtask <command>`: build and pack the FMUs, run everything CI checks.
//!
//! - `fmu`:  build in release (against glibc 2.17 with cargo-zigbuild from the venv, else the
//!   host toolchain), regenerate modelDescription/*.xml, pack target/fmu/*.fmu
//! - `test`: clippy (warnings are errors), cargo tests, FMU packing and symbol check, the
//!   Reference FMUs (built with cmake), Python tests (fmpy, fmutool) in a venv made from
//!   tests/python/requirements.txt (with the Python package `cosim` built by maturin and
//!   installed there first), and the `fmi`-crate importer test (where libclang exists)
//! - `cycles`: no module of a workspace crate depends on itself through others (also in `test`)
//! - `doctor`: one line per prerequisite of `test` (found where, or how to install it)
//! - `md`:   only regenerate modelDescription/*.xml from the variable tables

use anyhow::{Context, Result, bail};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

mod cycles;
mod memcheck;
mod portable;
mod prereq;
mod reference;

/// An FMU of the workspace: cargo package, modelIdentifier, and the package's binary that
/// prints its modelDescription (one name per package: cargo refuses colliding output files).
struct FmuCrate {
    package: &'static str,
    model_identifier: &'static str,
    description_bin: &'static str,
    /// Part of the P-R-R triangle system: packed into PrrTriangle.ssp, its variable table
    /// generated into README.md (the n-joint controllers share the n = 3 table's rows; their
    /// tables are in their modelDescription/*.xml only).
    triangle: bool,
}

const FMUS: &[FmuCrate] = &[
    FmuCrate {
        package: "sync-controller",
        model_identifier: "SyncController",
        description_bin: "sync-controller-description",
        triangle: true,
    },
    FmuCrate {
        package: "prr-plant-fmu",
        model_identifier: "PrrPlant",
        description_bin: "prr-plant-description",
        triangle: true,
    },
    FmuCrate {
        package: "prr-trajectory-fmu",
        model_identifier: "PrrTrajectory",
        description_bin: "prr-trajectory-description",
        triangle: true,
    },
    // The controller for other numbers of joints (issue 11): SyncController<n>.fmu.
    FmuCrate {
        package: "sync-controller-2",
        model_identifier: "SyncController2",
        description_bin: "sync-controller-2-description",
        triangle: false,
    },
    FmuCrate {
        package: "sync-controller-4",
        model_identifier: "SyncController4",
        description_bin: "sync-controller-4-description",
        triangle: false,
    },
    FmuCrate {
        package: "sync-controller-6",
        model_identifier: "SyncController6",
        description_bin: "sync-controller-6-description",
        triangle: false,
    },
];

/// An FMI 3.0 FMU of the workspace: packed to `target/fmu/3.0/<modelIdentifier>.fmu` with the
/// FMI 2.0 model identifiers; the cdylib is `libfmi3_<modelIdentifier>.so` (no clash with the
/// FMI 2.0 ones in the same target directory), packed as `binaries/x86_64-linux/<id>.so`.
struct Fmu3Crate {
    package: &'static str,
    model_identifier: &'static str,
    description_bin: &'static str,
}

const FMUS3: &[Fmu3Crate] = &[
    Fmu3Crate {
        package: "sync-controller-fmi3",
        model_identifier: "SyncController",
        description_bin: "sync-controller-fmi3-description",
    },
    Fmu3Crate {
        package: "prr-plant-fmu-3",
        model_identifier: "PrrPlant",
        description_bin: "prr-plant-fmu-3-description",
    },
    Fmu3Crate {
        package: "prr-trajectory-fmu-3",
        model_identifier: "PrrTrajectory",
        description_bin: "prr-trajectory-fmu-3-description",
    },
];

/// The number of fmi3 functions every FMI 3.0 binary exports (fmi3Functions.h).
const FMI3_FUNCTIONS: usize = 75;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn cargo() -> Command {
    let mut c = Command::new(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    c.current_dir(root());
    c
}

fn run(cmd: &mut Command) -> Result<()> {
    eprintln!("xtask: running {cmd:?}");
    let st = cmd
        .status()
        .with_context(|| format!("could not start {cmd:?}"))?;
    if !st.success() {
        bail!("{cmd:?} failed with {st}");
    }
    Ok(())
}

fn output(cmd: &mut Command) -> Result<String> {
    let out = cmd
        .output()
        .with_context(|| format!("could not start {cmd:?}"))?;
    if !out.status.success() {
        bail!(
            "{cmd:?} failed with {}:\n{}",
            out.status,
            String::from_utf8_lossy(&out.stderr)
        );
    }
    Ok(String::from_utf8(out.stdout)?)
}

fn description(f: &FmuCrate, what: &str) -> Result<String> {
    description_of(f.package, f.description_bin, what)
}

fn description_of(package: &str, bin: &str, what: &str) -> Result<String> {
    output(cargo().args([
        "run",
        "--quiet",
        "--release",
        "-p",
        package,
        "--bin",
        bin,
        "--",
        what,
    ]))
}

fn description3(f: &Fmu3Crate) -> Result<String> {
    description_of(f.package, f.description_bin, "xml")
}

/// Replace the text between the README markers of model `id` with `table`.
fn readme_with_table(readme: &str, id: &str, table: &str) -> Result<String> {
    let begin = format!("<!-- BEGIN {id} variables (generated by `cargo xtask md`) -->\n");
    let end = format!("<!-- END {id} variables -->");
    let (Some(a), Some(b)) = (readme.find(&begin), readme.find(&end)) else {
        bail!("README.md lacks the markers of the {id} variable table");
    };
    Ok(format!("{}{begin}{table}{}", &readme[..a], &readme[b..]))
}

/// Regenerate modelDescription/<id>.xml and the README tables; returns whether a file changed.
fn model_descriptions() -> Result<bool> {
    let mut changed = false;
    let readme_path = root().join("README.md");
    let readme = std::fs::read_to_string(&readme_path)?;
    let mut new_readme = readme.clone();
    for f in FMUS.iter().filter(|f| f.triangle) {
        new_readme = readme_with_table(
            &new_readme,
            f.model_identifier,
            &description(f, "markdown")?,
        )?;
    }
    if new_readme != readme {
        std::fs::write(&readme_path, new_readme)?;
        eprintln!("xtask: updated the variable tables in README.md (commit it)");
        changed = true;
    }
    let xmls = FMUS
        .iter()
        .map(|f| {
            Ok((
                description(f, "xml")?,
                root()
                    .join("modelDescription")
                    .join(format!("{}.xml", f.model_identifier)),
            ))
        })
        .chain(FMUS3.iter().map(|f| {
            Ok((
                description3(f)?,
                root()
                    .join("modelDescription/3.0")
                    .join(format!("{}.xml", f.model_identifier)),
            ))
        }))
        .collect::<Result<Vec<_>>>()?;
    for (xml, path) in xmls {
        if std::fs::read_to_string(&path).ok().as_deref() != Some(xml.as_str()) {
            std::fs::create_dir_all(path.parent().unwrap())?;
            std::fs::write(&path, &xml)?;
            eprintln!("xtask: updated {} (commit it)", path.display());
            changed = true;
        }
    }
    Ok(changed)
}

/// The FMU's shared library in the build directory `dir`.
fn so_in(dir: &Path, f: &FmuCrate) -> PathBuf {
    dir.join(format!("lib{}.so", f.model_identifier))
}

fn pack(f: &FmuCrate, dir: &Path) -> Result<PathBuf> {
    let so = so_in(dir, f);
    if !so.exists() {
        bail!(
            "{} not found: the release build of {} did not produce it",
            so.display(),
            f.package
        );
    }
    let xml = description(f, "xml")?;
    let html = description(f, "html")?;
    let fmu = root()
        .join("target/fmu")
        .join(format!("{}.fmu", f.model_identifier));
    write_zip(
        &fmu,
        vec![
            Entry::file("modelDescription.xml", xml.into_bytes()),
            Entry::executable(
                format!("binaries/linux64/{}.so", f.model_identifier),
                std::fs::read(&so)?,
            ),
            Entry::file("documentation/index.html", html.into_bytes()),
        ],
    )?;
    Ok(fmu)
}

/// One file of a zip archive the xtask writes (an FMU or an SSP).
struct Entry {
    name: String,
    bytes: Vec<u8>,
    executable: bool,
}

impl Entry {
    fn file(name: impl Into<String>, bytes: Vec<u8>) -> Entry {
        Entry {
            name: name.into(),
            bytes,
            executable: false,
        }
    }
    fn executable(name: impl Into<String>, bytes: Vec<u8>) -> Entry {
        Entry {
            executable: true,
            ..Entry::file(name, bytes)
        }
    }
}

/// Write the archive `out` (deflated, fixed timestamps, so that equal inputs give equal bytes).
fn write_zip(out: &Path, entries: Vec<Entry>) -> Result<()> {
    std::fs::create_dir_all(out.parent().unwrap())?;
    let file =
        std::fs::File::create(out).with_context(|| format!("cannot create {}", out.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip::DateTime::default());
    for e in entries {
        let opts = if e.executable {
            opts.unix_permissions(0o755)
        } else {
            opts
        };
        zip.start_file(e.name, opts)?;
        zip.write_all(&e.bytes)?;
    }
    zip.finish()?;
    eprintln!("xtask: wrote {}", out.display());
    Ok(())
}

/// The FMI 3.0 FMU's shared library in the build directory `dir`.
fn so3_in(dir: &Path, f: &Fmu3Crate) -> PathBuf {
    dir.join(format!("libfmi3_{}.so", f.model_identifier))
}

/// Pack target/fmu/3.0/<id>.fmu: modelDescription.xml and binaries/x86_64-linux/<id>.so.
fn pack3(f: &Fmu3Crate, dir: &Path) -> Result<PathBuf> {
    let so = so3_in(dir, f);
    if !so.exists() {
        bail!(
            "{} not found: the release build of {} did not produce it",
            so.display(),
            f.package
        );
    }
    let xml = description3(f)?;
    let fmu = root()
        .join("target/fmu/3.0")
        .join(format!("{}.fmu", f.model_identifier));
    write_zip(
        &fmu,
        vec![
            Entry::file("modelDescription.xml", xml.into_bytes()),
            Entry::executable(
                format!("binaries/x86_64-linux/{}.so", f.model_identifier),
                std::fs::read(&so)?,
            ),
        ],
    )?;
    Ok(fmu)
}

/// `nm -D` of an FMI 3.0 binary must show the 75 fmi3 functions and nothing else of ours.
fn check_symbols3(f: &Fmu3Crate, dir: &Path) -> Result<()> {
    let so = so3_in(dir, f);
    let Ok(out) = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&so)
        .output()
    else {
        eprintln!(
            "xtask: nm not found, symbol check of 3.0/{} skipped (install binutils)",
            f.model_identifier
        );
        return Ok(());
    };
    let out = String::from_utf8(out.stdout)?;
    let syms: Vec<&str> = out
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .collect();
    let foreign: Vec<&&str> = syms.iter().filter(|s| !s.starts_with("fmi3")).collect();
    if !foreign.is_empty() || syms.len() != FMI3_FUNCTIONS {
        bail!(
            "3.0/{}: exported symbols must be exactly the {FMI3_FUNCTIONS} fmi3 functions; found {} ({} others: {:?})",
            f.model_identifier,
            syms.len(),
            foreign.len(),
            foreign
        );
    }
    eprintln!(
        "xtask: 3.0/{}.so exports exactly the {FMI3_FUNCTIONS} fmi3 functions",
        f.model_identifier
    );
    Ok(())
}

/// `nm -D` of the binary must show the fmi2 functions and nothing else of ours.
fn check_symbols(f: &FmuCrate, dir: &Path) -> Result<()> {
    let so = so_in(dir, f);
    let out = match Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&so)
        .output()
    {
        Ok(o) => String::from_utf8(o.stdout)?,
        Err(_) => {
            eprintln!(
                "xtask: nm not found, symbol check of {} skipped (install binutils)",
                f.model_identifier
            );
            return Ok(());
        }
    };
    let syms: Vec<&str> = out
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .collect();
    let foreign: Vec<&&str> = syms.iter().filter(|s| !s.starts_with("fmi2")).collect();
    if !foreign.is_empty() || syms.len() != 34 {
        bail!(
            "{}: exported symbols must be exactly the 34 fmi2 functions; found {} ({} others: {:?})",
            f.model_identifier,
            syms.len(),
            foreign.len(),
            foreign
        );
    }
    eprintln!(
        "xtask: {}.so exports exactly the 34 fmi2 Co-Simulation functions",
        f.model_identifier
    );
    Ok(())
}

fn fmu() -> Result<Vec<PathBuf>> {
    fmu_binaries().map(|(fmus, _)| fmus)
}

/// Build (portably where zig can be had, see `portable`) and pack the FMUs.
fn fmu_binaries() -> Result<(Vec<PathBuf>, portable::Binaries)> {
    let venv = venv().map_err(|e| format!("{e:#}"));
    let packages: Vec<&str> = FMUS.iter().map(|f| f.package).collect();
    let bins = portable::build(&root(), venv.as_deref().map_err(String::clone), &packages)?;
    // A build of their own: built together with the FMI 2.0 crates, cargo would unify the
    // features of the model crates, and the FMI 3.0 binaries would carry the fmi2 symbols.
    let packages3: Vec<&str> = FMUS3.iter().map(|f| f.package).collect();
    let bins3 = portable::build(&root(), venv.as_deref().map_err(String::clone), &packages3)?;
    if bins3.dir != bins.dir {
        bail!("the FMI 2.0 and FMI 3.0 binaries were built differently (zig for one only)");
    }
    model_descriptions()?;
    let fmus = FMUS
        .iter()
        .map(|f| pack(f, &bins.dir))
        .collect::<Result<Vec<_>>>()?;
    for f in FMUS3 {
        pack3(f, &bins.dir)?;
    }
    Ok((fmus, bins))
}

/// The checks of the packed binaries: the 34 symbols, the glibc baseline, valgrind memcheck.
fn check_binaries(bins: &portable::Binaries) -> Result<()> {
    let mut xmls = Vec::new();
    for f in FMUS {
        check_symbols(f, &bins.dir)?;
        portable::check_glibc(f.model_identifier, &so_in(&bins.dir, f), bins.portable)?;
        xmls.push(description(f, "xml")?);
    }
    for f in FMUS3 {
        check_symbols3(f, &bins.dir)?;
        let id = format!("3.0/{}", f.model_identifier);
        portable::check_glibc(&id, &so3_in(&bins.dir, f), bins.portable)?;
    }
    let sos: Vec<PathBuf> = FMUS.iter().map(|f| so_in(&bins.dir, f)).collect();
    let fmus: Vec<memcheck::Fmu> = FMUS
        .iter()
        .zip(&sos)
        .zip(&xmls)
        .map(|((f, so), xml)| memcheck::Fmu {
            id: f.model_identifier,
            so,
            xml,
        })
        .collect();
    memcheck::run(&root(), &fmus)?;
    let xmls3 = FMUS3.iter().map(description3).collect::<Result<Vec<_>>>()?;
    let sos3: Vec<PathBuf> = FMUS3.iter().map(|f| so3_in(&bins.dir, f)).collect();
    let fmus3: Vec<memcheck::Fmu> = FMUS3
        .iter()
        .zip(&sos3)
        .zip(&xmls3)
        .map(|((f, so), xml)| memcheck::Fmu {
            id: f.model_identifier,
            so,
            xml,
        })
        .collect();
    memcheck::run3(&root(), &fmus3)
}

/// Pack the triangle systems: target/ssp/PrrTriangle.ssp (systems/PrrTriangle.ssd, the
/// parameter sets systems/*.ssv and the three FMI 2.0 FMUs under resources/) and
/// target/ssp/PrrTriangle3.ssp (systems/PrrTriangle3.ssd with the FMI 3.0 FMUs of
/// target/fmu/3.0 and the same parameter sets, each family element `X_i` named `X[i]`, see
/// [`fmi3_names`]). Returns the path of PrrTriangle.ssp.
fn ssp(fmus: &[PathBuf]) -> Result<PathBuf> {
    let sys = root().join("systems");
    let mut ssvs: Vec<PathBuf> = std::fs::read_dir(&sys)?
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|e| e == "ssv"))
        .collect();
    ssvs.sort();
    let triangle: Vec<PathBuf> = fmus
        .iter()
        .filter(|p| {
            FMUS.iter()
                .any(|f| f.triangle && p.file_stem().is_some_and(|s| s == f.model_identifier))
        })
        .cloned()
        .collect();
    let out = root().join("target/ssp/PrrTriangle.ssp");
    let ssv_files = ssvs
        .iter()
        .map(|p| Ok((file_name(p), std::fs::read(p)?)))
        .collect::<Result<Vec<_>>>()?;
    pack_ssp(&out, &sys.join("PrrTriangle.ssd"), &ssv_files, &triangle)?;
    // The FMI 3.0 system: the same parameter sets in the FMI 3.0 controller's names.
    let fmu3_dir = root().join("target/fmu/3.0");
    let fmus3: Vec<PathBuf> = ["PrrTrajectory", "SyncController", "PrrPlant"]
        .iter()
        .map(|id| fmu3_dir.join(format!("{id}.fmu")))
        .collect();
    let names3 = fmi3_variable_names(&root().join("modelDescription/3.0"))?;
    let ssv3_files = ssv_files
        .iter()
        .map(|(name, bytes)| {
            let text =
                String::from_utf8(bytes.clone()).with_context(|| format!("systems/{name}"))?;
            Ok((name.clone(), fmi3_names(&text, &names3).into_bytes()))
        })
        .collect::<Result<Vec<_>>>()?;
    let out3 = root().join("target/ssp/PrrTriangle3.ssp");
    pack_ssp(&out3, &sys.join("PrrTriangle3.ssd"), &ssv3_files, &fmus3)?;
    Ok(out)
}

fn file_name(p: &Path) -> String {
    p.file_name().unwrap().to_string_lossy().into_owned()
}

/// Write an SSP: `ssd` as SystemStructure.ssd, the parameter sets and the FMUs under resources/.
fn pack_ssp(out: &Path, ssd: &Path, ssvs: &[(String, Vec<u8>)], fmus: &[PathBuf]) -> Result<()> {
    let mut entries = vec![Entry::file(
        "SystemStructure.ssd",
        std::fs::read(ssd).with_context(|| format!("{}", ssd.display()))?,
    )];
    for (name, bytes) in ssvs {
        entries.push(Entry::file(format!("resources/{name}"), bytes.clone()));
    }
    for p in fmus {
        let bytes =
            std::fs::read(p).with_context(|| format!("{} (run cargo xtask fmu)", p.display()))?;
        entries.push(Entry::file(format!("resources/{}", file_name(p)), bytes));
    }
    write_zip(out, entries)
}

/// The variable names of the FMI 3.0 modelDescriptions in `dir` (every `name="..."` of a
/// variable element under ModelVariables).
fn fmi3_variable_names(dir: &Path) -> Result<std::collections::BTreeSet<String>> {
    let mut names = std::collections::BTreeSet::new();
    for e in std::fs::read_dir(dir).with_context(|| format!("{}", dir.display()))? {
        let text = std::fs::read_to_string(e?.path())?;
        let Some(vars) = text.split("<ModelVariables>").nth(1) else {
            continue;
        };
        let vars = vars.split("</ModelVariables>").next().unwrap_or("");
        for elem in vars.split('<').skip(1) {
            if let Some((_, rest)) = elem.split_once(" name=\"")
                && let Some((name, _)) = rest.split_once('"')
            {
                names.insert(name.to_string());
            }
        }
    }
    Ok(names)
}

/// A parameter set of the FMI 2.0 FMUs in the FMI 3.0 FMUs' names: `name="X_i"` becomes
/// `name="X[i]"` where the FMI 3.0 FMUs have an (array) variable `X` and no variable `X_i`
/// (FMI 2.0 expands a family `X` of the table into `X_1 .. X_n`, FMI 3.0 makes it the array
/// `X[n]`, see fmu-core's `table`). Everything else is kept byte for byte.
fn fmi3_names(ssv: &str, names3: &std::collections::BTreeSet<String>) -> String {
    let mut out = String::with_capacity(ssv.len());
    let mut rest = ssv;
    while let Some(k) = rest.find("name=\"") {
        let (head, tail) = rest.split_at(k + 6);
        out.push_str(head);
        let end = tail.find('"').unwrap_or(tail.len());
        let name = &tail[..end];
        let renamed = name.rsplit_once('_').and_then(|(base, i)| {
            let i: usize = i.parse().ok()?;
            (names3.contains(base) && !names3.contains(name)).then(|| format!("{base}[{i}]"))
        });
        out.push_str(renamed.as_deref().unwrap_or(name));
        rest = &tail[end..];
    }
    out.push_str(rest);
    out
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
    run(Command::new(&py)
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "-r",
        ])
        .arg(&req))?;
    std::fs::write(&stamp, wanted)?;
    Ok(dir)
}

/// Replace the text between `<!-- BEGIN name -->` and `<!-- END name -->` in README.md.
fn readme_section(name: &str, body: &str) -> Result<()> {
    let path = root().join("README.md");
    let readme = std::fs::read_to_string(&path)?;
    let begin = format!("<!-- BEGIN {name} -->\n");
    let end = format!("<!-- END {name} -->");
    let (Some(a), Some(b)) = (readme.find(&begin), readme.find(&end)) else {
        bail!("README.md lacks the markers of the {name} section");
    };
    let new = format!("{}{begin}{body}{}", &readme[..a], &readme[b..]);
    if new != readme {
        std::fs::write(&path, new)?;
        eprintln!("xtask: updated the {name} section of README.md");
    }
    Ok(())
}

fn demo() -> Result<()> {
    let fmus = fmu()?;
    let ssp = ssp(&fmus)?;
    // The study runs in its own binary (prr-study), on the cosim library.
    run(cargo().args(["build", "--release", "-p", "prr-study"]))?;
    let study = root().join("target/release/prr-study");
    let out = Command::new(&study)
        .current_dir(root())
        .arg("demo")
        .arg(&ssp)
        .args(["--out-dir", "results"])
        .output()?;
    let text = String::from_utf8(out.stdout)?;
    print!("{text}");
    eprint!("{}", String::from_utf8_lossy(&out.stderr));
    if !out.status.success() {
        bail!("prr-study demo failed");
    }
    readme_section("demo", &format!("```text\n$ cargo xtask demo\n{text}```\n"))?;
    let out = Command::new(&study)
        .current_dir(root())
        .args([
            "report",
            "target/ssp/PrrTriangle.ssp",
            "--plants",
            "50",
            "--seed",
            "1",
            "--out-dir",
            "results",
        ])
        .output()?;
    let report = String::from_utf8(out.stdout)?;
    print!("{report}");
    if !out.status.success() {
        bail!(
            "prr-study report failed: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    readme_section("report", &report)
}

/// `cargo clippy` over every target of the workspace, warnings as errors.
fn clippy() -> Result<()> {
    run(cargo().args([
        "clippy",
        "--workspace",
        "--all-targets",
        "--release",
        "--quiet",
        "--",
        "-D",
        "warnings",
    ]))
}

/// The venv's bin directory first on PATH (fmpy, fmutool, cmake from the pinned requirements).
fn venv_path(venv: &Path) -> String {
    format!(
        "{}:{}",
        venv.join("bin").display(),
        std::env::var("PATH").unwrap_or_default()
    )
}

/// The Python package `cosim` (python/): maturin builds its wheel into target/wheels, pip
/// installs it into the venv (the tests in tests/python import it from there).
fn python_package(venv: &Path) -> Result<()> {
    let wheels = root().join("target/wheels");
    if wheels.exists() {
        std::fs::remove_dir_all(&wheels)?;
    }
    run(Command::new(venv.join("bin/maturin"))
        .current_dir(root().join("tools/cosim-py"))
        .args(["build", "--release", "--quiet", "--interpreter"])
        .arg(venv.join("bin/python"))
        .arg("--out")
        .arg(&wheels)
        .env("PATH", venv_path(venv)))?;
    let wheel = std::fs::read_dir(&wheels)?
        .flatten()
        .map(|e| e.path())
        .find(|p| p.extension().is_some_and(|e| e == "whl"))
        .with_context(|| format!("maturin wrote no wheel into {}", wheels.display()))?;
    run(Command::new(venv.join("bin/python"))
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
        ])
        .args(["--force-reinstall", "--no-deps"])
        .arg(&wheel))
}

fn test() -> Result<()> {
    clippy()?;
    cycles::run(&root())?;
    // The master's tests load the packed FMUs and the SSP: build them first.
    let (fmus, bins) = fmu_binaries()?;
    ssp(&fmus)?;
    let venv = venv()?;
    let reference = reference::build(&root(), Some(&venv))?;
    let with_artifacts = |cmd: &mut Command| {
        cmd.env("FMU_DIR", root().join("target/fmu"));
        // The tests that need the packed FMUs/SSP fail, rather than skip, when they are missing.
        cmd.env("SYNCFMU_REQUIRE_ARTIFACTS", "1");
        if let Some(r) = &reference {
            cmd.env(reference::ENV, r);
        }
    };
    let mut tests = cargo();
    tests.args(["test", "--workspace", "--release"]);
    with_artifacts(&mut tests);
    run(&mut tests)?;
    check_binaries(&bins)?;
    run(cargo().args(["build", "--release", "-p", "cosim", "-p", "prr-study"]))?;
    python_package(&venv)?;
    let mut pytest = Command::new(venv.join("bin/python"));
    pytest
        .current_dir(root())
        .args(["-m", "pytest", "-q", "-rs", "tests/python"])
        .env("PATH", venv_path(&venv));
    with_artifacts(&mut pytest);
    run(&mut pytest)?;
    if prereq::find_libclang().is_some() {
        let mut t = cargo();
        t.args([
            "test",
            "--release",
            "--manifest-path",
            "tests/fmi-crate/Cargo.toml",
        ]);
        with_artifacts(&mut t);
        run(&mut t)?;
    } else {
        eprintln!(
            "xtask: SKIPPED the fmi-crate importer test: libclang not found (Debian: sudo apt-get install libclang-dev, or set LIBCLANG_PATH; see cargo xtask doctor)"
        );
    }
    eprintln!(
        "xtask: all checks passed ({} FMI 2.0 FMUs, {} FMI 3.0 FMUs)",
        fmus.len(),
        FMUS3.len()
    );
    Ok(())
}

fn main() -> Result<()> {
    let cmd = std::env::args().nth(1).unwrap_or_default();
    match cmd.as_str() {
        "fmu" => fmu().map(|_| ()),
        "md" => model_descriptions().map(|_| ()),
        "test" => test(),
        "cycles" => cycles::run(&root()),
        "ssp" => fmu().and_then(|f| ssp(&f)).map(|_| ()),
        "demo" => demo(),
        "doctor" => {
            if !prereq::doctor() {
                std::process::exit(1);
            }
            Ok(())
        }
        "reference-fmus" => {
            let venv = root().join("target/venv");
            reference::build(&root(), Some(venv.as_path()).filter(|v| v.exists())).map(|_| ())
        }
        _ => {
            eprintln!(
                "usage: cargo xtask <demo|test|cycles|doctor|fmu|ssp|md|reference-fmus>\n  demo  build everything and run the paper's comparison (prr-study demo, report)\n  test  everything CI checks\n  cycles  no module cycles in the workspace's crates (also part of test)\n  doctor  one line per prerequisite of `test`: found, or the command that installs it\n  reference-fmus  build the Modelica Reference FMUs (FMI 2.0, 3.0) into target/reference-fmus\n  fmu   build and pack target/fmu/*.fmu and target/fmu/3.0/*.fmu\n  ssp   pack target/ssp/PrrTriangle.ssp and PrrTriangle3.ssp (with the FMI 2.0 / 3.0 FMUs)\n  md    regenerate modelDescription/*.xml and the README tables"
            );
            std::process::exit(2);
        }
    }
}

#[cfg(test)]
mod ssp_tests {
    use super::fmi3_names;

    #[test]
    fn family_elements_get_fmi3_array_names_and_nothing_else_changes() {
        let names3 = ["KH", "Lambda", "Lambda_a", "tau_max", "tau_max_1", "n"]
            .map(String::from)
            .into_iter()
            .collect();
        let ssv = r#"<ssv:ParameterSet name="synchronous"><ssv:Parameter name="KH_2"><ssv:Real value="1.5"/></ssv:Parameter><ssv:Parameter name="Lambda_a"/><ssv:Parameter name="tau_max_1"/><ssv:Parameter name="Kr_3"/></ssv:ParameterSet>"#;
        assert_eq!(
            fmi3_names(ssv, &names3),
            r#"<ssv:ParameterSet name="synchronous"><ssv:Parameter name="KH[2]"><ssv:Real value="1.5"/></ssv:Parameter><ssv:Parameter name="Lambda_a"/><ssv:Parameter name="tau_max_1"/><ssv:Parameter name="Kr_3"/></ssv:ParameterSet>"#
        );
    }
}
