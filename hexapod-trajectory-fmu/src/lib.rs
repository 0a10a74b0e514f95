//! HexapodTrajectory: `hexapod::HexapodTrajectory` (a circle with heave, tilt and yaw of the
//! Stewart-Gough platform) as the six leg references `q_ref = l(X)`, `v_ref = J t`,
//! `a_ref = l''` (analytic, no finite differences), FMI 2.0 and FMI 3.0, Co-Simulation and
//! Model Exchange. The geometry and start pose have the plant's names, defaults and ranges
//! (one source: `hexapod`'s parameter tables).
//!
//! Bad input: a parameter outside its range is an Error at the setter; a path that leaves
//! the workspace is an Error at initialization (or at the read of its outputs) naming the
//! time, the cause and the pose; there are no inputs and no internal states, so a
//! deserialized state with model numbers is rejected.
#![deny(missing_docs)]
#![allow(non_snake_case)]

pub mod model;

pub use model::*;

/// The FMI 3.0 FMU (`target/fmu/3.0/HexapodTrajectory.fmu`): the FMI 2.0 FMU's model and
/// table, with every family over the legs one array variable (`<Dimension start="6"/>`).
pub mod fmu3 {
    fmi3::fixed_fmu3!(
        /// The FMI 3.0 HexapodTrajectory FMU.
        HexapodTrajectory3,
        crate::model::HexapodTrajectory,
        "HexapodTrajectory",
        crate::model::ROWS,
        hexapod::LEGS
    );
}

// The C functions of both FMI versions (the tests call them in-process): the fmi2 ones are the
// binary's symbols with the feature `fmi2`, the fmi3 ones with `fmi3` (none by default);
// `cargo xtask fmu` builds each on its own. They are the standard's (fmi2Functions.h,
// fmi3Functions.h) and carry no docs of their own: `missing_docs` is allowed for them alone.
#[allow(missing_docs)]
mod fmi_api {
    fmi2::export_fmu!(
        crate::model::HexapodTrajectory,
        exported_if(feature = "fmi2")
    );
    fmi2::export_fmu_me!(
        crate::model::HexapodTrajectory,
        exported_if(feature = "fmi2")
    );
    fmi3::export_fmu3!(
        crate::fmu3::HexapodTrajectory3,
        exported_if(feature = "fmi3")
    );
}
pub use fmi_api::*;
