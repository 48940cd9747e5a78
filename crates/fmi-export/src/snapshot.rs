//! FMU states: the opaque `fmi2FMUstate` (a boxed [`Snapshot`]) and its versioned,
//! self-checking byte format for fmi2SerializeFMUstate.
//!
//! ```text
//! offset  size  field
//! 0       8     magic  b"RSFMI2ST"
//! 8       4     format version (u32 LE) = FORMAT_VERSION
//! 12      4     GUID length n (u32 LE)
//! 16      n     GUID (UTF-8) — must equal this binary's GUID
//! 16+n    8     payload length m (u64 LE)
//! 24+n    m     payload (below)
//! 24+n+m  8     FNV-1a 64 of every byte before it (u64 LE)
//! ```
//! Payload, all little-endian: mode u8; time, last_successful_time, start_time f64;
//! stop_time and tolerance (u8 flag + f64); value count u32, then per known variable
//! vr u32, tag u8 (0 Real f64, 1 Integer i32, 2 Boolean u8, 3 String u32 length + bytes);
//! input count u32, then vr u32, value f64, slope f64; model flag u8, then (flag 1) the
//! values the model was built from (same layout as above), model length u64 and the
//! model's own bytes.
//!
//! Hand-written rather than bincode/postcard: the layout is a dozen fields, the format
//! must stay readable across crate upgrades, and the checksum and GUID check are ours.

use crate::bytes::{Reader, Writer};
use crate::mode::Mode;
use crate::model::{Input, ParameterValues, Value};
use crate::variables::ModelInfo;

pub const MAGIC: &[u8; 8] = b"RSFMI2ST";
pub const FORMAT_VERSION: u32 = 1;
/// A complete copy of an instance's state.
#[derive(Clone, Debug, PartialEq)]
pub struct Snapshot {
    pub mode: Mode,
    pub time: f64,
    pub last_successful_time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
    /// Live parameter and input values.
    pub values: ParameterValues,
    /// Live inputs with their slopes for the next step.
    pub inputs: Vec<Input>,
    /// The values the model was built from and the model's own bytes; `None` before the
    /// model is built.
    pub model: Option<(ParameterValues, Vec<u8>)>,
}

fn write_values(p: &mut Writer<'_>, values: &ParameterValues) {
    let values: Vec<_> = values.iter().collect();
    p.u32(values.len() as u32);
    for (info, v) in values {
        p.u32(info.vr);
        match v {
            Value::Real(x) => {
                p.u8(0);
                p.f64(*x);
            }
            Value::Integer(i) => {
                p.u8(1);
                p.bytes(&i.to_le_bytes());
            }
            Value::Boolean(b) => {
                p.u8(2);
                p.u8((*b).into());
            }
            Value::String(s) => {
                p.u8(3);
                p.u32(s.len() as u32);
                p.bytes(s.as_bytes());
            }
        }
    }
}

fn read_values(p: &mut Reader<'_>, info: &'static ModelInfo) -> Result<ParameterValues, String> {
    let mut values = ParameterValues::from_start_values(info);
    let n = p.u32("value count")?;
    for _ in 0..n {
        let vr = p.u32("value reference")?;
        let tag = p.u8("value tag")?;
        let v = match tag {
            0 => Value::Real(p.f64("Real value")?),
            1 => Value::Integer(p.i32("Integer value")?),
            2 => Value::Boolean(p.u8("Boolean value")? != 0),
            3 => {
                let len = p.u32("String length")? as usize;
                let s = p.take(len, "String value")?;
                Value::String(
                    String::from_utf8(s.to_vec())
                        .map_err(|_| format!("String value of vr {vr} is not UTF-8"))?,
                )
            }
            t => return Err(format!("bad value tag {t} for vr {vr}")),
        };
        match values.get(vr) {
            Some(old) if std::mem::discriminant(old) == std::mem::discriminant(&v) => {
                values.set(vr, v)
            }
            _ => {
                return Err(format!(
                    "value reference {vr} is not a known variable of that type"
                ));
            }
        }
    }
    Ok(values)
}

/// FNV-1a 64 (offset basis and prime from the FNV reference).
pub fn fnv1a_64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

