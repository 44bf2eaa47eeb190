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

/// The byte writer and the checked reader of the payload (the models' parts use them too).
pub use state_bytes::{ReadError, Reader, Writer};

/// Why a serialised state was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum StateError {
    /// a field that is not there or not what its kind holds
    Bytes(ReadError),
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
            StateError::Bytes(e) => e.fmt(f),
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

impl From<ReadError> for StateError {
    fn from(e: ReadError) -> Self {
        StateError::Bytes(e)
    }
}

impl From<String> for StateError {
    fn from(why: String) -> Self {
        StateError::Contents(why)
    }
}

pub type R<T> = Result<T, StateError>;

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
    let phase = Phase::from_code(code).ok_or(ReadError::OutOfRange {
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
    let experiment = Experiment::new(tolerance, start_time, has_stop.then_some(stop));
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
    let mut payload = Writer::with_capacity(1024);
    write_payload(core, &mut payload);
    let payload = payload.into_bytes();
    let mut out = Writer::with_capacity(payload.len() + 80);
    out.raw(&M::INFO.state_magic);
    out.u32(M::INFO.state_version);
    out.u32(guid.len() as u32);
    out.raw(guid.as_bytes());
    out.part(&payload);
    out.u(fnv1a(&payload));
    out.into_bytes()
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
    let mut r = Reader::new(buf);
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
    let payload = r.part("payload length")?;
    let sum = u64::from_le_bytes(r.arr()?);
    if r.remaining() > 0 {
        return Err(StateError::TrailingBytes(r.remaining()));
    }
    if fnv1a(payload) != sum {
        return Err(StateError::Checksum);
    }
    let mut pr = Reader::new(payload);
    let core = read_payload(&mut pr)?;
    if pr.remaining() > 0 {
        return Err(StateError::LongPayload);
    }
    Ok(core)
}
