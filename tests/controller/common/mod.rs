//! What the SyncController's tests and its benchmark share: the counting allocator and the
//! hot paths through the FMI 2.0 and FMI 3.0 C functions.
#![allow(dead_code)] // each test binary uses a part

pub mod hot3;
pub mod hot_path;
