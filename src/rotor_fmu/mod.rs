//! The adapter between the generic FMI layer ([`crate::fmi`]) and the rotor physics: the
//! only module that knows both the FMU's variable names (`VR_*`, generated from
//! `modelDescription/modelDescription.xml`) and the library's types.
//!
//! * [`RotorFmu::build`] validates every parameter (the message names the FMU parameter and
//!   its value, in the FMU's units), maps them to [`StageParams`], [`SimulationOptions`] and
//!   [`StressOptions`] (rpm → rad/s, deg → rad), builds the [`RotorSpec`] (or reads it from
//!   `model.config`) and the [`Simulation`] at the inputs' current values.
//! * [`RotorFmu::do_step`] passes the inputs (value at the step start and slope, in SI) to
//!   [`Simulation::set_inputs`] and advances with [`Simulation::advance_to`].
//! * [`RotorFmu::real`] answers the outputs from [`Simulation::outputs`] (cached until the
//!   state changes) and the stress outputs lazily from [`stress_maxima`] (computed on the
//!   first read of a `stress.*` output after the state changed, then cached).
//! * The dynamic state is [`SimState`] in a compact little-endian binary form
//!   ([`encode_state`], [`decode_state`]): bit-identical round trip, size-checked.
//!
//! # `model.config`
//! A non-empty `model.config` names a JSON [`RotorSpec`] (the library's format, e.g.
//! `resources/paper_case.json`); a relative path resolves against the FMU's `resources/`
//! directory, an absolute path is used as is. The file replaces everything the parameters
//! would build: it **overrides** `shaft.*`, `material.*` (the safety factor then uses the
//! lowest `yield_strength` of the file's shafts), `bearing.*`, `gear1.*`, `gear2.*`,
//! `gear.*`, `mesh.model`, `unbalance1.*`, `unbalance2.*` and `load.*` (those parameters are
//! then neither used nor validated). Still used: `input_torque`, `input_speed`,
//! `unbalance.model`, `unbalance.paper_faithful`, `damping.*`, `solver.dt`, `newmark.*`,
//! `ust.*`.
//!
//! # Fixed choices
//! Gear 1 is right hand (gear 2 left hand), ha* = 1, c* = 0.25, no profile shift, centre
//! line ψ = 0 (the paper's; change them through `model.config`). The ISO 6336 low-load
//! correction uses the start value of `input_torque` (its magnitude; 126 N·m if it is 0).
//! `mesh.model` = 2 (table) needs a `mesh_table`, so only a `model.config` file can select it.

use std::path::{Path, PathBuf};

use crate::error::Field;
use crate::fmi::variables::*;
use crate::fmi::{BuildEnv, FmuModel, Inputs, ParameterValues, StepFailure};
use crate::gear::eccentric_mass::UnbalanceModel;
use crate::gear::mesh_stiffness::MeshModel;
use crate::simulation::{
    Inputs as SimInputs, Outputs, SimState, Simulation, SimulationOptions, StepError,
};
use crate::solver::newmark::NewmarkParams;
use crate::spec::{
    BearingSpec, DiskSpec, GearPairSpec, Material, RotorSpec, StageParams, UnbalanceSpec,
};
use crate::strength::criteria::UstParams;
use crate::strength::shaft::{StressMaxima, StressOptions, stress_maxima};

/// rpm → rad/s.
const RPM: f64 = std::f64::consts::PI / 30.0;

/// `stress.safety_factor` when `stress.unified_max` is 0 (an unloaded rotor): the largest
/// finite double instead of +∞, which FMI masters and CSV writers handle badly.
pub const SAFETY_FACTOR_CAP: f64 = f64::MAX;

/// Most internal Newmark steps one fmi2DoStep may take (≈ 30 s of wall time for the
/// paper's case, 176 s simulated at the automatic `solver.dt`); a longer step is refused
/// with fmi2Error instead of appearing to hang the master.
pub const MAX_INTERNAL_STEPS_PER_DOSTEP: f64 = 1e7;

