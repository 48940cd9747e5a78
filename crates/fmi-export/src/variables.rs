//! The types a variable table is made of, and [`ModelInfo`]: everything the generic layer
//! needs to know about one FMU (table, GUID, log categories, modelIdentifier). Each FMU's
//! table is generated from its modelDescription.xml at build time by the `fmi-build` crate
//! (its build script writes the table, its variables module `include!`s it); the layer
//! reads it only through [`FmuModel::INFO`](crate::FmuModel::INFO) and names no variable of
//! any FMU.

/// FMI 2.0 base type of a scalar variable.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    /// The type's name in FMI 3.0 (the variable element of the 3.0 modelDescription).
    pub fn fmi3_name(self) -> &'static str {
        match self {
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }

    /// The type's name in FMI 2.0 and, where it differs, in FMI 3.0, for messages of the
    /// layer both ABIs share.
    pub fn label(self) -> &'static str {
        match self {
            VarType::Real => "Real (Float64)",
            VarType::Integer => "Integer (Int32)",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

/// FMI 2.0 `causality`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

/// FMI 2.0 `variability`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Constant,
    Fixed,
    Tunable,
    Discrete,
    Continuous,
}

/// The `start` attribute, typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    None,
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// One `ScalarVariable` of the modelDescription.
#[derive(Clone, Copy, Debug)]
pub struct VariableInfo {
    pub vr: u32,
    pub name: &'static str,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub start: Start,
    /// `min`/`max` (Real and Integer; an Integer bound is exact in f64).
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// Empty when the variable is dimensionless.
    pub unit: &'static str,
    pub description: &'static str,
}

impl VariableInfo {
    /// Values held by the layer (start value, then fmi2Set*): parameters and inputs.
    pub fn is_known(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }
    /// Values computed by the model: outputs, calculated parameters, locals.
    pub fn is_computed(&self) -> bool {
        matches!(
            self.causality,
            Causality::Output | Causality::CalculatedParameter | Causality::Local
        )
    }
}

/// What the generic FMI layer knows about one FMU, generated from its modelDescription.xml
/// (`fmi_build::codegen`, as `MODEL_INFO`) and handed to the layer by
/// [`FmuModel::INFO`](crate::FmuModel::INFO).
#[derive(Debug)]
pub struct ModelInfo {
    /// `modelIdentifier` of the CoSimulation element (the binary's file name).
    pub model_identifier: &'static str,
    /// `modelName`.
    pub model_name: &'static str,
    /// Content hash of the XML with its guid blanked (what fmi2Instantiate checks).
    pub guid: &'static str,
    /// The guid attribute as written in the XML (equal to `guid` when in sync).
    pub xml_guid: &'static str,
    /// `maxOutputDerivativeOrder` of the CoSimulation element.
    pub max_output_derivative_order: i32,
    /// `LogCategories` in declaration order.
    pub log_categories: &'static [&'static str],
    /// Every ScalarVariable in document order (index + 1 = FMI index).
    pub variables: &'static [VariableInfo],
    /// Position in `variables` of a value reference (a generated `match`).
    pub variable_index: fn(u32) -> Option<usize>,
}

impl ModelInfo {
    /// The table entry of value reference `vr`, if it exists.
    pub fn variable(&self, vr: u32) -> Option<&'static VariableInfo> {
        (self.variable_index)(vr).map(|i| &self.variables[i])
    }

    /// The table entry called `name`, if it exists.
    pub fn variable_by_name(&self, name: &str) -> Option<&'static VariableInfo> {
        self.variables.iter().find(|v| v.name == name)
    }
}
