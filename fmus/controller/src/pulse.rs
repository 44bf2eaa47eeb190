//! The controller's decisions, one per sample (docs/control.md gives the design and why):
//! hold the valve open while the supply cannot overshoot the target (the circuit never rises
//! above its supply); once it can, release the magnet valve in pulses on the sample grid,
//! each the longest whose rise by the model's table lands at most `ceiling` above the
//! target; after each pulse, once the pressure has settled, learn from the rise it brought
//! how much longer (or shorter) this valve's dead time is than the model's, and shift the
//! table by it.
//!
//! The leak watch (`isolate`): a circuit whose pressure falls faster than `leak_rate` while
//! its valve is shut (or held open on a low supply), with no consumption signalled, is
//! tested: its valve is held shut for up to `test` samples. A brake application or a
//! consumer's draw ends within that time and the pressure stops falling; a broken line does
//! not, and the circuit is declared broken and its valve held shut from then on, so that the
//! supply is kept for the intact circuits.

use crate::table;

/// The least lead of the supply over the circuit at which a pulse is learnt from.
const LEARNING_LEAD: f64 = 1.0e5;

/// Where the controller is in its cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    /// the valve held open: the supply too low to overshoot the target
    Fill,
    /// a release: this many more samples with the magnet valve released
    Pulse(u32),
    /// the valve shut again: this many more samples before the rise is read
    Settle(u32),
    /// the valve shut, watching the pressure
    Idle,
    /// the valve held shut on a fall of the pressure: this many more samples before the
    /// circuit is declared broken, unless the fall stops first
    Test(u32),
    /// the circuit declared broken: its valve held shut to the end
    Isolated,
}

impl Phase {
    pub fn code(self) -> (u8, u32) {
        match self {
            Phase::Fill => (0, 0),
            Phase::Pulse(n) => (1, n),
            Phase::Settle(n) => (2, n),
            Phase::Idle => (3, 0),
            Phase::Test(n) => (4, n),
            Phase::Isolated => (5, 0),
        }
    }

    pub fn of_code(code: u8, n: u32) -> Option<Phase> {
        Some(match code {
            0 => Phase::Fill,
            1 => Phase::Pulse(n),
            2 => Phase::Settle(n),
            3 => Phase::Idle,
            4 => Phase::Test(n),
            5 => Phase::Isolated,
            _ => return None,
        })
    }
}

/// The settings of the design (the FMU's parameters).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Design {
    pub period: f64,
    pub target: f64,
    /// a pulse starts once the pressure is this far below the target
    pub trigger: f64,
    /// a pulse is sized to land at most this far above the target
    pub ceiling: f64,
    /// below `target - rescue`, once the target was reached, the smallest pulse that admits
    /// anything is taken even if it may land above the ceiling
    pub rescue: f64,
    /// a rise smaller than this admits nothing worth a pulse
    pub useful: f64,
    /// samples from the end of a pulse until its rise is read
    pub settle: u32,
    /// how far a pulse's lesson moves the learnt shift of the dead time (0 .. 1)
    pub gain: f64,
    /// the learnt shift stays within +- this (s)
    pub max_shift: f64,
    pub volume: f64,
    /// the longest pulse, in samples
    pub longest: u32,
    /// whether the leak watch runs
    pub isolate: bool,
    /// a fall faster than this (Pa/s) is tested as a possible leak
    pub leak_rate: f64,
    /// the samples a fall may last, the valve held shut, before the circuit is declared broken
    pub test: u32,
}

/// What a pulse was started with, to learn from once it has settled.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Started {
    /// its length (s); 0: no pulse (the end of a fill), nothing to learn
    pub length: f64,
    pub pressure: f64,
    pub supply: f64,
    /// the pressure's rate (Pa/s, <= 0) before it: the consumers' draw, taken off the rise
    pub drift: f64,
}

/// The controller's memory between samples.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pulser {
    pub phase: Phase,
    /// s the valve's dead time is longer than the model's, learnt from the pulses
    pub shift: f64,
    pub reached: bool,
    pub started: Started,
    /// the pressures of the latest samples since the valve last shut, newest last
    pub recent: [f64; 6],
    pub n_recent: u8,
    /// the leak tests started, and the samples the longest that ended without a verdict lasted
    pub tests: u64,
    pub longest_test: u32,
}

impl Default for Pulser {
    fn default() -> Self {
        Pulser {
            phase: Phase::Fill,
            shift: 0.0,
            reached: false,
            started: Started::default(),
            recent: [0.0; 6],
            n_recent: 0,
            tests: 0,
            longest_test: 0,
        }
    }
}

/// A decision: release the magnet valve (the valve may open) or energise it (the valve shuts).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Decision {
    Release,
    Energise,
}

impl Pulser {
    fn note(&mut self, p: f64) {
        let n = usize::from(self.n_recent);
        if n < self.recent.len() {
            if let Some(slot) = self.recent.get_mut(n) {
                *slot = p;
            }
            self.n_recent += 1;
        } else {
            self.recent.rotate_left(1);
            if let Some(last) = self.recent.last_mut() {
                *last = p;
            }
        }
    }

    /// The pressure's rate over the recent samples (Pa/s).
    fn rate(&self, period: f64) -> f64 {
        let n = usize::from(self.n_recent);
        match (
            self.recent.first(),
            n.checked_sub(1).and_then(|k| self.recent.get(k)),
        ) {
            (Some(a), Some(b)) if n > 1 => (b - a) / (period * (n - 1) as f64),
            _ => 0.0,
        }
    }

