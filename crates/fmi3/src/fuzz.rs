//! A randomized, seeded fuzzer of the FMI 3.0 C API of one FMU (feature `fuzz`, for tests).
//!
//! [`run`] makes random calls of the Co-Simulation functions through an [`Api`] table (the
//! symbols `export_fmu3!` emitted, see [`fuzz_api!`](crate::fuzz_api)), called in-process:
//! life-cycle calls in and out of order, configuration mode with `n` in and out of its range
//! (and with wrong value references and nValues), the typed getters and setters with random
//! lists of value references (valid, unknown, duplicated, `time`, `n`), right and wrong
//! nValues and typical, out-of-range, non-finite, denormal and huge values, steps with
//! typical, tiny, huge, negative, NaN sizes and wrong communication points, FMU states saved
//! (new or into an existing one), restored, freed, serialized, deserialized as they are,
//! truncated, bit-flipped, crafted under a recomputed checksum, with another `n` in the
//! header, and saved under another `n` (buffers outlive reconfigurations and instances).
//! It asserts, naming the seed and the call:
//! - no panic crosses: no fmi3Fatal at all (the adapter turns a contained panic into one);
//! - only fmi3OK, fmi3Warning, fmi3Discard (from fmi3DoStep only) and fmi3Error;
//! - no fmi3OK with a non-finite Float64 value; after a step, every output is read;
//! - fmi3Terminate answers fmi3OK where the state machine allows it, fmi3Reset always, and
//!   fmi3FreeInstance returns, in every state a sequence reached;
//! - no hang: a call that does not return within 10 s aborts the test with the seed;
//! - consistency: after a refused call (a sample of them), every value the getters give and
//!   the serialized FMU state are what they were before it; a setter that succeeded reads
//!   back what it set (the last of duplicates); fmi3SetFMUState gives back the state saved;
//!   an unedited buffer deserializes to the state it was serialized from; `n` after
//!   configuration mode is the one set there; a step's out-arguments are right.
//!
//! The RNG, the values, the buffer edits and the bookkeeping are the version-neutral
//! [`fmu_core::fuzz`], shared with the FMI 2.0 fuzzer `fmi2::fuzz`.
#![allow(unsafe_code)] // calls the FMI boundary: every unsafe block has a `// SAFETY:` comment

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};
use std::time::Duration;

pub use fmu_core::fuzz::{self, Report, announce, seed_from_env};
use fmu_core::fuzz::{Outcome, Tally, Watchdog, same_state, special};
use fmu_core::{Causality, Variable};

use crate::Fmu3;
use crate::layout::{AxisLayout, Kind};
use crate::testing::{LogSink, capture};
use crate::types::fmi3Status::{self, *};
use crate::types::*;

/// `unsafe extern "C" fn(args) -> ret` shorthand for the table.
macro_rules! cfn {
    ($($a:ty),* => $r:ty) => { unsafe extern "C" fn($($a),*) -> $r };
}

/// A typed getter (`fmi3GetFloat64`, ..).
pub type GetFn<T> = cfn!(fmi3Instance, *const u32, usize, *mut T, usize => fmi3Status);
/// A typed setter (`fmi3SetFloat64`, ..).
pub type SetFn<T> = cfn!(fmi3Instance, *const u32, usize, *const T, usize => fmi3Status);

/// The FMI 3.0 functions of one FMU the fuzzer calls, as function pointers.
#[allow(missing_docs)]
pub struct Api {
    pub instantiate: cfn!(fmi3String, fmi3String, fmi3String, bool, bool, bool, bool, *const u32, usize, fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3IntermediateUpdateCallback => fmi3Instance),
    pub free_instance: unsafe extern "C" fn(fmi3Instance),
    pub set_debug_logging: cfn!(fmi3Instance, bool, usize, *const fmi3String => fmi3Status),
    pub enter_configuration_mode: cfn!(fmi3Instance => fmi3Status),
    pub exit_configuration_mode: cfn!(fmi3Instance => fmi3Status),
    pub enter_initialization_mode: cfn!(fmi3Instance, bool, f64, f64, bool, f64 => fmi3Status),
    pub exit_initialization_mode: cfn!(fmi3Instance => fmi3Status),
    pub terminate: cfn!(fmi3Instance => fmi3Status),
    pub reset: cfn!(fmi3Instance => fmi3Status),
    pub enter_event_mode: cfn!(fmi3Instance => fmi3Status),
    pub get_float64: GetFn<f64>,
    pub set_float64: SetFn<f64>,
    pub get_int32: GetFn<i32>,
    pub set_int32: SetFn<i32>,
    pub get_int64: GetFn<i64>,
    pub set_int64: SetFn<i64>,
    pub get_uint64: GetFn<u64>,
    pub set_uint64: SetFn<u64>,
    pub get_boolean: GetFn<bool>,
    pub set_boolean: SetFn<bool>,
    pub get_float32: GetFn<f32>,
    pub do_step: cfn!(fmi3Instance, f64, f64, bool, *mut bool, *mut bool, *mut bool, *mut f64 => fmi3Status),
    pub get_fmu_state: cfn!(fmi3Instance, *mut fmi3FMUState => fmi3Status),
    pub set_fmu_state: cfn!(fmi3Instance, fmi3FMUState => fmi3Status),
    pub free_fmu_state: cfn!(fmi3Instance, *mut fmi3FMUState => fmi3Status),
    pub serialized_fmu_state_size: cfn!(fmi3Instance, fmi3FMUState, *mut usize => fmi3Status),
    pub serialize_fmu_state: cfn!(fmi3Instance, fmi3FMUState, *mut u8, usize => fmi3Status),
    pub deserialize_fmu_state: cfn!(fmi3Instance, *const u8, usize, *mut fmi3FMUState => fmi3Status),
    /// The Model Exchange functions, for an FMU that has Model Exchange.
    pub me: Option<MeApi>,
}

/// The fmi3 Model Exchange functions of an FMU (see [`fuzz_api!`](crate::fuzz_api)), each
/// named after its function (fmi3EnterEventMode is in [`Api`]).
#[allow(missing_docs)]
pub struct MeApi {
    pub instantiate: cfn!(fmi3String, fmi3String, fmi3String, bool, bool, fmi3InstanceEnvironment, fmi3LogMessageCallback => fmi3Instance),
    pub enter_continuous_time_mode: cfn!(fmi3Instance => fmi3Status),
    pub update_discrete_states: cfn!(fmi3Instance, *mut bool, *mut bool, *mut bool, *mut bool, *mut bool, *mut f64 => fmi3Status),
    pub completed_integrator_step: cfn!(fmi3Instance, bool, *mut bool, *mut bool => fmi3Status),
    pub set_time: cfn!(fmi3Instance, f64 => fmi3Status),
    pub set_continuous_states: cfn!(fmi3Instance, *const f64, usize => fmi3Status),
    pub get_continuous_state_derivatives: cfn!(fmi3Instance, *mut f64, usize => fmi3Status),
    pub get_event_indicators: cfn!(fmi3Instance, *mut f64, usize => fmi3Status),
    pub get_continuous_states: cfn!(fmi3Instance, *mut f64, usize => fmi3Status),
    pub get_nominals_of_continuous_states: cfn!(fmi3Instance, *mut f64, usize => fmi3Status),
    pub get_number_of_event_indicators: cfn!(fmi3Instance, *mut usize => fmi3Status),
    pub get_number_of_continuous_states: cfn!(fmi3Instance, *mut usize => fmi3Status),
}

