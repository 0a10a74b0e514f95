//! `cosim`: run FMI 2.0 and FMI 3.0 Co-Simulation FMUs, alone or as SSP systems, and compare results:
//! a general master for regressions. It knows nothing about the systems it runs.
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};

use cosim::input::InputTable;
use cosim::results::{CsvWriter, Recorder, Results, RowCount, Tolerance, compare};
use cosim::system::{self, Method, Outcome, Outputs, SimError, Simulation};
use fmi_import::{Interface, SolverKind, SolverSettings};

mod gate;
mod info;

/// Log levels `--log` accepts.
const LOG_LEVELS: [&str; 6] = ["off", "error", "warn", "info", "debug", "trace"];
/// Exit code of a run ended by SIGINT or SIGTERM (128 + SIGINT, as shells report it).
const EXIT_INTERRUPTED: u8 = 130;

#[derive(Parser)]
#[command(
    name = "cosim",
    version,
    about = "Co-simulation master for FMI 2.0 and 3.0 Co-Simulation FMUs, alone or described by SSP 1.0"
)]
struct Cli {
    /// Log level of the master and the FMUs' messages.
    #[arg(long, global = true, default_value = "warn", value_parser = clap::builder::PossibleValuesParser::new(LOG_LEVELS))]
    log: String,
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(clap::Args, Clone)]
struct RunArgs {
    /// Communication step [s] (default: a bare FMU's DefaultExperiment stepSize, else 1e-3).
    #[arg(long)]
    step: Option<f64>,
    /// Start time [s] (default: the SSD's or the FMU's DefaultExperiment, else 0).
    #[arg(long, allow_negative_numbers = true)]
    start: Option<f64>,
    /// Stop time [s] (default: the SSD's or the FMU's DefaultExperiment, else 1 s). The last
    /// step is shortened to end on it.
    #[arg(long, allow_negative_numbers = true)]
    stop: Option<f64>,
    /// Master algorithm: ordered (outputs propagated in direct-feedthrough order at each
    /// communication point, then all FMUs step), gauss-seidel (sequential: each FMU steps with
    /// inputs from those already at t+h), jacobi (every connection delayed one step).
    #[arg(long, default_value = "ordered", value_parser = ["ordered", "gauss-seidel", "jacobi"])]
    method: String,
    /// The same as --method jacobi.
    #[arg(long, hide = true)]
    jacobi: bool,
    /// Set a parameter or input: component.variable=value (a bare FMU: variable=value);
    /// checked as an SSP parameter binding is (repeatable).
    #[arg(long = "set", value_name = "COMP.VAR=VALUE")]
    sets: Vec<String>,
    /// Input signals: a CSV in fmpy's input format (`time`, then one column per input).
    #[arg(long, value_name = "CSV")]
    input: Option<PathBuf>,
    /// Switch the FMUs' debug logging on.
    #[arg(long)]
    fmu_logging: bool,
    /// Apply none of the SSP's parameter bindings: the FMUs' start values (what fmpy's
    /// simulate_ssp and fmucontainer do); --set still applies.
    #[arg(long)]
    ignore_bindings: bool,
    /// Record only these variables: comma-separated `component.variable` names and patterns
    /// (`*` any characters, `?` one), e.g. 'plant.*,controller.tau_*'. Patterns match outputs;
    /// an exact name may also name an input, parameter or local. Default: every output. An
    /// empty selection ('') writes no file. A name or pattern that selects nothing is an error.
    #[arg(long, value_name = "NAMES")]
    output: Option<String>,
    /// The interface of a bare FMU and of SSP components without an implementation
    /// attribute: cs (Co-Simulation) or me (Model Exchange, integrated by cosim's solver).
    /// Default: cs where the FMU has it, else me.
    #[arg(long, value_parser = ["cs", "me"])]
    interface: Option<String>,
    /// The interface of one SSP component, over its implementation attribute:
    /// COMPONENT=cs or COMPONENT=me (e.g. plant=me); repeatable.
    #[arg(long = "implementation", value_name = "COMPONENT=cs|me")]
    implementations: Vec<String>,
    /// Model Exchange: the ODE solver, each diffsol's with error control, dense output and
    /// root finding: tsit45 (explicit Tsitouras 5(4)), or for stiff models bdf (variable
    /// order 1-5) or esdirk34 (ESDIRK3(4)), their Jacobians by finite differences.
    #[arg(long, default_value = "tsit45", value_parser = ["tsit45", "bdf", "esdirk34"])]
    solver: String,
    /// Model Exchange: the solver's relative tolerance (default: the FMU's DefaultExperiment
    /// tolerance, else 1e-5, as fmpy); also given to the FMU (fmi2SetupExperiment).
    #[arg(long)]
    rtol: Option<f64>,
    /// Model Exchange: the solver's absolute tolerance, times each state's nominal (default:
    /// the relative tolerance).
    #[arg(long)]
    atol: Option<f64>,
}

