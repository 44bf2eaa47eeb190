//! The state machines of co-simulation (FMI 2.0.5, section 4.2.4) and model exchange
//! (section 3.2.3): the phases of an instance and, in one table, the phases each function is
//! allowed in. The two share their first and last phases; an instance lives in the phases of
//! the interface it was instantiated for.

/// The states of both state machines (codes as in serialised FMU states).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Instantiated = 0,
    InitializationMode = 1,
    /// co-simulation
    StepComplete = 2,
    StepFailed = 3,
    Terminated = 4,
    Error = 5,
    /// model exchange
    EventMode = 6,
    ContinuousTimeMode = 7,
}

impl Phase {
    pub const ALL: [Phase; 8] = [
        Phase::Instantiated,
        Phase::InitializationMode,
        Phase::StepComplete,
        Phase::StepFailed,
        Phase::Terminated,
        Phase::Error,
        Phase::EventMode,
        Phase::ContinuousTimeMode,
    ];

    /// Whether an instance of model exchange (`me`) or co-simulation can be in this phase.
    pub fn of_interface(self, me: bool) -> bool {
        match self {
            Phase::StepComplete | Phase::StepFailed => !me,
            Phase::EventMode | Phase::ContinuousTimeMode => me,
            _ => true,
        }
    }

    pub fn from_code(c: u8) -> Option<Self> {
        Self::ALL.get(usize::from(c)).copied()
    }

    pub fn name(self) -> &'static str {
        match self {
            Phase::Instantiated => "instantiated",
            Phase::InitializationMode => "initializationMode",
            Phase::StepComplete => "stepComplete",
            Phase::StepFailed => "stepFailed",
            Phase::Terminated => "terminated",
            Phase::Error => "error",
            Phase::EventMode => "eventMode",
            Phase::ContinuousTimeMode => "continuousTimeMode",
        }
    }
}

/// The functions of the API that act on an instance.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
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
    SetTime,
    SetContinuousStates,
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    GetDerivatives,
    GetEventIndicators,
    GetContinuousStates,
    GetNominalsOfContinuousStates,
}

use Phase::*;

const ANY: &[Phase] = &Phase::ALL;
const SETUP: &[Phase] = &[Instantiated];
const SET: &[Phase] = &[
    Instantiated,
    InitializationMode,
    StepComplete,
    EventMode,
    ContinuousTimeMode,
];
const GET: &[Phase] = &[
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
];
/// model exchange: where the continuous states, derivatives and indicators can be read
const ME_GET: &[Phase] = &[EventMode, ContinuousTimeMode, Terminated, Error];
const ME_TIME: &[Phase] = &[EventMode, ContinuousTimeMode];
const STATUS: &[Phase] = &[StepComplete, StepFailed, Terminated];