/// The [`Api`] of the `fmi3*` functions in scope (those `export_fmu3!` emitted).
#[macro_export]
macro_rules! fuzz_api {
    (model_exchange) => {
        $crate::fuzz::Api {
            me: Some($crate::fuzz::MeApi {
                instantiate: fmi3InstantiateModelExchange,
                enter_continuous_time_mode: fmi3EnterContinuousTimeMode,
                update_discrete_states: fmi3UpdateDiscreteStates,
                completed_integrator_step: fmi3CompletedIntegratorStep,
                set_time: fmi3SetTime,
                set_continuous_states: fmi3SetContinuousStates,
                get_continuous_state_derivatives: fmi3GetContinuousStateDerivatives,
                get_event_indicators: fmi3GetEventIndicators,
                get_continuous_states: fmi3GetContinuousStates,
                get_nominals_of_continuous_states: fmi3GetNominalsOfContinuousStates,
                get_number_of_event_indicators: fmi3GetNumberOfEventIndicators,
                get_number_of_continuous_states: fmi3GetNumberOfContinuousStates,
            }),
            ..$crate::fuzz_api!()
        }
    };
    () => {
        $crate::fuzz::Api {
            me: None,
            instantiate: fmi3InstantiateCoSimulation,
            free_instance: fmi3FreeInstance,
            set_debug_logging: fmi3SetDebugLogging,
            enter_configuration_mode: fmi3EnterConfigurationMode,
            exit_configuration_mode: fmi3ExitConfigurationMode,
            enter_initialization_mode: fmi3EnterInitializationMode,
            exit_initialization_mode: fmi3ExitInitializationMode,
            terminate: fmi3Terminate,
            reset: fmi3Reset,
            enter_event_mode: fmi3EnterEventMode,
            get_float64: fmi3GetFloat64,
            set_float64: fmi3SetFloat64,
            get_int32: fmi3GetInt32,
            set_int32: fmi3SetInt32,
            get_int64: fmi3GetInt64,
            set_int64: fmi3SetInt64,
            get_uint64: fmi3GetUInt64,
            set_uint64: fmi3SetUInt64,
            get_boolean: fmi3GetBoolean,
            set_boolean: fmi3SetBoolean,
            get_float32: fmi3GetFloat32,
            do_step: fmi3DoStep,
            get_fmu_state: fmi3GetFMUState,
            set_fmu_state: fmi3SetFMUState,
            free_fmu_state: fmi3FreeFMUState,
            serialized_fmu_state_size: fmi3SerializedFMUStateSize,
            serialize_fmu_state: fmi3SerializeFMUState,
            deserialize_fmu_state: fmi3DeserializeFMUState,
        }
    };
}

/// The fuzz test of one FMI 3.0 FMU, shared by every FMU's `tests/fuzz.rs`: `calls` calls
/// (see [`fmu_core::fuzz::check`] for the seed, the report and what is asserted of it), and
/// the consistency checks asserted to have run.
pub fn check<F: Fmu3>(api: &Api, package: &str, calls: usize) -> Report {
    let r = fuzz::check(
        F::MODEL_IDENTIFIER,
        package,
        "fmi3DeserializeFMUState",
        calls,
        |seed| run::<F>(api, calls, seed),
    );
    assert!(
        r.unchanged_checks > calls / 200 && r.readback_checks > calls / 200,
        "{r}"
    );
    if F::AXES.is_structural() {
        assert!(r.stepped_with.len() >= 5, "{r}");
    }
    if api.me.is_some() {
        me_calls_answered(&r);
    }
    r
}

/// Every Model Exchange function was called, answered fmi3OK at least [`ME_COVERAGE`] times
/// and refused as often (the fuzzer reached each mode it is allowed in and each guard).
fn me_calls_answered(r: &Report) {
    for func in ME_FUNCTIONS {
        let [ok, _, _, error] = me_statuses(r, func);
        assert!(
            ok >= ME_COVERAGE && error >= ME_COVERAGE,
            "{func}: {ok} OK, {error} Error after {} calls\n{r}",
            r.calls
        );
    }
}

/// Whether [`me_calls_answered`] holds.
fn me_covered(r: &Report) -> bool {
    ME_FUNCTIONS.iter().all(|func| {
        let [ok, _, _, error] = me_statuses(r, func);
        ok >= ME_COVERAGE && error >= ME_COVERAGE
    })
}

/// The OK, Warning, Discard and Error counts of `func`.
fn me_statuses(r: &Report, func: &str) -> [usize; 4] {
    r.statuses.get(func).copied().unwrap_or_default()
}

/// How often each Model Exchange function must have been answered OK and refused.
const ME_COVERAGE: usize = 10;

/// At most this many times the requested calls are made to reach [`ME_COVERAGE`].
const ME_CALLS_FACTOR: usize = 4;

/// The Model Exchange functions [`run`] calls.
const ME_FUNCTIONS: [&str; 11] = [
    "fmi3EnterContinuousTimeMode",
    "fmi3UpdateDiscreteStates",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
];

/// Where the engine's bytes start in a serialized FMI 3.0 state (after magic and `n`).
const ENGINE_AT: usize = 16;

/// The bits of a value, for comparing reads (NaN included).
trait Bits: Copy + Default {
    fn bits(self) -> u64;
}
impl Bits for f64 {
    fn bits(self) -> u64 {
        self.to_bits()
    }
}
impl Bits for i32 {
    fn bits(self) -> u64 {
        self as u64
    }
}
impl Bits for i64 {
    fn bits(self) -> u64 {
        self as u64
    }
}
impl Bits for u64 {
    fn bits(self) -> u64 {
        self
    }
}
impl Bits for f32 {
    fn bits(self) -> u64 {
        self.to_bits() as u64
    }
}
impl Bits for bool {
    fn bits(self) -> u64 {
        self as u64
    }
}

/// What the getters and fmi3SerializeFMUState show of an instance (for "nothing changed").
#[derive(PartialEq, Debug)]
struct Seen {
    reads: Vec<(&'static str, u32, fmi3Status, Vec<u64>)>,
    state: Option<Vec<u8>>,
}

/// A saved FMU state with what it was saved at.
struct Saved {
    ptr: fmi3FMUState,
    t: f64,
    n: usize,
    bytes: Option<Vec<u8>>,
}

struct Fuzzer<'a, F: Fmu3> {
    api: &'a Api,
    tally: Tally,
    sink: &'a LogSink,
    token: CString,
    c: fmi3Instance,
    /// The variables for the instance's `n` and the flat table behind them.
    layout: AxisLayout,
    flat: Vec<Variable>,
    start_time: f64,
    /// The time the FMU should be at (tracked from the calls' results).
    t: f64,
    /// `n` as set in configuration mode (what fmi3ExitConfigurationMode must apply).
    pending_n: usize,
    states: Vec<Saved>,
    /// Serialized states with their time and `n` (kept over instances and reconfigurations).
    buffers: Vec<(Vec<u8>, f64, usize)>,
    /// A state for the observer's reads.
    scratch: fmi3FMUState,
    /// fmi3DoStep calls in a row that did not return fmi3OK.
    failed_steps: usize,
    /// The live instance is a Model Exchange one: most of its steps are ME calls.
    me_instance: bool,
    /// The numbers of continuous states and event indicators (Model Exchange).
    nx: usize,
    nz: usize,
    _fmu: std::marker::PhantomData<F>,
}

