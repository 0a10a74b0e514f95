//! `cosim`: run SSP systems of FMI 2.0 Co-Simulation FMUs, the paper's demo, regressions.
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};

use cosim::metrics::{Components, Metrics, table2};
use cosim::results::{Results, compare};
use cosim::system::{self, Method, Options, SimError};

mod report;

#[derive(Parser)]
#[command(
    name = "cosim",
    version,
    about = "Co-simulation master for FMI 2.0 Co-Simulation FMUs described by SSP 1.0"
)]
struct Cli {
    /// Log level of the master and the FMUs' messages (error, warn, info, debug, trace).
    #[arg(long, global = true, default_value = "warn")]
    log: String,
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(clap::Args, Clone)]
struct RunArgs {
    /// Communication step [s].
    #[arg(long, default_value_t = 1e-3)]
    step: f64,
    /// Stop time [s] (default: the SSP's DefaultExperiment, else 1 s).
    #[arg(long)]
    stop: Option<f64>,
    /// Jacobi instead of Gauss-Seidel (every connection delayed one step).
    #[arg(long)]
    jacobi: bool,
    /// Override a parameter: component.variable=value (repeatable).
    #[arg(long = "set", value_name = "COMP.VAR=VALUE")]
    sets: Vec<String>,
    /// Switch the FMUs' debug logging on.
    #[arg(long)]
    fmu_logging: bool,
    /// Apply none of the SSP's parameter bindings: the FMUs' start values (what fmpy's
    /// simulate_ssp and fmucontainer do); --set still applies.
    #[arg(long)]
    ignore_bindings: bool,
}

#[derive(Subcommand)]
enum Cmd {
    /// Co-simulate a system (.ssp archive or .ssd) and write its results as CSV.
    Run {
        system: PathBuf,
        /// Use this parameter set (resources/<NAME>.ssv) instead of the SSD's default binding.
        #[arg(long)]
        parameter_set: Option<String>,
        #[command(flatten)]
        args: RunArgs,
        /// Output CSV (time plus every output of every component).
        #[arg(long, default_value = "results.csv")]
        out: PathBuf,
    },
    /// The paper's comparison: the triangle with the synchronous, PID and adaptive controllers,
    /// Table 2 next to the paper's numbers, CSVs and PNG plots.
    Demo {
        #[arg(default_value = "target/ssp/PrrTriangle.ssp")]
        system: PathBuf,
        #[command(flatten)]
        args: RunArgs,
        #[arg(long, default_value = "results")]
        out_dir: PathBuf,
    },
    /// Tune controllers with one procedure (objective, Nelder-Mead, budget) for all.
    Tune {
        #[arg(default_value = "target/ssp/PrrTriangle.ssp")]
        system: PathBuf,
        /// Controllers (parameter sets) to tune; repeatable.
        #[arg(long = "controller", default_values_t = ["synchronous".to_string(), "pid".to_string(), "adaptive".to_string()])]
        controllers: Vec<String>,
        /// Co-simulations per controller.
        #[arg(long, default_value_t = 240)]
        budget: usize,
        /// Actuator force limit for the objective's penalty [N] (the plant's tau_max).
        #[arg(long, default_value_t = 1000.0)]
        tau_limit: f64,
        /// Write the tuned sets as <DIR>/<controller>.ssv (e.g. systems).
        #[arg(long)]
        write_dir: Option<PathBuf>,
        #[arg(long, default_value_t = 0.7)]
        stop: f64,
        #[arg(long, default_value_t = 1e-3)]
        step: f64,
        /// Worker threads (default: all cores).
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Run many co-simulations in parallel: grids over parameters and randomized plants.
    Sweep {
        #[arg(default_value = "target/ssp/PrrTriangle.ssp")]
        system: PathBuf,
        /// Parameter sets to run at every point.
        #[arg(
            long,
            value_delimiter = ',',
            default_value = "synchronous,pid,adaptive"
        )]
        sets: Vec<String>,
        /// A grid comp.var=v1,v2,... (repeatable: cartesian product).
        #[arg(long = "grid")]
        grids: Vec<String>,
        /// Number of randomized plants (0: the system's plant only).
        #[arg(long, default_value_t = 0)]
        plants: usize,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        #[arg(long, default_value_t = 0.7)]
        stop: f64,
        #[arg(long, default_value_t = 1e-3)]
        step: f64,
        #[arg(long)]
        threads: Option<usize>,
        #[arg(long, default_value = "sweep.csv")]
        out: PathBuf,
    },
    /// The report of the comparison (Markdown on stdout): Table 2 vs the paper, control effort,
    /// figures, robustness over randomized plants, the symmetric undisturbed control experiment.
    Report {
        #[arg(default_value = "target/ssp/PrrTriangle.ssp")]
        system: PathBuf,
        #[arg(long, default_value_t = 50)]
        plants: usize,
        #[arg(long, default_value_t = 1)]
        seed: u64,
        #[arg(long, default_value = "results")]
        out_dir: PathBuf,
        #[arg(long)]
        threads: Option<usize>,
    },
    /// Compare two CSVs (expected, actual); non-zero exit on deviation, the worst point printed.
    Compare {
        expected: PathBuf,
        actual: PathBuf,
        #[arg(long, default_value_t = 1e-9)]
        rtol: f64,
        #[arg(long, default_value_t = 1e-12)]
        atol: f64,
    },
}

