//! Random FMI 2.0 call sequences through the C ABI (proptest): every function, in every
//! state, with valid and invalid value references, NULLs, NaN, infinities, negative or huge
//! steps and wrong communication points. Properties: nothing crashes or panics, no status
//! is fmi2Fatal or fmi2Pending, every status agrees with the FMI 2.0 Co-Simulation state
//! table, outputs are always finite, and the time follows the successful steps.
//!
//! The oracle is written from the standard (FMI 2.0.4, §4.2.4, table "state machine of
//! calling sequence from master to slave"), independently of the layer's
//! `fmi2/state_machine.rs`: this file holds the table, the calls and what FMI 2.0 says on
//! its own (a call in a state where the table has no cross must return fmi2Error and change
//! nothing; a discarded step enters stepFailed; the status queries; the input and output
//! derivatives), with the rules it shares with FMI 3.0 in [`super::oracle`] (values),
//! [`super::model`] (experiment, initialization, setters, steps and time),
//! [`super::slots`] (FMU states) and [`super::logging`].

use super::answer::{Answer, Expect, Status};
use super::logging::{ILLEGAL_CALL, Logging, PANIC};
use super::model::{self, Stepped};
use super::oracle::{Phase, all_of_type, booleans_settable, output_derivative};
use super::slots::{SLOTS, Slots};
use super::strategies::{
    cheap_sets, debug_logging, experiment, int_for, real_for, specials, step_offset, step_size,
};
use super::{Stats, check};
use crate::instance::fmi2::Fmu2;
use crate::target::Target;
use fmi_export::fmi2::types::fmi2Status::*;
use fmi_export::fmi2::types::*;
use fmi_export::variables::{Causality, ModelInfo, VarType};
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

/// The names of the states, in the order of [`St`], for the summary.
const STATES: &[&str] = &[
    "Instantiated",
    "Initialization Mode",
    "stepComplete",
    "stepFailed",
    "Terminated",
];

/// The phase of the shared value rules.
impl From<St> for Phase {
    fn from(s: St) -> Phase {
        match s {
            Instantiated => Phase::Instantiated,
            Init => Phase::Initialization,
            Complete | Failed => Phase::Stepping,
            Terminated => Phase::Terminated,
        }
    }
}

impl From<fmi2Status> for Status {
    fn from(s: fmi2Status) -> Status {
        match s {
            fmi2OK => Status::Ok,
            fmi2Warning => Status::Warning,
            fmi2Discard => Status::Discard,
            fmi2Error => Status::Error,
            fmi2Fatal | fmi2Pending => Status::Unadmitted,
        }
    }
}

/// What the oracle knows about the instance, in the states of [`St`].
type Model = model::Model<St>;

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

/// Value references: every variable of the table and some that do not exist.
fn vr(info: &'static ModelInfo) -> impl Strategy<Value = u32> {
    let all: Vec<u32> = info.variables.iter().map(|v| v.vr).collect();
    prop_oneof![
        8 => proptest::sample::select(all),
        1 => prop_oneof![Just(0u32), Just(3), Just(130), Just(215), Just(339), Just(999), Just(u32::MAX)],
    ]
}

