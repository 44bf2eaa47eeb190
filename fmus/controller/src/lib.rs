//! `PressureController`: a pressure controller of a circuit without a reservoir, designed from
//! the valve model (the paper's purpose; issue 32, `docs/control.md`). Like `PressureLimiter`
//! it reads the circuit pressure at each sample instant `t0 + k*samplePeriod` and applies each
//! decision one period later (the logical execution time of a periodic ECU task), switching
//! `U` between 0 and `UOn`. Unlike it, it also reads the supply pressure: while the supply
//! cannot overshoot the target it holds the valve open, and once it can it releases the
//! magnet valve in pulses sized from what one release admits by the model
//! ([`table`]), learning online how much longer or shorter this valve's dead time is
//! ([`pulse`]).
//!
//! | module | what it holds |
//! |---|---|
//! | [`table`] | what one release admits, from the valve model (built from `release-table.csv`) |
//! | [`pulse`] | the decision of each sample, and what it learns |

pub mod pulse;
pub mod table;

use fmi_shell::logger::{Category, LogCategory};
use fmi_shell::model::{Info, Log, Restore, StepRequest};
use fmi_shell::state::{Reader, StateError, Writer};
use fmi_shell::{Experiment, Fail, Model, Violations};
use pulse::{Decision, Design, Phase, Pulser, Started};

