//! Control laws of Sun, Ren, Mills et al., "Synchronized control of parallel manipulators"
//! (IJRR 2006), as plain Rust: no FMI types, no heap allocation, `[f64; N]` arrays only.
//!
//! Three laws are provided for `N >= 2` actuators arranged in a ring (joint `N`'s neighbour
//! is joint 1, eq. (6)):
//!
//! * [`law::Synchronous`]: the proposed cross-coupled law, eq. (6)-(12), in [`synchronous`].
//! * [`law::Pid`]: independent joint PID with conditional-integration anti-windup, in [`pid`].
//! * [`law::Adaptive`]: Slotine-Li adaptive control, eq. (24)-(25), in [`adaptive`].
//!
//! Which laws the controller model offers, and under which `controller` value, is decided in
//! one place: the registration line in `model::registry`.
//!
//! Every law has the same sampled-data contract:
//!
//! * `*_output(p, st, x)` evaluates the law at time `t` from the signals `x` sampled at `t`.
//!   It never changes the state.
//! * `*_advance(p, st, x, h)` integrates the law's state from `t` to `t + h` with the signals
//!   held (explicit Euler: `state += h * rate(t)`). On error the state is left unchanged.
//!
//! All laws report the synchronization error `eps` (eq. (6)) and a coupled error `e` through
//! the same function, [`sync_diagnostics`], using a [`SyncCoupling`] that every parameter
//! struct embeds as its `coupling` field (the paper reports `eps` for all three controllers,
//! Table 2). For PID and adaptive control `e_i = s_i * dq_i` (eq. (7) with `beta = 0`).
//!
//! `N < 2` is rejected at compile time by the laws:
//!
//! ```compile_fail
//! use sync_control::laws::*;
//! let x = Signals::<1>::default();
//! let _ = sync_diagnostics(&SyncCoupling::constant([1.0]), &x, 0.0, &[0.0]);
//! ```
//!
//! ```
//! use sync_control::laws::*;
//! let x = Signals::<2>::default();
//! let d = sync_diagnostics(&SyncCoupling::constant([1.0; 2]), &x, 0.0, &[0.0; 2]).unwrap();
//! assert_eq!(d.eps, [0.0; 2]);
//! ```
//!
//! Units: positions in m, velocities in m/s, forces in N. Coupling coefficients `s_i` are in
//! 1/m, so `eps` and `e` are dimensionless.
//!
//! No law ever returns NaN: a non-finite input or intermediate value gives
//! [`LawError::NonFinite`], and a reference too close to zero for `s_i = 1 / q_ref_i` gives
//! [`LawError::ReferenceNearZero`].
#![forbid(unsafe_code)]

pub mod adaptive;
mod common;
pub mod coupling;
pub mod law;
pub mod pid;
pub mod synchronous;

pub use adaptive::{
    AdaptiveParams, AdaptiveState, AdaptiveTerms, adaptive_advance, adaptive_output,
    adaptive_terms, regressor,
};
pub use common::{LawError, LawOutput, Signals, check_finite, saturate, switching};
pub(crate) use common::{
    assert_ring, check_nonneg, check_nonneg_array, check_step, check_tau_max, next, prev,
};
pub use coupling::{Coupling, CouplingCoefficients, SyncCoupling, inverse_reference_coefficients};
pub use law::{ControlLaw, Diagnostics, Output, Valid};
pub use pid::{PidParams, PidState, pid_advance, pid_output, pid_unsaturated};
pub use synchronous::{
    SyncDiagnostics, SyncParams, SyncState, SyncTerms, command_vector, command_vector_rate,
    coupled_error, coupled_error_rate, robust_gain, sliding_vector, sync_advance, sync_diagnostics,
    sync_error, sync_error_rate, sync_output, sync_terms,
};
