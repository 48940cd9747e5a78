//! Random FMI 3.0 call sequences through the C ABI (proptest, as [`super::fmi2`]
//! for FMI 2.0): every function class in every state, with valid and invalid value
//! references, types, `nValues`, NULLs, NaN, infinities, zero, negative or huge steps,
//! wrong communication points, FMU states (also corrupted bytes and wrong sizes), and the
//! functions of modes an FMU on this layer does not have. Properties: nothing crashes or panics, no
//! status is fmi3Fatal, every status is the oracle's, outputs are always finite, the time
//! (fmi3DoStep's lastSuccessfulTime, fmi3GetFloat64 of `time`) is the oracle's, and the
//! outputs at one communication point do not change until the time does.
//!
//! # The oracle
//! Written from the FMI 3.0.2 text (its sections "State Machine and Semantics" of the
//! common concepts, "State Machine for Co-Simulation" and "Status Returned by Functions"),
//! independently of `crates/fmi-export/src/fmi3/state_machine.rs`. This file holds the
//! states, the calls and what FMI 3.0 says on its own; the rules it shares with FMI 2.0
//! are in [`super::oracle`] (values), [`super::model`] (experiment, initialization,
//! setters, steps and time), [`super::slots`] (FMU states) and [`super::logging`]. An FMU
//! on this layer has `hasEventMode = false` (eventModeUsed is refused), no structural
//! parameters, no clocks and no intermediate update, so its states are Instantiated,
//! Initialization Mode, Step Mode and Terminated:
//!
//! * §2.3.1 (super state FMU State Settable): fmi3SetDebugLogging, fmi3Reset (→
//!   Instantiated) and the six FMU-state functions in every state; **any call returning
//!   fmi3Error enters Terminated**; §2.2.4: an illegal call (a function the state does not
//!   list, or illegal arguments) returns fmi3Error, so it too enters Terminated; fmi3Discard
//!   leaves the state as it was.
//! * §2.3.2 Instantiated: fmi3Set of non-constant variables with a start value (parameters,
//!   inputs), fmi3Get of start values only (an output or calculated parameter, which has
//!   none, is an illegal argument), fmi3EnterInitializationMode (→ Initialization Mode;
//!   its arguments: finite startTime, stopTime ≥ startTime, tolerance > 0).
//! * §2.3.3 Initialization Mode: fmi3Set (parameters, inputs), fmi3Get (computes),
//!   fmi3ExitInitializationMode (→ Step Mode, with eventModeUsed = false).
//! * §4.2.1 Step Mode: fmi3Set of inputs and tunable parameters (setting a
//!   fixed parameter is an illegal argument), fmi3Get, fmi3GetOutputDerivatives, fmi3DoStep
//!   (the current communication point, a step > 0, not past stopTime: §2.3.2), and from
//!   super state Initialized (§2.3.4) fmi3Terminate (→ Terminated). Only a successful
//!   fmi3DoStep advances the time (§4.2.1 "Only fmi3DoStep can change the time").
//! * §2.3.8 Terminated: fmi3Get, fmi3GetOutputDerivatives; fmi3Set, fmi3DoStep,
//!   fmi3Terminate and the initialization functions are illegal.
//! * The functions of modes and capabilities the FMU lacks (Event Mode: fmi3EnterEventMode,
//!   fmi3EnterStepMode, fmi3UpdateDiscreteStates, fmi3EvaluateDiscreteStates; Configuration
//!   Mode; clocks; directional/adjoint derivatives; per-element dependencies; Model
//!   Exchange; Scheduled Execution) are allowed in no state of such an FMU: always fmi3Error.
//!
//! # Where the FMU is more lenient than the standard, and what the oracle does
//! * §4.2.1: "Calling fmi3Get{VariableType} is not allowed after fmi3Set{VariableType}
//!   without calling fmi3DoStep in between." This is the importer's obligation (it allows
//!   FMUs to compute in place); the layer double-buffers (inputs reach the model only in
//!   fmi3DoStep) and answers such a Get. The oracle accepts it (fmi3OK) and instead checks
//!   what makes that answer safe: outputs read at one communication point are bit-identical
//!   to those read before at the same point, whatever was set in between (also after a
//!   discarded, rolled-back step).
//! * `noSetFMUStatePriorToCurrentPoint = true` followed by fmi3SetFMUState of an earlier
//!   state is an importer error the FMU does not detect; the oracle accepts the restore.
//! * fmi3Reset keeps the logging settings of fmi3SetDebugLogging (§2.3.1 says "the same
//!   state as if fmi3Instantiate would have been called"); the oracle follows the FMU when
//!   deciding whether an error must be logged.
//! * Status messages are logged with loggingOn = false (the layer's policy, as the
//!   Reference FMUs do; [`crate::conformance::fmi3`]).

