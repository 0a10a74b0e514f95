//! The study of the paper (Sun, Ren, Mills et al., IJRR 2006) on the triangle system, run
//! with the `cosim` master as a library: the demo, tuning, sweeps over parameters and
//! randomized plants, the report, Table 2 metrics and the figures.
//!
//! - [`triangle`]: the facts (controllers compared, the components' roles, the axes);
//! - [`metrics`]: Table 2 and effort from a recorded run; [`plots`]: the figures;
//! - [`tune`]: one tuning procedure for every controller, with the optimizers of [`search`];
//!   [`sweep`]: many runs in parallel;
//! - [`heatmap`]: the maps of where synchronization pays; [`ratios`]: the re-tuned map's
//!   ratios against each factor, with the spread over start points.
//!
//! The figures ([`plots`], [`heatmap`], [`ratios`]: plotters and its bitmap encoder) are the
//! feature `figures`, on by default and needed by the `prr-study` binary; the Python package
//! (tools/cosim-py) runs sweeps and tunings only and builds without them.
#![deny(missing_docs)]

#[cfg(feature = "figures")]
pub mod heatmap;
#[cfg(test)]
mod hexapod_gains;
pub mod metrics;
#[cfg(feature = "figures")]
pub mod plots;
#[cfg(feature = "figures")]
pub mod ratios;
pub mod search;
pub mod sweep;
pub mod triangle;
pub mod tune;
