//! The rotor FMU through its C ABI, as a master drives it, one binary: the test kit's
//! generic FMI 2.0 and FMI 3.0 conformance checks (`conformance`), the rotor's own
//! behaviour through each ABI (`fmi2_abi`, `fmi3_abi`), bad parameters, long runs and
//! divergence (`robustness`), the bit-for-bit regression hashes (`regression`) and the
//! in-process fuzzer (`fuzz_inprocess`).

#[path = "../support/mod.rs"]
mod support;

mod conformance;
mod fmi2_abi;
mod fmi3_abi;
mod fuzz_inprocess;
mod regression;
mod robustness;
