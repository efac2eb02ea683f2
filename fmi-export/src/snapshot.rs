//! Saved FMU states (`fmi2GetFMUstate`) and their serialized form: a versioned plain-data blob.
//!
//! Layout (little-endian): the model's 8-byte magic, format version `u32`, structure
//! fingerprint `u128`, mode `u8`, time, start time, stop-time flag `u8` + value, the values of
//! the table's inputs and parameters in table order (count `u32`, then per value a type tag
//! `u8` — 0 Real, 1 Integer, 2 Boolean — and an `f64`, `i32` or `u8`), then the model's
//! dynamics (flag `u8`, length `u32`, bytes).

use crate::instance::Mode;
use crate::variable::Value;
use thiserror::Error;

/// Version of the blob layout; bump it when the layout changes.
pub const FORMAT_VERSION: u32 = 2;

/// A serialized or saved state that cannot be used.
#[derive(Debug, Error, PartialEq)]
pub enum StateError {
    /// Bytes that do not start with this FMU's magic.
    #[error("the bytes are not a serialized state of this FMU (bad magic)")]
    Magic,
    /// Another layout version.
    #[error(
        "serialized FMU state has format version {0}; this FMU reads version {FORMAT_VERSION}"
    )]
    Version(u32),
    /// Too few bytes.
    #[error("the serialized FMU state is truncated")]
    Truncated,
    /// Bytes after the end.
    #[error("the serialized FMU state has {0} unexpected trailing bytes")]
    Trailing(usize),
    /// A malformed field (named).
    #[error("the serialized FMU state holds {0}")]
    Malformed(String),
    /// Taken from another FMU.
    #[error(
        "fmi2SetFMUstate: the state was taken from a different FMU (variable structure differs)"
    )]
    OtherFmu,
    /// A state pointer that is not one of ours.
    #[error("FMUstate is NULL or was not made by this FMU's fmi2GetFMUstate")]
    NotOurs,
}

/// Everything needed to put an instance back where it was.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    /// Structure fingerprint of the FMU that took it.
    pub fingerprint: u128,
    /// FMI mode.
    pub mode: Mode,
    /// Simulated time.
    pub time: f64,
    /// Start time of the experiment.
    pub start_time: f64,
    /// Stop time, if defined.
    pub stop_time: Option<f64>,
    /// The inputs and parameters, in table order.
    pub values: Vec<Value>,
    /// The model's dynamic state, once initialized.
    pub dynamics: Option<Vec<u8>>,
}

struct Reader<'a> {
    bytes: &'a [u8],
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], StateError> {
        if self.bytes.len() < n {
            return Err(StateError::Truncated);
        }
        let (head, tail) = self.bytes.split_at(n);
        self.bytes = tail;
        Ok(head)
    }
    fn array<const N: usize>(&mut self) -> Result<[u8; N], StateError> {
        Ok(self.take(N)?.try_into().expect("N bytes"))
    }
    fn u8(&mut self) -> Result<u8, StateError> {
        Ok(self.take(1)?[0])
    }
    fn bool(&mut self) -> Result<bool, StateError> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(StateError::Malformed(format!(
                "{b} where a flag (0/1) belongs"
            ))),
        }
    }
    fn u32(&mut self) -> Result<u32, StateError> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    fn f64(&mut self) -> Result<f64, StateError> {
        Ok(f64::from_le_bytes(self.array()?))
    }
}

impl Snapshot {
    /// The serialized blob, starting with `magic`.
    pub fn to_bytes(&self, magic: &[u8; 8]) -> Vec<u8> {
        let mut b = Vec::with_capacity(64 + 9 * self.values.len());
        b.extend_from_slice(magic);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        b.extend_from_slice(&self.fingerprint.to_le_bytes());
        b.push(self.mode.code());
        b.extend_from_slice(&self.time.to_le_bytes());
        b.extend_from_slice(&self.start_time.to_le_bytes());
        b.push(u8::from(self.stop_time.is_some()));
        b.extend_from_slice(&self.stop_time.unwrap_or(0.0).to_le_bytes());
        b.extend_from_slice(&(self.values.len() as u32).to_le_bytes());
        for v in &self.values {
            match *v {
                Value::Real(x) => {
                    b.push(0);
                    b.extend_from_slice(&x.to_le_bytes());
                }
                Value::Integer(i) => {
                    b.push(1);
                    b.extend_from_slice(&i.to_le_bytes());
                }
                Value::Boolean(f) => {
                    b.push(2);
                    b.push(u8::from(f));
                }
            }
        }
        b.push(u8::from(self.dynamics.is_some()));
        if let Some(d) = &self.dynamics {
            b.extend_from_slice(&(d.len() as u32).to_le_bytes());
            b.extend_from_slice(d);
        }
        b
    }

