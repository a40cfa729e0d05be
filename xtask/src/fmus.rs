//! The FMUs this workspace builds: one row per FMU. Adding an FMU is one row
//! here (plus its model crate as a dependency of xtask: the model crates carry
//! no exported symbols, so xtask links them like any library).

use fmi2_export::{Model, ModelInfo};

pub struct FmuCrate {
    /// Cargo package of the FMU's shared library, for `cargo build -p`.
    pub package: &'static str,
    /// The crate's `[lib] name`: the build writes `lib<lib_name>.so`. Must equal
    /// the model identifier (FMI: `binaries/linux64/<modelIdentifier>.so`).
    pub lib_name: &'static str,
    /// Cargo package and `[lib] name` of the FMI 3.0 FMU's shared library
    /// (the same model; packaged as `binaries/x86_64-linux/<modelIdentifier>.so`).
    pub package3: &'static str,
    pub lib_name3: &'static str,
    pub info: fn() -> &'static ModelInfo,
    /// Model-specific HTML for documentation/index.html.
    pub documentation_html: &'static str,
}

pub const FMUS: &[FmuCrate] = &[
    FmuCrate {
        package: "fmu-plant",
        lib_name: "aiauv_plant",
        package3: "fmu-plant-fmi3",
        lib_name3: "aiauv_plant_fmi3",
        info: <aiauv_plant_model::PlantModel as Model>::info,
        documentation_html: aiauv_plant_model::DOCUMENTATION_HTML,
    },
    FmuCrate {
        package: "fmu-controller",
        lib_name: "aiauv_controller",
        package3: "fmu-controller-fmi3",
        lib_name3: "aiauv_controller_fmi3",
        info: <aiauv_controller_model::ControllerModel as Model>::info,
        documentation_html: aiauv_controller_model::DOCUMENTATION_HTML,
    },
];
