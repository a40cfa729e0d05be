//! Shared helpers of the FMU-level tests: start values from the variable table
//! and a Log that records what the model reports.
#![allow(dead_code)]

use fmi2_export::{Log, Model, Severity, Values, VarType};
use std::fmt;

pub fn start_values<M: Model>() -> Values {
    let info = M::info();
    let mut v = Values::default();
    for var in &info.variables {
        match &var.var_type {
            VarType::Real { start, .. } => {
                let i = var.value_reference as usize;
                if v.real.len() <= i {
                    v.real.resize(i + 1, 0.0);
                }
                v.real[i] = start.unwrap_or(0.0);
            }
            VarType::Integer { start, .. } => {
                let i = var.value_reference as usize;
                if v.integer.len() <= i {
                    v.integer.resize(i + 1, 0);
                }
                v.integer[i] = start.unwrap_or(0);
            }
            VarType::Boolean { start } => {
                let i = var.value_reference as usize;
                if v.boolean.len() <= i {
                    v.boolean.resize(i + 1, false);
                }
                v.boolean[i] = start.unwrap_or(false);
            }
        }
    }
    v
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

/// Discards messages without formatting them (no allocation).
pub struct Silent;

impl Log for Silent {
    fn log(&mut self, _: Severity, _: &'static str, _: fmt::Arguments<'_>) {}
}
