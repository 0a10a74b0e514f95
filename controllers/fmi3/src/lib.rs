//! SyncController as an FMI 3.0 Co-Simulation FMU (`target/fmu/3.0/SyncController.fmu`): one
//! binary for any number of actuators. The structural parameter `n` (value reference 0,
//! UInt64, 2..16, start 3) is set in configuration mode; every family of the table (`q_ref`,
//! `q`, `tau`, `eps`, `e`, the per-joint gains) is one array variable of `n` elements
//! (`<Dimension valueReference="0"/>`), the scalars keep their FMI 2.0 names.
//!
//! The engine for `n` is the FMI 2.0 FMUs' `SyncControllerN<N>`, monomorphized for each
//! N = 2..=16 and chosen when configuration mode ends ([`SyncController3::engine`]): the
//! FMI 3.0 controller runs exactly the arithmetic of the FMI 2.0 one for the same n.
#![allow(non_snake_case)]

use fmi3::{Axes, Engine, Fmu3, engine_of, log::Logger};
use fmu_core::{Model, ModelInfo, Row, table};
use sync_control::model::ROWS;
use sync_control::{SyncController, SyncControllerN};

/// The FMI 3.0 SyncController FMU.
pub struct SyncController3;

/// The modelIdentifier (the FMI 2.0 n = 3 FMU's).
pub const ID: &str = "SyncController";

impl Fmu3 for SyncController3 {
    const MODEL_IDENTIFIER: &'static str = ID;
    const ROWS: &'static [Row] = ROWS;
    const AXES: Axes = Axes::Structural {
        start: 3,
        min: 2,
        max: 16,
    };

    /// The FMI 2.0 n = 3 table (with its exact dependencies) for n = 3, the rows' flat
    /// variables for any other n (dependencies undeclared: every output may depend on every
    /// input, which is true of tau).
    fn info(n: usize) -> ModelInfo {
        let mut info = SyncController::info();
        if n != 3 {
            info.variables = table::variables(ROWS, n);
        }
        info.description = "Synchronized (cross-coupled) control of an n-actuator parallel manipulator or dual-drive gantry (Sun, Ren, Mills et al., IJRR 2006, eq. 6-12), n = 2..16 set in configuration mode, with PID and adaptive (Slotine-Li) laws for comparison";
        info
    }

    fn engine(
        n: usize,
        logger: Logger,
        info: ModelInfo,
        token: String,
        res: Option<std::path::PathBuf>,
    ) -> Box<dyn Engine> {
        macro_rules! dispatch {
            ($($k:literal)*) => {
                match n {
                    $($k => engine_of::<SyncControllerN<$k>>(logger, ID, info, token, res),)*
                    _ => unreachable!("n is checked against [2, 16] when it is set"),
                }
            };
        }
        dispatch!(2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
    }
}

fmi3::export_fmu3!(crate::SyncController3);
