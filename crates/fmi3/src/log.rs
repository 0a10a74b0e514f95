//! The FMI 3.0 half of the one logging path: the importer's `fmi3LogMessageCallback` as the
//! engine's [`Sink`] (FMI 3.0 messages are plain text, not printf formats). Categories and
//! enable flags are the core's ([`fmu_core::engine::log`]).
#![allow(unsafe_code)] // the FMI boundary: every unsafe block has a `// SAFETY:` comment

use std::ffi::CString;

use fmu_core::Status;
use fmu_core::engine::log::{Category, Sink};

use crate::types::{fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3Status};

/// Each category with its `<Category>` description in the FMI 3.0 modelDescription.
pub const DESCRIPTIONS: [(Category, &str); 6] = [
    (
        Category::Events,
        "Events: initialization, parameter changes, steps",
    ),
    (Category::StatusWarning, "Functions that return fmi3Warning"),
    (Category::StatusDiscard, "Functions that return fmi3Discard"),
    (Category::StatusError, "Functions that return fmi3Error"),
    (Category::StatusFatal, "Functions that return fmi3Fatal"),
    (Category::All, "All messages"),
];

/// The importer's log callback with its environment.
pub struct Callback {
    callback: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
}

// SAFETY: the instance environment is an opaque pointer owned by the importer, passed back
// unchanged to its own callback; FMI lets an importer drive an instance from any thread (one
// at a time), which is the Send contract.
unsafe impl Send for Callback {}

impl Sink for Callback {
    fn connected(&self) -> bool {
        self.callback.is_some()
    }
    fn emit(&self, status: Status, cat: Category, message: &str) {
        let Some(cb) = self.callback else { return };
        let msg = CString::new(message.replace('\0', " ")).unwrap_or_default();
        let category = CString::new(cat.name()).unwrap_or_default();
        // SAFETY: `cb` is the importer's fmi3LogMessageCallback; both strings are valid
        // NUL-terminated C strings that outlive the call.
        unsafe {
            cb(
                self.env,
                fmi3Status::from(status),
                category.as_ptr(),
                msg.as_ptr(),
            )
        };
    }
}

/// The logger of one FMI 3.0 instance.
pub type Logger = fmu_core::engine::Logger<Callback>;

/// A logger forwarding to the importer's `callback` with its `env`. Status categories start
/// on; `logEvents` and `logAll` follow `logging_on`.
pub fn logger(
    callback: fmi3LogMessageCallback,
    env: fmi3InstanceEnvironment,
    logging_on: bool,
) -> Logger {
    Logger::new(Callback { callback, env }, logging_on)
}

/// Messages received by [`capture`], as `(status, category, message)` (for tests that drive
/// an FMU through its C functions).
#[derive(Default, Debug)]
pub struct LogSink {
    /// The recorded messages, in the order received.
    pub lines: std::sync::Mutex<Vec<(fmi3Status, String, String)>>,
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
    /// The instance environment that makes [`capture`] record into this sink (which must
    /// outlive every instance using it).
    pub fn env(&self) -> fmi3InstanceEnvironment {
        self as *const LogSink as fmi3InstanceEnvironment
    }
}

/// An fmi3LogMessageCallback recording into the [`LogSink`] given as environment.
///
/// # Safety
/// `env` is NULL or [`LogSink::env`] of a live sink; the strings are NULL or NUL-terminated.
pub unsafe extern "C" fn capture(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: crate::types::fmi3String,
    message: crate::types::fmi3String,
) {
    let s = |p: crate::types::fmi3String| {
        // SAFETY: the FMU passes NULL or NUL-terminated strings valid for the call.
        unsafe { fmi_sys::ffi::string_lossy(p) }.unwrap_or_else(|| "<NULL>".to_string())
    };
    if env.is_null() {
        return;
    }
    // SAFETY: `env` is a &LogSink (LogSink::env), which outlives the instance.
    let sink = unsafe { &*(env as *const LogSink) };
    sink.lines
        .lock()
        .unwrap()
        .push((status, s(category), s(message)));
}
