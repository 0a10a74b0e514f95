//! The master's integration tests, one module per former test binary: one binary links
//! the master once (the tests that install a global allocator, `*_no_alloc.rs`, and
//! `memory.rs`, which is its own harness, stay binaries of their own).

#[path = "../common_cli/mod.rs"]
mod common_cli;
#[path = "../import_support/mod.rs"]
mod import_support;
#[path = "../ssp_common/mod.rs"]
mod ssp_common;

mod calls_per_step;
mod compare_tube;
mod exit_codes;
mod fmi3;
mod fmi3_triangle;
mod general_master;
mod hexapod_circle;
mod import_errors;
mod import_passthrough;
mod import_sync_controller;
mod info;
mod master_cli;
mod me_events;
mod me_triangle;
mod model_exchange;
mod output_selection;
mod schemes;
mod ssp_foreign;
mod ssp_roundtrip;
mod ssp_validate;
mod strict_xml;
mod undeclared_dependencies;