use super::answer::{Answer, Expect, Status};
use super::logging::{ILLEGAL_CALL, Logging, PANIC};
use super::model::{self, Stepped};
use super::oracle::{Phase, all_of_type, booleans_settable, output_derivative};
use super::slots::{SLOTS, Slots};
use super::strategies::{
    cheap_sets, debug_logging, experiment, int_for, real_for, step_offset, step_size,
};
use super::{Stats, check};
use crate::fmi3::{Api3, I};
use crate::instance::fmi3::Fmu3;
use crate::target::Target;
use fmi_export::fmi3::types::fmi3Status::*;
use fmi_export::fmi3::types::*;
use fmi_export::variables::{Causality, ModelInfo, VarType};
use proptest::prelude::*;
use std::collections::HashMap;
use std::ffi::{CStr, CString, c_char};

/// The Co-Simulation states of an FMU on this layer (§2.3, §4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum St {
    Instantiated,
    Init,
    Step,
    Terminated,
}
use St::*;

/// The names of the states, in the order of [`St`], for the summary.
const STATES: &[&str] = &[
    "Instantiated",
    "Initialization Mode",
    "Step Mode",
    "Terminated",
];

/// The phase of the shared value rules.
impl From<St> for Phase {
    fn from(s: St) -> Phase {
        match s {
            Instantiated => Phase::Instantiated,
            Init => Phase::Initialization,
            Step => Phase::Stepping,
            Terminated => Phase::Terminated,
        }
    }
}

impl From<fmi3Status> for Status {
    fn from(s: fmi3Status) -> Status {
        match s {
            fmi3OK => Status::Ok,
            fmi3Warning => Status::Warning,
            fmi3Discard => Status::Discard,
            fmi3Error => Status::Error,
            fmi3Fatal => Status::Unadmitted,
        }
    }
}

/// What the oracle knows about the instance (what an FMU state holds), in the states of
/// [`St`].
type Model = model::Model<St>;

/// In which states the standard lists each function (§2.3, §4.2.1). Argument checks come
/// on top (in `run_sequence`).
fn allowed(call: &Call, s: St) -> bool {
    let any = |xs: &[St]| xs.contains(&s);
    match call {
        Call::GetVersion => true,
        Call::SetDebugLogging { .. } | Call::Reset => true,
        Call::GetState { .. }
        | Call::SetState { .. }
        | Call::FreeState { .. }
        | Call::Serialize { .. }
        | Call::Deserialize { .. } => true,
        Call::EnterInit { .. } => any(&[Instantiated]),
        Call::ExitInit => any(&[Init]),
        Call::Terminate => any(&[Step]),
        Call::GetFloat64 { .. }
        | Call::GetInt32 { .. }
        | Call::GetBoolean { .. }
        | Call::GetString { .. }
        | Call::GetAbsent { .. } => true,
        Call::SetFloat64 { .. }
        | Call::SetInt32 { .. }
        | Call::SetBoolean { .. }
        | Call::SetString { .. }
        | Call::SetAbsent { .. } => any(&[Instantiated, Init, Step]),
        Call::GetOutputDerivatives { .. } => any(&[Step, Terminated]),
        Call::DoStep { .. } => any(&[Step]),
        Call::Unsupported { .. } => false,
    }
}

/// The functions of absent types: fmi3Get/Set{Float32, Int8, UInt8, Int16, UInt16,
/// UInt32, Int64, UInt64, Binary}.
const ABSENT_TYPES: usize = 9;

/// The unsupported functions called (a representative of each kind).
const UNSUPPORTED: [&str; 14] = [
    "fmi3EnterEventMode",
    "fmi3EnterStepMode",
    "fmi3UpdateDiscreteStates",
    "fmi3EvaluateDiscreteStates",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetClock",
    "fmi3SetIntervalDecimal",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3SetTime",
    "fmi3GetContinuousStates",
    "fmi3ActivateModelPartition",
];

