//! [`Slave`]: an instance of an FMI 2.0 or an FMI 3.0 Co-Simulation FMU behind one interface,
//! the calls the master makes. FMI 3.0 variables are addressed through the instance's scalar
//! view (flat value references, see [`super::Layout`]), so the master treats both alike.

use fmi2::schema::FmiModelDescription;

use super::error::{FmiCallError, ImportError};
use super::fmu::Fmu;
use super::instance::{Instance, StepOutcome};
use super::instance3::{Instance3, Scalar};
use super::layout::Layout;

/// An instance of either FMI version.
#[derive(Debug)]
pub enum Slave {
    /// FMI 2.0.
    V2(Instance),
    /// FMI 3.0 (boxed: the 2.0 variant stays small).
    V3(Box<Instance3>),
}

macro_rules! both {
    ($self:ident, $i:ident => $e:expr) => {
        match $self {
            Slave::V2($i) => $e,
            Slave::V3($i) => $e,
        }
    };
}

impl Slave {
    /// Instantiate `fmu` as a Co-Simulation instance of its FMI version.
    pub fn instantiate(fmu: &Fmu, name: &str, logging_on: bool) -> Result<Slave, ImportError> {
        Ok(match fmu.fmi_version() {
            "3.0" => Slave::V3(Box::new(Instance3::instantiate(fmu, name, logging_on)?)),
            _ => Slave::V2(Instance::instantiate(fmu, name, logging_on)?),
        })
    }

    /// The instance name.
    pub fn name(&self) -> &str {
        both!(self, i => i.name())
    }

    /// The FMU this is an instance of.
    pub fn fmu(&self) -> &Fmu {
        both!(self, i => i.fmu())
    }

    /// Set structural parameters (FMI 3.0 value reference, value) in configuration mode; an
    /// FMI 2.0 FMU has none (a non-empty list is an error).
    pub fn configure(&mut self, values: &[(u32, Scalar)]) -> Result<(), FmiCallError> {
        match self {
            Slave::V3(i) => i.configure(values),
            Slave::V2(_) if values.is_empty() => Ok(()),
            Slave::V2(i) => Err(FmiCallError {
                function: "configure",
                status: fmi_sys::fmi2::fmi2Status::fmi2Error,
                instance: i.name().to_string(),
                model: i.fmu().model_identifier().to_string(),
                detail: Some("FMI 2.0 FMUs have no structural parameters".into()),
                messages: Vec::new(),
            }),
        }
    }

    /// The scalar view of an FMI 3.0 instance (None for FMI 2.0).
    pub fn layout(&self) -> Option<&Layout> {
        match self {
            Slave::V3(i) => Some(i.layout()),
            Slave::V2(_) => None,
        }
    }

    /// The variables the master addresses: the FMU's for FMI 2.0, the instance's flat view
    /// (arrays at their configured sizes) for FMI 3.0.
    pub fn description(&self) -> &FmiModelDescription {
        match self {
            Slave::V2(i) => i.fmu().model_description(),
            Slave::V3(i) => i.description(),
        }
    }

    /// fmi2SetupExperiment(start, stop); FMI 3.0 passes them to fmi3EnterInitializationMode.
    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), FmiCallError> {
        match self {
            Slave::V2(i) => i.setup_experiment(start, stop),
            Slave::V3(i) => {
                i.setup_experiment(start, stop);
                Ok(())
            }
        }
    }

    /// fmi2/fmi3EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Result<(), FmiCallError> {
        both!(self, i => i.enter_initialization_mode())
    }

    /// fmi2/fmi3ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> Result<(), FmiCallError> {
        both!(self, i => i.exit_initialization_mode())
    }

    /// fmi2/fmi3Terminate.
    pub fn terminate(&mut self) -> Result<(), FmiCallError> {
        both!(self, i => i.terminate())
    }

    /// fmi2Reset; fmi3Reset and the same structural parameters again.
    pub fn reset(&mut self) -> Result<(), FmiCallError> {
        both!(self, i => i.reset())
    }

    /// fmi2/fmi3DoStep(t, h); see [`Instance::do_step`] and [`Instance3::do_step`].
    #[inline]
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, FmiCallError> {
        both!(self, i => i.do_step(t, h))
    }

    /// Real (Float64/Float32) values.
    #[inline]
    pub fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), FmiCallError> {
        both!(self, i => i.get_real(vrs, values))
    }

    /// Set Real (Float64/Float32) values.
    #[inline]
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), FmiCallError> {
        both!(self, i => i.set_real(vrs, values))
    }

    /// Integer (and Enumeration; FMI 3.0: every integer type) values.
    #[inline]
    pub fn get_integer(&mut self, vrs: &[u32], values: &mut [i32]) -> Result<(), FmiCallError> {
        both!(self, i => i.get_integer(vrs, values))
    }

    /// Set Integer (and Enumeration; FMI 3.0: every integer type) values.
    #[inline]
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), FmiCallError> {
        both!(self, i => i.set_integer(vrs, values))
    }

    /// Boolean values.
    #[inline]
    pub fn get_boolean(&mut self, vrs: &[u32], values: &mut [bool]) -> Result<(), FmiCallError> {
        both!(self, i => i.get_boolean(vrs, values))
    }

    /// Set Boolean values.
    #[inline]
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), FmiCallError> {
        both!(self, i => i.set_boolean(vrs, values))
    }

    /// Set String values (FMI 3.0: refused, see [`Instance3::set_string`]).
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), FmiCallError> {
        both!(self, i => i.set_string(vrs, values))
    }
}
