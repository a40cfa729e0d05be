//! The FMI 2.0 Co-Simulation state machine (FMI 2.0.4 section 4.2.4): the states
//! an instance can be in and the one table of which function may be called in
//! which state.
//!
//! The standard's states `stepInProgress` and `stepCanceled` cannot occur here:
//! fmi2DoStep is synchronous and never returns `fmi2Pending`, so no asynchronous
//! step can be in progress or be cancelled. They are left out of [`State`]; the
//! functions only allowed in them (fmi2CancelStep) are therefore never allowed.

use std::fmt;

/// Which FMI version's C API an instance was created through. The core
/// (instance, state table, checks, FMU state, logging) is the same for both;
/// the API only decides the names in messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Api {
    Fmi2,
    Fmi3,
}

/// Where an instance is in its life cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset: parameters and start values may be set.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// `slaveInitialized`/`stepComplete`: the last step (or initialisation) succeeded.
    StepComplete,
    /// fmi2DoStep returned fmi2Discard. The instance holds the values of the last
    /// successful communication point (the step was rolled back); the master may
    /// read them, ask fmi2GetRealStatus for the last successful time, restore an
    /// FMU state, terminate or reset, but not step again without one of those.
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// A function returned fmi2Error: values are for debugging only; the master
    /// may restore an FMU state, reset or free the instance.
    Error,
    /// A function returned fmi2Fatal (a panic in the model): only
    /// fmi2FreeInstance is accepted.
    Fatal,
}

impl State {
    pub const ALL: [State; 7] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    /// The state's name in messages of `api`'s instances: FMI 3.0 calls
    /// `stepComplete` Step Mode (a discarded step leaves the instance in Step
    /// Mode with the values of the last communication point, here the
    /// `stepFailed` row of the table).
    pub fn name_in(self, api: Api) -> &'static str {
        match (api, self) {
            (Api::Fmi2, s) => s.name(),
            (Api::Fmi3, State::Instantiated) => "Instantiated",
            (Api::Fmi3, State::InitializationMode) => "Initialization Mode",
            (Api::Fmi3, State::StepComplete) => "Step Mode",
            (Api::Fmi3, State::StepFailed) => "Step Mode after a discarded step",
            (Api::Fmi3, State::Terminated) => "Terminated",
            (Api::Fmi3, State::Error) => "error (a call returned fmi3Error)",
            (Api::Fmi3, State::Fatal) => "fatal (a call returned fmi3Fatal)",
        }
    }

    /// The standard's name of the state, used in log messages.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepFailed => "stepFailed",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }

    const fn bit(self) -> u8 {
        1 << self as u8
    }

    /// Stable encoding for serialized FMU states.
    pub fn to_byte(self) -> u8 {
        self as u8
    }

    pub fn from_byte(b: u8) -> Option<State> {
        State::ALL.get(b as usize).copied()
    }
}

impl fmt::Display for State {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A set of states.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct States(u8);

impl States {
    pub const NONE: States = States(0);

    pub const fn of(states: &[State]) -> States {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i].bit();
            i += 1;
        }
        States(bits)
    }

    pub fn contains(self, s: State) -> bool {
        self.0 & s.bit() != 0
    }

    /// Names of the states in the set, for "expected one of ..." messages.
    pub fn names(self) -> impl Iterator<Item = &'static str> {
        self.names_in(Api::Fmi2)
    }

    /// As [`Self::names`], in `api`'s words.
    pub fn names_in(self, api: Api) -> impl Iterator<Item = &'static str> {
        State::ALL
            .into_iter()
            .filter(move |s| self.contains(*s))
            .map(move |s| s.name_in(api))
    }

    /// Where values can be read (the getters' column of the table).
    pub const READABLE: States = States::of(&[
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
    ]);

    /// Where values can be set (the setters' column; per variable, see `instance.rs`).
    pub const SETTABLE: States = States::of(&[
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
    ]);

    /// Every state but `fatal`.
    pub const ANY_BUT_FATAL: States = States::of(&[
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
    ]);
}

/// Every exported function that takes an instance (fmi2GetTypesPlatform,
/// fmi2GetVersion and fmi2Instantiate have none and are always callable).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Func {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
    /// A function of one API only (FMI 3.0's fmi3EnterStepMode, fmi3GetClock,
    /// ...): its C name and the states it may be called in.
    Named(&'static str, States),
}