#[derive(Clone, Debug)]
enum Call {
    GetVersion,
    SetDebugLogging {
        on: bool,
        category: Option<&'static str>,
    },
    EnterInit {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    ExitInit,
    Terminate,
    Reset,
    /// `delta`: nValues − nValueReferences.
    GetFloat64 {
        vrs: Vec<u32>,
        null: bool,
        delta: i8,
    },
    GetInt32 {
        vrs: Vec<u32>,
    },
    GetBoolean {
        vrs: Vec<u32>,
    },
    GetString {
        vrs: Vec<u32>,
    },
    GetAbsent {
        which: usize,
        vrs: Vec<u32>,
    },
    SetFloat64 {
        items: Vec<(u32, f64)>,
        null: bool,
        delta: i8,
    },
    SetInt32 {
        items: Vec<(u32, i32)>,
    },
    SetBoolean {
        vrs: Vec<u32>,
    },
    SetString {
        vr: u32,
        s: &'static str,
    },
    SetAbsent {
        which: usize,
        vrs: Vec<u32>,
    },
    GetState {
        slot: usize,
        null: bool,
    },
    SetState {
        slot: usize,
    },
    FreeState {
        slot: usize,
    },
    Serialize {
        slot: usize,
        wrong_size: bool,
    },
    Deserialize {
        slot: usize,
        flip: Option<usize>,
    },
    GetOutputDerivatives {
        vr: u32,
        order: i32,
    },
    DoStep {
        offset: f64,
        h: f64,
        no_set_prior: bool,
        /// Which output argument is NULL (0–3), if any.
        null_out: Option<usize>,
    },
    Unsupported {
        which: usize,
    },
}

/// Value references: every variable of the table (`time` included) and some that do not
/// exist.
fn vr(info: &'static ModelInfo) -> impl Strategy<Value = u32> {
    let all: Vec<u32> = info.variables.iter().map(|v| v.vr).collect();
    prop_oneof![
        8 => proptest::sample::select(all),
        1 => prop_oneof![Just(4u32), Just(130), Just(215), Just(999), Just(u32::MAX)],
    ]
}

/// Value references for setters: mostly the inputs (the only variables settable in Step
/// Mode), else any.
fn set_vr(info: &'static ModelInfo) -> impl Strategy<Value = u32> {
    let inputs: Vec<u32> = info
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.vr)
        .collect();
    prop_oneof![2 => proptest::sample::select(inputs), 1 => vr(info)]
}

fn delta() -> impl Strategy<Value = i8> {
    prop_oneof![12 => Just(0i8), 1 => Just(1), 1 => Just(-1)]
}

/// Value references for fmi3GetOutputDerivatives: mostly the outputs with derivatives
/// (drawn as an index into them, as a range over contiguous value references would be),
/// else any.
fn derivative_vr(t: &Target) -> BoxedStrategy<u32> {
    let (info, with) = (t.info, t.derivative_outputs);
    if with.is_empty() {
        return vr(info).boxed();
    }
    let last = with.len() as u32 - 1;
    prop_oneof![3 => (0..=last).prop_map(move |i| with[i as usize]), 1 => vr(info)].boxed()
}

/// One random call on the FMU `t`.
fn call(t: &Target) -> impl Strategy<Value = Call> {
    let info = t.info;
    let vr = || vr(info);
    let set_vr = || set_vr(info);
    let slot = 0..SLOTS;
    prop_oneof![
        1 => Just(Call::GetVersion),
        1 => debug_logging().prop_map(|(on, category)| Call::SetDebugLogging { on, category }),
        5 => experiment(6).prop_map(|(tolerance, start, stop)| Call::EnterInit { tolerance, start, stop }),
        4 => Just(Call::ExitInit),
        1 => Just(Call::Terminate),
        3 => Just(Call::Reset),
        3 => (proptest::collection::vec(vr(), 0..4), proptest::bool::weighted(0.05), delta())
            .prop_map(|(vrs, null, delta)| Call::GetFloat64 { vrs, null, delta }),
        1 => proptest::collection::vec(vr(), 0..3).prop_map(|vrs| Call::GetInt32 { vrs }),
        1 => proptest::collection::vec(vr(), 0..2).prop_map(|vrs| Call::GetBoolean { vrs }),
        1 => proptest::collection::vec(vr(), 0..2).prop_map(|vrs| Call::GetString { vrs }),
        1 => (0..ABSENT_TYPES, proptest::collection::vec(vr(), 0..2))
            .prop_map(|(which, vrs)| Call::GetAbsent { which, vrs }),
        5 => (proptest::collection::vec(set_vr().prop_flat_map(move |v| (Just(v), real_for(info, v))), 0..3), proptest::bool::weighted(0.05), delta())
            .prop_map(|(items, null, delta)| Call::SetFloat64 { items, null, delta }),
        1 => proptest::collection::vec(vr().prop_flat_map(move |v| (Just(v), int_for(info, v))), 0..3)
            .prop_map(|items| Call::SetInt32 { items }),
        1 => proptest::collection::vec(vr(), 0..2).prop_map(|vrs| Call::SetBoolean { vrs }),
        1 => (vr(), prop_oneof![Just(""), Just("paper_case.json"), Just("/nonexistent/x.json")])
            .prop_map(|(vr, s)| Call::SetString { vr, s }),
        1 => (0..ABSENT_TYPES, proptest::collection::vec(vr(), 0..2))
            .prop_map(|(which, vrs)| Call::SetAbsent { which, vrs }),
        2 => (slot.clone(), proptest::bool::weighted(0.05)).prop_map(|(slot, null)| Call::GetState { slot, null }),
        3 => slot.clone().prop_map(|slot| Call::SetState { slot }),
        1 => slot.clone().prop_map(|slot| Call::FreeState { slot }),
        1 => (slot.clone(), proptest::bool::weighted(0.1)).prop_map(|(slot, wrong_size)| Call::Serialize { slot, wrong_size }),
        1 => (slot, proptest::option::weighted(0.3, any::<usize>())).prop_map(|(slot, flip)| Call::Deserialize { slot, flip }),
        1 => (derivative_vr(t), prop_oneof![4 => Just(1), 1 => Just(0), 1 => Just(2)])
            .prop_map(|(vr, order)| Call::GetOutputDerivatives { vr, order }),
        10 => (step_offset(), step_size(), any::<bool>(), proptest::option::weighted(0.03, 0usize..4))
            .prop_map(|(offset, h, no_set_prior, null_out)| Call::DoStep { offset, h, no_set_prior, null_out }),
        1 => (0..UNSUPPORTED.len()).prop_map(|which| Call::Unsupported { which }),
    ]
}

