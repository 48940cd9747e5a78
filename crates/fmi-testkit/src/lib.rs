//! The test kit of FMUs built on `fmi-export`: an FMU tested through its C ABI only, as a
//! master drives it. [`library`] loads the shared library on every platform; [`fmi2`] and
//! [`fmi3`] hold the symbol tables and the master-side loggers of the two interfaces.
#![allow(non_snake_case, clippy::type_complexity)]

pub mod fmi2;
pub mod fmi3;
pub mod library;

pub use library::{Library, cdylib_file_name, library_path, load_once};
