//! Random FMI 2.0 call sequences against the rotor: the test kit's generic property
//! (`fmi_testkit::sequences::fmi2`, an oracle written from FMI 2.0.4 §4.2.4) with the
//! rotor's target (`crate::support::target`), 5,000 sequences per property unless
//! `HGR_SEQUENCES` says otherwise (seeds 1 and 7: the sequences of every run are the same).

fmi_testkit::sequence_tests!(fmi2, crate::support::target, 5_000);
