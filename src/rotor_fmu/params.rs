//! The FMU's parameters checked and mapped to the library's types: every check names the
//! parameter, its value (in the FMU's units) and the rule; rpm → rad/s, deg → rad.
//!
//! Fixed choices: gear 1 is right hand (gear 2 left hand), ha* = 1, c* = 0.25, no profile
//! shift, centre line ψ = 0 (the paper's; change them through `model.config`). The ISO
//! 6336 low-load correction uses the start value of `input_torque` (its magnitude;
//! 126 N·m if it is 0). `mesh.model` = 2 (table) needs a `mesh_table`, so only a
//! `model.config` file can select it.

use super::variables::*;
use crate::checks::Rule;
use crate::gear::eccentric_mass::UnbalanceModel;
use crate::gear::tooth_strength::LoadFactors;
use crate::monitor::ToothRating;
use crate::simulation::SimulationOptions;
use crate::solver::newmark::NewmarkParams;
use crate::spec::error::Field;
use crate::spec::mesh_model::MeshModel;
use crate::spec::{
    BearingSpec, DiskSpec, DriveMode, DriveSpec, GearPairSpec, Material, RotorSpec, StageParams,
    UnbalanceSpec,
};
use crate::strength::criteria::UstParams;
use fmi_export::ParameterValues;

/// Smallest non-zero `solver.dt` \[s\].
pub const MIN_SOLVER_DT: f64 = 1e-8;

/// Largest `shaft.elements`: 128 (1,548 DOF, the largest size benchmarked) builds in about
/// 1 s (above 780 DOF the natural frequencies come from a Ritz basis; the dense
/// gyroscopic analysis took 24 s there), and its dense static solution and initial
/// acceleration grow with the cube of the size; a restored FMU state may rebuild the
/// model, so larger values are refused rather than stall the master.
pub const MAX_SHAFT_ELEMENTS: i32 = 128;

/// Largest ISO 6336-1 load factor `gear.application_factor`, `gear.face_load_factor`,
/// `gear.transverse_load_factor` (they are of order 1; with 1e300 the root stress, linear
/// in their product, would overflow).
pub const MAX_LOAD_FACTOR: f64 = 1e3;

/// Largest `solver.reduction` (number of modes).
pub const MAX_REDUCTION_MODES: i32 = 1000;

/// A parameter check's failure message, naming the FMU parameter, its value and the rule.
pub(super) fn bad(name: &str, value: impl std::fmt::Display, rule: &str) -> String {
    format!("{name} = {value}: {rule}")
}

/// Reads and checks the Real parameters: each accessor names the parameter on failure.
pub(super) struct Params<'a>(pub &'a ParameterValues);

impl Params<'_> {
    fn checked(&self, vr: u32, name: &str, rule: Rule) -> Result<f64, String> {
        let x = self.0.real(vr);
        rule.check(x).map_err(|reason| bad(name, x, reason))
    }
    pub(super) fn finite(&self, vr: u32, name: &str) -> Result<f64, String> {
        self.checked(vr, name, Rule::Finite)
    }
    fn positive(&self, vr: u32, name: &str) -> Result<f64, String> {
        self.checked(vr, name, Rule::Positive)
    }
    fn non_negative(&self, vr: u32, name: &str) -> Result<f64, String> {
        self.checked(vr, name, Rule::NonNegative)
    }
    /// A finite value in the interval described by `ok` / `rule`.
    fn within(
        &self,
        vr: u32,
        name: &str,
        ok: impl Fn(f64) -> bool,
        rule: &str,
    ) -> Result<f64, String> {
        let x = self.finite(vr, name)?;
        if ok(x) {
            Ok(x)
        } else {
            Err(bad(name, x, rule))
        }
    }
    fn teeth(&self, vr: u32, name: &str) -> Result<u32, String> {
        let z = self.0.integer(vr);
        u32::try_from(z)
            .ok()
            .filter(|&z| z >= 1)
            .ok_or_else(|| bad(name, z, "must be a positive number of teeth"))
    }
}

