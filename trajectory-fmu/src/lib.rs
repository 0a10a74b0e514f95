//! PrrTrajectory: the paper's closed triangle (section 4) as joint references of the P-R-R
//! manipulator, from `prr::Trajectory` (analytic IK, J and J'X', no finite differences).
//! The geometry parameters have the plant's names, defaults and ranges (one source: `prr`).
//!
//! Bad input: a parameter outside its range is fmi2Error at fmi2SetReal; a trajectory that
//! leaves the workspace is fmi2Error at initialization (or at the read of its outputs) naming
//! the time and the pose; there are no inputs and no internal states, so a deserialized state
//! with model numbers is rejected.
#![deny(missing_docs)]
#![allow(non_snake_case)]

pub mod model;

pub use model::*;

/// The FMI 3.0 FMU (`target/fmu/3.0/PrrTrajectory.fmu`): the FMI 2.0 FMU's model and table, with every
/// family over the joints one array variable (`<Dimension start="3"/>`) and no structural
/// parameter.
pub mod fmu3 {
    fmi3::fixed_fmu3!(
        /// The FMI 3.0 PrrTrajectory FMU.
        PrrTrajectory3,
        crate::model::PrrTrajectory,
        "PrrTrajectory",
        crate::model::ROWS,
        3
    );
}

// The C functions of both FMI versions (the tests call them in-process): the fmi2 ones are the
// binary's symbols with the feature `fmi2`, the fmi3 ones with `fmi3` (none by default);
// `cargo xtask fmu` builds each on its own. They are the standard's (fmi2Functions.h,
// fmi3Functions.h) and carry no docs of their own: `missing_docs` is allowed for them alone.
#[allow(missing_docs)]
mod fmi_api {
    fmi2::export_fmu!(crate::model::PrrTrajectory, exported_if(feature = "fmi2"));
    fmi2::export_fmu_me!(crate::model::PrrTrajectory, exported_if(feature = "fmi2"));
    fmi3::export_fmu3!(crate::fmu3::PrrTrajectory3, exported_if(feature = "fmi3"));
}
pub use fmi_api::*;