/// The calls that bring an instance from any state to Step Mode with a cheap model:
/// fmi3Reset, the [`Target::cheap`] parameters, fmi3EnterInitializationMode,
/// fmi3ExitInitializationMode.
fn restart(t: &Target) -> Vec<Call> {
    let mut calls = vec![Call::Reset];
    calls.extend(cheap_sets(
        t,
        |vr, x| Call::SetFloat64 {
            items: vec![(vr, x)],
            null: false,
            delta: 0,
        },
        |vr, i| Call::SetInt32 {
            items: vec![(vr, i)],
        },
    ));
    calls.extend([
        Call::EnterInit {
            tolerance: None,
            start: 0.0,
            stop: None,
        },
        Call::ExitInit,
    ]);
    calls
}

/// One random call, or (sometimes) the four of [`restart`]: without them most sequences
/// would spend their calls in the Terminated of their first error.
fn calls(t: &Target) -> impl Strategy<Value = Vec<Call>> {
    prop_oneof![10 => call(t).prop_map(|c| vec![c]), 1 => Just(restart(t))]
}

/// One call of an absent-type getter or setter.
unsafe fn absent(a: &Api3, c: I, get: bool, which: usize, vrs: &[u32]) -> fmi3Status {
    let (p, n) = (vrs.as_ptr(), vrs.len());
    let mut buf = vec![0u64; n.max(1)];
    let mut sizes = vec![0usize; n.max(1)];
    let b = buf.as_mut_ptr();
    unsafe {
        match (get, which) {
            (true, 0) => (a.fmi3GetFloat32)(c, p, n, b.cast(), n),
            (true, 1) => (a.fmi3GetInt8)(c, p, n, b.cast(), n),
            (true, 2) => (a.fmi3GetUInt8)(c, p, n, b.cast(), n),
            (true, 3) => (a.fmi3GetInt16)(c, p, n, b.cast(), n),
            (true, 4) => (a.fmi3GetUInt16)(c, p, n, b.cast(), n),
            (true, 5) => (a.fmi3GetUInt32)(c, p, n, b.cast(), n),
            (true, 6) => (a.fmi3GetInt64)(c, p, n, b.cast(), n),
            (true, 7) => (a.fmi3GetUInt64)(c, p, n, b.cast(), n),
            (true, _) => (a.fmi3GetBinary)(c, p, n, sizes.as_mut_ptr(), b.cast(), n),
            (false, 0) => (a.fmi3SetFloat32)(c, p, n, b.cast(), n),
            (false, 1) => (a.fmi3SetInt8)(c, p, n, b.cast(), n),
            (false, 2) => (a.fmi3SetUInt8)(c, p, n, b.cast(), n),
            (false, 3) => (a.fmi3SetInt16)(c, p, n, b.cast(), n),
            (false, 4) => (a.fmi3SetUInt16)(c, p, n, b.cast(), n),
            (false, 5) => (a.fmi3SetUInt32)(c, p, n, b.cast(), n),
            (false, 6) => (a.fmi3SetInt64)(c, p, n, b.cast(), n),
            (false, 7) => (a.fmi3SetUInt64)(c, p, n, b.cast(), n),
            (false, _) => {
                let bins = [std::ptr::null::<u8>(); 2];
                (a.fmi3SetBinary)(c, p, n, sizes.as_ptr(), bins.as_ptr(), n)
            }
        }
    }
}

