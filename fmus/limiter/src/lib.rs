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
#![deny(
    clippy::unwrap_used,
    clippy::panic,
    clippy::indexing_slicing,
    clippy::undocumented_unsafe_blocks
)]

use fmi_shell::logger::{Category, LogCategory};
use fmi_shell::model::{DefaultExperiment, Info, Log, Restore, StepRequest};
use fmi_shell::state::{Reader, StateError, Writer};
use fmi_shell::variable::{Kind::*, Variable};
use fmi_shell::{at_least, Causality, Initial, VarType, Variability};
use fmi_shell::{Experiment, Fail, Model, Violations};

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Binding {
    Measured,
    U,
    SamplePeriod,
    Target,
    Band,
    UOn,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Limiter {
    pub measured: f64,
    pub u: f64,
    pub sample_period: f64,
    pub target: f64,
    pub band: f64,
    pub u_on: f64,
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
        if self.measured > self.target + self.band {
            self.u_on
        } else if self.measured < self.target - self.band {
            0.0
        } else {
            last
        }
    }

    /// The number of sample instants before `t` (`strictly`) or at or before it.
    fn instants(&self, t: f64, strictly: bool) -> u64 {
        let slack = fmi_shell::clock_slack(t);
        let edge = if strictly { t - slack } else { t + slack };
        let n = ((edge - self.t0) / self.sample_period).floor() + 1.0;
        if n.is_finite() && n > 0.0 {
            n as u64
        } else {
            0
        }
    }

    fn broken(&self) -> Vec<String> {
        [
            at_least("samplePeriod", self.sample_period, 1e-6, "s"),
            at_least("target", self.target, 0.0, "Pa"),
            at_least("band", self.band, 0.0, "Pa"),
            at_least("UOn", self.u_on, 0.0, "V"),
        ]
        .into_iter()
        .flatten()
        .collect()
    }
}

impl Model for Limiter {
    type Binding = Binding;
    type Cache = ();
    type Memo = ();
    type Error = Violations;

    const INFO: Info = Info {
        identifier: "PressureLimiter",
        description: "Electronic pressure limiter: a sampled on/off controller of the magnet valve voltage holding the circuit pressure within target +- band",
        author: env!("CARGO_PKG_AUTHORS"),
        version: env!("CARGO_PKG_VERSION"),
        license: env!("CARGO_PKG_LICENSE"),
        log_categories: &CATEGORIES,
        default_experiment: DefaultExperiment {
            start: 0.0,
            stop: 150.0,
            tolerance: 1e-6,
            step: 1e-2,
        },
        tolerance_range: (1e-12, 1e-2),
        state_magic: *b"PLIMst\0\0",
        state_version: 2,
    };

    fn variables() -> Vec<Variable<Binding>> {
        let u_text = "magnet valve voltage: UOn (the valve shuts) or 0 (it lets air through), applied at sample instants, each the decision of the instant one period before";
        let (c, v, i) = (
            Causality::Output,
            Variability::Discrete,
            Initial::Calculated,
        );
        let mut u = Variable::new(
            "U",
            1,
            VarType::Real,
            c,
            v,
            i,
            None,
            "V",
            u_text,
            Binding::U,
        );
        u.depends_on = Vec::new();
        let text =
            "measured circuit pressure (the brake circuit reservoir), read at sample instants";
        let mut p = Variable::real(Input, "pMeasured", 0, 6e5, "Pa", text, Binding::Measured);
        (p.min, p.nominal, p.display_unit) = (Some(0.0), Some(1e5), Some("bar"));
        let bar = |mut v: Variable<Binding>| {
            v.display_unit = Some("bar");
            v.with_min(0.0)
        };
        vec![
            p,
            u,
            Variable::real(
                Parameter,
                "samplePeriod",
                2,
                0.01,
                "s",
                "sample period of the controller",
                Binding::SamplePeriod,
            )
            .with_min(1e-6),
            bar(Variable::real(
                Parameter,
                "target",
                3,
                8.5e5,
                "Pa",
                "target circuit pressure",
                Binding::Target,
            )),
            bar(Variable::real(
                Parameter,
                "band",
                4,
                0.1e5,
                "Pa",
                "half-width of the hysteresis band around the target",
                Binding::Band,
            )),
            Variable::real(
                Parameter,
                "UOn",
                5,
                24.0,
                "V",
                "voltage that energises the magnet valve",
                Binding::UOn,
            )
            .with_min(0.0),
        ]
    }

    fn new() -> Self {
        Limiter {
            measured: 6e5,
            u: 0.0,
            sample_period: 0.01,
            target: 8.5e5,
            band: 0.1e5,
            u_on: 24.0,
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

    fn real(&self, b: Binding, _: &mut ()) -> f64 {
        match b {
            Binding::Measured => self.measured,
            Binding::U => self.u,
            Binding::SamplePeriod => self.sample_period,
            Binding::Target => self.target,
            Binding::Band => self.band,
            Binding::UOn => self.u_on,
        }
    }

    fn set_real(&mut self, b: Binding, value: f64) {
        match b {
            Binding::Measured => self.measured = value,
            Binding::U => {}
            Binding::SamplePeriod => self.sample_period = value,
            Binding::Target => self.target = value,
            Binding::Band => self.band = value,
            Binding::UOn => self.u_on = value,
        }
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
                let t = self.t0 + apply as f64 * self.sample_period;
                log.debug(
                    SAMPLES,
                    &format!(
                        "t = {t} s: U = {u} V, decided one period earlier on p = {} Pa",
                        self.measured
                    ),
                );
            }
            (self.u, self.applied) = (u, apply);
        }
        Ok(())
    }

    fn write_state(&self, w: &mut Writer) {
        w.fs(&[
            self.measured,
            self.u,
            self.sample_period,
            self.target,
            self.band,
            self.u_on,
            self.t0,
            self.pending,
        ]);
        w.u(self.samples);
        w.u(self.applied);
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        let [measured, u, sample_period, target, band, u_on, t0, pending] = r.fs::<8>("value")?;
        let (samples, applied) = (r.u()?, r.u()?);
        let l = Limiter {
            measured,
            u,
            sample_period,
            target,
            band,
            u_on,
            t0,
            samples,
            applied,
            pending,
        };
        if at.running() {
            if let Some(why) = l.broken().first() {
                return Err(StateError::Contents(why.clone()));
            }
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
