//! The adapter between the generic FMI layer (`fmi_export`) and the rotor physics: the
//! only module that knows both the FMU's variable names (`VR_*`, generated from
//! `modelDescription/modelDescription.xml`) and the library's types.
//!
//! * [`RotorFmu::build`] validates every parameter (the message names the FMU parameter and
//!   its value, in the FMU's units), maps them to [`StageParams`](crate::StageParams), [`SimulationOptions`](crate::SimulationOptions) and
//!   [`StressOptions`] (rpm → rad/s, deg → rad), builds the [`RotorSpec`](crate::RotorSpec) (or reads it from
//!   `model.config`) and the [`Simulation`] at the inputs' current values.
//! * [`RotorFmu::do_step`] passes the inputs (value at the step start and slope, in SI) to
//!   [`Simulation::set_inputs`] and advances with [`Simulation::advance_to`].
//! * [`RotorFmu::real`] maps each computed variable to its quantity (`outputs.rs`) and
//!   answers it from the library's [`Monitor`] (the outputs, the shaft stress, the tooth
//!   stresses, each formed once per state on the first read), calculated parameters from
//!   the start; a safety factor of +∞ becomes [`SAFETY_FACTOR_CAP`].
//! * The dynamic state is [`SimState`](crate::simulation::SimState) in a compact little-endian binary form
//!   ([`encode_state`], [`decode_state`], `state.rs`): bit-identical round trip. The
//!   rollback of a failed step does without the bytes: `checkpoint` copies the solver's own
//!   state into vectors kept from step to step ([`Simulation::checkpoint`]: the path's own
//!   coordinates, nothing formed), `rollback` puts it back.
//!
//! The parameter checks are `params.rs`, `model.config` is `config.rs`, the map from
//! value references to quantities `outputs.rs`, the variable table `variables.rs`.
//!
mod config;
mod outputs;
mod params;
mod state;
pub mod variables;

pub use config::MAX_CONFIG_BYTES;
pub use params::{MAX_LOAD_FACTOR, MAX_REDUCTION_MODES, MAX_SHAFT_ELEMENTS, MIN_SOLVER_DT};
pub use state::{decode_state, encode_state, encoded_state_len};

use config::spec_from_config;
use outputs::{Criterion, MODAL_COUNT, Quantity, quantity};
use params::{
    Params, changed_parameters, rotor_from_parameters, simulation_options, tooth_strength,
};
use variables::*;

use crate::monitor::Monitor;
use crate::simulation::{Checkpoint, Inputs as SimInputs, Simulation, StepError};
use crate::strength::shaft::StressOptions;
use fmi_export::{BuildEnv, FmuModel, Inputs, ParameterValues, StepFailure};

/// rpm → rad/s.
const RPM: f64 = std::f64::consts::PI / 30.0;

/// `stress.safety_factor` when `stress.unified_max` is 0 and `stress.fatigue_safety` when
/// nothing is loaded (an unloaded rotor): the largest finite double instead of +∞, which
/// FMI masters and CSV writers handle badly.
pub const SAFETY_FACTOR_CAP: f64 = f64::MAX;

/// A safety factor as an output: +∞ (nothing loaded) becomes [`SAFETY_FACTOR_CAP`].
fn capped(n: f64) -> f64 {
    if n == f64::INFINITY {
        SAFETY_FACTOR_CAP
    } else {
        n
    }
}

/// Most internal Newmark steps one fmi2DoStep may take (≈ 30 s of wall time for the
/// paper's case, 176 s simulated at the automatic `solver.dt`); a longer step is refused
/// with fmi2Error instead of appearing to hang the master.
pub const MAX_INTERNAL_STEPS_PER_DOSTEP: f64 = 1e7;

/// The rotor model behind the exported FMI symbols.
pub struct RotorFmu {
    /// The simulation with what it reports of its state (outputs, stresses).
    monitor: Monitor,
    /// The state at the start of the current communication step (the rollback of a
    /// failed one); its vectors are reused from step to step.
    checkpoint: Checkpoint,
    // calculated parameters
    mesh_frequency: f64,
    contact_ratio: f64,
    overlap_ratio: f64,
    stiffness_mean: f64,
    modal: [f64; MODAL_COUNT],
}