/// The stage geometry from the parameters (everything `model.config` overrides).
fn stage_from_parameters(p: &Params<'_>, nominal_torque: f64) -> Result<StageParams, String> {
    let paper = StageParams::paper();
    let elements = p.0.integer(VR_SHAFT_ELEMENTS);
    if !(2..=MAX_SHAFT_ELEMENTS).contains(&elements) || elements % 2 != 0 {
        return Err(bad(
            "shaft.elements",
            elements,
            &format!(
                "must be even and in [2, {MAX_SHAFT_ELEMENTS}] (each gear sits at the middle node of its shaft)"
            ),
        ));
    }
    let material = Material {
        youngs_modulus: p.positive(VR_MATERIAL_E, "material.E")?,
        nu: p.within(
            VR_MATERIAL_NU,
            "material.nu",
            |x| x > -1.0 && x < 0.5,
            "must lie in (-1, 0.5)",
        )?,
        rho: p.positive(VR_MATERIAL_RHO, "material.rho")?,
        yield_strength: p.positive(VR_MATERIAL_YIELD_STRENGTH, "material.yield_strength")?,
        endurance_limit: p.positive(VR_MATERIAL_ENDURANCE_LIMIT, "material.endurance_limit")?,
        tensile_strength: p.positive(VR_MATERIAL_TENSILE_STRENGTH, "material.tensile_strength")?,
    };
    if material.endurance_limit > material.tensile_strength {
        return Err(bad(
            "material.endurance_limit",
            material.endurance_limit,
            &format!(
                "must not exceed material.tensile_strength = {}",
                material.tensile_strength
            ),
        ));
    }
    let bearing = BearingSpec {
        node: 0,
        kyy: p.non_negative(VR_BEARING_KYY, "bearing.kyy")?,
        kzz: p.non_negative(VR_BEARING_KZZ, "bearing.kzz")?,
        kyz: p.finite(VR_BEARING_KYZ, "bearing.kyz")?,
        kzy: p.finite(VR_BEARING_KZY, "bearing.kzy")?,
        cyy: p.non_negative(VR_BEARING_CYY, "bearing.cyy")?,
        czz: p.non_negative(VR_BEARING_CZZ, "bearing.czz")?,
        ..BearingSpec::default()
    };
    let disk = |m: u32, id: u32, ip: u32, name: &str| -> Result<DiskSpec, String> {
        Ok(DiskSpec {
            node: 0,
            mass: p.positive(m, &format!("{name}.mass"))?,
            id: p.non_negative(id, &format!("{name}.Id"))?,
            ip: p.non_negative(ip, &format!("{name}.Ip"))?,
        })
    };
    let unbalance = |m: u32, e: u32, name: &str| -> Result<UnbalanceSpec, String> {
        Ok(UnbalanceSpec {
            node: 0,
            mass: p.non_negative(m, &format!("{name}.mass"))?,
            eccentricity: p.non_negative(e, &format!("{name}.eccentricity"))?,
            phase: 0.0,
        })
    };
    let helix_deg = p.within(
        VR_GEAR_HELIX_ANGLE,
        "gear.helix_angle",
        |x| (0.0..45.0).contains(&x),
        "must lie in [0, 45) deg",
    )?;
    let pressure_deg = p.within(
        VR_GEAR_NORMAL_PRESSURE_ANGLE,
        "gear.normal_pressure_angle",
        |x| x > 0.0 && x < 35.0,
        "must lie in (0, 35) deg",
    )?;
    let mesh_model = i64::from(p.0.integer(VR_MESH_MODEL));
    match MeshModel::from_code(mesh_model, None) {
        Ok(MeshModel::ConstantMean | MeshModel::TimeVarying) => {}
        Ok(MeshModel::Table(_)) => {
            return Err(bad(
                "mesh.model",
                mesh_model,
                "the table model needs a mesh_table: give it in a model.config JSON file",
            ));
        }
        Err(_) => {
            return Err(bad(
                "mesh.model",
                mesh_model,
                &format!("unknown code ({})", MeshModel::CODES),
            ));
        }
    }
    let mut gears = paper.gear_pair.gears.clone();
    gears.normal_module = p.positive(VR_GEAR_NORMAL_MODULE, "gear.normal_module")?;
    gears.teeth = [
        p.teeth(VR_GEAR1_TEETH, "gear1.teeth")?,
        p.teeth(VR_GEAR2_TEETH, "gear2.teeth")?,
    ];
    gears.helix_angle = helix_deg.to_radians();
    gears.normal_pressure_angle = pressure_deg.to_radians();
    gears.face_width = p.positive(VR_GEAR_FACE_WIDTH, "gear.face_width")?;
    Ok(StageParams {
        shaft_length: p.positive(VR_SHAFT_LENGTH, "shaft.length")?,
        shaft_radius: p.positive(VR_SHAFT_RADIUS, "shaft.radius")?,
        shaft_elements: elements as usize,
        material,
        bearing,
        kx_stop: p.positive(VR_BEARING_KX_STOP, "bearing.kx_stop")?,
        gear1: disk(VR_GEAR1_MASS, VR_GEAR1_ID, VR_GEAR1_IP, "gear1")?,
        gear2: disk(VR_GEAR2_MASS, VR_GEAR2_ID, VR_GEAR2_IP, "gear2")?,
        gear_pair: GearPairSpec {
            gears,
            mesh_damping_ratio: p
                .non_negative(VR_GEAR_MESH_DAMPING_RATIO, "gear.mesh_damping_ratio")?,
            mesh_model,
            mesh_table: None,
            nominal_torque,
            backlash: p.non_negative(VR_MESH_BACKLASH, "mesh.backlash")?,
            ..paper.gear_pair
        },
        unbalance1: unbalance(VR_UNBALANCE1_MASS, VR_UNBALANCE1_ECCENTRICITY, "unbalance1")?,
        unbalance2: unbalance(VR_UNBALANCE2_MASS, VR_UNBALANCE2_ECCENTRICITY, "unbalance2")?,
        load_stiffness: p.positive(VR_LOAD_TORSIONAL_STIFFNESS, "load.torsional_stiffness")?,
        load_damping: p.non_negative(VR_LOAD_TORSIONAL_DAMPING, "load.torsional_damping")?,
        drive: drive_from_parameters(p)?,
    })
}

