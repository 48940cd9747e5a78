//! The test kit of FMUs built on `fmi-export`: an FMU tested through its C ABI only, as a
//! master drives it. [`library`] loads (and unloads) the shared library on every platform;
//! [`fmi2`] and [`fmi3`] hold the symbol tables and the master-side loggers of the two
//! interfaces; [`instance`] the instances the suites drive. The suites, generic over the
//! FMU described by a [`Target`]: the ABI conformance checks ([`conformance`], made tests by
//! [`conformance_tests!`]) and the random call sequences against oracles written from the
//! standards ([`sequences`], made tests by [`sequence_tests!`]).
#![allow(non_snake_case, clippy::type_complexity)]

pub mod conformance;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod library;
pub mod sequences;
pub mod target;

pub use library::{Library, cdylib_file_name, library_path, load_once};
pub use target::Target;
