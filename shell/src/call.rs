//! The state machines of co-simulation and model exchange (FMI 2.0.5, sections 4.2.4 and
//! 3.2.3; FMI 3.0, sections 3.2 and 4.2): the phases of an instance and, in one table per
//! standard, the phases each function is allowed in. The interfaces share their first and
//! last phases; an instance lives in the phases of the interface it was instantiated for.
//! The functions are the standards' operations, named in each standard's spelling.

use crate::status::Standard;

/// The states of both state machines, in both standards (the codes are those of serialised
/// FMU states: fixed, whatever the order of the variants).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Instantiated = 0,
    InitializationMode = 1,
    /// co-simulation (FMI 3.0: Step Mode)
    StepComplete = 2,
    /// co-simulation, after a step that did not reach its end (FMI 3.0: a discarded step)
    StepFailed = 3,
    Terminated = 4,
    Error = 5,
    /// model exchange; co-simulation of FMI 3.0 with Event Mode
    EventMode = 6,
    /// model exchange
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

    /// Whether an instance of model exchange (`me`) or co-simulation of `standard` can be
    /// in this phase.
    pub fn of_interface(self, me: bool, standard: Standard) -> bool {
        match self {
            Phase::StepComplete | Phase::StepFailed => !me,
            Phase::EventMode => me || standard == Standard::Fmi3,
            Phase::ContinuousTimeMode => me,
            _ => true,
        }
    }

    /// The code of the phase in serialised FMU states.
    pub fn code(self) -> u8 {
        self as u8
    }

    pub fn from_code(c: u8) -> Option<Self> {
        Self::ALL.iter().copied().find(|p| p.code() == c)
    }

    /// The phase's name in the standard's state machine.
    pub fn name(self, standard: Standard) -> &'static str {
        match (self, standard) {
            (Phase::Instantiated, _) => "instantiated",
            (Phase::InitializationMode, _) => "initializationMode",
            (Phase::StepComplete, Standard::Fmi2) => "stepComplete",
            (Phase::StepComplete, Standard::Fmi3) => "stepMode",
            (Phase::StepFailed, Standard::Fmi2) => "stepFailed",
            (Phase::StepFailed, Standard::Fmi3) => "stepDiscarded",
            (Phase::Terminated, _) => "terminated",
            (Phase::Error, _) => "error",
            (Phase::EventMode, _) => "eventMode",
            (Phase::ContinuousTimeMode, _) => "continuousTimeMode",
        }
    }

    #[inline]
    pub const fn bit(self) -> u32 {
        1 << (self as u32)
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
    // FMI 3.0 only
    /// `fmi3GetInt64`, which reads the Enumerations
    GetInt64,
    /// `fmi3SetInt64`, which sets the Enumerations
    SetInt64,
    EnterStepMode,
    GetAdjointDerivative,
    GetNumberOfEventIndicators,
    GetNumberOfContinuousStates,
    /// a getter of a type the FMU has no variables of, by its name (`fmi3GetFloat32`, ...)
    GetOther(&'static str),
    /// a setter of a type the FMU has no variables of, by its name
    SetOther(&'static str),
    /// a function of a capability the FMU does not have (clocks, configuration, dependency
    /// information), by its name
    Unavailable(&'static str),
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
    /// The function's name in the C API of `standard`.
    pub fn name(self, standard: Standard) -> &'static str {
        match standard {
            Standard::Fmi2 => self.fmi2_name(),
            Standard::Fmi3 => self.fmi3_name(),
        }
    }

    fn fmi3_name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi3SetDebugLogging",
            Call::SetupExperiment | Call::EnterInitializationMode => "fmi3EnterInitializationMode",
            Call::ExitInitializationMode => "fmi3ExitInitializationMode",
            Call::Terminate => "fmi3Terminate",
            Call::Reset => "fmi3Reset",
            Call::GetReal => "fmi3GetFloat64",
            Call::GetInteger => "fmi3GetInt32",
            Call::GetBoolean => "fmi3GetBoolean",
            Call::GetString => "fmi3GetString",
            Call::SetReal => "fmi3SetFloat64",
            Call::SetInteger => "fmi3SetInt32",
            Call::SetBoolean => "fmi3SetBoolean",
            Call::SetString => "fmi3SetString",
            Call::GetFMUstate => "fmi3GetFMUState",
            Call::SetFMUstate => "fmi3SetFMUState",
            Call::FreeFMUstate => "fmi3FreeFMUState",
            Call::SerializedFMUstateSize => "fmi3SerializedFMUStateSize",
            Call::SerializeFMUstate => "fmi3SerializeFMUState",
            Call::DeSerializeFMUstate => "fmi3DeserializeFMUState",
            Call::GetDirectionalDerivative => "fmi3GetDirectionalDerivative",
            Call::GetRealOutputDerivatives => "fmi3GetOutputDerivatives",
            Call::DoStep => "fmi3DoStep",
            Call::SetTime => "fmi3SetTime",
            Call::SetContinuousStates => "fmi3SetContinuousStates",
            Call::EnterEventMode => "fmi3EnterEventMode",
            Call::NewDiscreteStates => "fmi3UpdateDiscreteStates",
            Call::EnterContinuousTimeMode => "fmi3EnterContinuousTimeMode",
            Call::CompletedIntegratorStep => "fmi3CompletedIntegratorStep",
            Call::GetDerivatives => "fmi3GetContinuousStateDerivatives",
            Call::GetEventIndicators => "fmi3GetEventIndicators",
            Call::GetContinuousStates => "fmi3GetContinuousStates",
            Call::GetNominalsOfContinuousStates => "fmi3GetNominalsOfContinuousStates",
            Call::EnterStepMode => "fmi3EnterStepMode",
            Call::GetInt64 => "fmi3GetInt64",
            Call::SetInt64 => "fmi3SetInt64",
            Call::GetAdjointDerivative => "fmi3GetAdjointDerivative",
            Call::GetNumberOfEventIndicators => "fmi3GetNumberOfEventIndicators",
            Call::GetNumberOfContinuousStates => "fmi3GetNumberOfContinuousStates",
            Call::GetOther(name) | Call::SetOther(name) | Call::Unavailable(name) => name,
            // FMI 2.0 only: never called through FMI 3.0
            Call::SetRealInputDerivatives
            | Call::CancelStep
            | Call::GetStatus
            | Call::GetRealStatus
            | Call::GetIntegerStatus
            | Call::GetBooleanStatus
            | Call::GetStringStatus => self.fmi2_name(),
        }
    }

    fn fmi2_name(self) -> &'static str {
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
            Call::GetOther(name) | Call::SetOther(name) | Call::Unavailable(name) => name,
            // FMI 3.0 only: never called through FMI 2.0
            Call::EnterStepMode => "fmi3EnterStepMode",
            Call::GetInt64 => "fmi3GetInt64",
            Call::SetInt64 => "fmi3SetInt64",
            Call::GetAdjointDerivative => "fmi3GetAdjointDerivative",
            Call::GetNumberOfEventIndicators => "fmi3GetNumberOfEventIndicators",
            Call::GetNumberOfContinuousStates => "fmi3GetNumberOfContinuousStates",
        }
    }

    /// The interface the function belongs to in `standard`: `Some(true)` model exchange
    /// only, `Some(false)` co-simulation only, `None` both. A phase both share (error,
    /// terminated) does not make a function of one interface callable on an instance of the
    /// other.
    // inline(always) here and below: with the function a constant at each call site, the
    // tables fold into a mask per function, and the check of every call costs a few
    // instructions (callgrind: 70 a call before)
    #[inline(always)]
    pub fn interface(self, standard: Standard) -> Option<bool> {
        match self {
            // FMI 3.0: co-simulation with Event Mode has them too
            Call::EnterEventMode | Call::NewDiscreteStates if standard == Standard::Fmi3 => None,
            Call::SetTime
            | Call::SetContinuousStates
            | Call::EnterEventMode
            | Call::NewDiscreteStates
            | Call::GetNumberOfEventIndicators
            | Call::GetNumberOfContinuousStates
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
            | Call::GetStringStatus
            | Call::EnterStepMode => Some(false),
            _ => None,
        }
    }

    /// Whether the function may be called on an instance of model exchange (`me`) or
    /// co-simulation of `standard`.
    #[inline(always)]
    pub fn of_interface(self, me: bool, standard: Standard) -> bool {
        self.interface(standard).is_none_or(|i| i == me)
    }

    /// Whether the function may be called in `phase` (by [`Call::allowed`]).
    #[inline(always)]
    pub fn allows(self, phase: Phase, standard: Standard) -> bool {
        // One bit per phase, from the table below; the compiler folds the table into a
        // constant per function.
        let mut mask = 0u32;
        for p in self.allowed(standard) {
            mask |= p.bit();
        }
        mask & phase.bit() != 0
    }

    /// The phases the function may be called in, in `standard`: the state machine's table.
    #[inline(always)]
    pub fn allowed(self, standard: Standard) -> &'static [Phase] {
        match standard {
            Standard::Fmi2 => self.allowed_fmi2(),
            Standard::Fmi3 => self.allowed_fmi3(),
        }
    }

    /// FMI 3.0 (the table of section 2.3 and the Reference FMUs' masks): where it differs
    /// from FMI 2.0, and its own functions.
    #[inline(always)]
    fn allowed_fmi3(self) -> &'static [Phase] {
        match self {
            Call::EnterEventMode => &[ContinuousTimeMode, StepComplete],
            Call::EnterStepMode => &[EventMode],
            Call::GetAdjointDerivative => GET,
            Call::GetNumberOfEventIndicators | Call::GetNumberOfContinuousStates => ANY,
            Call::GetOther(_) | Call::GetInt64 => GET,
            Call::SetOther(_) | Call::SetInt64 => SET,
            _ => self.allowed_fmi2(),
        }
    }

    #[inline(always)]
    fn allowed_fmi2(self) -> &'static [Phase] {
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
            Call::Unavailable(_) => ANY,
            // FMI 3.0 only
            Call::EnterStepMode
            | Call::GetInt64
            | Call::SetInt64
            | Call::GetAdjointDerivative
            | Call::GetNumberOfEventIndicators
            | Call::GetNumberOfContinuousStates
            | Call::GetOther(_)
            | Call::SetOther(_) => &[],
        }
    }
}

/// The phases a variable of `causality` and `initial` may be set in, a bit per [`Phase`]
/// (FMI 2.0.5 table of section 4.2.4; inputs also before initialisation, as FMPy and the
/// Compliance Checker do).
pub const fn settable_phases(
    causality: crate::variable::Causality,
    initial: crate::variable::Initial,
) -> u8 {
    use crate::variable::{Causality, Initial};
    match (causality, initial) {
        (Causality::Input, _) => u8::MAX,
        (Causality::Parameter | Causality::Output, Initial::Exact) => {
            (Phase::Instantiated.bit() | Phase::InitializationMode.bit()) as u8
        }
        _ => 0,
    }
}
