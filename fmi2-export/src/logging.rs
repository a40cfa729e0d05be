//! Forwarding messages to the master's logger.
//!
//! Every message goes out as `logger(componentEnvironment, instanceName, status,
//! category, "%s", text)`: the text is never used as a printf format, so a `%`
//! in a variable name or a model message cannot be misread by the master.
//!
//! Filtering: messages with status fmi2Warning, fmi2Discard, fmi2Error or
//! fmi2Fatal are always delivered, since they explain a return status other
//! than fmi2OK that the master has to act on (their categories,
//! logStatusWarning and so on, let the master recognise them). Debug messages
//! (status fmi2OK: the model's own categories, logFmiCalls) are delivered when
//! their category or `logAll` is enabled. fmi2Instantiate's `loggingOn` enables all categories or
//! none; fmi2SetDebugLogging switches the listed ones (all when none are
//! listed), like the Reference FMUs.
//!
//! The text is formatted into a buffer owned by the instance and reused, so a
//! message costs no heap allocation once the buffer has grown to fit.

use std::ffi::{CString, c_char};
use std::fmt::{self, Write as _};

use crate::model::{Log, ModelInfo, Severity};
use crate::types::*;

/// Categories the export layer itself uses, appended to the model's
/// [`ModelInfo::log_categories`] (names suggested by FMI 2.0 section 2.2.4).
pub const STANDARD_LOG_CATEGORIES: [(&str, &str); 6] = [
    (
        "logStatusWarning",
        "Messages of calls that return fmi2Warning (always delivered)",
    ),
    (
        "logStatusDiscard",
        "Messages of calls that return fmi2Discard (always delivered)",
    ),
    (
        "logStatusError",
        "Messages of calls that return fmi2Error (always delivered)",
    ),
    (
        "logStatusFatal",
        "Messages of calls that return fmi2Fatal (always delivered)",
    ),
    (
        "logFmiCalls",
        "Every FMI function call with its scalar arguments",
    ),
    ("logAll", "All messages of every category"),
];

/// The model's categories followed by the standard ones, in XML order.
pub fn all_log_categories(info: &ModelInfo) -> Vec<(&'static str, &'static str)> {
    let mut all = info.log_categories.clone();
    all.extend(STANDARD_LOG_CATEGORIES);
    all
}

/// The master's logger: FMI 2.0's variadic `fmi2CallbackLogger` or FMI 3.0's
/// `fmi3LogMessageCallback` (no instance name, no format).
#[derive(Clone, Copy)]
pub(crate) enum Callback {
    Fmi2(fmi2CallbackLogger),
    Fmi3(crate::fmi3::types::fmi3LogMessageCallback),
}

impl Callback {
    fn is_none(self) -> bool {
        match self {
            Callback::Fmi2(c) => c.is_none(),
            Callback::Fmi3(c) => c.is_none(),
        }
    }
}

pub(crate) struct Logger {
    callback: Callback,
    environment: fmi2ComponentEnvironment,
    instance_name: CString,
    names: Vec<&'static str>,
    c_names: Vec<CString>,
    enabled: Vec<bool>,
    /// Summaries of `enabled`, so that the checks on every call (is any debug
    /// category on? is call tracing on?) cost no string comparison.
    any_enabled: bool,
    all_enabled: bool,
    trace_enabled: bool,
    /// Reused message buffer (NUL-terminated when handed out).
    text: String,
    /// For a category the model uses without declaring it.
    category_text: String,
}

/// `fmi2` -> `fmi3` in place (same length, ASCII: no allocation, valid UTF-8).
fn fmi3_words(text: &mut str) {
    // SAFETY: only the ASCII byte '2' of "fmi2" is replaced by the ASCII '3'.
    let bytes = unsafe { text.as_bytes_mut() };
    let mut i = 0;
    while i + 4 <= bytes.len() {
        if &bytes[i..i + 4] == b"fmi2" {
            bytes[i + 3] = b'3';
            i += 4;
        } else {
            i += 1;
        }
    }
}

/// Replaces interior NULs, which would silently cut a C string short.
fn push_c_safe(buf: &mut String, s: &str) {
    for ch in s.chars() {
        buf.push(if ch == '\0' { '?' } else { ch });
    }
}

struct CSafe<'a>(&'a mut String);

impl fmt::Write for CSafe<'_> {
    fn write_str(&mut self, s: &str) -> fmt::Result {
        push_c_safe(self.0, s);
        Ok(())
    }
}

fn c_string_lossy(s: &str) -> CString {
    let mut buf = String::with_capacity(s.len());
    push_c_safe(&mut buf, s);
    CString::new(buf).unwrap_or_default()
}

