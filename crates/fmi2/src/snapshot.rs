//! fmi2SerializeFMUstate bytes: the engine's format ([`fmu_core::engine::snapshot`]), under
//! the FMU's GUID. Re-exported here, with the tools for inspecting and crafting buffers
//! ([`layout`], [`payload_start`], [`reseal`]).

pub use fmu_core::engine::snapshot::{SnapshotError, fnv1a64, layout, payload_start, reseal};
