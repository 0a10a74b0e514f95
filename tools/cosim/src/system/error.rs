//! The errors of building or running a co-simulation ([`SimError`]).

use crate::import::{FmiCallError, ImportError};
use crate::ssp::SspError;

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