model_fields::declare! {
    /// Where each of the controller's variables lives.
    Controller, pub enum Binding {
        /// What the controller reads.
        pub struct Inputs at 0 in (inputs) {
            measured: Input "pMeasured" "Pa" = 6e5, min 0.0, nominal 1e5, display "bar"
                => "measured circuit pressure, read at sample instants";
            supply: Input "pSupply" "Pa" = 6e5, min 0.0, nominal 1e5, display "bar"
                => "measured supply pressure (the protection valve's input chamber), read at sample instants";
        }
        /// What it decides ([`Controller::outputs`]).
        pub struct Outputs at 2 from (outputs) {
            u: Output "U" "V", discrete true
                => "magnet valve voltage: UOn (the valve shuts) or 0 (it may open), applied at sample instants, each the decision of the instant one period before";
            shift: Output "deadTimeShift" "s", discrete true
                => "how much longer this valve's dead time is than the model's, learnt from the pulses (negative: shorter)";
        }
        /// The design's settings (docs/control.md).
        pub struct Params at 4 in (params) {
            sample_period: Parameter "samplePeriod" "s" = 0.01, min 1e-4, max 0.05
                => "sample period of the controller";
            target: Parameter "target" "Pa" = 8.5e5, min 2e5, max 1.2e6, display "bar"
                => "target circuit pressure";
            u_on: Parameter "UOn" "V" = 24.0, min 0.0 => "voltage that energises the magnet valve";
            trigger: Parameter "trigger" "Pa" = 0.15e5, min 0.0, display "bar"
                => "a pulse starts once the circuit pressure is this far below the target";
            ceiling: Parameter "ceiling" "Pa" = 0.3e5, min 0.0, display "bar"
                => "a pulse is sized to land at most this far above the target";
            rescue: Parameter "rescue" "Pa" = 0.45e5, min 0.0, display "bar"
                => "below target - rescue, once the target was reached, the smallest pulse that admits anything is taken even where it may land above the ceiling";
            useful: Parameter "useful" "Pa" = 500.0, min 0.0, display "bar"
                => "a pulse whose rise by the table is less than this admits nothing worth it";
            settle: Parameter "settle" "s" = 0.12, min 0.0, max 10.0
                => "time from the end of a pulse until its rise is read and learnt from";
            gain: Parameter "gain" "" = 0.5, min 0.0, max 1.0
                => "how far one pulse's lesson moves the learnt shift of the dead time";
            max_shift: Parameter "maxShift" "s" = 0.012, min 0.0, max 0.05
                => "the learnt shift of the dead time stays within +- this";
            volume: Parameter "circuitVolume" "m3" = 1.5e-3, min 1e-5, max 1.0
                => "volume of the circuit the controller fills (the table is for 1.5 L and scales with it)";
            longest: Parameter "longestPulse" "s" = 0.08, min 0.0, max 1.0
                => "the longest pulse";
        }
        /// The leak watch's settings (docs/control.md, isolation of a broken circuit).
        pub struct Watch at 16 in (watch) {
            isolate: Parameter Boolean "isolate" "" = 0.0
                => "watch for a broken circuit: a fall faster than leakRate with the valve shut (or held open on a low supply) and no consumption signalled holds the valve shut for up to leakTest; a fall still going on then declares the circuit broken and its valve stays shut to the end (false: never)";
            leak_rate: Parameter "leakRate" "Pa/s" = 0.2e5, above 0.0
                => "a fall of the circuit pressure faster than this is tested as a possible leak";
            leak_test: Parameter "leakTest" "s" = 1.0, min 0.0, max 10.0
                => "how long a fall may go on, the valve held shut, before the circuit is declared broken: longer than a brake application's or a consumer's draw";
        }
        /// What the ECU knows of the circuit's consumers.
        pub struct Signals at 19 in (signals) {
            consumption: Input Boolean "consumption" "" = 0.0
                => "a consumption of the circuit is signalled (a brake application, a consumer switched on): the leak watch is suspended while it is";
        }
        /// The leak watch's verdict ([`Controller::verdict`]).
        pub struct Verdict at 20 from (verdict) {
            isolated: Output Boolean "isolated" ""
                => "the circuit has been declared broken and its valve is held shut (true) to the end";
            tests: Local Integer "leakTests" ""
                => "leak tests started so far: falls faster than leakRate that held the valve shut";
            longest_test: Local "longestLeakTest" "s"
                => "how long the longest leak test that ended without declaring the circuit broken lasted (a brake application's or a draw's fall); against leakTest, the margin to a false alarm";
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct Controller {
    pub inputs: Inputs,
    pub params: Params,
    pub watch: Watch,
    pub signals: Signals,
    pub u: f64,
    /// the start, and the number of sample instants since it at which the pressures were
    /// read (the first at the start) and at which a decision was applied (the first one
    /// period after it)
    pub t0: f64,
    pub samples: u64,
    pub applied: u64,
    /// the decisions of the latest two samples read (the latest last), as voltages
    pub decided: [f64; 2],
    pub pulser: Pulser,
}

const SAMPLES: Category = Category(0);
const ISOLATION: Category = Category(1);
const CATEGORIES: [LogCategory; 2] = [
    LogCategory {
        name: c"logSamples",
        description: "each sample that switches U, with the pressures it read and the shift learnt",
    },
    LogCategory {
        name: c"logIsolation",
        description: "the sample at which the leak watch declares the circuit broken, and why",
    },
];

impl Controller {
    fn design(&self) -> Design {
        let p = &self.params;
        let samples = |s: f64| (s / p.sample_period).round().max(0.0) as u32;
        Design {
            period: p.sample_period,
            target: p.target,
            trigger: p.trigger,
            ceiling: p.ceiling,
            rescue: p.rescue,
            useful: p.useful,
            settle: samples(p.settle).max(1),
            gain: p.gain,
            max_shift: p.max_shift,
            volume: p.volume,
            longest: samples(p.longest),
            isolate: self.watch.isolate != 0.0,
            leak_rate: self.watch.leak_rate,
            test: samples(self.watch.leak_test).max(1),
        }
    }

    fn verdict(&self) -> Verdict {
        Verdict {
            isolated: f64::from(u8::from(self.pulser.isolated())),
            tests: self.pulser.tests as f64,
            longest_test: f64::from(self.pulser.longest_test) * self.params.sample_period,
        }
    }

    /// The number of sample instants before `t` (`strictly`) or at or before it.
    fn instants(&self, t: f64, strictly: bool) -> u64 {
        fmi_shell::sample_instants(self.t0, self.params.sample_period, t, strictly)
    }

    fn outputs(&self) -> Outputs {
        Outputs {
            u: self.u,
            shift: self.pulser.shift,
        }
    }

    fn broken(&self) -> Vec<String> {
        let mut broken = self.params.violations();
        broken.extend(self.watch.violations());
        let p = &self.params;
        if p.settle < p.sample_period {
            broken.push(format!(
                "settle = {} s is shorter than one sample period ({} s)",
                p.settle, p.sample_period
            ));
        }
        broken
    }
}

impl Model for Controller {
    type Error = Violations;

    const INFO: Info = fmi_shell::info!(
        "PressureController",
        "Pressure controller of a circuit without a reservoir, designed from the protection valve model: pulses of the magnet valve sized from what one release admits, the dead time learnt online",
        *b"PCTLst\0\0"
    )
    .experiment(0.0, 150.0, 1e-2)
    .log_categories(&CATEGORIES)
    .state_version(2);

    fmi_shell::declared_values!();

    fn new() -> Self {
        Controller {
            inputs: Inputs::start(),
            params: Params::start(),
            watch: Watch::start(),
            signals: Signals::start(),
            u: 0.0,
            t0: 0.0,
            samples: 0,
            applied: 0,
            decided: [0.0; 2],
            pulser: Pulser::default(),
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
        (self.u, self.decided, self.pulser) = (0.0, [0.0; 2], Pulser::default());
        Ok(())
    }

    fn step(
        &mut self,
        r: &StepRequest,
        _: &mut (),
        log: &mut Log<'_>,
    ) -> Result<(), Fail<Violations>> {
        // As the limiter: the instants in [from, to) read the inputs held over the step, and
        // those in (from, to] apply the decision of the instant before. Each instant read
        // advances the pulse cycle by one sample, in order.
        let read = self.instants(r.to, true);
        let apply = self.instants(r.to, false).saturating_sub(1);
        let design = self.design();
        let (p, supply) = (self.inputs.measured, self.inputs.supply);
        let consuming = self.signals.consumption != 0.0;
        while self.samples < read {
            let was_isolated = self.pulser.isolated();
            let u = match self.pulser.decide(&design, p, supply, consuming) {
                Decision::Release => 0.0,
                Decision::Energise => self.params.u_on,
            };
            if self.pulser.isolated() && !was_isolated {
                let t = self.t0 + self.samples as f64 * self.params.sample_period;
                log.debug(
                    ISOLATION,
                    &format!(
                    "t = {t} s: the circuit is declared broken and its valve held shut: its pressure ({p} Pa) fell faster than leakRate = {} Pa/s for leakTest = {} s with the valve shut and no consumption signalled",
                    self.watch.leak_rate, self.watch.leak_test
                    ),
                );
            }
            let [_, latest] = self.decided;
            self.decided = [latest, u];
            self.samples += 1;
        }
        if apply > self.applied {
            // the decision applied at the last instant is that of the instant before it: the
            // latest read (apply == read) or the one before (an instant at `to` not yet read)
            let [before, latest] = self.decided;
            let u = if apply >= read { latest } else { before };
            if u != self.u {
                let t = self.t0 + apply as f64 * self.params.sample_period;
                log.debug(
                    SAMPLES,
                    &format!(
                        "t = {t} s: U = {u} V, decided one period earlier on p = {p} Pa, supply {supply} Pa; dead time shift {} s",
                        self.pulser.shift
                    ),
                );
            }
            (self.u, self.applied) = (u, apply);
        }
        Ok(())
    }

    fn write_state(&self, w: &mut Writer) {
        w.fs(&self.stored());
        let s = &self.pulser.started;
        let [before, latest] = self.decided;
        w.fs(&[self.u, self.t0, before, latest, self.pulser.shift]);
        w.fs(&[s.length, s.pressure, s.supply, s.drift]);
        w.fs(&self.pulser.recent);
        let (code, n) = self.pulser.phase.code();
        w.u(u64::from(code));
        w.u(u64::from(n));
        w.u(u64::from(self.pulser.n_recent));
        w.u(u64::from(self.pulser.reached));
        w.u(self.samples);
        w.u(self.applied);
        w.u(self.pulser.tests);
        w.u(u64::from(self.pulser.longest_test));
    }

    fn read_state(r: &mut Reader<'_>, at: &Restore) -> Result<Self, StateError> {
        let mut c = Controller::new();
        c.restore(r.fs("declared value")?);
        let [u, t0, d0, d1, shift] = r.fs::<5>("value")?;
        let [length, pressure, supply, drift] = r.fs::<4>("pulse")?;
        let recent = r.fs::<6>("pressure")?;
        let bad = |what: &str| StateError::Contents(format!("{what} out of range"));
        let code = u8::try_from(r.u()?).map_err(|_| bad("phase"))?;
        let n = u32::try_from(r.u()?).map_err(|_| bad("phase count"))?;
        let n_recent = u8::try_from(r.u()?)
            .ok()
            .filter(|&k| usize::from(k) <= recent.len())
            .ok_or_else(|| bad("recent pressures"))?;
        let reached = r.u()? != 0;
        let (samples, applied) = (r.u()?, r.u()?);
        let tests = r.u()?;
        let longest_test = u32::try_from(r.u()?).map_err(|_| bad("longest leak test"))?;
        let phase = Phase::of_code(code, n).ok_or_else(|| bad("phase"))?;
        (c.u, c.t0, c.decided, c.samples, c.applied) = (u, t0, [d0, d1], samples, applied);
        c.pulser = Pulser {
            phase,
            shift,
            reached,
            started: Started {
                length,
                pressure,
                supply,
                drift,
            },
            recent,
            n_recent,
            tests,
            longest_test,
        };
        at.parameters(c.broken())?;
        if at.running() {
            let u_on = c.params.u_on;
            let decision = |x: f64| x == 0.0 || x == u_on;
            if !(decision(u) && decision(d0) && decision(d1))
                || t0 != at.experiment.start_time
                || applied > samples
                || shift.abs() > c.params.max_shift
            {
                return Err(StateError::Contents(
                    "U, the learnt shift or the sample clock inconsistent".into(),
                ));
            }
        }
        Ok(c)
    }
}

/// The C functions of the binary.
#[cfg(feature = "fmi2")]
pub mod exports {
    fmi_shell::export_fmi2!(super::Controller);
}
