//! The DC motor FMU's tests, one binary: its physics against closed forms (`physics`), the
//! adapter in-process (`adapter`) and the cdylib through its C ABI as a master drives it
//! (`abi`).

mod abi;
mod adapter;
mod physics;
