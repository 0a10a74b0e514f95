//! PrrPlant (the P-R-R manipulator) as an FMI 3.0 Co-Simulation FMU: n = 3 fixed, the joint families as arrays (`target/fmu/3.0/PrrPlant.fmu`): the FMI 2.0 FMU's model and table, with every family over
//! the joints one array variable (`<Dimension start="3"/>`) and no structural parameter.
#![allow(non_snake_case)]

use fmi3::{Axes, Engine, Fmu3, engine_of, log::Logger};
use fmu_core::{Model, ModelInfo, Row};

/// The FMI 3.0 PrrPlant FMU.
pub struct PrrPlant3;

impl Fmu3 for PrrPlant3 {
    const MODEL_IDENTIFIER: &'static str = "PrrPlant";
    const ROWS: &'static [Row] = PrrPlant::ROWS;
    const AXES: Axes = Axes::Fixed(3);

    fn info(_n: usize) -> ModelInfo {
        PrrPlant::PrrPlant::info()
    }

    fn engine(
        _n: usize,
        logger: Logger,
        info: ModelInfo,
        token: String,
        res: Option<std::path::PathBuf>,
    ) -> Box<dyn Engine> {
        engine_of::<PrrPlant::PrrPlant>(logger, "PrrPlant", info, token, res)
    }
}

fmi3::export_fmu3!(crate::PrrPlant3);
