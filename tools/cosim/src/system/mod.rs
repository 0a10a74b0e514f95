//! The master: an SSP system (or one bare FMU) instantiated as FMU instances, connections
//! resolved to value references, the exchange ordered by the FMUs' declared direct
//! feedthrough ([`schedule`]), and the fixed-step loop that records results as it goes.
//!
//! # Methods
//! - [`Method::Ordered`] (default): at each communication point the outputs are propagated to
//!   the inputs in direct-feedthrough order (so a feedthrough output, e.g. a controller's
//!   force, sees the inputs of the same time), then every FMU steps from t to t+h; no FMU sees
//!   another's values at t+h. OMSimulator's default master does the same. Algebraic loops are
//!   refused.
//! - [`Method::GaussSeidel`]: sequential Gauss-Seidel. The components step one after the other
//!   (sources first, see [`schedule::component_order`]); before its step each takes its inputs
//!   from the FMUs already at t+h (and, for FMUs later in the order, at t). One step of
//!   extrapolation less per connection that follows the order; a loop is broken where the
//!   order goes against the flow.
//! - [`Method::Jacobi`]: all outputs read, then all inputs set: every connection is delayed by
//!   one step (what fmpy's `simulate_ssp` and fmucontainer do).
//!
//! When to choose which: `Ordered` for systems with feedthrough outputs on a step that is
//! small against their dynamics (controllers: no extra delay in the loop, every FMU may step
//! in parallel, the result does not depend on the component order); `GaussSeidel` for chains
//! of stateful FMUs where each should see its sources' new values (a producer-consumer chain
//! integrates one step of delay less per link); `Jacobi` to compare with tools that use it.

use std::collections::HashMap;
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

use fmi2::schema::FmiModelDescription;

use crate::import::{FmiCallError, Fmu, ImportError, Slave};
use crate::input::InputTable;
use crate::ssp::{SspArchive, SspError, System};

mod arrays;
mod build;
mod request;
mod reuse;
mod run;
pub mod schedule;
mod values;

pub use request::{Request, open};
pub use run::{MAX_STEPS, Outcome, TimeGrid};
pub use values::parse_set;

/// Errors of building or running a co-simulation.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    #[error(transparent)]
    /// The SSP is invalid or unreadable.
    Ssp(#[from] SspError),
    #[error("component '{component}': {source}")]
    /// An FMU could not be loaded or instantiated.
    Import {
        /// The component.
        component: String,
        /// The underlying error.
        source: Box<ImportError>,
    },
    #[error("at t = {time}: {source}")]
    /// An FMI call failed.
    Fmi {
        /// Time [s].
        time: f64,
        /// The underlying error.
        source: Box<FmiCallError>,
    },
    #[error(
        "at t = {time}: component '{component}' could not complete the step (fmi2DoStep returned fmi2Discard{}); see its log messages above",
        last.map(|t| format!(", last successful time {t}")).unwrap_or_default()
    )]
    /// An FMU could not complete a step.
    Discarded {
        /// Time [s].
        time: f64,
        /// The component.
        component: String,
        /// Its last successful time, if it told.
        last: Option<f64>,
    },
    #[error(
        "algebraic loop (a cycle of direct feedthrough): {0}; break it with a component that has no direct feedthrough, or run with --method gauss-seidel or --method jacobi"
    )]
    /// A cycle of direct feedthrough.
    AlgebraicLoop(String),
    #[error("writing the results: {0}")]
    /// Writing the results failed.
    Record(#[from] crate::results::ResultsError),
    #[error("interrupted at t = {time} (SIGINT or SIGTERM); the results up to there are kept")]
    /// SIGINT or SIGTERM stopped the run.
    Interrupted {
        /// The last communication point recorded.
        time: f64,
    },
    #[error("{0}")]
    /// A setting is invalid.
    Setup(String),
}

impl SimError {
    pub(crate) fn fmi(time: f64) -> impl FnOnce(FmiCallError) -> SimError {
        move |source| SimError::Fmi {
            time,
            source: Box::new(source),
        }
    }
}

/// How the connections are evaluated within a communication step (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Method {
    /// Propagate in direct-feedthrough order at each communication point, then step all.
    #[default]
    Ordered,
    /// Step the components one after the other, inputs from the FMUs already at t+h.
    GaussSeidel,
    /// Read all outputs, then set all inputs: every connection delayed one step.
    Jacobi,
}

impl Method {
    /// The CLI names: `ordered`, `gauss-seidel`, `jacobi`.
    pub fn parse(s: &str) -> Option<Method> {
        Some(match s {
            "ordered" => Method::Ordered,
            "gauss-seidel" => Method::GaussSeidel,
            "jacobi" => Method::Jacobi,
            _ => return None,
        })
    }
}

/// Settings of a run.
#[derive(Clone, Debug)]
pub struct Options {
    /// Start time [s].
    pub start: f64,
    /// Stop time [s].
    pub stop: f64,
    /// Communication step [s].
    pub step: f64,
    /// The master algorithm.
    pub method: Method,
    /// `component.variable=value` overrides, applied after the SSP's parameter bindings and
    /// checked as a binding is.
    pub overrides: Vec<(String, String, String)>,
    /// Switch logging on in every FMU (logEvents etc.).
    pub fmu_logging: bool,
    /// Apply the SSP's parameter bindings (false: the FMUs' start values, as fmpy's
    /// `simulate_ssp` and fmucontainer do; `overrides` still apply).
    pub apply_bindings: bool,
    /// Input signals (an fmpy-format input CSV) set at every communication point.
    pub inputs: Option<Arc<InputTable>>,
    /// Set (e.g. by a signal handler) to stop the run at the next communication point.
    pub interrupt: Option<Arc<AtomicBool>>,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            start: 0.0,
            stop: 1.0,
            step: 1e-3,
            method: Method::Ordered,
            overrides: Vec::new(),
            fmu_logging: false,
            apply_bindings: true,
            inputs: None,
            interrupt: None,
        }
    }
}

