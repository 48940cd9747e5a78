//! Random FMI 2.0 call sequences through the C ABI (proptest): every function, in every
//! state, with valid and invalid value references, NULLs, NaN, infinities, negative or huge
//! steps and wrong communication points. Properties: nothing crashes or panics, no status
//! is fmi2Fatal or fmi2Pending, every status agrees with the FMI 2.0 Co-Simulation state
//! table, outputs are always finite, and the time follows the successful steps.
//!
//! The oracle is written from the standard (FMI 2.0.4, §4.2.4, table "state machine of
//! calling sequence from master to slave"), independently of the layer's
//! `fmi2/state_machine.rs`, with the value rules of [`super::oracle`] shared with FMI 3.0:
//! a call in a state where the table has no cross must return fmi2Error and change
//! nothing.

use super::oracle::{LONGEST_STEP, Phase, computed, in_range, of_type, same_time, settable};
use super::seeded_runner;
use crate::instance::fmi2::{Fmu2, initialized};
use crate::target::Target;
use fmi_export::fmi2::types::fmi2Status::*;
use fmi_export::fmi2::types::*;
use fmi_export::variables::{Causality, ModelInfo, Start, VarType};
use proptest::prelude::*;
use std::ffi::{CString, c_char};

/// The Co-Simulation states of the standard. StepInProgress, StepCanceled and Fatal are
/// never entered by a synchronous FMU; Error only after a panic (checked never to happen).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum St {
    Instantiated,
    Init,
    Complete,
    Failed,
    Terminated,
}
use St::*;

/// The phase of the shared value rules.
fn phase(s: St) -> Phase {
    match s {
        Instantiated => Phase::Instantiated,
        Init => Phase::Initialization,
        Complete | Failed => Phase::Stepping,
        Terminated => Phase::Terminated,
    }
}

/// The standard's table, for the states above (a cross = allowed).
fn allowed(call: &Call, s: St) -> bool {
    let any = |xs: &[St]| xs.contains(&s);
    match call {
        Call::SetDebugLogging { .. } | Call::Reset => true,
        Call::SetupExperiment { .. } | Call::EnterInit => any(&[Instantiated]),
        Call::ExitInit => any(&[Init]),
        Call::Terminate => any(&[Complete, Failed]),
        Call::GetReal { .. }
        | Call::GetInteger { .. }
        | Call::GetBoolean { .. }
        | Call::GetString { .. } => any(&[Init, Complete, Failed, Terminated]),
        Call::SetReal { .. }
        | Call::SetInteger { .. }
        | Call::SetBoolean { .. }
        | Call::SetString { .. }
        | Call::SetInputDerivative { .. } => any(&[Instantiated, Init, Complete]),
        Call::GetState { .. }
        | Call::SetState { .. }
        | Call::FreeState { .. }
        | Call::Serialize { .. }
        | Call::Deserialize { .. } => true,
        Call::GetDirectionalDerivative => any(&[Init, Complete, Failed, Terminated]),
        Call::GetOutputDerivative { .. } => any(&[Complete, Failed, Terminated]),
        Call::DoStep { .. } => any(&[Complete]),
        // only in StepInProgress (asynchronous steps)
        Call::CancelStep => false,
        Call::GetStatus { .. } => any(&[Complete, Failed, Terminated]),
    }
}

const SLOTS: usize = 3;

