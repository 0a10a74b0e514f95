//! The builds that only the last phases of `cargo xtask test` need, run on a thread of their
//! own while the tests before them run: the x86_64 wheel (for pytest), the `fmi`-crate importer
//! test (its own workspace and target folder), the aarch64 wheel, and `cosim` for Windows and
//! aarch64 Linux (for the runs under Wine and qemu; the aarch64 one with the wheel's units).
//!
//! The 2-core machine's compilers are busy either way; what this gains is the time the tests
//! leave a core idle (test runs, pytest, Wine and valgrind runs are mostly one process at a
//! time). Each build has its own target folder (cargo locks a target folder for a whole build),
//! and each result is sent as soon as it is ready, so that the phase that needs it waits for it
//! alone. A failing foreground phase stops the thread after its current build.

use anyhow::Result;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::time::Instant;

use crate::platforms::Platform;

/// The platforms with their `cosim` executables ([`crate::crossrun::build`]).
pub type Cosims = Vec<(&'static Platform, PathBuf)>;

/// The aarch64 wheel with its platform, if that platform's toolchain is here.
pub type ArmWheel = Option<(&'static Platform, PathBuf)>;

/// One build's result, its wall time and the CPU time of its commands, in seconds (the CPU
/// time None where /proc cannot be read).
type Done<T> = (Result<T>, f64, Option<f64>);

/// The senders of the background thread.
pub struct Jobs {
    host_wheel: Sender<Done<PathBuf>>,
    fmi_crate: Sender<Done<()>>,
    cosims: Sender<Done<Cosims>>,
    arm_wheel: Sender<Done<ArmWheel>>,
}

/// The foreground's ends: each result is received once, by the phase that needs it.
pub struct Results {
    /// The x86_64 wheel.
    pub host_wheel: Receiver<Done<PathBuf>>,
    /// The `fmi`-crate importer test, built (not run), where libclang is here.
    pub fmi_crate: Receiver<Done<()>>,
    /// `cosim` for the platforms with a runner.
    pub cosims: Receiver<Done<Cosims>>,
    /// The aarch64 wheel.
    pub arm_wheel: Receiver<Done<ArmWheel>>,
}

/// The channels between the background thread and the foreground.
pub fn channels() -> (Jobs, Results) {
    let (a, ra) = channel();
    let (b, rb) = channel();
    let (c, rc) = channel();
    let (d, rd) = channel();
    (
        Jobs {
            host_wheel: a,
            fmi_crate: d,
            cosims: b,
            arm_wheel: c,
        },
        Results {
            host_wheel: ra,
            fmi_crate: rd,
            cosims: rb,
            arm_wheel: rc,
        },
    )
}

/// Run the builds in order, sending each result when it is ready; stop before the next build
/// once `stop` is set (a foreground phase failed).
pub fn build(jobs: Jobs, platforms: &[&'static Platform], venv: &Path, stop: &AtomicBool) {
    crate::cmd::mark_background();
    job("x86_64 wheel", stop, &jobs.host_wheel, || {
        crate::wheel::build_host(venv)
    });
    if crate::prereq::find_libclang().is_some() {
        job(
            "fmi-crate importer test (build)",
            stop,
            &jobs.fmi_crate,
            || crate::cmd::run(fmi_crate_test().arg("--no-run")),
        );
    }
    // The aarch64 wheel before cosim: cosim for aarch64 reuses the wheel's units.
    job("aarch64 wheel", stop, &jobs.arm_wheel, || {
        crate::wheel::build_aarch64(venv, platforms)
    });
    job("cosim for the other platforms", stop, &jobs.cosims, || {
        crate::crossrun::build(platforms, Ok(venv))
    });
}

/// Run one build `f` unless `stop` is set, logging its time, and send its result on `tx`.
fn job<T>(what: &str, stop: &AtomicBool, tx: &Sender<Done<T>>, f: impl FnOnce() -> Result<T>) {
    if stop.load(Ordering::Relaxed) {
        eprintln!("xtask: background: {what}: not started (a phase failed)");
        return;
    }
    eprintln!("xtask: background: {what}: started");
    let t = Instant::now();
    let cpu0 = crate::cmd::background_cpu_seconds();
    let r = f();
    let s = t.elapsed().as_secs_f64();
    let cpu = crate::cmd::background_cpu_seconds()
        .zip(cpu0)
        .map(|(b, a)| b - a);
    let failed = if r.is_ok() { "" } else { " (failed)" };
    let shown = cpu.map_or(String::new(), |c| format!(", CPU {c:.0} s"));
    eprintln!("xtask: background: {what}: {s:.0} s{shown}{failed}");
    let _ = tx.send((r, s, cpu));
}

/// Wait for one result: the value with the build's wall and CPU time, or an error saying the
/// build failed or never ran.
pub fn wait<T>(rx: &Receiver<Done<T>>, what: &str) -> Result<(T, f64, Option<f64>)> {
    match rx.recv() {
        Ok((Ok(v), s, cpu)) => Ok((v, s, cpu)),
        Ok((Err(e), _, _)) => Err(e.context(format!("the background build of {what}"))),
        Err(_) => anyhow::bail!("the background build of {what} did not run"),
    }
}

/// `cargo test` of the `fmi`-crate importer test (tests/fmi-crate: a workspace of its own, with
/// its own target folder), in the dev profile: the FMU it loads is the packed release build and
/// the test makes ten steps, so nothing gains from optimizing the `fmi` crate and its
/// dependencies, whose release build took 154 s of CPU, the dev build 102 s.
pub fn fmi_crate_test() -> std::process::Command {
    let mut t = crate::cmd::cargo();
    t.args(["test", "--manifest-path", "tests/fmi-crate/Cargo.toml"]);
    t
}
