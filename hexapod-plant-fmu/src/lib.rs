//! HexapodPlant: the 6-UPS Stewart-Gough platform of `hexapod` as an FMI 2.0 and FMI 3.0
//! FMU (Co-Simulation and Model Exchange). The table maps `hexapod`'s flat parameter table
//! (`hexapod::ParamTable`: one source of names, units, defaults and ranges) onto value
//! references; the equations are `hexapod::Plant`'s.
//!
//! Bad input and what the FMU answers (besides the engine's guards):
//! - a parameter outside its range (declared min/max) is an Error at the setter;
//! - a step longer than `hexapod::MAX_SUBSTEPS` substeps of `h_int` is an Error naming the
//!   limit, refused before anything changes;
//! - a pose outside the workspace (stroke, tilt, yaw) or near a singularity (condition
//!   number) during a step is Discard naming the cause; the plant goes back to the start of
//!   the step (outputs, state, last successful time), and the message says so;
//! - a deserialized state that is not finite, belongs to another time, or whose measurements
//!   are not the encoder reading of its pose is rejected.
#![deny(missing_docs)]
#![allow(non_snake_case)]

pub mod me;
mod me_state;
pub mod model;

pub use model::*;

/// The FMI 3.0 FMU (`target/fmu/3.0/HexapodPlant.fmu`): the FMI 2.0 FMU's model and table,
/// with every family over the legs one array variable (`<Dimension start="6"/>`).
pub mod fmu3 {
    fmi3::fixed_fmu3!(
        /// The FMI 3.0 HexapodPlant FMU.
        HexapodPlant3,
        crate::model::HexapodPlant,
        "HexapodPlant",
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
    fmi2::export_fmu!(crate::model::HexapodPlant, exported_if(feature = "fmi2"));
    fmi2::export_fmu_me!(crate::model::HexapodPlant, exported_if(feature = "fmi2"));
    fmi3::export_fmu3!(crate::fmu3::HexapodPlant3, exported_if(feature = "fmi3"));
}
pub use fmi_api::*;
