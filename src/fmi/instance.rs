//! One FMU instance: all of its state (no globals, no thread-locals) and the logic of
//! every FMI function, in safe Rust. `api.rs` turns C arguments into the slices used here;
//! the handle the master holds is `boundary.rs`'s.

use super::error::{FmiError, FmiResult};
use super::logging::{LOG_CALLS, LOG_EVENTS, Logger};
use super::model::{BuildEnv, FmuModel, Input, Inputs, ParameterValues, Value};
use super::snapshot::Snapshot;
use super::state_machine::{Fmi2Fn, Mode};
use super::types::fmi2Status;
use super::variables::{Causality, ModelInfo, VarType, Variability, VariableInfo};
use std::ffi::CString;
use std::path::PathBuf;

const OK: FmiResult = Ok(fmi2Status::fmi2OK);

/// Relative-plus-absolute time tolerance for communication points: 1e-9·max(1, |t|).
pub fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

pub struct Instance<M: FmuModel> {
    logger: Logger,
    name: String,
    mode: Mode,
    resources: Option<PathBuf>,
    start_time: f64,
    stop_time: Option<f64>,
    tolerance: Option<f64>,
    /// Current communication point.
    time: f64,
    /// End of the last successful step (= `time`; kept apart for fmi2LastSuccessfulTime).
    last_successful_time: f64,
    /// Live parameter and input values.
    values: ParameterValues,
    /// Real inputs (value mirrored in `values`) with the slopes for the next step.
    inputs: Vec<Input>,
    model: Option<M>,
    /// The values `model` was built from.
    built_with: Option<ParameterValues>,
    /// A parameter or input changed since `model` was built (initialization only).
    model_stale: bool,
    /// The model state at the start of the current step (rollback), reused every step.
    rollback: Vec<u8>,
    /// Scratch for "no partial successes" getters, reused every call.
    real_buf: Vec<f64>,
    /// Strings returned by fmi2GetString, valid until the next fmi2GetString.
    strings: Vec<CString>,
    last_step_failed: bool,
}

fn initial_inputs(values: &ParameterValues) -> Vec<Input> {
    values
        .info()
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| Input {
            vr: v.vr,
            value: values.real(v.vr),
            slope: 0.0,
        })
        .collect()
}

fn lookup(
    model: &'static ModelInfo,
    vr: u32,
    ty: VarType,
) -> Result<&'static VariableInfo, FmiError> {
    let info = model.variable(vr).ok_or_else(|| {
        FmiError::error(format!("value reference {vr} does not exist in this FMU"))
    })?;
    if info.ty != ty {
        return Err(FmiError::error(format!(
            "value reference {vr} ({}) is {:?}, not {ty:?}",
            info.name, info.ty
        )));
    }
    Ok(info)
}

fn check_range(info: &VariableInfo, x: f64) -> Result<(), FmiError> {
    if info.min.is_some_and(|m| x < m) || info.max.is_some_and(|m| x > m) {
        return Err(FmiError::error(format!(
            "{} (vr {}) = {x} is outside [{}, {}]",
            info.name,
            info.vr,
            info.min.map_or("-inf".into(), |m| m.to_string()),
            info.max.map_or("inf".into(), |m| m.to_string())
        )));
    }
    Ok(())
}

impl<M: FmuModel> Instance<M> {
    pub fn new(name: String, logger: Logger, resources: Option<PathBuf>) -> Self {
        let values = ParameterValues::from_start_values(M::INFO);
        Self {
            logger,
            name,
            mode: Mode::Instantiated,
            resources,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
            time: 0.0,
            last_successful_time: 0.0,
            inputs: initial_inputs(&values),
            values,
            model: None,
            built_with: None,
            model_stale: false,
            rollback: Vec::new(),
            real_buf: Vec::new(),
            strings: Vec::new(),
            last_step_failed: false,
        }
    }

