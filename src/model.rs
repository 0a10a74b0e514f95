//! The SyncController FMU: its variable table (names fixed by the project, flat `_i` names,
//! i = 1..3) and the mapping of values to the control laws in [`crate::laws`].
//!
//! The laws it offers are listed in one place, the registration line of [`registry`]: each
//! brings its value of the selector `law`, its parameter rows, the reading of its parameters and its
//! saved state; adding a law changes nothing else here (see [`registry`], "Adding a law").
//!
//! Bad input and what the FMU answers (besides the layer's guards, see `fmu_core::engine::instance`): a
//! gain outside its range (declared min/max) is fmi2Error at fmi2SetReal; a reference too
//! close to 0 for `coupling = inverse_reference`, or any result that would not be finite, is
//! fmi2Error with a message at the read of the outputs or at the step; a deserialized state
//! with non-finite controller states is rejected.

use fmu_core::table;
use fmu_core::{Context, Model, ModelError, ModelInfo, Restored, Store, Variable};

use crate::laws::law::Output;
use crate::laws::{Coupling, LawError, LawOutput, Signals, SyncCoupling};

pub mod registry;
use registry::{Active, States};
pub use registry::{ROWS, Vr};

/// Number of actuators of the P-R-R manipulator (the `SyncController` FMU).
pub const N: usize = 3;

/// The value references of `SyncController` (n = 3) as plain numbers, from the table; the
/// first of a family `X_1..X_3` is `X`.
pub mod vr {
    use super::Vr;
    type V = Vr<{ super::N }>;
    /// `Vr::<3>::Q_REF` (the first of the family).
    pub const Q_REF: u32 = V::Q_REF.first;
    /// `Vr::<3>::V_REF` (the first of the family).
    pub const V_REF: u32 = V::V_REF.first;
    /// `Vr::<3>::A_REF` (the first of the family).
    pub const A_REF: u32 = V::A_REF.first;
    /// `Vr::<3>::Q` (the first of the family).
    pub const Q: u32 = V::Q.first;
    /// `Vr::<3>::V` (the first of the family).
    pub const V: u32 = V::V.first;
    /// `Vr::<3>::TAU` (the first of the family).
    pub const TAU: u32 = V::TAU.first;
    /// `Vr::<3>::EPS` (the first of the family).
    pub const EPS: u32 = V::EPS.first;
    /// `Vr::<3>::E` (the first of the family).
    pub const E: u32 = V::E.first;
    /// `Vr::<3>::LAW` (a scalar).
    pub const LAW: u32 = V::LAW;
    /// `Vr::<3>::COUPLING` (a scalar).
    pub const COUPLING: u32 = V::COUPLING;
    /// `Vr::<3>::S` (the first of the family).
    pub const S: u32 = V::S.first;
    /// `Vr::<3>::Q_REF_MIN` (a scalar).
    pub const Q_REF_MIN: u32 = V::Q_REF_MIN;
    /// `Vr::<3>::BETA` (a scalar).
    pub const BETA: u32 = V::BETA;
    /// `Vr::<3>::LAMBDA` (a scalar).
    pub const LAMBDA: u32 = V::LAMBDA;
    /// `Vr::<3>::KH` (the first of the family).
    pub const KH: u32 = V::KH.first;
    /// `Vr::<3>::KC` (the first of the family).
    pub const KC: u32 = V::KC.first;
    /// `Vr::<3>::KR` (the first of the family).
    pub const KR: u32 = V::KR.first;
    /// `Vr::<3>::KEPS` (a scalar).
    pub const KEPS: u32 = V::KEPS;
    /// `Vr::<3>::DELTA_H` (a scalar).
    pub const DELTA_H: u32 = V::DELTA_H;
    /// `Vr::<3>::DELTA_C` (a scalar).
    pub const DELTA_C: u32 = V::DELTA_C;
    /// `Vr::<3>::SAT_WIDTH` (a scalar).
    pub const SAT_WIDTH: u32 = V::SAT_WIDTH;
    /// `Vr::<3>::TAU_MAX` (a scalar).
    pub const TAU_MAX: u32 = V::TAU_MAX;
    /// `Vr::<3>::KP` (the first of the family).
    pub const KP: u32 = V::KP.first;
    /// `Vr::<3>::KI` (the first of the family).
    pub const KI: u32 = V::KI.first;
    /// `Vr::<3>::KD` (the first of the family).
    pub const KD: u32 = V::KD.first;
    /// `Vr::<3>::LAMBDA_A` (a scalar).
    pub const LAMBDA_A: u32 = V::LAMBDA_A;
    /// `Vr::<3>::KA` (the first of the family).
    pub const KA: u32 = V::KA.first;
    /// `Vr::<3>::GAMMA_M` (a scalar).
    pub const GAMMA_M: u32 = V::GAMMA_M;
    /// `Vr::<3>::GAMMA_B` (a scalar).
    pub const GAMMA_B: u32 = V::GAMMA_B;
    /// `Vr::<3>::GAMMA_C` (a scalar).
    pub const GAMMA_C: u32 = V::GAMMA_C;
    /// `Vr::<3>::V_SMOOTH` (a scalar).
    pub const V_SMOOTH: u32 = V::V_SMOOTH;
}