    /// Whether the circuit has been declared broken.
    pub fn isolated(&self) -> bool {
        self.phase == Phase::Isolated
    }

    /// The decision of a sample that reads circuit pressure `p` and supply pressure `supply`;
    /// `consuming`: a consumption of the circuit is signalled (it suspends the leak watch).
    pub fn decide(&mut self, d: &Design, p: f64, supply: f64, consuming: bool) -> Decision {
        self.reached |= p >= d.target;
        self.note(p);
        let watching = d.isolate && self.reached && !consuming;
        // two periods of fall at least: one sample's difference is a sensor's step
        let falling = |s: &Self| s.n_recent >= 3 && s.rate(d.period) < -d.leak_rate;
        if watching && matches!(self.phase, Phase::Idle | Phase::Fill) && falling(self) {
            self.restart_rate(p);
            self.phase = Phase::Test(d.test.max(1));
            self.tests += 1;
            return Decision::Energise;
        }
        match self.phase {
            Phase::Isolated => return Decision::Energise,
            Phase::Test(left) => {
                if watching && (self.n_recent < 3 || falling(self)) {
                    if left <= 1 {
                        self.phase = Phase::Isolated;
                    } else {
                        self.phase = Phase::Test(left - 1);
                    }
                    return Decision::Energise;
                }
                // the fall stopped (or a consumption is signalled): a consumer, not a leak
                let lasted = d.test.max(1).saturating_sub(left).saturating_add(1);
                self.longest_test = self.longest_test.max(lasted);
                self.phase = Phase::Idle;
            }
            Phase::Fill => {
                if supply > d.target + d.ceiling {
                    self.started = Started::default();
                    self.phase = Phase::Settle(d.settle);
                    return Decision::Energise;
                }
                return Decision::Release;
            }
            Phase::Pulse(left) => {
                if left > 1 {
                    self.phase = Phase::Pulse(left - 1);
                    return Decision::Release;
                }
                self.phase = Phase::Settle(d.settle);
                return Decision::Energise;
            }
            Phase::Settle(left) => {
                if left > 1 {
                    self.phase = Phase::Settle(left - 1);
                    return Decision::Energise;
                }
                self.learn(d, p);
                self.phase = Phase::Idle;
                // the rate of fall counts from the pressure the pulse settled at
                self.restart_rate(p);
            }
            Phase::Idle => {}
        }
        self.idle(d, p, supply)
    }

    /// The rate of the pressure counts from `p` on.
    fn restart_rate(&mut self, p: f64) {
        if let Some(first) = self.recent.first_mut() {
            *first = p;
        }
        self.n_recent = 1;
    }

    /// Watching: hold open, start a pulse, or wait.
    fn idle(&mut self, d: &Design, p: f64, supply: f64) -> Decision {
        if p >= d.target - d.trigger {
            return Decision::Energise;
        }
        if supply <= d.target + d.ceiling {
            self.phase = Phase::Fill;
            return Decision::Release;
        }
        let col = table::column(p, supply, d.volume);
        let rise = |n: u32| table::admitted(&col, f64::from(n) * d.period - self.shift);
        // the shortest pulse that can lift the piston at all: 30 ms at 10 ms samples
        let shortest = ((0.03 / d.period).ceil() as u32).max(1);
        let room = d.target + d.ceiling - p;
        let fitting = (shortest..=d.longest)
            .rev()
            .find(|&n| rise(n) >= d.useful && rise(n) <= room);
        let rescue = || {
            (shortest..=d.longest)
                .find(|&n| rise(n) >= d.useful)
                .unwrap_or(d.longest)
        };
        let n = match fitting {
            Some(n) => n,
            None if self.reached && p < d.target - d.rescue => rescue(),
            None => return Decision::Energise,
        };
        self.started = Started {
            length: f64::from(n) * d.period,
            pressure: p,
            supply,
            drift: self.rate(d.period).min(0.0),
        };
        // this sample releases, and each of the next n - 1 (Pulse(k) releases while k > 1)
        self.phase = Phase::Pulse(n);
        Decision::Release
    }

    /// After a pulse has settled: the rise it brought (the consumers' draw over it taken off)
    /// against the table's, as a shift of the dead time, and the learnt shift moved towards it.
    fn learn(&mut self, d: &Design, p: f64) {
        let s = self.started;
        // A pulse on a small lead teaches nothing of the dead time: the rise is the
        // compressor's, filling supply and circuit alike, more than the pulse's.
        if s.length <= 0.0 || s.supply - s.pressure < LEARNING_LEAD {
            return;
        }
        let elapsed = s.length + f64::from(d.settle) * d.period;
        let rise = p - s.pressure - s.drift * elapsed;
        // A circuit that fell over the pulse by more than its drift before it: a draw began,
        // which hides what the pulse brought.
        if rise < -d.useful {
            return;
        }
        let col = table::column(s.pressure, s.supply, d.volume);
        let lesson = if rise > d.useful {
            table::length_for(&col, rise).map(|model| s.length - model)
        } else {
            // Nothing came: the dead time is longer than the release less the length at
            // which the table first admits a useful rise (by a tenth of a period, so that the
            // same release is not taken again for nothing). A release sized at that margin
            // says no more; a fixed lesson would teach a longer dead time than it showed.
            table::length_for(&col, d.useful)
                .map(|margin| (s.length - margin + 0.1 * d.period).max(self.shift))
        };
        if let Some(shift) = lesson {
            let shift = shift.clamp(-d.max_shift, d.max_shift);
            self.shift += d.gain * (shift - self.shift);
        }
    }
}
