//! The errors of reading, writing and validating SSP systems ([`SspError`]).

use std::path::PathBuf;

/// Errors of reading, writing and validating SSP systems.
#[derive(Debug, thiserror::Error)]
pub enum SspError {
    /// A file or directory cannot be read or written.
    #[error("{}: {source}", path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// The `.ssp` file is not a valid zip archive, or an entry cannot be read from it.
    #[error("{}: not a valid SSP (zip) archive: {message}", path.display())]
    Zip {
        /// The `.ssp` file.
        path: PathBuf,
        /// The zip error.
        message: String,
    },
    /// An SSD or SSV document is not well-formed XML or does not match SSP 1.0.
    #[error("{what}: XML could not be parsed: {message}")]
    Parse {
        /// The document (file or archive entry).
        what: String,
        /// What is wrong.
        message: String,
    },
    /// An SSD or SSV document could not be written.
    #[error("{what}: could not be written: {message}")]
    Write {
        /// The document.
        what: String,
        /// Why it failed.
        message: String,
    },
    /// A file referenced by the system is not in the archive / next to the SSD.
    #[error("{0}")]
    NotFound(String),
    /// A valid SSP feature this implementation does not execute.
    #[error("unsupported SSP feature: {0}")]
    Unsupported(String),
    /// The archive has no `resources/<name>.ssv` for the requested parameter set.
    #[error("unknown parameter set '{name}' (available: {})", if available.is_empty() { "none".to_string() } else { available.join(", ") })]
    UnknownParameterSet {
        /// The requested name.
        name: String,
        /// The parameter sets the archive has (the stems of its `resources/*.ssv`).
        available: Vec<String>,
    },
    /// Every problem found by [`validate`](super::validate) (or by
    /// [`write_ssp`](super::write_ssp)'s checks), one per line.
    #[error("system '{system}' is invalid ({} problem{}):\n  - {}", problems.len(), if problems.len() == 1 { "" } else { "s" }, problems.join("\n  - "))]
    Invalid {
        /// The system's name.
        system: String,
        /// The problems, one sentence each.
        problems: Vec<String>,
    },
}
