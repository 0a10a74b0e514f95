//! Benchmarks of the study on the triangle, printed as ratios measured in one run:
//! (a) `cosim` vs the fmpy FMU2Slave loop (tests/python/fmpy_master.py) and vs the same Rust
//!     models stepped in-process without FMI, alternating;
//! (b) the same two as instructions per macro step (callgrind in a child process: the ratio
//!     does not depend on the load of the machine; skipped without valgrind);
//! (c) sweep throughput on 1 and 2 threads: fixed RK4 substeps against the SSP's (longer
//!     where no joint is near rest), instances reused and made anew.
//! The fmpy part needs target/venv (made by `cargo xtask test`); without it it is skipped with
//! a message. Run: `cargo bench -p prr-study --bench study`.
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use test_support::inprocess as common_inprocess;

use cosim::ssp::SspArchive;
use cosim::system::{Options, load};
use prr_study::triangle::{CONTROLLERS, Roles};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .and_then(Path::parent)
        .unwrap()
        .to_path_buf()
}

/// Wall time of one cosim run on `ssp` (the run only: FMUs already instantiated).
fn cosim_once(ssp: &Path, set: Option<&str>, stop: f64, step: f64) -> f64 {
    let opts = Options {
        stop,
        step,
        ..Options::default()
    };
    let mut sim = load(ssp, set, opts).expect("system loads");
    let t0 = Instant::now();
    let (r, outcome) = sim.run_to_results();
    let t = t0.elapsed().as_secs_f64();
    assert!(outcome.is_ok(), "{outcome:?}");
    std::hint::black_box(r);
    t
}

/// Best wall time of the fmpy loop, as it prints it; None without the venv.
fn fmpy_best(ssp: &Path, set: Option<&str>, stop: f64, step: f64, reps: usize) -> Option<f64> {
    let py = root().join("target/venv/bin/python");
    if !py.exists() {
        println!(
            "  (fmpy loop skipped: {} missing; `cargo xtask test` creates it)",
            py.display()
        );
        return None;
    }
    let mut c = Command::new(py);
    c.arg(root().join("tests/python/fmpy_master.py"))
        .arg(ssp)
        .args([
            "--stop",
            &stop.to_string(),
            "--step",
            &step.to_string(),
            "--repeat",
            &reps.to_string(),
        ]);
    if let Some(s) = set {
        c.args(["--parameter-set", s]);
    }
    let out = c.output().expect("python runs");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    text.split("best of")
        .nth(1)?
        .split(':')
        .nth(1)?
        .trim()
        .trim_end_matches(" s")
        .trim()
        .parse()
        .ok()
}

/// One run for [`instructions`], in a child process under callgrind: `cosim` or the models
/// in-process (the environment variable `STUDY_CALLGRIND_CHILD`).
fn callgrind_child(ssp: &Path, what: &str, stop: f64, step: f64) {
    if what == "cosim" {
        cosim_once(ssp, Some("synchronous"), stop, step);
        return;
    }
    let archive = SspArchive::open(ssp).unwrap();
    let (cset, pset) = (
        archive.parameter_set("synchronous").unwrap(),
        archive.parameter_set("plant").unwrap(),
    );
    let mut m = common_inprocess::InProcess::new(&cset, &pset);
    std::hint::black_box(m.run(stop, step, true));
}

/// (b) Instructions of one run, `cosim` (`Simulation::run_to_results`) against the models
/// in-process (`InProcess::run`), counted by callgrind in a child process: unlike wall time
/// on a shared machine, the same from run to run. None without valgrind.
fn instructions(what: &str, pattern: &str, stop: f64) -> Option<u64> {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("callgrind.out");
    let status = Command::new("valgrind")
        .args([
            "--tool=callgrind",
            "--collect-atstart=no",
            &format!("--toggle-collect={pattern}"),
            &format!("--callgrind-out-file={}", out.display()),
        ])
        .arg(std::env::current_exe().unwrap())
        .env("STUDY_CALLGRIND_CHILD", what)
        .env("STUDY_CALLGRIND_STOP", stop.to_string())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .status()
        .ok()?;
    assert!(status.success(), "callgrind of {what}: {status}");
    let text = std::fs::read_to_string(out).unwrap();
    text.lines()
        .find_map(|l| l.strip_prefix("totals:").or(l.strip_prefix("summary:")))
        .and_then(|v| v.trim().parse().ok())
}