#[derive(Clone, Debug)]
enum Call {
    SetDebugLogging {
        on: bool,
        category: Option<&'static str>,
    },
    SetupExperiment {
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    },
    EnterInit,
    ExitInit,
    Terminate,
    Reset,
    GetReal {
        vrs: Vec<u32>,
        null: bool,
    },
    GetInteger {
        vrs: Vec<u32>,
    },
    GetBoolean {
        vrs: Vec<u32>,
    },
    GetString {
        vrs: Vec<u32>,
    },
    SetReal {
        items: Vec<(u32, f64)>,
        null: bool,
    },
    SetInteger {
        items: Vec<(u32, i32)>,
    },
    SetBoolean {
        vrs: Vec<u32>,
    },
    SetString {
        vr: u32,
        s: &'static str,
    },
    GetState {
        slot: usize,
    },
    SetState {
        slot: usize,
    },
    FreeState {
        slot: usize,
    },
    Serialize {
        slot: usize,
    },
    Deserialize {
        slot: usize,
        flip: Option<usize>,
    },
    GetDirectionalDerivative,
    SetInputDerivative {
        vr: u32,
        order: i32,
        value: f64,
    },
    GetOutputDerivative {
        vr: u32,
        order: i32,
    },
    DoStep {
        offset: f64,
        h: f64,
    },
    CancelStep,
    GetStatus {
        which: u8,
        kind: i32,
    },
}

fn specials() -> impl Strategy<Value = f64> {
    prop_oneof![
        Just(0.0),
        Just(-1.0),
        Just(f64::NAN),
        Just(f64::INFINITY),
        Just(f64::NEG_INFINITY),
        Just(1e300),
        Just(-1e300),
        Just(5e-324),
    ]
}

/// Value references: every variable of the table and some that do not exist.
fn vr(info: &'static ModelInfo) -> impl Strategy<Value = u32> {
    let all: Vec<u32> = info.variables.iter().map(|v| v.vr).collect();
    prop_oneof![
        8 => proptest::sample::select(all),
        1 => prop_oneof![Just(0u32), Just(3), Just(130), Just(215), Just(339), Just(999), Just(u32::MAX)],
    ]
}

/// A Real for `vr`: mostly near its start value, sometimes special.
fn real_for(info: &'static ModelInfo, vr: u32) -> BoxedStrategy<f64> {
    let start = match info.variable(vr).map(|v| v.start) {
        Some(Start::Real(x)) => x,
        _ => 1.0,
    };
    let base = if start == 0.0 { 1.0 } else { start };
    prop_oneof![
        3 => Just(start),
        4 => (0.5f64..1.5).prop_map(move |k| base * k),
        2 => specials(),
    ]
    .boxed()
}

fn int_for(info: &'static ModelInfo, vr: u32) -> BoxedStrategy<i32> {
    let start = match info.variable(vr).map(|v| v.start) {
        Some(Start::Integer(i)) => i,
        _ => 0,
    };
    prop_oneof![
        4 => Just(start),
        2 => -2i32..4,
        1 => prop_oneof![Just(i32::MIN), Just(i32::MAX), Just(1_000_000)],
    ]
    .boxed()
}

