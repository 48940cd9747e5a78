//! What both call-sequence oracles ([`super::fmi2`], [`super::fmi3`]) know about values,
//! in one place so that the two ABIs cannot drift: which variables can be set and read in
//! which phase, which values are in range, which output derivatives can be read, when two
//! times are one communication point.
//! Written from the standards (FMI 2.0.4 §2.2.7 and §4.2.4; FMI 3.0.2 §2.3.2, §2.3.3,
//! §4.2.1), independently of the layer's `state_machine.rs` and `instance/values.rs`.

use crate::target::Target;
use fmi_export::variables::{Causality, ModelInfo, VarType, Variability};

/// The phases of a Co-Simulation instance that decide what can be set and read; each ABI's
/// oracle maps its states onto them (FMI 2.0's stepComplete and stepFailed are
/// [`Phase::Stepping`], as FMI 3.0's Step Mode).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    Initialization,
    Stepping,
    Terminated,
}

/// Whether `vr` can be set in `phase` (FMI 2.0.4 §4.2.4, the table's fmi2Set rows; FMI
/// 3.0.2 §2.3.2, §2.3.3, §4.2.1): inputs in every phase where a setter is allowed; a
/// parameter of variability fixed before Stepping, tunable in every such phase; never a
/// constant, an output, a calculated parameter, a local or the independent variable.
pub fn settable(info: &ModelInfo, vr: u32, phase: Phase) -> bool {
    info.variable(vr).is_some_and(|v| match v.causality {
        Causality::Input => true,
        Causality::Parameter => match v.variability {
            Variability::Constant => false,
            Variability::Tunable => phase != Phase::Terminated,
            _ => matches!(phase, Phase::Instantiated | Phase::Initialization),
        },
        _ => false,
    })
}

/// Whether `vr` exists and has type `ty`.
pub fn of_type(info: &ModelInfo, vr: u32, ty: VarType) -> bool {
    info.variable(vr).is_some_and(|v| v.ty == ty)
}

/// Whether `x` is within `vr`'s declared `min`/`max` (FMI 2.0.4 §2.2.7; FMI 3.0.2
/// §2.4.7.4: a value outside is an error of the setter).
pub fn in_range(info: &ModelInfo, vr: u32, x: f64) -> bool {
    let v = info.variable(vr).unwrap();
    !(v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m))
}

/// Whether a Real get of `vr` can be answered in `phase` (`None`: no such variable). FMI
/// 3.0.2 §2.3.2: in Instantiated only start values (parameters, inputs, the independent
/// variable); computed values (outputs, calculated parameters, locals) from
/// Initialization Mode on, and in Terminated only if a model was built (`has_model`).
/// FMI 2.0 allows no get in Instantiated, and its Terminated always follows a model.
pub fn gettable(info: &ModelInfo, vr: u32, phase: Phase, has_model: bool) -> Option<bool> {
    let v = info.variable(vr)?;
    if v.ty != VarType::Real {
        return Some(false);
    }
    if !v.is_computed() {
        return Some(true);
    }
    Some(match phase {
        Phase::Instantiated => false,
        Phase::Initialization | Phase::Stepping => true,
        Phase::Terminated => has_model,
    })
}

/// Whether `vr` is computed by the model (its value needs a built model).
pub fn computed(info: &ModelInfo, vr: u32) -> bool {
    info.variable(vr).is_some_and(|v| v.is_computed())
}

/// Whether a get of type `ty` of `vrs` names variables of that type only (FMI 2.0.4
/// §2.1.7; FMI 3.0.2 §2.2.7.2: a value reference of another type is an illegal argument).
pub fn all_of_type(info: &ModelInfo, vrs: &[u32], ty: VarType) -> bool {
    vrs.iter().all(|&v| of_type(info, v, ty))
}

/// Whether a Real get of `vrs` can be answered in `phase` ([`gettable`] for each).
pub fn reals_gettable(info: &ModelInfo, vrs: &[u32], phase: Phase, has_model: bool) -> bool {
    vrs.iter()
        .all(|&v| gettable(info, v, phase, has_model) == Some(true))
}

/// Whether a Real set of `items` is legal in `phase`: each a Real variable [`settable`]
/// then, set to a finite value [`in_range`] (FMI 2.0.4 §2.1.7, §2.2.7; FMI 3.0.2
/// §2.2.7.2, §2.4.7.4).
pub fn reals_settable(info: &ModelInfo, items: &[(u32, f64)], phase: Phase) -> bool {
    items.iter().all(|&(v, x)| {
        of_type(info, v, VarType::Real)
            && settable(info, v, phase)
            && x.is_finite()
            && in_range(info, v, x)
    })
}

/// Whether an Integer set of `items` is legal in `phase`: each an Integer variable
/// [`settable`] then, set to a value [`in_range`].
pub fn integers_settable(info: &ModelInfo, items: &[(u32, i32)], phase: Phase) -> bool {
    items.iter().all(|&(v, x)| {
        of_type(info, v, VarType::Integer)
            && settable(info, v, phase)
            && in_range(info, v, f64::from(x))
    })
}

/// Whether a Boolean set of `vrs` is legal in `phase`: each a Boolean variable
/// [`settable`] then.
pub fn booleans_settable(info: &ModelInfo, vrs: &[u32], phase: Phase) -> bool {
    vrs.iter()
        .all(|&v| of_type(info, v, VarType::Boolean) && settable(info, v, phase))
}

/// Whether a String set of `vr` is legal in `phase`: a String variable [`settable`] then.
pub fn string_settable(info: &ModelInfo, vr: u32, phase: Phase) -> bool {
    of_type(info, vr, VarType::String) && settable(info, vr, phase)
}

/// Whether the derivative of order `order` of `vr` can be read (FMI 2.0.4 §4.2.1
/// fmi2GetRealOutputDerivatives; FMI 3.0.2 §4.2.1 fmi3GetOutputDerivatives): an order from
/// 1 to maxOutputDerivativeOrder of an output whose derivative the model provides
/// ([`Target::derivative_outputs`]), once a model is built (`has_model`).
pub fn output_derivative(t: &Target, vr: u32, order: i32, has_model: bool) -> bool {
    (1..=t.info.max_output_derivative_order).contains(&order)
        && t.derivative_outputs.contains(&vr)
        && has_model
}

/// The communication-point tolerance of the layer: 1e-9·max(1, |t|).
pub fn same_time(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

/// Steps from this length on may be refused by a model's internal step limit
/// (`FmuModel::check_step`); the generators draw steps of at most 1e-3 s or of 1e300 s.
pub const LONGEST_STEP: f64 = 10.0;
