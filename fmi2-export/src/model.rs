//! What a model provides to the export layer: its static description (one
//! variable table that drives get/set dispatch, the modelDescription.xml and the
//! GUID) and its behaviour (initialise, compute outputs, step, save/restore state).
//!
//! A model contains no FFI and no `unsafe`: every pointer, every call-order check
//! and every argument check lives in this crate.

use std::fmt;

/// FMI value reference. Within each base type (Real, Integer, Boolean) the value
/// references of a model are contiguous from 0, in table order, so that the
/// value store is indexed by value reference directly.
pub type ValueRef = u32;

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

impl Causality {
    /// The attribute value of modelDescription.xml (`calculatedParameter`).
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
            Causality::Independent => "independent",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

impl Variability {
    /// The attribute value of modelDescription.xml.
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Initial {
    Exact,
    Approx,
    Calculated,
}

/// Base type and type-specific attributes of one scalar variable.
#[derive(Clone, Debug, PartialEq)]
pub enum VarType {
    Real {
        start: Option<f64>,
        /// Name of a unit listed in [`ModelInfo::units`].
        unit: Option<&'static str>,
        min: Option<f64>,
        max: Option<f64>,
    },
    Integer {
        start: Option<i32>,
        min: Option<i32>,
        max: Option<i32>,
    },
    Boolean {
        start: Option<bool>,
    },
}

/// One row of the variable table.
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// FMI 2.0 structured name, e.g. `xi[3]`.
    pub name: String,
    pub value_reference: ValueRef,
    pub description: String,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub var_type: VarType,
}

/// A unit of UnitDefinitions: SI base-unit exponents (kg, m, s, A, K, mol, cd, rad).
#[derive(Clone, Debug, PartialEq)]
pub struct Unit {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub a: i32,
    pub k: i32,
    pub mol: i32,
    pub cd: i32,
    pub rad: i32,
}

#[derive(Clone, Debug, PartialEq)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// Capability flags written to the CoSimulation element; the export layer
/// honours exactly what is claimed here.
#[derive(Clone, Debug, PartialEq)]
pub struct Capabilities {
    pub can_handle_variable_communication_step_size: bool,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
}

/// Static description of a model: everything modelDescription.xml says.
#[derive(Clone, Debug, PartialEq)]
pub struct ModelInfo {
    pub model_name: &'static str,
    /// Also the name of the shared library: `binaries/linux64/<id>.so`.
    pub model_identifier: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    pub copyright: &'static str,
    pub license: &'static str,
    pub default_experiment: DefaultExperiment,
    pub units: Vec<Unit>,
    /// (name, description) of each log category, in the order they are listed.
    pub log_categories: Vec<(&'static str, &'static str)>,
    pub capabilities: Capabilities,
    pub variables: Vec<Variable>,
    /// How the FMI 3.0 description groups [`Self::variables`] (its arrays and
    /// terminals); the FMI 2.0 description does not use it.
    pub fmi3: crate::fmi3::Fmi3Spec,
}

impl ModelInfo {
    /// The variable called `name`, by a scan of the table: for messages, tests
    /// and tools, not for a model's step (which indexes [`Values`] by value
    /// reference through its constants).
    pub fn variable(&self, name: &str) -> Option<&Variable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// The name of the Real with value reference `vr`, by a scan of the table:
    /// for the message that names a bad value (an error path only).
    pub fn real_name(&self, vr: usize) -> Option<&str> {
        self.variables
            .iter()
            .find(|v| {
                matches!(v.var_type, VarType::Real { .. }) && v.value_reference as usize == vr
            })
            .map(|v| v.name.as_str())
    }
}

/// Current values of every variable, indexed by value reference per base type.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Values {
    pub real: Vec<f64>,
    pub integer: Vec<i32>,
    pub boolean: Vec<bool>,
}

/// Severity of a message a model logs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Severity {
    Info,
    Warning,
    Error,
}

/// Where a model sends messages; the export layer forwards them to the
/// master's logger (with its componentEnvironment) when the category is on.
pub trait Log {
    fn log(&mut self, severity: Severity, category: &'static str, message: fmt::Arguments<'_>);
}

/// Why a model call failed. `Discard` means the step could not be completed but
/// the instance is still usable (state restored); `Error` means the call failed.
#[derive(Clone, Debug, PartialEq)]
pub enum ModelError {
    Discard(String),
    Error(String),
}

/// The behaviour the export layer drives. `Clone` is how fmi2GetFMUstate takes
/// a snapshot; it must copy every piece of state that affects future results.
pub trait Model: Clone + Send + 'static {
    /// The static description, built once and shared by all instances.
    fn info() -> &'static ModelInfo;

    /// A model with its start values, created at fmi2Instantiate and fmi2Reset.
    fn new() -> Self;

    /// Called at fmi2ExitInitializationMode: read parameters and initial state
    /// from `values` (already holding the start values and whatever the master
    /// set), validate them, and compute the initial outputs.
    fn exit_initialization(
        &mut self,
        values: &mut Values,
        log: &mut dyn Log,
    ) -> Result<(), ModelError>;

    /// Recompute outputs and calculated parameters from the current values.
    /// Called lazily by getters after a setter marked the values dirty, also in
    /// initialization mode (libcosim reads outputs there).
    fn calculate_values(
        &mut self,
        values: &mut Values,
        log: &mut dyn Log,
    ) -> Result<(), ModelError>;

    /// Advance from `t` to `t + h` with the inputs held. On any error the
    /// export layer restores the model and values as they were before the call.
    /// Must not allocate on the success path.
    fn do_step(
        &mut self,
        values: &mut Values,
        t: f64,
        h: f64,
        log: &mut dyn Log,
    ) -> Result<(), ModelError>;

    /// Flatten the internal state (everything not in `values`) for
    /// fmi2SerializeFMUstate.
    fn serialize_state(&self, out: &mut Vec<f64>);

    /// Inverse of [`Model::serialize_state`]; reject data of the wrong length.
    /// `values` are the variable values restored with the state (already in
    /// place), so a model can rebuild what it derives from its parameters.
    fn deserialize_state(&mut self, data: &[f64], values: &Values) -> Result<(), ModelError>;
}
