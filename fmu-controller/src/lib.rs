//! # aiauv_controller: the shared library of the `aiauv_controller` FMU
//!
//! The model is [`aiauv_controller_model`]; this crate only exports the FMI 2.0
//! Co-Simulation C entry points for it. They are one plain source file of the
//! export layer (not a macro), so that cbindgen reads exactly the code this
//! library is built from, and every pointer and call-order check is in
//! [`fmi2_export`].

/// The model the shared FMI entry points below export.
pub type FmuModel = aiauv_controller_model::ControllerModel;

include!("../../fmi2-export/src/exports.rs");
