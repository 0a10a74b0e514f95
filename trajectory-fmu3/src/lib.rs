//! PrrTrajectory (the triangle as P-R-R joint references) as an FMI 3.0 Co-Simulation FMU: n = 3 fixed, the joint families as arrays (`target/fmu/3.0/PrrTrajectory.fmu`): the FMI 2.0 FMU's model and table, with every family over
//! the joints one array variable (`<Dimension start="3"/>`) and no structural parameter.
#![allow(non_snake_case)]

use fmi3::{Axes, Engine, Fmu3, engine_of, log::Logger};
use fmu_core::{Model, ModelInfo, Row};

/// The FMI 3.0 PrrTrajectory FMU.
pub struct PrrTrajectory3;

impl Fmu3 for PrrTrajectory3 {
    const MODEL_IDENTIFIER: &'static str = "PrrTrajectory";
    const ROWS: &'static [Row] = PrrTrajectory::ROWS;
    const AXES: Axes = Axes::Fixed(3);

    fn info(_n: usize) -> ModelInfo {
        PrrTrajectory::PrrTrajectory::info()
    }

    fn engine(
        _n: usize,
        logger: Logger,
        info: ModelInfo,
        token: String,
        res: Option<std::path::PathBuf>,
    ) -> Box<dyn Engine> {
        engine_of::<PrrTrajectory::PrrTrajectory>(logger, "PrrTrajectory", info, token, res)
    }
}

fmi3::export_fmu3!(crate::PrrTrajectory3);