/// One random call on the FMU of table `info`.
fn call(info: &'static ModelInfo) -> impl Strategy<Value = Call> {
    let vr = || vr(info);
    let slot = 0..SLOTS;
    let h = prop_oneof![
        6 => prop_oneof![Just(1e-4), Just(2.5e-4), Just(1e-5), Just(1e-3)],
        1 => prop_oneof![Just(0.0), Just(-1e-4), Just(f64::NAN), Just(f64::INFINITY), Just(1e300), Just(-1e300)],
    ];
    let offset = prop_oneof![
        8 => Just(0.0),
        1 => prop_oneof![Just(1e-3), Just(-1e-3), Just(f64::NAN), Just(f64::INFINITY), Just(1e300)],
    ];
    prop_oneof![
        1 => (any::<bool>(), proptest::option::of(prop_oneof![Just("logCalls"), Just("logEvents"), Just("logStatusError"), Just("noSuchCategory")]))
            .prop_map(|(on, category)| Call::SetDebugLogging { on, category }),
        3 => (
            proptest::option::of(prop_oneof![Just(1e-6), Just(0.0), Just(f64::NAN), Just(-1.0)]),
            prop_oneof![4 => Just(0.0), 1 => Just(1.5), 1 => Just(-2.0), 1 => specials()],
            proptest::option::of(prop_oneof![Just(0.01), Just(1.0), Just(-5.0), Just(f64::NAN), Just(f64::INFINITY)]),
        ).prop_map(|(tolerance, start, stop)| Call::SetupExperiment { tolerance, start, stop }),
        4 => Just(Call::EnterInit),
        4 => Just(Call::ExitInit),
        1 => Just(Call::Terminate),
        1 => Just(Call::Reset),
        3 => (proptest::collection::vec(vr(), 0..4), proptest::bool::weighted(0.05))
            .prop_map(|(vrs, null)| Call::GetReal { vrs, null }),
        1 => proptest::collection::vec(vr(), 0..3).prop_map(|vrs| Call::GetInteger { vrs }),
        1 => proptest::collection::vec(vr(), 0..2).prop_map(|vrs| Call::GetBoolean { vrs }),
        1 => proptest::collection::vec(vr(), 0..2).prop_map(|vrs| Call::GetString { vrs }),
        5 => (proptest::collection::vec(vr().prop_flat_map(move |v| (Just(v), real_for(info, v))), 0..3), proptest::bool::weighted(0.05))
            .prop_map(|(items, null)| Call::SetReal { items, null }),
        2 => proptest::collection::vec(vr().prop_flat_map(move |v| (Just(v), int_for(info, v))), 0..3)
            .prop_map(|items| Call::SetInteger { items }),
        1 => proptest::collection::vec(vr(), 0..2).prop_map(|vrs| Call::SetBoolean { vrs }),
        1 => (vr(), prop_oneof![Just(""), Just("paper_case.json"), Just("/nonexistent/x.json"), Just("/dev/null")])
            .prop_map(|(vr, s)| Call::SetString { vr, s }),
        2 => slot.clone().prop_map(|slot| Call::GetState { slot }),
        2 => slot.clone().prop_map(|slot| Call::SetState { slot }),
        1 => slot.clone().prop_map(|slot| Call::FreeState { slot }),
        1 => slot.clone().prop_map(|slot| Call::Serialize { slot }),
        1 => (slot, proptest::option::of(any::<usize>())).prop_map(|(slot, flip)| Call::Deserialize { slot, flip }),
        1 => Just(Call::GetDirectionalDerivative),
        1 => (vr(), prop_oneof![4 => Just(1), 1 => Just(0), 1 => Just(2)], prop_oneof![3 => -100.0f64..100.0, 1 => specials()])
            .prop_map(|(vr, order, value)| Call::SetInputDerivative { vr, order, value }),
        1 => (vr(), prop_oneof![4 => Just(1), 1 => Just(0), 1 => Just(2)])
            .prop_map(|(vr, order)| Call::GetOutputDerivative { vr, order }),
        10 => (offset, h).prop_map(|(offset, h)| Call::DoStep { offset, h }),
        1 => Just(Call::CancelStep),
        1 => (0u8..4, prop_oneof![Just(0), Just(1), Just(2), Just(3), Just(7)])
            .prop_map(|(which, kind)| Call::GetStatus { which, kind }),
    ]
}

/// What the oracle knows about the instance.
#[derive(Clone, Debug)]
struct Model {
    st: St,
    time: f64,
    start: f64,
    stop: Option<f64>,
    /// A parameter was set to a value the physics may refuse (ExitInitializationMode may
    /// then fail), or a model.config was set.
    maybe_bad: bool,
}

impl Model {
    fn new() -> Self {
        Model {
            st: Instantiated,
            time: 0.0,
            start: 0.0,
            stop: None,
            maybe_bad: false,
        }
    }
}

#[derive(Default)]
struct Stats {
    calls: std::cell::Cell<usize>,
    ok_steps: std::cell::Cell<usize>,
}