/// `drive.mode`, the drive coupling and `load.inertia`.
fn drive_from_parameters(p: &Params<'_>) -> Result<DriveSpec, String> {
    let code = p.0.integer(VR_DRIVE_MODE);
    let mode = DriveMode::from_code(i64::from(code)).ok_or_else(|| {
        bad(
            "drive.mode",
            code,
            &format!("unknown code ({})", DriveMode::CODES),
        )
    })?;
    Ok(DriveSpec {
        mode,
        stiffness: p.positive(VR_DRIVE_TORSIONAL_STIFFNESS, "drive.torsional_stiffness")?,
        damping: p.non_negative(VR_DRIVE_TORSIONAL_DAMPING, "drive.torsional_damping")?,
        drive_inertia: p.non_negative(VR_DRIVE_INERTIA, "drive.inertia")?,
        load_inertia: p.non_negative(VR_LOAD_INERTIA, "load.inertia")?,
    })
}

/// The FMU parameters behind a field of the specification built from them (the context
/// of a library error that the parameter checks above did not catch).
fn parameters_of(field: Option<Field>) -> &'static str {
    match field {
        Some(Field::GearPair { name: "gears" }) => {
            "gear parameters (gear.normal_module, gear1.teeth, gear2.teeth, \
             gear.helix_angle, gear.normal_pressure_angle, gear.face_width)"
        }
        Some(Field::GearPair { .. }) => {
            "gear pair parameters (gear.*, mesh.model, input_torque as the nominal torque)"
        }
        Some(Field::Material { .. }) => "material parameters (material.*)",
        Some(Field::Elements { .. } | Field::Element { .. }) => {
            "shaft parameters (shaft.length, shaft.radius, shaft.elements)"
        }
        Some(Field::Bearing { .. }) => "bearing parameters (bearing.*)",
        Some(Field::AxialStop { .. }) => "bearing.kx_stop",
        Some(Field::Disk { .. }) => {
            "gear body parameters (gear1.mass, gear1.Id, gear1.Ip, gear2.*)"
        }
        Some(Field::Unbalance { .. }) => "unbalance parameters (unbalance1.*, unbalance2.*)",
        Some(Field::LoadCoupling { .. }) => "load parameters (load.*)",
        Some(Field::Drive { .. }) => "drive parameters (drive.*, load.inertia)",
        Some(Field::SpeedRatio { .. } | Field::DriveNode) | None => {
            "the rotor built from the parameters"
        }
    }
}

/// "; values set away from their start values: a = 1, b = 2" (parameters and inputs;
/// empty if none): the context of a failure that no single parameter check caught, e.g.
/// a singular mass matrix from an absurd but finite length.
pub(super) fn changed_parameters(params: &ParameterValues) -> String {
    use fmi_export::Value;
    let changed: Vec<String> = params
        .iter()
        .filter(|(info, _)| matches!(info.causality, Causality::Parameter | Causality::Input))
        .filter_map(|(info, v)| {
            let start = match (info.start, v) {
                (Start::Real(x), Value::Real(y)) => x.to_bits() == y.to_bits(),
                (Start::Integer(x), Value::Integer(y)) => x == *y,
                (Start::Boolean(x), Value::Boolean(y)) => x == *y,
                (Start::String(x), Value::String(y)) => x == y,
                _ => false,
            };
            let shown = match v {
                Value::Real(x) => x.to_string(),
                Value::Integer(i) => i.to_string(),
                Value::Boolean(b) => b.to_string(),
                Value::String(s) => format!("{s:?}"),
            };
            (!start).then(|| format!("{} = {shown}", info.name))
        })
        .collect();
    if changed.is_empty() {
        String::new()
    } else {
        format!(
            "; values set away from their start values: {}",
            changed.join(", ")
        )
    }
}

