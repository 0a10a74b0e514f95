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
use fmu_core::{Model, ModelInfo, Row};
use sync_control::SyncControllerN;
use sync_control::model::{MAX_JOINTS, ROWS};

// The dispatch below lists every n of the controller.
const _: () = assert!(MAX_JOINTS == 16);

/// `$body` with `M` = `SyncControllerN<n>` for the runtime `n` in 2..=16 (monomorphized).
macro_rules! dispatch {
    ($n:expr, |$m:ident| $body:expr) => {
        dispatch!(@ $n, $m, $body, 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16)
    };
    (@ $n:expr, $m:ident, $body:expr, $($k:literal)*) => {
        match $n {
            $($k => {
                type $m = SyncControllerN<$k>;
                $body
            })*
            _ => unreachable!("n is checked against [2, 16] when it is set"),
        }
    };
}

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
        max: MAX_JOINTS,
    };

    /// The table of `SyncControllerN<n>` (with its exact dependencies), the FMI 2.0 FMU's.
    fn info(n: usize) -> ModelInfo {
        let mut info = dispatch!(n, |M| M::info());
        info.model_name = ID;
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
        dispatch!(n, |M| engine_of::<M>(logger, ID, info, token, res))
    }
}

fmi3::export_fmu3!(crate::SyncController3);
