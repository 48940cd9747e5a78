//! The FMU under test, as the generic suites ([`crate::conformance`], [`crate::sequences`])
//! see it: its library, its generated variable table and the few facts about its model
//! that the table does not hold.

use fmi_export::variables::{Causality, ModelInfo, Start, VarType, VariableInfo};

/// An FMU built on `fmi-export`, described for the generic suites.
#[derive(Clone, Debug)]
pub struct Target {
    /// The file name of its cdylib ([`crate::cdylib_file_name`]), found next to the test
    /// binary ([`crate::library_path`]).
    pub library: String,
    /// Its generated table (`MODEL_INFO`): variables, GUID, log categories,
    /// maxOutputDerivativeOrder.
    pub info: &'static ModelInfo,
    /// A communication step \[s\] the model takes cheaply (the checks take up to a few
    /// hundred of them).
    pub step: f64,
    /// Values the runs give Real inputs before each step, instead of their start values
    /// (e.g. a set-point, so that the model moves); inputs not listed keep their start
    /// values.
    pub inputs: &'static [(u32, f64)],
    /// Parameter values that make the model cheaper to build and step, set before
    /// initialization by the call sequences and the leak cycles (empty: the start values).
    pub cheap: &'static [(u32, Start)],
    /// The outputs whose first time derivative the model provides
    /// (fmi2GetRealOutputDerivatives, fmi3GetOutputDerivatives); empty when
    /// maxOutputDerivativeOrder is 0.
    pub derivative_outputs: &'static [u32],
}

impl Target {
    /// The table entry of `vr`.
    pub fn variable(&self, vr: u32) -> Option<&'static VariableInfo> {
        self.info.variable(vr)
    }

    /// The value references of the variables for which `keep` holds, in table order.
    pub fn vrs(&self, keep: impl Fn(&VariableInfo) -> bool) -> Vec<u32> {
        self.info
            .variables
            .iter()
            .filter(|v| keep(v))
            .map(|v| v.vr)
            .collect()
    }

    /// Every output, in table order.
    pub fn outputs(&self) -> Vec<u32> {
        self.vrs(|v| v.causality == Causality::Output)
    }

    /// Every Real input, in table order.
    pub fn real_inputs(&self) -> Vec<u32> {
        self.vrs(|v| v.causality == Causality::Input && v.ty == VarType::Real)
    }

    /// The first Real input (the checks need one).
    pub fn input(&self) -> u32 {
        *self
            .real_inputs()
            .first()
            .expect("the FMU under test has a Real input")
    }

    /// The first Real output (the checks need one).
    pub fn output(&self) -> u32 {
        *self
            .vrs(|v| v.causality == Causality::Output && v.ty == VarType::Real)
            .first()
            .expect("the FMU under test has a Real output")
    }

    /// The independent variable (`time`), if the table declares it.
    pub fn independent(&self) -> Option<u32> {
        self.vrs(|v| v.causality == Causality::Independent)
            .first()
            .copied()
    }

    /// A value reference no variable has.
    pub fn unknown_vr(&self) -> u32 {
        (9999..).find(|&vr| self.variable(vr).is_none()).unwrap()
    }

    /// The value a run gives Real input `vr` ([`Target::inputs`], else its start value).
    pub fn input_value(&self, vr: u32) -> f64 {
        self.inputs
            .iter()
            .find(|(v, _)| *v == vr)
            .map(|&(_, x)| x)
            .unwrap_or_else(|| start_real(self.variable(vr).expect("an input")))
    }
}

/// The start value of a Real variable (0 without one).
pub fn start_real(v: &VariableInfo) -> f64 {
    match v.start {
        Start::Real(x) => x,
        _ => 0.0,
    }
}

/// `v` as bit patterns (bit-identity checks).
pub fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}