impl<F: Fmu3> Fuzzer<'_, F> {
    fn fail(&self, what: &str) -> ! {
        self.tally.fail(what, &self.sink.text())
    }

    fn call0(&self, f: cfn!(fmi3Instance => fmi3Status)) -> fmi3Status {
        // SAFETY: `self.c` is a live instance of this FMU (never called without one).
        unsafe { f(self.c) }
    }

    /// Count and check one status.
    fn status(&mut self, func: &'static str, s: fmi3Status) -> fmi3Status {
        let k = match s {
            fmi3OK => Ok(Outcome::Ok),
            fmi3Warning => Ok(Outcome::Warning),
            fmi3Discard => Ok(Outcome::Discard),
            fmi3Error => Ok(Outcome::Error),
            fmi3Fatal => Err("fmi3Fatal (a contained panic?)"),
        };
        let sink = self.sink;
        (self.tally).status(func, k, func == "fmi3DoStep", || sink.text());
        s
    }

    fn n(&self) -> usize {
        self.layout.n
    }

    fn set_layout(&mut self, n: usize) {
        if n != self.n() {
            let info = F::info(n);
            self.layout = AxisLayout::new(F::ROWS, n, &info.variables);
            self.flat = info.variables;
        }
    }

    fn instantiate(&mut self) {
        let token = if self.tally.rng.u32(0..30) == 0 {
            c"{not-the-token}".to_owned()
        } else {
            self.token.clone()
        };
        let name = if self.tally.rng.u32(0..30) == 0 {
            c""
        } else {
            c"fuzz"
        };
        let logging = self.tally.rng.bool();
        // Model Exchange for a quarter of the instances of an FMU that has it.
        let me = self
            .api
            .me
            .as_ref()
            .filter(|_| self.tally.rng.u32(0..4) == 0);
        let c = match me {
            // SAFETY: valid NUL-terminated strings; the sink outlives the instance.
            Some(me) => unsafe {
                (me.instantiate)(
                    name.as_ptr(),
                    token.as_ptr(),
                    c"/tmp".as_ptr(),
                    false,
                    logging,
                    self.sink.env(),
                    Some(capture),
                )
            },
            // SAFETY: as above.
            None => unsafe { self.instantiate_cs(name, &token, logging) },
        };
        self.tally.count_plain();
        if c.is_null() {
            return;
        }
        self.c = c;
        self.me_instance = me.is_some();
        self.set_layout(F::AXES.start());
        self.pending_n = self.n();
        self.t = self.start_time;
    }

    /// # Safety
    /// The sink outlives the instance.
    unsafe fn instantiate_cs(&self, name: &CStr, token: &CStr, logging: bool) -> fmi3Instance {
        // SAFETY: valid NUL-terminated strings; the sink outlives the instance (the caller).
        unsafe {
            (self.api.instantiate)(
                name.as_ptr(),
                token.as_ptr(),
                c"/tmp".as_ptr(),
                false,
                logging,
                false,
                false,
                null(),
                0,
                self.sink.env(),
                Some(capture),
                None,
            )
        }
    }

    /// fmi3Terminate (which must succeed where the state machine allows it), fmi3Reset
    /// (which must always succeed), the states freed, fmi3FreeInstance.
    fn free(&mut self) {
        self.sink.clear();
        let s = self.call0(self.api.terminate);
        if self.status("fmi3Terminate", s) != fmi3OK
            && !self
                .sink
                .text()
                .contains("fmi3Terminate: illegal call sequence")
        {
            self.fail("fmi3Terminate failed in a state where it is allowed");
        }
        if self.tally.rng.bool() {
            self.reset();
        }
        while let Some(mut st) = self.states.pop() {
            // SAFETY: a state made by this instance, freed once.
            let s = unsafe { (self.api.free_fmu_state)(self.c, &mut st.ptr) };
            if self.status("fmi3FreeFMUState", s) != fmi3OK || !st.ptr.is_null() {
                self.fail("fmi3FreeFMUState did not free a state");
            }
        }
        // SAFETY: the observer's state of this instance (or NULL), freed once.
        unsafe { (self.api.free_fmu_state)(self.c, &mut self.scratch) };
        // SAFETY: an instance of this FMU, freed once; its states were freed first.
        unsafe { (self.api.free_instance)(self.c) };
        self.tally.count_plain();
        self.c = null_mut();
    }

    fn reset(&mut self) {
        let s = self.call0(self.api.reset);
        if self.status("fmi3Reset", s) != fmi3OK {
            self.fail("fmi3Reset did not return fmi3OK");
        }
        self.t = self.start_time;
        self.pending_n = self.n();
    }

    /// A typed get of `vrs` with `nv` values; the values if OK (all finite for Float64).
    fn get<T: Bits>(&mut self, f: GetFn<T>, vrs: &[u32], nv: usize) -> (fmi3Status, Vec<T>) {
        let mut out = vec![T::default(); nv];
        let p = if self.tally.rng.u32(0..100) == 0 {
            null_mut()
        } else {
            out.as_mut_ptr()
        };
        // SAFETY: `vrs` and `out` have their lengths (or the values are NULL: refused).
        let s = unsafe { f(self.c, vrs.as_ptr(), vrs.len(), p, nv) };
        (s, out)
    }

    /// A typed set of `vrs` with `vals`.
    fn set<T: Bits>(&mut self, f: SetFn<T>, vrs: &[u32], vals: &[T]) -> fmi3Status {
        let p = if self.tally.rng.u32(0..100) == 0 {
            null()
        } else {
            vals.as_ptr()
        };
        // SAFETY: `vrs` and `vals` have their lengths (or the values are NULL: refused).
        unsafe { f(self.c, vrs.as_ptr(), vrs.len(), p, vals.len()) }
    }

    /// 0..=4 value references: mostly of variables of `kind`, sometimes any, duplicated,
    /// `time`, `n`, or unknown; with the element count they have (`None`: an unknown one).
    fn vrs(&mut self, kind: Kind) -> (Vec<u32>, Option<usize>) {
        let r = &mut self.tally.rng;
        let k = if r.u32(0..30) == 0 { 0 } else { r.usize(1..=4) };
        let of_kind: Vec<u32> = (self.layout.vars.iter())
            .filter(|v| v.kind == kind)
            .map(|v| v.vr)
            .collect();
        let last = self.layout.time_vr();
        let mut vrs: Vec<u32> = Vec::with_capacity(k);
        for _ in 0..k {
            let vr = match r.u32(0..30) {
                0 => last + r.u32(1..3),
                1 => [0, u32::MAX, last][r.usize(..3)],
                2 => r.u32(1..last),
                3 if !vrs.is_empty() => vrs[r.usize(..vrs.len())],
                _ if !of_kind.is_empty() => of_kind[r.usize(..of_kind.len())],
                _ => last,
            };
            vrs.push(vr);
        }
        let lens: Option<usize> = vrs.iter().map(|vr| self.len_of(*vr, kind)).sum();
        (vrs, lens)
    }

    /// The element count of `vr` in a call of `kind` (`None`: not such a variable).
    fn len_of(&self, vr: u32, kind: Kind) -> Option<usize> {
        if vr == self.layout.time_vr() && kind == Kind::Float64 {
            return Some(1);
        }
        let v = self.layout.var(vr)?;
        (v.kind == kind).then_some(v.len as usize)
    }

    /// nValues: mostly right, sometimes off by one or zero.
    fn n_values(&mut self, right: Option<usize>) -> usize {
        let right = right.unwrap_or(1);
        match self.tally.rng.u32(0..25) {
            0 => right + 1,
            1 => right.saturating_sub(1),
            2 => 0,
            _ => right,
        }
    }

    /// The flat variables of the elements of `vrs` (`None` for time and unknown ones),
    /// padded or cut to `nv`.
    fn elements(&self, vrs: &[u32], nv: usize) -> Vec<Option<&Variable>> {
        let mut e = Vec::with_capacity(nv);
        for vr in vrs {
            match self.layout.var(*vr) {
                Some(v) => e.extend((v.flat..v.flat + v.len).map(|k| self.flat.get(k as usize))),
                None => e.push(None),
            }
        }
        e.resize(nv, None);
        e
    }
}