/// (b) as printed: whole runs of `stop` s (in-process: with and without building the models,
/// which `cosim` does in initialization mode), and per macro step from runs of `stop` and
/// `2 stop` (the difference: initialization drops out).
fn instruction_ratio(stop: f64, steps: f64) {
    let count = |what: &str, pattern: &str, stop: f64| instructions(what, pattern, stop);
    let Some(cosim) = count("cosim", "*run_to_results", stop) else {
        println!("(b) instructions: skipped (valgrind is not installed)");
        return;
    };
    let direct = count("inproc", "*InProcess::run", stop).unwrap();
    let built = count("inproc", "*InProcess::new", stop).unwrap();
    let cosim2 = count("cosim", "*run_to_results", 2.0 * stop).unwrap();
    let direct2 = count("inproc", "*InProcess::run", 2.0 * stop).unwrap();
    let ratio = |a: u64, b: u64| a as f64 / b as f64;
    println!("(b) instructions (callgrind; the same from run to run):");
    println!(
        "  one run: cosim {:.2} M, in-process {:.2} M steps + {:.2} M building the models",
        cosim as f64 / 1e6,
        direct as f64 / 1e6,
        built as f64 / 1e6
    );
    println!(
        "  ratio cosim / in-process = {:.3} (steps alone; target <= 1.10), {:.3} (models built included)",
        ratio(cosim, direct),
        ratio(cosim, direct + built)
    );
    let (c, d) = (
        (cosim2 - cosim) as f64 / steps,
        (direct2 - direct) as f64 / steps,
    );
    println!(
        "  per macro step (runs of {stop} s and {} s, the difference: the pose held at rest, substeps of h_int throughout): cosim {c:.0}, in-process {d:.0}; ratio = {:.3} (overhead {:+.1} %)",
        2.0 * stop,
        c / d,
        (c / d - 1.0) * 100.0
    );
}

/// (c) Sweep throughput on 1 and 2 threads, measured in one run: instances reused
/// (fmi2Reset) with fixed RK4 substeps of the SSP's `h_int` (`h_max` = 0, the sweep before
/// the longer substeps) against the SSP's substeps (`h_int` near rest, up to `h_max`
/// elsewhere: the same accuracy, tests/accuracy.rs), with instances reused and made anew.
/// The variants alternate, best of 3 each.
fn sweep_throughput(ssp: &Path) {
    use prr_study::sweep::{Instances, PlantBase, Task, random_plant, run_with};
    let p = cosim::system::Prepared::open(ssp).expect("ssp opens");
    let roles = Roles::find(&p).unwrap();
    let base = PlantBase::from_system(&p, &roles).unwrap();
    let tasks = |fixed: bool| -> Vec<Task> {
        (0..40)
            .flat_map(|k| {
                let mut point = random_plant(&base, &roles.plant, 1, k as u64);
                if fixed {
                    point.push((roles.plant.clone(), "h_max".into(), "0".into()));
                }
                CONTROLLERS.map(|s| Task {
                    sample: Some(k),
                    set: s.into(),
                    point: point.clone(),
                })
            })
            .collect()
    };
    let (fixed_tasks, ssp_tasks) = (tasks(true), tasks(false));
    let n = fixed_tasks.len();
    let variants: [(&str, &[Task], Instances); 3] = [
        (
            "before: reused, fixed substeps of h_int",
            &fixed_tasks,
            Instances::Reused,
        ),
        (
            "new instances, the SSP's substeps",
            &ssp_tasks,
            Instances::New,
        ),
        (
            "reused, the SSP's substeps (h_max)",
            &ssp_tasks,
            Instances::Reused,
        ),
    ];
    let pools: Vec<rayon::ThreadPool> = [1, 2]
        .map(|t| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(t)
                .build()
                .unwrap()
        })
        .into();
    let mut best = [[f64::INFINITY; 2]; 3];
    for _ in 0..3 {
        for (v, (_, t, inst)) in variants.iter().enumerate() {
            for (k, pool) in pools.iter().enumerate() {
                let t0 = Instant::now();
                let rows =
                    pool.install(|| run_with(&p, &roles, t.to_vec(), (0.7, 1e-3), *inst, &|| {}));
                best[v][k] = best[v][k].min(t0.elapsed().as_secs_f64());
                assert!(rows.iter().all(|r| r.metrics.is_some()));
            }
        }
    }
    println!(
        "(c) sweep of {n} co-simulations of the triangle (0.7 s each, incl. instantiation), runs per second (best of 3, variants interleaved):"
    );
    println!(
        "  {:<46} {:>9} {:>9} {:>8}",
        "", "1 thread", "2 threads", "2 / 1"
    );
    for (v, (label, _, _)) in variants.iter().enumerate() {
        let (r1, r2) = (n as f64 / best[v][0], n as f64 / best[v][1]);
        println!("  {label:<46} {r1:>9.1} {r2:>9.1} {:>8.2}", r2 / r1);
    }
    for (v, (label, _, _)) in variants.iter().enumerate().skip(1) {
        println!(
            "  ratio vs before, {label}: {:.2} on 1 thread, {:.2} on 2 threads",
            best[0][0] / best[v][0],
            best[0][1] / best[v][1]
        );
    }
}

