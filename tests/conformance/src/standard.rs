//! The test oracle: the FMI 2.0 Co-Simulation state machine as the standard
//! writes it (FMI 2.0.4, section 4.2.4, the table "calling sequence of
//! Co-Simulation C functions"), transcribed here independently of the export
//! layer's own table, and the footnotes on which variables fmi2Set* may
//! change in which state.

use crate::md::Variable;

/// The states of the standard's Co-Simulation state machine. `StepInProgress`
/// and `StepCanceled` need an asynchronous fmi2DoStep (fmi2Pending); `Fatal`
/// needs an internal failure; neither can be reached through the API of FMUs
/// whose doStep is synchronous and which do not fail internally, so the suite
/// reaches the other six (see [`State::REACHABLE`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepInProgress,
    StepFailed,
    StepCanceled,
    Terminated,
    Error,
    Fatal,
}

impl State {
    /// The states a master can reach through the API (StepFailed only with an
    /// FMU that returns fmi2Discard from fmi2DoStep).
    pub const REACHABLE: [State; 6] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
    ];

    /// The standard's name, which the FMUs' messages use.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }
}

/// Whether the standard allows calling `function` in `state`. Component-less
/// functions (fmi2GetTypesPlatform, fmi2GetVersion, fmi2Instantiate of a new
/// instance) are allowed everywhere but `fatal`.
pub fn allowed(function: &str, state: State) -> bool {
    use State::*;
    let states: &[State] = match function {
        "fmi2GetTypesPlatform" | "fmi2GetVersion" | "fmi2Instantiate" => &[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepInProgress,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ],
        "fmi2SetDebugLogging" => &[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepInProgress,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ],
        "fmi2FreeInstance" | "fmi2Reset" => &[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ],
        "fmi2SetupExperiment" | "fmi2EnterInitializationMode" => &[Instantiated],
        "fmi2ExitInitializationMode" => &[InitializationMode],
        "fmi2Terminate" => &[StepComplete, StepFailed],
        "fmi2GetReal" | "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => &[
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ],
        "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => {
            &[Instantiated, InitializationMode, StepComplete]
        }
        "fmi2GetFMUstate"
        | "fmi2SetFMUstate"
        | "fmi2FreeFMUstate"
        | "fmi2SerializedFMUstateSize"
        | "fmi2SerializeFMUstate"
        | "fmi2DeSerializeFMUstate" => &[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ],
        "fmi2GetDirectionalDerivative" => &[
            InitializationMode,
            StepComplete,
            StepFailed,
            StepCanceled,
            Terminated,
            Error,
        ],
        "fmi2SetRealInputDerivatives" => &[Instantiated, InitializationMode, StepComplete],
        "fmi2GetRealOutputDerivatives" => {
            &[StepComplete, StepFailed, StepCanceled, Terminated, Error]
        }
        "fmi2DoStep" => &[StepComplete],
        "fmi2CancelStep" => &[StepInProgress],
        "fmi2GetStatus"
        | "fmi2GetRealStatus"
        | "fmi2GetIntegerStatus"
        | "fmi2GetBooleanStatus"
        | "fmi2GetStringStatus" => &[StepComplete, StepInProgress, StepFailed, Terminated],
        other => panic!("not an FMI 2.0 Co-Simulation function: {other}"),
    };
    states.contains(&state)
}

/// Whether fmi2Set* may change `var` in `state` (the footnotes of the table:
/// inputs and tunable parameters until the end; fixed parameters and
/// variables with initial="exact" until fmi2ExitInitializationMode;
/// initial="approx" only before fmi2EnterInitializationMode; calculated
/// variables, constants and the independent variable never).
pub fn settable(var: &Variable, state: State) -> bool {
    use State::*;
    let before_exit = matches!(state, Instantiated | InitializationMode);
    let set_state = matches!(state, Instantiated | InitializationMode | StepComplete);
    if var.variability == "constant" || !set_state {
        return false;
    }
    match var.causality.as_str() {
        "input" => true,
        "parameter" if var.variability == "tunable" => true,
        "parameter" => before_exit,
        "independent" => false,
        // output, local, calculatedParameter: by their `initial`
        _ => match var.initial.as_deref() {
            Some("exact") => before_exit,
            Some("approx") => state == Instantiated,
            _ => false,
        },
    }
}
