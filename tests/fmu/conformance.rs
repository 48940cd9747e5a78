//! The test kit's generic ABI conformance checks (`fmi_testkit::conformance`), one
//! `#[test]` each, against the rotor's library (`crate::support::target`): FMI 2.0
//! (`conformance_fmi2`) and FMI 3.0 (`conformance_fmi3`).

fmi_testkit::conformance_tests!(fmi2, crate::support::target);
fmi_testkit::conformance_tests!(fmi3, crate::support::target);
