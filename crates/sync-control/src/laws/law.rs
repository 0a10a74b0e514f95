//! The law behind the controller: each law is a type with its own parameters and state, and
//! the same contract ([`ControlLaw`]).
//!
//! - Parameters are validated once, when they change: [`ControlLaw::validate`] is the only way
//!   to a [`Valid`] set, and `output`/`advance` take a [`Valid`] one and check nothing of it
//!   again (the free functions `sync_output`, `pid_output`, ... validate on every call, for
//!   callers that keep no validated set).
//! - A diagnostic output never blocks the control output: [`Output::diagnostics`] is a
//!   `Result` of its own. A law whose control uses eps and e (synchronous, eq. 11) fails as a
//!   whole; PID and adaptive control return tau even when eps and e cannot be formed (e.g.
//!   `s_i = 1/q_ref_i` with the reference at 0).
//! - A fourth law implements [`ControlLaw`] here (the pure law), and its face in the table
//!   (`model::registry`: its rows, how its parameters are read, its state saved) next to the
//!   one registration line there; nothing else in the model changes.

use super::adaptive::{adaptive_advance_valid, adaptive_terms_valid};
use super::pid::{pid_advance_valid, pid_unsaturated_valid};
use super::synchronous::{sync_advance_valid, sync_terms_valid};
use super::{
    AdaptiveParams, AdaptiveState, LawError, PidParams, PidState, Signals, SyncParams, SyncState,
    saturate, sync_diagnostics,
};

/// Parameters that passed their law's checks ([`ControlLaw::validate`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Valid<P>(P);

impl<P> Valid<P> {
    /// `p` if it passes `check`: how a law's [`ControlLaw::validate`] makes its valid set (also
    /// a law defined outside this crate).
    pub fn checked(p: P, check: impl FnOnce(&P) -> Result<(), LawError>) -> Result<Self, LawError> {
        check(&p).map(|()| Valid(p))
    }

    /// The parameters.
    pub fn get(&self) -> &P {
        &self.0
    }
}

/// The reported errors: eps (eq. 6) and e (eq. 7, `s_i dq_i` for PID and adaptive control).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Diagnostics<const N: usize> {
    /// Synchronization error eps_i [-].
    pub eps: [f64; N],
    /// Coupled position error e_i [-].
    pub e: [f64; N],
}

/// A law's output at one instant: the control, and the diagnostics on their own.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Output<const N: usize> {
    /// Actuator force [N], after saturation.
    pub tau: [f64; N],
    /// eps and e, or why they cannot be formed (tau stands all the same).
    pub diagnostics: Result<Diagnostics<N>, LawError>,
}

/// A control law for `N` joints in a ring.
pub trait ControlLaw<const N: usize> {
    /// The law's parameters.
    type Params: Copy + PartialEq + std::fmt::Debug;
    /// The law's internal state (integrals, estimates).
    type State: Copy + PartialEq + Default + std::fmt::Debug;
    /// Check the parameters, once.
    fn validate(p: Self::Params) -> Result<Valid<Self::Params>, LawError>;
    /// The output at the signals `x` (no state change).
    fn output(
        p: &Valid<Self::Params>,
        st: &Self::State,
        x: &Signals<N>,
    ) -> Result<Output<N>, LawError>;
    /// Advance the state over `h` with `x` held; on error the state is unchanged.
    fn advance(
        p: &Valid<Self::Params>,
        st: &mut Self::State,
        x: &Signals<N>,
        h: f64,
    ) -> Result<(), LawError>;
}

/// The synchronous law, eq. (6)-(12).
pub struct Synchronous;
/// Independent joint PID.
pub struct Pid;
/// Slotine-Li adaptive control, eq. (24)-(25).
pub struct Adaptive;

impl<const N: usize> ControlLaw<N> for Synchronous {
    type Params = SyncParams<N>;
    type State = SyncState<N>;
    fn validate(p: SyncParams<N>) -> Result<Valid<SyncParams<N>>, LawError> {
        Valid::checked(p, SyncParams::validate)
    }
    fn output(
        p: &Valid<SyncParams<N>>,
        st: &SyncState<N>,
        x: &Signals<N>,
    ) -> Result<Output<N>, LawError> {
        // eps and e are part of this law's control (eq. 11): they fail with it.
        let t = sync_terms_valid(&p.0, st, x)?;
        Ok(Output {
            tau: t.tau,
            diagnostics: Ok(Diagnostics { eps: t.eps, e: t.e }),
        })
    }
    fn advance(
        p: &Valid<SyncParams<N>>,
        st: &mut SyncState<N>,
        x: &Signals<N>,
        h: f64,
    ) -> Result<(), LawError> {
        sync_advance_valid(&p.0, st, x, h)
    }
}