/// Default parameter values, the start values of the modelDescription. Each law's gains are
/// its tuned set of the demo (`systems/<law>.ssv`, tuned by `prr-study tune` on the P-R-R
/// triangle at 1 ms for the worst of no delay and a one-step delay, see docs/study.md), so that a tool that reads no SSP (Simulink's FMU
/// block, Dymola, a master that applies one parameter set at most) gets the published loop.
/// The test `the_start_values_are_the_shipped_sets` (tests/controller/ssv_portable.rs) fails
/// when a set in `systems/` and these values differ.
pub mod defaults {
    /// Start value (1/m, constant coupling: 1 / (50 mm)).
    pub const S: f64 = 20.0;
    /// Start value (m).
    pub const Q_REF_MIN: f64 = 1e-3;
    // synchronous.ssv (eq. 7-12)
    /// Start value (1/s).
    pub const BETA: f64 = 0.24743394432003482;
    /// Start value (1/s).
    pub const LAMBDA: f64 = 156.75874870683333;
    /// Start value (kg).
    pub const KH: f64 = 2.8599160346064085;
    /// Start value (N s/m).
    pub const KC: f64 = 4.568463094609456;
    /// Start value (N s/m).
    pub const KR: f64 = 848.0404246591817;
    /// Start value (N m).
    pub const KEPS: f64 = 14.257962884444455;
    /// Start value (kg).
    pub const DELTA_H: f64 = 0.17308841030537378;
    /// Start value (N s/m).
    pub const DELTA_C: f64 = 23.203500704507537;
    /// Start value (m/s).
    pub const SAT_WIDTH: f64 = 0.01;
    /// Output saturation of every law, the actuators' limit in every shipped set.
    /// Start value (N).
    pub const TAU_MAX: f64 = 1000.0;
    // pid.ssv
    /// Start value (N/m).
    pub const KP: f64 = 28700.46043721302;
    /// Start value (N/(m s)).
    pub const KI: f64 = 12099331.180627132;
    /// Start value (N s/m).
    pub const KD: f64 = 2394.415862405497;
    // adaptive.ssv (eq. 24-25)
    /// Start value (1/s).
    pub const LAMBDA_A: f64 = 30.266111484656875;
    /// Start value (N s/m).
    pub const KA: f64 = 2372.9542864811638;
    /// Start value (kg s2/m2).
    pub const GAMMA_M: f64 = 4.892220481032245;
    /// Start value (kg/m2).
    pub const GAMMA_B: f64 = 108.70188455918668;
    /// Start value (N/m).
    pub const GAMMA_C: f64 = 382.29403794523233;
    /// Start value (m/s).
    pub const V_SMOOTH: f64 = 0.01;
    /// Start value of the position inputs (a nonzero reference, so that the inverse-reference
    /// coupling is defined before the master sets the inputs).
    /// Start value (m).
    pub const Q_START: f64 = 0.02;
}

/// The controller for `N` axes: the internal states, one per law, so that switching the law
/// between runs needs no reallocation. `SyncController` (n = 3) is [`SyncController`]; the
/// FMUs for other n are `SyncController<n>` (the features `n2`, `n4`, `n6` of this crate, see `src/lib.rs`). The laws it offers are listed
/// in one place, [`registry`].
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SyncControllerN<const N: usize> {
    states: States<N>,
    /// The selected law with its parameters as last validated; validated again only when a
    /// value differs (a cache of the parameter values, not a state: not saved).
    active: Option<Active<N>>,
    /// eps and e could not be formed at the last output (logged once per episode).
    diagnostics_failed: bool,
    /// A step has used a reference that passes the guard of `coupling = inverse_reference`:
    /// the start-up hold (see [`SyncControllerN::startup_hold`]) is over. Saved with the state.
    reference_seen: bool,
    /// The start-up hold has been logged (once per instance).
    hold_logged: bool,
}