// The typed calls.
impl<F: Fmu3> Fuzzer<'_, F> {
    fn get_float64(&mut self) {
        let (vrs, lens) = self.vrs(Kind::Float64);
        let nv = self.n_values(lens);
        let (s, out) = self.get(self.api.get_float64, &vrs, nv);
        if self.status("fmi3GetFloat64", s) == fmi3OK {
            if let Some(x) = out.iter().find(|x| !x.is_finite()) {
                self.fail(&format!(
                    "fmi3GetFloat64 of {vrs:?} returned fmi3OK with {x}"
                ));
            }
        }
    }

    /// Read every Float64 output (after a step, a restore): finite if OK.
    fn check_outputs(&mut self) {
        let (mut vrs, mut nv) = (Vec::new(), 0);
        for v in &self.layout.vars {
            let causality = self.flat[v.flat as usize].causality;
            if v.kind == Kind::Float64 && causality == Causality::Output {
                vrs.push(v.vr);
                nv += v.len as usize;
            }
        }
        let mut out = vec![0.0; nv];
        // SAFETY: arrays of their lengths.
        let s = unsafe {
            (self.api.get_float64)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), nv)
        };
        if self.status("fmi3GetFloat64", s) == fmi3OK {
            if let Some(x) = out.iter().find(|x| !x.is_finite()) {
                self.fail(&format!("fmi3OK with a non-finite output: {x}"));
            }
        }
    }

    fn set_float64(&mut self) {
        let (vrs, lens) = self.vrs(Kind::Float64);
        let nv = self.n_values(lens);
        let vals: Vec<f64> = (self.elements(&vrs, nv).into_iter())
            .map(|v| {
                let (start, range) = (v.and_then(|v| v.start), v.and_then(|v| v.min.zip(v.max)));
                let input = v.is_some_and(|v| v.causality == Causality::Input);
                (start, range, input)
            })
            .collect::<Vec<_>>()
            .into_iter()
            .map(|(s, r, i)| self.tally.real_value(s, r, i))
            .collect();
        self.setter(
            "fmi3SetFloat64",
            self.api.set_float64,
            self.api.get_float64,
            &vrs,
            &vals,
        );
    }

    fn set_ints(&mut self, kind: Kind) {
        let (vrs, lens) = self.vrs(kind);
        let nv = self.n_values(lens);
        let starts: Vec<Option<f64>> = (self.elements(&vrs, nv).into_iter())
            .map(|v| v.and_then(|v| v.start))
            .collect();
        let mut ints: Vec<i32> = starts.iter().map(|s| self.tally.int_value(*s)).collect();
        match kind {
            Kind::Boolean => {
                let vals: Vec<bool> = ints.iter().map(|x| x & 1 == 1).collect();
                let (g, s) = (self.api.get_boolean, self.api.set_boolean);
                self.setter("fmi3SetBoolean", s, g, &vrs, &vals);
            }
            Kind::Enumeration => {
                let mut vals: Vec<i64> = ints.drain(..).map(i64::from).collect();
                if let Some(x) = vals.first_mut().filter(|_| self.tally.rng.u32(0..10) == 0) {
                    *x = [i64::MAX, i64::MIN, 1 << 40][self.tally.rng.usize(..3)];
                }
                let (g, s) = (self.api.get_int64, self.api.set_int64);
                self.setter("fmi3SetInt64", s, g, &vrs, &vals);
            }
            _ => {
                let (g, s) = (self.api.get_int32, self.api.set_int32);
                self.setter("fmi3SetInt32", s, g, &vrs, &ints);
            }
        }
    }

    fn get_ints(&mut self, kind: Kind) {
        let (vrs, lens) = self.vrs(kind);
        let nv = self.n_values(lens);
        let s = match kind {
            Kind::Boolean => ("fmi3GetBoolean", self.get(self.api.get_boolean, &vrs, nv).0),
            Kind::Enumeration => ("fmi3GetInt64", self.get(self.api.get_int64, &vrs, nv).0),
            _ => ("fmi3GetInt32", self.get(self.api.get_int32, &vrs, nv).0),
        };
        self.status(s.0, s.1);
    }

    /// A set; if refused (a sample), nothing changed; if OK, the values read back are the
    /// ones set (for duplicates the last).
    fn setter<T: Bits>(
        &mut self,
        func: &'static str,
        set: SetFn<T>,
        get: GetFn<T>,
        vrs: &[u32],
        vals: &[T],
    ) {
        let watch = self.tally.rng.u32(0..4) == 0;
        let before = watch.then(|| self.observe());
        let s = self.set(set, vrs, vals);
        match self.status(func, s) {
            fmi3OK => self.read_back(func, get, vrs, vals),
            fmi3Error => {
                if let Some(b) = before {
                    self.unchanged(func, b);
                }
            }
            _ => {}
        }
    }

    fn read_back<T: Bits>(&mut self, func: &str, get: GetFn<T>, vrs: &[u32], vals: &[T]) {
        if vals.is_empty() || self.tally.rng.u32(0..3) != 0 {
            return;
        }
        let mut last = std::collections::BTreeMap::new();
        let mut pos = 0;
        for vr in vrs {
            let len = self.layout.var(*vr).map_or(1, |v| v.len as usize);
            for i in 0..len {
                last.insert((*vr, i), vals[pos].bits());
                pos += 1;
            }
        }
        let mut out = vec![T::default(); vals.len()];
        // SAFETY: arrays of their lengths.
        let s = unsafe { get(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) };
        self.tally.restart_clock();
        if s != fmi3OK {
            return;
        }
        self.tally.report.readback_checks += 1;
        let mut pos = 0;
        for vr in vrs {
            let len = self.layout.var(*vr).map_or(1, |v| v.len as usize);
            for i in 0..len {
                if out[pos].bits() != last[&(*vr, i)] {
                    self.fail(&format!("{func} of {vrs:?} returned fmi3OK, but element {i} of value reference {vr} reads back as {:#x}, not the {:#x} set", out[pos].bits(), last[&(*vr, i)]));
                }
                pos += 1;
            }
        }
    }
}

