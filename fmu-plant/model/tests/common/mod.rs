//! Helpers of the plant model's tests: start values, a recording logger, variables by name,
//! an initialised model.
#![allow(dead_code)]

use std::fmt;

use aiauv_plant_model::PlantModel;
use fmi2_export::{Log, Model, Severity, Values};

pub fn start_values() -> Values {
    fmi2_export::instance::start_values(PlantModel::info())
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

/// The value reference of a variable by name (Real or Integer: each indexes its own table).
pub fn vr_of(name: &str) -> usize {
    PlantModel::info()
        .variable(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference as usize
}

pub fn real(name: &str) -> usize {
    vr_of(name)
}

pub fn initialised(values: &mut Values) -> PlantModel {
    let mut m = PlantModel::new();
    m.exit_initialization(values, &mut Recorder::default())
        .unwrap();
    m
}
