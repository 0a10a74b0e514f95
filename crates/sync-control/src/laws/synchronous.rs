//! The proposed synchronous (cross-coupled) tracking controller, eq. (6)-(12).
//!
//! With dq_i = q^d_i - q_i and the ring boundary i + 1 = 1 at i = n, i - 1 = n at i = 1:
//!
//! ```text
//! eps_i = s_i dq_i - s_{i+1} dq_{i+1}                                   eq. (6)
//! e_i   = s_i dq_i + beta * I_i,   I_i = ∫ (eps_i - eps_{i-1}) dt         eq. (7)
//! e_i'  = s_i' dq_i + s_i dq_i' + beta (eps_i - eps_{i-1})              eq. (8)
//! u_i   = s_i q^d_i' + s_i' dq_i + beta (eps_i - eps_{i-1}) + Lambda e_i  eq. (9)
//! r_i   = u_i - s_i q_i' = e_i' + Lambda e_i                             eq. (10)
//! tau_i = K^H_i s_i^-1 (u_i' - s_i' q_i') + K^C_i s_i^-1 u_i + K_ri s_i^-1 r_i
//!         + sgn(s_i^-1 r_i) K^N_i + s_i K_eps (eps_i - eps_{i-1})        eq. (11)
//! K^N_i = Delta^H |s_i^-1 (u_i' - s_i' q_i')| + Delta^C |s_i^-1 u_i|      eq. (12)
//! ```
//!
//! `u_i'` is the analytic time derivative of eq. (9),
//! `u' = s' q^d' + s q^d'' + s'' dq + s' dq' + beta (eps_i' - eps_{i-1}') + Lambda e'`,
//! with `eps'` from `s, s', dq, dq'` and `e'` from eq. (8): no numerical differentiation and
//! no measured acceleration. `sgn` is `sign` (`sat_width == 0`) or `tanh(x / sat_width)`.
//! `Lambda` is a scalar (the same for all joints), as in Table 1 of the paper.

use super::{
    LawError, LawOutput, Signals, SyncCoupling, assert_ring, check_finite, check_nonneg,
    check_nonneg_array, check_step, check_tau_max, next, prev, saturate, switching,
};
use crate::laws::CouplingCoefficients;

/// Parameters of the synchronous law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SyncParams<const N: usize> {
    /// Coupling coefficients s_i (eq. (3), (23)).
    pub coupling: SyncCoupling<N>,
    /// beta [1/s], weight of the synchronization error, eq. (7).
    pub beta: f64,
    /// Lambda [1/s], eq. (9) (scalar, the same for all joints).
    pub lambda: f64,
    /// K^H_i [kg], feedforward gain on s^-1 (u' - s' q').
    pub kh: [f64; N],
    /// K^C_i [N s/m], feedforward gain on s^-1 u.
    pub kc: [f64; N],
    /// K_ri [N s/m], feedback gain on s^-1 r.
    pub kr: [f64; N],
    /// K_eps [N m], cross-coupling compensation gain.
    pub keps: f64,
    /// Delta^H [kg], eq. (12).
    pub delta_h: f64,
    /// Delta^C [N s/m], eq. (12).
    pub delta_c: f64,
    /// [m/s]; 0 -> sign(x), > 0 -> tanh(x / sat_width) in the robust term of eq. (11).
    pub sat_width: f64,
    /// [N]; output saturation to ±tau_max, 0 = none.
    pub tau_max: f64,
}

impl<const N: usize> SyncParams<N> {
    /// All gains must be finite and `>= 0` (the paper requires them positive; `beta = K_eps =
    /// 0` is the uncoupled first tuning step), `tau_max >= 0`, and the coupling valid.
    pub fn validate(&self) -> Result<(), LawError> {
        self.coupling.validate()?;
        check_nonneg("beta", None, self.beta)?;
        check_nonneg("lambda", None, self.lambda)?;
        check_nonneg_array("kh", &self.kh)?;
        check_nonneg_array("kc", &self.kc)?;
        check_nonneg_array("kr", &self.kr)?;
        check_nonneg("keps", None, self.keps)?;
        check_nonneg("delta_h", None, self.delta_h)?;
        check_nonneg("delta_c", None, self.delta_c)?;
        check_nonneg("sat_width", None, self.sat_width)?;
        check_tau_max(self.tau_max)
    }
}

