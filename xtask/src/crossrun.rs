//! The FMUs and `cosim` run on the other platforms: `cosim.exe` under Wine with the win64 /
//! x86_64-windows binaries, the aarch64 `cosim` under qemu-user with the aarch64-linux ones.
//!
//! For each platform that has a runner here: the triangle systems (PrrTriangle.ssp with the
//! synchronous parameter set, PrrTriangle3.ssp), every FMU alone, and the FMI 2.0 and 3.0
//! plant as Model Exchange (the master's ME import and its solver), each run by that
//! platform's `cosim` on the packed multi-platform FMUs and by the native x86_64 `cosim` on
//! the same files; the CSVs are compared value by value, the largest relative difference
//! printed, and any above the case's limit fails: [`RTOL`] for every Co-Simulation case; for
//! the ME cases [`ME_RTOL`] on the continuous outputs and whole quanta on the quantized ones
//! ([`Quantized`]). A platform whose runner is missing is skipped with one line naming the
//! package.

use anyhow::{Context, Result, bail};
use std::path::{Path, PathBuf};
use std::process::Command;

use crate::cmd::root;
use crate::cmd::which;
use crate::fmus::{FMUS, folder};
use crate::platforms::{MINGW_GCC, Platform, Runner};

/// The largest relative difference allowed against the x86_64 Linux run (Co-Simulation: the
/// same fixed steps, so only the platforms' last-bit libm differences remain).
pub const RTOL: f64 = 1e-12;

/// The ME cases' relative tolerance of the solver (`--rtol`; `--atol` is [`ME_ATOL`]).
const ME_SOLVER_RTOL: &str = "1e-10";
const ME_ATOL: &str = "1e-12";

/// The largest relative difference of an ME case's continuous outputs (the true joint
/// positions, the pose). A variable-step solver with error control turns a platform's
/// last-bit differences into another step sequence (an error estimate just above or below
/// the tolerance; a located event in another last bit), and each sequence is within its own
/// integration error of the solution: two step sequences of the plant at [`ME_SOLVER_RTOL`]
/// (natively, `--rtol 1e-10` against `1.1e-10`) differ by up to 1.7e-12 relative over the
/// 0.5 s; this limit leaves two orders of magnitude for another platform's sequence, and is
/// still 10^4 below the solver's tolerance.
pub const ME_RTOL: f64 = 1e-9;

/// The encoder resolution and velocity sample period the ME cases set (so that the quanta of
/// their measured outputs are the case's own facts).
const ENC_RES: f64 = 1.5e-6;
const V_SAMPLE: f64 = 1e-3;

/// A quantized output of an ME case: its column, its quantum, and the most quanta by which
/// the runs may differ. Where a joint is within the integration error of an encoder count
/// boundary at a sample time, another step sequence puts the reading on the other side: the
/// measured position differs by one count, the velocity (differenced over `v_sample`) by one
/// quantum enc_res / v_sample per reading, so by at most two. Any difference must be a whole
/// number of quanta (a reading is count times enc_res).
#[derive(Clone, Debug)]
pub struct Quantized {
    /// The CSV column.
    pub column: String,
    /// The quantum.
    pub quantum: f64,
    /// The most quanta allowed.
    pub most: f64,
}

/// The sysroot qemu-user loads aarch64 programs from (Debian's libc6-arm64-cross).
const AARCH64_SYSROOT: &str = "/usr/aarch64-linux-gnu";

/// The program that runs `p`'s executables here, or what to install.
pub fn runner(p: &Platform) -> Result<PathBuf, String> {
    match p.runner {
        Runner::Wine => which("wine64")
            .or_else(|| {
                let p = PathBuf::from("/usr/lib/wine/wine64");
                p.is_file().then_some(p)
            })
            .ok_or_else(|| "sudo apt-get install wine64".into()),
        Runner::Qemu => match which("qemu-aarch64") {
            None => Err("sudo apt-get install qemu-user".into()),
            Some(_) if !Path::new(AARCH64_SYSROOT).join("lib/ld-linux-aarch64.so.1").is_file() => {
                Err("sudo apt-get install libc6-dev-arm64-cross (the aarch64 glibc qemu-user loads)".into())
            }
            Some(q) => Ok(q),
        },
        Runner::None => Err("nothing here runs its binaries (built and checked only)".into()),
    }
}

