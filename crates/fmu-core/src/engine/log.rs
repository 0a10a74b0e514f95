//! The version-neutral half of every FMU's one logging path: the declared categories, the
//! enable flags that `fmi2SetDebugLogging` / `fmi3SetDebugLogging` switch, and the rule which
//! messages pass. The other half, a [`Sink`], is the adapter's: it formats for its C callback
//! (FMI 2.0: a printf-format logger with `%` escaped; FMI 3.0: a plain message logger).
//!
//! Error and Fatal messages are always forwarded; Warning and Discard are on unless switched
//! off; logEvents and logAll follow loggingOn.

use crate::model::Status;

/// The log categories declared in every modelDescription.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Category {
    /// `logEvents`: initialization, parameter changes, steps.
    Events = 0,
    /// `logStatusWarning`: messages of functions that return Warning.
    StatusWarning = 1,
    /// `logStatusDiscard`: messages of functions that return Discard.
    StatusDiscard = 2,
    /// `logStatusError`: messages of functions that return Error.
    StatusError = 3,
    /// `logStatusFatal`: messages of functions that return Fatal.
    StatusFatal = 4,
    /// `logAll`: every message.
    All = 5,
}

/// Each category with its `<Category>` name, indexed by the category's value.
pub const CATEGORY_NAMES: [(Category, &str); 6] = [
    (Category::Events, "logEvents"),
    (Category::StatusWarning, "logStatusWarning"),
    (Category::StatusDiscard, "logStatusDiscard"),
    (Category::StatusError, "logStatusError"),
    (Category::StatusFatal, "logStatusFatal"),
    (Category::All, "logAll"),
];

impl Category {
    /// The category's name as declared in modelDescription.xml (e.g. `logEvents`).
    pub fn name(self) -> &'static str {
        CATEGORY_NAMES[self as usize].1
    }
    /// The category with this declared name; `None` if it is not declared.
    pub fn from_name(name: &str) -> Option<Category> {
        CATEGORY_NAMES.iter().find(|c| c.1 == name).map(|c| c.0)
    }
    /// The category of a status message.
    pub fn of_status(status: Status) -> Category {
        match status {
            Status::Warning => Category::StatusWarning,
            Status::Discard => Category::StatusDiscard,
            Status::Error => Category::StatusError,
            Status::Fatal => Category::StatusFatal,
            Status::Ok => Category::Events,
        }
    }
}

/// Where an instance's messages go: the adapter's C callback.
pub trait Sink: Send {
    /// True when the importer gave a logger callback (nothing is formatted otherwise).
    fn connected(&self) -> bool;
    /// Forward one message that passed the category filter.
    fn emit(&self, status: Status, category: Category, message: &str);
}

/// A sink that drops everything (instances without a callback, tools, tests).
#[derive(Clone, Copy, Debug, Default)]
pub struct Silent;

impl Sink for Silent {
    fn connected(&self) -> bool {
        false
    }
    fn emit(&self, _: Status, _: Category, _: &str) {}
}

/// The logger of one instance: the category flags in front of the adapter's sink.
pub struct Logger<S> {
    sink: S,
    enabled: [bool; 6],
}

impl<S: Sink> Logger<S> {
    /// A logger in front of `sink`. Status categories start on; `logEvents` and `logAll`
    /// follow `logging_on`.
    pub fn new(sink: S, logging_on: bool) -> Self {
        Logger {
            sink,
            // Status messages are not debug output: on by default.
            enabled: [logging_on, true, true, true, true, logging_on],
        }
    }

    /// The adapter's sink.
    pub fn sink(&self) -> &S {
        &self.sink
    }

    /// loggingOn with all categories (SetDebugLogging with nCategories = 0).
    pub fn set_all(&mut self, on: bool) {
        self.enabled = [on; 6];
    }

    /// Enable or disable one category; logAll switches all of them.
    pub fn set(&mut self, cat: Category, on: bool) {
        if cat == Category::All {
            self.set_all(on);
        } else {
            self.enabled[cat as usize] = on;
        }
    }

    /// True when a message of this category would be forwarded.
    pub fn enabled(&self, cat: Category) -> bool {
        self.sink.connected()
            && (self.enabled[cat as usize] || self.enabled[Category::All as usize])
    }

    /// Send a message (errors and fatal errors always; others when their category is on).
    pub fn log(&self, status: Status, cat: Category, message: &str) {
        if !self.sink.connected() {
            return;
        }
        let always = matches!(status, Status::Error | Status::Fatal);
        if !always && !self.enabled(cat) {
            return;
        }
        self.sink.emit(status, cat, message);
    }

    /// Log a message whose category follows from its status.
    pub fn status(&self, status: Status, message: &str) {
        self.log(status, Category::of_status(status), message);
    }
}

impl<S: Sink> crate::model::Log for Logger<S> {
    fn events_enabled(&self) -> bool {
        self.enabled(Category::Events)
    }
    fn event(&self, message: &str) {
        self.log(Status::Ok, Category::Events, message);
    }
    fn warning(&self, message: &str) {
        self.log(Status::Warning, Category::StatusWarning, message);
    }
}
