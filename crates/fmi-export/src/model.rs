//! The contract between the generic FMI layer and a physics model.
//!
//! The layer owns everything FMI: the state machine, parameter and input values, time,
//! logging, FMU-state snapshots and their serialization, and the rollback of failed steps.
//! A model only builds itself from parameter values, advances in time, answers output
//! values and copies its own dynamic state to and from bytes.

use crate::variables::{Causality, ModelInfo, Start, VarType, VariableInfo};
use std::path::Path;

/// A typed value of a parameter or input.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// Values of every parameter and input (the "knowns") of one FMU, indexed like its
/// [`ModelInfo::variables`]: start values from the modelDescription, overwritten by the
/// master's `fmi2Set*` calls. [`FmuModel::build`] receives it at initialization.
#[derive(Clone, Debug)]
pub struct ParameterValues {
    info: &'static ModelInfo,
    values: Vec<Option<Value>>,
}

impl PartialEq for ParameterValues {
    fn eq(&self, other: &Self) -> bool {
        std::ptr::eq(self.info, other.info) && self.values == other.values
    }
}

impl ParameterValues {
    /// Every known variable of the FMU described by `info` at its start value; computed
    /// variables hold nothing.
    pub fn from_start_values(info: &'static ModelInfo) -> Self {
        let values = info
            .variables
            .iter()
            .map(|v| {
                if !v.is_known() {
                    return None;
                }
                Some(match (v.ty, v.start) {
                    (_, Start::Real(x)) => Value::Real(x),
                    (_, Start::Integer(i)) => Value::Integer(i),
                    (_, Start::Boolean(b)) => Value::Boolean(b),
                    (_, Start::String(s)) => Value::String(s.to_owned()),
                    (VarType::Real, Start::None) => Value::Real(0.0),
                    (VarType::Integer, Start::None) => Value::Integer(0),
                    (VarType::Boolean, Start::None) => Value::Boolean(false),
                    (VarType::String, Start::None) => Value::String(String::new()),
                })
            })
            .collect();
        Self { info, values }
    }

    /// The FMU these values belong to.
    pub fn info(&self) -> &'static ModelInfo {
        self.info
    }

    /// The value of known variable `vr`, or `None` if `vr` is not a parameter or input.
    pub fn get(&self, vr: u32) -> Option<&Value> {
        self.values.get((self.info.variable_index)(vr)?)?.as_ref()
    }

    fn expect(&self, vr: u32, ty: &str) -> &Value {
        self.get(vr).unwrap_or_else(|| {
            panic!(
                "ParameterValues: value reference {vr} is not a parameter or input ({ty} requested)"
            )
        })
    }

    /// Real parameter or input `vr`. Panics (caught by the FMI panic boundary) if `vr` is
    /// not a Real known: that is a programming error, the `VR_*` constants prevent it.
    pub fn real(&self, vr: u32) -> f64 {
        match self.expect(vr, "Real") {
            Value::Real(x) => *x,
            other => panic!("ParameterValues: value reference {vr} is {other:?}, not Real"),
        }
    }

    /// Integer parameter `vr` (panics like [`Self::real`]).
    pub fn integer(&self, vr: u32) -> i32 {
        match self.expect(vr, "Integer") {
            Value::Integer(i) => *i,
            other => panic!("ParameterValues: value reference {vr} is {other:?}, not Integer"),
        }
    }

    /// Boolean parameter `vr` (panics like [`Self::real`]).
    pub fn boolean(&self, vr: u32) -> bool {
        match self.expect(vr, "Boolean") {
            Value::Boolean(b) => *b,
            other => panic!("ParameterValues: value reference {vr} is {other:?}, not Boolean"),
        }
    }

    /// String parameter `vr` (panics like [`Self::real`]).
    pub fn string(&self, vr: u32) -> &str {
        match self.expect(vr, "String") {
            Value::String(s) => s,
            other => panic!("ParameterValues: value reference {vr} is {other:?}, not String"),
        }
    }

    /// Every known variable with its value, in modelDescription order.
    pub fn iter(&self) -> impl Iterator<Item = (&'static VariableInfo, &Value)> {
        self.info
            .variables
            .iter()
            .zip(&self.values)
            .filter_map(|(info, v)| v.as_ref().map(|v| (info, v)))
    }

    /// Sets a known variable without checks: the layer's setters check type, causality and
    /// range first; a model's own tests may set values directly.
    pub fn set(&mut self, vr: u32, value: Value) {
        if let Some(slot) = (self.info.variable_index)(vr).and_then(|i| self.values.get_mut(i)) {
            debug_assert!(slot.is_some(), "set of a computed variable {vr}");
            *slot = Some(value);
        }
    }
}

/// One Real input over a communication step: `u(τ) = value + slope·(τ − t)` for
/// τ ∈ [t, t+h], where `slope` is the first derivative set by
/// `fmi2SetRealInputDerivatives` for this step (0 when none was set).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Input {
    pub vr: u32,
    pub value: f64,
    pub slope: f64,
}

/// The inputs of one communication step, starting at time `t0`.
#[derive(Clone, Copy, Debug)]
pub struct Inputs<'a> {
    pub t0: f64,
    pub items: &'a [Input],
}