/// The exit codes of `cosim run` (docs/master.md; tests/exit_codes.rs).
const RUN_EXIT_CODES: &str = "Exit codes:
  0    completed at the stop time, or an FMU ended the simulation by design (FMI 2.0
       fmi2Discard with fmi2Terminated = true, FMI 3.0 terminateSimulation = true)
  1    a model failed during the run (fmi2Error/fmi3Error, Fatal, or a Discard the FMU did
       not mark as an end; the message names the component, the time and the FMU's reason),
       or the run could not be set up or its results not written
  2    the command line is invalid
  130  interrupted by SIGINT or SIGTERM
The rows computed up to the end are in the CSV in every case (none is written for an
empty --output).";

// Parsed once per process: the size of the `run` variant costs nothing.
#[allow(clippy::large_enum_variant)]
#[derive(Subcommand)]
enum Cmd {
    /// Co-simulate a system (.ssp archive or .ssd) or a bare FMU (.fmu) and stream its results
    /// to a CSV (time plus every output).
    #[command(after_help = RUN_EXIT_CODES)]
    Run {
        system: PathBuf,
        /// Use this parameter set (resources/<NAME>.ssv) instead of the SSD's default binding.
        #[arg(long)]
        parameter_set: Option<String>,
        #[command(flatten)]
        args: RunArgs,
        /// Output CSV (checked before the run; rows are flushed at least every second).
        #[arg(long, default_value = "results.csv")]
        out: PathBuf,
    },
    /// Compare two CSVs (expected, actual); non-zero exit on deviation. Point mode: every row
    /// within atol + rtol |e|, the worst point printed. Tube mode (pyfunnel's tube,
    /// docs/regress.md): every actual point inside a tube around the expected curve, of half
    /// width --tube-t in time and half height max(atol, rtol |e|, rtol-range range(e)); the
    /// grids may differ. Columns without a component prefix (fmpy, fmusim) match the one
    /// column `C.name`.
    Compare {
        expected: PathBuf,
        actual: PathBuf,
        /// point (same rows, pointwise) or tube.
        #[arg(long, default_value = "point", value_parser = ["point", "tube"])]
        mode: String,
        #[arg(long, default_value_t = 1e-9)]
        rtol: f64,
        #[arg(long, default_value_t = 1e-12)]
        atol: f64,
        #[command(flatten)]
        tube: gate::TubeArgs,
    },
    /// Run every case of a folder (a system, its run options, baseline.csv, tolerances.txt;
    /// docs/regress.md) in parallel and compare each with its baseline in tube mode; non-zero
    /// exit when any case fails.
    Regress {
        folder: PathBuf,
        /// Re-record every case's baseline.csv instead of comparing.
        #[arg(long)]
        record: bool,
        /// Cases run at once (default: the number of cores).
        #[arg(long)]
        jobs: Option<usize>,
        #[arg(long, default_value_t = 1e-9)]
        rtol: f64,
        #[arg(long, default_value_t = 1e-12)]
        atol: f64,
        #[command(flatten)]
        tube: gate::TubeArgs,
    },
    /// Describe an FMU (variables, capabilities) or an SSP system (components, connections,
    /// parameter sets).
    Info { path: PathBuf },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    tracing_subscriber::fmt()
        // One level for the master and the FMUs (clap admits only LOG_LEVELS, which all parse).
        .with_max_level(
            cli.log
                .parse::<tracing_subscriber::filter::LevelFilter>()
                .unwrap_or(tracing_subscriber::filter::LevelFilter::WARN),
        )
        .with_writer(std::io::stderr)
        .with_ansi(std::io::stderr().is_terminal())
        .init();
    match real_main(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {}", error_text(&e));
            ExitCode::FAILURE
        }
    }
}