/// Smallest non-zero `solver.dt` [s].
pub const MIN_SOLVER_DT: f64 = 1e-8;

/// Largest `model.config` file read [bytes].
pub const MAX_CONFIG_BYTES: u64 = 16 << 20;

/// Largest `shaft.elements`: 128 (1,548 DOF, the largest size benchmarked) builds in about
/// 1 s (above 780 DOF the natural frequencies come from a Ritz basis; the dense
/// gyroscopic analysis took 24 s there), and its dense static solution and initial
/// acceleration grow with the cube of the size; a restored FMU state may rebuild the
/// model, so larger values are refused rather than stall the master.
pub const MAX_SHAFT_ELEMENTS: i32 = 128;

/// Largest `solver.reduction` (number of modes).
pub const MAX_REDUCTION_MODES: i32 = 1000;

/// Number of `modal.f*` calculated parameters.
const MODAL_COUNT: usize = 10;

/// The rotor model behind the exported FMI symbols.
pub struct RotorFmu {
    sim: Simulation,
    stress_options: StressOptions,
    /// Yield strength for the safety factor [Pa].
    yield_strength: f64,
    /// Outputs of the current state (invalidated by a step or a restore).
    outputs: Option<Outputs>,
    /// Stress maxima of the current state, computed on the first `stress.*` read.
    stress: Option<StressMaxima>,
    // calculated parameters
    mesh_frequency: f64,
    contact_ratio: f64,
    overlap_ratio: f64,
    stiffness_mean: f64,
    modal: [f64; MODAL_COUNT],
}

/// A parameter check's failure message, naming the FMU parameter, its value and the rule.
fn bad(name: &str, value: impl std::fmt::Display, rule: &str) -> String {
    format!("{name} = {value}: {rule}")
}

/// Reads and checks the Real parameters: each accessor names the parameter on failure.
struct Params<'a>(&'a ParameterValues);

impl Params<'_> {
    fn finite(&self, vr: u32, name: &str) -> Result<f64, String> {
        let x = self.0.real(vr);
        if x.is_finite() {
            Ok(x)
        } else {
            Err(bad(name, x, "must be finite"))
        }
    }
    fn positive(&self, vr: u32, name: &str) -> Result<f64, String> {
        let x = self.finite(vr, name)?;
        if x > 0.0 {
            Ok(x)
        } else {
            Err(bad(name, x, "must be positive"))
        }
    }
    fn non_negative(&self, vr: u32, name: &str) -> Result<f64, String> {
        let x = self.finite(vr, name)?;
        if x >= 0.0 {
            Ok(x)
        } else {
            Err(bad(name, x, "must not be negative"))
        }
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
    };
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
            ..paper.gear_pair
        },
        unbalance1: unbalance(VR_UNBALANCE1_MASS, VR_UNBALANCE1_ECCENTRICITY, "unbalance1")?,
        unbalance2: unbalance(VR_UNBALANCE2_MASS, VR_UNBALANCE2_ECCENTRICITY, "unbalance2")?,
        load_stiffness: p.positive(VR_LOAD_TORSIONAL_STIFFNESS, "load.torsional_stiffness")?,
        load_damping: p.non_negative(VR_LOAD_TORSIONAL_DAMPING, "load.torsional_damping")?,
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
        Some(Field::SpeedRatio { .. } | Field::DriveNode) | None => {
            "the rotor built from the parameters"
        }
    }
}