/// The P-R-R controller, n = 3 (modelIdentifier `SyncController`).
pub type SyncController = SyncControllerN<N>;

/// Ring neighbours of joint index `i` (0-based) of `n`: i - 1, i, i + 1.
fn ring(i: usize, n: usize) -> [usize; 3] {
    [(i + n - 1) % n, i, (i + 1) % n]
}

fn law_error(e: LawError) -> ModelError {
    ModelError::error(format!("SyncController: {e}"))
}

impl<const N: usize> SyncControllerN<N> {
    fn signals(v: &Store) -> Signals<N> {
        Signals {
            q_ref: v.reals_at(Vr::<N>::Q_REF.first),
            v_ref: v.reals_at(Vr::<N>::V_REF.first),
            a_ref: v.reals_at(Vr::<N>::A_REF.first),
            q: v.reals_at(Vr::<N>::Q.first),
            v: v.reals_at(Vr::<N>::V.first),
        }
    }

    /// The selected law with its parameters, validated only if they changed since the last
    /// call.
    fn refresh(&mut self, v: &Store) -> Result<Active<N>, LawError> {
        let a = self.active_now(v)?;
        self.active = Some(a);
        Ok(a)
    }

    /// The selected law with its current parameters: the cached set if the values are the
    /// same, else the values validated.
    fn active_now(&self, v: &Store) -> Result<Active<N>, LawError> {
        Active::select(v.int(Vr::<N>::LAW), self.active, v)
    }

    fn output_of(&self, a: &Active<N>, v: &Store) -> Result<Output<N>, LawError> {
        a.output(&self.states, &Self::signals(v))
    }

    /// The start-up case of `coupling = inverse_reference` (s_i = 1/q_ref_i, eq. 23): a master
    /// that starts the inputs at 0 (fmpy's `simulate_ssp`, Simulink's FMU block) gives
    /// q_ref_i = 0 exactly until its first exchange. Until a step has used references that all
    /// pass the guard, references that are below it only by being exactly 0 hold the coupling
    /// of the inputs' start values, s_i = 1/Q_START, s' = s'' = 0 (one warning). A nonzero
    /// reference below the guard, or any after such a step, is the law's error, as always. A
    /// master that sets the references before the first step never gets here, so its results
    /// are unchanged. Returns the first joint at 0.
    fn startup_hold(&self, v: &Store) -> Option<(usize, f64)> {
        if self.reference_seen
            || Coupling::try_from(v.int(Vr::<N>::COUPLING)) != Ok(Coupling::InverseReference)
        {
            return None;
        }
        let q_ref_min = v.real(Vr::<N>::Q_REF_MIN);
        let q_ref: [f64; N] = v.reals_at(Vr::<N>::Q_REF.first);
        let below = |q: f64| !(q.abs() >= q_ref_min && q != 0.0);
        // A NaN or a nonzero reference below the guard is no start-up case: the law's error.
        if q_ref.iter().any(|&q| below(q) && q != 0.0) {
            return None;
        }
        (0..N).find(|&i| q_ref[i] == 0.0).map(|i| (i + 1, q_ref[i]))
    }

    /// The law to evaluate now: the selected one, or during the start-up hold the same law
    /// with the start values' coupling (logged once through `log`).
    fn law_now(&mut self, v: &Store, log: impl FnOnce(&str)) -> Result<Active<N>, LawError> {
        let a = self.refresh(v)?;
        let Some((joint, q)) = self.startup_hold(v) else {
            return Ok(a);
        };
        if !self.hold_logged {
            self.hold_logged = true;
            log(&format!(
                "SyncController: start-up: the reference of joint {joint} is {q} m, below q_ref_min = {} m, before any valid one (a master that starts the inputs at 0): the inverse-reference coupling is held at the start values' s_i = 1/{} m until a step has valid references; a reference below the guard after that, or a nonzero one before, is an error",
                v.real(Vr::<N>::Q_REF_MIN),
                defaults::Q_START
            ));
        }
        a.with_coupling(SyncCoupling::constant([1.0 / defaults::Q_START; N]))
    }

