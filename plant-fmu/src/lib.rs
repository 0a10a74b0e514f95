//! PrrPlant: the P-R-R manipulator of `prr` as an FMI 2.0 Co-Simulation FMU. The table maps
//! `prr`'s flat parameter list (one source of names, units, defaults and ranges) onto value
//! references; the equations are `prr::Plant`'s.
//!
//! Bad input and what the FMU answers (besides the layer's guards, see `fmu_core::instance`):
//! - a parameter outside its range (declared min/max) is fmi2Error at fmi2SetReal/Integer;
//! - a step longer than `prr::MAX_SUBSTEPS` substeps of `h_int` is fmi2Error naming the
//!   limit, refused before anything changes (the work of one fmi2DoStep is bounded);
//! - an unreachable or near-singular pose during a step is fmi2Discard; the plant goes back
//!   to the start of the step (outputs, states, fmi2LastSuccessfulTime), and the message says
//!   so;
//! - a deserialized state whose plant states are not finite, belong to another time, or are
//!   not what the plant would have measured (encoder reading of the pose) is rejected.
#![deny(missing_docs)]
#![allow(non_snake_case)]

pub mod me;
mod me_state;
pub mod model;

pub use model::*;

/// The FMI 3.0 FMU (`target/fmu/3.0/PrrPlant.fmu`): the FMI 2.0 FMU's model and table, with every
/// family over the joints one array variable (`<Dimension start="3"/>`) and no structural
/// parameter.
pub mod fmu3 {
    fmi3::fixed_fmu3!(
        /// The FMI 3.0 PrrPlant FMU.
        PrrPlant3,
        crate::model::PrrPlant,
        "PrrPlant",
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
    fmi2::export_fmu!(crate::model::PrrPlant, exported_if(feature = "fmi2"));
    fmi2::export_fmu_me!(crate::model::PrrPlant, exported_if(feature = "fmi2"));
    fmi3::export_fmu3!(crate::fmu3::PrrPlant3, exported_if(feature = "fmi3"));
}
pub use fmi_api::*;
