//! # aiauv_plant_fmi3: the shared library of the FMI 3.0 `aiauv_plant` FMU
//!
//! The model is [`aiauv_plant_model`], the same crate as behind the FMI 2.0
//! FMU; this crate only exports the FMI 3.0 C entry points for it (one plain
//! source file of the export layer, read by cbindgen too). Every check is in
//! [`fmi2_export::fmi3::api`] and the core it shares with FMI 2.0.

/// The model the shared FMI entry points below export.
pub type FmuModel = aiauv_plant_model::PlantModel;

include!("../../../fmi2-export/src/fmi3/exports3.rs");
