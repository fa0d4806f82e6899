//! Logging through the master's callback, filtered by category.
//!
//! Rules (as in the Reference FMUs): messages with status Error or Fatal are always
//! delivered when the master gave a callback; all other messages only when debug
//! logging is on and their category (or `logAll`) is enabled. `fmi3SetDebugLogging`
//! with no categories enables all of them.

use std::ffi::{CString, c_void};

use crate::model::LogCategory;

/// The status of an FMI call, common to both versions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    /// All well.
    Ok,
    /// Something to look at, but the result is usable.
    Warning,
    /// The call did not do what was asked; the instance is still usable.
    Discard,
    /// The call failed; the instance is in the error state.
    Error,
    /// The instance is beyond repair.
    Fatal,
}

impl Status {
    /// The category a message of this status goes to by default.
    #[must_use]
    pub const fn category(self) -> &'static str {
        match self {
            Self::Ok => "logEvents",
            Self::Warning => "logStatusWarning",
            Self::Discard => "logStatusDiscard",
            Self::Error => "logStatusError",
            Self::Fatal => "logStatusFatal",
        }
    }
}

/// One captured message (for tests with [`Logger::capture`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct LogRecord {
    /// Status of the message.
    pub status: Status,
    /// Category.
    pub category: String,
    /// Text.
    pub message: String,
}

/// Where messages go.
#[derive(Debug)]
pub(crate) enum Sink {
    /// Dropped.
    None,
    /// Collected in memory (tests).
    Memory(Vec<LogRecord>),
    /// FMI 3.0 `logMessage(instanceEnvironment, status, category, message)`.
    Fmi3 { cb: uavtrack_fmi_abi::fmi3::fmi3LogMessageCallback, env: *mut c_void },
    /// FMI 2.0 variadic `logger(componentEnvironment, instanceName, status, category, fmt, ...)`.
    Fmi2 { cb: uavtrack_fmi_abi::fmi2::fmi2CallbackLogger, env: *mut c_void, name: CString },
}

/// The logger handed to model code. Messages with status Warning raise the status
/// that the current call returns to at least Warning.
#[derive(Debug)]
pub struct Logger {
    sink: Sink,
    logging_on: bool,
    enabled: Vec<bool>,
    categories: &'static [LogCategory],
    worst: Status,
}

fn c_string(s: &str) -> CString {
    // Interior NULs cannot be passed to C; replace them so nothing is lost silently.
    CString::new(s.replace('\0', "\u{fffd}")).unwrap_or_default()
}

impl Logger {
    pub(crate) fn new(sink: Sink, logging_on: bool, categories: &'static [LogCategory]) -> Self {
        Self {
            sink,
            logging_on,
            enabled: vec![true; categories.len()],
            categories,
            worst: Status::Ok,
        }
    }

    /// A logger that keeps every message (debug logging on, all categories) in memory.
    #[must_use]
    pub fn capture(categories: &'static [LogCategory]) -> Self {
        Self::new(Sink::Memory(Vec::new()), true, categories)
    }

    /// A logger that drops every message.
    #[must_use]
    pub fn silent(categories: &'static [LogCategory]) -> Self {
        Self::new(Sink::None, false, categories)
    }

    /// The captured messages (empty unless created with [`Logger::capture`]).
    #[must_use]
    pub fn records(&self) -> &[LogRecord] {
        match &self.sink {
            Sink::Memory(v) => v,
            _ => &[],
        }
    }

    /// Turns debug logging on or off; an empty `categories` list means all of them.
    ///
    /// # Errors
    /// The name of a category that the model does not declare.
    pub(crate) fn set_debug_logging(
        &mut self,
        on: bool,
        categories: &[String],
    ) -> Result<(), String> {
        if let Some(bad) =
            categories.iter().find(|c| !self.categories.iter().any(|k| k.name == c.as_str()))
        {
            return Err(format!("unknown log category \"{bad}\""));
        }
        self.logging_on = on;
        for (flag, cat) in self.enabled.iter_mut().zip(self.categories) {
            *flag = categories.is_empty() || categories.iter().any(|c| c == cat.name);
        }
        Ok(())
    }

    fn delivers(&self, status: Status, category: &str) -> bool {
        if status >= Status::Error {
            return true;
        }
        if !self.logging_on {
            return false;
        }
        self.categories
            .iter()
            .zip(&self.enabled)
            .any(|(c, &on)| on && (c.name == category || c.name == "logAll"))
    }

    /// Logs `message` with `status` in `category`.
    pub fn log(&mut self, status: Status, category: &str, message: &str) {
        if status == Status::Warning {
            self.worst = self.worst.max(Status::Warning);
        }
        if !self.delivers(status, category) {
            return;
        }
        match &mut self.sink {
            Sink::None => {}
            Sink::Memory(v) => v.push(LogRecord {
                status,
                category: category.to_owned(),
                message: message.to_owned(),
            }),
            Sink::Fmi3 { cb: Some(cb), env } => {
                let cat = c_string(category);
                let msg = c_string(message);
                // SAFETY: the master gave this callback for this instance; both strings
                // live until the call returns.
                unsafe { cb(*env, crate::ffi3::status3(status), cat.as_ptr(), msg.as_ptr()) };
            }
            Sink::Fmi2 { cb: Some(cb), env, name } => {
                let cat = c_string(category);
                let msg = c_string(message);
                // SAFETY: as above; the message is an argument of a constant "%s" format,
                // never a format string itself.
                unsafe {
                    cb(
                        *env,
                        name.as_ptr(),
                        crate::ffi2::status2(status),
                        cat.as_ptr(),
                        c"%s".as_ptr(),
                        msg.as_ptr(),
                    );
                };
            }
            Sink::Fmi3 { cb: None, .. } | Sink::Fmi2 { cb: None, .. } => {}
        }
    }

    /// Logs an informational message (category `logEvents`).
    pub fn info(&mut self, message: &str) {
        self.log(Status::Ok, "logEvents", message);
    }

    /// Logs a warning (category `logStatusWarning`); the call returns Warning.
    pub fn warning(&mut self, message: &str) {
        self.log(Status::Warning, "logStatusWarning", message);
    }

    /// Logs an error (category `logStatusError`). The layer does this for returned `Err`s.
    pub fn error(&mut self, message: &str) {
        self.log(Status::Error, "logStatusError", message);
    }

    /// Resets and returns the worst status logged since the last call.
    pub(crate) fn take_worst(&mut self) -> Status {
        std::mem::replace(&mut self.worst, Status::Ok)
    }
}
