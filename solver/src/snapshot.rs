//! The integrator as bytes of its own: settings and state in a versioned little-endian
//! format, every field checked when read back. A model that saves its state (an FMU's
//! serialised state) embeds the bytes whole and never writes the solver's fields itself; a
//! change of the solver's state changes [`FORMAT`], not the model's code. The hybrid mode is
//! the model's: the caller names how it is written, a [`Codec`] (or [`Own`], for a mode that
//! writes itself through [`Code`]).

use super::integrator::{Controller, MODE_MEMORY};
use super::{Config, Integrator, IntegratorState, Method, Segment, Stats, StepControl};
/// The byte format a snapshot is written in (the FMI shell's FMU states use it too), and how
/// the model's mode writes itself into it.
pub use state_bytes::{Code, Codec, Own, ReadError, Reader, Writer};

type R<T> = Result<T, SnapshotError>;

/// The format version of [`Integrator::snapshot`]; a snapshot of another version is refused.
pub const FORMAT: u32 = 2;

/// Why a snapshot was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum SnapshotError {
    /// a field that is not there or not what its kind holds
    Bytes(ReadError),
    Format {
        found: u32,
        expected: u32,
    },
    /// well-formed, but no state the integrator could have reached
    Inconsistent(&'static str),
    TrailingBytes(usize),
}

impl std::fmt::Display for SnapshotError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            SnapshotError::Bytes(e) => e.fmt(f),
            SnapshotError::Format { found, expected } => write!(
                f,
                "solver state format {found}, this solver reads format {expected}"
            ),
            SnapshotError::Inconsistent(why) => f.write_str(why),
            SnapshotError::TrailingBytes(n) => write!(f, "{n} trailing bytes"),
        }
    }
}

impl std::error::Error for SnapshotError {}

impl From<ReadError> for SnapshotError {
    fn from(e: ReadError) -> Self {
        SnapshotError::Bytes(e)
    }
}

fn write_config(c: &Config, w: &mut Writer) {
    w.b(c.method.code());
    w.fs(&[c.rtol, c.h_max, c.h_min_rel, c.chatter_dt_rel]);
    w.u(c.max_steps_per_call);
    w.u(u64::from(c.max_chatter_events));
    w.b(c.step_control.code());
    w.flag(c.mode_memory);
    w.flag(c.real_time);
}

fn read_config(r: &mut Reader<'_>) -> R<Config> {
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
        real_time: r.flag("real-time stepping")?,
    })
}

fn write_segment<const N: usize, Mo, C: Codec<Mo>, const Q: usize>(
    g: &Segment<N, Mo, Q>,
    w: &mut Writer,
) {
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
    C::write(&g.mode, w);
}

fn read_segment<const N: usize, Mo, C: Codec<Mo>, const Q: usize>(
    r: &mut Reader<'_>,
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
        mode: C::read(r)?,
    })
}

impl<const N: usize, Mo: Copy, const Q: usize> Integrator<N, Mo, Q> {
    /// The settings and state as bytes of format [`FORMAT`].
    pub fn snapshot<C: Codec<Mo>>(&self) -> Vec<u8> {
        let mut w = Writer::with_capacity(64 * N + 512);
        w.u32(FORMAT);
        write_config(&self.config, &mut w);
        let s = &self.state;
        w.f(s.t);
        w.fs(&s.x);
        w.fs(&s.z);
        C::write(&s.mode, &mut w);
        w.f(s.h);
        w.fs(&[s.controller.h_old, s.controller.err_old]);
        w.flag(s.controller.first);
        w.flag(s.controller.rejected_last);
        w.flag(s.segment.is_some());
        if let Some(g) = &s.segment {
            write_segment::<N, Mo, C, Q>(g, &mut w);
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
            C::write(&m, &mut w);
            w.f(h);
        }
        w.into_bytes()
    }

    /// The integrator of a [`Integrator::snapshot`], every field checked: finite numbers,
    /// codes and flags that exist, settings in range, a last step that covers its end, a
    /// non-negative step size, the whole buffer used.
    pub fn from_snapshot<C: Codec<Mo>>(bytes: &[u8]) -> Result<Self, SnapshotError> {
        let mut r = Reader::new(bytes);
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
        let mode = C::read(&mut r)?;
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
            Some(read_segment::<N, Mo, C, Q>(&mut r)?)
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
            let m = C::read(&mut r)?;
            let hm = r.finite("mode step size")?;
            *slot = used.then_some((m, hm));
        }
        if r.remaining() > 0 {
            return Err(SnapshotError::TrailingBytes(r.remaining()));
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
        fn write(&self, w: &mut Writer) {
            w.flag(self.0);
        }
        fn read(r: &mut Reader<'_>) -> Result<Self, ReadError> {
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
        assert_eq!(
            Integrator::from_snapshot::<Own>(&i.snapshot::<Own>()),
            Ok(i)
        );
    }

    #[test]
    fn every_truncation_and_a_foreign_format_are_refused() {
        let bytes = stepped().snapshot::<Own>();
        for n in 0..bytes.len() {
            let cut = bytes.get(..n).unwrap_or_default();
            assert!(
                Integrator::<2, Two, 1>::from_snapshot::<Own>(cut).is_err(),
                "cut at {n}"
            );
        }
        let mut longer = bytes.clone();
        longer.push(0);
        assert_eq!(
            Integrator::<2, Two, 1>::from_snapshot::<Own>(&longer),
            Err(SnapshotError::TrailingBytes(1))
        );
        let mut other = bytes;
        if let Some(b) = other.first_mut() {
            *b = 9;
        }
        assert_eq!(
            Integrator::<2, Two, 1>::from_snapshot::<Own>(&other),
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
            let read = Integrator::<2, Two, 1>::from_snapshot::<Own>(&i.snapshot::<Own>());
            let why = read.err().map(|e| e.to_string()).unwrap_or_default();
            assert!(why.contains(needle), "a forged {needle}: {why:?}");
        }
    }
}
