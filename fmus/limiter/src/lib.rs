//! `PressureLimiter`: the electronic pressure limiter of a truck air-brake circuit (the paper's
//! control aim C1), a discrete on/off controller of the protection valve's magnet valve. At
//! each sample instant `t0 + k*samplePeriod` (k >= 0) it reads the measured circuit pressure
//! and decides `UOn` (the valve shuts) above `target + band`, 0 (the valve lets air
//! through) below `target - band`, and its last decision in between. It applies each decision
//! at the next sample instant, one period later, the logical execution time of a periodic
//! task in a brake ECU; `U` is 0 until the first. So its timing is the same at any
//! communication step that divides the period: an importer stepping to the sample instants
//! hands it the pressure of the instant (the input set at the start of the step that begins
//! there) and reads the decision exactly one period later (the output at the end of the step
//! that ends there), where a controller applying its decision at once would act on a pressure
//! one communication step old, and so behave differently at every step.

use fmi_shell::logger::{Category, LogCategory};
use fmi_shell::model::{Info, Log, Restore, StepRequest};
use fmi_shell::state::{Reader, StateError, Writer};
use fmi_shell::{Experiment, Fail, Model, Violations};

model_fields::declare! {
    /// Where each of the limiter's variables lives.
    Limiter, pub enum Binding {
        /// What the limiter reads.
        pub struct Inputs at 0 in (inputs) {
            measured: Input "pMeasured" "Pa" = 6e5, min 0.0, nominal 1e5, display "bar"
                => "measured circuit pressure (the brake circuit reservoir), read at sample instants";
        }
        /// What it decides ([`Limiter::outputs`]).
        pub struct Outputs at 1 from (outputs) {
            u: Output "U" "V", discrete true
                => "magnet valve voltage: UOn (the valve shuts) or 0 (it lets air through), applied at sample instants, each the decision of the instant one period before";
        }
        /// The controller's settings.
        pub struct Params at 2 in (params) {
            sample_period: Parameter "samplePeriod" "s" = 0.01, min 1e-6
                => "sample period of the controller";
            target: Parameter "target" "Pa" = 8.5e5, min 0.0, display "bar"
                => "target circuit pressure";
            band: Parameter "band" "Pa" = 0.1e5, min 0.0, display "bar"
                => "half-width of the hysteresis band around the target";
            u_on: Parameter "UOn" "V" = 24.0, min 0.0 => "voltage that energises the magnet valve";
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Limiter {
    pub inputs: Inputs,
    pub params: Params,
    pub u: f64,
    /// the start, and the number of sample instants since it at which the pressure was read
    /// (the first at the start) and at which a decision was applied (the first one period
    /// after it)
    pub t0: f64,
    pub samples: u64,
    pub applied: u64,
    /// the decision of the latest sample, to be applied at the next sample instant
    pub pending: f64,
}

const SAMPLES: Category = Category(0);
const CATEGORIES: [LogCategory; 1] = [LogCategory {
    name: c"logSamples",
    description: "each sample that switches U, with the pressure it read",
}];

impl Limiter {
    /// The decision of a sample on the pressure it reads, after the decision `last`.
    fn decide(&self, last: f64) -> f64 {
        let (p, measured) = (&self.params, self.inputs.measured);
        if measured > p.target + p.band {
            p.u_on
        } else if measured < p.target - p.band {
            0.0
        } else {
            last
        }
    }

    /// The number of sample instants before `t` (`strictly`) or at or before it.
    fn instants(&self, t: f64, strictly: bool) -> u64 {
        fmi_shell::sample_instants(self.t0, self.params.sample_period, t, strictly)
    }

    fn outputs(&self) -> Outputs {
        Outputs { u: self.u }
    }

    fn broken(&self) -> Vec<String> {
        self.params.violations()
    }
}

impl Model for Limiter {
    type Error = Violations;

    const INFO: Info = fmi_shell::info!(
        "PressureLimiter",
        "Electronic pressure limiter: a sampled on/off controller of the magnet valve voltage holding the circuit pressure within target +- band",
        *b"PLIMst\0\0"
    )
    .experiment(0.0, 150.0, 1e-2)
    .log_categories(&CATEGORIES)
    .state_version(3);

    fmi_shell::declared_values!();

    fn new() -> Self {
        Limiter {
            inputs: Inputs::start(),
            params: Params::start(),
            u: 0.0,
            t0: 0.0,
            samples: 0,
            applied: 0,
            pending: 0.0,
        }
    }

    fn initialize(
        &mut self,
        exp: &Experiment,
        _: &mut (),
        _: &mut Log<'_>,
    ) -> Result<(), Violations> {
        Violations::check(self.broken())?;
        (self.t0, self.samples, self.applied) = (exp.start_time, 0, 0);
        (self.u, self.pending) = (0.0, 0.0);
        Ok(())
    }

    fn step(
        &mut self,
        r: &StepRequest,
        _: &mut (),
        log: &mut Log<'_>,
    ) -> Result<(), Fail<Violations>> {
        // Sample instants in [from, to) read the input, which is held over the step: the
        // pressure of the instant when the step begins there. Instants in (from, to] apply
        // the decision of the instant before. With the input held, every read in a step
        // decides alike (a decision on the same pressure is idempotent), so a step of any
        // length costs the same; counting instants from t0 keeps the clock from drifting.
        let read = self.instants(r.to, true);
        // Decisions applied: one for each instant after the first, at or before `to`.
        let apply = self.instants(r.to, false).saturating_sub(1);
        let before = self.pending;
        let first_read = self.samples;
        if read > self.samples {
            self.pending = self.decide(before);
            self.samples = read;
        }
        if apply > self.applied {
            // The decision applied at the last instant is that of the instant before it: read
            // in this step, or else the latest read before it.
            let last = apply - 1;
            let u = if last >= first_read {
                self.pending
            } else {
                before
            };
            if u != self.u {
                let t = self.t0 + apply as f64 * self.params.sample_period;
                log.debug(
                    SAMPLES,
                    &format!(
                        "t = {t} s: U = {u} V, decided one period earlier on p = {} Pa",
                        self.inputs.measured
                    ),
                );
            }
            (self.u, self.applied) = (u, apply);
        }
        Ok(())
    }

    fn write_state(&self, w: &mut Writer) {
        w.fs(&self.stored());
        w.fs(&[self.u, self.t0, self.pending]);
        w.u(self.samples);
        w.u(self.applied);
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        let mut l = Limiter::new();
        l.restore(r.fs("declared value")?);
        let [u, t0, pending] = r.fs::<3>("value")?;
        let (samples, applied) = (r.u()?, r.u()?);
        (l.u, l.t0, l.pending, l.samples, l.applied) = (u, t0, pending, samples, applied);
        let u_on = l.params.u_on;
        at.parameters(l.broken())?;
        if at.running() {
            let decided = |x: f64| x == 0.0 || x == u_on;
            if !(decided(u) && decided(pending))
                || t0 != at.experiment.start_time
                || applied > samples
            {
                return Err(StateError::Contents(
                    "U or the sample clock inconsistent".into(),
                ));
            }
        }
        Ok(l)
    }
}

/// The C functions of the binary.
#[cfg(feature = "fmi2")]
pub mod exports {
    fmi_shell::export_fmi2!(super::Limiter);
}