impl Call {
    /// The function's name in the C API.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::GetReal => "fmi2GetReal",
            Call::GetInteger => "fmi2GetInteger",
            Call::GetBoolean => "fmi2GetBoolean",
            Call::GetString => "fmi2GetString",
            Call::SetReal => "fmi2SetReal",
            Call::SetInteger => "fmi2SetInteger",
            Call::SetBoolean => "fmi2SetBoolean",
            Call::SetString => "fmi2SetString",
            Call::GetFMUstate => "fmi2GetFMUstate",
            Call::SetFMUstate => "fmi2SetFMUstate",
            Call::FreeFMUstate => "fmi2FreeFMUstate",
            Call::SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            Call::SerializeFMUstate => "fmi2SerializeFMUstate",
            Call::DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            Call::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2GetStatus",
            Call::GetRealStatus => "fmi2GetRealStatus",
            Call::GetIntegerStatus => "fmi2GetIntegerStatus",
            Call::GetBooleanStatus => "fmi2GetBooleanStatus",
            Call::GetStringStatus => "fmi2GetStringStatus",
            Call::SetTime => "fmi2SetTime",
            Call::SetContinuousStates => "fmi2SetContinuousStates",
            Call::EnterEventMode => "fmi2EnterEventMode",
            Call::NewDiscreteStates => "fmi2NewDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi2EnterContinuousTimeMode",
            Call::CompletedIntegratorStep => "fmi2CompletedIntegratorStep",
            Call::GetDerivatives => "fmi2GetDerivatives",
            Call::GetEventIndicators => "fmi2GetEventIndicators",
            Call::GetContinuousStates => "fmi2GetContinuousStates",
            Call::GetNominalsOfContinuousStates => "fmi2GetNominalsOfContinuousStates",
        }
    }

    /// The interface the function belongs to: `Some(true)` model exchange only,
    /// `Some(false)` co-simulation only, `None` both. A phase both share (error, terminated)
    /// does not make a function of one interface callable on an instance of the other.
    #[inline]
    pub fn interface(self) -> Option<bool> {
        match self {
            Call::SetTime
            | Call::SetContinuousStates
            | Call::EnterEventMode
            | Call::NewDiscreteStates
            | Call::EnterContinuousTimeMode
            | Call::CompletedIntegratorStep
            | Call::GetDerivatives
            | Call::GetEventIndicators
            | Call::GetContinuousStates
            | Call::GetNominalsOfContinuousStates => Some(true),
            Call::SetRealInputDerivatives
            | Call::GetRealOutputDerivatives
            | Call::DoStep
            | Call::CancelStep
            | Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => Some(false),
            _ => None,
        }
    }

    /// Whether the function may be called on an instance of model exchange (`me`) or
    /// co-simulation.
    #[inline]
    pub fn of_interface(self, me: bool) -> bool {
        self.interface().is_none_or(|i| i == me)
    }

    /// Whether the function may be called in `phase` (by [`Call::allowed`]).
    #[inline]
    pub fn allows(self, phase: Phase) -> bool {
        // One bit per phase, from the table below; the compiler folds the table into a
        // constant per function.
        let mut mask = 0u8;
        for p in self.allowed() {
            mask |= 1 << (*p as u8);
        }
        mask & (1 << (phase as u8)) != 0
    }

    /// The phases the function may be called in: the one table of the state machine.
    #[inline]
    pub fn allowed(self) -> &'static [Phase] {
        match self {
            Call::SetDebugLogging | Call::Reset => ANY,
            Call::SetupExperiment | Call::EnterInitializationMode => SETUP,
            Call::ExitInitializationMode => &[InitializationMode],
            Call::Terminate => &[StepComplete, StepFailed, EventMode, ContinuousTimeMode],
            Call::GetReal | Call::GetInteger | Call::GetBoolean | Call::GetString => GET,
            Call::SetReal | Call::SetInteger | Call::SetBoolean | Call::SetString => SET,
            Call::GetFMUstate
            | Call::SetFMUstate
            | Call::FreeFMUstate
            | Call::SerializedFMUstateSize
            | Call::SerializeFMUstate
            | Call::DeSerializeFMUstate
            | Call::CancelStep => ANY,
            Call::GetDirectionalDerivative => GET,
            Call::SetRealInputDerivatives => SET,
            Call::GetRealOutputDerivatives => &[StepComplete, StepFailed, Terminated, Error],
            Call::DoStep => &[StepComplete],
            Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => STATUS,
            Call::SetTime | Call::EnterEventMode => ME_TIME,
            Call::SetContinuousStates | Call::CompletedIntegratorStep => &[ContinuousTimeMode],
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode => &[EventMode],
            Call::GetDerivatives | Call::GetEventIndicators | Call::GetContinuousStates => ME_GET,
            // (FMI 2.0.3 allows the nominals before initialisation is done too)
            Call::GetNominalsOfContinuousStates => &[
                Instantiated,
                InitializationMode,
                EventMode,
                ContinuousTimeMode,
                Terminated,
                Error,
            ],
        }
    }
}