/// One run: what it is, the file, `cosim run`'s arguments after the file, its relative
/// limit and its quantized columns (none but for ME).
struct Case {
    name: String,
    file: PathBuf,
    args: Vec<String>,
    rtol: f64,
    quantized: Vec<Quantized>,
}

/// The plant as Model Exchange under constant forces (encoder events, error control), FMI
/// 2.0 (`tau_1`, `q_1`) or 3.0 (arrays: `tau[1]`, `q[1]`).
fn plant_as_me(file: PathBuf, name: &str, array: bool) -> Case {
    let elem = |v: &str, i: usize| {
        if array {
            format!("{v}[{i}]")
        } else {
            format!("{v}_{i}")
        }
    };
    let mut args: Vec<String> = [
        "--interface",
        "me",
        "--stop",
        "0.5",
        "--rtol",
        ME_SOLVER_RTOL,
    ]
    .into_iter()
    .chain(["--atol", ME_ATOL])
    .map(String::from)
    .collect();
    for (i, tau) in [(1, 2.0), (2, -1.0), (3, 1.0)] {
        args.extend(["--set".into(), format!("{}={tau}", elem("tau", i))]);
    }
    for (v, x) in [("enc_res", ENC_RES), ("v_sample", V_SAMPLE)] {
        args.extend(["--set".into(), format!("{v}={x:e}")]);
    }
    let mut quantized = Vec::new();
    for i in 1..=3 {
        quantized.push(Quantized {
            column: elem("q", i),
            quantum: ENC_RES,
            most: 1.0,
        });
        quantized.push(Quantized {
            column: elem("v", i),
            quantum: ENC_RES / V_SAMPLE,
            most: 2.0,
        });
    }
    Case {
        name: name.into(),
        file,
        args,
        rtol: ME_RTOL,
        quantized,
    }
}

fn cases() -> Vec<Case> {
    let ssp = root().join("target/ssp");
    let mut cases = vec![
        Case {
            name: "PrrTriangle.ssp".into(),
            file: ssp.join("PrrTriangle.ssp"),
            args: vec!["--parameter-set".into(), "synchronous".into()],
            rtol: RTOL,
            quantized: Vec::new(),
        },
        Case {
            name: "PrrTriangle3.ssp".into(),
            file: ssp.join("PrrTriangle3.ssp"),
            args: vec!["--parameter-set".into(), "synchronous".into()],
            rtol: RTOL,
            quantized: Vec::new(),
        },
    ];
    for f in FMUS {
        cases.push(Case {
            name: f.label(),
            file: f.packed(),
            args: vec!["--stop".into(), "0.5".into()],
            rtol: RTOL,
            quantized: Vec::new(),
        });
    }
    // The master's Model Exchange import and its solver (diffsol) on each platform.
    for f in FMUS.iter().filter(|f| f.model_identifier == "PrrPlant") {
        let v3 = f.version != crate::fmus::Fmi::V2;
        cases.push(plant_as_me(f.packed(), &format!("{}-as-ME", f.label()), v3));
    }
    cases
}

/// A path as the program run by `p` sees it (Wine: the Z: drive, backslashes).
fn guest_path(p: &Platform, path: &Path) -> String {
    let abs = std::path::absolute(path).unwrap_or_else(|_| path.to_path_buf());
    match p.runner {
        Runner::Wine => format!("Z:{}", abs.display().to_string().replace('/', "\\")),
        _ => abs.display().to_string(),
    }
}

