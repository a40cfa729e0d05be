//! The FMUs this workspace builds: one row per FMU crate. Adding an FMU is one
//! row here (plus the crate as a dependency of xtask).

use fmi2_export::{Model, ModelInfo};

pub struct FmuCrate {
    /// Cargo package name, for `cargo build -p`.
    pub package: &'static str,
    /// The crate's `[lib] name`: the build writes `lib<lib_name>.so`. Must equal
    /// the model identifier (FMI: `binaries/linux64/<modelIdentifier>.so`).
    pub lib_name: &'static str,
    pub info: fn() -> &'static ModelInfo,
    /// Model-specific HTML for documentation/index.html.
    pub documentation_html: &'static str,
}

pub const FMUS: &[FmuCrate] = &[
    FmuCrate {
        package: "fmu-plant",
        lib_name: "aiauv_plant",
        info: <aiauv_plant::PlantModel as Model>::info,
        documentation_html: aiauv_plant::DOCUMENTATION_HTML,
    },
    FmuCrate {
        package: "fmu-controller",
        lib_name: "aiauv_controller",
        info: <aiauv_controller::ControllerModel as Model>::info,
        documentation_html: aiauv_controller::DOCUMENTATION_HTML,
    },
];
