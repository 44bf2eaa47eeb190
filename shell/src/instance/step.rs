//! The communication step: the target checked against the FMU's clock and the stop time, the model's step, its end and its failure.

use super::{Instance, Outcome};
use crate::call::{Call, Phase};
use crate::error::{CallError, Fail, ModelError, Seconds};
use crate::model::{Model, StepRequest};
use crate::status::Status;

impl<M: Model> Instance<M> {
    /// The communication point `tc + h` after checking it against the FMU's clock: the
    /// checks of [`Instance::target_refusal`], each written so that a NaN fails it.
    #[inline(always)]
    pub(crate) fn target(&self, tc: f64, h: f64) -> Result<StepRequest, Fail<M::Error>> {
        let c = &self.core;
        let t = c.time;
        let to = t + h;
        let slack = crate::model::clock_slack(t) + 1e-6 * h;
        let stop_time = c.experiment.stop_time;
        // With the clock finite, `to` past it and finite is `h` finite and > 0.
        let ok = to > t
            && to < f64::INFINITY
            && (tc - t).abs() <= slack
            && to <= c.experiment.stop_reach() + 1e-6 * h;
        if !ok {
            return Err(self.target_refusal(tc, h));
        }
        Ok(StepRequest {
            from: t,
            to,
            // a stop time is finite: no NaN to order
            stop: match stop_time {
                Some(s) if s > to => s,
                Some(_) => to,
                None => f64::INFINITY,
            },
        })
    }

    /// Why [`Instance::target`] refused the step.
    #[cold]
    #[inline(never)]
    pub(crate) fn target_refusal(&self, tc: f64, h: f64) -> Fail<M::Error> {
        match self.target_checked(tc, h) {
            Err(e) => e,
            Ok(req) => CallError::Argument(format!(
                "the step from t = {} s to {} s is refused",
                Seconds(req.from),
                Seconds(req.to)
            ))
            .into(),
        }
    }

    /// The step's checks one by one, each with its message.
    pub(crate) fn target_checked(&self, tc: f64, h: f64) -> Result<StepRequest, Fail<M::Error>> {
        let c = &self.core;
        if !(h.is_finite() && h > 0.0) {
            return Err(CallError::Argument(format!(
                "communicationStepSize = {h} must be finite and > 0"
            ))
            .into());
        }
        // The importer's time may differ from the FMU's clock by the round-off its own grid
        // accumulates (a t = n*h master against the FMU's sum of steps drifts by up to about
        // n*eps*t): 1e-9 relative covers ten million steps.
        let slack = crate::model::clock_slack(c.time) + 1e-6 * h;
        if !tc.is_finite() || (tc - c.time).abs() > slack {
            return Err(CallError::Argument(format!(
                "currentCommunicationPoint = {tc} s, but the FMU is at t = {} s (expected within {slack:e} s)",
                c.time
            )).into());
        }
        let to = c.time + h;
        if !(to.is_finite() && to > c.time) {
            return Err(CallError::Argument(format!(
                "the step from t = {} s by {h:e} s does not move the clock (t + h = {to}): the step is below the clock's resolution or leaves the range of numbers",
                c.time
            )).into());
        }
        let stop_time = c.experiment.stop_time;
        if let Some(stop) = stop_time {
            if to > c.experiment.stop_reach() + 1e-6 * h {
                return Err(CallError::Argument(format!(
                    "the step to t = {to} s passes stopTime = {stop} s"
                ))
                .into());
            }
        }
        Ok(StepRequest {
            from: c.time,
            to,
            stop: stop_time.map_or(f64::INFINITY, |s| s.max(to)),
        })
    }

    #[inline(always)]
    pub fn do_step(&mut self, tc: f64, h: f64) -> Outcome<M> {
        self.require(Call::DoStep)?;
        let req = self.target(tc, h)?;
        self.returned_early = false;
        if M::EVENT_MODE && self.event_mode && self.early_return {
            return self.step_until_event(&req);
        }
        let (model, memo, mut log) = self.log();
        match model.step(&req, memo, &mut log) {
            Ok(()) => self.stepped(req.to),
            Err(e) => Err(self.step_failed(e)),
        }
    }

    /// FMI 3.0's step that may end early at an event (`earlyReturnAllowed`).
    #[inline(never)]
    pub(crate) fn step_until_event(&mut self, req: &StepRequest) -> Outcome<M> {
        let (model, memo, mut log) = self.log();
        match model.step_until_event(req, memo, &mut log) {
            Ok(at) => {
                self.returned_early = at.is_some();
                self.stepped(at.unwrap_or(req.to))
            }
            Err(e) => Err(self.step_failed(e)),
        }
    }

    /// The step to `end` stands: the log lines held for it go out, and the clock moves there.
    #[inline(always)]
    pub(crate) fn stepped(&mut self, end: f64) -> Outcome<M> {
        self.log().2.send_due(end);
        self.clock_to(end);
        Ok(Status::Ok)
    }

    /// The clock at the end of a step that stands (the quick one included).
    #[inline(always)]
    pub(crate) fn clock_to(&mut self, end: f64) {
        self.core.time = end;
        self.core.last_successful_time = end;
    }

    /// A step that failed: the instance keeps its clock, and ends if the model says so.
    #[cold]
    #[inline(never)]
    pub(crate) fn step_failed(&mut self, e: Fail<M::Error>) -> Fail<M::Error> {
        let c = &mut self.core;
        c.phase = Phase::StepFailed;
        c.last_successful_time = c.time;
        c.terminated = match &*e {
            CallError::StepFailed { error, .. } | CallError::Model(error) => error.terminal(),
            _ => false,
        };
        e
    }
}