/// The error and its causes, each told once: a cause whose text the message already holds
/// (thiserror messages often embed their source) is not repeated.
fn error_text(e: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in e.chain() {
        let s = cause.to_string();
        if !text.contains(&s) {
            if !text.is_empty() {
                text.push_str(": ");
            }
            text.push_str(&s);
        }
    }
    text
}

fn real_main(cli: Cli) -> Result<ExitCode> {
    match cli.cmd {
        Cmd::Run {
            system,
            parameter_set,
            args,
            out,
        } => run(&system, parameter_set.as_deref(), &args, &out),
        Cmd::Compare {
            expected,
            actual,
            mode,
            rtol,
            atol,
            tube,
        } => {
            if mode == "tube" {
                gate::compare(&expected, &actual, rtol, atol, &tube)
            } else if tube.any() {
                bail!(
                    "the tube options (--tube-t, --tolerances, --junit, --report, ...) need --mode tube"
                )
            } else {
                compare_files(&expected, &actual, rtol, atol)
            }
        }
        Cmd::Regress {
            folder,
            record,
            jobs,
            rtol,
            atol,
            tube,
        } => gate::regress(&folder, record, jobs, rtol, atol, &tube),
        Cmd::Info { path } => {
            print!("{}", info::describe(&path)?);
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// The request of the run from the command line.
fn request(args: &RunArgs) -> Result<system::Request> {
    let inputs = match &args.input {
        Some(p) => Some(Arc::new(InputTable::read_csv(p)?)),
        None => None,
    };
    let method = if args.jacobi {
        Method::Jacobi
    } else {
        Method::parse(&args.method).expect("clap checks the names")
    };
    Ok(system::Request {
        start: args.start,
        stop: args.stop,
        step: args.step,
        method,
        sets: args.sets.clone(),
        inputs,
        fmu_logging: args.fmu_logging,
        apply_bindings: !args.ignore_bindings,
        interrupt: Some(interrupt_flag()?),
        outputs: args.output.as_deref().map_or(Outputs::All, Outputs::parse),
        // clap checks the names.
        interface: args.interface.as_deref().and_then(Interface::from_option),
        implementations: args
            .implementations
            .iter()
            .map(|s| implementation(s))
            .collect::<Result<_>>()?,
        solver: SolverSettings {
            solver: SolverKind::parse(&args.solver).expect("clap checks the names"),
            rtol: positive("--rtol", args.rtol)?,
            atol: positive("--atol", args.atol)?,
        },
    })
}

/// `COMPONENT=cs|me` of `--implementation`.
fn implementation(text: &str) -> Result<(String, Interface)> {
    let parsed = text
        .split_once('=')
        .and_then(|(c, i)| Some((c.trim().to_string(), Interface::from_option(i.trim())?)));
    parsed.ok_or_else(|| {
        anyhow::anyhow!("--implementation '{text}': expected COMPONENT=cs or COMPONENT=me")
    })
}

/// A tolerance must be a positive finite number.
fn positive(option: &str, value: Option<f64>) -> Result<Option<f64>> {
    match value {
        Some(v) if !(v.is_finite() && v > 0.0) => {
            anyhow::bail!("{option} {v}: a tolerance must be a positive number")
        }
        v => Ok(v),
    }
}

/// A flag that SIGINT and SIGTERM set (the run stops at the next communication point, with
/// its rows written); a second signal ends the process at once.
fn interrupt_flag() -> Result<Arc<AtomicBool>> {
    let flag = Arc::new(AtomicBool::new(false));
    for sig in [signal_hook::consts::SIGINT, signal_hook::consts::SIGTERM] {
        signal_hook::flag::register_conditional_shutdown(
            sig,
            i32::from(EXIT_INTERRUPTED),
            flag.clone(),
        )
        .and_then(|_| signal_hook::flag::register(sig, flag.clone()))
        .context("installing the SIGINT/SIGTERM handler")?;
    }
    Ok(flag)
}

/// Fail early, before anything is loaded, when `out` cannot be written.
fn check_writable(out: &Path) -> Result<()> {
    if let Some(dir) = out.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir)
            .with_context(|| format!("cannot create the folder of --out {}", out.display()))?;
    }
    std::fs::OpenOptions::new()
        .append(true)
        .create(true)
        .open(out)
        .map(drop)
        .with_context(|| format!("cannot write --out {}", out.display()))
}

fn run(system: &Path, set: Option<&str>, args: &RunArgs, out: &Path) -> Result<ExitCode> {
    let req = request(args)?;
    let file = !req.outputs.is_empty();
    if file {
        check_writable(out)?;
    }
    let mut sim = system::open(system, set, &req).map_err(|e| {
        let e = anyhow::Error::new(e);
        // Say where, unless the message already does.
        if e.to_string().contains(&system.display().to_string()) {
            e
        } else {
            e.context(format!("cannot set up {}", system.display()))
        }
    })?;
    for w in sim.warnings() {
        eprintln!("warning: {w}");
    }
    let t0 = std::time::Instant::now();
    let (outcome, rows) = if file {
        let mut csv = CsvWriter::create_typed(out, sim.column_names(), &sim.column_types())?;
        let outcome = with_progress(&mut sim, &mut csv);
        let rows = csv.rows();
        csv.finish()?;
        (outcome, rows)
    } else {
        let mut count = RowCount::default();
        (with_progress(&mut sim, &mut count), count.0)
    };
    let secs = t0.elapsed().as_secs_f64();
    // Where the rows are: the file, or nowhere (an empty --output).
    let (written, kept) = if file {
        let p = out.display();
        (format!("written to {p}"), format!("are in {p}"))
    } else {
        let none = "computed; empty --output, so no file was written".to_string();
        (none.clone(), none)
    };
    match outcome {
        Ok(o) => {
            eprintln!("{rows} rows {written} ({}); {o}", run_time(secs));
            Ok(ExitCode::SUCCESS)
        }
        Err(e @ SimError::Interrupted { .. }) => {
            eprintln!("{e}: {rows} rows {written}");
            Ok(ExitCode::from(EXIT_INTERRUPTED))
        }
        // A model failure (or a failure to record): exit 1, the rows so far kept.
        Err(e) => bail!("the run stopped early ({rows} rows up to there {kept}): {e}"),
    }
}

/// The run's wall time for its closing line: milliseconds to 1 us below a second
/// (`2.314 ms`), else seconds (`1.23 s`).
fn run_time(secs: f64) -> String {
    if secs < 1.0 {
        format!("{:.3} ms", secs * 1e3)
    } else {
        format!("{secs:.2} s")
    }
}

/// Run with a progress bar (drawn only on a terminal, after half a second).
fn with_progress(sim: &mut Simulation, rec: &mut dyn Recorder) -> Result<Outcome, SimError> {
    let g = sim.grid();
    let bar = indicatif::ProgressBar::new(1000);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{prefix:>12} [{bar:40}] {percent:>3}% {elapsed}")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_prefix("run");
    let t0 = std::time::Instant::now();
    let r = sim.run(rec, &mut |t| {
        if t0.elapsed().as_secs_f64() > 0.5 {
            bar.set_position(((t - g.start) / (g.stop - g.start) * 1000.0) as u64);
        }
    });
    bar.finish_and_clear();
    r
}

fn compare_files(expected: &Path, actual: &Path, rtol: f64, atol: f64) -> Result<ExitCode> {
    let tol = Tolerance::new(rtol, atol).map_err(anyhow::Error::msg)?;
    let e = Results::read_csv(expected)?;
    let a = Results::read_csv(actual)?;
    let c = compare(&e, &a, tol);
    for s in &c.structural {
        println!("{s}");
    }
    if let Some(w) = c.worst.as_ref().filter(|w| w.ratio > 0.0) {
        println!(
            "worst point: column '{}' row {} (t = {} s): expected {:?}, actual {:?}, |diff| = {:.3e} = {:.3} x tolerance",
            w.column,
            w.row,
            cosim::time::Time(w.time),
            w.expected,
            w.actual,
            (w.actual - w.expected).abs(),
            w.ratio
        );
    }
    if c.ok {
        println!(
            "OK: {} rows x {} columns within rtol {rtol:e}, atol {atol:e}",
            e.rows(),
            c.columns
        );
        Ok(ExitCode::SUCCESS)
    } else if c.failing_points == 0 {
        println!(
            "DIFFERENT: the files do not have the same rows and columns ({} problem{})",
            c.structural.len(),
            if c.structural.len() == 1 { "" } else { "s" }
        );
        Ok(ExitCode::from(1))
    } else {
        println!(
            "DEVIATION: {} points outside rtol {rtol:e}, atol {atol:e}",
            c.failing_points
        );
        Ok(ExitCode::from(1))
    }
}