    pub fn mode(&self) -> Mode {
        self.mode
    }
    pub(crate) fn set_mode(&mut self, mode: Mode) {
        self.mode = mode;
    }
    pub fn name(&self) -> &str {
        &self.name
    }
    pub fn log(&self, status: fmi2Status, message: &str) {
        self.logger.log(status, message);
    }
    fn event(&self, message: &str) {
        self.logger.log_in(fmi2Status::fmi2OK, LOG_EVENTS, message);
    }
    pub fn log_call(&self, f: Fmi2Fn) {
        if self.logger.is_enabled(LOG_CALLS) {
            self.logger.log_in(fmi2Status::fmi2OK, LOG_CALLS, f.name());
        }
    }

    fn env(&self) -> BuildEnv<'_> {
        BuildEnv {
            resources: self.resources.as_deref(),
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
        }
    }

    fn build_model(&mut self) -> Result<(), FmiError> {
        let model = M::build(&self.values, &self.env()).map_err(|e| {
            FmiError::error(format!(
                "the model cannot be built from its parameters: {e}"
            ))
        })?;
        self.model = Some(model);
        self.built_with = Some(self.values.clone());
        self.model_stale = false;
        self.event("model built from the current parameter values");
        Ok(())
    }

    /// The model, built on demand during initialization (calculated values read before
    /// fmi2ExitInitializationMode).
    fn model_for_get(&mut self) -> Result<&mut M, FmiError> {
        if self.mode == Mode::InitializationMode && (self.model.is_none() || self.model_stale) {
            self.build_model()?;
        }
        self.model
            .as_mut()
            .ok_or_else(|| FmiError::error("no computed values are available in this state"))
    }

    // ---- common functions -------------------------------------------------------------

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> FmiResult {
        self.logger.set_debug_logging(on, categories).map_err(|c| {
            FmiError::error(format!(
                "unknown log category {c:?} (declared: {})",
                M::INFO.log_categories.join(", ")
            ))
        })?;
        OK
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> FmiResult {
        if !start.is_finite() {
            return Err(FmiError::error(format!("startTime {start} is not finite")));
        }
        if stop.is_some_and(|stop| stop.is_nan() || stop < start) {
            let stop = stop.unwrap_or_default();
            return Err(FmiError::error(format!(
                "stopTime {stop} must be >= startTime {start}"
            )));
        }
        if tolerance.is_some_and(|t| !(t.is_finite() && t > 0.0)) {
            return Err(FmiError::error(format!(
                "tolerance {tolerance:?} must be finite and > 0"
            )));
        }
        self.start_time = start;
        self.stop_time = stop;
        self.tolerance = tolerance;
        self.time = start;
        self.last_successful_time = start;
        self.model_stale = true;
        OK
    }

    pub fn enter_initialization_mode(&mut self) -> FmiResult {
        self.mode = Mode::InitializationMode;
        OK
    }

    pub fn exit_initialization_mode(&mut self) -> FmiResult {
        if self.model.is_none() || self.model_stale {
            self.build_model()?;
        }
        self.time = self.start_time;
        self.last_successful_time = self.start_time;
        self.mode = Mode::StepComplete;
        self.event(&format!("initialized at t = {}", self.time));
        OK
    }

    pub fn terminate(&mut self) -> FmiResult {
        self.mode = Mode::Terminated;
        OK
    }

    /// Back to the state right after fmi2Instantiate (logging settings are kept).
    pub fn reset(&mut self) -> FmiResult {
        let values = ParameterValues::from_start_values(M::INFO);
        self.inputs = initial_inputs(&values);
        self.values = values;
        self.model = None;
        self.built_with = None;
        self.model_stale = false;
        self.start_time = 0.0;
        self.stop_time = None;
        self.tolerance = None;
        self.time = 0.0;
        self.last_successful_time = 0.0;
        self.strings.clear();
        self.last_step_failed = false;
        self.mode = Mode::Instantiated;
        OK
    }

    // ---- getters ("no partial successes": `out` is written only if every vr succeeds) ---

    fn real_value(&mut self, vr: u32) -> Result<f64, FmiError> {
        let info = lookup(M::INFO, vr, VarType::Real)?;
        if info.is_known() {
            return Ok(self.values.real(vr));
        }
        if !super::model::computed_by_model(info) {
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
                Value::String(s) => vals.push(super::logging::c_string(s)),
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

    // ---- co-simulation ------------------------------------------------------------------

    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        vals: &[f64],
    ) -> FmiResult {
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(vals) {
            let info = lookup(M::INFO, vr, VarType::Real)?;
            if info.causality != Causality::Input {
                return Err(FmiError::error(format!(
                    "{} (vr {vr}) is not an input",
                    info.name
                )));
            }
            if order != 1 {
                return Err(FmiError::error(format!(
                    "derivative order {order} of {} is not supported (inputs are interpolated linearly: order 1 only)",
                    info.name
                )));
            }
            if !x.is_finite() {
                return Err(FmiError::error(format!(
                    "derivative of {} = {x} is not finite",
                    info.name
                )));
            }
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            if let Some(i) = self.inputs.iter_mut().find(|i| i.vr == vr) {
                i.slope = x;
            }
        }
        OK
    }

    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> FmiResult {
        let mut vals = Vec::with_capacity(vrs.len());
        for (&vr, &order) in vrs.iter().zip(orders) {
            let info = lookup(M::INFO, vr, VarType::Real)?;
            if info.causality != Causality::Output {
                return Err(FmiError::error(format!(
                    "{} (vr {vr}) is not an output",
                    info.name
                )));
            }
            if !(1..=M::INFO.max_output_derivative_order).contains(&order) {
                return Err(FmiError::error(format!(
                    "derivative order {order} of {} is outside 1..={} (maxOutputDerivativeOrder)",
                    info.name,
                    M::INFO.max_output_derivative_order
                )));
            }
            let model = self
                .model
                .as_mut()
                .ok_or_else(|| FmiError::error("no model in this state"))?;
            match model.real_derivative(vr, order) {
                Some(d) => vals.push(d),
                None => {
                    return Err(FmiError::error(format!(
                        "the model provides no derivative of order {order} for {} (vr {vr})",
                        info.name
                    )));
                }
            }
        }
        out.copy_from_slice(&vals);
        OK
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> FmiResult {
        if !t.is_finite() || !same_time(t, self.time) {
            return Err(FmiError::error(format!(
                "currentCommunicationPoint = {t:e} but the FMU is at t = {:e}",
                self.time
            )));
        }
        if !(h.is_finite() && h > 0.0) {
            return Err(FmiError::error(format!(
                "communicationStepSize = {h:e} must be finite and > 0"
            )));
        }
        let t0 = self.time;
        let t1 = t0 + h;
        if let Some(stop) = self.stop_time.filter(|&s| t1 > s && !same_time(t1, s)) {
            return Err(FmiError::error(format!(
                "a step from {t0:e} by {h:e} ends after stopTime = {stop:e}"
            )));
        }
        let model = self
            .model
            .as_mut()
            .ok_or_else(|| FmiError::error("no model (not initialized)"))?;
        model.check_step(t0, h).map_err(|e| {
            FmiError::error(format!(
                "communicationStepSize = {h:e} from t = {t0:e} is refused: {e}"
            ))
        })?;
        self.rollback.clear();
        model.save_state(&mut self.rollback);
        let inputs = Inputs {
            t0,
            items: &self.inputs,
        };
        match model.do_step(t0, h, &inputs) {
            Ok(()) => {
                self.time = t1;
                self.last_successful_time = t1;
                self.inputs.iter_mut().for_each(|i| i.slope = 0.0);
                self.last_step_failed = false;
                OK
            }
            Err(failure) => {
                if let Err(e) = model.restore_state(&self.rollback) {
                    return Err(FmiError::error(format!(
                        "step from t = {t0:e} by {h:e} failed at t = {:e} ({}) and the rollback failed: {e}",
                        failure.time, failure.message
                    ))
                    .into_error_state());
                }
                self.last_step_failed = true;
                Err(FmiError {
                    enter: Some(Mode::StepFailed),
                    ..FmiError::discard(format!(
                        "step from t = {t0:e} by {h:e} failed at t = {:e}: {}; the state was rolled back to t = {t0:e} \
                         (fmi2LastSuccessfulTime); restore a saved FMU state to retry",
                        failure.time, failure.message
                    ))
                })
            }
        }
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }
    pub fn last_step_failed(&self) -> bool {
        self.last_step_failed
    }

    // ---- FMU state ----------------------------------------------------------------------

    pub fn snapshot(&self) -> Snapshot {
        let model = match (&self.model, &self.built_with) {
            (Some(m), Some(b)) => {
                let mut bytes = Vec::new();
                m.save_state(&mut bytes);
                Some((b.clone(), bytes))
            }
            _ => None,
        };
        Snapshot {
            mode: self.mode,
            time: self.time,
            last_successful_time: self.last_successful_time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            tolerance: self.tolerance,
            values: self.values.clone(),
            inputs: self.inputs.clone(),
            model,
        }
    }

    /// Restores `s`. The model is reused when it was built from the same values, otherwise
    /// rebuilt from the snapshot's build values first. On failure nothing changes, except
    /// when even the previous model state cannot be put back (then: error state).
    pub fn restore(&mut self, s: &Snapshot) -> FmiResult {
        let mode = match s.mode {
            Mode::StepFailed | Mode::StepCanceled => Mode::StepComplete,
            m @ (Mode::Instantiated
            | Mode::InitializationMode
            | Mode::StepComplete
            | Mode::Terminated) => m,
            m => {
                return Err(FmiError::error(format!(
                    "an FMU state taken in state {m:?} cannot be restored"
                )));
            }
        };
        if mode != Mode::Instantiated && mode != Mode::InitializationMode && s.model.is_none() {
            return Err(FmiError::error(format!(
                "the FMU state claims state {mode:?} but holds no model state"
            )));
        }
        if s.inputs.len() != self.inputs.len()
            || s.inputs.iter().zip(&self.inputs).any(|(a, b)| a.vr != b.vr)
        {
            return Err(FmiError::error(
                "the FMU state's inputs do not match this FMU",
            ));
        }
        match &s.model {
            None => {
                self.model = None;
                self.built_with = None;
            }
            Some((built_with, bytes)) => {
                let reuse = self.model.is_some()
                    && !self.model_stale
                    && self.built_with.as_ref() == Some(built_with)
                    && self.start_time == s.start_time;
                if reuse {
                    let model = self.model.as_mut().expect("checked");
                    let mut backup = Vec::new();
                    model.save_state(&mut backup);
                    if let Err(e) = model.restore_state(bytes) {
                        if let Err(e2) = model.restore_state(&backup) {
                            return Err(FmiError::error(format!(
                                "the model rejected the FMU state ({e}) and its previous state could not be restored ({e2})"
                            ))
                            .into_error_state());
                        }
                        return Err(FmiError::error(format!(
                            "the model rejected the FMU state: {e}"
                        )));
                    }
                } else {
                    let env = BuildEnv {
                        resources: self.resources.as_deref(),
                        start_time: s.start_time,
                        stop_time: s.stop_time,
                        tolerance: s.tolerance,
                    };
                    let mut model = M::build(built_with, &env).map_err(|e| {
                        FmiError::error(format!(
                            "the model of the FMU state cannot be rebuilt: {e}"
                        ))
                    })?;
                    model.restore_state(bytes).map_err(|e| {
                        FmiError::error(format!("the model rejected the FMU state: {e}"))
                    })?;
                    self.model = Some(model);
                    self.built_with = Some(built_with.clone());
                }
            }
        }
        self.mode = mode;
        self.time = s.time;
        self.last_successful_time = s.last_successful_time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.tolerance = s.tolerance;
        self.values = s.values.clone();
        self.inputs = s.inputs.clone();
        self.model_stale = self.built_with.as_ref() != Some(&self.values)
            && matches!(mode, Mode::Instantiated | Mode::InitializationMode);
        self.last_step_failed = false;
        self.event(&format!("FMU state restored (t = {})", self.time));
        OK
    }
}