impl Func {
    pub const ALL: [Func; 31] = [
        Func::SetDebugLogging,
        Func::FreeInstance,
        Func::SetupExperiment,
        Func::EnterInitializationMode,
        Func::ExitInitializationMode,
        Func::Terminate,
        Func::Reset,
        Func::GetReal,
        Func::GetInteger,
        Func::GetBoolean,
        Func::GetString,
        Func::SetReal,
        Func::SetInteger,
        Func::SetBoolean,
        Func::SetString,
        Func::GetFMUstate,
        Func::SetFMUstate,
        Func::FreeFMUstate,
        Func::SerializedFMUstateSize,
        Func::SerializeFMUstate,
        Func::DeSerializeFMUstate,
        Func::GetDirectionalDerivative,
        Func::SetRealInputDerivatives,
        Func::GetRealOutputDerivatives,
        Func::DoStep,
        Func::CancelStep,
        Func::GetStatus,
        Func::GetRealStatus,
        Func::GetIntegerStatus,
        Func::GetBooleanStatus,
        Func::GetStringStatus,
    ];

    /// The exported C name in `api`: FMI 3.0 renamed the typed getters and
    /// setters (fmi3GetFloat64 for fmi2GetReal, ...), the FMU-state functions
    /// (FMUState) and merged fmi2SetupExperiment into
    /// fmi3EnterInitializationMode. Functions FMI 3.0 does not have keep their
    /// FMI 2.0 name (an FMI 3.0 instance never calls them).
    pub fn name_in(self, api: Api) -> &'static str {
        if api == Api::Fmi2 {
            return self.name();
        }
        match self {
            Func::SetDebugLogging => "fmi3SetDebugLogging",
            Func::FreeInstance => "fmi3FreeInstance",
            Func::SetupExperiment | Func::EnterInitializationMode => "fmi3EnterInitializationMode",
            Func::ExitInitializationMode => "fmi3ExitInitializationMode",
            Func::Terminate => "fmi3Terminate",
            Func::Reset => "fmi3Reset",
            Func::GetReal => "fmi3GetFloat64",
            Func::GetInteger => "fmi3GetInt32",
            Func::GetBoolean => "fmi3GetBoolean",
            Func::GetString => "fmi3GetString",
            Func::SetReal => "fmi3SetFloat64",
            Func::SetInteger => "fmi3SetInt32",
            Func::SetBoolean => "fmi3SetBoolean",
            Func::SetString => "fmi3SetString",
            Func::GetFMUstate => "fmi3GetFMUState",
            Func::SetFMUstate => "fmi3SetFMUState",
            Func::FreeFMUstate => "fmi3FreeFMUState",
            Func::SerializedFMUstateSize => "fmi3SerializedFMUStateSize",
            Func::SerializeFMUstate => "fmi3SerializeFMUState",
            Func::DeSerializeFMUstate => "fmi3DeserializeFMUState",
            Func::GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
            Func::GetRealOutputDerivatives => "fmi3GetOutputDerivatives",
            Func::DoStep => "fmi3DoStep",
            other => other.name(),
        }
    }

    /// The exported C name, used in every log message.
    pub fn name(self) -> &'static str {
        match self {
            Func::Named(name, _) => name,
            Func::SetDebugLogging => "fmi2SetDebugLogging",
            Func::FreeInstance => "fmi2FreeInstance",
            Func::SetupExperiment => "fmi2SetupExperiment",
            Func::EnterInitializationMode => "fmi2EnterInitializationMode",
            Func::ExitInitializationMode => "fmi2ExitInitializationMode",
            Func::Terminate => "fmi2Terminate",
            Func::Reset => "fmi2Reset",
            Func::GetReal => "fmi2GetReal",
            Func::GetInteger => "fmi2GetInteger",
            Func::GetBoolean => "fmi2GetBoolean",
            Func::GetString => "fmi2GetString",
            Func::SetReal => "fmi2SetReal",
            Func::SetInteger => "fmi2SetInteger",
            Func::SetBoolean => "fmi2SetBoolean",
            Func::SetString => "fmi2SetString",
            Func::GetFMUstate => "fmi2GetFMUstate",
            Func::SetFMUstate => "fmi2SetFMUstate",
            Func::FreeFMUstate => "fmi2FreeFMUstate",
            Func::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Func::SerializeFMUstate => "fmi2SerializeFMUstate",
            Func::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Func::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Func::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Func::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Func::DoStep => "fmi2DoStep",
            Func::CancelStep => "fmi2CancelStep",
            Func::GetStatus => "fmi2GetStatus",
            Func::GetRealStatus => "fmi2GetRealStatus",
            Func::GetIntegerStatus => "fmi2GetIntegerStatus",
            Func::GetBooleanStatus => "fmi2GetBooleanStatus",
            Func::GetStringStatus => "fmi2GetStringStatus",
        }
    }

    /// THE table: the states in which each function may be called, column by
    /// column as in the FMI 2.0 Co-Simulation table of section 4.2.4 (with its
    /// `error` column; `stepInProgress`/`stepCanceled` do not exist here).
    ///
    /// One deliberate deviation: fmi2FreeInstance is also accepted in `fatal`.
    /// The standard allows no call there, but a master that frees a fatally
    /// failed instance only wants its memory back, and refusing would leak it
    /// (fmi2FreeInstance has no status to report a refusal with anyway).
    ///
    /// Which *variables* a setter may change in the allowed states (fixed
    /// parameters only before fmi2ExitInitializationMode, and so on) is the
    /// second level of the check, in `instance.rs`.
    pub fn allowed_states(self) -> States {
        use State::*;
        const ANY_BUT_FATAL: States = States::ANY_BUT_FATAL;
        const READABLE: States = States::READABLE;
        const SETTABLE: States = States::SETTABLE;
        match self {
            Func::Named(_, allowed) => allowed,
            Func::SetDebugLogging => ANY_BUT_FATAL,
            Func::FreeInstance => States::of(&[
                Instantiated,
                InitializationMode,
                StepComplete,
                StepFailed,
                Terminated,
                Error,
                Fatal,
            ]),
            Func::SetupExperiment | Func::EnterInitializationMode => States::of(&[Instantiated]),
            Func::ExitInitializationMode => States::of(&[InitializationMode]),
            Func::Terminate => States::of(&[StepComplete, StepFailed]),
            Func::Reset => ANY_BUT_FATAL,
            Func::GetReal | Func::GetInteger | Func::GetBoolean | Func::GetString => READABLE,
            Func::SetReal | Func::SetInteger | Func::SetBoolean | Func::SetString => SETTABLE,
            Func::GetFMUstate
            | Func::SetFMUstate
            | Func::FreeFMUstate
            | Func::SerializedFMUstateSize
            | Func::SerializeFMUstate
            | Func::DeSerializeFMUstate => ANY_BUT_FATAL,
            Func::GetDirectionalDerivative => READABLE,
            Func::SetRealInputDerivatives => SETTABLE,
            Func::GetRealOutputDerivatives => {
                States::of(&[StepComplete, StepFailed, Terminated, Error])
            }
            Func::DoStep => States::of(&[StepComplete]),
            // Only allowed in stepInProgress, which a synchronous doStep never enters.
            Func::CancelStep => States::NONE,
            Func::GetStatus
            | Func::GetRealStatus
            | Func::GetIntegerStatus
            | Func::GetBooleanStatus
            | Func::GetStringStatus => States::of(&[StepComplete, StepFailed, Terminated]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_bytes_round_trip() {
        for s in State::ALL {
            assert_eq!(State::from_byte(s.to_byte()), Some(s));
        }
        assert_eq!(State::from_byte(7), None);
    }

    #[test]
    fn fatal_accepts_only_free_instance() {
        for f in Func::ALL {
            assert_eq!(
                f.allowed_states().contains(State::Fatal),
                f == Func::FreeInstance,
                "{}",
                f.name()
            );
        }
    }

    #[test]
    fn names_are_unique() {
        let mut names: Vec<_> = Func::ALL.iter().map(|f| f.name()).collect();
        names.sort();
        names.dedup();
        assert_eq!(names.len(), Func::ALL.len());
    }
}