    /// The outputs of the selected law at the current signals (no state change). eps and e
    /// that cannot be formed are an error here (the FMU outputs tau all the same, see
    /// `calculate`).
    pub fn output(&self, v: &Store) -> Result<LawOutput<N>, LawError> {
        let a = self.active_now(v)?;
        let out = self.output_of(&a, v)?;
        let d = out.diagnostics?;
        Ok(LawOutput {
            tau: out.tau,
            eps: d.eps,
            e: d.e,
        })
    }

    /// Advance the selected law's states over `h` with the signals held.
    pub fn advance(&mut self, v: &Store, h: f64) -> Result<(), LawError> {
        let a = self.refresh(v)?;
        a.advance(&mut self.states, &Self::signals(v), h)
    }
}

/// Value references of every parameter (the knowns of initialization mode besides inputs).
fn parameters<const N: usize>() -> std::ops::Range<u32> {
    Vr::<N>::LAW..Vr::<N>::COUNT
}

/// The inputs `tau_i` depends on directly: q_ref, v_ref, q, v of joint i and its ring
/// neighbours (eq. 6-11), and a_ref of joint i only (through u' and s'').
fn tau_dependencies<const N: usize>(i: usize) -> Vec<u32> {
    type R<const N: usize> = Vr<N>;
    let mut deps: Vec<u32> = ring(i, N)
        .iter()
        .flat_map(|&j| [R::<N>::Q_REF, R::<N>::V_REF, R::<N>::Q, R::<N>::V].map(|f| f.at(j)))
        .collect();
    deps.push(Vr::<N>::A_REF.at(i));
    deps
}

/// The table for `N` joints, with the outputs' exact dependencies.
fn variables<const N: usize>() -> Vec<Variable> {
    type R<const N: usize> = Vr<N>;
    let mut v = table::variables(ROWS, N);
    for i in 0..N {
        // Direct feedthrough, declared exactly (ModelStructure/Outputs/@dependencies); in
        // initialization also on the parameters (the law and its gains).
        let deps = tau_dependencies::<N>(i);
        let tau = &mut v[R::<N>::TAU.at(i) as usize];
        *tau = tau
            .clone()
            .depends_on(deps.clone())
            .initial_depends_on(deps.into_iter().chain(parameters::<N>()));
        let (a, b) = (i, (i + 1) % N);
        let inputs = [
            R::<N>::Q_REF.at(a),
            R::<N>::Q.at(a),
            R::<N>::Q_REF.at(b),
            R::<N>::Q.at(b),
        ];
        let coupling = [R::<N>::COUPLING, R::<N>::S.at(a), R::<N>::S.at(b)];
        let eps = &mut v[R::<N>::EPS.at(i) as usize];
        *eps = eps
            .clone()
            .depends_on(inputs)
            .initial_depends_on(inputs.into_iter().chain(coupling));
        let inputs = [R::<N>::Q_REF.at(a), R::<N>::Q.at(a)];
        let e = &mut v[R::<N>::E.at(i) as usize];
        *e = e
            .clone()
            .depends_on(inputs)
            .initial_depends_on(inputs.into_iter().chain([
                R::<N>::COUPLING,
                R::<N>::S.at(a),
                R::<N>::BETA,
            ]));
    }
    v
}

/// The largest number of joints a controller is made for (the FMI 3.0 structural parameter
/// `n` has the range 2..=MAX_JOINTS).
pub const MAX_JOINTS: usize = 16;

/// `(n, "SyncController<n>", description)` for an n-actuator manipulator.
macro_rules! variant_n {
    ($n:literal) => {
        (
            $n,
            concat!("SyncController", $n),
            concat!(
                "Synchronized (cross-coupled) control of a ",
                $n,
                "-actuator parallel manipulator (Sun, Ren, Mills et al., IJRR 2006, eq. 6-12), with PID and adaptive (Slotine-Li) laws for comparison"
            ),
        )
    };
}

/// The controllers for every n in 2..=[`MAX_JOINTS`]: (n, modelIdentifier, description).
/// n = 3 is the P-R-R's `SyncController`; `cargo xtask fmu` packs n = 2, 3, 4, 6 as FMI 2.0
/// FMUs, the others are in-process models (and for an FMI 3.0 adapter that picks n at run
/// time).
const VARIANTS: &[(usize, &str, &str)] = &[
    (
        2,
        "SyncController2",
        "Synchronized (cross-coupled) control of a 2-actuator parallel manipulator or dual-drive gantry (Sun, Ren, Mills et al., IJRR 2006, eq. 6-12), with PID and adaptive (Slotine-Li) laws for comparison",
    ),
    (
        3,
        "SyncController",
        "Synchronized (cross-coupled) control of a 3-actuator parallel manipulator (Sun, Ren, Mills et al., IJRR 2006, eq. 6-12), with PID and adaptive (Slotine-Li) laws for comparison",
    ),
    variant_n!(4),
    variant_n!(5),
    variant_n!(6),
    variant_n!(7),
    variant_n!(8),
    variant_n!(9),
    variant_n!(10),
    variant_n!(11),
    variant_n!(12),
    variant_n!(13),
    variant_n!(14),
    variant_n!(15),
    variant_n!(16),
];

