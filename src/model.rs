//! The SyncController FMU: its variable table (names fixed by the project, flat `_i` names,
//! i = 1..3) and the mapping of values to the control laws in [`crate::laws`].

use fmi2::{Context, EnumItem, EnumType, Model, ModelError, ModelInfo, Store, Variable};

use crate::laws::{
    AdaptiveParams, AdaptiveState, Coupling, Law, LawError, LawOutput, PidParams, PidState,
    Signals, SyncCoupling, SyncParams, SyncState, adaptive_advance, adaptive_output, pid_advance,
    pid_output, sync_advance, sync_output,
};

/// Number of actuators of the P-R-R manipulator.
pub const N: usize = 3;

/// Value references. A family `X_1..X_3` occupies `X .. X + 3`.
pub mod vr {
    pub const Q_REF: u32 = 0;
    pub const V_REF: u32 = 3;
    pub const A_REF: u32 = 6;
    pub const Q: u32 = 9;
    pub const V: u32 = 12;
    pub const TAU: u32 = 15;
    pub const EPS: u32 = 18;
    pub const E: u32 = 21;
    pub const CONTROLLER: u32 = 24;
    pub const COUPLING: u32 = 25;
    pub const S: u32 = 26;
    pub const Q_REF_MIN: u32 = 29;
    pub const BETA: u32 = 30;
    pub const LAMBDA: u32 = 31;
    pub const KH: u32 = 32;
    pub const KC: u32 = 35;
    pub const KR: u32 = 38;
    pub const KEPS: u32 = 41;
    pub const DELTA_H: u32 = 42;
    pub const DELTA_C: u32 = 43;
    pub const SAT_WIDTH: u32 = 44;
    pub const TAU_MAX: u32 = 45;
    pub const KP: u32 = 46;
    pub const KI: u32 = 49;
    pub const KD: u32 = 52;
    pub const LAMBDA_A: u32 = 55;
    pub const KA: u32 = 56;
    pub const GAMMA_M: u32 = 59;
    pub const GAMMA_B: u32 = 60;
    pub const GAMMA_C: u32 = 61;
    pub const V_SMOOTH: u32 = 62;
}

/// Default parameter values: a starting point for a plant with effective axis masses of a few
/// kg to tens of kg (see the README); the tuned sets of the demo live in `systems/`.
pub mod defaults {
    pub const S: f64 = 20.0; // 1/m, constant coupling: 1 / (50 mm)
    pub const Q_REF_MIN: f64 = 1e-3; // m
    pub const BETA: f64 = 10.0; // 1/s
    pub const LAMBDA: f64 = 50.0; // 1/s
    pub const KH: f64 = 5.0; // kg
    pub const KC: f64 = 20.0; // N s/m
    pub const KR: f64 = 500.0; // N s/m
    pub const KEPS: f64 = 10.0; // N m
    pub const DELTA_H: f64 = 1.0; // kg
    pub const DELTA_C: f64 = 5.0; // N s/m
    pub const SAT_WIDTH: f64 = 0.005; // m/s
    pub const KP: f64 = 25_000.0; // N/m
    pub const KI: f64 = 250_000.0; // N/(m s)
    pub const KD: f64 = 500.0; // N s/m
    pub const LAMBDA_A: f64 = 50.0; // 1/s
    pub const KA: f64 = 500.0; // N s/m
    pub const GAMMA_M: f64 = 20.0; // kg s2/m2
    pub const GAMMA_B: f64 = 200.0; // kg/m2
    pub const GAMMA_C: f64 = 2000.0; // N/m
    pub const V_SMOOTH: f64 = 0.01; // m/s
    /// Start value of the position inputs (a nonzero reference, so that the inverse-reference
    /// coupling is defined before the master sets the inputs).
    pub const Q_START: f64 = 0.02; // m
}

/// The controller's internal states: one per law, so that switching the law between runs
/// needs no reallocation.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SyncController {
    sync: SyncState<N>,
    pid: PidState<N>,
    adaptive: AdaptiveState<N>,
}