/// Build `cosim` for `p` (aarch64 Linux: with the aarch64 wheel's units, see
/// [`crate::wheel::build_aarch64_cosim`]); returns the executable.
fn build_cosim(
    p: &Platform,
    venv: Result<&Path, &str>,
    platforms: &[&'static Platform],
) -> Result<PathBuf> {
    if p.runner == Runner::Qemu {
        let venv = venv.map_err(|e| anyhow::anyhow!("no pinned venv for zig: {e}"))?;
        return crate::wheel::build_aarch64_cosim(venv, platforms);
    }
    crate::platforms::build(p, venv, &["cosim"], &[], &[], &[])?;
    let exe = p.out_dir().join(match p.runner {
        Runner::Wine => "cosim.exe",
        _ => "cosim",
    });
    if !exe.is_file() {
        bail!(
            "{} not found after the {} build of cosim",
            exe.display(),
            p.label
        );
    }
    if p.runner == Runner::Wine {
        // Rust's std imports ProcessPrng from bcryptprimitives.dll, which every Windows 10/11
        // has and Debian's Wine 8 lacks: a stand-in next to cosim.exe, for this test only (it
        // is never packed into an FMU).
        let src = root().join("tests/wine/bcryptprimitives.c");
        let dll = p.out_dir().join("bcryptprimitives.dll");
        crate::cmd::run(
            Command::new(MINGW_GCC)
                .args(["-shared", "-O2", "-Wall", "-o"])
                .arg(&dll)
                .arg(&src)
                .arg("-ladvapi32"),
        )
        .with_context(|| format!("building the Wine stand-in {}", dll.display()))?;
    }
    Ok(exe)
}

/// Run `cosim run <case> --out <csv>` with `exe`, under `runner` (None: natively).
fn run_case(
    p: Option<(&Platform, &Path)>,
    exe: &Path,
    case: &Case,
    csv: &Path,
) -> Result<std::time::Duration> {
    let started = std::time::Instant::now();
    let mut c = match p {
        None => Command::new(exe),
        Some((p, runner)) => {
            let mut c = Command::new(runner);
            c.arg(exe);
            match p.runner {
                Runner::Wine => {
                    c.env("WINEPREFIX", root().join("target/wine"))
                        .env("WINEDEBUG", "-all")
                        // No Mono or Gecko installer prompts when the prefix is created.
                        .env("WINEDLLOVERRIDES", "mscoree,mshtml=");
                }
                _ => {
                    c.env("QEMU_LD_PREFIX", AARCH64_SYSROOT);
                }
            }
            c
        }
    };
    let guest = |path: &Path| match p {
        None => path.display().to_string(),
        Some((p, _)) => guest_path(p, path),
    };
    c.arg("run")
        .arg(guest(&case.file))
        .args(&case.args)
        .arg("--out")
        .arg(guest(csv))
        .current_dir(root());
    let out = c
        .output()
        .with_context(|| format!("could not start {c:?}"))?;
    if !out.status.success() {
        bail!(
            "{c:?} failed ({}):\n{}{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        );
    }
    Ok(started.elapsed())
}

/// The largest difference between two CSVs of the same run.
#[derive(Debug, PartialEq)]
pub struct Difference {
    /// The largest |a - b| / max(|a|, |b|) (0 where a == b).
    pub relative: f64,
    /// The largest |a - b|.
    pub absolute: f64,
    /// Where the largest relative one is: column and row (1 = the first data row).
    pub at: (String, usize),
    /// How many values were compared.
    pub values: usize,
}

/// Compare the CSVs `a` (the reference) and `b` value by value: the same header and rows.
#[cfg(test)]
pub fn compare_csv(a: &str, b: &str) -> Result<Difference> {
    compare_quantized(a, b, &[])
}

/// [`compare_csv`], with the `quantized` columns checked apart: each difference a whole
/// number of the column's quantum and at most its `most` (else an error naming the row), and
/// left out of the relative difference returned.
pub fn compare_quantized(a: &str, b: &str, quantized: &[Quantized]) -> Result<Difference> {
    let mut la = a.lines();
    let mut lb = b.lines();
    let (ha, hb) = (la.next().unwrap_or(""), lb.next().unwrap_or(""));
    if ha != hb {
        bail!("the headers differ:\n  {ha}\n  {hb}");
    }
    let cols: Vec<&str> = ha.split(',').collect();
    let mut d = Difference {
        relative: 0.0,
        absolute: 0.0,
        at: (String::new(), 0),
        values: 0,
    };
    let (ra, rb): (Vec<&str>, Vec<&str>) = (la.collect(), lb.collect());
    if ra.len() != rb.len() {
        bail!("{} rows against {}", ra.len(), rb.len());
    }
    for (row, (x, y)) in ra.iter().zip(&rb).enumerate() {
        let (xs, ys): (Vec<&str>, Vec<&str>) = (x.split(',').collect(), y.split(',').collect());
        if xs.len() != ys.len() {
            bail!("row {}: {} values against {}", row + 1, xs.len(), ys.len());
        }
        for (i, (u, v)) in xs.iter().zip(&ys).enumerate() {
            let col = cols.get(i).copied().unwrap_or("?");
            let quantum = quantized.iter().find(|q| q.column == col.trim_matches('"'));
            match (u.trim().parse::<f64>(), v.trim().parse::<f64>()) {
                (Ok(u), Ok(v)) => {
                    d.values += 1;
                    if u == v || (u.is_nan() && v.is_nan()) {
                        continue;
                    }
                    if let Some(q) = quantum {
                        let n = (u - v) / q.quantum;
                        if !((n - n.round()).abs() < 1e-6 && n.abs().round() <= q.most) {
                            bail!(
                                "row {}, column {col}: {u} against {v}, {n} quanta of {:e} apart (at most {} whole ones allowed)",
                                row + 1,
                                q.quantum,
                                q.most
                            );
                        }
                        continue;
                    }
                    let abs = (u - v).abs();
                    // inf against a finite value, or NaN against a number: the largest.
                    let rel = abs / u.abs().max(v.abs());
                    let rel = if rel.is_nan() { f64::INFINITY } else { rel };
                    d.absolute = d.absolute.max(abs);
                    if rel > d.relative {
                        d.relative = rel;
                        d.at = (col.to_string(), row + 1);
                    }
                }
                _ if u == v => {}
                _ => bail!("row {}, column {col}: {u:?} against {v:?}", row + 1),
            }
        }
    }
    Ok(d)
}

/// `cosim` built for each of `platforms` that has a runner here (one line for each that has
/// not): the platforms [`run`] runs on, with their executables.
pub fn build(
    platforms: &[&'static Platform],
    venv: Result<&Path, &str>,
) -> Result<Vec<(&'static Platform, PathBuf)>> {
    let mut built = Vec::new();
    for p in platforms {
        match runner(p) {
            Ok(_) => built.push((*p, build_cosim(p, venv, platforms)?)),
            Err(fix) if p.runner != Runner::None => {
                eprintln!(
                    "xtask: SKIPPED running the {} binaries: install {fix}",
                    p.label
                );
            }
            Err(_) => {}
        }
    }
    Ok(built)
}

/// Run every case with the native `cosim` (`native`) and with each platform's (`built`, from
/// [`build`]) under its runner; returns the lines of the summary table.
pub fn run(built: &[(&Platform, PathBuf)], native: &Path) -> Result<Vec<String>> {
    let dir = root().join("target/platforms");
    std::fs::create_dir_all(dir.join("x86_64-linux"))?;
    let mut table = Vec::new();
    let cases = cases();
    for case in &cases {
        let csv = dir
            .join("x86_64-linux")
            .join(format!("{}.csv", slug(&case.name)));
        run_case(None, native, case, &csv)?;
    }
    for (p, exe) in built {
        let runner = runner(p).map_err(|fix| anyhow::anyhow!("{}: install {fix}", p.label))?;
        std::fs::create_dir_all(dir.join(p.fmi3))?;
        let how = match p.runner {
            Runner::Wine => "cosim.exe under Wine",
            _ => "cosim under qemu-aarch64",
        };
        for case in &cases {
            if let Some(f) = FMUS.iter().find(|f| f.label() == case.name)
                && folder(f, p).is_none()
            {
                continue;
            }
            let name = format!("{}.csv", slug(&case.name));
            let (want, got) = (
                dir.join("x86_64-linux").join(&name),
                dir.join(p.fmi3).join(&name),
            );
            let took = run_case(Some((p, &runner)), exe, case, &got)
                .with_context(|| format!("{}: {} with {how}", p.label, case.name))?;
            let read =
                |f: &Path| std::fs::read_to_string(f).with_context(|| format!("{}", f.display()));
            let d = compare_quantized(&read(&want)?, &read(&got)?, &case.quantized).with_context(
                || {
                    format!(
                        "{}: {} with {how}: {} against {}",
                        p.label,
                        case.name,
                        got.display(),
                        want.display()
                    )
                },
            )?;
            let line = format!(
                "| {} | {} | {how} | {} values | {:.3e} relative ({:.3e} absolute{}) | {:.1} s |",
                p.label,
                case.name,
                d.values,
                d.relative,
                d.absolute,
                if d.relative > 0.0 {
                    format!(", at {} row {}", d.at.0, d.at.1)
                } else {
                    String::new()
                },
                took.as_secs_f64()
            );
            eprintln!("xtask: {line}");
            if d.relative > case.rtol {
                bail!(
                    "{}: {} with {how} differs from x86_64 Linux by {:.3e} relative (limit {:e}) at {} row {}: compare {} with {}",
                    p.label,
                    case.name,
                    d.relative,
                    case.rtol,
                    d.at.0,
                    d.at.1,
                    got.display(),
                    want.display()
                );
            }
            table.push(line);
        }
    }
    Ok(table)
}

/// A file name for a case: `3.0/PrrPlant` is `3.0-PrrPlant`.
fn slug(name: &str) -> String {
    name.replace('/', "-")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_largest_relative_difference_and_where() {
        let a = "time,x,y\n0,1,0\n1,2,4\n";
        let b = "time,x,y\n0,1,0\n1,2.000002,4\n";
        let d = compare_csv(a, b).unwrap();
        assert_eq!(d.values, 6);
        assert!((d.relative - 1e-6).abs() < 1e-9, "{d:?}");
        assert_eq!(d.at, ("x".to_string(), 2));
        assert_eq!(compare_csv(a, a).unwrap().relative, 0.0);
        assert!(compare_csv(a, "time,x\n").is_err());
        assert!(compare_csv(a, "time,x,y\n0,1,0\n").is_err());
    }

    #[test]
    fn quantized_columns_may_differ_by_whole_quanta_only() {
        let q = [Quantized {
            column: "q".into(),
            quantum: 1.5e-6,
            most: 1.0,
        }];
        let a = "time,q,x\n0,0.0000030,1\n1,0.0000045,2\n";
        // One count apart in q, 1e-10 relative in x: q left out of the relative difference.
        let b = "time,q,x\n0,0.0000045,1\n1,0.0000045,2.0000000002\n";
        let d = compare_quantized(a, b, &q).unwrap();
        assert!((d.relative - 1e-10).abs() < 1e-12, "{d:?}");
        assert_eq!(d.at, ("x".to_string(), 2));
        // Two counts, or half a count, are errors naming the row.
        let two = "time,q,x\n0,0.0000060,1\n1,0.0000045,2\n";
        let e = compare_quantized(a, two, &q).unwrap_err().to_string();
        assert!(e.contains("row 1, column q"), "{e}");
        let half = "time,q,x\n0,0.00000375,1\n1,0.0000045,2\n";
        assert!(compare_quantized(a, half, &q).is_err());
        // Without the quantized column, one count is a relative difference like any other.
        assert!(compare_csv(a, b).unwrap().relative > 0.3);
    }

    #[test]
    fn the_me_cases_are_the_plants_with_their_quanta() {
        let me: Vec<Case> = cases()
            .into_iter()
            .filter(|c| c.name.ends_with("-as-ME"))
            .collect();
        assert_eq!(me.len(), 2, "the FMI 2.0 and 3.0 plant");
        for c in &me {
            assert_eq!(c.rtol, ME_RTOL);
            assert_eq!(c.quantized.len(), 6);
            assert!(c.args.windows(2).any(|w| w == ["--interface", "me"]));
        }
        // Every other case keeps the Co-Simulation limit.
        assert!(
            cases()
                .iter()
                .filter(|c| !c.name.ends_with("-as-ME"))
                .all(|c| c.rtol == RTOL && c.quantized.is_empty())
        );
    }
}
