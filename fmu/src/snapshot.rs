//! Saved FMU states (`fmi2GetFMUstate`) and their serialized form: a versioned plain-data blob.
//!
//! Layout (little-endian): magic `CPGFMUST`, format version `u32`, structure fingerprint `u128`,
//! mode `u8`, time, start time, stop-time flag `u8` + value, the real parameters (count `u32` +
//! values), pattern `i32`, use-gyro `u8`, use-flow `u8`, the 11 inputs, feedback switch `u8`,
//! dynamics flag `u8` and, if set, the 32 CPG state values, the controller time and the 28
//! feedback values.

use crate::instance::Mode;
use crate::variables::{ParamValues, FMU_INPUTS};
use controller::{CpgState, Feedback, FEEDBACK_LEN, STATE_LEN};

const MAGIC: &[u8; 8] = b"CPGFMUST";
/// Version of the blob layout; bump it when the layout changes.
pub const FORMAT_VERSION: u32 = 1;

/// The controller's dynamic state.
#[derive(Debug, Clone, PartialEq)]
pub struct Dynamics {
    /// CPG state.
    pub cpg: CpgState,
    /// Controller time.
    pub time: f64,
    /// Feedback of the last step.
    pub feedback: Feedback,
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
    /// Parameters.
    pub params: ParamValues,
    /// Inputs.
    pub inputs: [f64; FMU_INPUTS],
    /// Feedback switch.
    pub feedback_on: bool,
    /// The controller's dynamics, once initialized.
    pub dynamics: Option<Dynamics>,
}

struct Reader<'a> {
    bytes: &'a [u8],
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], String> {
        if self.bytes.len() < n {
            return Err("the serialized FMU state is truncated".into());
        }
        let (head, tail) = self.bytes.split_at(n);
        self.bytes = tail;
        Ok(head)
    }
    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }
    fn bool(&mut self) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            b => Err(format!(
                "the serialized FMU state holds {b} where a flag (0/1) belongs"
            )),
        }
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn i32(&mut self) -> Result<i32, String> {
        Ok(i32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u128(&mut self) -> Result<u128, String> {
        Ok(u128::from_le_bytes(
            self.take(16)?.try_into().expect("16 bytes"),
        ))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64s<const N: usize>(&mut self) -> Result<[f64; N], String> {
        let mut out = [0.0; N];
        for v in &mut out {
            *v = self.f64()?;
        }
        Ok(out)
    }
}

impl Snapshot {
    /// The serialized blob.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(64 + 8 * (self.params.reals.len() + 80));
        b.extend_from_slice(MAGIC);
        b.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        b.extend_from_slice(&self.fingerprint.to_le_bytes());
        b.push(self.mode.code());
        b.extend_from_slice(&self.time.to_le_bytes());
        b.extend_from_slice(&self.start_time.to_le_bytes());
        b.push(u8::from(self.stop_time.is_some()));
        b.extend_from_slice(&self.stop_time.unwrap_or(0.0).to_le_bytes());
        b.extend_from_slice(&(self.params.reals.len() as u32).to_le_bytes());
        for v in &self.params.reals {
            b.extend_from_slice(&v.to_le_bytes());
        }
        b.extend_from_slice(&self.params.pattern.to_le_bytes());
        b.push(u8::from(self.params.use_gyro));
        b.push(u8::from(self.params.use_flow));
        for v in &self.inputs {
            b.extend_from_slice(&v.to_le_bytes());
        }
        b.push(u8::from(self.feedback_on));
        b.push(u8::from(self.dynamics.is_some()));
        if let Some(d) = &self.dynamics {
            for v in d.cpg.iter().chain([d.time].iter()).chain(d.feedback.iter()) {
                b.extend_from_slice(&v.to_le_bytes());
            }
        }
        b
    }

    /// Parse a blob written by [`Self::to_bytes`], refusing other formats with a message.
    pub fn from_bytes(bytes: &[u8]) -> Result<Snapshot, String> {
        let mut r = Reader { bytes };
        if r.take(8).ok() != Some(&MAGIC[..]) {
            return Err("the bytes are not a serialized state of this FMU (bad magic)".into());
        }
        let version = r.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!("serialized FMU state has format version {version}; this FMU reads version {FORMAT_VERSION}"));
        }
        let fingerprint = r.u128()?;
        let mode =
            Mode::from_code(r.u8()?).ok_or("the serialized FMU state holds an unknown mode")?;
        let time = r.f64()?;
        let start_time = r.f64()?;
        let stop_defined = r.bool()?;
        let stop = r.f64()?;
        let n = r.u32()? as usize;
        if n > 100_000 {
            return Err(format!("the serialized FMU state claims {n} parameters"));
        }
        let mut reals = Vec::with_capacity(n);
        for _ in 0..n {
            reals.push(r.f64()?);
        }
        let pattern = r.i32()?;
        let use_gyro = r.bool()?;
        let use_flow = r.bool()?;
        let inputs = r.f64s::<FMU_INPUTS>()?;
        let feedback_on = r.bool()?;
        let dynamics = if r.bool()? {
            let cpg = r.f64s::<STATE_LEN>()?;
            let time = r.f64()?;
            let feedback = r.f64s::<FEEDBACK_LEN>()?;
            Some(Dynamics {
                cpg,
                time,
                feedback,
            })
        } else {
            None
        };
        if !r.bytes.is_empty() {
            return Err(format!(
                "the serialized FMU state has {} unexpected trailing bytes",
                r.bytes.len()
            ));
        }
        Ok(Snapshot {
            fingerprint,
            mode,
            time,
            start_time,
            stop_time: stop_defined.then_some(stop),
            params: ParamValues {
                reals,
                pattern,
                use_gyro,
                use_flow,
            },
            inputs,
            feedback_on,
            dynamics,
        })
    }
}