fn family(name: &str, vr0: u32, make: impl Fn(String, u32, usize) -> Variable) -> Vec<Variable> {
    (0..N)
        .map(|i| make(format!("{name}_{}", i + 1), vr0 + i as u32, i + 1))
        .collect()
}

/// Ring neighbours of joint index `i` (0-based): i - 1, i, i + 1.
fn ring(i: usize) -> [usize; 3] {
    [(i + N - 1) % N, i, (i + 1) % N]
}

fn law_error(e: LawError) -> ModelError {
    ModelError::error(format!("SyncController: {e}"))
}

impl SyncController {
    fn signals(v: &Store) -> Signals<N> {
        Signals {
            q_ref: v.reals_at(vr::Q_REF),
            v_ref: v.reals_at(vr::V_REF),
            a_ref: v.reals_at(vr::A_REF),
            q: v.reals_at(vr::Q),
            v: v.reals_at(vr::V),
        }
    }

    fn coupling(v: &Store) -> Result<SyncCoupling<N>, LawError> {
        Ok(SyncCoupling {
            coupling: Coupling::try_from(v.int(vr::COUPLING))?,
            s: v.reals_at(vr::S),
            q_ref_min: v.real(vr::Q_REF_MIN),
        })
    }

    fn law(v: &Store) -> Result<Law, LawError> {
        Law::try_from(v.int(vr::CONTROLLER))
    }

    fn sync_params(v: &Store) -> Result<SyncParams<N>, LawError> {
        let p = SyncParams {
            coupling: Self::coupling(v)?,
            beta: v.real(vr::BETA),
            lambda: v.real(vr::LAMBDA),
            kh: v.reals_at(vr::KH),
            kc: v.reals_at(vr::KC),
            kr: v.reals_at(vr::KR),
            keps: v.real(vr::KEPS),
            delta_h: v.real(vr::DELTA_H),
            delta_c: v.real(vr::DELTA_C),
            sat_width: v.real(vr::SAT_WIDTH),
            tau_max: v.real(vr::TAU_MAX),
        };
        p.validate()?;
        Ok(p)
    }

    fn pid_params(v: &Store) -> Result<PidParams<N>, LawError> {
        let p = PidParams {
            kp: v.reals_at(vr::KP),
            ki: v.reals_at(vr::KI),
            kd: v.reals_at(vr::KD),
            tau_max: v.real(vr::TAU_MAX),
            coupling: Self::coupling(v)?,
        };
        p.validate()?;
        Ok(p)
    }

    fn adaptive_params(v: &Store) -> Result<AdaptiveParams<N>, LawError> {
        let p = AdaptiveParams {
            lambda: v.real(vr::LAMBDA_A),
            ka: v.reals_at(vr::KA),
            gamma: [
                v.real(vr::GAMMA_M),
                v.real(vr::GAMMA_B),
                v.real(vr::GAMMA_C),
            ],
            v_smooth: v.real(vr::V_SMOOTH),
            tau_max: v.real(vr::TAU_MAX),
            coupling: Self::coupling(v)?,
        };
        p.validate()?;
        Ok(p)
    }

    /// The outputs of the selected law at the current signals (no state change).
    pub fn output(&self, v: &Store) -> Result<LawOutput<N>, LawError> {
        let x = Self::signals(v);
        match Self::law(v)? {
            Law::Synchronous => sync_output(&Self::sync_params(v)?, &self.sync, &x),
            Law::Pid => pid_output(&Self::pid_params(v)?, &self.pid, &x),
            Law::Adaptive => adaptive_output(&Self::adaptive_params(v)?, &self.adaptive, &x),
        }
    }

    /// Advance the selected law's states over `h` with the signals held.
    pub fn advance(&mut self, v: &Store, h: f64) -> Result<(), LawError> {
        let x = Self::signals(v);
        match Self::law(v)? {
            Law::Synchronous => sync_advance(&Self::sync_params(v)?, &mut self.sync, &x, h),
            Law::Pid => pid_advance(&Self::pid_params(v)?, &mut self.pid, &x, h),
            Law::Adaptive => {
                adaptive_advance(&Self::adaptive_params(v)?, &mut self.adaptive, &x, h)
            }
        }
    }
}

