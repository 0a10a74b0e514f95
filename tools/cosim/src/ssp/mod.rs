//! SSP 1.0 systems: read and write `SystemStructure.ssd` and `.ssv` parameter sets, open `.ssp`
//! archives (or a bare `.ssd` next to its resources), switch parameter sets, and validate a
//! system against the FMUs' model descriptions.
//!
//! # Scope
//! One flat `ssd:System` of FMU components (`application/x-fmu-sharedlibrary`), its connectors,
//! connections (optionally with a `LinearTransformation`) and parameter bindings (an `.ssv`
//! source or inline `ssd:ParameterValues`), and `ssd:DefaultExperiment`. Annotations, geometry,
//! units, enumerations and unknown attributes are ignored when reading. What the master cannot
//! execute (sub-systems, signal dictionaries, parameter mappings, `sourceBase="component"`,
//! mapping transformations, binary parameters) is rejected with [`SspError::Unsupported`] rather
//! than dropped.
//!
//! The writer emits the `ssd:`/`ssc:`/`ssv:` prefixes, `version="1.0"` and the element order of
//! the SSP 1.0 XSDs, so fmpy's `read_ssd` (which validates against those XSDs) and
//! fmu-manipulation-toolbox's `fmucontainer` read the files. Connections are written with
//! start = source (output or system input) and end = sink (input or system output), which is
//! how fmucontainer interprets them.
//!
//! # Parameter sets (the controller variants)
//! SSP 1.0 has no named variants of a system, so a variant is a parameter set:
//! - each set is a file `resources/<set>.ssv` whose `ssv:ParameterSet/@name` is `<set>`
//!   ([`write_ssp`] writes them there);
//! - the SSD binds ONE of them by default (e.g. `ParameterBinding source="resources/synchronous.ssv"`
//!   on the controller component), so any SSP tool sees a complete, runnable system;
//! - [`SspArchive::parameter_sets`] lists the sets (the stems of all `resources/*.ssv`), and
//!   [`System::with_parameter_set`] returns the system with the default set replaced: every
//!   binding whose source is one of the archive's sets *and* whose current set shares at least
//!   one parameter name with the requested set gets the requested set as its source (if no set
//!   shares a name but exactly one binding binds a set, that one is swapped). So a plant set
//!   (`resources/plant.ssv`, different names) is not touched when switching controllers.
//!
//! Note that fmpy's `simulate_ssp` reads the bindings but does not apply them (it applies only
//! its `parameter_set` argument); the master applies them with
//! [`System::effective_parameters`] (component bindings in order, then system bindings, which
//! take precedence, as the standard specifies).

mod archive;
mod error;
mod model;
mod validate;
mod wellformed;
mod xml;

pub use archive::{SSD_FILE_NAME, SspArchive, write_ssp};
pub use error::SspError;
pub use model::*;
pub use validate::{Warnings, check_binding, resolve_enumeration, validate};
pub use xml::{NS_SSC, NS_SSD, NS_SSV, SSP_VERSION};

impl System {
    /// Parse a `SystemStructure.ssd` document. Bindings with a `source` keep `values: None`
    /// (use [`SspArchive::open`] to load them).
    pub fn from_ssd_xml(xml: &str) -> Result<System, SspError> {
        xml::parse_ssd(xml, "SystemStructure.ssd")
    }

    /// Write as a `SystemStructure.ssd` document (SSP 1.0).
    pub fn to_ssd_xml(&self) -> Result<String, SspError> {
        xml::write_ssd(self)
    }
}

impl ParameterSet {
    /// Parse an `.ssv` document.
    pub fn from_ssv_xml(xml: &str) -> Result<ParameterSet, SspError> {
        xml::parse_ssv(xml, "parameter set (.ssv)")
    }

    /// Write as a standalone `.ssv` document (SSP 1.0).
    pub fn to_ssv_xml(&self) -> Result<String, SspError> {
        xml::write_ssv(self)
    }
}
