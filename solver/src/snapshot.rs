//! The integrator as bytes of its own: settings and state in a versioned little-endian
//! format, every field checked when read back. A model that saves its state (an FMU's
//! serialised state) embeds the bytes whole and never writes the solver's fields itself; a
//! change of the solver's state changes [`FORMAT`], not the model's code. The hybrid mode is
//! the model's: it says how it is written through [`Code`].

use super::integrator::{Controller, MODE_MEMORY};
use super::{Config, Integrator, IntegratorState, Method, Segment, Stats, StepControl};

/// The format version of [`Integrator::snapshot`]; a snapshot of another version is refused.
pub const FORMAT: u32 = 1;

/// A value that writes itself into a snapshot and reads itself back (the model's mode).
pub trait Code: Sized {
    fn write(&self, w: &mut Encoder);
    fn read(r: &mut Decoder<'_>) -> Result<Self, SnapshotError>;
}

/// A system with a single mode has nothing to write.
impl Code for () {
    fn write(&self, _: &mut Encoder) {}
    fn read(_: &mut Decoder<'_>) -> Result<Self, SnapshotError> {
        Ok(())
    }
}

/// Why a snapshot was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum SnapshotError {
    Truncated {
        at: usize,
        needed: usize,
    },
    Format {
        found: u32,
        expected: u32,
    },
    NotFinite {
        what: &'static str,
        value: f64,
    },
    BadFlag {
        what: &'static str,
        value: u8,
    },
    OutOfRange {
        what: &'static str,
        value: u64,
    },
    /// well-formed, but no state the integrator could have reached
    Inconsistent(&'static str),
    TrailingBytes(usize),
}

impl std::fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SnapshotError::Truncated { at, needed } => {
                write!(f, "truncated at byte {at} (needed {needed} more)")
            }
            SnapshotError::Format { found, expected } => write!(
                f,
                "solver state format {found}, this solver reads format {expected}"
            ),
            SnapshotError::NotFinite { what, value } => write!(f, "{what} = {value} is not finite"),
            SnapshotError::BadFlag { what, value } => {
                write!(f, "{what} flag is {value}, expected 0 or 1")
            }
            SnapshotError::OutOfRange { what, value } => write!(f, "{what} {value} out of range"),
            SnapshotError::Inconsistent(why) => f.write_str(why),
            SnapshotError::TrailingBytes(n) => write!(f, "{n} trailing bytes"),
        }
    }
}

impl std::error::Error for SnapshotError {}

/// The byte writer of a snapshot.
#[derive(Debug, Default)]
pub struct Encoder(Vec<u8>);

impl Encoder {
    pub fn f(&mut self, x: f64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    pub fn fs(&mut self, xs: &[f64]) {
        for x in xs {
            self.f(*x);
        }
    }
    pub fn u(&mut self, x: u64) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    pub fn b(&mut self, x: u8) {
        self.0.push(x);
    }
    pub fn flag(&mut self, x: bool) {
        self.b(u8::from(x));
    }
}

/// The byte reader of a snapshot: every read checks that the bytes are there.
#[derive(Debug)]
pub struct Decoder<'a> {
    buf: &'a [u8],
    pos: usize,
}

type R<T> = Result<T, SnapshotError>;

impl<'a> Decoder<'a> {
    pub fn new(buf: &'a [u8]) -> Self {
        Decoder { buf, pos: 0 }
    }
    fn arr<const K: usize>(&mut self) -> R<[u8; K]> {
        let truncated = SnapshotError::Truncated {
            at: self.pos,
            needed: K,
        };
        let end = self.pos.checked_add(K).ok_or(truncated.clone())?;
        let s = self.buf.get(self.pos..end).ok_or(truncated)?;
        self.pos = end;
        let mut a = [0u8; K];
        a.copy_from_slice(s);
        Ok(a)
    }
    /// Any f64, NaN and infinities included.
    pub fn f(&mut self) -> R<f64> {
        Ok(f64::from_le_bytes(self.arr()?))
    }
    pub fn finite(&mut self, what: &'static str) -> R<f64> {
        let x = self.f()?;
        if x.is_finite() {
            Ok(x)
        } else {
            Err(SnapshotError::NotFinite { what, value: x })
        }
    }
    pub fn fs<const K: usize>(&mut self, what: &'static str) -> R<[f64; K]> {
        let mut a = [0.0; K];
        for x in a.iter_mut() {
            *x = self.finite(what)?;
        }
        Ok(a)
    }
    pub fn u(&mut self) -> R<u64> {
        Ok(u64::from_le_bytes(self.arr()?))
    }
    pub fn u32(&mut self, what: &'static str) -> R<u32> {
        let v = self.u()?;
        u32::try_from(v).map_err(|_| SnapshotError::OutOfRange { what, value: v })
    }
    pub fn b(&mut self) -> R<u8> {
        let [b] = self.arr::<1>()?;
        Ok(b)
    }
    pub fn flag(&mut self, what: &'static str) -> R<bool> {
        match self.b()? {
            0 => Ok(false),
            1 => Ok(true),
            v => Err(SnapshotError::BadFlag { what, value: v }),
        }
    }
    /// A one-byte code: the entry of `table` it stands for.
    pub fn code<T: Copy>(&mut self, what: &'static str, table: &[T]) -> R<T> {
        let c = self.b()?;
        table
            .get(usize::from(c))
            .copied()
            .ok_or(SnapshotError::OutOfRange {
                what,
                value: u64::from(c),
            })
    }
}