/// State of the synchronous law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SyncState<const N: usize> {
    /// I_i = ∫ (eps_i - eps_{i-1}) dt [s], eq. (7).
    pub integral: [f64; N],
}

impl<const N: usize> Default for SyncState<N> {
    fn default() -> Self {
        Self { integral: [0.0; N] }
    }
}

/// eq. (6): eps_i = s_i dq_i - s_{i+1} dq_{i+1}, with i + 1 = 1 at i = n.
pub fn sync_error<const N: usize>(s: &[f64; N], dq: &[f64; N]) -> [f64; N] {
    core::array::from_fn(|i| {
        let j = next::<N>(i);
        s[i] * dq[i] - s[j] * dq[j]
    })
}

/// Time derivative of eq. (6): eps_i' = (s_i' dq_i + s_i dq_i') - (s_{i+1}' dq_{i+1} + s_{i+1} dq_{i+1}').
pub fn sync_error_rate<const N: usize>(
    s: &[f64; N],
    ds: &[f64; N],
    dq: &[f64; N],
    dv: &[f64; N],
) -> [f64; N] {
    core::array::from_fn(|i| {
        let j = next::<N>(i);
        (ds[i] * dq[i] + s[i] * dv[i]) - (ds[j] * dq[j] + s[j] * dv[j])
    })
}

/// eq. (7): e_i = s_i dq_i + beta * I_i with I_i = ∫ (eps_i - eps_{i-1}) dt.
pub fn coupled_error<const N: usize>(
    s: &[f64; N],
    dq: &[f64; N],
    beta: f64,
    integral: &[f64; N],
) -> [f64; N] {
    core::array::from_fn(|i| s[i] * dq[i] + beta * integral[i])
}

/// eq. (8): e_i' = s_i' dq_i + s_i dq_i' + beta (eps_i - eps_{i-1}), with i - 1 = n at i = 1.
pub fn coupled_error_rate<const N: usize>(
    s: &[f64; N],
    ds: &[f64; N],
    dq: &[f64; N],
    dv: &[f64; N],
    beta: f64,
    eps: &[f64; N],
) -> [f64; N] {
    core::array::from_fn(|i| ds[i] * dq[i] + s[i] * dv[i] + beta * (eps[i] - eps[prev::<N>(i)]))
}

/// eq. (9): u_i = s_i q^d_i' + s_i' dq_i + beta (eps_i - eps_{i-1}) + Lambda e_i.
#[allow(clippy::too_many_arguments)]
pub fn command_vector<const N: usize>(
    s: &[f64; N],
    ds: &[f64; N],
    v_ref: &[f64; N],
    dq: &[f64; N],
    beta: f64,
    eps: &[f64; N],
    lambda: f64,
    e: &[f64; N],
) -> [f64; N] {
    core::array::from_fn(|i| {
        s[i] * v_ref[i] + ds[i] * dq[i] + beta * (eps[i] - eps[prev::<N>(i)]) + lambda * e[i]
    })
}

/// Analytic time derivative of eq. (9):
/// u_i' = s_i' q^d_i' + s_i q^d_i'' + s_i'' dq_i + s_i' dq_i' + beta (eps_i' - eps_{i-1}') + Lambda e_i'.
#[allow(clippy::too_many_arguments)]
pub fn command_vector_rate<const N: usize>(
    k: &CouplingCoefficients<N>,
    v_ref: &[f64; N],
    a_ref: &[f64; N],
    dq: &[f64; N],
    dv: &[f64; N],
    beta: f64,
    deps: &[f64; N],
    lambda: f64,
    de: &[f64; N],
) -> [f64; N] {
    let CouplingCoefficients { s, ds, dds } = k;
    core::array::from_fn(|i| {
        ds[i] * v_ref[i]
            + s[i] * a_ref[i]
            + dds[i] * dq[i]
            + ds[i] * dv[i]
            + beta * (deps[i] - deps[prev::<N>(i)])
            + lambda * de[i]
    })
}