impl Logger {
    pub(crate) fn new(
        callback: Callback,
        environment: fmi2ComponentEnvironment,
        instance_name: &str,
        info: &ModelInfo,
        logging_on: bool,
    ) -> Logger {
        let names: Vec<&'static str> = all_log_categories(info)
            .into_iter()
            .map(|(n, _)| n)
            .collect();
        let c_names = names.iter().map(|n| c_string_lossy(n)).collect();
        let mut logger = Logger {
            callback,
            environment,
            instance_name: c_string_lossy(instance_name),
            enabled: vec![logging_on; names.len()],
            names,
            c_names,
            text: String::with_capacity(1024),
            category_text: String::with_capacity(64),
            any_enabled: false,
            all_enabled: false,
            trace_enabled: false,
        };
        logger.summarize();
        logger
    }

    fn summarize(&mut self) {
        let on = |name: &str| self.category_index(name).is_some_and(|i| self.enabled[i]);
        let (all, trace) = (on("logAll"), on("logFmiCalls"));
        self.any_enabled = self.enabled.iter().any(|&e| e);
        self.all_enabled = all;
        self.trace_enabled = trace || all;
    }

    pub(crate) fn category_index(&self, category: &str) -> Option<usize> {
        self.names.iter().position(|n| *n == category)
    }

    pub(crate) fn category_names(&self) -> &[&'static str] {
        &self.names
    }

    /// fmi2SetDebugLogging: `categories` empty means all of them.
    pub(crate) fn set_enabled(&mut self, on: bool, categories: &[usize]) {
        if categories.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
        } else {
            for &i in categories {
                self.enabled[i] = on;
            }
        }
        self.summarize();
    }

    fn is_enabled(&self, category: &str) -> bool {
        self.category_index(category)
            .is_some_and(|i| self.enabled[i])
    }

    pub(crate) fn wants(&self, status: fmi2Status, category: &str) -> bool {
        status >= fmi2Status::fmi2Warning
            || self.all_enabled
            || (self.any_enabled && self.is_enabled(category))
    }

    /// Whether fmi2 call tracing is on (checked before formatting a trace).
    pub(crate) fn tracing(&self) -> bool {
        self.trace_enabled
    }

    pub(crate) fn emit(&mut self, status: fmi2Status, category: &str, message: fmt::Arguments<'_>) {
        if self.callback.is_none() || !self.wants(status, category) {
            return;
        }
        self.text.clear();
        let _ = CSafe(&mut self.text).write_fmt(message);
        if let Callback::Fmi3(_) = self.callback {
            // The core's messages name FMI 2.0 functions and types
            // (fmi2ExitInitializationMode, fmi2FMUstate); an FMI 3.0 master
            // reads the FMI 3.0 names, which the core's own table
            // (`Func::name_in`) already gives where they differ more.
            fmi3_words(&mut self.text);
        }
        self.text.push('\0');
        let category_ptr: *const c_char = match self.category_index(category) {
            Some(i) => self.c_names[i].as_ptr(),
            None => {
                self.category_text.clear();
                push_c_safe(&mut self.category_text, category);
                self.category_text.push('\0');
                self.category_text.as_ptr().cast()
            }
        };
        // SAFETY: the master gave us this callback for exactly this use; every
        // pointer argument is a NUL-terminated string that outlives the call, and
        // the one variadic argument matches the "%s" conversion.
        let text = self.text.as_ptr().cast::<c_char>();
        match self.callback {
            Callback::Fmi2(Some(callback)) => unsafe {
                callback(
                    self.environment,
                    self.instance_name.as_ptr(),
                    status,
                    category_ptr,
                    c"%s".as_ptr(),
                    text,
                );
            },
            // SAFETY: as above; FMI 3.0's callback takes the text as is.
            Callback::Fmi3(Some(callback)) => unsafe {
                callback(self.environment, status.into(), category_ptr, text);
            },
            Callback::Fmi2(None) | Callback::Fmi3(None) => {}
        }
    }

    pub(crate) fn error(&mut self, message: fmt::Arguments<'_>) {
        self.emit(fmi2Status::fmi2Error, "logStatusError", message);
    }
}

impl Log for Logger {
    fn log(&mut self, severity: Severity, category: &'static str, message: fmt::Arguments<'_>) {
        let status = match severity {
            Severity::Info => fmi2Status::fmi2OK,
            Severity::Warning => fmi2Status::fmi2Warning,
            Severity::Error => fmi2Status::fmi2Error,
        };
        self.emit(status, category, message);
    }
}

/// A [`Log`] that drops every message without formatting it (no allocation):
/// for driving a model directly, in benchmarks, profiles and tests.
#[derive(Clone, Copy, Debug, Default)]
pub struct Silent;

impl Log for Silent {
    fn log(&mut self, _: Severity, _: &'static str, _: fmt::Arguments<'_>) {}
}