fn write_config(c: &Config, w: &mut Encoder) {
    w.b(c.method.code());
    w.fs(&[c.rtol, c.h_max, c.h_min_rel, c.chatter_dt_rel]);
    w.u(c.max_steps_per_call);
    w.u(u64::from(c.max_chatter_events));
    w.b(c.step_control.code());
    w.flag(c.mode_memory);
}

fn read_config(r: &mut Decoder<'_>) -> R<Config> {
    let method = r.code("solver method code", &Method::ALL)?;
    let rtol = r.finite("rtol")?;
    // h_max may be infinite (no bound), never NaN or negative
    let h_max = r.f()?;
    let h_min_rel = r.finite("h_min_rel")?;
    let chatter_dt_rel = r.finite("chatter_dt_rel")?;
    if !(rtol > 0.0 && rtol < 1.0) || h_max.is_nan() || h_max <= 0.0 {
        return Err(SnapshotError::Inconsistent("solver settings out of range"));
    }
    Ok(Config {
        method,
        rtol,
        h_max,
        h_min_rel,
        max_steps_per_call: r.u()?,
        max_chatter_events: r.u32("chatter limit")?,
        chatter_dt_rel,
        step_control: r.code("step control code", &StepControl::ALL)?,
        mode_memory: r.flag("mode memory")?,
    })
}

fn write_segment<const N: usize, Mo: Code, const Q: usize>(g: &Segment<N, Mo, Q>, w: &mut Encoder) {
    w.fs(&[g.t0, g.h, g.t_end]);
    w.fs(&g.y0);
    w.fs(&g.y1);
    for d in &g.dense {
        w.fs(d);
    }
    w.fs(&g.z0);
    w.fs(&g.z1);
    for d in &g.dense_z {
        w.fs(d);
    }
    g.mode.write(w);
}

fn read_segment<const N: usize, Mo: Code, const Q: usize>(
    r: &mut Decoder<'_>,
) -> R<Segment<N, Mo, Q>> {
    let [t0, h, t_end] = r.fs::<3>("segment time")?;
    if !(h > 0.0 && t0 <= t_end && t_end <= t0 + h * (1.0 + 1e-12)) {
        return Err(SnapshotError::Inconsistent("solver segment inconsistent"));
    }
    Ok(Segment {
        t0,
        h,
        t_end,
        y0: r.fs("segment")?,
        y1: r.fs("segment")?,
        dense: [r.fs("segment")?, r.fs("segment")?, r.fs("segment")?],
        z0: r.fs("segment quadrature")?,
        z1: r.fs("segment quadrature")?,
        dense_z: [
            r.fs("segment quadrature")?,
            r.fs("segment quadrature")?,
            r.fs("segment quadrature")?,
        ],
        mode: Mo::read(r)?,
    })
}

impl<const N: usize, Mo: Code + Copy, const Q: usize> Integrator<N, Mo, Q> {
    /// The settings and state as bytes of format [`FORMAT`].
    pub fn snapshot(&self) -> Vec<u8> {
        let mut w = Encoder(Vec::with_capacity(64 * N + 512));
        w.0.extend_from_slice(&FORMAT.to_le_bytes());
        write_config(&self.config, &mut w);
        let s = &self.state;
        w.f(s.t);
        w.fs(&s.x);
        w.fs(&s.z);
        s.mode.write(&mut w);
        w.f(s.h);
        w.fs(&[s.controller.h_old, s.controller.err_old]);
        w.flag(s.controller.first);
        w.flag(s.controller.rejected_last);
        w.flag(s.segment.is_some());
        if let Some(g) = &s.segment {
            write_segment(g, &mut w);
        }
        let st = &s.stats;
        for v in [
            st.steps,
            st.rejected,
            st.rhs,
            st.jacobians,
            st.lu,
            st.events,
        ] {
            w.u(v);
        }
        w.u(u64::from(s.chatter_count));
        w.f(s.last_event_t);
        w.u(u64::from(s.before_last_event.0));
        w.f(s.before_last_event.1);
        for entry in &s.mode_steps {
            w.flag(entry.is_some());
            let (m, h) = entry.unwrap_or((s.mode, 0.0));
            m.write(&mut w);
            w.f(h);
        }
        w.0
    }

