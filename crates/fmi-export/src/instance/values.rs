//! fmi2Get*/fmi2Set*: getters write their output only when every value reference
//! succeeds ("no partial successes"); setters check every value before applying any.

use super::{Instance, OK, check_range, lookup};
use crate::error::{FmiError, FmiResult};
use crate::mode::Mode;
use crate::model::FmuModel;
use crate::model::Value;
use crate::variables::{Causality, VarType, Variability, VariableInfo};

impl<M: FmuModel> Instance<M> {
    // ---- getters ("no partial successes": `out` is written only if every vr succeeds) ---

    fn real_value(&mut self, vr: u32) -> Result<f64, FmiError> {
        let info = lookup(M::INFO, vr, VarType::Real)?;
        if info.is_known() {
            return Ok(self.values.real(vr));
        }
        if info.causality == Causality::Independent {
            return Ok(self.time);
        }
        if !crate::model::computed_by_model(info) {
            return Err(FmiError::error(format!(
                "{} (vr {vr}) has causality {:?}, which this layer does not serve",
                info.name, info.causality
            )));
        }
        let x = self.model_for_get()?.real(vr);
        if !x.is_finite() {
            // never hand a non-finite value to the master
            return Err(FmiError::error(format!(
                "{} (vr {vr}) = {x} is not finite (the model state overflows)",
                info.name
            )));
        }
        Ok(x)
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> FmiResult {
        let mut buf = std::mem::take(&mut self.real_buf);
        buf.clear();
        let mut result = OK;
        for &vr in vrs {
            match self.real_value(vr) {
                Ok(x) => buf.push(x),
                Err(e) => {
                    result = Err(e);
                    break;
                }
            }
        }
        if result.is_ok() {
            out.copy_from_slice(&buf);
        }
        self.real_buf = buf;
        result
    }

    fn known(&self, vr: u32, ty: VarType) -> Result<&Value, FmiError> {
        let info = lookup(M::INFO, vr, ty)?;
        self.values.get(vr).ok_or_else(|| {
            FmiError::error(format!(
                "{} (vr {vr}) is a computed {ty:?}; this layer serves computed Real values only",
                info.name
            ))
        })
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> FmiResult {
        let mut vals = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match self.known(vr, VarType::Integer)? {
                Value::Integer(i) => vals.push(*i),
                _ => unreachable!("type checked by lookup"),
            }
        }
        out.copy_from_slice(&vals);
        OK
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [i32]) -> FmiResult {
        let mut vals = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match self.known(vr, VarType::Boolean)? {
                Value::Boolean(b) => vals.push(i32::from(*b)),
                _ => unreachable!("type checked by lookup"),
            }
        }
        out.copy_from_slice(&vals);
        OK
    }

    /// The returned pointers stay valid until the next fmi2GetString on this instance.
    pub fn get_string(&mut self, vrs: &[u32], out: &mut [*const std::ffi::c_char]) -> FmiResult {
        let mut vals = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match self.known(vr, VarType::String)? {
                Value::String(s) => vals.push(crate::logging::c_string(s)),
                _ => unreachable!("type checked by lookup"),
            }
        }
        for (o, s) in out.iter_mut().zip(&vals) {
            *o = s.as_ptr();
        }
        self.strings = vals;
        OK
    }

    // ---- setters (all values are checked before any is applied) ------------------------

    fn check_settable(&self, info: &VariableInfo) -> Result<(), FmiError> {
        match info.causality {
            Causality::Input => Ok(()),
            Causality::Parameter => match info.variability {
                Variability::Constant => Err(FmiError::error(format!(
                    "{} (vr {}) is a constant",
                    info.name, info.vr
                ))),
                _ if matches!(self.mode, Mode::Instantiated | Mode::InitializationMode) => Ok(()),
                Variability::Fixed => Err(FmiError::error(format!(
                    "{} (vr {}) is a fixed parameter and cannot be set after initialization (state {:?})",
                    info.name, info.vr, self.mode
                ))),
                _ => Err(FmiError::error(format!(
                    "{} (vr {}) is tunable, but changing parameters after initialization is not supported",
                    info.name, info.vr
                ))),
            },
            other => Err(FmiError::error(format!(
                "{} (vr {}) has causality {other:?}; only parameters and inputs can be set",
                info.name, info.vr
            ))),
        }
    }

    fn apply(&mut self, vr: u32, v: Value) {
        if let Value::Real(x) = v {
            if let Some(i) = self.inputs.iter_mut().find(|i| i.vr == vr) {
                i.value = x;
            }
        }
        self.values.set(vr, v);
        if matches!(self.mode, Mode::Instantiated | Mode::InitializationMode) {
            self.model_stale = true;
        }
    }

    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> FmiResult {
        for (&vr, &x) in vrs.iter().zip(vals) {
            let info = lookup(M::INFO, vr, VarType::Real)?;
            self.check_settable(info)?;
            if !x.is_finite() {
                return Err(FmiError::error(format!(
                    "{} (vr {vr}) = {x} is not finite",
                    info.name
                )));
            }
            check_range(info, x)?;
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.apply(vr, Value::Real(x));
        }
        OK
    }

    pub fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> FmiResult {
        for (&vr, &x) in vrs.iter().zip(vals) {
            let info = lookup(M::INFO, vr, VarType::Integer)?;
            self.check_settable(info)?;
            check_range(info, f64::from(x))?;
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.apply(vr, Value::Integer(x));
        }
        OK
    }

    pub fn set_boolean(&mut self, vrs: &[u32], vals: &[i32]) -> FmiResult {
        for &vr in vrs {
            self.check_settable(lookup(M::INFO, vr, VarType::Boolean)?)?;
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            self.apply(vr, Value::Boolean(x != 0));
        }
        OK
    }

    pub fn set_string(&mut self, vrs: &[u32], vals: &[&str]) -> FmiResult {
        for &vr in vrs {
            self.check_settable(lookup(M::INFO, vr, VarType::String)?)?;
        }
        for (&vr, &s) in vrs.iter().zip(vals) {
            self.apply(vr, Value::String(s.to_owned()));
        }
        OK
    }
}