/// eq. (10): r_i = u_i - s_i q_i'.
pub fn sliding_vector<const N: usize>(u: &[f64; N], s: &[f64; N], v: &[f64; N]) -> [f64; N] {
    core::array::from_fn(|i| u[i] - s[i] * v[i])
}

/// eq. (12): K^N_i = Delta^H |acc_cmd_i| + Delta^C |vel_cmd_i| with
/// `acc_cmd = s^-1 (u' - s' q')` [m/s^2] and `vel_cmd = s^-1 u` [m/s].
pub fn robust_gain<const N: usize>(
    delta_h: f64,
    delta_c: f64,
    acc_cmd: &[f64; N],
    vel_cmd: &[f64; N],
) -> [f64; N] {
    core::array::from_fn(|i| delta_h * acc_cmd[i].abs() + delta_c * vel_cmd[i].abs())
}

/// Position and synchronization errors as reported by every law.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SyncDiagnostics<const N: usize> {
    /// s, s', s'' (eq. (23) or constant).
    pub k: CouplingCoefficients<N>,
    /// dq = q^d - q [m]
    pub dq: [f64; N],
    /// dq' = q^d' - q' [m/s]
    pub dv: [f64; N],
    /// eq. (6)
    pub eps: [f64; N],
    /// eq. (7)
    pub e: [f64; N],
}

/// The one function that computes eps (eq. (6)) and e (eq. (7)) for all laws.
///
/// The synchronous law passes its `beta` and integral; PID and adaptive control pass
/// `beta = 0` (so `e_i = s_i dq_i`). Checks the inputs for finiteness and the reference guard.
pub fn sync_diagnostics<const N: usize>(
    c: &SyncCoupling<N>,
    x: &Signals<N>,
    beta: f64,
    integral: &[f64; N],
) -> Result<SyncDiagnostics<N>, LawError> {
    assert_ring::<N>();
    x.check_finite()?;
    check_finite(integral, "state integral")?;
    let k = c.coefficients(x)?;
    let dq = x.position_error();
    let dv = x.velocity_error();
    let eps = sync_error(&k.s, &dq);
    check_finite(&eps, "eps")?;
    let e = coupled_error(&k.s, &dq, beta, integral);
    check_finite(&e, "e")?;
    Ok(SyncDiagnostics { k, dq, dv, eps, e })
}

/// Every intermediate quantity of eq. (6)-(12) at one instant (for tests and readers).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SyncTerms<const N: usize> {
    /// s, s', s''
    pub k: CouplingCoefficients<N>,
    /// dq = q^d - q
    pub dq: [f64; N],
    /// dq' = q^d' - q'
    pub dv: [f64; N],
    /// eps, eq. (6)
    pub eps: [f64; N],
    /// eps'
    pub deps: [f64; N],
    /// e, eq. (7)
    pub e: [f64; N],
    /// e', eq. (8)
    pub de: [f64; N],
    /// u, eq. (9)
    pub u: [f64; N],
    /// u'
    pub du: [f64; N],
    /// r, eq. (10)
    pub r: [f64; N],
    /// s^-1 (u' - s' q') [m/s^2]
    pub acc_cmd: [f64; N],
    /// s^-1 u [m/s]
    pub vel_cmd: [f64; N],
    /// s^-1 r [m/s]
    pub sigma: [f64; N],
    /// K^N, eq. (12) [N]
    pub kn: [f64; N],
    /// tau of eq. (11) before output saturation [N]
    pub tau_unsat: [f64; N],
    /// tau after saturation to ±tau_max [N]
    pub tau: [f64; N],
}

/// Evaluates eq. (6)-(12) at the instant of `x`.
pub fn sync_terms<const N: usize>(
    p: &SyncParams<N>,
    st: &SyncState<N>,
    x: &Signals<N>,
) -> Result<SyncTerms<N>, LawError> {
    p.validate()?;
    sync_terms_valid(p, st, x)
}