    /// The integrator of a [`Integrator::snapshot`], every field checked: finite numbers,
    /// codes and flags that exist, settings in range, a last step that covers its end, a
    /// non-negative step size, the whole buffer used.
    pub fn from_snapshot(bytes: &[u8]) -> Result<Self, SnapshotError> {
        let mut r = Decoder::new(bytes);
        let format = u32::from_le_bytes(r.arr()?);
        if format != FORMAT {
            return Err(SnapshotError::Format {
                found: format,
                expected: FORMAT,
            });
        }
        let config = read_config(&mut r)?;
        let t = r.finite("solver time")?;
        let x = r.fs("solver state")?;
        let z = r.fs("solver quadrature")?;
        let mode = Mo::read(&mut r)?;
        let h = r.finite("step size")?;
        if h < 0.0 {
            return Err(SnapshotError::Inconsistent("negative step size"));
        }
        let [h_old, err_old] = r.fs::<2>("controller")?;
        let controller = Controller {
            h_old,
            err_old,
            first: r.flag("controller first")?,
            rejected_last: r.flag("controller rejected")?,
        };
        let segment = if r.flag("segment")? {
            Some(read_segment(&mut r)?)
        } else {
            None
        };
        let stats = Stats {
            steps: r.u()?,
            rejected: r.u()?,
            rhs: r.u()?,
            jacobians: r.u()?,
            lu: r.u()?,
            events: r.u()?,
        };
        let chatter_count = r.u32("chatter count")?;
        let last_event_t = r.f()?;
        let before_count = r.u32("chatter count")?;
        let before_t = r.f()?;
        if last_event_t.is_nan() || before_t.is_nan() {
            return Err(SnapshotError::Inconsistent("last event time is NaN"));
        }
        let mut mode_steps = [None; MODE_MEMORY];
        for slot in mode_steps.iter_mut() {
            let used = r.flag("mode step")?;
            let m = Mo::read(&mut r)?;
            let hm = r.finite("mode step size")?;
            *slot = used.then_some((m, hm));
        }
        if r.pos != bytes.len() {
            return Err(SnapshotError::TrailingBytes(bytes.len() - r.pos));
        }
        Ok(Integrator {
            config,
            state: IntegratorState {
                t,
                x,
                z,
                mode,
                h,
                controller,
                segment,
                stats,
                chatter_count,
                last_event_t,
                before_last_event: (before_count, before_t),
                mode_steps,
            },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A mode of two codes, to see the model's part written and checked.
    #[derive(Clone, Copy, Debug, PartialEq)]
    struct Two(bool);

    impl Code for Two {
        fn write(&self, w: &mut Encoder) {
            w.flag(self.0);
        }
        fn read(r: &mut Decoder<'_>) -> Result<Self, SnapshotError> {
            Ok(Two(r.flag("two")?))
        }
    }

    fn stepped() -> Integrator<2, Two, 1> {
        let mut i = Integrator::new(Config::default(), 0.5, [1.0, -2.0], Two(true));
        i.state.h = 1e-3;
        i.state.z = [0.25];
        i.state.stats.steps = 7;
        i.state.last_event_t = 0.25;
        i.state.mode_steps[0] = Some((Two(false), 1e-4));
        i.state.segment = Some(Segment {
            t0: 0.4,
            h: 0.1,
            t_end: 0.5,
            y0: [1.0, 2.0],
            y1: [3.0, 4.0],
            dense: [[0.5; 2]; 3],
            z0: [0.0],
            z1: [0.25],
            dense_z: [[0.1]; 3],
            mode: Two(false),
        });
        i
    }

    #[test]
    fn a_snapshot_reads_back_exactly() {
        let i = stepped();
        assert_eq!(Integrator::from_snapshot(&i.snapshot()), Ok(i));
    }

    #[test]
    fn every_truncation_and_a_foreign_format_are_refused() {
        let bytes = stepped().snapshot();
        for n in 0..bytes.len() {
            let cut = bytes.get(..n).unwrap_or_default();
            assert!(
                Integrator::<2, Two, 1>::from_snapshot(cut).is_err(),
                "cut at {n}"
            );
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert_eq!(
            Integrator::<2, Two, 1>::from_snapshot(&longer),
            Err(SnapshotError::TrailingBytes(1))
        );
        let mut other = bytes;
        if let Some(b) = other.first_mut() {
            *b = 9;
        }
        assert_eq!(
            Integrator::<2, Two, 1>::from_snapshot(&other),
            Err(SnapshotError::Format {
                found: 9,
                expected: FORMAT
            })
        );
    }

    #[test]
    fn states_the_integrator_cannot_reach_are_refused_with_the_reason() {
        type Forge = fn(&mut Integrator<2, Two, 1>);
        let forgeries: [(Forge, &str); 4] = [
            (|i| i.config.rtol = 0.0, "solver settings"),
            (|i| i.state.h = -1.0, "negative step size"),
            (|i| i.state.last_event_t = f64::NAN, "last event time"),
            (
                |i| {
                    if let Some(g) = i.state.segment.as_mut() {
                        g.t_end = g.t0 + 2.0 * g.h;
                    }
                },
                "segment",
            ),
        ];
        for (forge, needle) in forgeries {
            let mut i = stepped();
            forge(&mut i);
            let read = Integrator::<2, Two, 1>::from_snapshot(&i.snapshot());
            let why = read.err().map(|e| e.to_string()).unwrap_or_default();
            assert!(why.contains(needle), "a forged {needle}: {why:?}");
        }
    }
}