// The observer: what an instance shows, before and after a refused call.
impl<F: Fmu3> Fuzzer<'_, F> {
    /// Every variable read on its own, `n`, and the serialized state (not counted as calls).
    fn observe(&mut self) -> Seen {
        let mut reads = Vec::new();
        let vars: Vec<(u32, Kind, usize)> = (self.layout.vars.iter())
            .map(|v| (v.vr, v.kind, v.len as usize))
            .chain([(self.layout.time_vr(), Kind::Float64, 1)])
            .collect();
        for (vr, kind, len) in vars {
            let (name, s, bits) = match kind {
                Kind::Float64 => self.read("Float64", self.api.get_float64, vr, len),
                Kind::Int32 => self.read("Int32", self.api.get_int32, vr, len),
                Kind::Enumeration => self.read("Int64", self.api.get_int64, vr, len),
                Kind::Boolean => self.read("Boolean", self.api.get_boolean, vr, len),
            };
            reads.push((name, vr, s, bits));
        }
        if F::AXES.is_structural() {
            let (name, s, bits) = self.read("UInt64", self.api.get_uint64, 0, 1);
            reads.push((name, 0, s, bits));
        }
        let state = self.state_bytes();
        self.tally.restart_clock();
        Seen { reads, state }
    }

    fn read<T: Bits>(
        &mut self,
        name: &'static str,
        f: GetFn<T>,
        vr: u32,
        len: usize,
    ) -> (&'static str, fmi3Status, Vec<u64>) {
        let mut out = vec![T::default(); len];
        // SAFETY: one value reference, `len` writable values.
        let s = unsafe { f(self.c, &vr, 1, out.as_mut_ptr(), len) };
        let bits = if s == fmi3OK {
            out.iter().map(|x| x.bits()).collect()
        } else {
            Vec::new()
        };
        (name, s, bits)
    }

    /// The current state, serialized through the observer's state (`None` where
    /// fmi3GetFMUState is refused).
    fn state_bytes(&mut self) -> Option<Vec<u8>> {
        // SAFETY: the scratch slot is NULL or a state of this instance.
        if unsafe { (self.api.get_fmu_state)(self.c, &mut self.scratch) } != fmi3OK {
            return None;
        }
        self.serialized(self.scratch)
    }

    /// The bytes of a state of this instance (`None` if refused).
    fn serialized(&self, st: fmi3FMUState) -> Option<Vec<u8>> {
        let mut size = 0usize;
        // SAFETY: a state of this instance; `size` writable.
        if unsafe { (self.api.serialized_fmu_state_size)(self.c, st, &mut size) } != fmi3OK {
            return None;
        }
        let mut b = vec![0u8; size];
        // SAFETY: `b` has `size` writable bytes.
        let s = unsafe { (self.api.serialize_fmu_state)(self.c, st, b.as_mut_ptr(), size) };
        (s == fmi3OK).then_some(b)
    }

    /// After the refused call `func`: what the instance shows must be what it showed before.
    fn unchanged(&mut self, func: &str, before: Seen) {
        let after = self.observe();
        self.tally.report.unchanged_checks += 1;
        if let Some((b, a)) = before.reads.iter().zip(&after.reads).find(|(b, a)| b != a) {
            self.fail(&format!("{func} was refused but changed what fmi3Get{} of value reference {} gives: {:?} before, {:?} after", b.0, b.1, (b.2, &b.3), (a.2, &a.3)));
        }
        if before.reads.len() != after.reads.len() || before.state != after.state {
            self.fail(&format!(
                "{func} was refused but changed the serialized FMU state"
            ));
        }
    }
}

// Life cycle, configuration and steps.
impl<F: Fmu3> Fuzzer<'_, F> {
    fn lifecycle(&mut self) {
        let watch = self.tally.rng.u32(0..4) == 0;
        let before = watch.then(|| self.observe());
        let (func, s) = match self.tally.rng.u32(0..6) {
            0 | 1 => self.enter_initialization_mode(),
            2 | 3 => (
                "fmi3ExitInitializationMode",
                self.call0(self.api.exit_initialization_mode),
            ),
            4 => ("fmi3Terminate", self.call0(self.api.terminate)),
            _ => ("fmi3EnterEventMode", self.call0(self.api.enter_event_mode)),
        };
        let s = self.status(func, s);
        // A failed exit of initialization mode may run the model and move to Error.
        if let Some(b) = before.filter(|_| s == fmi3Error && func != "fmi3ExitInitializationMode") {
            self.unchanged(func, b);
        }
    }

    fn enter_initialization_mode(&mut self) -> (&'static str, fmi3Status) {
        let r = &mut self.tally.rng;
        let start = [0.0, 0.0, 0.0, 0.1, -1.0, f64::NAN, 1e300, 5e-324][r.usize(..8)];
        let stop_defined = r.bool();
        let stop = start + [0.5, 1.0, 0.0, -1.0, f64::INFINITY, f64::NAN][r.usize(..6)];
        let (tol_defined, tol) = (r.bool(), special(r));
        // SAFETY: a live instance.
        let s = unsafe {
            (self.api.enter_initialization_mode)(
                self.c,
                tol_defined,
                tol,
                start,
                stop_defined,
                stop,
            )
        };
        if s == fmi3OK {
            self.t = start;
        }
        ("fmi3EnterInitializationMode", s)
    }

    /// Configuration mode: enter, set `n` (in and out of range, wrong value references and
    /// nValues), read it, exit; `n` after exit must be the one set.
    fn configuration(&mut self) {
        let watch = self.tally.rng.u32(0..4) == 0;
        let before = watch.then(|| self.observe());
        let (func, s) = match self.tally.rng.u32(0..10) {
            0..=2 => (
                "fmi3EnterConfigurationMode",
                self.call0(self.api.enter_configuration_mode),
            ),
            3..=6 => ("fmi3SetUInt64", self.set_n()),
            7 => {
                let (vrs, nv) = ([0, self.tally.rng.u32(0..3)], self.tally.rng.usize(0..3));
                (
                    "fmi3GetUInt64",
                    self.get(self.api.get_uint64, &vrs[..nv.min(2)], nv).0,
                )
            }
            _ => ("fmi3ExitConfigurationMode", self.exit_configuration_mode()),
        };
        if self.status(func, s) == fmi3Error {
            if let Some(b) = before {
                self.unchanged(func, b);
            }
        }
    }

    fn set_n(&mut self) -> fmi3Status {
        let r = &mut self.tally.rng;
        let n = match r.u32(0..10) {
            0..=6 => r.u64(2..=16),
            7 => [0, 1, 17, u64::MAX][r.usize(..4)],
            _ => r.u64(..),
        };
        let (vrs, vals): (Vec<u32>, Vec<u64>) = match r.u32(0..12) {
            0 => (vec![1], vec![n]),
            1 => (vec![0, 0], vec![r.u64(2..=16), n]),
            2 => (vec![0], vec![]),
            _ => (vec![0], vec![n]),
        };
        let s = self.set(self.api.set_uint64, &vrs, &vals);
        if s == fmi3OK {
            if let Some(&x) = vals.last() {
                self.pending_n = x as usize;
            }
        }
        s
    }

    fn exit_configuration_mode(&mut self) -> fmi3Status {
        let s = self.call0(self.api.exit_configuration_mode);
        if s == fmi3OK {
            let n = self.read_n();
            if n != self.pending_n {
                self.fail(&format!(
                    "fmi3ExitConfigurationMode: n = {} was set, the instance has n = {n}",
                    self.pending_n
                ));
            }
            self.set_layout(n);
        }
        s
    }

    fn read_n(&mut self) -> usize {
        if !F::AXES.is_structural() {
            return self.n();
        }
        let mut n = 0u64;
        // SAFETY: one value reference, one value.
        let s = unsafe { (self.api.get_uint64)(self.c, &0, 1, &mut n, 1) };
        if s != fmi3OK {
            self.fail("fmi3GetUInt64 of n refused outside configuration mode");
        }
        n as usize
    }

    fn do_step(&mut self) {
        let h = self.tally.step_size();
        let t = self.tally.communication_point(self.t);
        let invalid = !(h.is_finite() && h > 0.0 && t.is_finite() && (t + h).is_finite())
            || (t - self.t).abs() > 1e-6 * self.t.abs().max(1.0);
        let before = (invalid && self.tally.rng.u32(0..4) == 0).then(|| self.observe());
        let (mut event, mut term, mut early, mut last) = (true, false, true, f64::NAN);
        let outs = self.tally.rng.u32(0..10) != 0;
        let p = |x: &mut bool| if outs { x as *mut bool } else { null_mut() };
        let (pe, pt, pr) = (p(&mut event), p(&mut term), p(&mut early));
        let pl = if outs {
            &mut last as *mut f64
        } else {
            null_mut()
        };
        let no_set = self.tally.rng.bool();
        // SAFETY: a live instance; the out-pointers are NULL or writable.
        let s = unsafe { (self.api.do_step)(self.c, t, h, no_set, pe, pt, pr, pl) };
        let s = self.status("fmi3DoStep", s);
        if outs && (event || early) {
            self.fail("fmi3DoStep set eventHandlingNeeded or earlyReturn (no event mode)");
        }
        match s {
            fmi3OK => {
                self.tally.report.steps_ok += 1;
                if F::AXES.is_structural() {
                    self.tally.report.stepped_with.insert(self.n());
                }
                self.failed_steps = 0;
                self.t = t + h;
                if outs && (last != self.t || term) {
                    self.fail(&format!("fmi3DoStep from {t} by {h} returned fmi3OK with lastSuccessfulTime {last}, terminateSimulation {term}"));
                }
                self.check_outputs();
            }
            // A failed step is no request to end: none of these models ends by design.
            fmi3Discard if outs && term => self.fail(
                "fmi3DoStep returned fmi3Discard with terminateSimulation for a step that failed",
            ),
            _ => self.failed_steps += 1,
        }
        if let Some(b) = before.filter(|_| s == fmi3Error) {
            self.unchanged("fmi3DoStep", b);
        }
    }

    /// Back to stepping after a run of refused steps: reset, perhaps a new `n`, initialize.
    fn restart(&mut self) {
        self.failed_steps = 0;
        self.reset();
        if F::AXES.is_structural() && self.tally.rng.bool() {
            let s = self.call0(self.api.enter_configuration_mode);
            self.status("fmi3EnterConfigurationMode", s);
            let n = self.tally.rng.u64(2..=16);
            let s = self.set(self.api.set_uint64, &[0], &[n]);
            if self.status("fmi3SetUInt64", s) == fmi3OK {
                self.pending_n = n as usize;
            }
            let s = self.exit_configuration_mode();
            self.status("fmi3ExitConfigurationMode", s);
        }
        // SAFETY: a live instance.
        let s =
            unsafe { (self.api.enter_initialization_mode)(self.c, false, 0.0, 0.0, false, 0.0) };
        if self.status("fmi3EnterInitializationMode", s) == fmi3OK {
            self.t = 0.0;
        }
        let s = self.call0(self.api.exit_initialization_mode);
        self.status("fmi3ExitInitializationMode", s);
        if let Some(me) = self.api.me.as_ref().filter(|_| self.me_instance) {
            self.settle_in_continuous_time_mode(me);
        }
    }

    /// From event mode after initialization: the event iteration, then continuous-time
    /// mode (mostly), where the integrator's calls are.
    fn settle_in_continuous_time_mode(&mut self, me: &MeApi) {
        let (mut flags, mut next) = ([false; 5], 0.0);
        let [a, b, c, d, e] = flags.each_mut();
        // SAFETY: a live instance; six writable out-arguments.
        let s = unsafe { (me.update_discrete_states)(self.c, a, b, c, d, e, &mut next) };
        self.status("fmi3UpdateDiscreteStates", s);
        if self.tally.rng.u32(0..4) != 0 {
            let s = self.call0(me.enter_continuous_time_mode);
            self.status("fmi3EnterContinuousTimeMode", s);
        }
    }

    fn unsupported(&mut self) {
        let cats = [
            c"logEvents".as_ptr(),
            c"logAll".as_ptr(),
            c"noSuchCategory".as_ptr(),
        ];
        let r = &mut self.tally.rng;
        let (n, on, vr) = (r.usize(0..=3), r.bool(), [r.u32(0..4)]);
        let (func, s) = match r.u32(0..3) {
            0 => ("fmi3SetDebugLogging", {
                // SAFETY: n of the 3 category strings.
                unsafe { (self.api.set_debug_logging)(self.c, on, n, cats.as_ptr()) }
            }),
            1 => (
                "fmi3GetFloat32",
                self.get(self.api.get_float32, &vr[..n.min(1)], n).0,
            ),
            _ => ("fmi3EnterEventMode", self.call0(self.api.enter_event_mode)),
        };
        self.status(func, s);
    }
}