fn options(system: &Path, args: &RunArgs) -> Result<Options> {
    let stop = match args.stop {
        Some(s) => s,
        None => cosim::ssp::SspArchive::open(system)
            .ok()
            .and_then(|a| {
                a.system()
                    .default_experiment
                    .as_ref()
                    .and_then(|d| d.stop_time)
            })
            .unwrap_or(1.0),
    };
    let overrides = args
        .sets
        .iter()
        .map(|s| system::parse_set(s).map_err(anyhow::Error::msg))
        .collect::<Result<Vec<_>>>()?;
    Ok(Options {
        start: 0.0,
        stop,
        step: args.step,
        method: if args.jacobi {
            Method::Jacobi
        } else {
            Method::GaussSeidel
        },
        overrides,
        fmu_logging: args.fmu_logging,
        apply_bindings: !args.ignore_bindings,
    })
}

/// Run one system; the CSV is written even when the run stops early.
fn run_one(
    system: &Path,
    set: Option<&str>,
    opts: Options,
    out: &Path,
    label: &str,
) -> Result<(Results, Option<SimError>)> {
    let stop = opts.stop;
    let mut sim = system::load(system, set, opts)
        .with_context(|| format!("cannot set up {}", system.display()))?;
    let bar = indicatif::ProgressBar::new(1000);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{prefix:>12} [{bar:40}] {percent:>3}% {elapsed}")
            .unwrap()
            .progress_chars("=> "),
    );
    bar.set_prefix(label.to_string());
    let t0 = std::time::Instant::now();
    let (results, err) = sim.run(|t| {
        if t0.elapsed().as_secs_f64() > 0.5 {
            bar.set_position((t / stop * 1000.0) as u64);
        }
    });
    bar.finish_and_clear();
    results
        .write_csv(out)
        .with_context(|| format!("writing {}", out.display()))?;
    eprintln!(
        "{label}: {} rows written to {} ({:.2} s)",
        results.rows(),
        out.display(),
        t0.elapsed().as_secs_f64()
    );
    Ok((results, err))
}

fn pool(threads: Option<usize>) -> Result<()> {
    if let Some(n) = threads {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build_global()
            .context("setting up the worker threads")?;
    }
    Ok(())
}

fn bar(n: u64, label: &str) -> indicatif::ProgressBar {
    let b = indicatif::ProgressBar::new(n);
    b.set_style(
        indicatif::ProgressStyle::with_template(
            "{prefix:>12} [{bar:40}] {pos}/{len} {msg} {elapsed}",
        )
        .unwrap()
        .progress_chars("=> "),
    );
    b.set_prefix(label.to_string());
    b
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    tracing_subscriber::fmt()
        .with_env_filter(tracing_subscriber::EnvFilter::new(&cli.log))
        .with_writer(std::io::stderr)
        .init();
    match real_main(cli) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::FAILURE
        }
    }
}