impl Snapshot {
    /// The serialized bytes (see the module docs).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut payload = Vec::new();
        let mut p = Writer(&mut payload);
        p.u8(self.mode.to_u8());
        p.f64(self.time);
        p.f64(self.last_successful_time);
        p.f64(self.start_time);
        p.opt_f64(self.stop_time);
        p.opt_f64(self.tolerance);
        write_values(&mut p, &self.values);
        p.u32(self.inputs.len() as u32);
        for i in &self.inputs {
            p.u32(i.vr);
            p.f64(i.value);
            p.f64(i.slope);
        }
        match &self.model {
            None => p.u8(0),
            Some((built_with, m)) => {
                p.u8(1);
                write_values(&mut p, built_with);
                p.u64(m.len() as u64);
                p.bytes(m);
            }
        }
        let mut out = Vec::with_capacity(payload.len() + 64);
        let mut w = Writer(&mut out);
        w.bytes(MAGIC);
        w.u32(FORMAT_VERSION);
        let guid = self.values.info().guid;
        w.u32(guid.len() as u32);
        w.bytes(guid.as_bytes());
        w.u64(payload.len() as u64);
        w.bytes(&payload);
        let sum = fnv1a_64(w.0);
        w.u64(sum);
        out
    }

    /// Parses and checks serialized bytes: magic, version, GUID, lengths, checksum and
    /// every field, against the FMU described by `info`. Never panics on bad input.
    pub fn from_bytes(b: &[u8], info: &'static ModelInfo) -> Result<Snapshot, String> {
        let own = info.guid;
        let mut r = Reader::new(b);
        if r.take(8, "magic")? != MAGIC {
            return Err("not an FMU state of this FMU (bad magic bytes)".into());
        }
        let version = r.u32("format version")?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "format version {version} is not supported (this FMU reads version {FORMAT_VERSION})"
            ));
        }
        let glen = r.u32("GUID length")? as usize;
        let guid = r.take(glen, "GUID")?;
        if guid != own.as_bytes() {
            return Err(format!(
                "state was saved by an FMU with GUID {:?}, this FMU has GUID {own:?}",
                String::from_utf8_lossy(guid)
            ));
        }
        let plen = r.len("payload length")?;
        let payload = r.take(plen, "payload")?;
        let body_end = r.position();
        let sum = r.u64("checksum")?;
        if r.remaining() != 0 {
            return Err(format!(
                "{} trailing bytes after the checksum",
                r.remaining()
            ));
        }
        if fnv1a_64(&b[..body_end]) != sum {
            return Err("checksum mismatch: the bytes were corrupted".into());
        }

        let mut p = Reader::new(payload);
        let mode_byte = p.u8("mode")?;
        let mode = Mode::from_u8(mode_byte).ok_or_else(|| format!("bad mode byte {mode_byte}"))?;
        let time = p.f64("time")?;
        let last_successful_time = p.f64("last successful time")?;
        let start_time = p.f64("start time")?;
        let stop_time = p.opt_f64("stop time")?;
        let tolerance = p.opt_f64("tolerance")?;
        let values = read_values(&mut p, info)?;
        let n = p.u32("input count")?;
        let mut inputs = Vec::new();
        for _ in 0..n {
            let vr = p.u32("input value reference")?;
            if info.variable(vr).is_none() {
                return Err(format!("input value reference {vr} does not exist"));
            }
            inputs.push(Input {
                vr,
                value: p.f64("input value")?,
                slope: p.f64("input slope")?,
            });
        }
        let model = match p.u8("model flag")? {
            0 => None,
            1 => {
                let built_with = read_values(&mut p, info)?;
                let len = p.len("model length")?;
                Some((built_with, p.take(len, "model state")?.to_vec()))
            }
            f => return Err(format!("bad model flag {f}")),
        };
        if p.remaining() != 0 {
            return Err(format!("{} unread payload bytes", p.remaining()));
        }
        Ok(Snapshot {
            mode,
            time,
            last_successful_time,
            start_time,
            stop_time,
            tolerance,
            values,
            inputs,
            model,
        })
    }
}
