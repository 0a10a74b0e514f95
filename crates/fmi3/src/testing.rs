//! Support for tests that drive an FMI 3.0 FMU through its C functions: a log callback that
//! records messages (the unsafe part lives in [`crate::log`]).

pub use crate::log::{LogSink, capture};
