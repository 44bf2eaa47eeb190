//! Model exchange: time, continuous states, derivatives, event indicators and the event iteration.

use super::{Instance, Outcome};
use crate::call::{Call, Phase};
use crate::error::{CallError, Fail};
use crate::model::{EventUpdate, Model};
use crate::status::Status;

impl<M: Model> Instance<M> {
    /// The sizes, after checking the call's phase and that `n` is the size `what` has.
    pub(crate) fn exchange_call(
        &self,
        call: Call,
        n: usize,
        indicators: bool,
    ) -> Result<(), Fail<M::Error>> {
        self.require(call)?;
        let sizes = M::MODEL_EXCHANGE.ok_or(CallError::Unsupported(
            "this FMU has no <ModelExchange>: instantiate it for co-simulation",
        ))?;
        let (expected, what) = if indicators {
            (sizes.indicators, "event indicators")
        } else {
            (sizes.states, "continuous states")
        };
        if n != expected {
            return Err(CallError::Argument(format!(
                "the array has {n} elements, expected {expected} ({what} of the model description)"
            ))
            .into());
        }
        Ok(())
    }

    pub fn set_time(&mut self, t: f64) -> Outcome<M> {
        self.require(Call::SetTime)?;
        if !t.is_finite() {
            return Err(CallError::Argument(format!("time = {t} is not finite")).into());
        }
        self.core.time = t;
        self.core.model.exchange_set_time(t);
        Ok(Status::Ok)
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Outcome<M> {
        self.exchange_call(Call::SetContinuousStates, x.len(), false)?;
        if let Some((k, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(CallError::Argument(format!(
                "x[{k}] = {v} is not finite: the states are left as they were"
            ))
            .into());
        }
        self.core.model.exchange_set_states(x);
        Ok(Status::Ok)
    }

    pub fn get_continuous_states(&mut self, out: &mut [f64]) -> Outcome<M> {
        self.exchange_call(Call::GetContinuousStates, out.len(), false)?;
        self.core.model.exchange_states(out);
        Ok(Status::Ok)
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> Outcome<M> {
        self.exchange_call(Call::GetNominalsOfContinuousStates, out.len(), false)?;
        self.core.model.exchange_nominals(out);
        Ok(Status::Ok)
    }

    /// `fmi2GetDerivatives` and `fmi2GetEventIndicators`: a point the model cannot evaluate is
    /// refused with `fmi2Discard` and the reason, as a step the integrator should retake.
    pub fn get_derivatives(&mut self, out: &mut [f64], indicators: bool) -> Outcome<M> {
        let call = if indicators {
            Call::GetEventIndicators
        } else {
            Call::GetDerivatives
        };
        self.exchange_call(call, out.len(), indicators)?;
        let m = &self.core.model;
        let r = if indicators {
            m.exchange_indicators(out)
        } else {
            m.exchange_derivatives(out)
        };
        match r {
            Ok(()) if out.iter().all(|v| v.is_finite()) => Ok(Status::Ok),
            Ok(()) => Err(CallError::Refused {
                status: Status::Discard,
                reason: format!("not finite at t = {} s here: {out:?}", self.core.time),
            }
            .into()),
            Err(reason) => Err(CallError::Refused {
                status: Status::Discard,
                reason: format!("at t = {} s: {reason}", self.core.time),
            }
            .into()),
        }
    }

    pub fn enter_event_mode(&mut self) -> Outcome<M> {
        if !self.exchange {
            // FMI 3.0's co-simulation with Event Mode, where the importer asked for it
            self.require(Call::EnterEventMode)?;
            if !self.event_mode {
                return Err(CallError::Argument(
                    "Event Mode was not asked for at instantiation (eventModeUsed = false): the step handles its events"
                        .into(),
                )
                .into());
            }
            self.core.phase = Phase::EventMode;
            return Ok(Status::Ok);
        }
        self.exchange_call(
            Call::EnterEventMode,
            M::MODEL_EXCHANGE.map_or(0, |e| e.states),
            false,
        )?;
        self.core.phase = Phase::EventMode;
        Ok(Status::Ok)
    }

    /// FMI 3.0: from Event Mode of co-simulation back to stepping.
    pub fn enter_step_mode(&mut self) -> Outcome<M> {
        self.require(Call::EnterStepMode)?;
        self.core.phase = Phase::StepComplete;
        Ok(Status::Ok)
    }

    pub fn enter_continuous_time_mode(&mut self) -> Outcome<M> {
        let n = M::MODEL_EXCHANGE.map_or(0, |e| e.states);
        self.exchange_call(Call::EnterContinuousTimeMode, n, false)?;
        self.core.phase = Phase::ContinuousTimeMode;
        Ok(Status::Ok)
    }

    pub fn new_discrete_states(&mut self) -> Result<EventUpdate, Fail<M::Error>> {
        if !self.exchange {
            // co-simulation with Event Mode: the step has already settled the event
            self.require(Call::NewDiscreteStates)?;
            return Ok(EventUpdate::default());
        }
        let n = M::MODEL_EXCHANGE.map_or(0, |e| e.states);
        self.exchange_call(Call::NewDiscreteStates, n, false)?;
        let t = self.core.time;
        let (model, memo, mut log) = self.log();
        let u = model.exchange_event(t, memo, &mut log);
        if u.terminate {
            self.core.terminated = true;
        }
        Ok(u)
    }

    pub fn completed_integrator_step(&mut self) -> Result<bool, Fail<M::Error>> {
        let n = M::MODEL_EXCHANGE.map_or(0, |e| e.states);
        self.exchange_call(Call::CompletedIntegratorStep, n, false)?;
        let t = self.core.time;
        let (model, memo, mut log) = self.log();
        let event = model.exchange_completed_step(t, memo, &mut log);
        self.core.last_successful_time = t;
        Ok(event)
    }
}
