//! The rotor FMU through its C ABI, as a master drives it, one binary: FMI 2.0
//! (`fmi2_abi`) and FMI 3.0 (`fmi3_abi`) conformance and behaviour, bad parameters, threads,
//! leaks and unloading (`robustness`), the bit-for-bit regression hashes (`regression`) and
//! the in-process fuzzer (`fuzz_inprocess`).

#[path = "../support/mod.rs"]
mod support;

mod fmi2_abi;
mod fmi3_abi;
mod fuzz_inprocess;
mod regression;
mod robustness;