/// One random call on the FMU of table `info`.
fn call(info: &'static ModelInfo) -> impl Strategy<Value = Call> {
    let vr = || vr(info);
    let slot = 0..SLOTS;
    prop_oneof![
        1 => debug_logging().prop_map(|(on, category)| Call::SetDebugLogging { on, category }),
        3 => experiment(4).prop_map(|(tolerance, start, stop)| Call::SetupExperiment { tolerance, start, stop }),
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
        10 => (step_offset(), step_size()).prop_map(|(offset, h)| Call::DoStep { offset, h }),
        1 => Just(Call::CancelStep),
        1 => (0u8..4, prop_oneof![Just(0), Just(1), Just(2), Just(3), Just(7)])
            .prop_map(|(which, kind)| Call::GetStatus { which, kind }),
    ]
}
/// Runs one sequence and checks every status against the oracle.
fn run_sequence(t: &Target, calls: &[Call], stats: &Stats) -> Result<(), TestCaseError> {
    let info = t.info;
    let f = Fmu2::new(t);
    let a = f.api;
    let mut m = Model::new(Instantiated);
    let mut states: [fmi2FMUstate; SLOTS] = [std::ptr::null_mut(); SLOTS];
    let mut slots: Slots<Model> = Slots::default();
    // whether logStatusError / logStatusDiscard are on (fmi2SetDebugLogging)
    let mut logging = Logging::default();
    for (k, call) in calls.iter().enumerate() {
        stats.call(m.st as usize);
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
        let (in_force, logged, ctx) = (logging, &logged, &ctx);
        let answer = move |s: fmi2Status| Answer::new(s, in_force, logged, ctx);
        let s: fmi2Status = unsafe {
            match call {
                Call::SetDebugLogging { on, category } => {
                    let c = category.map(|c| CString::new(c).unwrap());
                    let p: Vec<fmi2String> = c.iter().map(|c| c.as_ptr()).collect();
                    let s = (a.fmi2SetDebugLogging)(f.c, (*on).into(), p.len(), p.as_ptr());
                    if ok_here {
                        answer(s).expect(logging.set_debug_logging(*on, *category))?;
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
                        m.experiment(*tolerance, *start, *stop, &answer(s))?;
                    }
                    s
                }
                Call::EnterInit => {
                    let s = (a.fmi2EnterInitializationMode)(f.c);
                    if ok_here {
                        answer(s).expect(Expect::Ok)?;
                        m.st = Init;
                    }
                    s
                }
                Call::ExitInit => {
                    let s = (a.fmi2ExitInitializationMode)(f.c);
                    if ok_here {
                        m.exit_initialization(Complete, &answer(s))?;
                    }
                    s
                }
                Call::Terminate => {
                    let s = (a.fmi2Terminate)(f.c);
                    if ok_here {
                        answer(s).expect(Expect::Ok)?;
                        m.st = Terminated;
                    }
                    s
                }
                Call::Reset => {
                    let s = (a.fmi2Reset)(f.c);
                    answer(s).expect(Expect::Ok)?;
                    m = Model::new(Instantiated);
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
                        m.get_reals(info, vrs, !*null || vrs.is_empty(), &answer(s))?;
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
                        let valid = all_of_type(info, vrs, VarType::Integer);
                        answer(s).expect(Expect::ok_if(valid))?;
                    }
                    s
                }
                Call::GetBoolean { vrs } => {
                    let mut out = vec![0i32; vrs.len()];
                    let s = (a.fmi2GetBoolean)(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    if ok_here {
                        let valid = all_of_type(info, vrs, VarType::Boolean);
                        answer(s).expect(Expect::ok_if(valid))?;
                    }
                    s
                }
                Call::GetString { vrs } => {
                    let mut out = vec![std::ptr::null::<c_char>(); vrs.len()];
                    let s = (a.fmi2GetString)(f.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr());
                    if ok_here {
                        let valid = all_of_type(info, vrs, VarType::String);
                        answer(s).expect(Expect::ok_if(valid))?;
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
                        m.set_reals(info, items, !*null || items.is_empty(), &answer(s))?;
                    }
                    s
                }
                Call::SetInteger { items } => {
                    let vrs: Vec<u32> = items.iter().map(|i| i.0).collect();
                    let vals: Vec<i32> = items.iter().map(|i| i.1).collect();
                    let s = (a.fmi2SetInteger)(f.c, vrs.as_ptr(), vrs.len(), vals.as_ptr());
                    if ok_here {
                        m.set_integers(info, items, &answer(s))?;
                    }
                    s
                }
                Call::SetBoolean { vrs } => {
                    let vals = vec![1i32; vrs.len()];
                    let s = (a.fmi2SetBoolean)(f.c, vrs.as_ptr(), vrs.len(), vals.as_ptr());
                    if ok_here {
                        let valid = booleans_settable(info, vrs, m.phase());
                        answer(s).expect(Expect::ok_if(valid))?;
                    }
                    s
                }
                Call::SetString { vr, s: text } => {
                    let s = f.set_str(*vr, text);
                    if ok_here {
                        m.set_string(info, *vr, &answer(s))?;
                    }
                    s
                }
                Call::GetState { slot } => {
                    let s = (a.fmi2GetFMUstate)(f.c, &mut states[*slot]);
                    slots.get(*slot, &m, &answer(s))?;
                    s
                }
                Call::SetState { slot } => {
                    let s = (a.fmi2SetFMUstate)(f.c, states[*slot]);
                    if let Some(held) = slots.set(*slot, &answer(s))? {
                        m = held;
                        // a state taken after a failed step continues as StepComplete
                        if m.st == Failed {
                            m.st = Complete;
                        }
                    }
                    s
                }
                Call::FreeState { slot } => {
                    let s = (a.fmi2FreeFMUstate)(f.c, &mut states[*slot]);
                    slots.free(*slot, states[*slot].is_null(), &answer(s))?;
                    s
                }
                Call::Serialize { slot } => {
                    let mut n = 0usize;
                    let s = (a.fmi2SerializedFMUstateSize)(f.c, states[*slot], &mut n);
                    if slots.size(*slot, &answer(s))? {
                        let mut buf = vec![0u8; n];
                        let serialize = |buf: &mut [u8], size| {
                            (a.fmi2SerializeFMUstate)(
                                f.c,
                                states[*slot],
                                buf.as_mut_ptr().cast(),
                                size,
                            )
                        };
                        // a wrong size is refused
                        let s2 = serialize(&mut buf, n + 1);
                        slots.serialize(*slot, &buf, false, &answer(s2))?;
                        let s2 = serialize(&mut buf, n);
                        slots.serialize(*slot, &buf, true, &answer(s2))?;
                    }
                    s
                }
                Call::Deserialize { slot, flip } => {
                    let b = slots.bytes(*slot, *flip);
                    let (p, n) = match &b {
                        None => (std::ptr::null(), 16),
                        Some(b) => (b.as_ptr() as *const c_char, b.len()),
                    };
                    let s = (a.fmi2DeSerializeFMUstate)(f.c, p, n, &mut states[*slot]);
                    slots.deserialize(*slot, *flip, &answer(s))?;
                    s
                }
                Call::GetDirectionalDerivative => {
                    let (vu, vk) = (t.output(), t.input());
                    let (dv, mut out) = (1.0, 0.0);
                    let s = (a.fmi2GetDirectionalDerivative)(f.c, &vu, 1, &vk, 1, &dv, &mut out);
                    answer(s).expect(Expect::Error)?;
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
                        answer(s).expect(Expect::ok_if(valid))?;
                    }
                    s
                }
                Call::GetOutputDerivative { vr, order } => {
                    let mut out = f64::NAN;
                    let s = (a.fmi2GetRealOutputDerivatives)(f.c, vr, 1, order, &mut out);
                    if ok_here {
                        let valid = output_derivative(t, *vr, *order, m.has_model);
                        answer(s).expect(Expect::ok_if(valid))?;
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
                        match m.step(m.step_legal(t, *h), *h, &answer(s))? {
                            Stepped::Advanced => stats.ok_step(),
                            Stepped::Discarded => m.st = Failed,
                            Stepped::Refused | Stepped::Illegal => {}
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
            let ans = answer(s);
            ans.expect_because(Expect::Error, "not allowed by the state table")?;
            ans.error_logged(ILLEGAL_CALL)?;
            prop_assert_eq!(m.st, before.st);
        }
        if s == fmi2Error {
            stats.error();
        }
        prop_assert!(!logged(PANIC), "{}", ctx(s));
    }
    for s in &mut states {
        let st = unsafe { (a.fmi2FreeFMUstate)(f.c, s) };
        prop_assert_eq!(st, fmi2OK);
    }
    Ok(())
}

/// Runs property `name` ([`check`]): `default` sequences of 1 to 39 random calls after
/// `prefix`, from seed `seed`.
fn property(
    t: &Target,
    name: &str,
    seed: u8,
    default: u32,
    prefix: Vec<Call>,
    min_ok_steps: usize,
) {
    let sequences = proptest::collection::vec(call(t.info), 1..40);
    check(
        name,
        seed,
        default,
        min_ok_steps,
        STATES,
        sequences,
        |calls, stats| {
            let mut all = prefix.clone();
            all.extend(calls);
            run_sequence(t, &all, stats)
        },
    );
}

/// Free sequences (seed 1): the calls in every state, mostly illegal ones; `default`
/// sequences unless `HGR_SEQUENCES` says otherwise. Each starts by setting the
/// [`Target::cheap`] parameters: the state table does not depend on the model's size, and
/// building the model is most of a sequence's cost (a random Reset returns to the start
/// values, so larger models are built too).
pub fn free_sequences(t: &Target, default: u32) {
    let prefix = cheap_sets(
        t,
        |vr, x| Call::SetReal {
            items: vec![(vr, x)],
            null: false,
        },
        |vr, i| Call::SetInteger {
            items: vec![(vr, i)],
        },
    );
    property(t, "free sequences", 1, default, prefix, 1);
}

/// Sequences (seed 7) that start by setting the [`Target::cheap`] parameters and
/// initializing, so that stepping, FMU states and failures are exercised in depth.
pub fn sequences_after_initialization(t: &Target, default: u32) {
    let mut prefix = cheap_sets(
        t,
        |vr, x| Call::SetReal {
            items: vec![(vr, x)],
            null: false,
        },
        |vr, i| Call::SetInteger {
            items: vec![(vr, i)],
        },
    );
    prefix.extend([Call::EnterInit, Call::ExitInit]);
    property(t, "after initialization", 7, default, prefix, 100);
}