impl Inputs<'_> {
    fn find(&self, vr: u32) -> &Input {
        self.items
            .iter()
            .find(|i| i.vr == vr)
            .unwrap_or_else(|| panic!("Inputs: value reference {vr} is not an input"))
    }
    /// Value of input `vr` at the start of the step.
    pub fn value(&self, vr: u32) -> f64 {
        self.find(vr).value
    }
    /// Slope (first time derivative) of input `vr` over the step.
    pub fn slope(&self, vr: u32) -> f64 {
        self.find(vr).slope
    }
    /// Value of input `vr` at time `t` (linear ramp from `t0`).
    pub fn at(&self, vr: u32, t: f64) -> f64 {
        let i = self.find(vr);
        i.value + i.slope * (t - self.t0)
    }
}

/// Where the model is built: everything besides parameter values. The default is no
/// resources and an experiment from t = 0 with no stop time and no tolerance.
#[derive(Clone, Copy, Debug, Default)]
pub struct BuildEnv<'a> {
    /// The FMU's `resources/` directory, if the master gave a usable location.
    pub resources: Option<&'a Path>,
    /// `startTime` of fmi2SetupExperiment (0 if it was not called).
    pub start_time: f64,
    /// `stopTime` if defined.
    pub stop_time: Option<f64>,
    /// `tolerance` if defined.
    pub tolerance: Option<f64>,
}

/// A failed step: the model could not reach `t + h`.
#[derive(Clone, Debug, PartialEq)]
pub struct StepFailure {
    /// Model time at which the step failed (inside `[t, t+h]`).
    pub time: f64,
    /// What went wrong, with the element, node or quantity in it.
    pub message: String,
}

/// The trait a physics model implements to be exported as an FMI 2.0 Co-Simulation FMU.
///
/// Contract:
/// * Outputs, calculated parameters and locals of type Real are the model's; parameters
///   and inputs are held by the layer ([`ParameterValues`], [`Inputs`]).
/// * Outputs describe the state at the current communication point and do not depend on
///   the inputs directly (the modelDescription declares `dependencies=""`).
/// * `do_step` may leave the model in any state when it fails: the layer keeps the state
///   (`checkpoint`) before every step and returns to it (`rollback`) after a
///   [`StepFailure`].
/// * `save_state` followed by `restore_state` must reproduce the continuation bit for bit,
///   for a model built from the same parameters. A model may panic on a programming
///   error; the layer catches it and puts the instance in the error state.
pub trait FmuModel: Sized + Send + 'static {
    /// The FMU's variable table, GUID, log categories and modelIdentifier: the
    /// `MODEL_INFO` generated from its modelDescription.xml by the `fmi-build` crate.
    const INFO: &'static ModelInfo;

    /// Builds the model from all parameter and input values (start values, then the
    /// master's settings) at fmi2ExitInitializationMode, or lazily when the master reads a
    /// calculated value during initialization. The error names the parameter and value.
    fn build(params: &ParameterValues, env: &BuildEnv<'_>) -> Result<Self, String>;

    /// Refuses a communication step before anything changes (fmi2DoStep then returns
    /// fmi2Error), e.g. one that would take more internal steps than the model allows.
    /// The default accepts every finite positive `h`.
    fn check_step(&self, _t: f64, _h: f64) -> Result<(), String> {
        Ok(())
    }

    /// Advances from `t` to `t + h` with `inputs` held, or ramped by their slopes.
    fn do_step(&mut self, t: f64, h: f64, inputs: &Inputs<'_>) -> Result<(), StepFailure>;

    /// Value of a computed Real variable (output, calculated parameter, local) at the
    /// current time. `vr` is always one of those (the layer checks); may compute lazily.
    fn real(&mut self, vr: u32) -> f64;

    /// `order`-th time derivative (1 ≤ order ≤ maxOutputDerivativeOrder) of output `vr`,
    /// or `None` if the model does not provide it.
    fn real_derivative(&mut self, vr: u32, order: i32) -> Option<f64>;

    /// Warnings raised since the last call (at build or in a step), each once: the layer
    /// logs them with status fmi2Warning, and fmi2ExitInitializationMode or fmi2DoStep
    /// returns fmi2Warning. The default has none.
    fn take_warnings(&mut self) -> Vec<String> {
        Vec::new()
    }

    /// Appends the dynamic state (everything `do_step` changes) to `out`.
    fn save_state(&self, out: &mut Vec<u8>);

    /// Keeps, before every fmi2DoStep, what [`FmuModel::rollback`] needs to return to the
    /// step's start after a [`StepFailure`]. The default writes `save_state`'s bytes into
    /// `buf`, which the layer keeps and reuses from step to step; a model that can copy its
    /// state more cheaply (no encoding, no allocation) keeps the copy itself and leaves
    /// `buf` alone.
    fn checkpoint(&mut self, buf: &mut Vec<u8>) {
        buf.clear();
        self.save_state(buf);
    }

    /// Returns to the state of the last [`FmuModel::checkpoint`] (`buf` as it left it)
    /// after a failed step; the default restores `buf`'s bytes with `restore_state`.
    fn rollback(&mut self, buf: &[u8]) -> Result<(), String> {
        self.restore_state(buf)
    }

    /// Restores a state written by `save_state` of a model built from the same parameters.
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String>;
}

/// Causality check used by the layer (kept here, next to the contract it enforces).
pub(crate) fn computed_by_model(info: &VariableInfo) -> bool {
    info.is_computed()
        && info.ty == VarType::Real
        && !matches!(info.causality, Causality::Parameter | Causality::Input)
}