// FMU states.
impl<F: Fmu3> Fuzzer<'_, F> {
    fn fmu_states(&mut self) {
        let k = (!self.states.is_empty()).then(|| self.tally.rng.usize(..self.states.len()));
        match (self.tally.rng.u32(0..6), k) {
            (0, _) => {
                let into = k.filter(|_| self.tally.rng.bool());
                self.get_state(into)
            }
            (1, Some(k)) => self.set_state(k),
            (2, Some(k)) => {
                let mut st = self.states.swap_remove(k);
                // SAFETY: a state of this instance, freed once.
                let s = unsafe { (self.api.free_fmu_state)(self.c, &mut st.ptr) };
                self.status("fmi3FreeFMUState", s);
            }
            (3, Some(k)) => self.serialize(k),
            _ if !self.buffers.is_empty() => self.deserialize(),
            _ => {}
        }
    }

    /// fmi3GetFMUState, new or into state `k`; the bytes recorded for fmi3SetFMUState.
    fn get_state(&mut self, into: Option<usize>) {
        if into.is_none() && self.states.len() >= 4 {
            return;
        }
        let mut st = into.map_or(null_mut(), |k| self.states[k].ptr);
        // SAFETY: a writable slot holding NULL or a state of this instance.
        let s = unsafe { (self.api.get_fmu_state)(self.c, &mut st) };
        if self.status("fmi3GetFMUState", s) != fmi3OK {
            return;
        }
        let bytes = self.serialized(st);
        self.tally.restart_clock();
        let saved = Saved {
            ptr: st,
            t: self.t,
            n: self.n(),
            bytes,
        };
        match into {
            Some(k) => self.states[k] = saved,
            None => self.states.push(saved),
        }
    }

    fn set_state(&mut self, k: usize) {
        let watch = self.tally.rng.u32(0..4) == 0;
        let before = watch.then(|| self.observe());
        // SAFETY: a state of this instance, not freed.
        let s = unsafe { (self.api.set_fmu_state)(self.c, self.states[k].ptr) };
        match self.status("fmi3SetFMUState", s) {
            fmi3OK => {
                self.t = self.states[k].t;
                let now = self.state_bytes();
                self.tally.restart_clock();
                if now.is_some() && now != self.states[k].bytes {
                    self.fail("fmi3SetFMUState did not restore the state saved");
                }
                self.check_outputs();
            }
            fmi3Error => {
                if let Some(b) = before {
                    self.unchanged("fmi3SetFMUState", b);
                }
            }
            _ => {}
        }
    }

    fn serialize(&mut self, k: usize) {
        let (st, t) = (self.states[k].ptr, self.states[k].t);
        let mut size = 0usize;
        // SAFETY: a state of this instance; `size` writable.
        let s = unsafe { (self.api.serialized_fmu_state_size)(self.c, st, &mut size) };
        if self.status("fmi3SerializedFMUStateSize", s) != fmi3OK {
            return;
        }
        let mut b = vec![0u8; size];
        let short = self.tally.rng.u32(0..20) == 0;
        let len = if short { size.saturating_sub(1) } else { size };
        // SAFETY: `b` has at least `len` writable bytes.
        let s = unsafe { (self.api.serialize_fmu_state)(self.c, st, b.as_mut_ptr(), len) };
        if self.status("fmi3SerializeFMUState", s) == fmi3OK {
            if short {
                self.fail("fmi3SerializeFMUState accepted a buffer of the wrong size");
            }
            if self.buffers.len() >= 4 {
                self.buffers.remove(self.tally.rng.usize(..4));
            }
            self.buffers.push((b, t, self.n()));
        }
    }

    /// Deserialize a saved buffer, as it is or edited, new or into a saved state; if the
    /// FMU accepts it, apply it. A refusal leaves the state it was to overwrite as it was.
    fn deserialize(&mut self) {
        let k = self.tally.rng.usize(..self.buffers.len());
        let (mut b, t, n) = self.buffers[k].clone();
        let mut edited = self.tally.edit(&mut b, ENGINE_AT);
        if self.tally.rng.u32(0..8) == 0 && b.len() >= ENGINE_AT {
            // The header's n rewritten, the engine's checksum still valid.
            b[8..16].copy_from_slice(&(self.n() as u64).to_le_bytes());
            edited |= n != self.n();
        }
        let into = (!self.states.is_empty() && self.tally.rng.bool())
            .then(|| self.tally.rng.usize(..self.states.len()));
        let mut st = into.map_or(null_mut(), |k| self.states[k].ptr);
        // SAFETY: `b` is readable for its length; `st` a writable slot holding NULL or a state.
        let s = unsafe { (self.api.deserialize_fmu_state)(self.c, b.as_ptr(), b.len(), &mut st) };
        if self.status("fmi3DeserializeFMUState", s) != fmi3OK {
            if let Some(k) = into {
                self.still_intact(k, st);
            }
            return;
        }
        if n != self.n() {
            self.fail(&format!(
                "fmi3DeserializeFMUState accepted a state of n = {n} into an instance of n = {}",
                self.n()
            ));
        }
        self.accepted(b, t, edited, st, into);
    }

    fn still_intact(&mut self, k: usize, st: fmi3FMUState) {
        let bytes = self.serialized(st);
        self.tally.restart_clock();
        // A state of another n (or any, in configuration mode) cannot be serialized by this
        // instance now: then the pointer only.
        let comparable = self.states[k].n == self.n() && bytes.is_some();
        if st != self.states[k].ptr || (comparable && bytes != self.states[k].bytes) {
            self.fail("a refused fmi3DeserializeFMUState changed the state it was given");
        }
    }

    fn accepted(
        &mut self,
        b: Vec<u8>,
        t: f64,
        edited: bool,
        st: fmi3FMUState,
        into: Option<usize>,
    ) {
        let bytes = self.serialized(st);
        self.tally.restart_clock();
        if edited {
            self.tally.report.edited_states_accepted += 1;
        } else if !bytes.as_ref().is_some_and(|x| same_state(x, &b, ENGINE_AT)) {
            let at = bytes
                .as_ref()
                .map(|x| x.iter().zip(&b).position(|(x, y)| x != y));
            self.fail(&format!("fmi3DeserializeFMUState of an unedited buffer of {} bytes gave another state (serialized again: {:?} bytes, first difference at {at:?})", b.len(), bytes.as_ref().map(|x| x.len())));
        }
        let saved = Saved {
            ptr: st,
            t,
            n: self.n(),
            bytes,
        };
        let k = match into {
            Some(k) => {
                self.states[k] = saved;
                k
            }
            None => {
                self.states.push(saved);
                self.states.len() - 1
            }
        };
        self.set_state(k);
        if self.states.len() > 4 {
            let mut st = self.states.swap_remove(k);
            // SAFETY: a state of this instance, freed once.
            let s = unsafe { (self.api.free_fmu_state)(self.c, &mut st.ptr) };
            self.status("fmi3FreeFMUState", s);
        }
    }

    fn one_call(&mut self) {
        if self.c.is_null() {
            return self.instantiate();
        }
        if self.failed_steps > 10 {
            return self.restart();
        }
        match self.tally.rng.u32(0..100) {
            0 => self.free(),
            1 => self.reset(),
            2..=8 => self.lifecycle(),
            9..=12 => self.configuration(),
            13..=30 => self.set_float64(),
            31..=42 => self.get_float64(),
            43..=51 => {
                let kind =
                    [Kind::Int32, Kind::Enumeration, Kind::Boolean][self.tally.rng.usize(..3)];
                if self.tally.rng.bool() {
                    self.set_ints(kind)
                } else {
                    self.get_ints(kind)
                }
            }
            52..=79 if self.me_instance && self.tally.rng.u32(0..4) != 0 => self.me_call(),
            52..=79 => self.do_step(),
            80..=91 => self.fmu_states(),
            92..=96 if self.api.me.is_some() => self.me_call(),
            _ => self.unsupported(),
        }
    }
}

