//! FMU states: a copy of an instance's [`Core`], and its serialised form: a versioned,
//! pointer-free little-endian byte format with a header (magic, version, GUID, payload length)
//! and a checksum, checked field by field when read back. The shell writes its own fields
//! (phase, experiment, clock); the model writes and checks the rest.

use crate::call::Phase;
use crate::instance::Core;
use crate::model::{Experiment, Model, Restore};

/// What `fmi2GetFMUstate` hands out: a tag to recognise our own pointers (first, so that it
/// can be checked alone), and the copy.
#[repr(C)]
pub struct FmuState<M> {
    pub tag: u64,
    pub core: Core<M>,
}

pub const TAG: u64 = 0x5056_414c_5645_5354;

/// The byte writer of the payload.
pub struct Writer(Vec<u8>);

impl Writer {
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
    /// A part with a format of its own (a solver's snapshot): its length, then its bytes.
    pub fn part(&mut self, bytes: &[u8]) {
        self.u(bytes.len() as u64);
        self.0.extend_from_slice(bytes);
    }
}

/// The byte reader of the payload: every read checks that the bytes are there.
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

/// Why a serialised state was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum StateError {
    Truncated {
        at: usize,
        needed: usize,
    },
    NotFinite {
        what: &'static str,
        value: f64,
    },
    /// a code or count that no field of that kind takes
    OutOfRange {
        what: &'static str,
        value: u64,
    },
    BadFlag {
        what: &'static str,
        value: u8,
    },
    BadMagic,
    Version {
        found: u32,
        expected: u32,
    },
    ForeignFmu {
        found: String,
        expected: String,
    },
    TrailingBytes(usize),
    Checksum,
    LongPayload,
    /// well-formed, but not a state the API could have made: the reason
    Contents(String),
    /// a part with a format of its own (see [`Writer::part`]) refused by its reader
    Part {
        part: &'static str,
        why: String,
    },
}

impl std::fmt::Display for StateError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            StateError::Truncated { at, needed } => {
                write!(f, "truncated at byte {at} (needed {needed} more)")
            }
            StateError::NotFinite { what, value } => write!(f, "{what} = {value} is not finite"),
            StateError::OutOfRange { what, value } => write!(f, "{what} {value} out of range"),
            StateError::BadFlag { what, value } => {
                write!(f, "{what} flag is {value}, expected 0 or 1")
            }
            StateError::BadMagic => f.write_str("not a serialised state of this FMU (bad magic)"),
            StateError::Version { found, expected } => write!(
                f,
                "serialised state has format version {found}, this FMU reads version {expected}"
            ),
            StateError::ForeignFmu { found, expected } => write!(
                f,
                "serialised state belongs to FMU {found}, this is {expected}"
            ),
            StateError::TrailingBytes(n) => {
                write!(f, "{n} trailing bytes after the serialised state")
            }
            StateError::Checksum => {
                f.write_str("checksum mismatch: the serialised state is corrupted")
            }
            StateError::LongPayload => f.write_str("payload longer than its fields"),
            StateError::Contents(why) => f.write_str(why),
            StateError::Part { part, why } => write!(f, "{part}: {why}"),
        }
    }
}

impl From<String> for StateError {
    fn from(why: String) -> Self {
        StateError::Contents(why)
    }
}

