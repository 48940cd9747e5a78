//! Random FMI call sequences through the C ABI against oracles written from the standards,
//! one binary: the test kit's generic properties run against the rotor, FMI 2.0 (`fmi2`)
//! and FMI 3.0 (`fmi3`). `HGR_SEQUENCES` sets the number of sequences per property.

#[path = "../support/mod.rs"]
mod support;

mod fmi2;
mod fmi3;