fn real_main(cli: Cli) -> Result<ExitCode> {
    match cli.cmd {
        Cmd::Run {
            system,
            parameter_set,
            args,
            out,
        } => {
            let opts = options(&system, &args)?;
            let (results, err) = run_one(
                &system,
                parameter_set.as_deref(),
                opts,
                &out,
                parameter_set.as_deref().unwrap_or("run"),
            )?;
            if let Ok(m) = Metrics::from_results(&results, &Components::default()) {
                println!("{}", m.summary());
            }
            if let Some(e) = err {
                bail!(
                    "the run stopped early (results up to there are in {}): {e}",
                    out.display()
                );
            }
            Ok(ExitCode::SUCCESS)
        }
        Cmd::Demo {
            system,
            args,
            out_dir,
        } => {
            if !system.exists() {
                bail!(
                    "{} not found: build it with `cargo xtask ssp` (or run `cargo xtask demo`)",
                    system.display()
                );
            }
            let opts = options(&system, &args)?;
            let mut runs = Vec::new();
            let mut failed = Vec::new();
            for set in ["synchronous", "pid", "adaptive"] {
                let out = out_dir.join(format!("{set}.csv"));
                let (r, err) = run_one(&system, Some(set), opts.clone(), &out, set)?;
                if let Some(e) = err {
                    eprintln!("{set}: stopped early: {e}");
                    failed.push(set);
                }
                runs.push((set, r));
            }
            let metrics: Vec<(&str, Metrics)> = runs
                .iter()
                .map(|(s, r)| Ok((*s, Metrics::from_results(r, &Components::default())?)))
                .collect::<Result<_>>()?;
            let refs: Vec<(&str, &Metrics)> = metrics.iter().map(|(s, m)| (*s, m)).collect();
            println!(
                "Table 2 (maximum absolute errors) on the simulated plant, with the paper's experimental numbers:\n"
            );
            println!("{}", table2(&refs));
            println!("Control effort:");
            for (s, m) in &metrics {
                println!(
                    "  {s:<12} peak |tau| {:.1}/{:.1}/{:.1} N, RMS {:.1}/{:.1}/{:.1} N",
                    m.peak_tau[0],
                    m.peak_tau[1],
                    m.peak_tau[2],
                    m.rms_tau[0],
                    m.rms_tau[1],
                    m.rms_tau[2]
                );
            }
            let plot_runs: Vec<(&str, &Results)> = runs.iter().map(|(s, r)| (*s, r)).collect();
            let files =
                cosim::plots::write_figures(&plot_runs, &out_dir).context("writing the plots")?;
            for f in files {
                println!("wrote {}", f.display());
            }
            if !failed.is_empty() {
                bail!("runs that stopped early: {failed:?}");
            }
            Ok(ExitCode::SUCCESS)
        }
        Cmd::Tune {
            system,
            controllers,
            budget,
            tau_limit,
            write_dir,
            stop,
            step,
            threads,
        } => {
            pool(threads)?;
            let p = cosim::system::Prepared::open(&system)
                .with_context(|| format!("cannot open {}", system.display()))?;
            let obj = cosim::tune::Objective {
                tau_limit,
                stop,
                step,
            };
            let command = format!(
                "cosim {}",
                std::env::args().skip(1).collect::<Vec<_>>().join(" ")
            );
            for c in &controllers {
                let b = bar(budget as u64, c);
                let t0 = std::time::Instant::now();
                let progress = |n: usize, best: f64| {
                    b.set_position(n as u64);
                    b.set_message(format!("J = {best:.4} mm"));
                };
                let t = cosim::tune::tune(&p, c, budget, &obj, &progress)
                    .with_context(|| format!("tuning {c}"))?;
                b.finish_and_clear();
                let list: Vec<String> = t
                    .gains
                    .iter()
                    .zip(&t.values)
                    .map(|(g, v)| {
                        format!(
                            "{}{} = {v:.4e}",
                            g.name,
                            if g.per_joint { "_i" } else { "" }
                        )
                    })
                    .collect();
                println!(
                    "{c}: J = {:.4} mm after {} co-simulations ({:.1} s){}",
                    t.objective,
                    t.evaluations,
                    t0.elapsed().as_secs_f64(),
                    t.uncoupled_objective
                        .map(|j| format!("; uncoupled stage (beta = Keps = 0): J = {j:.4} mm"))
                        .unwrap_or_default()
                );
                println!("  {}", list.join(", "));
                if let Some(dir) = &write_dir {
                    let mut set = p.archive.parameter_set(c)?;
                    for (comp, var, value) in
                        cosim::tune::overrides("controller", &t.gains, &t.values)
                    {
                        let _ = comp;
                        let v = cosim::ssp::ParameterValue::Real(value.parse()?);
                        match set.parameters.iter_mut().find(|(n, _)| *n == var) {
                            Some(slot) => slot.1 = v,
                            None => set.parameters.push((var, v)),
                        }
                    }
                    set.description = Some(format!(
                        "Tuned by `{command}` (objective J = max platform position error + force penalty, Nelder-Mead, {} co-simulations): J = {:.4} mm",
                        t.evaluations, t.objective
                    ));
                    let path = dir.join(format!("{c}.ssv"));
                    std::fs::write(&path, set.to_ssv_xml()?)
                        .with_context(|| format!("writing {}", path.display()))?;
                    println!("  wrote {}", path.display());
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        Cmd::Sweep {
            system,
            sets,
            grids,
            plants,
            seed,
            stop,
            step,
            threads,
            out,
        } => {
            pool(threads)?;
            let p = cosim::system::Prepared::open(&system)
                .with_context(|| format!("cannot open {}", system.display()))?;
            let points = cosim::sweep::grid(&grids).map_err(anyhow::Error::msg)?;
            let base = if plants > 0 {
                Some(cosim::sweep::PlantBase::from_system(&p, "plant")?)
            } else {
                None
            };
            let mut tasks = Vec::new();
            let samples: Vec<Option<usize>> = if plants > 0 {
                (0..plants).map(Some).collect()
            } else {
                vec![None]
            };
            for s in &samples {
                for pt in &points {
                    for set in &sets {
                        let mut point = pt.clone();
                        if let (Some(k), Some(b)) = (s, &base) {
                            point.extend(cosim::sweep::random_plant(b, "plant", seed, *k as u64));
                        }
                        tasks.push(cosim::sweep::Task {
                            sample: *s,
                            set: set.clone(),
                            point,
                        });
                    }
                }
            }
            let n = tasks.len();
            let b = bar(n as u64, "sweep");
            let t0 = std::time::Instant::now();
            let rows = cosim::sweep::run(&p, tasks, stop, step, &|| b.inc(1));
            b.finish_and_clear();
            let dt = t0.elapsed().as_secs_f64();
            cosim::sweep::write_csv(&rows, &out)
                .with_context(|| format!("writing {}", out.display()))?;
            let failed = rows.iter().filter(|r| r.metrics.is_none()).count();
            println!(
                "{n} co-simulations in {dt:.2} s ({:.1} per second on {} threads); {failed} stopped early; rows in {}",
                n as f64 / dt,
                rayon::current_num_threads(),
                out.display()
            );
            if plants > 0 {
                let (shares, bad) = cosim::sweep::robustness(&rows);
                println!("{}", report::robustness_table(&shares, bad));
            }
            Ok(ExitCode::SUCCESS)
        }
        Cmd::Report {
            system,
            plants,
            seed,
            out_dir,
            threads,
        } => {
            pool(threads)?;
            print!("{}", report::report(&system, plants, seed, &out_dir)?);
            Ok(ExitCode::SUCCESS)
        }
        Cmd::Compare {
            expected,
            actual,
            rtol,
            atol,
        } => {
            let e = Results::read_csv(&expected)?;
            let a = Results::read_csv(&actual)?;
            let c = compare(&e, &a, rtol, atol);
            for s in &c.structural {
                println!("{s}");
            }
            if let Some(w) = &c.worst {
                println!(
                    "worst point: column '{}' row {} (t = {}): expected {:?}, actual {:?}, |diff| = {:.3e} = {:.3} x tolerance",
                    w.column,
                    w.row,
                    w.time,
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
                    e.width()
                );
                Ok(ExitCode::SUCCESS)
            } else {
                println!(
                    "DEVIATION: {} points outside rtol {rtol:e}, atol {atol:e}",
                    c.failing_points
                );
                Ok(ExitCode::from(1))
            }
        }
    }
}