/// The ISO 6336 parameters (used with a `model.config` too): σ_Hlim \[Pa\], σ_Flim \[Pa\]
/// and the load factors K_A, K_Hβ, K_Hα (each in [1, 1000]: a load factor of ISO 6336-1 is
/// of order 1, and the root stress grows with their product, which must not overflow).
pub(super) fn tooth_strength(p: &Params<'_>) -> Result<ToothRating, String> {
    let factor = |vr, name| {
        p.within(
            vr,
            name,
            |x| (1.0..=MAX_LOAD_FACTOR).contains(&x),
            "must lie in [1, 1000] (an ISO 6336-1 load factor)",
        )
    };
    let limit = p.positive(VR_GEAR_CONTACT_LIMIT, "gear.contact_limit")?;
    let bending_limit = p.positive(VR_GEAR_BENDING_LIMIT, "gear.bending_limit")?;
    let load = LoadFactors {
        application: factor(VR_GEAR_APPLICATION_FACTOR, "gear.application_factor")?,
        face: factor(VR_GEAR_FACE_LOAD_FACTOR, "gear.face_load_factor")?,
        transverse: factor(
            VR_GEAR_TRANSVERSE_LOAD_FACTOR,
            "gear.transverse_load_factor",
        )?,
    };
    Ok(ToothRating {
        load,
        contact_limit: limit,
        bending_limit,
    })
}

/// The simulation options and the unified-strength parameters.
pub(super) fn simulation_options(p: &Params<'_>) -> Result<(SimulationOptions, UstParams), String> {
    let unbalance_code = p.0.integer(VR_UNBALANCE_MODEL);
    let unbalance_model = UnbalanceModel::from_code(i64::from(unbalance_code)).map_err(|_| {
        bad(
            "unbalance.model",
            unbalance_code,
            &format!("unknown code ({})", UnbalanceModel::CODES),
        )
    })?;
    let faithful = p.0.integer(VR_UNBALANCE_PAPER_FAITHFUL);
    if !matches!(faithful, 0 | 1) {
        return Err(bad("unbalance.paper_faithful", faithful, "must be 0 or 1"));
    }
    let ust = UstParams {
        b: p.within(
            VR_UST_B,
            "ust.b",
            |x| (0.0..=1.0).contains(&x),
            "must lie in [0, 1]",
        )?,
        alpha: p.within(
            VR_UST_ALPHA,
            "ust.alpha",
            |x| x > 0.0 && x <= 1.0,
            "must lie in (0, 1]",
        )?,
    };
    let reduction = p.0.integer(VR_SOLVER_REDUCTION);
    if !(0..=MAX_REDUCTION_MODES).contains(&reduction) {
        return Err(bad(
            "solver.reduction",
            reduction,
            &format!("must be 0 (full model) or a number of modes in [1, {MAX_REDUCTION_MODES}]"),
        ));
    }
    let gamma = p.finite(VR_NEWMARK_GAMMA, "newmark.gamma")?;
    let beta = p.finite(VR_NEWMARK_BETA, "newmark.beta")?;
    let options = SimulationOptions {
        dt: p.within(
            VR_SOLVER_DT,
            "solver.dt",
            |x| x == 0.0 || x >= MIN_SOLVER_DT,
            &format!("must be 0 (automatic) or at least {MIN_SOLVER_DT} s"),
        )?,
        newmark: NewmarkParams { gamma, beta },
        damping_ratio: p.non_negative(VR_DAMPING_RATIO, "damping.ratio")?,
        damping_f_i: p.non_negative(VR_DAMPING_F_I, "damping.f_i")?,
        damping_f_j: p.non_negative(VR_DAMPING_F_J, "damping.f_j")?,
        unbalance_model,
        paper_faithful: faithful == 1,
        reduction: reduction as usize,
        ..SimulationOptions::default()
    };
    Ok((options, ust))
}

/// The rotor the parameters describe (no `model.config`): a two-shaft stage, validated.
pub(super) fn rotor_from_parameters(p: &Params<'_>, torque: f64) -> Result<RotorSpec, String> {
    let nominal = if torque != 0.0 {
        torque.abs()
    } else {
        GearPairSpec::paper().nominal_torque
    };
    let stage = stage_from_parameters(p, nominal)?;
    let spec = RotorSpec::from_stage(&stage);
    spec.validate()
        .map_err(|e| format!("{}: {e}", parameters_of(e.field())))?;
    Ok(spec)
}