/// Runs one sequence and checks every status against the oracle.
fn run_sequence(t: &Target, calls: &[Call], stats: &Stats) -> Result<(), TestCaseError> {
    let info = t.info;
    let f = Fmu2::new(t);
    let a = f.api;
    let mut m = Model::new();
    let mut states: [fmi2FMUstate; SLOTS] = [std::ptr::null_mut(); SLOTS];
    // what each slot holds: the oracle's model at the time it was taken
    let mut taken: [Option<Model>; SLOTS] = [None, None, None];
    let mut bytes: [Option<(Vec<u8>, Model)>; SLOTS] = [None, None, None];
    // whether logStatusError / logStatusDiscard are on (on by default; fmi2SetDebugLogging)
    let (mut log_error, mut log_discard) = (true, true);
    for (k, call) in calls.iter().enumerate() {
        stats.calls.set(stats.calls.get() + 1);
        let before = m.clone();
        let seen = f.sink.lines().len();
        // a message of this call containing `text`
        let logged = |text: &str| {
            f.sink.lines()[seen..]
                .iter()
                .any(|(_, _, m)| m.contains(text))
        };
        let ok_here = allowed(call, m.st);
        let ctx = |s: fmi2Status| {
            format!(
                "call {k} {call:?} in {:?} returned {s:?}; log {}",
                before.st,
                f.sink.dump()
            )
        };
        let s: fmi2Status = unsafe {
            match call {
                Call::SetDebugLogging { on, category } => {
                    let c = category.map(|c| CString::new(c).unwrap());
                    let p: Vec<fmi2String> = c.iter().map(|c| c.as_ptr()).collect();
                    let s = (a.fmi2SetDebugLogging)(f.c, (*on).into(), p.len(), p.as_ptr());
                    if ok_here {
                        let want = if *category == Some("noSuchCategory") {
                            fmi2Error
                        } else {
                            fmi2OK
                        };
                        prop_assert_eq!(s, want, "{}", ctx(s));
                        match category {
                            None => (log_error, log_discard) = (*on, *on),
                            Some("logStatusError") => log_error = *on,
                            _ => {}
                        }
                    }
                    s
                }
                Call::SetupExperiment {
                    tolerance,
                    start,
                    stop,
                } => {
                    let s = (a.fmi2SetupExperiment)(
                        f.c,
                        tolerance.is_some().into(),
                        tolerance.unwrap_or(0.0),
                        *start,
                        stop.is_some().into(),
                        stop.unwrap_or(0.0),
                    );
                    if ok_here {
                        let good = start.is_finite()
                            && stop.is_none_or(|t| !t.is_nan() && t >= *start)
                            && tolerance.is_none_or(|t| t.is_finite() && t > 0.0);
                        prop_assert_eq!(s, if good { fmi2OK } else { fmi2Error }, "{}", ctx(s));
                        if good {
                            m.start = *start;
                            m.time = *start;
                            m.stop = *stop;
                            if *start != 0.0 {
                                m.maybe_bad = true; // the model may refuse a start time
                            }
                        }
                    }
                    s
                }
                Call::EnterInit => {
                    let s = (a.fmi2EnterInitializationMode)(f.c);
                    if ok_here {
                        prop_assert_eq!(s, fmi2OK, "{}", ctx(s));
                        m.st = Init;
                    }
                    s
                }
                Call::ExitInit => {
                    let s = (a.fmi2ExitInitializationMode)(f.c);
                    if ok_here {
                        // fmi2Warning: initialized, with validity warnings (the paper's
                        // case has them; the parameters set may remove them).
                        if m.maybe_bad {
                            prop_assert!(initialized(s) || s == fmi2Error, "{}", ctx(s));
                        } else {
                            prop_assert!(initialized(s), "{}", ctx(s));
                        }
                        if initialized(s) {
                            m.st = Complete;
                            m.time = m.start;
                        } else {
                            prop_assert!(!log_error || logged("cannot be built"), "{}", ctx(s));
                        }
                    }
                    s
                }
                Call::Terminate => {
                    let s = (a.fmi2Terminate)(f.c);
                    if ok_here {
                        prop_assert_eq!(s, fmi2OK, "{}", ctx(s));
                        m.st = Terminated;
                    }
                    s
                }
                Call::Reset => {
                    let s = (a.fmi2Reset)(f.c);
                    prop_assert_eq!(s, fmi2OK, "{}", ctx(s));
                    m = Model::new();
                    s
                }
                Call::GetReal { vrs, null } => {
                    let mut out = vec![f64::NAN; vrs.len()];
                    let p = if *null {
                        std::ptr::null_mut()
                    } else {
                        out.as_mut_ptr()
                    };
                    let s = (a.fmi2GetReal)(f.c, vrs.as_ptr(), vrs.len(), p);
                    if ok_here {
                        let valid = vrs.iter().all(|&v| of_type(info, v, VarType::Real))
                            && (!*null || vrs.is_empty());
                        let computed = vrs.iter().any(|&v| computed(info, v));
                        if !valid {
                            prop_assert_eq!(s, fmi2Error, "{}", ctx(s));
                        } else if m.st == Init && computed && m.maybe_bad {
                            prop_assert!(s == fmi2OK || s == fmi2Error, "{}", ctx(s));
                        } else {
                            prop_assert_eq!(s, fmi2OK, "{}", ctx(s));
                        }
                    }
                    if s == fmi2OK {
                        prop_assert!(
                            out.iter().all(|x| x.is_finite()),
                            "non-finite value {out:?}: {}",
                            ctx(s)
                        );
                    }
                    s
                }
                Call::GetInteger { vrs } => {
                    let mut out = vec![0i32; vrs.len()];
                    let s = (a.fmi2GetInteger)(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    if ok_here {
                        let valid = vrs.iter().all(|&v| of_type(info, v, VarType::Integer));
                        prop_assert_eq!(s, if valid { fmi2OK } else { fmi2Error }, "{}", ctx(s));
                    }
                    s
                }
                Call::GetBoolean { vrs } => {
                    let mut out = vec![0i32; vrs.len()];
                    let s = (a.fmi2GetBoolean)(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    if ok_here {
                        let valid = vrs.iter().all(|&v| of_type(info, v, VarType::Boolean));
                        prop_assert_eq!(s, if valid { fmi2OK } else { fmi2Error }, "{}", ctx(s));
                    }
                    s
                }
                Call::GetString { vrs } => {
                    let mut out = vec![std::ptr::null::<c_char>(); vrs.len()];
                    let s = (a.fmi2GetString)(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    if ok_here {
                        let valid = vrs.iter().all(|&v| of_type(info, v, VarType::String));
                        prop_assert_eq!(s, if valid { fmi2OK } else { fmi2Error }, "{}", ctx(s));
                    }
                    if s == fmi2OK {
                        prop_assert!(out.iter().all(|p| !p.is_null()));
                    }
                    s
                }
                Call::SetReal { items, null } => {
                    let vrs: Vec<u32> = items.iter().map(|i| i.0).collect();
                    let vals: Vec<f64> = items.iter().map(|i| i.1).collect();
                    let p = if *null {
                        std::ptr::null()
                    } else {
                        vals.as_ptr()
                    };
                    let s = (a.fmi2SetReal)(f.c, vrs.as_ptr(), vrs.len(), p);
                    if ok_here {
                        let valid = (!*null || items.is_empty())
                            && items.iter().all(|&(v, x)| {
                                of_type(info, v, VarType::Real)
                                    && settable(info, v, phase(m.st))
                                    && x.is_finite()
                                    && in_range(info, v, x)
                            });
                        prop_assert_eq!(s, if valid { fmi2OK } else { fmi2Error }, "{}", ctx(s));
                        // parameters and the inputs' start values are built from
                        if valid && !items.is_empty() && matches!(m.st, Instantiated | Init) {
                            m.maybe_bad = true;
                        }
                    }
                    s
                }
                Call::SetInteger { items } => {
                    let vrs: Vec<u32> = items.iter().map(|i| i.0).collect();
                    let vals: Vec<i32> = items.iter().map(|i| i.1).collect();
                    let s = (a.fmi2SetInteger)(f.c, vrs.as_ptr(), vrs.len(), vals.as_ptr());
                    if ok_here {
                        let valid = items.iter().all(|&(v, x)| {
                            of_type(info, v, VarType::Integer)
                                && settable(info, v, phase(m.st))
                                && in_range(info, v, f64::from(x))
                        });
                        prop_assert_eq!(s, if valid { fmi2OK } else { fmi2Error }, "{}", ctx(s));
                        if valid && !items.is_empty() {
                            m.maybe_bad = true;
                        }
                    }
                    s
                }
                Call::SetBoolean { vrs } => {
                    let vals = vec![1i32; vrs.len()];
                    let s = (a.fmi2SetBoolean)(f.c, vrs.as_ptr(), vrs.len(), vals.as_ptr());
                    if ok_here {
                        let valid = vrs.iter().all(|&v| {
                            of_type(info, v, VarType::Boolean) && settable(info, v, phase(m.st))
                        });
                        prop_assert_eq!(s, if valid { fmi2OK } else { fmi2Error }, "{}", ctx(s));
                    }
                    s
                }
                Call::SetString { vr, s: text } => {
                    let s = f.set_str(*vr, text);
                    if ok_here {
                        let valid =
                            of_type(info, *vr, VarType::String) && settable(info, *vr, phase(m.st));
                        prop_assert_eq!(s, if valid { fmi2OK } else { fmi2Error }, "{}", ctx(s));
                        if valid {
                            m.maybe_bad = true;
                        }
                    }
                    s
                }
                Call::GetState { slot } => {
                    let s = (a.fmi2GetFMUstate)(f.c, &mut states[*slot]);
                    prop_assert_eq!(s, fmi2OK, "{}", ctx(s));
                    taken[*slot] = Some(m.clone());
                    s
                }
                Call::SetState { slot } => {
                    let s = (a.fmi2SetFMUstate)(f.c, states[*slot]);
                    match &taken[*slot] {
                        None => prop_assert_eq!(s, fmi2Error, "{}", ctx(s)),
                        Some(t) => {
                            // fmi2Warning when the model is rebuilt for the state and
                            // reports its validity warnings.
                            prop_assert!(initialized(s), "{}", ctx(s));
                            m = t.clone();
                            // a state taken after a failed step continues as StepComplete
                            if m.st == Failed {
                                m.st = Complete;
                            }
                        }
                    }
                    s
                }
                Call::FreeState { slot } => {
                    let s = (a.fmi2FreeFMUstate)(f.c, &mut states[*slot]);
                    prop_assert_eq!(s, fmi2OK, "{}", ctx(s));
                    prop_assert!(states[*slot].is_null());
                    taken[*slot] = None;
                    s
                }
                Call::Serialize { slot } => {
                    let mut n = 0usize;
                    let s = (a.fmi2SerializedFMUstateSize)(f.c, states[*slot], &mut n);
                    match &taken[*slot] {
                        None => prop_assert_eq!(s, fmi2Error, "{}", ctx(s)),
                        Some(t) => {
                            prop_assert_eq!(s, fmi2OK, "{}", ctx(s));
                            let mut buf = vec![0u8; n];
                            // a wrong size is refused
                            let s2 = (a.fmi2SerializeFMUstate)(
                                f.c,
                                states[*slot],
                                buf.as_mut_ptr() as *mut c_char,
                                n + 1,
                            );
                            prop_assert_eq!(s2, fmi2Error, "{}", ctx(s2));
                            let s2 = (a.fmi2SerializeFMUstate)(
                                f.c,
                                states[*slot],
                                buf.as_mut_ptr() as *mut c_char,
                                n,
                            );
                            prop_assert_eq!(s2, fmi2OK, "{}", ctx(s2));
                            bytes[*slot] = Some((buf, t.clone()));
                        }
                    }
                    s
                }
                Call::Deserialize { slot, flip } => match &bytes[*slot] {
                    None => {
                        let s = (a.fmi2DeSerializeFMUstate)(
                            f.c,
                            std::ptr::null(),
                            16,
                            &mut states[*slot],
                        );
                        prop_assert_eq!(s, fmi2Error, "{}", ctx(s));
                        s
                    }
                    Some((b, t)) => {
                        let mut b = b.clone();
                        if let Some(i) = flip {
                            let i = i % b.len();
                            b[i] ^= 0x01;
                        }
                        let s = (a.fmi2DeSerializeFMUstate)(
                            f.c,
                            b.as_ptr() as *const c_char,
                            b.len(),
                            &mut states[*slot],
                        );
                        if flip.is_some() {
                            prop_assert_eq!(s, fmi2Error, "corrupted bytes accepted: {}", ctx(s));
                        } else {
                            prop_assert_eq!(s, fmi2OK, "{}", ctx(s));
                            taken[*slot] = Some(t.clone());
                        }
                        s
                    }
                },
                Call::GetDirectionalDerivative => {
                    let (vu, vk) = (t.output(), t.input());
                    let (dv, mut out) = (1.0, 0.0);
                    let s = (a.fmi2GetDirectionalDerivative)(f.c, &vu, 1, &vk, 1, &dv, &mut out);
                    prop_assert_eq!(s, fmi2Error, "{}", ctx(s));
                    s
                }
                Call::SetInputDerivative { vr, order, value } => {
                    let s = (a.fmi2SetRealInputDerivatives)(f.c, vr, 1, order, value);
                    if ok_here {
                        let valid = info
                            .variable(*vr)
                            .is_some_and(|v| v.causality == Causality::Input)
                            && *order == 1
                            && value.is_finite();
                        prop_assert_eq!(s, if valid { fmi2OK } else { fmi2Error }, "{}", ctx(s));
                    }
                    s
                }
                Call::GetOutputDerivative { vr, order } => {
                    let mut out = f64::NAN;
                    let s = (a.fmi2GetRealOutputDerivatives)(f.c, vr, 1, order, &mut out);
                    if ok_here {
                        // the derivatives the model provides
                        let valid = (1..=info.max_output_derivative_order).contains(order)
                            && t.derivative_outputs.contains(vr);
                        prop_assert_eq!(s, if valid { fmi2OK } else { fmi2Error }, "{}", ctx(s));
                    }
                    if s == fmi2OK {
                        prop_assert!(out.is_finite());
                    }
                    s
                }
                Call::DoStep { offset, h } => {
                    let t = m.time + offset;
                    let s = (a.fmi2DoStep)(f.c, t, *h, fmi2True);
                    if ok_here {
                        let t1 = m.time + h;
                        let valid = t.is_finite()
                            && same_time(t, m.time)
                            && h.is_finite()
                            && *h > 0.0
                            && !m.stop.is_some_and(|stop| t1 > stop && !same_time(t1, stop))
                            && *h < LONGEST_STEP; // huge steps are refused (internal step limit)
                        if valid {
                            // fmi2Warning: an explicit solver.dt that aliases the mesh.
                            prop_assert!(
                                s == fmi2OK
                                    || s == fmi2Warning
                                    || s == fmi2Discard
                                    || (s == fmi2Error && m.maybe_bad),
                                "{}",
                                ctx(s)
                            );
                            if s == fmi2Error && m.maybe_bad {
                                // a model built from the parameters set may refuse the
                                // step (its internal step limit), saying so
                                prop_assert!(!log_error || logged("is refused"), "{}", ctx(s));
                            } else if s != fmi2Discard {
                                m.time = t1;
                                stats.ok_steps.set(stats.ok_steps.get() + 1);
                            } else {
                                m.st = Failed;
                                prop_assert!(!log_discard || logged("failed at t ="), "{}", ctx(s));
                            }
                        } else {
                            prop_assert_eq!(s, fmi2Error, "{}", ctx(s));
                        }
                    }
                    s
                }
                Call::CancelStep => (a.fmi2CancelStep)(f.c),
                Call::GetStatus { which, kind } => {
                    let s = match which {
                        0 => {
                            let mut v = fmi2OK;
                            (a.fmi2GetStatus)(f.c, *kind, &mut v)
                        }
                        1 => {
                            let mut v = f64::NAN;
                            let s = (a.fmi2GetRealStatus)(f.c, *kind, &mut v);
                            if s == fmi2OK {
                                prop_assert_eq!(*kind, fmi2LastSuccessfulTime);
                                prop_assert_eq!(v, m.time, "{}", ctx(s));
                            }
                            s
                        }
                        2 => {
                            let mut v = 0;
                            (a.fmi2GetIntegerStatus)(f.c, *kind, &mut v)
                        }
                        _ => {
                            let mut v = 0;
                            (a.fmi2GetBooleanStatus)(f.c, *kind, &mut v)
                        }
                    };
                    if ok_here {
                        let want_ok = (*which == 1 && *kind == fmi2LastSuccessfulTime)
                            || (*which == 3 && *kind == fmi2Terminated && m.st == Failed);
                        if want_ok {
                            prop_assert_eq!(s, fmi2OK, "{}", ctx(s));
                        } else {
                            prop_assert!(s == fmi2Discard || s == fmi2Error, "{}", ctx(s));
                        }
                    }
                    s
                }
            }
        };
        prop_assert!(!matches!(s, fmi2Fatal | fmi2Pending), "{}", ctx(s));
        if !ok_here {
            prop_assert_eq!(s, fmi2Error, "not allowed by the state table: {}", ctx(s));
            prop_assert!(!log_error || logged("illegal call sequence"), "{}", ctx(s));
            prop_assert_eq!(m.st, before.st);
        }
        prop_assert!(!logged("panic"), "{}", ctx(s));
    }
    for s in &mut states {
        let st = unsafe { (a.fmi2FreeFMUstate)(f.c, s) };
        prop_assert_eq!(st, fmi2OK);
    }
    Ok(())
}

fn check(t: &Target, name: &str, seed: u8, default: u32, prefix: Vec<Call>, min_ok_steps: usize) {
    let mut runner = seeded_runner(seed, default);
    let stats = Stats::default();
    let started = std::time::Instant::now();
    let result = runner.run(&proptest::collection::vec(call(t.info), 1..40), |calls| {
        let mut all = prefix.clone();
        all.extend(calls);
        run_sequence(t, &all, &stats)
    });
    eprintln!(
        "{name}: {} sequences, {} calls, {} successful steps in {:.1} s",
        super::sequence_count(default),
        stats.calls.get(),
        stats.ok_steps.get(),
        started.elapsed().as_secs_f64()
    );
    if let Err(e) = result {
        panic!("{e}");
    }
    assert!(
        stats.ok_steps.get() >= min_ok_steps,
        "{name}: only {} successful steps",
        stats.ok_steps.get()
    );
}

/// Free sequences (seed 1): the calls in every state, mostly illegal ones; `default`
/// sequences unless `HGR_SEQUENCES` says otherwise.
pub fn free_sequences(t: &Target, default: u32) {
    check(t, "free sequences", 1, default, Vec::new(), 1);
}

/// Sequences (seed 7) that start by setting the [`Target::cheap`] parameters and
/// initializing, so that stepping, FMU states and failures are exercised in depth.
pub fn sequences_after_initialization(t: &Target, default: u32) {
    let mut prefix: Vec<Call> = t
        .cheap
        .iter()
        .map(|&(vr, x)| match x {
            Start::Real(x) => Call::SetReal {
                items: vec![(vr, x)],
                null: false,
            },
            Start::Integer(i) => Call::SetInteger {
                items: vec![(vr, i)],
            },
            other => panic!("cheap parameter {vr} = {other:?}: Real or Integer only"),
        })
        .collect();
    prefix.extend([Call::EnterInit, Call::ExitInit]);
    check(t, "after initialization", 7, default, prefix, 100);
}
