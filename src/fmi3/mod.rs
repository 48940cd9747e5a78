//! The FMI 3.0 Co-Simulation layer: the modelDescription translated from the 2.0 one.

pub mod model_description;
