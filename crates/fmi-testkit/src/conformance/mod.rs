//! The ABI conformance suites, generic over the FMU: [`fmi2`] and [`fmi3`] hold one
//! function per check, each taking the [`Target`] and citing the section
//! of the standard it follows; [`conformance_tests!`](crate::conformance_tests) makes one
//! `#[test]` of each in an FMU's test binary.

pub mod fmi2;
pub mod fmi3;

use crate::target::Target;
use std::path::PathBuf;

/// A copy of `target`'s library in the temporary directory, under a name of its own (so
/// that unloading it really unloads it: the loader shares a library loaded twice by one
/// path).
pub fn library_copy(target: &Target, tag: &str) -> PathBuf {
    let stem = target
        .library
        .strip_suffix(std::env::consts::DLL_SUFFIX)
        .unwrap_or(&target.library);
    let name = format!(
        "{stem}_unload_{tag}_{}{}",
        std::process::id(),
        std::env::consts::DLL_SUFFIX
    );
    let copy = std::env::temp_dir().join(name);
    std::fs::copy(crate::library_path(&target.library), &copy)
        .unwrap_or_else(|e| panic!("copy to {}: {e}", copy.display()));
    copy
}

/// `conformance_tests!(fmi2, target)` / `conformance_tests!(fmi3, target)`: a module
/// `conformance_fmi2` / `conformance_fmi3` with one `#[test]` per check of
/// [`conformance::fmi2`](crate::conformance::fmi2) / [`conformance::fmi3`](crate::conformance::fmi3),
/// each calling the check with `target()` (a path to a `fn() -> fmi_testkit::Target`).
#[macro_export]
macro_rules! conformance_tests {
    (fmi2, $target:path) => {
        $crate::conformance_tests!(@module conformance_fmi2, fmi2, $target;
            version_and_types_platform,
            lifecycle,
            reset_restores_the_start_values,
            debug_logging_categories,
            values_of_each_type,
            values_outside_min_max_are_refused,
            unsupported_functions_and_status_queries,
            input_and_output_derivatives,
            illegal_call_sequences,
            null_arguments,
            unknown_value_references_and_wrong_types,
            non_finite_and_forbidden_sets_leave_the_instance_unchanged,
            communication_point_and_step_size_checks,
            stop_time_is_enforced,
            state_round_trips_continue_bit_identically,
            state_of_an_instantiated_fmu_round_trips,
            corrupted_truncated_and_foreign_states_are_refused,
            many_instances_are_independent,
            threads_are_bit_identical_to_sequential_runs,
            instantiate_refusals,
            resource_locations,
            loading_and_unloading_the_library_repeatedly,
            leak_cycles,
        );
    };
    (fmi3, $target:path) => {
        $crate::conformance_tests!(@module conformance_fmi3, fmi3, $target;
            version_and_every_symbol_of_the_header,
            fmi3_and_fmi2_runs_are_bit_identical,
            a_serialized_state_continues_bit_identically_in_a_fresh_instance,
            states_cross_between_the_fmi2_and_the_fmi3_interface,
            refused_instantiations_return_null_with_a_log_line,
            a_null_log_message_is_accepted,
            an_error_leaves_the_instance_terminated_until_reset,
            a_saved_state_recovers_from_an_error,
            bad_value_requests_are_refused,
            bad_do_step_arguments_are_refused,
            unsupported_functions_refuse_naming_themselves,
            a_null_instance_is_refused,
            logging_off_logs_only_status_messages,
            output_derivatives,
            a_state_taken_in_terminated_before_initialization_is_settable,
            loading_and_unloading_the_library_repeatedly,
        );
    };
    (@module $module:ident, $abi:ident, $target:path; $($check:ident),* $(,)?) => {
        /// The test kit's generic conformance checks of this ABI against this FMU.
        mod $module {
            $(
                #[test]
                fn $check() {
                    $crate::conformance::$abi::$check(&$target());
                }
            )*
        }
    };
}