pub type R<T> = Result<T, StateError>;

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> R<&'a [u8]> {
        let truncated = StateError::Truncated {
            at: self.pos,
            needed: n,
        };
        let end = self.pos.checked_add(n).ok_or(truncated.clone())?;
        let s = self.buf.get(self.pos..end).ok_or(truncated)?;
        self.pos = end;
        Ok(s)
    }
    fn arr<const K: usize>(&mut self) -> R<[u8; K]> {
        let s = self.take(K)?;
        let mut a = [0u8; K];
        a.copy_from_slice(s);
        Ok(a)
    }
    pub fn f(&mut self) -> R<f64> {
        Ok(f64::from_le_bytes(self.arr()?))
    }
    pub fn finite(&mut self, what: &'static str) -> R<f64> {
        let x = self.f()?;
        if x.is_finite() {
            Ok(x)
        } else {
            Err(StateError::NotFinite { what, value: x })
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
        u32::try_from(v).map_err(|_| StateError::OutOfRange { what, value: v })
    }
    pub fn b(&mut self) -> R<u8> {
        let [b] = self.arr::<1>()?;
        Ok(b)
    }
    pub fn flag(&mut self, what: &'static str) -> R<bool> {
        match self.b()? {
            0 => Ok(false),
            1 => Ok(true),
            v => Err(StateError::BadFlag { what, value: v }),
        }
    }
    /// The bytes of a part written by [`Writer::part`].
    pub fn part(&mut self, what: &'static str) -> R<&'a [u8]> {
        let n = self.u()?;
        let len = usize::try_from(n).map_err(|_| StateError::OutOfRange { what, value: n })?;
        self.take(len)
    }
    /// A one-byte code: the entry of `table` it stands for.
    pub fn code<T: Copy>(&mut self, what: &'static str, table: &[T]) -> R<T> {
        let c = self.b()?;
        table
            .get(usize::from(c))
            .copied()
            .ok_or(StateError::OutOfRange {
                what,
                value: u64::from(c),
            })
    }
}

/// FNV-1a, 64 bit: a checksum against corrupted buffers (not a security measure).
fn fnv1a(data: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in data {
        h ^= u64::from(*b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

fn write_payload<M: Model>(c: &Core<M>, w: &mut Writer) {
    w.b(c.phase.code());
    w.f(c.experiment.tolerance);
    w.f(c.experiment.start_time);
    w.b(u8::from(c.experiment.stop_time.is_some()));
    w.f(c.experiment.stop_time.unwrap_or(0.0));
    w.f(c.time);
    w.f(c.last_successful_time);
    w.b(u8::from(c.terminated));
    c.model.write_state(w);
}

fn read_payload<M: Model>(r: &mut Reader<'_>) -> R<Core<M>> {
    let code = r.b()?;
    let phase = Phase::from_code(code).ok_or(StateError::OutOfRange {
        what: "phase code",
        value: u64::from(code),
    })?;
    let tolerance = r.finite("tolerance")?;
    let (lo, hi) = M::INFO.tolerance_range;
    if !(lo..=hi).contains(&tolerance) {
        return Err(format!("tolerance {tolerance:e} lies outside [{lo:e}, {hi:e}]").into());
    }
    let start_time = r.finite("start time")?;
    let has_stop = r.flag("stop time")?;
    let stop = r.finite("stop time")?;
    if has_stop && stop < start_time {
        return Err(format!("stop time {stop} before start time {start_time}").into());
    }
    let time = r.finite("time")?;
    let last_successful_time = r.finite("last successful time")?;
    if !(time >= start_time && last_successful_time <= time) {
        return Err(format!(
            "clock t = {time} s and last successful t = {last_successful_time} s are inconsistent with start t = {start_time} s"
        )
        .into());
    }
    let terminated = r.flag("terminated")?;
    let experiment = Experiment {
        tolerance,
        start_time,
        stop_time: has_stop.then_some(stop),
    };
    let at = Restore {
        phase,
        experiment,
        time,
    };
    let model = M::read_state(r, &at)?;
    Ok(Core {
        phase,
        experiment,
        time,
        last_successful_time,
        terminated,
        model,
    })
}

/// The serialised bytes of a core, for an FMU with this GUID.
pub fn serialize<M: Model>(core: &Core<M>, guid: &str) -> Vec<u8> {
    let mut payload = Writer(Vec::with_capacity(1024));
    write_payload(core, &mut payload);
    let mut out = Vec::with_capacity(payload.0.len() + 80);
    out.extend_from_slice(&M::INFO.state_magic);
    out.extend_from_slice(&M::INFO.state_version.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.0.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload.0);
    out.extend_from_slice(&fnv1a(&payload.0).to_le_bytes());
    out
}

/// Recompute the checksum of a serialised state whose payload was changed in place: what a
/// forger would do (the checksum guards against corruption, not forgery), for the fuzzer and
/// the tests that show the contents are checked on their own.
pub fn reseal(buf: &mut [u8]) {
    let n = buf.len();
    if n < 8 + 4 + 4 + 8 + 8 {
        return;
    }
    let glen = buf
        .get(12..16)
        .and_then(|b| <[u8; 4]>::try_from(b).ok())
        .map_or(0, |b| u32::from_le_bytes(b) as usize);
    let start = 16 + glen + 8;
    if start > n - 8 {
        return;
    }
    let sum = buf.get(start..n - 8).map_or(0, fnv1a);
    if let Some(tail) = buf.get_mut(n - 8..) {
        tail.copy_from_slice(&sum.to_le_bytes());
    }
}

/// Read bytes written by [`serialize`] for this GUID; every field is checked.
pub fn deserialize<M: Model>(buf: &[u8], guid: &str) -> R<Core<M>> {
    let mut r = Reader { buf, pos: 0 };
    if r.take(8)? != M::INFO.state_magic {
        return Err(StateError::BadMagic);
    }
    let version = u32::from_le_bytes(r.arr()?);
    let expected = M::INFO.state_version;
    if version != expected {
        return Err(StateError::Version {
            found: version,
            expected,
        });
    }
    let glen = u32::from_le_bytes(r.arr()?) as usize;
    let g = r.take(glen)?;
    if g != guid.as_bytes() {
        return Err(StateError::ForeignFmu {
            found: String::from_utf8_lossy(g).into_owned(),
            expected: guid.to_string(),
        });
    }
    let n = r.u()?;
    let len = usize::try_from(n).map_err(|_| StateError::OutOfRange {
        what: "payload length",
        value: n,
    })?;
    let payload = r.take(len)?;
    let sum = u64::from_le_bytes(r.arr()?);
    if r.pos != buf.len() {
        return Err(StateError::TrailingBytes(buf.len() - r.pos));
    }
    if fnv1a(payload) != sum {
        return Err(StateError::Checksum);
    }
    let mut pr = Reader {
        buf: payload,
        pos: 0,
    };
    let core = read_payload(&mut pr)?;
    if pr.pos != payload.len() {
        return Err(StateError::LongPayload);
    }
    Ok(core)
}