impl Model for SyncController {
    const MODEL_IDENTIFIER: &'static str = "SyncController";

    fn info() -> ModelInfo {
        use defaults as d;
        let mut v = Vec::new();
        let all_inputs = |i: usize| {
            let mut deps = Vec::new();
            for j in ring(i) {
                for base in [vr::Q_REF, vr::V_REF, vr::Q, vr::V] {
                    deps.push(base + j as u32);
                }
            }
            deps.push(vr::A_REF + i as u32);
            deps
        };
        v.extend(family("q_ref", vr::Q_REF, |n, r, i| {
            Variable::real(n, r)
                .input(d::Q_START)
                .unit("m")
                .display_unit("mm")
                .describe(format!("desired position of joint {i}, q^d_{i}"))
        }));
        v.extend(family("v_ref", vr::V_REF, |n, r, i| {
            Variable::real(n, r)
                .input(0.0)
                .unit("m/s")
                .display_unit("mm/s")
                .describe(format!("desired velocity of joint {i}"))
        }));
        v.extend(family("a_ref", vr::A_REF, |n, r, i| {
            Variable::real(n, r)
                .input(0.0)
                .unit("m/s2")
                .describe(format!("desired acceleration of joint {i}"))
        }));
        v.extend(family("q", vr::Q, |n, r, i| {
            Variable::real(n, r)
                .input(d::Q_START)
                .unit("m")
                .display_unit("mm")
                .describe(format!("measured position of joint {i}"))
        }));
        v.extend(family("v", vr::V, |n, r, i| {
            Variable::real(n, r)
                .input(0.0)
                .unit("m/s")
                .display_unit("mm/s")
                .describe(format!("measured velocity of joint {i}"))
        }));
        v.extend(family("tau", vr::TAU, |n, r, i| {
            Variable::real(n, r)
                .output()
                .unit("N")
                .depends_on(all_inputs(i - 1))
                .describe(format!(
                    "actuator force of joint {i}, eq. (11) (or PID / adaptive)"
                ))
        }));
        v.extend(family("eps", vr::EPS, |n, r, i| {
            let (a, b) = (i - 1, i % N);
            Variable::real(n, r)
                .output()
                .depends_on([
                    vr::Q_REF + a as u32,
                    vr::Q + a as u32,
                    vr::Q_REF + b as u32,
                    vr::Q + b as u32,
                ])
                .describe(format!(
                    "synchronization error eps_{i} = s_{i} dq_{i} - s_{} dq_{}, eq. (6)",
                    b + 1,
                    b + 1
                ))
        }));
        v.extend(family("e", vr::E, |n, r, i| {
            Variable::real(n, r)
                .output()
                .depends_on([vr::Q_REF + (i - 1) as u32, vr::Q + (i - 1) as u32])
                .describe(format!("coupled position error e_{i}, eq. (7)"))
        }));
        v.push(Variable::enumeration("controller", vr::CONTROLLER, "ControllerType").fixed(1.0).describe("control law: synchronous (the paper, eq. 6-12), pid, adaptive (Slotine-Li, eq. 24-25)"));
        v.push(Variable::enumeration("coupling", vr::COUPLING, "CouplingType").fixed(1.0).describe("coupling coefficients: inverse_reference s_i = 1/q_ref_i (eq. 23) or constant s_i"));
        v.extend(family("s", vr::S, |n, r, i| {
            Variable::real(n, r)
                .tunable(d::S)
                .unit("1/m")
                .describe(format!(
                    "constant coupling coefficient s_{i} (coupling = constant), nonzero"
                ))
        }));
        v.push(Variable::real("q_ref_min", vr::Q_REF_MIN).tunable(d::Q_REF_MIN).unit("m").display_unit("mm").min(0.0).describe("inverse_reference guard: |q_ref_i| below this is an error (fmi2Error), never inf/NaN"));
        v.push(
            Variable::real("beta", vr::BETA)
                .tunable(d::BETA)
                .unit("1/s")
                .min(0.0)
                .describe("weight of the synchronization integral, eq. (7)"),
        );
        v.push(
            Variable::real("Lambda", vr::LAMBDA)
                .tunable(d::LAMBDA)
                .unit("1/s")
                .min(0.0)
                .describe("command vector gain, eq. (9)"),
        );
        v.extend(family("KH", vr::KH, |n, r, i| {
            Variable::real(n, r)
                .tunable(d::KH)
                .unit("kg")
                .min(0.0)
                .describe(format!("feedforward gain K^H_{i}, eq. (11)"))
        }));
        v.extend(family("KC", vr::KC, |n, r, i| {
            Variable::real(n, r)
                .tunable(d::KC)
                .unit("N.s/m")
                .min(0.0)
                .describe(format!("feedforward gain K^C_{i}, eq. (11)"))
        }));
        v.extend(family("Kr", vr::KR, |n, r, i| {
            Variable::real(n, r)
                .tunable(d::KR)
                .unit("N.s/m")
                .min(0.0)
                .describe(format!("feedback gain K_r{i}, eq. (11)"))
        }));
        v.push(
            Variable::real("Keps", vr::KEPS)
                .tunable(d::KEPS)
                .unit("N.m")
                .min(0.0)
                .describe("synchronization feedback gain K_eps, eq. (11)"),
        );
        v.push(
            Variable::real("DeltaH", vr::DELTA_H)
                .tunable(d::DELTA_H)
                .unit("kg")
                .min(0.0)
                .describe("robust gain Delta^H, eq. (12)"),
        );
        v.push(
            Variable::real("DeltaC", vr::DELTA_C)
                .tunable(d::DELTA_C)
                .unit("N.s/m")
                .min(0.0)
                .describe("robust gain Delta^C, eq. (12)"),
        );
        v.push(
            Variable::real("sat_width", vr::SAT_WIDTH)
                .tunable(d::SAT_WIDTH)
                .unit("m/s")
                .display_unit("mm/s")
                .min(0.0)
                .describe("0: sign() in eq. (11); > 0: tanh(x / sat_width) against chattering"),
        );
        v.push(
            Variable::real("tau_max", vr::TAU_MAX)
                .tunable(0.0)
                .unit("N")
                .min(0.0)
                .describe("output saturation |tau_i| <= tau_max for every law (0 = none)"),
        );
        v.extend(family("Kp", vr::KP, |n, r, i| {
            Variable::real(n, r)
                .tunable(d::KP)
                .unit("N/m")
                .min(0.0)
                .describe(format!("PID proportional gain, joint {i}"))
        }));
        v.extend(family("Ki", vr::KI, |n, r, i| {
            Variable::real(n, r)
                .tunable(d::KI)
                .unit("N/(m.s)")
                .min(0.0)
                .describe(format!(
                    "PID integral gain, joint {i} (conditional-integration anti-windup)"
                ))
        }));
        v.extend(family("Kd", vr::KD, |n, r, i| {
            Variable::real(n, r)
                .tunable(d::KD)
                .unit("N.s/m")
                .min(0.0)
                .describe(format!("PID derivative gain, joint {i}"))
        }));
        v.push(
            Variable::real("Lambda_a", vr::LAMBDA_A)
                .tunable(d::LAMBDA_A)
                .unit("1/s")
                .min(0.0)
                .describe("adaptive: sliding surface gain, s = dq' + Lambda_a dq"),
        );
        v.extend(family("Ka", vr::KA, |n, r, i| {
            Variable::real(n, r)
                .tunable(d::KA)
                .unit("N.s/m")
                .min(0.0)
                .describe(format!("adaptive: feedback gain K_a, joint {i}, eq. (24)"))
        }));
        v.push(
            Variable::real("Gamma_m", vr::GAMMA_M)
                .tunable(d::GAMMA_M)
                .unit("kg.s2/m2")
                .min(0.0)
                .describe("adaptive: adaptation gain of the mass estimate, eq. (25)"),
        );
        v.push(
            Variable::real("Gamma_b", vr::GAMMA_B)
                .tunable(d::GAMMA_B)
                .unit("kg/m2")
                .min(0.0)
                .describe("adaptive: adaptation gain of the viscous-friction estimate, eq. (25)"),
        );
        v.push(
            Variable::real("Gamma_c", vr::GAMMA_C)
                .tunable(d::GAMMA_C)
                .unit("N/m")
                .min(0.0)
                .describe("adaptive: adaptation gain of the Coulomb-friction estimate, eq. (25)"),
        );
        v.push(
            Variable::real("v_smooth", vr::V_SMOOTH)
                .tunable(d::V_SMOOTH)
                .unit("m/s")
                .display_unit("mm/s")
                .min(0.0)
                .describe("adaptive: velocity scale of the Coulomb regressor tanh(q_r'/v_smooth)"),
        );

        ModelInfo {
            model_name: "SyncController",
            description: "Synchronized (cross-coupled) control of a 3-actuator parallel manipulator (Sun, Ren, Mills et al., IJRR 2006, eq. 6-12), with PID and adaptive (Slotine-Li) laws for comparison",
            author: "syncfmu developers",
            version: env!("CARGO_PKG_VERSION"),
            start_time: 0.0,
            stop_time: None,
            step_size: 1e-3,
            variables: v,
            enum_types: vec![
                EnumType {
                    name: "ControllerType",
                    description: "control law",
                    items: vec![
                        EnumItem {
                            name: "synchronous",
                            value: 1,
                            description: "synchronous control, eq. (6)-(12)",
                        },
                        EnumItem {
                            name: "pid",
                            value: 2,
                            description: "independent joint PID",
                        },
                        EnumItem {
                            name: "adaptive",
                            value: 3,
                            description: "Slotine-Li adaptive control, eq. (24)-(25)",
                        },
                    ],
                },
                EnumType {
                    name: "CouplingType",
                    description: "coupling coefficients s_i",
                    items: vec![
                        EnumItem {
                            name: "inverse_reference",
                            value: 1,
                            description: "s_i = 1/q_ref_i, eq. (23)",
                        },
                        EnumItem {
                            name: "constant",
                            value: 2,
                            description: "constant s_i",
                        },
                    ],
                },
            ],
        }
    }