// Model Exchange.
impl<F: Fmu3> Fuzzer<'_, F> {
    /// One Model Exchange call, in and out of order, on ME and CS instances: the mode
    /// changes, fmi3SetTime with typical and special times, fmi3SetContinuousStates of every
    /// length with typical and special values, the vector getters with right and wrong
    /// lengths and NULL, NULL out-arguments. An OK call had valid arguments and gives finite
    /// values; a refused call (a sample) whose refusal is the adapter's (a wrong mode, NULL,
    /// a wrong length, a non-finite value) changed nothing.
    fn me_call(&mut self) {
        let api = self.api;
        let me = api.me.as_ref().expect("only with Model Exchange");
        let before = (self.tally.rng.u32(0..4) == 0).then(|| self.observe());
        // The integrator's calls more often than the mode changes.
        let (func, s, guarded) = match self.tally.rng.u32(0..16) {
            0 => ("fmi3EnterEventMode", self.call0(api.enter_event_mode), true),
            1 => (
                "fmi3EnterContinuousTimeMode",
                self.call0(me.enter_continuous_time_mode),
                true,
            ),
            2 => self.update_discrete_states(me),
            3 | 4 => self.completed_integrator_step(me),
            5 | 6 => self.set_time(me),
            7..=9 => self.set_continuous_states(me),
            10 => self.get_number(me),
            k => self.me_vector(me, k),
        };
        if self.status(func, s) == fmi3Error && guarded {
            if let Some(b) = before {
                self.unchanged(func, b);
            }
        }
    }

    /// A vector length: mostly `right`, sometimes 0, one off or any small number.
    fn me_len(&mut self, right: usize) -> usize {
        let r = &mut self.tally.rng;
        match r.u32(0..20) {
            0 => 0,
            1 => right + 1,
            2 => right.saturating_sub(1),
            3 => r.usize(0..10),
            _ => right,
        }
    }

    /// Whether a call given `n` elements at `p` where `right` are expected is refused by
    /// the adapter (a wrong length, or NULL for a non-empty array); an OK answer to such a
    /// call fails the test.
    fn bad_array(&self, func: &str, s: fmi3Status, n: usize, right: usize, null: bool) -> bool {
        let bad = n != right || (null && n > 0);
        if bad && s == fmi3OK {
            self.fail(&format!(
                "{func} accepted {n} elements (NULL: {null}) where there are {right}"
            ));
        }
        bad
    }

    /// One of the four vector getters, 11..=15 from [`Self::me_call`] (derivatives thrice).
    fn me_vector(&mut self, me: &MeApi, k: u32) -> (&'static str, fmi3Status, bool) {
        let (func, f, right) = match k {
            11 => ("fmi3GetEventIndicators", me.get_event_indicators, self.nz),
            12 if self.tally.rng.bool() => {
                ("fmi3GetContinuousStates", me.get_continuous_states, self.nx)
            }
            12 => (
                "fmi3GetNominalsOfContinuousStates",
                me.get_nominals_of_continuous_states,
                self.nx,
            ),
            _ => (
                "fmi3GetContinuousStateDerivatives",
                me.get_continuous_state_derivatives,
                self.nx,
            ),
        };
        let n = self.me_len(right);
        let null = self.tally.rng.u32(0..20) == 0;
        let mut v = vec![0.0; n];
        let p = if null { null_mut() } else { v.as_mut_ptr() };
        // SAFETY: a live instance; `p` is NULL or has n writable elements.
        let s = unsafe { f(self.c, p, n) };
        let bad = self.bad_array(func, s, n, right, null);
        if s == fmi3OK {
            if let Some(x) = v.iter().find(|x| !x.is_finite()) {
                self.fail(&format!("{func} returned fmi3OK with the value {x}"));
            }
        }
        (func, s, bad)
    }

    /// fmi3SetContinuousStates: the current states, a few moved a little or set to a
    /// typical or special value, in a vector of any length (or NULL); an OK set reads back.
    fn set_continuous_states(&mut self, me: &MeApi) -> (&'static str, fmi3Status, bool) {
        const FN: &str = "fmi3SetContinuousStates";
        let mut x = vec![0.0; self.nx];
        // SAFETY: a live instance; `x` has nx writable elements (a read not counted).
        unsafe { (me.get_continuous_states)(self.c, x.as_mut_ptr(), self.nx) };
        self.tally.restart_clock();
        let n = self.me_len(self.nx);
        x.resize(n, 0.0);
        for v in x.iter_mut() {
            if self.tally.rng.u32(0..8) == 0 {
                *v = self.tally.real_value(Some(*v), None, false);
            }
        }
        let null = self.tally.rng.u32(0..20) == 0;
        let p = if null { std::ptr::null() } else { x.as_ptr() };
        // SAFETY: a live instance; `p` is NULL or has n elements.
        let s = unsafe { (me.set_continuous_states)(self.c, p, n) };
        let nan = x.iter().any(|v| !v.is_finite());
        let bad = self.bad_array(FN, s, n, self.nx, null);
        if s == fmi3OK && nan {
            self.fail(&format!("{FN} accepted a non-finite state: {x:?}"));
        }
        if s == fmi3OK {
            self.states_read_back(me, &x);
        }
        (FN, s, bad || nan)
    }

    fn states_read_back(&mut self, me: &MeApi, x: &[f64]) {
        let mut y = vec![0.0; x.len()];
        // SAFETY: a live instance; `y` has nx writable elements (a read not counted).
        let s = unsafe { (me.get_continuous_states)(self.c, y.as_mut_ptr(), y.len()) };
        self.tally.restart_clock();
        self.tally.report.readback_checks += 1;
        if s != fmi3OK || y.iter().zip(x).any(|(a, b)| a.to_bits() != b.to_bits()) {
            self.fail(&format!(
                "fmi3SetContinuousStates set {x:?}, fmi3GetContinuousStates gives {y:?} ({s:?})"
            ));
        }
    }

    /// fmi3SetTime: mostly a little later, sometimes a wrong or special time.
    fn set_time(&mut self, me: &MeApi) -> (&'static str, fmi3Status, bool) {
        let t = match self.tally.rng.u32(0..4) {
            0 => self.tally.communication_point(self.t),
            k => self.t + 10f64.powi(-(k as i32) - 1),
        };
        // SAFETY: a live instance.
        let s = unsafe { (me.set_time)(self.c, t) };
        if s == fmi3OK {
            if !t.is_finite() {
                self.fail(&format!("fmi3SetTime accepted t = {t}"));
            }
            self.t = t;
        }
        ("fmi3SetTime", s, true)
    }

    /// fmi3UpdateDiscreteStates, sometimes with a NULL out-argument; an OK update is read.
    fn update_discrete_states(&mut self, me: &MeApi) -> (&'static str, fmi3Status, bool) {
        const FN: &str = "fmi3UpdateDiscreteStates";
        let (mut flags, mut next) = ([true; 5], f64::NAN);
        let null_at = (self.tally.rng.u32(0..10) == 0).then(|| self.tally.rng.usize(0..6));
        let mut p = flags.each_mut().map(|f| f as *mut bool);
        let mut pt = &mut next as *mut f64;
        match null_at {
            Some(5) => pt = null_mut(),
            Some(k) => p[k] = null_mut(),
            None => {}
        }
        // SAFETY: a live instance; the out-pointers are NULL or writable.
        let s = unsafe { (me.update_discrete_states)(self.c, p[0], p[1], p[2], p[3], p[4], pt) };
        if s == fmi3OK {
            if null_at.is_some() {
                self.fail(&format!("{FN} accepted a NULL out-argument"));
            }
            if flags[4] && !next.is_finite() {
                self.fail(&format!("{FN} returned a next event time {next}"));
            }
            self.check_outputs();
        }
        (FN, s, null_at.is_some())
    }

    /// fmi3CompletedIntegratorStep, sometimes with a NULL out-argument.
    fn completed_integrator_step(&mut self, me: &MeApi) -> (&'static str, fmi3Status, bool) {
        const FN: &str = "fmi3CompletedIntegratorStep";
        let (mut enter, mut term) = (true, true);
        let r = &mut self.tally.rng;
        let (no_set, null) = (r.bool(), r.u32(0..10) == 0);
        let pe = if null {
            null_mut()
        } else {
            &mut enter as *mut bool
        };
        // SAFETY: a live instance; the out-pointers are NULL or writable.
        let s = unsafe { (me.completed_integrator_step)(self.c, no_set, pe, &mut term) };
        if s == fmi3OK && (null || term) {
            self.fail(&format!("{FN} returned fmi3OK with a NULL out-argument ({null}) or terminateSimulation ({term})"));
        }
        (FN, s, null)
    }

    /// fmi3GetNumberOfContinuousStates or fmi3GetNumberOfEventIndicators: OK gives the
    /// number the model has.
    fn get_number(&mut self, me: &MeApi) -> (&'static str, fmi3Status, bool) {
        let (func, f, right) = match self.tally.rng.bool() {
            true => (
                "fmi3GetNumberOfContinuousStates",
                me.get_number_of_continuous_states,
                self.nx,
            ),
            false => (
                "fmi3GetNumberOfEventIndicators",
                me.get_number_of_event_indicators,
                self.nz,
            ),
        };
        let mut n = usize::MAX;
        let null = self.tally.rng.u32(0..10) == 0;
        let p = if null {
            null_mut()
        } else {
            &mut n as *mut usize
        };
        // SAFETY: a live instance; `p` is NULL or writable.
        let s = unsafe { f(self.c, p) };
        if s == fmi3OK && (null || n != right) {
            self.fail(&format!(
                "{func} returned fmi3OK with {n} (NULL: {null}), not {right}"
            ));
        }
        (func, s, true)
    }
}

