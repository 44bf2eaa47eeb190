//! The byte format of saved states, shared by the FMI shell (FMU states) and the solver (its
//! snapshot): little-endian numbers, one-byte flags and codes, and parts of a format of their
//! own behind their length. [`Reader`] checks every read: that the bytes are there, that a
//! number meant to be finite is, that a flag is 0 or 1 and a code names something. Each user
//! turns a [`ReadError`] into its own error type.

/// A value that writes itself in this format and reads itself back, checked (a model's
/// hybrid mode in the solver's snapshot and in the model's own part of an FMU state).
pub trait Code: Sized {
    fn write(&self, w: &mut Writer);
    fn read(r: &mut Reader<'_>) -> Result<Self, ReadError>;
}

/// How values of a type `T` that does not write itself are written and read back: the
/// codec a user of the format supplies where `T` belongs to a crate that knows nothing of
/// bytes (a model's hybrid mode, written by the FMU-state layer).
pub trait Codec<T> {
    fn write(value: &T, w: &mut Writer);
    fn read(r: &mut Reader<'_>) -> Result<T, ReadError>;
}

/// The codec of a type that writes itself ([`Code`]).
pub struct Own;

impl<T: Code> Codec<T> for Own {
    fn write(value: &T, w: &mut Writer) {
        value.write(w);
    }
    fn read(r: &mut Reader<'_>) -> Result<T, ReadError> {
        T::read(r)
    }
}

/// A system with a single mode has nothing to write.
impl Code for () {
    fn write(&self, _: &mut Writer) {}
    fn read(_: &mut Reader<'_>) -> Result<Self, ReadError> {
        Ok(())
    }
}

/// Why a read was refused.
#[derive(Clone, Debug, PartialEq)]
pub enum ReadError {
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
}

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ReadError::Truncated { at, needed } => {
                write!(f, "truncated at byte {at} (needed {needed} more)")
            }
            ReadError::NotFinite { what, value } => write!(f, "{what} = {value} is not finite"),
            ReadError::OutOfRange { what, value } => write!(f, "{what} {value} out of range"),
            ReadError::BadFlag { what, value } => {
                write!(f, "{what} flag is {value}, expected 0 or 1")
            }
        }
    }
}

impl std::error::Error for ReadError {}

/// The byte writer.
#[derive(Debug, Default)]
pub struct Writer(Vec<u8>);

impl Writer {
    pub fn with_capacity(n: usize) -> Self {
        Writer(Vec::with_capacity(n))
    }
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
    pub fn u32(&mut self, x: u32) {
        self.0.extend_from_slice(&x.to_le_bytes());
    }
    pub fn b(&mut self, x: u8) {
        self.0.push(x);
    }
    pub fn flag(&mut self, x: bool) {
        self.b(u8::from(x));
    }
    /// Bytes as they are (a header's magic, a checksum).
    pub fn raw(&mut self, bytes: &[u8]) {
        self.0.extend_from_slice(bytes);
    }
    /// A part with a format of its own: its length, then its bytes ([`Reader::part`]).
    pub fn part(&mut self, bytes: &[u8]) {
        self.u(bytes.len() as u64);
        self.raw(bytes);
    }
    pub fn bytes(&self) -> &[u8] {
        &self.0
    }
    pub fn into_bytes(self) -> Vec<u8> {
        self.0
    }
}

/// The byte reader: every read checks that the bytes are there.
#[derive(Debug)]
pub struct Reader<'a> {
    buf: &'a [u8],
    pos: usize,
}

type R<T> = Result<T, ReadError>;

impl<'a> Reader<'a> {
    pub fn new(buf: &'a [u8]) -> Self {
        Reader { buf, pos: 0 }
    }
    /// How many bytes have been read.
    pub fn position(&self) -> usize {
        self.pos
    }
    /// The bytes not read yet.
    pub fn remaining(&self) -> usize {
        self.buf.len() - self.pos
    }
    /// The next `n` bytes as they are.
    pub fn take(&mut self, n: usize) -> R<&'a [u8]> {
        let truncated = ReadError::Truncated {
            at: self.pos,
            needed: n,
        };
        let end = self.pos.checked_add(n).ok_or(truncated.clone())?;
        let s = self.buf.get(self.pos..end).ok_or(truncated)?;
        self.pos = end;
        Ok(s)
    }
    pub fn arr<const K: usize>(&mut self) -> R<[u8; K]> {
        let s = self.take(K)?;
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
            Err(ReadError::NotFinite { what, value: x })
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
    /// A u64 that must fit a u32 (a count written as [`Writer::u`]).
    pub fn u32(&mut self, what: &'static str) -> R<u32> {
        let v = self.u()?;
        u32::try_from(v).map_err(|_| ReadError::OutOfRange { what, value: v })
    }
    pub fn b(&mut self) -> R<u8> {
        let [b] = self.arr::<1>()?;
        Ok(b)
    }
    pub fn flag(&mut self, what: &'static str) -> R<bool> {
        match self.b()? {
            0 => Ok(false),
            1 => Ok(true),
            v => Err(ReadError::BadFlag { what, value: v }),
        }
    }
    /// A one-byte code: the entry of `table` it stands for.
    pub fn code<T: Copy>(&mut self, what: &'static str, table: &[T]) -> R<T> {
        let c = self.b()?;
        table
            .get(usize::from(c))
            .copied()
            .ok_or(ReadError::OutOfRange {
                what,
                value: u64::from(c),
            })
    }
    /// The bytes of a part written by [`Writer::part`].
    pub fn part(&mut self, what: &'static str) -> R<&'a [u8]> {
        let n = self.u()?;
        let len = usize::try_from(n).map_err(|_| ReadError::OutOfRange { what, value: n })?;
        self.take(len)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn what_is_written_reads_back_and_every_check_can_fail() {
        let mut w = Writer::default();
        w.f(1.5);
        w.fs(&[2.0, f64::NAN]);
        w.u(7);
        w.u(1 << 40);
        w.flag(true);
        w.b(2);
        w.b(9);
        w.part(&[4, 5]);
        let bytes = w.into_bytes();
        let mut r = Reader::new(&bytes);
        assert_eq!(r.finite("a"), Ok(1.5));
        assert_eq!(r.finite("b"), Ok(2.0));
        assert!(matches!(
            r.finite("c"),
            Err(ReadError::NotFinite { what: "c", .. })
        ));
        assert_eq!(r.u32("n"), Ok(7));
        assert_eq!(
            r.u32("big"),
            Err(ReadError::OutOfRange {
                what: "big",
                value: 1 << 40
            })
        );
        assert_eq!(r.flag("f"), Ok(true));
        assert_eq!(
            r.flag("g"),
            Err(ReadError::BadFlag {
                what: "g",
                value: 2
            })
        );
        assert_eq!(
            r.code("k", &['x', 'y']),
            Err(ReadError::OutOfRange {
                what: "k",
                value: 9
            })
        );
        assert_eq!(r.part("p"), Ok(&[4u8, 5][..]));
        assert_eq!(r.remaining(), 0);
        assert_eq!(
            r.b(),
            Err(ReadError::Truncated {
                at: bytes.len(),
                needed: 1
            })
        );
    }
}
