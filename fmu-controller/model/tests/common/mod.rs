//! Shared helpers of the FMU-level tests: start values from the variable table
//! and a Log that records what the model reports.
#![allow(dead_code)]

use fmi2_export::{Log, Model, Severity, Values};
use std::fmt;

pub fn start_values<M: Model>() -> Values {
    // The export layer's own start values, as an instance gets them.
    fmi2_export::instance::start_values(M::info())
}

#[derive(Default)]
pub struct Recorder {
    pub messages: Vec<(Severity, String)>,
}

impl Log for Recorder {
    fn log(&mut self, severity: Severity, _category: &'static str, message: fmt::Arguments<'_>) {
        self.messages.push((severity, message.to_string()));
    }
}

#[allow(
    unused_imports,
    reason = "not every test crate that includes this module logs silently"
)]
pub use fmi2_export::logging::Silent;
