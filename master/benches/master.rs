//! Benchmarks of the master, printed as ratios measured in one run:
//! (a) the triangle system: `cosim` vs the fmpy FMU2Slave loop (tests/python/fmpy_master.py)
//!     and vs the same Rust models stepped in-process without FMI;
//! (b) the master's own cost per macro step on a chain of three trivial C Passthrough FMUs
//!     (same shape: three FMUs, feedthrough ordering, recording) vs the fmpy loop on it.
//! The fmpy parts need target/venv (made by `cargo xtask test`); without it they are skipped
//! with a message. Run: `cargo bench -p cosim --bench master`.
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

#[path = "../tests/common_inprocess.rs"]
mod common_inprocess;
#[path = "../tests/common_passthrough.rs"]
mod common_passthrough;

use cosim::ssp::SspArchive;
use cosim::system::{Method, Options, load};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

fn opts(stop: f64, step: f64) -> Options {
    Options {
        start: 0.0,
        stop,
        step,
        method: Method::GaussSeidel,
        overrides: vec![],
        fmu_logging: false,
        apply_bindings: true,
    }
}

/// Best wall time of `reps` runs of cosim on `ssp` (the run only: FMUs already instantiated).
fn cosim_best(ssp: &Path, set: Option<&str>, stop: f64, step: f64, reps: usize) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..reps {
        let mut sim = load(ssp, set, opts(stop, step)).expect("system loads");
        let t0 = Instant::now();
        let (r, err) = sim.run(|_| {});
        best = best.min(t0.elapsed().as_secs_f64());
        assert!(err.is_none(), "{err:?}");
        std::hint::black_box(r);
    }
    best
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

/// A chain a -> b -> c (c -> a would be an algebraic loop: every Passthrough output is direct
/// feedthrough); a's inputs stay at their start values.
fn passthrough_chain(dir: &Path) -> PathBuf {
    common_passthrough::passthrough_system(
        dir,
        "PassthroughChain",
        &["a", "b", "c"],
        &[("a", "b"), ("b", "c")],
    )
}

/// (c) Sweep throughput: randomized plants x three controllers, on all cores vs one thread.
fn sweep_throughput(ssp: &Path) {
    use cosim::sweep::{PlantBase, Task, random_plant, run};
    let p = cosim::system::Prepared::open(ssp).expect("ssp opens");
    let base = PlantBase::from_system(&p, "plant").unwrap();
    let tasks: Vec<Task> = (0..16)
        .flat_map(|k| {
            ["synchronous", "pid", "adaptive"].map(|s| Task {
                sample: Some(k),
                set: s.into(),
                point: random_plant(&base, "plant", 1, k as u64),
            })
        })
        .collect();
    let n = tasks.len();
    let time_on = |threads: usize| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap();
        let t0 = Instant::now();
        let rows = pool.install(|| run(&p, tasks.clone(), 0.7, 1e-3, &|| {}));
        assert!(rows.iter().all(|r| r.metrics.is_some()));
        t0.elapsed().as_secs_f64()
    };
    let cores = std::thread::available_parallelism()
        .map(|n| n.get())
        .unwrap_or(1);
    let t1 = time_on(1);
    let tn = time_on(cores);
    println!("(c) sweep of {n} co-simulations of the triangle (0.7 s each, incl. instantiation):");
    println!(
        "  1 thread:   {:.2} s ({:.1} co-simulations per second)",
        t1,
        n as f64 / t1
    );
    println!(
        "  {cores} threads:  {:.2} s ({:.1} co-simulations per second)",
        tn,
        n as f64 / tn
    );
    println!(
        "  speed-up of the parallel sweep over one thread = {:.2} on {cores} cores",
        t1 / tn
    );
}

fn main() {
    let ssp = root().join("target/ssp/PrrTriangle.ssp");
    assert!(
        ssp.exists(),
        "{} missing: run `cargo xtask ssp`",
        ssp.display()
    );
    let (stop, step, reps): (f64, f64, usize) = (0.7, 1e-3, 7);
    let steps = (stop / step).round();

    println!("(a) PrrTriangle.ssp, synchronous set, {steps} steps of 1 ms (best of {reps}):");
    let t_cosim = cosim_best(&ssp, Some("synchronous"), stop, step, reps);
    let archive = SspArchive::open(&ssp).unwrap();
    let (cset, pset) = (
        archive.parameter_set("synchronous").unwrap(),
        archive.parameter_set("plant").unwrap(),
    );
    let mut t_direct = f64::INFINITY;
    for _ in 0..reps {
        let mut m = common_inprocess::InProcess::new(&cset, &pset);
        let t0 = Instant::now();
        std::hint::black_box(m.run(stop, step, true));
        t_direct = t_direct.min(t0.elapsed().as_secs_f64());
    }
    println!(
        "  cosim (FMI + master):        {:9.3} ms  ({:.2} us per macro step)",
        t_cosim * 1e3,
        t_cosim / steps * 1e6
    );
    println!("  same models in-process:      {:9.3} ms", t_direct * 1e3);
    println!(
        "  ratio cosim / in-process = {:.3} (FMI + master overhead {:+.1} %, target <= 25 %)",
        t_cosim / t_direct,
        (t_cosim / t_direct - 1.0) * 100.0
    );
    if let Some(t_fmpy) = fmpy_best(&ssp, Some("synchronous"), stop, step, reps) {
        println!("  fmpy FMU2Slave loop:         {:9.3} ms", t_fmpy * 1e3);
        println!("  ratio fmpy / cosim = {:.2}", t_fmpy / t_cosim);
    }

    let dir = tempfile::tempdir().unwrap();
    let chain = passthrough_chain(dir.path());
    let (stop, step): (f64, f64) = (20.0, 1e-3);
    let steps = (stop / step).round();
    println!("(b) chain of three C Passthrough FMUs (6 connections), {steps} macro steps:");
    let t_cosim = cosim_best(&chain, None, stop, step, 5);
    println!(
        "  cosim:                       {:9.3} ms  ({:.3} us per macro step)",
        t_cosim * 1e3,
        t_cosim / steps * 1e6
    );
    if let Some(t_fmpy) = fmpy_best(&chain, None, stop, step, 2) {
        println!(
            "  fmpy FMU2Slave loop:         {:9.3} ms  ({:.3} us per macro step)",
            t_fmpy * 1e3,
            t_fmpy / steps * 1e6
        );
        println!(
            "  ratio fmpy / cosim per macro step = {:.1} (target >= 20)",
            t_fmpy / t_cosim
        );
    }
    sweep_throughput(&ssp);
}
