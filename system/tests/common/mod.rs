//! What the in-process loops of the system tests share: the two models'
//! variable lookups, a log that keeps the warnings, and the table's array
//! connections expanded into scalar value-reference links.
#![allow(dead_code)]

use std::fmt;

use aiauv_controller_model::ControllerModel;
use aiauv_plant_model::PlantModel;
use aiauv_system::{CONTROLLER, PLANT, array_names};
use fmi2_export::{Log, Model, ModelInfo, Severity, Values};

pub fn info(component: &str) -> &'static ModelInfo {
    match component {
        PLANT => PlantModel::info(),
        CONTROLLER => ControllerModel::info(),
        other => panic!("unknown component {other}"),
    }
}

pub fn vr(component: &str, name: &str) -> usize {
    info(component)
        .variable(name)
        .unwrap_or_else(|| panic!("{component} has no variable {name}"))
        .value_reference as usize
}

pub fn start_values(component: &str) -> Values {
    fmi2_export::instance::start_values(info(component))
}

/// Collects warnings; the rest is dropped.
#[derive(Default)]
pub struct Warnings(pub Vec<String>);

impl Log for Warnings {
    fn log(&mut self, severity: Severity, _category: &'static str, message: fmt::Arguments<'_>) {
        if severity != Severity::Info {
            self.0.push(message.to_string());
        }
    }
}

/// Rows of the connection table (from, output, to, input, size) as scalar
/// links (from, value reference, to, value reference).
pub fn scalar_links<'a>(
    rows: impl IntoIterator<
        Item = &'a (
            &'static str,
            &'static str,
            &'static str,
            &'static str,
            usize,
        ),
    >,
) -> Vec<(&'static str, usize, &'static str, usize)> {
    rows.into_iter()
        .flat_map(|&(from, out, to, inp, n)| {
            array_names(out, n)
                .into_iter()
                .zip(array_names(inp, n))
                .map(move |(o, i)| (from, vr(from, &o), to, vr(to, &i)))
        })
        .collect()
}

/// One exchange of a Gauss-Seidel or Jacobi loop: every link into `to` (PLANT or
/// CONTROLLER) copies its source's output into `to`'s input.
pub fn exchange(links: &[(&str, usize, &str, usize)], pv: &mut Values, cv: &mut Values, to: &str) {
    for &(from, o, dst, i) in links {
        if dst == to {
            let x = if from == PLANT {
                pv.real[o]
            } else {
                cv.real[o]
            };
            if dst == PLANT {
                pv.real[i] = x
            } else {
                cv.real[i] = x
            }
        }
    }
}