    fn new(_values: &Store) -> Self {
        SyncController::default()
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        *self = SyncController::default();
        let v = &*ctx.values;
        match Self::law(v).map_err(law_error)? {
            Law::Synchronous => Self::sync_params(v).map(|_| ()),
            Law::Pid => Self::pid_params(v).map(|_| ()),
            Law::Adaptive => Self::adaptive_params(v).map(|_| ()),
        }
        .map_err(law_error)
    }

    fn calculate(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        let out = self.output(ctx.values).map_err(law_error)?;
        ctx.values.set_reals_at(vr::TAU, &out.tau);
        ctx.values.set_reals_at(vr::EPS, &out.eps);
        ctx.values.set_reals_at(vr::E, &out.e);
        Ok(())
    }

    fn do_step(&mut self, ctx: &mut Context, h: f64) -> Result<(), ModelError> {
        self.advance(ctx.values, h).map_err(law_error)
    }

    fn save(&self, out: &mut Vec<f64>) {
        out.extend_from_slice(&self.sync.integral);
        out.extend_from_slice(&self.pid.integral);
        for th in &self.adaptive.theta {
            out.extend_from_slice(th);
        }
    }

    fn restore(&mut self, _values: &Store, d: &[f64]) -> Option<()> {
        if d.len() != 2 * N + 3 * N {
            return None;
        }
        self.sync.integral.copy_from_slice(&d[0..N]);
        self.pid.integral.copy_from_slice(&d[N..2 * N]);
        for (i, th) in self.adaptive.theta.iter_mut().enumerate() {
            th.copy_from_slice(&d[2 * N + 3 * i..2 * N + 3 * i + 3]);
        }
        Some(())
    }
}