/// [`sync_terms`] for parameters already validated (see [`crate::laws::law`]).
pub(crate) fn sync_terms_valid<const N: usize>(
    p: &SyncParams<N>,
    st: &SyncState<N>,
    x: &Signals<N>,
) -> Result<SyncTerms<N>, LawError> {
    let SyncDiagnostics { k, dq, dv, eps, e } =
        sync_diagnostics(&p.coupling, x, p.beta, &st.integral)?;
    let s = &k.s;
    let ds = &k.ds;
    let deps = sync_error_rate(s, ds, &dq, &dv);
    check_finite(&deps, "eps'")?;
    let de = coupled_error_rate(s, ds, &dq, &dv, p.beta, &eps);
    check_finite(&de, "e'")?;
    let u = command_vector(s, ds, &x.v_ref, &dq, p.beta, &eps, p.lambda, &e);
    check_finite(&u, "u")?;
    let du = command_vector_rate(
        &k, &x.v_ref, &x.a_ref, &dq, &dv, p.beta, &deps, p.lambda, &de,
    );
    check_finite(&du, "u'")?;
    let r = sliding_vector(&u, s, &x.v);
    check_finite(&r, "r")?;
    let acc_cmd: [f64; N] = core::array::from_fn(|i| (du[i] - ds[i] * x.v[i]) / s[i]);
    check_finite(&acc_cmd, "s^-1 (u' - s' q')")?;
    let vel_cmd: [f64; N] = core::array::from_fn(|i| u[i] / s[i]);
    check_finite(&vel_cmd, "s^-1 u")?;
    let sigma: [f64; N] = core::array::from_fn(|i| r[i] / s[i]);
    check_finite(&sigma, "s^-1 r")?;
    let kn = robust_gain(p.delta_h, p.delta_c, &acc_cmd, &vel_cmd); // eq. (12)
    check_finite(&kn, "K^N")?;
    // eq. (11)
    let tau_unsat: [f64; N] = core::array::from_fn(|i| {
        p.kh[i] * acc_cmd[i]
            + p.kc[i] * vel_cmd[i]
            + p.kr[i] * sigma[i]
            + switching(sigma[i], p.sat_width) * kn[i]
            + s[i] * p.keps * (eps[i] - eps[prev::<N>(i)])
    });
    check_finite(&tau_unsat, "tau")?;
    let tau = saturate(tau_unsat, p.tau_max);
    Ok(SyncTerms {
        k,
        dq,
        dv,
        eps,
        deps,
        e,
        de,
        u,
        du,
        r,
        acc_cmd,
        vel_cmd,
        sigma,
        kn,
        tau_unsat,
        tau,
    })
}

/// Output of the synchronous law at time t (does not change the state).
pub fn sync_output<const N: usize>(
    p: &SyncParams<N>,
    st: &SyncState<N>,
    x: &Signals<N>,
) -> Result<LawOutput<N>, LawError> {
    let t = sync_terms(p, st, x)?;
    Ok(LawOutput {
        tau: t.tau,
        eps: t.eps,
        e: t.e,
    })
}

/// Integrates I_i = ∫ (eps_i - eps_{i-1}) dt (eq. (7)) from t to t + h with the signals held:
/// `I_i += h (eps_i(t) - eps_{i-1}(t))`. On error the state is unchanged.
pub fn sync_advance<const N: usize>(
    p: &SyncParams<N>,
    st: &mut SyncState<N>,
    x: &Signals<N>,
    h: f64,
) -> Result<(), LawError> {
    p.validate()?;
    sync_advance_valid(p, st, x, h)
}

/// [`sync_advance`] for parameters already validated.
pub(crate) fn sync_advance_valid<const N: usize>(
    p: &SyncParams<N>,
    st: &mut SyncState<N>,
    x: &Signals<N>,
    h: f64,
) -> Result<(), LawError> {
    check_step(h)?;
    let d = sync_diagnostics(&p.coupling, x, p.beta, &st.integral)?;
    let integral: [f64; N] =
        core::array::from_fn(|i| st.integral[i] + h * (d.eps[i] - d.eps[prev::<N>(i)]));
    check_finite(&integral, "state integral")?;
    st.integral = integral;
    Ok(())
}