    /// Parse a blob written by [`Self::to_bytes`] with the same `magic`, refusing other formats.
    pub fn from_bytes(bytes: &[u8], magic: &[u8; 8]) -> Result<Snapshot, StateError> {
        let mut r = Reader { bytes };
        if r.take(8).ok() != Some(&magic[..]) {
            return Err(StateError::Magic);
        }
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(StateError::Version(version));
        }
        let fingerprint = u128::from_le_bytes(r.array()?);
        let mode = Mode::from_code(r.u8()?)
            .ok_or_else(|| StateError::Malformed("an unknown mode".into()))?;
        let time = r.f64()?;
        let start_time = r.f64()?;
        let stop_defined = r.bool()?;
        let stop = r.f64()?;
        let n = r.u32()? as usize;
        // Each value takes at least 2 bytes: refuse counts the blob cannot hold before allocating.
        if n > r.bytes.len() / 2 {
            return Err(StateError::Truncated);
        }
        let mut values = Vec::with_capacity(n);
        for _ in 0..n {
            values.push(match r.u8()? {
                0 => Value::Real(r.f64()?),
                1 => Value::Integer(i32::from_le_bytes(r.array()?)),
                2 => Value::Boolean(r.bool()?),
                t => return Err(StateError::Malformed(format!("value type tag {t}"))),
            });
        }
        let dynamics = if r.bool()? {
            let len = r.u32()? as usize;
            Some(r.take(len)?.to_vec())
        } else {
            None
        };
        if !r.bytes.is_empty() {
            return Err(StateError::Trailing(r.bytes.len()));
        }
        Ok(Snapshot {
            fingerprint,
            mode,
            time,
            start_time,
            stop_time: stop_defined.then_some(stop),
            values,
            dynamics,
        })
    }
}

/// Reads the plain-data dynamics blob a model writes with [`DynamicsWriter`].
pub struct DynamicsReader<'a> {
    reader: Reader<'a>,
}

impl<'a> DynamicsReader<'a> {
    /// Reading `bytes` from the start.
    pub fn new(bytes: &'a [u8]) -> Self {
        DynamicsReader {
            reader: Reader { bytes },
        }
    }

    /// The next `N` reals.
    pub fn reals<const N: usize>(&mut self) -> Result<[f64; N], StateError> {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = self.reader.f64()?;
        }
        Ok(out)
    }

    /// Checks that everything was read.
    pub fn finish(self) -> Result<(), StateError> {
        match self.reader.bytes.len() {
            0 => Ok(()),
            n => Err(StateError::Trailing(n)),
        }
    }
}

/// Writes reals into a model's dynamics blob (little-endian `f64`s).
#[derive(Default)]
pub struct DynamicsWriter {
    bytes: Vec<u8>,
}

impl DynamicsWriter {
    /// Appends `values`.
    pub fn reals(mut self, values: &[f64]) -> Self {
        for v in values {
            self.bytes.extend_from_slice(&v.to_le_bytes());
        }
        self
    }

    /// The blob.
    pub fn finish(self) -> Vec<u8> {
        self.bytes
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Snapshot {
        Snapshot {
            fingerprint: 0x1234_5678_9abc_def0_0fed_cba9_8765_4321,
            mode: Mode::StepComplete,
            time: 1.5,
            start_time: 0.0,
            stop_time: Some(10.0),
            values: vec![Value::Real(-0.25), Value::Integer(-7), Value::Boolean(true)],
            dynamics: Some(vec![1, 2, 3]),
        }
    }

    #[test]
    fn round_trips_and_refuses_damage() {
        let magic = b"TESTMAGC";
        let s = sample();
        let blob = s.to_bytes(magic);
        assert_eq!(Snapshot::from_bytes(&blob, magic).unwrap(), s);
        assert_eq!(
            Snapshot::from_bytes(&blob, b"OTHERMAG"),
            Err(StateError::Magic)
        );
        assert_eq!(
            Snapshot::from_bytes(&blob[..blob.len() - 1], magic),
            Err(StateError::Truncated)
        );
        let mut longer = blob.clone();
        longer.push(0);
        assert_eq!(
            Snapshot::from_bytes(&longer, magic),
            Err(StateError::Trailing(1))
        );
        let mut version = blob;
        version[9] ^= 0xFF;
        assert!(matches!(
            Snapshot::from_bytes(&version, magic),
            Err(StateError::Version(_))
        ));
    }
}