fn main() {
    let ssp = root().join("target/ssp/PrrTriangle.ssp");
    if !ssp.exists() {
        println!(
            "{} missing: run `cargo xtask ssp` (benchmark skipped)",
            ssp.display()
        );
        return;
    }
    let (stop, step, reps): (f64, f64, usize) = (0.7, 1e-3, 15);
    let steps = (stop / step).round();
    if let Ok(what) = std::env::var("STUDY_CALLGRIND_CHILD") {
        let stop = std::env::var("STUDY_CALLGRIND_STOP").map_or(stop, |s| s.parse().unwrap());
        callgrind_child(&ssp, &what, stop, step);
        return;
    }

    println!(
        "(a) PrrTriangle.ssp, synchronous set, {steps} steps of 1 ms (best of {reps}, cosim and in-process alternating):"
    );
    let archive = SspArchive::open(&ssp).unwrap();
    let (cset, pset) = (
        archive.parameter_set("synchronous").unwrap(),
        archive.parameter_set("plant").unwrap(),
    );
    let (mut t_cosim, mut t_direct, mut t_built) = (f64::INFINITY, f64::INFINITY, f64::INFINITY);
    for _ in 0..reps {
        t_cosim = t_cosim.min(cosim_once(&ssp, Some("synchronous"), stop, step));
        let t0 = Instant::now();
        let mut m = common_inprocess::InProcess::new(&cset, &pset);
        let t1 = Instant::now();
        std::hint::black_box(m.run(stop, step, true));
        t_direct = t_direct.min(t1.elapsed().as_secs_f64());
        t_built = t_built.min(t0.elapsed().as_secs_f64());
    }
    println!(
        "  cosim (FMI + master):        {:9.3} ms  ({:.2} us per macro step)",
        t_cosim * 1e3,
        t_cosim / steps * 1e6
    );
    println!(
        "  same models in-process:      {:9.3} ms ({:.3} ms with building the models, which cosim does in initialization mode)",
        t_direct * 1e3,
        t_built * 1e3
    );
    println!(
        "  ratio cosim / in-process = {:.3} (FMI + master overhead {:+.1} %, target <= 10 %)",
        t_cosim / t_direct,
        (t_cosim / t_direct - 1.0) * 100.0
    );
    println!(
        "  ratio cosim / in-process with the models built = {:.3} ({:+.1} %)",
        t_cosim / t_built,
        (t_cosim / t_built - 1.0) * 100.0
    );
    if let Some(t_fmpy) = fmpy_best(&ssp, Some("synchronous"), stop, step, reps) {
        println!("  fmpy FMU2Slave loop:         {:9.3} ms", t_fmpy * 1e3);
        println!("  ratio fmpy / cosim = {:.2}", t_fmpy / t_cosim);
    }
    println!(
        "  the models alone bound a sweep of such runs at {:.1} runs per second per core",
        1.0 / t_direct
    );
    instruction_ratio(stop, steps);
    sweep_throughput(&ssp);
}
