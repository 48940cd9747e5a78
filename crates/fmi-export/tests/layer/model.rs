//! The layer's test FMU, a scalar integrator with a variable table written by hand: what
//! the layer tests instantiate the generic functions with (no cdylib needed).

use fmi_export::logging::LAYER_CATEGORIES;
use fmi_export::model::*;
use fmi_export::variables::*;

// The layer's test FMU: an input, three parameters (Real with a minimum, Integer, String)
// and an output.
pub const VR_U: u32 = 1;
pub const VR_K: u32 = 2;
pub const VR_N: u32 = 3;
pub const VR_FILE: u32 = 4;
pub const VR_X: u32 = 5;

const fn var(
    vr: u32,
    name: &'static str,
    ty: VarType,
    causality: Causality,
    start: Start,
    min: Option<f64>,
) -> VariableInfo {
    VariableInfo {
        vr,
        name,
        ty,
        causality,
        variability: match causality {
            Causality::Parameter => Variability::Fixed,
            _ => Variability::Continuous,
        },
        start,
        min,
        max: None,
        unit: "",
        description: "",
    }
}

static TEST_VARIABLES: [VariableInfo; 5] = [
    var(
        VR_U,
        "u",
        VarType::Real,
        Causality::Input,
        Start::Real(126.0),
        None,
    ),
    var(
        VR_K,
        "k",
        VarType::Real,
        Causality::Parameter,
        Start::Real(1.0),
        Some(0.0),
    ),
    var(
        VR_N,
        "n",
        VarType::Integer,
        Causality::Parameter,
        Start::Integer(8),
        None,
    ),
    var(
        VR_FILE,
        "file",
        VarType::String,
        Causality::Parameter,
        Start::String(""),
        None,
    ),
    var(
        VR_X,
        "x",
        VarType::Real,
        Causality::Output,
        Start::None,
        None,
    ),
];

fn test_variable_index(vr: u32) -> Option<usize> {
    TEST_VARIABLES.iter().position(|v| v.vr == vr)
}

/// The test FMU's table.
pub static TEST_INFO: ModelInfo = ModelInfo {
    model_identifier: "LayerTest",
    model_name: "LayerTest",
    guid: "{00000000-0000-0000-0000-000000000001}",
    xml_guid: "{00000000-0000-0000-0000-000000000001}",
    max_output_derivative_order: 1,
    log_categories: &LAYER_CATEGORIES,
    variables: &TEST_VARIABLES,
    variable_index: test_variable_index,
};

/// A scalar integrator: x' = u. Fails a step when u exceeds 1000 at the end of the step
/// (after having modified its state), panics at u = 666; refuses to build with k ≤ 0.
pub struct Ramp {
    x: f64,
}

impl FmuModel for Ramp {
    const INFO: &'static ModelInfo = &TEST_INFO;
    fn build(p: &ParameterValues, _env: &BuildEnv<'_>) -> Result<Self, String> {
        let k = p.real(VR_K);
        if k <= 0.0 {
            return Err(format!("k = {k} must be > 0"));
        }
        Ok(Ramp { x: 0.0 })
    }
    fn do_step(&mut self, t: f64, h: f64, inputs: &Inputs<'_>) -> Result<(), StepFailure> {
        let end = inputs.at(VR_U, t + h);
        // exact integral of the linear ramp
        self.x += 0.5 * (inputs.value(VR_U) + end) * h;
        if end == 666.0 {
            panic!("deliberate test panic");
        }
        if end > 1000.0 {
            return Err(StepFailure {
                time: t + h,
                message: format!("torque {end} too large"),
            });
        }
        Ok(())
    }
    fn real(&mut self, vr: u32) -> f64 {
        if vr == VR_X { self.x } else { 1.0 }
    }
    fn real_derivative(&mut self, _vr: u32, _order: i32) -> Option<f64> {
        None
    }
    fn save_state(&self, out: &mut Vec<u8>) {
        out.extend_from_slice(&self.x.to_le_bytes());
    }
    fn restore_state(&mut self, b: &[u8]) -> Result<(), String> {
        self.x = f64::from_le_bytes(b.try_into().map_err(|_| "8 bytes expected")?);
        Ok(())
    }
}
