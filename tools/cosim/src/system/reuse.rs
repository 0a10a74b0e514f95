//! Instances reused across runs: [`Simulation::reset_for`] resets every FMU (fmi2Reset: back
//! to *instantiated* with its start values, as after fmi2Instantiate) and sets the parameters
//! of another binding of the same system, without loading, instantiating, validating and
//! ordering again. Sweeps and tuning run many variants of one system this way.

use super::simulation::Structure;
use super::{SimError, Simulation};
use crate::ssp::System;

impl Simulation {
    /// Prepare another run of this simulation with the parameter bindings of `system` (the
    /// same components and connections, e.g. another parameter set) and `overrides`
    /// (`component`, `variable`, value text) instead of the previous ones: the same start
    /// values and parameters as a newly built simulation, so the same results. Call it after
    /// a run that ended (completed or an FMU ended it); after an error build anew.
    pub fn reset_for(
        &mut self,
        system: &System,
        overrides: Vec<(String, String, String)>,
    ) -> Result<(), SimError> {
        if Structure::of(system) != self.structure {
            return Err(SimError::Setup(format!(
                "system '{}' has other components or connections than the simulation it should reuse; build a new simulation",
                system.name
            )));
        }
        let mut opts = self.opts.clone();
        opts.overrides = overrides;
        for c in &self.comps {
            let now = super::values::structural_values(system, &c.name, c.inst.fmu(), &opts)?;
            if now != c.structural {
                return Err(SimError::Setup(format!(
                    "component '{}': the structural parameters change ({:?} instead of {:?}); they are set when an FMI 3.0 instance is configured: build a new simulation",
                    c.name, now, c.structural
                )));
            }
        }
        let t0 = self.grid.start;
        for c in &mut self.comps {
            c.inst.reset().map_err(SimError::fmi(t0))?;
        }
        self.opts = opts;
        self.apply_parameters(system)
    }
}