/// "; values set away from their start values: a = 1, b = 2" (parameters and inputs;
/// empty if none): the context of a failure that no single parameter check caught, e.g.
/// a singular mass matrix from an absurd but finite length.
fn changed_parameters(params: &ParameterValues) -> String {
    use crate::fmi::Value;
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

/// Where `model.config` points: absolute as is, relative against the resources directory.
fn config_path(config: &str, resources: Option<&Path>) -> Result<PathBuf, String> {
    let path = Path::new(config);
    if path.is_absolute() {
        return Ok(path.to_path_buf());
    }
    resources.map(|r| r.join(path)).ok_or_else(|| {
        bad(
            "model.config",
            format!("{config:?}"),
            "a relative path needs the FMU's resources directory, and the master gave no usable fmuResourceLocation",
        )
    })
}

/// The specification named by `model.config`.
fn spec_from_config(config: &str, resources: Option<&Path>) -> Result<RotorSpec, String> {
    let path = config_path(config, resources)?;
    // Only a regular file of sensible size: not a directory, FIFO or /dev/zero.
    let meta = std::fs::metadata(&path).map_err(|e| {
        bad(
            "model.config",
            format!("{config:?}"),
            &format!("cannot read {}: {e}", path.display()),
        )
    })?;
    if !meta.is_file() || meta.len() > MAX_CONFIG_BYTES {
        return Err(bad(
            "model.config",
            format!("{config:?}"),
            &format!(
                "{} is not a regular file of at most {MAX_CONFIG_BYTES} bytes",
                path.display()
            ),
        ));
    }
    let text = std::fs::read_to_string(&path).map_err(|e| {
        bad(
            "model.config",
            format!("{config:?}"),
            &format!("cannot read {}: {e}", path.display()),
        )
    })?;
    // serde's message carries the line and column of a malformed file.
    RotorSpec::from_json(&text).map_err(|e| {
        bad(
            "model.config",
            format!("{config:?}"),
            &format!("{}: {e}", path.display()),
        )
    })
}

// The rotor's 34 `fmi2*` C symbols of this package's cdylib.
#[cfg(feature = "rotor-exports")]
crate::export_fmi2!(RotorFmu);

impl FmuModel for RotorFmu {
    const INFO: &'static ModelInfo = &MODEL_INFO;

    fn build(params: &ParameterValues, env: &BuildEnv<'_>) -> Result<Self, String> {
        let p = Params(params);
        let torque = p.finite(VR_INPUT_TORQUE, "input_torque")?;
        let speed_rpm = p.finite(VR_INPUT_SPEED, "input_speed")?;
        let unbalance_code = params.integer(VR_UNBALANCE_MODEL);
        let unbalance_model =
            UnbalanceModel::from_code(i64::from(unbalance_code)).map_err(|_| {
                bad(
                    "unbalance.model",
                    unbalance_code,
                    &format!("unknown code ({})", UnbalanceModel::CODES),
                )
            })?;
        let faithful = params.integer(VR_UNBALANCE_PAPER_FAITHFUL);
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
        let reduction = params.integer(VR_SOLVER_REDUCTION);
        if !(0..=MAX_REDUCTION_MODES).contains(&reduction) {
            return Err(bad(
                "solver.reduction",
                reduction,
                &format!(
                    "must be 0 (full model) or a number of modes in [1, {MAX_REDUCTION_MODES}]"
                ),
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
        let config = params.string(VR_MODEL_CONFIG).trim();
        let spec = if config.is_empty() {
            let nominal = if torque != 0.0 {
                torque.abs()
            } else {
                GearPairSpec::paper().nominal_torque
            };
            let stage = stage_from_parameters(&p, nominal)?;
            let spec = RotorSpec::from_stage(&stage);
            spec.validate()
                .map_err(|e| format!("{}: {e}", parameters_of(e.field())))?;
            spec
        } else {
            spec_from_config(config, env.resources)?
        };
        let yield_strength = spec
            .shafts
            .iter()
            .map(|s| s.material.yield_strength)
            .fold(f64::INFINITY, f64::min);
        let stress_options = StressOptions {
            ust,
            ..StressOptions::default()
        };
        let mut sim = Simulation::new(&spec, options, torque, speed_rpm * RPM).map_err(|e| {
            if config.is_empty() {
                format!(
                    "the simulation cannot be set up: {e}{}",
                    changed_parameters(params)
                )
            } else {
                format!(
                    "the simulation of model.config = {config:?} cannot be set up: {e}{}",
                    changed_parameters(params)
                )
            }
        })?;
        if sim.dt() < MIN_SOLVER_DT {
            return Err(format!(
                "the internal step solver.dt = {:e} s (automatic: 1/20 of the mesh period at \
                 input_speed = {speed_rpm} rpm with gear1.teeth = {}) is below {MIN_SOLVER_DT} s",
                sim.dt(),
                params.integer(VR_GEAR1_TEETH)
            ));
        }
        if env.start_time != 0.0 {
            let mut state = sim.state().clone();
            state.time = env.start_time;
            sim.restore(state)
                .map_err(|e| format!("startTime = {}: {e}", env.start_time))?;
        }
        let (mesh_frequency, contact_ratio, overlap_ratio, stiffness_mean) =
            sim.mesh().map_or((0.0, 0.0, 0.0, 0.0), |m| {
                (
                    m.geometry.mesh_frequency_hz(speed_rpm.abs()),
                    m.geometry.transverse_contact_ratio,
                    m.geometry.overlap_ratio,
                    m.stiffness.mean(),
                )
            });
        let mut modal = [0.0; MODAL_COUNT];
        for (m, f) in modal.iter_mut().zip(sim.natural_frequencies()) {
            *m = *f;
        }
        let mut fmu = RotorFmu {
            sim,
            stress_options,
            yield_strength,
            outputs: None,
            stress: None,
            mesh_frequency,
            contact_ratio,
            overlap_ratio,
            stiffness_mean,
            modal,
        };
        // Finite but absurd parameters (E = 1e300 Pa) can overflow a result: refuse them
        // here, naming the value and the parameters, rather than hand out inf or NaN.
        for v in VARIABLES.iter().filter(|v| {
            v.ty == VarType::Real
                && matches!(
                    v.causality,
                    Causality::Output | Causality::CalculatedParameter
                )
        }) {
            let x = fmu.real(v.vr);
            if !x.is_finite() {
                return Err(format!(
                    "{} = {x} at the start: the rotor built from these values overflows{}",
                    v.name,
                    changed_parameters(params)
                ));
            }
        }
        Ok(fmu)
    }

    fn check_step(&self, _t: f64, h: f64) -> Result<(), String> {
        let steps = (h / self.sim.dt()).ceil();
        if steps > MAX_INTERNAL_STEPS_PER_DOSTEP {
            return Err(format!(
                "it needs {steps:e} internal steps of solver.dt = {:e} s, more than the limit \
                 {MAX_INTERNAL_STEPS_PER_DOSTEP:e} per fmi2DoStep; use shorter communication steps",
                self.sim.dt()
            ));
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, inputs: &Inputs<'_>) -> Result<(), StepFailure> {
        self.invalidate();
        let set = SimInputs {
            torque: inputs.value(VR_INPUT_TORQUE),
            speed: inputs.value(VR_INPUT_SPEED) * RPM,
            torque_rate: inputs.slope(VR_INPUT_TORQUE),
            speed_rate: inputs.slope(VR_INPUT_SPEED) * RPM,
        };
        let fail = |sim: &Simulation, e: StepError| StepFailure {
            time: match e {
                StepError::Diverged { time, .. } | StepError::Singular { time } => time,
                StepError::InvalidStep(_) => sim.state().time,
            },
            message: e.to_string(),
        };
        self.sim.set_inputs(set).map_err(|e| fail(&self.sim, e))?;
        self.sim.advance_to(t + h).map_err(|e| fail(&self.sim, e))
    }

    fn real(&mut self, vr: u32) -> f64 {
        match vr {
            VR_MESH_FREQUENCY => return self.mesh_frequency,
            VR_MESH_CONTACT_RATIO => return self.contact_ratio,
            VR_MESH_OVERLAP_RATIO => return self.overlap_ratio,
            VR_MESH_STIFFNESS_MEAN => return self.stiffness_mean,
            VR_MODAL_F1..=VR_MODAL_F10 => return self.modal[(vr - VR_MODAL_F1) as usize],
            VR_STRESS_VON_MISES_MAX => return self.stress().von_mises.value,
            VR_STRESS_TWIN_SHEAR_MAX => return self.stress().twin_shear.value,
            VR_STRESS_UNIFIED_MAX => return self.stress().unified.value,
            VR_STRESS_TRESCA_MAX => return self.stress().tresca.value,
            VR_STRESS_SAFETY_FACTOR => {
                let s = self.stress().safety_factor(self.yield_strength);
                return if s == f64::INFINITY {
                    SAFETY_FACTOR_CAP
                } else {
                    s
                };
            }
            _ => {}
        }
        let o = self.outputs();
        let bearing = |i: usize, c: usize| o.bearing_forces.get(i).map_or(0.0, |f| f[c]);
        match vr {
            VR_GEAR1_X..=VR_GEAR1_THETA_Z => o.gear1[(vr - VR_GEAR1_X) as usize],
            VR_GEAR2_X..=VR_GEAR2_THETA_Z => o.gear2[(vr - VR_GEAR2_X) as usize],
            VR_BEARING1_FY..=VR_BEARING4_FZ => {
                let k = (vr - VR_BEARING1_FY) as usize;
                bearing(k / 2, k % 2)
            }
            VR_MESH_STIFFNESS => o.mesh_stiffness,
            VR_MESH_FORCE => o.mesh_force,
            VR_MESH_DTE => o.dte,
            VR_OUTPUT_TORQUE => o.output_torque,
            _ => panic!("rotor_fmu: value reference {vr} is not a computed Real"),
        }
    }

    fn real_derivative(&mut self, vr: u32, order: i32) -> Option<f64> {
        if order != 1 {
            return None;
        }
        let o = self.outputs();
        match vr {
            VR_GEAR1_X..=VR_GEAR1_THETA_Z => Some(o.gear1_velocity[(vr - VR_GEAR1_X) as usize]),
            VR_GEAR2_X..=VR_GEAR2_THETA_Z => Some(o.gear2_velocity[(vr - VR_GEAR2_X) as usize]),
            _ => None,
        }
    }

    fn save_state(&self, out: &mut Vec<u8>) {
        encode_state(self.sim.state(), out);
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let n = self.sim.model().dof_count();
        let r = self.sim.reduction().map_or(0, |b| b.r);
        let state = decode_state(bytes, n, r)?;
        self.sim.restore(state).map_err(|e| e.to_string())?;
        self.invalidate();
        Ok(())
    }
}

// The value references are contiguous blocks in the modelDescription; `real` relies on it.
const _: () = {
    assert!(VR_GEAR1_THETA_Z - VR_GEAR1_X == 5);
    assert!(VR_GEAR2_X == VR_GEAR1_THETA_Z + 1 && VR_GEAR2_THETA_Z - VR_GEAR2_X == 5);
    assert!(VR_BEARING1_FY == VR_GEAR2_THETA_Z + 1 && VR_BEARING4_FZ - VR_BEARING1_FY == 7);
    assert!(VR_MODAL_F10 - VR_MODAL_F1 == MODAL_COUNT as u32 - 1);
};

impl RotorFmu {
    /// The simulation (for tests and tools).
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    fn invalidate(&mut self) {
        self.outputs = None;
        self.stress = None;
    }

    fn outputs(&mut self) -> &Outputs {
        self.outputs.get_or_insert_with(|| self.sim.outputs())
    }

    fn stress(&mut self) -> StressMaxima {
        if let Some(s) = self.stress {
            return s;
        }
        let s = stress_maxima(self.sim.model(), &self.sim.state().q, &self.stress_options)
            .unwrap_or_else(|e| panic!("rotor_fmu: stress options validated at build: {e}"));
        self.stress = Some(s);
        s
    }
}

/// Format tag and version of the encoded state ("HGRS", version 2).
const STATE_TAG: [u8; 4] = *b"HGRS";
const STATE_VERSION: u32 = 2;
/// Header: tag, version, DOF count n (u64), reduced coordinates r (u64); then 8 scalars;
/// then q, q̇, q̈ (n each) and η, η̇, η̈ (r each).
const STATE_HEADER: usize = 4 + 4 + 8 + 8;
const STATE_SCALARS: usize = 9;

/// Size in bytes of the encoded state of an `n`-DOF model with `r` reduced coordinates.
pub fn encoded_state_len(n: usize, r: usize) -> usize {
    STATE_HEADER + 8 * (STATE_SCALARS + 3 * n + 3 * r)
}

/// Appends `state` in the FMU's binary form: `"HGRS"`, version u32 = 2, n u64, r u64, then
/// f64 time, driver_angle, last_step, torque, speed, torque_rate, speed_rate, u64 steps, f64 gyro_speed,
/// then q, q̇, q̈ (n f64 each) and the reduced η, η̇, η̈ (r each, r = 0 without a modal
/// reduction); all little endian, every float by its bits (exact).
pub fn encode_state(state: &SimState, out: &mut Vec<u8>) {
    // Exhaustive destructuring: a new SimState field does not compile until it is encoded.
    let SimState {
        time,
        q,
        qd,
        qdd,
        driver_angle,
        inputs,
        steps,
        last_step,
        modal,
        gyro_speed,
    } = state;
    let n = q.len();
    let r = modal.len() / 3;
    out.reserve(encoded_state_len(n, r));
    out.extend_from_slice(&STATE_TAG);
    out.extend_from_slice(&STATE_VERSION.to_le_bytes());
    out.extend_from_slice(&(n as u64).to_le_bytes());
    out.extend_from_slice(&(r as u64).to_le_bytes());
    for x in [
        *time,
        *driver_angle,
        *last_step,
        inputs.torque,
        inputs.speed,
        inputs.torque_rate,
        inputs.speed_rate,
    ] {
        out.extend_from_slice(&x.to_le_bytes());
    }
    out.extend_from_slice(&steps.to_le_bytes());
    out.extend_from_slice(&gyro_speed.to_le_bytes());
    for v in [q, qd, qdd, modal] {
        for x in v {
            out.extend_from_slice(&x.to_le_bytes());
        }
    }
}

/// Decodes [`encode_state`]'s bytes of an `n`-DOF model with `r` reduced coordinates;
/// wrong tag, version, DOF count, reduction or size is an error naming what differs.
pub fn decode_state(bytes: &[u8], n: usize, r: usize) -> Result<SimState, String> {
    let expected = encoded_state_len(n, r);
    if bytes.len() < STATE_HEADER {
        return Err(format!(
            "rotor state has {} bytes, expected {expected}",
            bytes.len()
        ));
    }
    if bytes[..4] != STATE_TAG {
        return Err("rotor state: bad tag (not a HelicalGearRotor state)".into());
    }
    let word = |i: usize| -> [u8; 8] { bytes[i..i + 8].try_into().expect("8 bytes") };
    let version = u32::from_le_bytes(bytes[4..8].try_into().expect("4 bytes"));
    if version != STATE_VERSION {
        return Err(format!(
            "rotor state version {version}, this FMU reads version {STATE_VERSION}"
        ));
    }
    let dofs = u64::from_le_bytes(word(8));
    if dofs != n as u64 {
        return Err(format!(
            "rotor state of a {dofs}-DOF model, this model has {n} DOF"
        ));
    }
    let reduced = u64::from_le_bytes(word(16));
    if reduced != r as u64 {
        return Err(format!(
            "rotor state with {reduced} reduced coordinates, this model has {r} \
             (solver.reduction differs)"
        ));
    }
    if bytes.len() != expected {
        return Err(format!(
            "rotor state has {} bytes, expected {expected} for {n} DOF",
            bytes.len()
        ));
    }
    let f = |k: usize| f64::from_le_bytes(word(STATE_HEADER + 8 * k));
    // Scalar 7 is the u64 step count.
    if let Some(k) = (0..STATE_SCALARS).find(|&k| k != 7 && !f(k).is_finite()) {
        return Err(format!("rotor state: scalar {k} is not finite"));
    }
    let vec = |first: usize| -> Vec<f64> { (0..n).map(|i| f(first + i)).collect() };
    Ok(SimState {
        time: f(0),
        driver_angle: f(1),
        last_step: f(2),
        inputs: SimInputs {
            torque: f(3),
            speed: f(4),
            torque_rate: f(5),
            speed_rate: f(6),
        },
        steps: u64::from_le_bytes(word(STATE_HEADER + 8 * 7)),
        q: vec(STATE_SCALARS),
        qd: vec(STATE_SCALARS + n),
        qdd: vec(STATE_SCALARS + 2 * n),
        modal: (0..3 * r).map(|i| f(STATE_SCALARS + 3 * n + i)).collect(),
        gyro_speed: f(8),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::BuildEnv;

    fn env() -> BuildEnv<'static> {
        BuildEnv {
            resources: None,
            start_time: 0.0,
            stop_time: None,
            tolerance: None,
        }
    }

    fn stepped_model() -> RotorFmu {
        let mut m =
            RotorFmu::build(&ParameterValues::from_start_values(&MODEL_INFO), &env()).unwrap();
        let items = [
            crate::fmi::Input {
                vr: VR_INPUT_TORQUE,
                value: 130.0,
                slope: 50.0,
            },
            crate::fmi::Input {
                vr: VR_INPUT_SPEED,
                value: 10_000.0,
                slope: 0.0,
            },
        ];
        let inputs = Inputs {
            t0: 0.0,
            items: &items,
        };
        m.do_step(0.0, 1e-4, &inputs).unwrap();
        m
    }

    #[test]
    fn state_bytes_round_trip_bit_identically() {
        let m = stepped_model();
        let mut bytes = Vec::new();
        m.save_state(&mut bytes);
        let n = m.sim.model().dof_count();
        assert_eq!(bytes.len(), encoded_state_len(n, 0));
        let decoded = decode_state(&bytes, n, 0).unwrap();
        assert_eq!(&decoded, m.sim.state());
        let mut again = Vec::new();
        encode_state(&decoded, &mut again);
        assert_eq!(again, bytes);
    }

    #[test]
    fn wrong_state_bytes_are_refused_with_a_message() {
        let mut m = stepped_model();
        let mut bytes = Vec::new();
        m.save_state(&mut bytes);
        let e = m.restore_state(&bytes[..bytes.len() - 8]).unwrap_err();
        assert!(e.contains("bytes, expected"), "{e}");
        let e = m.restore_state(&bytes[..10]).unwrap_err();
        assert!(e.contains("expected"), "{e}");
        let mut other = bytes.clone();
        other[0] = b'X';
        assert!(m.restore_state(&other).unwrap_err().contains("tag"));
        let mut other = bytes.clone();
        other[8] ^= 1;
        assert!(m.restore_state(&other).unwrap_err().contains("DOF"));
        let mut other = bytes.clone();
        other[STATE_HEADER..STATE_HEADER + 8].copy_from_slice(&f64::NAN.to_le_bytes());
        assert!(m.restore_state(&other).unwrap_err().contains("not finite"));
        m.restore_state(&bytes).unwrap();
    }

    #[test]
    fn model_switch_descriptions_quote_the_codes() {
        for (name, codes) in [
            ("mesh.model", MeshModel::CODES),
            ("unbalance.model", UnbalanceModel::CODES),
        ] {
            let v = variable_by_name(name).unwrap();
            assert!(
                v.description.contains(codes),
                "modelDescription.xml: the description of {name} must quote {codes:?}"
            );
        }
    }

    #[test]
    fn unloaded_rotor_has_the_capped_safety_factor() {
        let mut p = ParameterValues::from_start_values(&MODEL_INFO);
        p.set(VR_INPUT_TORQUE, crate::fmi::Value::Real(0.0));
        p.set(VR_UNBALANCE_MODEL, crate::fmi::Value::Integer(0));
        let mut m = RotorFmu::build(&p, &env()).unwrap();
        assert_eq!(m.real(VR_STRESS_UNIFIED_MAX), 0.0);
        assert_eq!(m.real(VR_STRESS_SAFETY_FACTOR), SAFETY_FACTOR_CAP);
    }
}
