//! One FMU instance: all of its state (no globals, no thread-locals) and the logic of
//! every FMI function, in safe Rust. `api.rs` turns C arguments into the slices used here;
//! the handle the master holds is `boundary.rs`'s.

use crate::error::{FmiError, FmiResult};
use crate::logging::{LOG_CALLS, LOG_EVENTS, Logger};
use crate::mode::Mode;
use crate::model::{BuildEnv, FmuModel, Input, ParameterValues};
use crate::status::Status;
use crate::variables::{Causality, ModelInfo, VarType, VariableInfo};
use std::ffi::CString;
use std::path::PathBuf;

mod fmu_state;
mod step;
mod values;

const OK: FmiResult = Ok(Status::Ok);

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
    /// The model's bytes of the state at the start of the current step (the default
    /// [`FmuModel::checkpoint`]), reused every step.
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
            "value reference {vr} ({}) is {}, not {}",
            info.name,
            info.ty.label(),
            ty.label()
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
    pub fn log(&self, status: Status, message: &str) {
        self.logger.log(status, message);
    }
    fn event(&self, message: &str) {
        self.logger.log_in(Status::Ok, LOG_EVENTS, message);
    }
    /// Logs the call of the C function `name` (category logCalls).
    pub fn log_call(&self, name: &str) {
        if self.logger.is_enabled(LOG_CALLS) {
            self.logger.log_in(Status::Ok, LOG_CALLS, name);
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
        if let Some(t) = tolerance.filter(|t| !(t.is_finite() && *t > 0.0)) {
            return Err(FmiError::error(format!(
                "tolerance {t} must be finite and > 0"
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
        Ok(self.log_warnings())
    }

    /// Logs the model's pending warnings with status fmi2Warning; the status a call that
    /// succeeded returns (fmi2Warning if there were any).
    fn log_warnings(&mut self) -> Status {
        let warnings = self
            .model
            .as_mut()
            .map_or_else(Vec::new, |m| m.take_warnings());
        for w in &warnings {
            self.log(Status::Warning, w);
        }
        if warnings.is_empty() {
            Status::Ok
        } else {
            Status::Warning
        }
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
}
