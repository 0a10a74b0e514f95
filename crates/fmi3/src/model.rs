//! What a model crate implements: [`Fmu3`], with its number of axes ([`Axes`]).

use fmu_core::{ModelExchange, ModelInfo, Row};

use crate::engine::DynEngine;
use crate::log;

/// An FMI 3.0 Co-Simulation FMU: a table and an engine per number of axes.
pub trait Fmu3: 'static {
    /// The modelIdentifier (the FMI 2.0 one: `target/fmu/3.0/<id>.fmu`).
    const MODEL_IDENTIFIER: &'static str;
    /// The table rows; the FMI 3.0 variables in order (value references 1, 2, ..).
    const ROWS: &'static [Row];
    /// Fixed axes or the structural parameter `n`.
    const AXES: Axes;
    /// The model's flat table and facts for `n` axes (FMI 2.0 numbering).
    fn info(n: usize) -> ModelInfo;
    /// The engine for `n` axes with the table `info` (see [`engine_of`](crate::engine_of)).
    fn engine(
        n: usize,
        logger: log::Logger,
        info: ModelInfo,
        token: String,
        resource_dir: Option<std::path::PathBuf>,
    ) -> DynEngine;
    /// The Model Exchange interface for `n` axes (the model's [`fmu_core::Model::model_exchange`]),
    /// or None: Co-Simulation only (fmi3InstantiateModelExchange returns NULL).
    fn model_exchange(_n: usize) -> Option<ModelExchange> {
        None
    }
}

/// The number of axes of an FMU: fixed, or the structural parameter `n`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Axes {
    /// Fixed (arrays `<Dimension start="n"/>`, no structural parameter).
    Fixed(usize),
    /// The structural parameter `n` at VR 0 (UInt64, fixed), with start and [min, max].
    Structural {
        /// The start value.
        start: usize,
        /// The smallest allowed value.
        min: usize,
        /// The largest allowed value.
        max: usize,
    },
}

impl Axes {
    /// The number of axes after instantiation.
    pub const fn start(self) -> usize {
        match self {
            Axes::Fixed(n) => n,
            Axes::Structural { start, .. } => start,
        }
    }
    /// True for a structural parameter.
    pub const fn is_structural(self) -> bool {
        matches!(self, Axes::Structural { .. })
    }
    /// The allowed range of `n`.
    pub const fn range(self) -> (usize, usize) {
        match self {
            Axes::Fixed(n) => (n, n),
            Axes::Structural { min, max, .. } => (min, max),
        }
    }
}

/// The FMI 3.0 FMU of a [`fmu_core::Model`] with a fixed number of axes (the plants and
/// trajectories): `fixed_fmu3!(Name3, Model, "ModelIdentifier", ROWS, axes)` declares the
/// unit struct `Name3` (with the doc comments given before it) and implements [`Fmu3`] with
/// the model's `info`, its engine ([`crate::engine_of`]) and its Model Exchange side, the
/// variable table `ROWS` and [`Axes::Fixed`]`(axes)`, for every `n` the same.
#[macro_export]
macro_rules! fixed_fmu3 {
    ($(#[$doc:meta])* $fmu:ident, $model:ty, $id:literal, $rows:expr, $axes:expr) => {
        $(#[$doc])*
        pub struct $fmu;

        impl $crate::Fmu3 for $fmu {
            const MODEL_IDENTIFIER: &'static str = $id;
            const ROWS: &'static [$crate::__fmu_core::Row] = $rows;
            const AXES: $crate::Axes = $crate::Axes::Fixed($axes);

            fn info(_n: usize) -> $crate::__fmu_core::ModelInfo {
                <$model as $crate::__fmu_core::Model>::info()
            }

            fn engine(
                _n: usize,
                logger: $crate::log::Logger,
                info: $crate::__fmu_core::ModelInfo,
                token: String,
                res: Option<std::path::PathBuf>,
            ) -> $crate::DynEngine {
                $crate::engine_of::<$model>(logger, $id, info, token, res)
            }

            fn model_exchange(_n: usize) -> Option<$crate::__fmu_core::ModelExchange> {
                <$model as $crate::__fmu_core::Model>::model_exchange()
            }
        }
    };
}
