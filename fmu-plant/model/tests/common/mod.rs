//! Helpers of the plant model's tests: start values, a recording logger, variables by name,
//! an initialised model.
#![allow(dead_code)]

use std::fmt;

use aiauv_plant_model::PlantModel;
use aiauv_plant_model::model::vr;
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

/// The communication step of the sensor tests.
pub const H: f64 = 1e-3;

pub fn xi(v: &Values) -> [f64; 14] {
    std::array::from_fn(|i| v.real[vr::XI + i])
}

pub fn measured(v: &Values) -> [f64; 14] {
    std::array::from_fn(|i| v.real[vr::XI_MEASURED + i])
}

/// Some thrust and joint torque, so that xi moves.
pub fn drive(v: &mut Values) {
    let thrust = [10.0, -8.0, 20.0, 18.0, -5.0, 6.0, 4.0];
    v.real[vr::TAU_THR..vr::TAU_THR + 7].copy_from_slice(&thrust);
    for j in 0..8 {
        v.real[vr::TAU_Q + j] = if j % 2 == 0 { 1.5 } else { -1.0 };
    }
}

/// `n` steps of H from t = 0, the measured and true xi after exit-initialisation and after
/// every step (index k = time k H).
pub fn run(v: &mut Values, n: usize) -> (Vec<[f64; 14]>, Vec<[f64; 14]>) {
    let mut m = initialised(v);
    drive(v);
    let (mut meas, mut truth) = (vec![measured(v)], vec![xi(v)]);
    for k in 0..n {
        m.do_step(v, k as f64 * H, H, &mut Recorder::default())
            .unwrap();
        meas.push(measured(v));
        truth.push(xi(v));
    }
    (meas, truth)
}
