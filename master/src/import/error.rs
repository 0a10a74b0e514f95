//! Errors of loading an FMU ([`ImportError`]) and of calling one ([`FmiCallError`]).

use std::fmt;
use std::path::PathBuf;

use fmi2::types::fmi2Status;

use super::logger::LogMessage;

/// Loading or instantiating an FMU failed. Each message says what, where and what to do.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    #[error("cannot open the FMU file {path}: {source}")]
    Open {
        path: PathBuf,
        source: std::io::Error,
    },

    #[error(
        "{path} is not a valid FMU: it is not a readable zip archive ({source}); check that the file is a complete .fmu and not truncated or another format"
    )]
    NotAZip {
        path: PathBuf,
        source: zip::result::ZipError,
    },

    #[error(
        "cannot create a temporary directory to unpack {path}: {source}; check that $TMPDIR is writable"
    )]
    TempDir {
        path: PathBuf,
        source: std::io::Error,
    },

    #[error("cannot unpack {path} into {dir}: {source}")]
    Unpack {
        path: PathBuf,
        dir: PathBuf,
        source: zip::result::ZipError,
    },

    #[error(
        "{path} has no modelDescription.xml at the root of the archive; an FMU must contain one (was the FMU zipped with an extra top-level folder?)"
    )]
    MissingModelDescription { path: PathBuf },

    #[error("cannot read modelDescription.xml of {path}: {source}")]
    ReadModelDescription {
        path: PathBuf,
        source: std::io::Error,
    },

    #[error("invalid modelDescription.xml in {path}: {source}")]
    ModelDescription {
        path: PathBuf,
        source: fmi2::schema::SchemaError,
    },

    #[error(
        "{path} is an FMI {version} FMU; only FMI 2.0 Co-Simulation FMUs can be imported (export it as FMI 2.0)"
    )]
    FmiVersion { path: PathBuf, version: String },

    #[error(
        "{path} (model '{model}') has no <CoSimulation> element in modelDescription.xml; only Co-Simulation FMUs can be imported (export it as Co-Simulation, not Model Exchange only)"
    )]
    NotCoSimulation { path: PathBuf, model: String },

    #[error(
        "{path} has no binary {expected} for this platform ({platform}); the archive has {found}. Export the FMU for {platform}"
    )]
    MissingBinary {
        path: PathBuf,
        expected: String,
        platform: &'static str,
        found: String,
    },

    #[error(
        "{fmu}: cannot load its binary {so}: {source}; check that it was built for this platform and that its dependencies are installed (ldd)"
    )]
    LoadLibrary {
        fmu: PathBuf,
        so: PathBuf,
        source: libloading::Error,
    },

    #[error(
        "{fmu}: its binary {so} does not export the FMI 2.0 function {symbol} ({source}); every Co-Simulation function must be exported: rebuild the FMU"
    )]
    MissingSymbol {
        symbol: &'static str,
        fmu: PathBuf,
        so: PathBuf,
        source: libloading::Error,
    },

    #[error(
        "{fmu}: its binary {so} reports {function}() = \"{found}\", expected \"{expected}\"; it was not built against the standard FMI 2.0 headers"
    )]
    Platform {
        fmu: PathBuf,
        so: PathBuf,
        function: &'static str,
        found: String,
        expected: &'static str,
    },

    #[error(
        "cannot copy the FMU binary {from} to {to} (canBeInstantiatedOnlyOncePerProcess=\"true\" needs a private copy per instance): {source}"
    )]
    CopyLibrary {
        from: PathBuf,
        to: PathBuf,
        source: std::io::Error,
    },

    #[error("invalid instance name {name:?}: it must be non-empty and contain no NUL byte")]
    InvalidInstanceName { name: String },

    #[error("fmi2Instantiate of model '{model}' as instance '{instance}' failed (returned NULL){}", messages_suffix(.messages))]
    Instantiate {
        model: String,
        instance: String,
        messages: Vec<LogMessage>,
    },
}

/// An FMI function returned fmi2Error, fmi2Fatal (or Discard/Pending where that is not an
/// outcome), or the master refused to make the call. Carries the FMU's own log messages.
#[derive(Debug, Clone)]
pub struct FmiCallError {
    /// The FMI function, e.g. `fmi2DoStep`.
    pub function: &'static str,
    /// The status the function returned (fmi2Error for a call the master refused).
    pub status: fmi2Status,
    /// The instance name given to fmi2Instantiate.
    pub instance: String,
    /// The modelIdentifier of the FMU.
    pub model: String,
    /// The master's own explanation, when it has one (e.g. a call it refused to make).
    pub detail: Option<String>,
    /// What the FMU logged during the call (or, if nothing, its last messages).
    pub messages: Vec<LogMessage>,
}

impl std::error::Error for FmiCallError {}

impl fmt::Display for FmiCallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} of FMU instance '{}' ({}) ",
            self.function, self.instance, self.model
        )?;
        match &self.detail {
            Some(d) if self.messages.is_empty() => write!(f, "failed: {d}")?,
            Some(d) => write!(f, "failed: {d}{}", messages_suffix(&self.messages))?,
            None => write!(
                f,
                "returned {:?}{}",
                self.status,
                messages_suffix(&self.messages)
            )?,
        }
        Ok(())
    }
}

impl FmiCallError {
    /// Whether a message of the FMU contains `needle`.
    pub fn fmu_said(&self, needle: &str) -> bool {
        self.messages.iter().any(|m| m.message.contains(needle))
    }
}

fn messages_suffix(messages: &[LogMessage]) -> String {
    if messages.is_empty() {
        "; the FMU logged no message (instantiate with logging_on = true, or see its documentation)"
            .to_string()
    } else {
        let list: Vec<String> = messages.iter().map(|m| m.to_string()).collect();
        format!("; the FMU said: {}", list.join(" | "))
    }
}