/// eps and e with `beta = 0` for the laws that only report them.
fn reported<const N: usize>(
    c: &super::SyncCoupling<N>,
    x: &Signals<N>,
) -> Result<Diagnostics<N>, LawError> {
    sync_diagnostics(c, x, 0.0, &[0.0; N]).map(|d| Diagnostics { eps: d.eps, e: d.e })
}

impl<const N: usize> ControlLaw<N> for Pid {
    type Params = PidParams<N>;
    type State = PidState<N>;
    fn validate(p: PidParams<N>) -> Result<Valid<PidParams<N>>, LawError> {
        Valid::checked(p, PidParams::validate)
    }
    fn output(
        p: &Valid<PidParams<N>>,
        st: &PidState<N>,
        x: &Signals<N>,
    ) -> Result<Output<N>, LawError> {
        let tau = saturate(pid_unsaturated_valid(&p.0, st, x)?, p.0.tau_max);
        Ok(Output {
            tau,
            diagnostics: reported(&p.0.coupling, x),
        })
    }
    fn advance(
        p: &Valid<PidParams<N>>,
        st: &mut PidState<N>,
        x: &Signals<N>,
        h: f64,
    ) -> Result<(), LawError> {
        pid_advance_valid(&p.0, st, x, h)
    }
}

impl<const N: usize> ControlLaw<N> for Adaptive {
    type Params = AdaptiveParams<N>;
    type State = AdaptiveState<N>;
    fn validate(p: AdaptiveParams<N>) -> Result<Valid<AdaptiveParams<N>>, LawError> {
        Valid::checked(p, AdaptiveParams::validate)
    }
    fn output(
        p: &Valid<AdaptiveParams<N>>,
        st: &AdaptiveState<N>,
        x: &Signals<N>,
    ) -> Result<Output<N>, LawError> {
        let tau = adaptive_terms_valid(&p.0, st, x)?.tau;
        Ok(Output {
            tau,
            diagnostics: reported(&p.0.coupling, x),
        })
    }
    fn advance(
        p: &Valid<AdaptiveParams<N>>,
        st: &mut AdaptiveState<N>,
        x: &Signals<N>,
        h: f64,
    ) -> Result<(), LawError> {
        adaptive_advance_valid(&p.0, st, x, h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::laws::{SyncCoupling, pid_output};

    fn pid() -> PidParams<3> {
        PidParams {
            kp: [100.0; 3],
            ki: [10.0; 3],
            kd: [5.0; 3],
            tau_max: 0.0,
            coupling: SyncCoupling::inverse_reference(1e-3),
        }
    }

    #[test]
    fn invalid_parameters_never_become_valid() {
        let mut p = pid();
        p.kp[1] = -1.0;
        assert!(matches!(
            <Pid as ControlLaw<3>>::validate(p),
            Err(LawError::InvalidParameter { name: "kp", .. })
        ));
    }

    #[test]
    fn pid_force_stands_when_eps_cannot_be_formed() {
        // q_ref_2 = 0: s_2 = 1/q_ref_2 is undefined, so eps and e are; tau is not.
        let x = Signals {
            q_ref: [0.05, 0.0, 0.04],
            v_ref: [0.0; 3],
            a_ref: [0.0; 3],
            q: [0.049, 0.001, 0.041],
            v: [0.0; 3],
        };
        let p = <Pid as ControlLaw<3>>::validate(pid()).unwrap();
        let out = Pid::output(&p, &PidState::default(), &x).unwrap();
        let dq = [0.05 - 0.049, 0.0 - 0.001, 0.04 - 0.041];
        assert_eq!(out.tau, dq.map(|d| 100.0 * d));
        assert!(matches!(
            out.diagnostics,
            Err(LawError::ReferenceNearZero { joint: 2, .. })
        ));
        // The free function, which has no separate diagnostics, fails as a whole.
        assert!(pid_output(&pid(), &PidState::default(), &x).is_err());
    }

    #[test]
    fn the_trait_gives_what_the_free_functions_give() {
        let x = Signals {
            q_ref: [0.05, 0.06, 0.04],
            v_ref: [0.1, 0.0, -0.1],
            a_ref: [0.0; 3],
            q: [0.049, 0.061, 0.041],
            v: [0.09, 0.01, -0.1],
        };
        let p = <Pid as ControlLaw<3>>::validate(pid()).unwrap();
        let (out, free) = (
            Pid::output(&p, &PidState::default(), &x).unwrap(),
            pid_output(&pid(), &PidState::default(), &x).unwrap(),
        );
        assert_eq!(out.tau, free.tau);
        assert_eq!(out.diagnostics.unwrap().eps, free.eps);
    }
}
