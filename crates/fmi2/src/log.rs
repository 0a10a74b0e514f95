//! The FMI 2.0 half of every FMU's one logging path: the master's `fmi2CallbackLogger` as the
//! engine's [`Sink`] (`%` escaped, so the message is a printf format without arguments), and
//! the category descriptions of the FMI 2.0 modelDescription. The categories and the enable
//! flags fmi2SetDebugLogging switches are the core's ([`fmu_core::engine::log`]).
#![allow(unsafe_code)] // the FMI boundary: every unsafe block has a `// SAFETY:` comment

use std::ffi::CString;

use fmu_core::Status;
pub use fmu_core::engine::log::{Category, Sink};

use crate::types::{fmi2CallbackLogger, fmi2ComponentEnvironment, fmi2Status};

/// Each category with its `<Category>` name and description, indexed by the category's value.
pub const CATEGORIES: [(Category, &str, &str); 6] = [
    (
        Category::Events,
        "logEvents",
        "Events: initialization, parameter changes, steps",
    ),
    (
        Category::StatusWarning,
        "logStatusWarning",
        "Functions that return fmi2Warning",
    ),
    (
        Category::StatusDiscard,
        "logStatusDiscard",
        "Functions that return fmi2Discard",
    ),
    (
        Category::StatusError,
        "logStatusError",
        "Functions that return fmi2Error",
    ),
    (
        Category::StatusFatal,
        "logStatusFatal",
        "Functions that return fmi2Fatal",
    ),
    (Category::All, "logAll", "All messages"),
];

/// Escape a message so that it is a valid printf format without arguments.
pub fn escape_percent(message: &str) -> String {
    message.replace('%', "%%")
}

/// The master's fmi2CallbackLogger with its environment and the instance name.
pub struct Callback {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
}

// SAFETY: the component environment is an opaque pointer owned by the master, passed back
// unchanged to the master's own logger; FMI lets a master drive an instance from any thread
// (one at a time), which is the Send contract.
unsafe impl Send for Callback {}

impl Sink for Callback {
    fn connected(&self) -> bool {
        self.callback.is_some()
    }
    fn emit(&self, status: Status, cat: Category, message: &str) {
        let Some(cb) = self.callback else { return };
        let msg = CString::new(escape_percent(message).replace('\0', " ")).unwrap_or_default();
        let category = CString::new(cat.name()).unwrap_or_default();
        // SAFETY: `cb` is the master's fmi2CallbackLogger; all strings are valid NUL-terminated
        // C strings that outlive the call, and the message has every `%` escaped, so it is a
        // printf format that reads no variadic arguments.
        unsafe {
            cb(
                self.env,
                self.instance_name.as_ptr(),
                fmi2Status::from(status),
                category.as_ptr(),
                msg.as_ptr(),
            )
        };
    }
}

/// The logger of one FMI 2.0 instance: the core's flags in front of the master's callback.
pub type Logger = fmu_core::engine::Logger<Callback>;

/// A logger forwarding to the master's `callback` with its `env`, under `instance_name`.
/// Status categories start on; `logEvents` and `logAll` follow `logging_on`.
pub fn logger(
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: &str,
    logging_on: bool,
) -> Logger {
    let sink = Callback {
        callback,
        env,
        instance_name: CString::new(instance_name.replace('\0', "")).unwrap_or_default(),
    };
    Logger::new(sink, logging_on)
}

/// A logger that drops everything (used where no callback exists).
pub fn silent() -> Logger {
    logger(None, std::ptr::null_mut(), "", false)
}