/// Make `calls` random calls of FMU `F` through `api`, seeded with `seed`; panics (naming
/// the seed and the call) on any violation, else returns what it saw.
pub fn run<F: Fmu3>(api: &Api, calls: usize, seed: u64) -> Report {
    let sink = LogSink::default();
    let watchdog = Watchdog::start(seed, Duration::from_secs(10));
    let n = F::AXES.start();
    let info = F::info(n);
    let me = F::model_exchange(n);
    let mut f = Fuzzer::<F> {
        api,
        tally: Tally::new(seed, &watchdog),
        sink: &sink,
        token: CString::new(crate::description::token::<F>()).expect("no NUL in a token"),
        c: null_mut(),
        layout: AxisLayout::new(F::ROWS, n, &info.variables),
        start_time: info.start_time,
        flat: info.variables,
        t: 0.0,
        pending_n: n,
        states: Vec::new(),
        buffers: Vec::new(),
        scratch: null_mut(),
        failed_steps: 0,
        me_instance: false,
        nx: me.as_ref().map_or(0, |me| me.states.len()),
        nz: me.as_ref().map_or(0, |me| me.event_indicators),
        _fmu: std::marker::PhantomData,
    };
    // Past `calls`, on until every Model Exchange function has been answered both ways
    // (`ME_COVERAGE` times), at most `ME_CALLS_FACTOR` times as many calls: how often the
    // fuzzer reaches continuous-time mode depends on the seed, the coverage asserted does not.
    let more = |r: &Report| me.is_some() && !me_covered(r) && r.calls < ME_CALLS_FACTOR * calls;
    while f.tally.report.calls < calls || more(&f.tally.report) {
        f.tally.call = f.tally.report.calls;
        f.one_call();
        if sink.lines.lock().map(|l| l.len() > 1000).unwrap_or(false) {
            sink.clear();
        }
    }
    if !f.c.is_null() {
        f.free();
    }
    f.tally.report
}