/// One instantiated component.
struct Comp {
    name: String,
    inst: Slave,
    /// The variables the master addresses (FMI 3.0: the instance's flat view).
    md: Arc<FmiModelDescription>,
    /// The structural parameters it was configured with (FMI 3.0), by variable name.
    structural: Vec<(String, crate::ssp::ParameterValue)>,
}

/// A co-simulation ready to run.
pub struct Simulation {
    comps: Vec<Comp>,
    /// The exchange: stages of transfers (see [`build`]).
    plan: build::Plan,
    names: Vec<String>,
    grid: TimeGrid,
    opts: Options,
    warnings: Vec<String>,
    scratch: build::Scratch,
    /// The components and connections it was built for (see [`Simulation::reset_for`]).
    structure: reuse::Structure,
}

impl Simulation {
    /// Load the FMUs of `system` (files resolved in `archive`), validate the system against
    /// their model descriptions, instantiate, and order the connections.
    pub fn new(
        archive: &SspArchive,
        system: &System,
        opts: Options,
    ) -> Result<Simulation, SimError> {
        Simulation::from_fmus(system, &load_fmus(archive, system)?, opts)
    }

    /// The names of the recorded columns (`time` first).
    pub fn column_names(&self) -> &[String] {
        &self.names
    }

    /// The FMI type of each recorded column ([`Simulation::column_names`] order): how a CSV
    /// writes it ([`crate::results::CsvWriter::create_typed`]).
    pub fn column_types(&self) -> Vec<crate::results::ColumnType> {
        use crate::results::ColumnType;
        let mut types = vec![ColumnType::Real];
        for p in &self.plan.probes {
            types.extend(std::iter::repeat_n(ColumnType::Real, p.real.len()));
            types.extend(std::iter::repeat_n(ColumnType::Integer, p.integer.len()));
            types.extend(std::iter::repeat_n(ColumnType::Boolean, p.boolean.len()));
        }
        types
    }

    /// What validation accepted with a remark (e.g. unconnected inputs), one line each.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
    }

    /// The communication points of the run.
    pub fn grid(&self) -> TimeGrid {
        self.grid
    }
}

/// Load (unpack) every FMU the system uses, once per source file.
pub fn load_fmus(archive: &SspArchive, system: &System) -> Result<HashMap<String, Fmu>, SimError> {
    let mut fmus: HashMap<String, Fmu> = HashMap::new();
    for c in &system.components {
        if !fmus.contains_key(&c.source) {
            let path = archive.file_path(&c.source)?;
            let f = Fmu::load(&path).map_err(|source| SimError::Import {
                component: c.name.clone(),
                source: Box::new(source),
            })?;
            fmus.insert(c.source.clone(), f);
        }
    }
    Ok(fmus)
}

/// An SSP opened once, its FMUs loaded once: the source of many simulations (tuning, sweeps),
/// shareable between threads.
pub struct Prepared {
    /// The opened SSP.
    pub archive: SspArchive,
    /// Its FMUs by source.
    pub fmus: HashMap<String, Fmu>,
}

impl Prepared {
    /// Open and load.
    pub fn open(path: &Path) -> Result<Prepared, SimError> {
        let archive = SspArchive::open(path)?;
        let fmus = load_fmus(&archive, archive.system())?;
        Ok(Prepared { archive, fmus })
    }

    /// The system with the parameter set `set` bound (None: the SSD's default bindings).
    pub fn system(&self, set: Option<&str>) -> Result<System, SimError> {
        Ok(match set {
            Some(s) => self.archive.system().with_parameter_set(&self.archive, s)?,
            None => self.archive.system().clone(),
        })
    }

    /// A simulation of `system`.
    pub fn simulation(&self, system: &System, opts: Options) -> Result<Simulation, SimError> {
        Simulation::from_fmus(system, &self.fmus, opts)
    }

    /// The model description of component `name`'s FMU.
    pub fn model_description(&self, name: &str) -> Option<&FmiModelDescription> {
        let c = self.archive.system().component(name)?;
        Some(self.fmus.get(&c.source)?.model_description())
    }
}

/// Open an SSP file (or bare .ssd), select a parameter set, build the simulation.
pub fn load(
    path: &Path,
    parameter_set: Option<&str>,
    opts: Options,
) -> Result<Simulation, SimError> {
    let archive = SspArchive::open(path)?;
    let system = match parameter_set {
        Some(set) => archive.system().with_parameter_set(&archive, set)?,
        None => archive.system().clone(),
    };
    Simulation::new(&archive, &system, opts)
}

/// A bare FMU as a system of one component: the component is named after the FMU's
/// modelIdentifier, the result columns carry no component prefix (as fmpy writes them).
pub fn load_fmu(path: &Path, opts: Options) -> Result<(Simulation, Fmu), SimError> {
    let fmu = Fmu::load(path).map_err(|source| SimError::Import {
        component: path.display().to_string(),
        source: Box::new(source),
    })?;
    let name = fmu.model_identifier().to_string();
    let mut system = System::new(name.clone());
    system
        .components
        .push(crate::ssp::Component::fmu(name.clone(), "fmu"));
    let fmus = HashMap::from([("fmu".to_string(), fmu.clone())]);
    let mut sim = Simulation::from_fmus(&system, &fmus, opts)?;
    sim.unprefix_columns();
    Ok((sim, fmu))
}
