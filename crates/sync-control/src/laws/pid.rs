//! Independent joint PID control, the paper's non-synchronous baseline (Table 1).
//!
//! `tau_i = Kp_i dq_i + Ki_i ∫ dq_i dt + Kd_i dq_i'` with dq = q^d - q, saturated to
//! `±tau_max` when `tau_max > 0`. Anti-windup by conditional integration: joint i's integral
//! is frozen while its unsaturated output exceeds `tau_max` and `dq_i` has the same sign as
//! that output (integrating would push further into saturation).
//!
//! eps and e are reported by [`sync_diagnostics`] exactly as for the synchronous law, with
//! `beta = 0`, i.e. `e_i = s_i dq_i`.

use super::{
    LawError, LawOutput, Signals, SyncCoupling, assert_ring, check_finite, check_nonneg_array,
    check_step, check_tau_max, saturate, sync_diagnostics,
};

/// Parameters of the PID law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PidParams<const N: usize> {
    /// Kp_i [N/m]
    pub kp: [f64; N],
    /// Ki_i [N/(m s)]
    pub ki: [f64; N],
    /// Kd_i [N s/m]
    pub kd: [f64; N],
    /// [N]; output saturation to ±tau_max, 0 = none.
    pub tau_max: f64,
    /// Only for the reported eps and e.
    pub coupling: SyncCoupling<N>,
}

impl<const N: usize> PidParams<N> {
    /// Gains finite and `>= 0`, `tau_max >= 0`, coupling valid.
    pub fn validate(&self) -> Result<(), LawError> {
        self.coupling.validate()?;
        check_nonneg_array("kp", &self.kp)?;
        check_nonneg_array("ki", &self.ki)?;
        check_nonneg_array("kd", &self.kd)?;
        check_tau_max(self.tau_max)
    }
}

/// State of the PID law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PidState<const N: usize> {
    /// ∫ dq dt [m s]
    pub integral: [f64; N],
}

impl<const N: usize> Default for PidState<N> {
    fn default() -> Self {
        Self { integral: [0.0; N] }
    }
}

/// The PID force before saturation, `Kp dq + Ki ∫dq + Kd dq'`.
pub fn pid_unsaturated<const N: usize>(
    p: &PidParams<N>,
    st: &PidState<N>,
    x: &Signals<N>,
) -> Result<[f64; N], LawError> {
    p.validate()?;
    pid_unsaturated_valid(p, st, x)
}

/// [`pid_unsaturated`] for parameters already validated (see [`crate::laws::law`]).
pub(crate) fn pid_unsaturated_valid<const N: usize>(
    p: &PidParams<N>,
    st: &PidState<N>,
    x: &Signals<N>,
) -> Result<[f64; N], LawError> {
    assert_ring::<N>();
    x.check_finite()?;
    check_finite(&st.integral, "state integral")?;
    let dq = x.position_error();
    let dv = x.velocity_error();
    let tau: [f64; N] =
        core::array::from_fn(|i| p.kp[i] * dq[i] + p.ki[i] * st.integral[i] + p.kd[i] * dv[i]);
    check_finite(&tau, "tau")?;
    Ok(tau)
}

/// Output of the PID law at time t (does not change the state).
pub fn pid_output<const N: usize>(
    p: &PidParams<N>,
    st: &PidState<N>,
    x: &Signals<N>,
) -> Result<LawOutput<N>, LawError> {
    let tau = pid_unsaturated(p, st, x)?;
    let d = sync_diagnostics(&p.coupling, x, 0.0, &[0.0; N])?;
    Ok(LawOutput {
        tau: saturate(tau, p.tau_max),
        eps: d.eps,
        e: d.e,
    })
}

/// `∫dq += h dq(t)`, except for joints in saturation in the direction of dq (anti-windup).
/// On error the state is unchanged.
pub fn pid_advance<const N: usize>(
    p: &PidParams<N>,
    st: &mut PidState<N>,
    x: &Signals<N>,
    h: f64,
) -> Result<(), LawError> {
    p.validate()?;
    pid_advance_valid(p, st, x, h)
}

/// [`pid_advance`] for parameters already validated.
pub(crate) fn pid_advance_valid<const N: usize>(
    p: &PidParams<N>,
    st: &mut PidState<N>,
    x: &Signals<N>,
    h: f64,
) -> Result<(), LawError> {
    check_step(h)?;
    let tau = pid_unsaturated_valid(p, st, x)?;
    let dq = x.position_error();
    let integral: [f64; N] = core::array::from_fn(|i| {
        let winding_up = p.tau_max > 0.0 && tau[i].abs() > p.tau_max && dq[i] * tau[i] > 0.0;
        if winding_up {
            st.integral[i]
        } else {
            st.integral[i] + h * dq[i]
        }
    });
    check_finite(&integral, "state integral")?;
    st.integral = integral;
    Ok(())
}
