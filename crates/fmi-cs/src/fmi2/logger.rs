//! Log categories, filtering, and %-safe messages through the importer's logger callback.
//!
//! Policy (the standard leaves part of it open; this is what the layer does):
//! - Messages with status `Error` or `Fatal` are always passed to the importer's logger when there is one,
//!   whatever `loggingOn` and the categories say (as the Reference-FMUs do): the importer needs the reason
//!   for an `fmi2Error` even when debug logging is off.
//! - Everything else (`OK` information, `Warning`, `Discard`) is passed only when debug logging is on
//!   (`loggingOn` of `fmi2Instantiate` or `fmi2SetDebugLogging`) and its category is enabled, or `logAll`
//!   is enabled, or (for warnings and discards) `logStatusWarning`/`logStatusDiscard` is enabled.
//! - `fmi2SetDebugLogging(c, loggingOn, 0, NULL)` sets every category to `loggingOn`; with categories it sets
//!   only those (others keep their setting). An unknown category is an error naming it, and nothing changes.
//! - A message reaches the logger as the argument of the format `"%s"`, never as the format itself, so a
//!   `%` in a message is shown as is. Interior NUL bytes are removed.

use std::ffi::{CStr, CString};

use super::model::Log;
use super::status::Status;
use super::types::fmi2Status;

/// Where an instance's messages go: the importer's logger callback, which only the C boundary can call. The
/// logger holds one through this trait, so it names neither the boundary nor the instance.
pub trait LogSink: Send {
    /// Passes one message, already filtered by [`Logger::is_shown`], to the importer.
    fn log(&self, instance: &CStr, status: fmi2Status, category: &CStr, message: &CStr);
}

/// The FMI layer's standard log categories (name, description); the model's own follow them.
pub const STANDARD_LOG_CATEGORIES: &[(&str, &str)] = &[
    ("logEvents", "Log events: state changes, initialization, steps"),
    ("logStatusWarning", "Log messages with status fmi2Warning"),
    ("logStatusDiscard", "Log messages with status fmi2Discard"),
    ("logStatusError", "Log messages with status fmi2Error"),
    ("logStatusFatal", "Log messages with status fmi2Fatal"),
    ("logAll", "Log all messages"),
];

/// A C string from any text: interior NUL bytes are removed.
pub fn to_cstring(s: &str) -> CString {
    match CString::new(s) {
        Ok(c) => c,
        Err(_) => CString::new(s.replace('\0', "")).unwrap_or_default(),
    }
}

/// The importer's logger for one instance, with the debug-logging settings.
pub struct Logger {
    sink: Option<Box<dyn LogSink>>,
    instance_name: CString,
    logging_on: bool,
    categories: Vec<&'static str>,
    enabled: Vec<bool>,
}

impl Logger {
    /// `model_categories`: the model's [`crate::fmi2::ModelInfo::log_categories`] (duplicates of standard ones are merged).
    pub fn new(
        sink: Option<Box<dyn LogSink>>,
        instance_name: &str,
        model_categories: &[(&'static str, &'static str)],
        logging_on: bool,
    ) -> Self {
        let mut categories: Vec<&'static str> = STANDARD_LOG_CATEGORIES.iter().map(|c| c.0).collect();
        for (name, _) in model_categories {
            if !categories.contains(name) {
                categories.push(name);
            }
        }
        let enabled = vec![logging_on; categories.len()];
        Self { sink, instance_name: to_cstring(instance_name), logging_on, categories, enabled }
    }

    /// All category names this instance accepts.
    pub fn categories(&self) -> &[&'static str] {
        &self.categories
    }

    pub fn logging_on(&self) -> bool {
        self.logging_on
    }

    /// Whether `category` is currently enabled (independently of `loggingOn`).
    pub fn category_enabled(&self, category: &str) -> bool {
        self.categories.iter().position(|c| *c == category).is_some_and(|i| self.enabled[i])
    }

    /// `fmi2SetDebugLogging`. Unknown categories: an error sentence naming the first one; nothing changes.
    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Result<(), String> {
        let mut indices = Vec::with_capacity(categories.len());
        for name in categories {
            match self.categories.iter().position(|c| c == name) {
                Some(i) => indices.push(i),
                None => {
                    return Err(format!(
                        "the log category \"{name}\" is unknown; known categories are {}.",
                        self.categories.join(", ")
                    ))
                }
            }
        }
        if categories.is_empty() {
            // All categories on or off.
            self.logging_on = logging_on;
            self.enabled.iter_mut().for_each(|e| *e = logging_on);
        } else {
            // Only the named ones change; switching one on also switches logging on.
            self.logging_on |= logging_on;
            indices.into_iter().for_each(|i| self.enabled[i] = logging_on);
        }
        Ok(())
    }

    /// Whether a message with this status and category reaches the importer (policy in the module docs).
    pub fn is_shown(&self, status: Status, category: &str) -> bool {
        if self.sink.is_none() {
            return false;
        }
        if status >= Status::Error {
            return true;
        }
        if !self.logging_on {
            return false;
        }
        self.category_enabled(category)
            || self.category_enabled("logAll")
            || (matches!(status, Status::Warning | Status::Discard) && self.category_enabled(status.log_category()))
    }

    /// Logs one message (filtered by [`Logger::is_shown`]).
    pub fn log(&self, status: Status, category: &str, message: &str) {
        if !self.is_shown(status, category) {
            return;
        }
        if let Some(sink) = &self.sink {
            sink.log(&self.instance_name, status.to_fmi2(), &to_cstring(category), &to_cstring(message));
        }
    }

    /// Logs a failure's sentence under the standard category of its status.
    pub fn log_status(&self, status: Status, message: &str) {
        self.log(status, status.log_category(), message);
    }
}

/// The [`Log`] handed to the model during a call: warnings become `fmi2Warning` messages in the model's
/// category, and the call then returns `fmi2Warning`; advisories are `fmi2Warning` messages too, but leave the
/// call's status alone.
pub struct ModelLog<'a> {
    logger: &'a Logger,
    /// The worst status reported so far (`Ok` or `Warning`).
    pub worst: Status,
}

impl<'a> ModelLog<'a> {
    pub fn new(logger: &'a Logger) -> Self {
        Self { logger, worst: Status::Ok }
    }
}

impl Log for ModelLog<'_> {
    fn warning(&mut self, category: &'static str, message: &str) {
        self.worst = self.worst.max(Status::Warning);
        self.logger.log(Status::Warning, category, message);
    }

    fn advisory(&mut self, category: &'static str, message: &str) {
        self.logger.log(Status::Warning, category, message);
    }

    fn info(&mut self, category: &'static str, message: &str) {
        self.logger.log(Status::Ok, category, message);
    }

    fn enabled(&self, category: &'static str) -> bool {
        self.logger.is_shown(Status::Ok, category)
    }
}