/// One call of an unsupported function (its outputs in scratch buffers).
unsafe fn unsupported(t: &Target, a: &Api3, c: I, which: usize) -> fmi3Status {
    let (vr, y) = (t.input(), t.output());
    let (mut b, mut x, mut n, mut q) = ([0u8; 5], 0.0f64, 0usize, 0i32);
    unsafe {
        match UNSUPPORTED[which] {
            "fmi3EnterEventMode" => (a.fmi3EnterEventMode)(c),
            "fmi3EnterStepMode" => (a.fmi3EnterStepMode)(c),
            "fmi3UpdateDiscreteStates" => {
                let p = b.as_mut_ptr();
                (a.fmi3UpdateDiscreteStates)(c, p, p.add(1), p.add(2), p.add(3), p.add(4), &mut x)
            }
            "fmi3EvaluateDiscreteStates" => (a.fmi3EvaluateDiscreteStates)(c),
            "fmi3EnterConfigurationMode" => (a.fmi3EnterConfigurationMode)(c),
            "fmi3ExitConfigurationMode" => (a.fmi3ExitConfigurationMode)(c),
            "fmi3GetClock" => (a.fmi3GetClock)(c, &vr, 1, b.as_mut_ptr()),
            "fmi3SetIntervalDecimal" => (a.fmi3SetIntervalDecimal)(c, &vr, 1, &1.0),
            "fmi3GetDirectionalDerivative" => {
                (a.fmi3GetDirectionalDerivative)(c, &y, 1, &vr, 1, &1.0, 1, &mut x, 1)
            }
            "fmi3GetAdjointDerivative" => {
                (a.fmi3GetAdjointDerivative)(c, &y, 1, &vr, 1, &1.0, 1, &mut x, 1)
            }
            "fmi3GetNumberOfVariableDependencies" => {
                (a.fmi3GetNumberOfVariableDependencies)(c, y, &mut n)
            }
            "fmi3SetTime" => (a.fmi3SetTime)(c, 0.0),
            "fmi3GetContinuousStates" => (a.fmi3GetContinuousStates)(c, &mut x, 1),
            "fmi3ActivateModelPartition" => {
                let _ = &mut q;
                (a.fmi3ActivateModelPartition)(c, vr, 0.0)
            }
            other => unreachable!("{other}"),
        }
    }
}
/// Runs one sequence and checks every status against the oracle.
fn run_sequence(t: &Target, calls: &[Call], stats: &Stats) -> Result<(), TestCaseError> {
    let info = t.info;
    let time = t.independent();
    let f = Fmu3::new(t);
    let a = f.api;
    let mut m = Model::new(Instantiated);
    let mut states: [fmi3FMUState; SLOTS] = [std::ptr::null_mut(); SLOTS];
    let mut slots: Slots<Model> = Slots::default();
    // output bits read at the current communication point (Step Mode, Terminated)
    let mut seen_outputs: HashMap<u32, u64> = HashMap::new();
    // whether logStatusError / logStatusDiscard are on (fmi3SetDebugLogging)
    let mut logging = Logging::default();
    for (k, call) in calls.iter().enumerate() {
        stats.call(m.st as usize);
        let before = m.clone();
        let seen = f.sink.len();
        let logged = |text: &str| f.sink.contains_since(seen, text);
        let ok_here = allowed(call, m.st);
        let ctx = |s: fmi3Status| {
            format!(
                "call {k} {call:?} in {:?} (oracle {before:?}) returned {s:?}; log {}",
                before.st,
                f.sink.dump()
            )
        };
        let (in_force, logged, ctx) = (logging, &logged, &ctx);
        let answer = move |s: fmi3Status| Answer::new(s, in_force, logged, ctx);
        let s: fmi3Status = unsafe {
            match call {
                Call::GetVersion => {
                    let v = CStr::from_ptr((a.fmi3GetVersion)());
                    prop_assert_eq!(v.to_str().unwrap(), "3.0");
                    fmi3OK
                }
                Call::SetDebugLogging { on, category } => {
                    let c = category.map(|c| CString::new(c).unwrap());
                    let p: Vec<fmi3String> = c.iter().map(|c| c.as_ptr()).collect();
                    let ptr = if p.is_empty() {
                        std::ptr::null()
                    } else {
                        p.as_ptr()
                    };
                    let s = (a.fmi3SetDebugLogging)(f.c, (*on).into(), p.len(), ptr);
                    answer(s).expect(logging.set_debug_logging(*on, *category))?;
                    s
                }
                Call::EnterInit {
                    tolerance,
                    start,
                    stop,
                } => {
                    let s = (a.fmi3EnterInitializationMode)(
                        f.c,
                        tolerance.is_some().into(),
                        tolerance.unwrap_or(0.0),
                        *start,
                        stop.is_some().into(),
                        stop.unwrap_or(0.0),
                    );
                    // the experiment comes with fmi3EnterInitializationMode
                    if ok_here && m.experiment(*tolerance, *start, *stop, &answer(s))? {
                        m.st = Init;
                    }
                    s
                }
                Call::ExitInit => {
                    let s = (a.fmi3ExitInitializationMode)(f.c);
                    if ok_here && m.exit_initialization(Step, &answer(s))? {
                        seen_outputs.clear();
                    }
                    s
                }
                Call::Terminate => {
                    let s = (a.fmi3Terminate)(f.c);
                    if ok_here {
                        answer(s).expect(Expect::Ok)?;
                        m.st = Terminated;
                    }
                    s
                }
                Call::Reset => {
                    let s = (a.fmi3Reset)(f.c);
                    answer(s).expect(Expect::Ok)?;
                    m = Model::new(Instantiated);
                    seen_outputs.clear();
                    s
                }
                Call::GetFloat64 { vrs, null, delta } => {
                    let n_values = (vrs.len() as isize + *delta as isize).max(0) as usize;
                    let mut out = vec![f64::NAN; n_values.max(vrs.len())];
                    let p = if *null {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let s = (a.fmi3GetFloat64)(f.c, vrs.as_ptr(), vrs.len(), p, n_values);
                    let args = n_values == vrs.len() && (!*null || vrs.is_empty());
                    m.get_reals(info, vrs, args, &answer(s))?;
                    if s == fmi3OK {
                        for (&v, &x) in vrs.iter().zip(&out) {
                            prop_assert!(x.is_finite(), "non-finite value {out:?}: {}", ctx(s));
                            if Some(v) == time {
                                prop_assert_eq!(x, m.time, "time: {}", ctx(s));
                            }
                            let is_output =
                                info.variable(v).unwrap().causality == Causality::Output;
                            if is_output && matches!(m.st, Step | Terminated) {
                                let old = *seen_outputs.entry(v).or_insert(x.to_bits());
                                prop_assert_eq!(
                                    old,
                                    x.to_bits(),
                                    "output {} changed at one communication point: {}",
                                    v,
                                    ctx(s)
                                );
                            }
                        }
                    }
                    s
                }
                Call::GetInt32 { vrs } => {
                    let mut out = vec![0i32; vrs.len()];
                    let s =
                        (a.fmi3GetInt32)(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), vrs.len());
                    let valid = all_of_type(info, vrs, VarType::Integer);
                    answer(s).expect(Expect::ok_if(valid))?;
                    s
                }
                Call::GetBoolean { vrs } => {
                    let mut out = vec![7u8; vrs.len()];
                    let s = (a.fmi3GetBoolean)(
                        f.c,
                        vrs.as_ptr(),
                        vrs.len(),
                        out.as_mut_ptr(),
                        vrs.len(),
                    );
                    let valid = all_of_type(info, vrs, VarType::Boolean);
                    answer(s).expect(Expect::ok_if(valid))?;
                    if s == fmi3OK {
                        prop_assert!(out.iter().all(|&b| b <= 1), "a C bool is 0 or 1");
                    }
                    s
                }
                Call::GetString { vrs } => {
                    let mut out = vec![std::ptr::null::<c_char>(); vrs.len()];
                    let s = (a.fmi3GetString)(
                        f.c,
                        vrs.as_ptr(),
                        vrs.len(),
                        out.as_mut_ptr(),
                        vrs.len(),
                    );
                    let valid = all_of_type(info, vrs, VarType::String);
                    answer(s).expect(Expect::ok_if(valid))?;
                    if s == fmi3OK {
                        prop_assert!(out.iter().all(|p| !p.is_null()));
                    }
                    s
                }
                Call::GetAbsent { which, vrs } | Call::SetAbsent { which, vrs } => {
                    let get = matches!(call, Call::GetAbsent { .. });
                    let s = absent(a, f.c, get, *which, vrs);
                    if ok_here {
                        // no variable has these types: only an empty request succeeds
                        answer(s).expect(Expect::ok_if(vrs.is_empty()))?;
                    }
                    s
                }
                Call::SetFloat64 { items, null, delta } => {
                    let vrs: Vec<u32> = items.iter().map(|i| i.0).collect();
                    let mut vals: Vec<f64> = items.iter().map(|i| i.1).collect();
                    let n_values = (vrs.len() as isize + *delta as isize).max(0) as usize;
                    vals.resize(n_values.max(vrs.len()), 0.0);
                    let p = if *null {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    };
                    let s = (a.fmi3SetFloat64)(f.c, vrs.as_ptr(), vrs.len(), p, n_values);
                    if ok_here {
                        let args = n_values == vrs.len() && (!*null || items.is_empty());
                        m.set_reals(info, items, args, &answer(s))?;
                    }
                    s
                }
                Call::SetInt32 { items } => {
                    let vrs: Vec<u32> = items.iter().map(|i| i.0).collect();
                    let vals: Vec<i32> = items.iter().map(|i| i.1).collect();
                    let s =
                        (a.fmi3SetInt32)(f.c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len());
                    if ok_here {
                        m.set_integers(info, items, &answer(s))?;
                    }
                    s
                }
                Call::SetBoolean { vrs } => {
                    let vals = vec![fmi3True; vrs.len()];
                    let s =
                        (a.fmi3SetBoolean)(f.c, vrs.as_ptr(), vrs.len(), vals.as_ptr(), vals.len());
                    if ok_here {
                        let valid = booleans_settable(info, vrs, m.phase());
                        answer(s).expect(Expect::ok_if(valid))?;
                    }
                    s
                }
                Call::SetString { vr, s: text } => {
                    let text = CString::new(*text).unwrap();
                    let p = [text.as_ptr()];
                    let s = (a.fmi3SetString)(f.c, vr, 1, p.as_ptr(), 1);
                    if ok_here {
                        m.set_string(info, *vr, &answer(s))?;
                    }
                    s
                }
                Call::GetState { slot, null } => {
                    let p = if *null {
                        std::ptr::null_mut()
                    } else {
                        &mut states[*slot]
                    };
                    let s = (a.fmi3GetFMUState)(f.c, p);
                    if *null {
                        answer(s).expect(Expect::Error)?;
                    } else {
                        slots.get(*slot, &m, &answer(s))?;
                    }
                    s
                }
                Call::SetState { slot } => {
                    let s = (a.fmi3SetFMUState)(f.c, states[*slot]);
                    if let Some(held) = slots.set(*slot, &answer(s))? {
                        m = held;
                        seen_outputs.clear();
                    }
                    s
                }
                Call::FreeState { slot } => {
                    let s = (a.fmi3FreeFMUState)(f.c, &mut states[*slot]);
                    slots.free(*slot, states[*slot].is_null(), &answer(s))?;
                    s
                }
                Call::Serialize { slot, wrong_size } => {
                    let mut n = 0usize;
                    let s = (a.fmi3SerializedFMUStateSize)(f.c, states[*slot], &mut n);
                    if slots.size(*slot, &answer(s))? {
                        let size = if *wrong_size { n + 1 } else { n };
                        let mut buf = vec![0u8; size];
                        let s =
                            (a.fmi3SerializeFMUState)(f.c, states[*slot], buf.as_mut_ptr(), size);
                        slots.serialize(*slot, &buf, !*wrong_size, &answer(s))?;
                        s
                    } else {
                        s
                    }
                }
                Call::Deserialize { slot, flip } => {
                    let b = slots.bytes(*slot, *flip);
                    let (p, n) = match &b {
                        None => (std::ptr::null(), 16),
                        Some(b) => (b.as_ptr(), b.len()),
                    };
                    let s = (a.fmi3DeserializeFMUState)(f.c, p, n, &mut states[*slot]);
                    slots.deserialize(*slot, *flip, &answer(s))?;
                    s
                }
                Call::GetOutputDerivatives { vr, order } => {
                    let mut out = f64::NAN;
                    let s = (a.fmi3GetOutputDerivatives)(f.c, vr, 1, order, &mut out, 1);
                    if ok_here {
                        let valid = output_derivative(t, *vr, *order, m.has_model);
                        answer(s).expect(Expect::ok_if(valid))?;
                    }
                    if s == fmi3OK {
                        prop_assert!(out.is_finite());
                    }
                    s
                }
                Call::DoStep {
                    offset,
                    h,
                    no_set_prior,
                    null_out,
                } => {
                    let t = m.time + offset;
                    let (mut e, mut term, mut early, mut last) = (7u8, 7u8, 7u8, f64::NAN);
                    let pe: *mut u8 = if *null_out == Some(0) {
                        std::ptr::null_mut()
                    } else {
                        &mut e
                    };
                    let pt: *mut u8 = if *null_out == Some(1) {
                        std::ptr::null_mut()
                    } else {
                        &mut term
                    };
                    let pr: *mut u8 = if *null_out == Some(2) {
                        std::ptr::null_mut()
                    } else {
                        &mut early
                    };
                    let pl: *mut f64 = if *null_out == Some(3) {
                        std::ptr::null_mut()
                    } else {
                        &mut last
                    };
                    let s = (a.fmi3DoStep)(f.c, t, *h, (*no_set_prior).into(), pe, pt, pr, pl);
                    if ok_here {
                        // the four output arguments must not be NULL
                        let legal = null_out.is_none() && m.step_legal(t, *h);
                        let stepped = m.step(legal, *h, &answer(s))?;
                        if matches!(stepped, Stepped::Advanced | Stepped::Discarded) {
                            // no event, no termination, no early return; lastSuccessfulTime
                            // is the time after the step, or before a discarded one
                            prop_assert_eq!(
                                (e, term, early),
                                (fmi3False, fmi3False, fmi3False),
                                "{}",
                                ctx(s)
                            );
                            prop_assert_eq!(last, m.time, "{}", ctx(s));
                        }
                        if stepped == Stepped::Advanced {
                            seen_outputs.clear();
                            stats.ok_step();
                        }
                    }
                    s
                }
                Call::Unsupported { which } => {
                    let s = unsupported(t, a, f.c, *which);
                    answer(s).expect(Expect::Error)?;
                    answer(s).error_logged(&format!("{}: ", UNSUPPORTED[*which]))?;
                    s
                }
            }
        };
        prop_assert!(s != fmi3Fatal, "{}", ctx(s));
        if !ok_here {
            let ans = answer(s);
            ans.expect_because(Expect::Error, "not allowed in this state")?;
            if !matches!(call, Call::Unsupported { .. }) {
                ans.error_logged(ILLEGAL_CALL)?;
            }
        }
        // §2.3.1: every fmi3Error enters Terminated; nothing else changes the state here
        if s == fmi3Error {
            m.st = Terminated;
            stats.error();
        }
        prop_assert!(!logged(PANIC), "{}", ctx(s));
    }
    for s in &mut states {
        let st = unsafe { (a.fmi3FreeFMUState)(f.c, s) };
        prop_assert_eq!(st, fmi3OK);
    }
    Ok(())
}