// The rotor's 34 `fmi2*` and 75 `fmi3*` C symbols of this package's cdylib: one library
// behind HelicalGearRotor.fmu (2.0) and HelicalGearRotor-fmi3.fmu (3.0).
fmi_export::export_fmi2!(RotorFmu);
fmi_export::export_fmi3!(RotorFmu);

impl FmuModel for RotorFmu {
    const INFO: &'static ModelInfo = &MODEL_INFO;

    fn build(params: &ParameterValues, env: &BuildEnv<'_>) -> Result<Self, String> {
        let p = Params(params);
        let torque = p.finite(VR_INPUT_TORQUE, "input_torque")?;
        let speed_rpm = p.finite(VR_INPUT_SPEED, "input_speed")?;
        let (options, ust) = simulation_options(&p)?;
        let config = params.string(VR_MODEL_CONFIG).trim();
        let spec = if config.is_empty() {
            rotor_from_parameters(&p, torque)?
        } else {
            spec_from_config(config, env.resources)?
        };
        let stress_options = StressOptions {
            ust,
            ..StressOptions::default()
        };
        let load_torque = p.finite(VR_LOAD_TORQUE, "load_torque")?;
        let inputs = SimInputs {
            torque,
            speed: speed_rpm * RPM,
            load_torque,
            ..SimInputs::default()
        };
        let mut sim = Simulation::with_inputs(&spec, options, inputs).map_err(|e| {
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
        let rating = tooth_strength(&p)?;
        let mut checkpoint = Checkpoint::default();
        sim.checkpoint(&mut checkpoint);
        let monitor = Monitor::new(sim, &stress_options, rating)
            .map_err(|e| format!("the stress evaluation cannot be set up: {e}"))?;
        let mut fmu = RotorFmu {
            monitor,
            checkpoint,
            mesh_frequency,
            contact_ratio,
            overlap_ratio,
            stiffness_mean,
            modal,
        };
        // Finite but absurd parameters (E = 1e300 Pa) can overflow a result: refuse them
        // here, naming the value and the parameters, rather than hand out inf or NaN.
        // The damping ratios are ratios (finite by construction) and formed on first read.
        for v in VARIABLES.iter().filter(|v| {
            v.ty == VarType::Real
                && matches!(
                    v.causality,
                    Causality::Output | Causality::CalculatedParameter
                )
                && !matches!(quantity(v.vr), Some(Quantity::DampingRatio(_)))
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
        let sim = self.monitor.simulation();
        let dt = sim.step_limit(h);
        let steps = (h / dt).ceil();
        if steps > MAX_INTERNAL_STEPS_PER_DOSTEP {
            return Err(format!(
                "it needs {steps:e} internal steps of {dt:e} s (solver.dt {:e} s at this \
                 speed), more than the limit {MAX_INTERNAL_STEPS_PER_DOSTEP:e} per DoStep; \
                 use shorter communication steps",
                sim.dt()
            ));
        }
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, inputs: &Inputs<'_>) -> Result<(), StepFailure> {
        let set = SimInputs {
            torque: inputs.value(VR_INPUT_TORQUE),
            speed: inputs.value(VR_INPUT_SPEED) * RPM,
            torque_rate: inputs.slope(VR_INPUT_TORQUE),
            speed_rate: inputs.slope(VR_INPUT_SPEED) * RPM,
            load_torque: inputs.value(VR_LOAD_TORQUE),
            load_torque_rate: inputs.slope(VR_LOAD_TORQUE),
        };
        let fail = |sim: &Simulation, e: StepError| StepFailure {
            time: match e {
                StepError::Diverged { time, .. } | StepError::Singular { time } => time,
                StepError::InvalidStep(_) => sim.state().time,
            },
            message: e.to_string(),
        };
        let sim = self.monitor.simulation_mut();
        sim.set_inputs(set).map_err(|e| fail(sim, e))?;
        sim.advance_to(t + h).map_err(|e| fail(sim, e))
    }

    fn real(&mut self, vr: u32) -> f64 {
        let q = quantity(vr)
            .unwrap_or_else(|| panic!("rotor_fmu: value reference {vr} is not a computed Real"));
        let m = &mut self.monitor;
        match q {
            Quantity::MeshFrequency => self.mesh_frequency,
            Quantity::ContactRatio => self.contact_ratio,
            Quantity::OverlapRatio => self.overlap_ratio,
            Quantity::StiffnessMean => self.stiffness_mean,
            Quantity::NaturalFrequency(k) => self.modal[k],
            // 0 past the modes there are, or where the damped analysis refuses the model.
            Quantity::DampingRatio(k) => m.start_damping_ratios().get(k).copied().unwrap_or(0.0),
            Quantity::Stress(c) => {
                let s = m.shaft_stress().maxima;
                match c {
                    Criterion::VonMises => s.von_mises.value,
                    Criterion::TwinShear => s.twin_shear.value,
                    Criterion::Unified => s.unified.value,
                    Criterion::Tresca => s.tresca.value,
                }
            }
            Quantity::SafetyFactor => capped(m.safety_factor()),
            Quantity::FatigueSafety => capped(m.shaft_stress().fatigue_safety),
            Quantity::ContactStress => m.contact_stress(),
            Quantity::MeshForcePeak => m.simulation().mesh_force_peak(),
            Quantity::DynamicFactor => m.dynamic_factor(),
            Quantity::ContactSafety => capped(m.contact_safety()),
            Quantity::MeshContact => m.simulation().mesh_contact(),
            Quantity::RootStress(gear) => m.root_stress()[gear],
            Quantity::BendingSafety(gear) => capped(m.bending_safety(gear)),
            Quantity::Gear { gear, dof } => {
                let o = m.outputs();
                if gear == 0 {
                    o.gear1[dof]
                } else {
                    o.gear2[dof]
                }
            }
            Quantity::BearingForce { bearing, axis } => {
                let o = m.outputs();
                o.bearing_forces.get(bearing).map_or(0.0, |f| f[axis])
            }
            Quantity::MeshStiffness => m.outputs().mesh_stiffness,
            Quantity::MeshForce => m.outputs().mesh_force,
            Quantity::TransmissionError => m.outputs().dte,
            Quantity::OutputTorque => m.outputs().output_torque,
            Quantity::DriveSpeed => m.outputs().drive_speed / RPM,
            Quantity::LoadSpeed => m.outputs().load_speed / RPM,
            Quantity::DriveTorque => m.outputs().drive_torque,
        }
    }

    fn take_warnings(&mut self) -> Vec<String> {
        self.monitor.take_warnings()
    }

    fn real_derivative(&mut self, vr: u32, order: i32) -> Option<f64> {
        match (quantity(vr)?, order) {
            (Quantity::Gear { gear, dof }, 1) => {
                let o = self.monitor.outputs();
                Some(if gear == 0 {
                    o.gear1_velocity[dof]
                } else {
                    o.gear2_velocity[dof]
                })
            }
            _ => None,
        }
    }

    fn save_state(&self, out: &mut Vec<u8>) {
        encode_state(self.monitor.simulation().state(), out);
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), String> {
        let sim = self.monitor.simulation_mut();
        let n = sim.model().dof_count();
        let r = sim.reduction().map_or(0, |b| b.r);
        let state = decode_state(bytes, n, r)?;
        sim.restore(state).map_err(|e| e.to_string())
    }

    /// Copies the state into `self.checkpoint` (no encoding; no allocation after the
    /// first step); `buf` stays unused.
    fn checkpoint(&mut self, _buf: &mut Vec<u8>) {
        self.monitor.simulation().checkpoint(&mut self.checkpoint);
    }

    fn rollback(&mut self, _buf: &[u8]) -> Result<(), String> {
        self.monitor
            .simulation_mut()
            .rollback(&self.checkpoint)
            .map_err(|e| e.to_string())
    }
}

impl RotorFmu {
    /// The simulation (for tests and tools).
    pub fn simulation(&self) -> &Simulation {
        self.monitor.simulation()
    }
}

#[cfg(test)]
mod tests {
    use super::state::STATE_HEADER;
    use super::*;
    use crate::gear::eccentric_mass::UnbalanceModel;
    use crate::spec::mesh_model::MeshModel;
    use fmi_export::BuildEnv;

    fn stepped_model() -> RotorFmu {
        let mut m = RotorFmu::build(
            &ParameterValues::from_start_values(&MODEL_INFO),
            &BuildEnv::default(),
        )
        .unwrap();
        let items = [
            fmi_export::Input {
                vr: VR_INPUT_TORQUE,
                value: 130.0,
                slope: 50.0,
            },
            fmi_export::Input {
                vr: VR_INPUT_SPEED,
                value: 10_000.0,
                slope: 0.0,
            },
            fmi_export::Input {
                vr: VR_LOAD_TORQUE,
                value: 40.0,
                slope: -20.0,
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
        let n = m.monitor.simulation().model().dof_count();
        assert_eq!(bytes.len(), encoded_state_len(n, 0));
        let decoded = decode_state(&bytes, n, 0).unwrap();
        assert_eq!(&decoded, m.monitor.simulation().state());
        let mut again = Vec::new();
        encode_state(&decoded, &mut again);
        assert_eq!(again, bytes);
    }

    #[test]
    fn rollback_returns_to_the_checkpoint_bit_identically() {
        for reduction in [0, 40] {
            let mut p = ParameterValues::from_start_values(&MODEL_INFO);
            p.set(VR_SOLVER_REDUCTION, fmi_export::Value::Integer(reduction));
            let mut m = RotorFmu::build(&p, &BuildEnv::default()).unwrap();
            let items = [
                fmi_export::Input {
                    vr: VR_INPUT_TORQUE,
                    value: 126.0,
                    slope: 0.0,
                },
                fmi_export::Input {
                    vr: VR_INPUT_SPEED,
                    value: 10_000.0,
                    slope: 0.0,
                },
                fmi_export::Input {
                    vr: VR_LOAD_TORQUE,
                    value: 0.0,
                    slope: 0.0,
                },
            ];
            let inputs = Inputs {
                t0: 0.0,
                items: &items,
            };
            m.do_step(0.0, 1e-4, &inputs).unwrap();
            let mut unused = Vec::new();
            m.checkpoint(&mut unused);
            let start = m.monitor.simulation().state().clone();
            m.do_step(1e-4, 1e-4, &inputs).unwrap();
            let stepped = m.monitor.simulation().state().clone();
            m.rollback(&unused).unwrap();
            assert!(unused.is_empty(), "the rotor keeps its own copy");
            assert_eq!(
                m.monitor.simulation().state(),
                &start,
                "reduction {reduction}"
            );
            m.do_step(1e-4, 1e-4, &inputs).unwrap();
            assert_eq!(
                m.monitor.simulation().state(),
                &stepped,
                "reduction {reduction}"
            );
        }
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
    fn every_category_the_layer_uses_is_declared() {
        let missing = fmi_export::logging::undeclared_categories(&MODEL_INFO);
        assert!(
            missing.is_empty(),
            "modelDescription.xml must declare <Category name=...> for {missing:?}"
        );
    }

    #[test]
    fn parameter_values_start_from_the_model_description() {
        let p = ParameterValues::from_start_values(&MODEL_INFO);
        assert_eq!(p.real(VR_INPUT_TORQUE), 126.0);
        assert_eq!(p.real(VR_INPUT_SPEED), 10000.0);
        assert_eq!(p.integer(VR_SHAFT_ELEMENTS), 8);
        assert_eq!(p.string(VR_MODEL_CONFIG), "");
        assert!(p.get(VR_GEAR1_X).is_none(), "outputs are not knowns");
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
        p.set(VR_INPUT_TORQUE, fmi_export::Value::Real(0.0));
        p.set(VR_UNBALANCE_MODEL, fmi_export::Value::Integer(0));
        let mut m = RotorFmu::build(&p, &BuildEnv::default()).unwrap();
        assert_eq!(m.real(VR_STRESS_UNIFIED_MAX), 0.0);
        assert_eq!(m.real(VR_STRESS_SAFETY_FACTOR), SAFETY_FACTOR_CAP);
        assert_eq!(m.real(VR_STRESS_FATIGUE_SAFETY), SAFETY_FACTOR_CAP);
    }
}
