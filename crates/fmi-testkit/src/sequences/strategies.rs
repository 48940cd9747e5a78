//! The generators both call-sequence suites draw alike, each in its place in the ABI's own
//! `call` strategy: special Reals, values near a variable's start value, step sizes and
//! offsets from the communication point, the arguments of SetDebugLogging and of the
//! experiment, and the sets of the cheap parameters a sequence may start with. Changing one
//! changes the sequences of both ABIs.

use super::logging::UNKNOWN_CATEGORY;
use crate::target::Target;
use fmi_export::variables::{ModelInfo, Start};
use proptest::prelude::*;

/// Reals that setters and steps must survive: zero, −1, NaN, ±∞, ±1e300, the smallest
/// subnormal.
pub fn specials() -> impl Strategy<Value = f64> {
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

/// A Real for `vr`: mostly near its start value, sometimes special.
pub fn real_for(info: &'static ModelInfo, vr: u32) -> BoxedStrategy<f64> {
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

/// An Integer for `vr`: mostly its start value or small, sometimes extreme.
pub fn int_for(info: &'static ModelInfo, vr: u32) -> BoxedStrategy<i32> {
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

/// A communication step size: mostly a small legal one, sometimes zero, negative, NaN,
/// infinite or huge.
pub fn step_size() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => prop_oneof![Just(1e-4), Just(2.5e-4), Just(1e-5), Just(1e-3)],
        1 => prop_oneof![Just(0.0), Just(-1e-4), Just(f64::NAN), Just(f64::INFINITY), Just(1e300), Just(-1e300)],
    ]
}

/// The offset of a step's communication point from the current one: mostly none,
/// sometimes ahead, behind, NaN, infinite or huge.
pub fn step_offset() -> impl Strategy<Value = f64> {
    prop_oneof![
        8 => Just(0.0),
        1 => prop_oneof![Just(1e-3), Just(-1e-3), Just(f64::NAN), Just(f64::INFINITY), Just(1e300)],
    ]
}

/// The arguments of SetDebugLogging: loggingOn, and no category or one (declared ones and
/// [`UNKNOWN_CATEGORY`]).
pub fn debug_logging() -> impl Strategy<Value = (bool, Option<&'static str>)> {
    (
        any::<bool>(),
        proptest::option::of(prop_oneof![
            Just("logCalls"),
            Just("logEvents"),
            Just("logStatusError"),
            Just(UNKNOWN_CATEGORY)
        ]),
    )
}

/// The arguments of an experiment (tolerance, startTime, stopTime), legal and not; the
/// start time 0 with weight `zero_start` against 3 for the others.
pub fn experiment(zero_start: u32) -> impl Strategy<Value = (Option<f64>, f64, Option<f64>)> {
    (
        proptest::option::of(prop_oneof![
            Just(1e-6),
            Just(0.0),
            Just(f64::NAN),
            Just(-1.0)
        ]),
        prop_oneof![zero_start => Just(0.0), 1 => Just(1.5), 1 => Just(-2.0), 1 => specials()],
        proptest::option::of(prop_oneof![
            Just(0.01),
            Just(1.0),
            Just(-5.0),
            Just(f64::NAN),
            Just(f64::INFINITY)
        ]),
    )
}

/// One set for each of `t`'s [`Target::cheap`] parameters, in order, as an ABI's calls:
/// `real(vr, x)` for a Real, `int(vr, i)` for an Integer.
pub fn cheap_sets<C>(
    t: &Target,
    real: impl Fn(u32, f64) -> C,
    int: impl Fn(u32, i32) -> C,
) -> Vec<C> {
    t.cheap
        .iter()
        .map(|&(vr, x)| match x {
            Start::Real(x) => real(vr, x),
            Start::Integer(i) => int(vr, i),
            other => panic!("cheap parameter {vr} = {other:?}: Real or Integer only"),
        })
        .collect()
}
