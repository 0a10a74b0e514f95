//! The master: an SSP system (or one bare FMU) instantiated as FMU instances, connections
//! resolved to value references, the exchange ordered by the FMUs' declared direct
//! feedthrough ([`schedule`]), and the fixed-step loop that records results as it goes.
//!
//! # Methods
//! - [`Method::Ordered`] (default): at each communication point the outputs are propagated to
//!   the inputs in direct-feedthrough order (so a feedthrough output, e.g. a controller's
//!   force, sees the inputs of the same time), then every FMU steps from t to t+h; no FMU sees
//!   another's values at t+h. OMSimulator's default master does the same. Algebraic loops are
//!   refused.
//! - [`Method::GaussSeidel`]: sequential Gauss-Seidel. The components step one after the other
//!   (sources first, see [`schedule::component_order`]); before its step each takes its inputs
//!   from the FMUs already at t+h (and, for FMUs later in the order, at t). One step of
//!   extrapolation less per connection that follows the order; a loop is broken where the
//!   order goes against the flow.
//! - [`Method::Jacobi`]: all outputs read, then all inputs set: every connection is delayed by
//!   one step (what fmpy's `simulate_ssp` and fmucontainer do).
//!
//! When to choose which: `Ordered` for systems with feedthrough outputs on a step that is
//! small against their dynamics (controllers: no extra delay in the loop, every FMU may step
//! in parallel, the result does not depend on the component order); `GaussSeidel` for chains
//! of stateful FMUs where each should see its sources' new values (a producer-consumer chain
//! integrates one step of delay less per link); `Jacobi` to compare with tools that use it.

mod arrays;
mod build;
mod component;
mod error;
mod exchange;
mod grid;
mod load;
mod options;
mod plan;
mod request;
mod reuse;
mod run;
pub mod schedule;
mod select;
mod simulation;
mod values;

pub use error::SimError;
pub use grid::{MAX_STEPS, TimeGrid};
pub use load::{Prepared, load, load_fmu, load_fmus};
pub use options::{Method, Options, Outputs};
pub use request::{Request, open};
pub use run::Outcome;
pub use simulation::Simulation;
pub use values::parse_set;
