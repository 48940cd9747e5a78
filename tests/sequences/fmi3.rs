//! Random FMI 3.0 call sequences against the rotor: the test kit's generic property
//! (`fmi_testkit::sequences::fmi3`, an oracle written from FMI 3.0.2 §2.3 and §4.2) with
//! the rotor's target (`crate::support::target`), 4,000 sequences per property unless
//! `HGR_SEQUENCES` says otherwise (seeds 3 and 9).

fmi_testkit::sequence_tests!(fmi3, crate::support::target, 4_000);
