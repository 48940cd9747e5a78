//! Random FMI call sequences through the C ABI (proptest) against oracles written from the
//! standards, generic over the FMU: [`fmi2`] (FMI 2.0.4 §4.2.4) and [`fmi3`] (FMI 3.0.2
//! §2.3, §4.2), sharing [`oracle`]. Every run draws the same sequences (fixed seeds);
//! `HGR_SEQUENCES` sets the number per property. [`sequence_tests!`](crate::sequence_tests)
//! makes the `#[test]`s of an FMU's test binary.

pub mod fmi2;
pub mod fmi3;
pub mod oracle;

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