const fn variant(n: usize) -> (&'static str, &'static str) {
    let mut k = 0;
    while k < VARIANTS.len() {
        if VARIANTS[k].0 == n {
            return (VARIANTS[k].1, VARIANTS[k].2);
        }
        k += 1;
    }
    panic!("a SyncController has 2 to MAX_JOINTS = 16 joints")
}

impl<const N: usize> Model for SyncControllerN<N> {
    const MODEL_IDENTIFIER: &'static str = variant(N).0;

    fn info() -> ModelInfo {
        ModelInfo {
            model_name: Self::MODEL_IDENTIFIER,
            description: variant(N).1,
            author: "syncfmu developers",
            version: env!("CARGO_PKG_VERSION"),
            license: Some(env!("CARGO_PKG_LICENSE")),
            copyright: None,
            capabilities: fmu_core::Capabilities::ALL,
            start_time: 0.0,
            stop_time: None,
            step_size: 1e-3,
            variables: variables::<N>(),
            enum_types: vec![],
        }
    }

    fn new(_values: &Store) -> Self {
        Self::default()
    }

    fn initialize(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        *self = Self::default();
        self.refresh(ctx.values).map(|_| ()).map_err(law_error)
    }

    fn calculate(&mut self, ctx: &mut Context) -> Result<(), ModelError> {
        let logger = &*ctx;
        let a = self
            .law_now(logger.values, |m| logger.log_warning(m))
            .map_err(law_error)?;
        let out = self.output_of(&a, ctx.values).map_err(law_error)?;
        ctx.values.set_reals_at(Vr::<N>::TAU.first, &out.tau);
        // A diagnostic never blocks the control output (PID, adaptive: eps and e are only
        // reported); while they cannot be formed they read 0, and the log says why, once.
        let d = match out.diagnostics {
            Ok(d) => {
                self.diagnostics_failed = false;
                d
            }
            Err(e) => {
                if !self.diagnostics_failed {
                    ctx.log_warning(&format!(
                        "SyncController: eps and e cannot be formed ({e}); tau is output all the same, eps and e read 0 until they can"
                    ));
                }
                self.diagnostics_failed = true;
                crate::laws::Diagnostics {
                    eps: [0.0; N],
                    e: [0.0; N],
                }
            }
        };
        ctx.values.set_reals_at(Vr::<N>::EPS.first, &d.eps);
        ctx.values.set_reals_at(Vr::<N>::E.first, &d.e);
        Ok(())
    }

    fn do_step(&mut self, ctx: &mut Context, h: f64) -> Result<(), ModelError> {
        let logger = &*ctx;
        let held = self.startup_hold(logger.values).is_some();
        let a = self
            .law_now(logger.values, |m| logger.log_warning(m))
            .map_err(law_error)?;
        a.advance(&mut self.states, &Self::signals(ctx.values), h)
            .map_err(law_error)?;
        self.reference_seen |= !held;
        Ok(())
    }

    fn save(&self, out: &mut Vec<f64>) {
        self.states.save(out);
        out.push(if self.reference_seen { 1.0 } else { 0.0 });
    }

    fn restore(&mut self, _values: &Store, d: &[f64], _at: &Restored) -> Result<(), String> {
        let len = States::<N>::LEN;
        if d.len() != len + 1 {
            return Err(format!("{} numbers, expected {}", d.len(), len + 1));
        }
        let (d, seen) = d.split_at(len);
        if let Some(x) = d.iter().find(|x| !x.is_finite()) {
            return Err(format!(
                "a controller state (integral or estimate) is {x}, not a finite number"
            ));
        }
        let reference_seen = match seen[0] {
            0.0 => false,
            1.0 => true,
            x => return Err(format!("the start-up flag is {x}, not 0 or 1")),
        };
        self.states.restore(d);
        self.reference_seen = reference_seen;
        Ok(())
    }
}