/// Runs property `name` ([`check`]): `default` sequences of 1 to 39 random calls or
/// restarts after `prefix`, from seed `seed`.
fn property(
    t: &Target,
    name: &str,
    seed: u8,
    default: u32,
    prefix: Vec<Call>,
    min_ok_steps: usize,
) {
    let sequences = proptest::collection::vec(calls(t), 1..40);
    check(
        name,
        seed,
        default,
        min_ok_steps,
        STATES,
        sequences,
        |chunks, stats| {
            let mut all = prefix.clone();
            all.extend(chunks.into_iter().flatten());
            run_sequence(t, &all, stats)
        },
    );
}

/// Free sequences (seed 3): the calls in every state, mostly illegal ones; `default`
/// sequences unless `HGR_SEQUENCES` says otherwise. Each starts by setting the
/// [`Target::cheap`] parameters, as FMI 2.0's free sequences do.
pub fn free_sequences(t: &Target, default: u32) {
    let prefix = cheap_sets(
        t,
        |vr, x| Call::SetFloat64 {
            items: vec![(vr, x)],
            null: false,
            delta: 0,
        },
        |vr, i| Call::SetInt32 {
            items: vec![(vr, i)],
        },
    );
    property(t, "fmi3 free sequences", 3, default, prefix, 1);
}

/// Sequences (seed 9) that start in Step Mode with the [`Target::cheap`] parameters, so
/// that stepping, FMU states, errors from Step Mode and recovery are exercised in depth.
pub fn sequences_after_initialization(t: &Target, default: u32) {
    property(t, "fmi3 after initialization", 9, default, restart(t), 100);
}
