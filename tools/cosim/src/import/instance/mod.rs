//! The master's instance interface: [`FmiInstance`], the calls the master makes on an FMU
//! instance whatever its FMI version, and [`Slave`], the instance the master holds (a boxed
//! [`FmiInstance`]). Two adapters implement it: [`fmi2`] (FMI 2.0, one fmi2 call per master
//! call) and [`fmi3`] (FMI 3.0: the master's flat value references are mapped onto the
//! FMU's typed scalars and arrays through its [`FlatView`]). What both adapters share lives
//! in [`common`], below them: the instance name check, the error of a refused call and of a failed call (with the
//! FMU's log messages of that call), and the argument checks.
//!
//! Hot path: a master call is one indirect call into the adapter; no call allocates unless it
//! returns an error.

mod common;
pub mod flat_view;
pub mod fmi2;
pub mod fmi3;

use std::ops::{Deref, DerefMut};

use super::error::ImportError;
use super::fmu::Fmu;
pub use common::{FmiInstance, Scalar, StepOutcome};

/// An instance of either FMI version: what the master holds. Derefs to [`FmiInstance`].
#[derive(Debug)]
pub struct Slave(Box<dyn FmiInstance>);

impl Slave {
    /// Instantiate `fmu` as a Co-Simulation instance of its FMI version.
    pub fn instantiate(fmu: &Fmu, name: &str, logging_on: bool) -> Result<Slave, ImportError> {
        Ok(Slave(match fmu.fmi_version() {
            "3.0" => Box::new(fmi3::Fmi3Slave::instantiate(fmu, name, logging_on)?),
            _ => Box::new(fmi2::Fmi2Slave::instantiate(fmu, name, logging_on)?),
        }))
    }
}

impl Deref for Slave {
    type Target = dyn FmiInstance;

    #[inline]
    fn deref(&self) -> &Self::Target {
        &*self.0
    }
}

impl DerefMut for Slave {
    #[inline]
    fn deref_mut(&mut self) -> &mut Self::Target {
        &mut *self.0
    }
}
