//! Instances of a [`Target`](crate::Target) through each ABI, with their log sinks and the
//! calls the generic suites repeat: [`fmi2::Fmu2`], [`fmi3::Fmu3`].

pub mod fmi2;
pub mod fmi3;
