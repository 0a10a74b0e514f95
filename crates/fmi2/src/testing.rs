//! Support for tests that drive an FMU through its C functions: a logger callback that
//! records messages, and the fmi2CallbackFunctions that go with it.
#![allow(unsafe_code)] // the FMI boundary: every unsafe block has a `// SAFETY:` comment

use std::ffi::c_char;
use std::sync::Mutex;

use crate::types::*;

/// Messages received by the logger of [`callbacks`], as `(status, category, message)`.
#[derive(Default, Debug)]
pub struct LogSink {
    /// The recorded messages, in the order received.
    pub lines: Mutex<Vec<(fmi2Status, String, String)>>,
}

impl LogSink {
    /// All messages joined, one per line.
    pub fn text(&self) -> String {
        self.lines
            .lock()
            .unwrap()
            .iter()
            .map(|(s, c, m)| format!("[{s:?}][{c}] {m}\n"))
            .collect()
    }
    /// Forgets all recorded messages.
    pub fn clear(&self) {
        self.lines.lock().unwrap().clear();
    }
}

extern "C" fn capture_logger(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    message: fmi2String,
) {
    let s = |p: *const c_char| {
        // SAFETY: the FMU passes NULL or NUL-terminated strings valid for the call.
        unsafe { fmi_sys::ffi::string_lossy(p) }.unwrap_or_else(|| "<NULL>".to_string())
    };
    if env.is_null() {
        return;
    }
    // SAFETY: `env` is the &LogSink given in `callbacks`, which outlives the instance.
    let sink = unsafe { &*(env as *const LogSink) };
    sink.lines
        .lock()
        .unwrap()
        .push((status, s(category), s(message)));
}

/// Callbacks whose logger records into `sink` (which must outlive every instance using them).
pub fn callbacks(sink: &LogSink) -> fmi2CallbackFunctions {
    type Fixed =
        extern "C" fn(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String);
    let f: Fixed = capture_logger;
    // SAFETY: the FMUs of this project always pass a pre-formatted message with every `%`
    // escaped and no variadic arguments, so a callee with the five fixed parameters reads
    // exactly what the caller passes (x86-64 SysV and AArch64 pass them in the same registers).
    let logger = unsafe {
        std::mem::transmute::<
            Fixed,
            unsafe extern "C" fn(
                fmi2ComponentEnvironment,
                fmi2String,
                fmi2Status,
                fmi2String,
                fmi2String,
                ...
            ),
        >(f)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: sink as *const LogSink as fmi2ComponentEnvironment,
    }
}
