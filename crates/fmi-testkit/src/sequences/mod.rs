//! Random FMI call sequences through the C ABI (proptest) against oracles written from the
//! standards, generic over the FMU: [`fmi2`] (FMI 2.0.4 §4.2.4) and [`fmi3`] (FMI 3.0.2
//! §2.3, §4.2). Each ABI's file holds its calls, its state table and what its standard
//! says differently; what the two standards say alike is written once, in the shared
//! modules: the value rules ([`oracle`]), the oracle's model of an instance ([`model`]),
//! the FMU-state slots ([`slots`]), the logging settings and messages ([`logging`]), the
//! check of a call's answer ([`answer`]), the generators both draw ([`strategies`]), and
//! the runner of a property ([`check`]). Every run draws the same sequences (fixed seeds);
//! `HGR_SEQUENCES` sets the number per property. [`sequence_tests!`](crate::sequence_tests)
//! makes the `#[test]`s of an FMU's test binary.

pub mod answer;
pub mod fmi2;
pub mod fmi3;
pub mod logging;
pub mod model;
pub mod oracle;
pub mod slots;
pub mod strategies;

use proptest::strategy::Strategy;
use proptest::test_runner::TestCaseError;
use std::cell::Cell;

/// The number of random call sequences per property: `HGR_SEQUENCES` when set, else
/// `default`.
pub fn sequence_count(default: u32) -> u32 {
    std::env::var("HGR_SEQUENCES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}

/// A proptest runner of [`sequence_count`]`(default)` cases from a fixed seed (every run
/// draws the same sequences), without failure persistence files.
pub fn seeded_runner(seed: u8, default: u32) -> proptest::test_runner::TestRunner {
    use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
    let config = Config {
        cases: sequence_count(default),
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(
        config,
        TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]),
    )
}

/// What the sequences of one property did, for its summary line and its floor of
/// successful steps.
pub struct Stats {
    calls: Cell<usize>,
    ok_steps: Cell<usize>,
    errors: Cell<usize>,
    /// The ABI's state names, and the calls made in each.
    states: &'static [&'static str],
    in_state: Vec<Cell<usize>>,
}

impl Stats {
    /// No calls yet, in an ABI whose states are `states` (in the order of its state
    /// enum).
    pub fn new(states: &'static [&'static str]) -> Self {
        Stats {
            calls: Cell::new(0),
            ok_steps: Cell::new(0),
            errors: Cell::new(0),
            states,
            in_state: states.iter().map(|_| Cell::new(0)).collect(),
        }
    }

    /// A call made in the state of index `state`.
    pub fn call(&self, state: usize) {
        bump(&self.calls);
        bump(&self.in_state[state]);
    }

    /// A call that returned Error.
    pub fn error(&self) {
        bump(&self.errors);
    }

    /// A successful step.
    pub fn ok_step(&self) {
        bump(&self.ok_steps);
    }
}

fn bump(c: &Cell<usize>) {
    c.set(c.get() + 1);
}

/// Runs property `name`: [`sequence_count`]`(default)` sequences drawn by `sequences` from
/// seed `seed` ([`seeded_runner`]), each run by `run` on a fresh instance of an ABI whose
/// states are `states` ([`Stats::new`]); prints what they did; panics with the smallest
/// failing sequence, or when they made fewer than `min_ok_steps` successful steps (a
/// property that never steps checks little).
pub fn check<S: Strategy>(
    name: &str,
    seed: u8,
    default: u32,
    min_ok_steps: usize,
    states: &'static [&'static str],
    sequences: S,
    run: impl Fn(S::Value, &Stats) -> Result<(), TestCaseError>,
) {
    let stats = Stats::new(states);
    let mut runner = seeded_runner(seed, default);
    let started = std::time::Instant::now();
    let result = runner.run(&sequences, |calls| run(calls, &stats));
    let in_state: Vec<usize> = stats.in_state.iter().map(Cell::get).collect();
    eprintln!(
        "{name}: {} sequences, {} calls ({} Error; in {}: {:?}), {} successful steps in \
         {:.1} s",
        sequence_count(default),
        stats.calls.get(),
        stats.errors.get(),
        stats.states.join(", "),
        in_state,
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

/// `sequence_tests!(fmi2, target, n)` / `sequence_tests!(fmi3, target, n)`: a module
/// `sequences_fmi2` / `sequences_fmi3` with the two properties of
/// [`sequences::fmi2`](crate::sequences::fmi2) / [`sequences::fmi3`](crate::sequences::fmi3)
/// (free sequences; sequences after initialization), `n` sequences each unless
/// `HGR_SEQUENCES` says otherwise; `target` is a path (from the crate root) to a
/// `fn() -> fmi_testkit::Target`.
#[macro_export]
macro_rules! sequence_tests {
    (fmi2, $target:path, $n:expr) => {
        /// The test kit's random FMI 2.0 call sequences against this FMU.
        mod sequences_fmi2 {
            /// Free sequences: the calls in every state, mostly illegal ones.
            #[test]
            fn random_call_sequences_agree_with_the_state_table() {
                $crate::sequences::fmi2::free_sequences(&$target(), $n);
            }
            /// Sequences that start by initializing a cheap model: stepping, FMU states
            /// and failures in depth.
            #[test]
            fn random_calls_after_initialization_agree_with_the_state_table() {
                $crate::sequences::fmi2::sequences_after_initialization(&$target(), $n);
            }
        }
    };
    (fmi3, $target:path, $n:expr) => {
        /// The test kit's random FMI 3.0 call sequences against this FMU.
        mod sequences_fmi3 {
            /// Free sequences: the calls in every state, mostly illegal ones.
            #[test]
            fn random_fmi3_call_sequences_agree_with_the_standard() {
                $crate::sequences::fmi3::free_sequences(&$target(), $n);
            }
            /// Sequences that start in Step Mode with a cheap model: stepping, FMU states,
            /// errors from Step Mode and recovery in depth.
            #[test]
            fn random_fmi3_calls_after_initialization_agree_with_the_standard() {
                $crate::sequences::fmi3::sequences_after_initialization(&$target(), $n);
            }
        }
    };
}
