//! Setting the simulation up: the assembled model in the solver's DOF order, the natural
//! frequencies of the coupled system, the Rayleigh band (paper eq. 33–34), the automatic
//! internal step, the path (full, reduced or dense reference) and the start: static equilibrium under the
//! initial torque and the consistent initial acceleration (docs/model.md#time-integration).

use std::cell::OnceCell;

use super::constant::{Constant, solver_order};
use super::drive::Drive;
use super::fast::FullPath;
use super::integrator::Integrator;
use super::outputs;
use super::reduced::ReducedPath;
use super::reduced_model::{self, ReducedModel, attachment_dofs};
use super::reference::DensePath;
use super::state::{Inputs, Scalars};
use super::validity::Validity;
use super::varying::Unbalance;
use super::{InitialCondition, SetupError, Simulation, SimulationOptions, SolverKind, System};
use crate::analysis::modal::{DENSE_MODAL_DOF, complex_modes, undamped_modes};
use crate::checks::Rule;
use crate::dof::{self, global_dof};
use crate::error::AnalysisError;
use crate::gear::eccentric_mass::{EccentricMass, NODE_DOFS, UnbalanceModel};
use crate::solver::banded::BlockBand;
use crate::solver::modal_reduction::{ReductionBasis, Structure, reduction_basis};
use crate::spec::{DriveMode, RotorSpec};
use crate::structure::RotorModel;
use crate::structure::rayleigh::Rayleigh;

/// Full models up to [`DENSE_MODAL_DOF`] report the natural frequencies of the dense
/// gyroscopic analysis; larger ones those of a Ritz basis of this many modes plus the
/// attachment vectors (the lowest ten agree with the dense analysis to its own round-off,
/// ≈ 1e-8 at the lowest mode).
const RITZ_FREQUENCY_MODES: usize = 60;

impl Simulation {
    /// Assemble, resolve the automatic options, and place the state at t = 0 with the
    /// given initial inputs (torque \[N·m\], speed \[rad/s\]; no load torque).
    pub fn new(
        spec: &RotorSpec,
        options: SimulationOptions,
        torque: f64,
        speed: f64,
    ) -> Result<Self, SetupError> {
        let inputs = Inputs {
            torque,
            speed,
            ..Inputs::default()
        };
        Self::with_inputs(spec, options, inputs)
    }

    /// [`Simulation::new`] with all initial inputs and their rates: the static start holds
    /// the inertial load of the frame's acceleration `speed_rate` (a run-up that starts
    /// accelerating starts without a transient; the torque-driven mode takes the train's
    /// own acceleration instead).
    pub fn with_inputs(
        spec: &RotorSpec,
        options: SimulationOptions,
        inputs: Inputs,
    ) -> Result<Self, SetupError> {
        let speed = inputs.speed;
        validate(&options, &inputs)?;
        let model = RotorModel::new(spec)?;
        let n = model.dof_count();
        let unbalances = unbalances(spec, options.unbalance_model);
        let dynamic = options.unbalance_model == UnbalanceModel::Dynamic;
        let mut m0_dense = model.mass.clone();
        if dynamic {
            for u in &unbalances {
                let cm = u.mass.constant_mass();
                for (a, &local) in NODE_DOFS.iter().enumerate() {
                    let d = global_dof(u.node, local);
                    m0_dense[(d, d)] += cm[(a, a)];
                }
            }
        }
        // Rayleigh damping αM + βK has the sparsity of M and K: the layout needs no C yet.
        let (perm, sizes) = solver_order(spec);
        let mats = [
            m0_dense.as_ref(),
            model.damping.as_ref(),
            model.gyroscopic.as_ref(),
            model.stiffness.as_ref(),
        ];
        // The constant structure never couples the chains; if a specification did, fall
        // back to one band per shaft in node-major order.
        let (perm, layout) = match BlockBand::layout(&mats, &perm, &sizes) {
            Some(l) => (perm, l),
            None => {
                let id: Vec<usize> = (0..n).collect();
                let sizes: Vec<usize> = (0..spec.shafts.len())
                    .map(|s| dof::NODE_DOF * (spec.shafts[s].elements.len() + 1))
                    .collect();
                let l = BlockBand::layout(&mats, &id, &sizes).ok_or(SetupError::Invalid {
                    field: "model",
                    value: 0.0,
                    reason: "the constant matrices couple the two shafts",
                })?;
                (id, l)
            }
        };
        let mut iperm = vec![0; n];
        for (k, &m) in perm.iter().enumerate() {
            iperm[m] = k;
        }
        let band = |a: &faer::Mat<f64>| BlockBand::from_dense(a.as_ref(), &perm, &layout);
        let mesh_idx = model
            .mesh
            .as_ref()
            .map_or([0; 12], |m| m.dofs.map(|d| iperm[d]));
        let ecc_idx: Vec<[usize; 4]> = unbalances
            .iter()
            .map(|u| NODE_DOFS.map(|a| iperm[global_dof(u.node, a)]))
            .collect();
        let drive_dof = global_dof(spec.drive_node, dof::THETA_X);
        let drive = Drive::new(spec, &model.mass, &m0_dense, &iperm);
        let m0 = band(&m0_dense);
        let k0 = band(&model.stiffness);
        let g = band(&model.gyroscopic);
        let frequencies = Frequencies::new(
            &model,
            &options,
            speed,
            (&m0_dense, &m0, &k0, &g),
            &mesh_idx,
            &iperm,
        )?;
        let mesh_freq = |omega: f64| {
            model
                .mesh
                .as_ref()
                .map_or(0.0, |m| m.z1 * omega.abs() / std::f64::consts::TAU)
        };
        let rayleigh = rayleigh_band(&options, &frequencies.rest, mesh_freq(speed))?;
        let dt = if options.dt > 0.0 {
            options.dt
        } else {
            // 1/20 of the mesh period at the start speed, floored at 1,000 rpm.
            let f = mesh_freq(speed.abs().max(1000.0 * std::f64::consts::TAU / 60.0));
            if f > 0.0 { 1.0 / (20.0 * f) } else { 1e-4 }
        };
        let c0_dense = model.constant_damping(&rayleigh);
        let c0 = band(&c0_dense);
        let rank =
            usize::from(model.mesh.is_some()) + if dynamic { 3 * unbalances.len() } else { 0 };
        // The one choice of the path (`integrator.rs`).
        let integrator: Box<dyn Integrator> = match frequencies.basis {
            Some((basis, g_r)) => {
                let v: Vec<f64> = model
                    .mesh
                    .as_ref()
                    .map_or(vec![], |m| m.v.iter().copied().collect());
                let reduced = ReducedModel::new(
                    basis,
                    g_r,
                    &k0,
                    &c0,
                    &drive.solver,
                    model.mesh.as_ref().map(|_| (&mesh_idx[..], &v[..])),
                    &ecc_idx,
                    dynamic,
                );
                Box::new(ReducedPath::new(reduced, ecc_idx.len()))
            }
            None if options.solver == SolverKind::DenseReference => Box::new(DensePath::new(n)),
            None => {
                let col0 = usize::from(model.mesh.is_some());
                Box::new(FullPath::new(n, rank, col0, unbalances.len()))
            }
        };
        let mut sim = Simulation {
            sys: System {
                constant: Constant {
                    perm,
                    iperm,
                    layout,
                    m0,
                    c0,
                    g,
                    k0,
                    m0_dense,
                    c0_dense,
                    mesh_idx,
                    ecc_idx,
                    drive_dof,
                },
                output_dofs: outputs::output_dofs(&model.spec),
                model,
                options,
                unbalances,
                drive,
            },
            dt,
            rayleigh,
            natural_frequencies: frequencies.at_speed,
            integrator,
            scalars: Scalars {
                inputs,
                gyro_speed: speed,
                ..Scalars::default()
            },
            physical: OnceCell::new(),
            validity: Validity {
                centre_distance: None,
                rotation: (0.0, 1),
            },
            warnings: Vec::new(),
            dt_warned: false,
            contact_work: Default::default(),
        };
        sim.start()?;
        // Before any step the peak is the initial force.
        sim.scalars.mesh_force_peak = sim.mesh_force().abs();
        Ok(sim)
    }

    /// Static displacement (model order) under a drive torque with the mean mesh
    /// stiffness, no unbalance: (K + k̄_n v vᵀ) q = F.
    pub fn static_solution(&self, torque: f64) -> Result<Vec<f64>, AnalysisError> {
        self.sys.static_solution(torque)
    }

    /// The initial state: static equilibrium under the initial inputs (or rest; in the
    /// torque-driven mode the quasi-static state of the accelerating train), then the
    /// consistent acceleration.
    fn start(&mut self) -> Result<(), SetupError> {
        // The static (or quasi-static) state under the initial inputs: the start, and what
        // the validity of the configuration is judged on.
        let inputs = self.scalars.inputs;
        let place = self.sys.options.initial == InitialCondition::Static;
        let statics = self.integrator.start(&self.sys, &inputs, place)?;
        self.validity = Validity::of(&self.sys.model, &statics);
        self.warnings = self.validity.warnings(&self.sys.model);
        // The torque-driven frame starts with the train's acceleration uᵀF / J0.
        let drive = &self.sys.drive;
        if drive.mode == DriveMode::Torque {
            self.scalars.inputs.speed_rate = drive.rigid_load(&self.scalars.inputs) / drive.inertia;
        }
        self.physical.take();
        // With backlash the contact state is the one the start's deflection lies in.
        if let Some(m) = self.sys.model.mesh.as_ref().filter(|m| m.has_backlash()) {
            let (d, _) = self.mesh_deflection();
            self.scalars.contact = m.backlash.state_of(d);
        }
        // q̈(0) (η̈(0) with a reduction) from M q̈ = F − C q̇ − K q at the current state.
        self.integrator
            .start_acceleration(&self.sys, &self.scalars)?;
        self.physical.take();
        Ok(())
    }
}

/// The options and initial inputs a simulation can start from.
fn validate(options: &SimulationOptions, inputs: &Inputs) -> Result<(), SetupError> {
    options.newmark.validate()?;
    for (field, v, rule) in [
        ("input_torque", inputs.torque, Rule::Finite),
        ("input_speed", inputs.speed, Rule::Finite),
        ("load_torque", inputs.load_torque, Rule::Finite),
        ("input_torque rate", inputs.torque_rate, Rule::Finite),
        ("input_speed rate", inputs.speed_rate, Rule::Finite),
        ("load_torque rate", inputs.load_torque_rate, Rule::Finite),
        ("solver.dt", options.dt, Rule::NonNegative),
        ("damping.ratio", options.damping_ratio, Rule::NonNegative),
        ("damping.f_i", options.damping_f_i, Rule::NonNegative),
        ("damping.f_j", options.damping_f_j, Rule::NonNegative),
        ("divergence_limit", options.divergence_limit, Rule::Positive),
    ] {
        rule.check(v).map_err(|reason| SetupError::Invalid {
            field,
            value: v,
            reason,
        })?;
    }
    Ok(())
}

/// The unbalances the unbalance model uses (none for [`UnbalanceModel::None`]).
fn unbalances(spec: &RotorSpec, model: UnbalanceModel) -> Vec<Unbalance> {
    if model == UnbalanceModel::None {
        return vec![];
    }
    spec.unbalances
        .iter()
        .map(|u| Unbalance {
            mass: EccentricMass {
                mass: u.mass,
                eccentricity: u.eccentricity,
                phase: u.phase,
            },
            node: u.node,
            ratio: spec.speed_ratio(spec.shaft_of_node(u.node).unwrap_or(0)),
        })
        .collect()
}

/// Natural frequencies of the coupled system (mean mesh) \[Hz\]: at rest for the Rayleigh
/// band, and with the gyroscopic terms at the start speed (`modal.f*`); with a reduction
/// those of the reduced system, whose basis is kept (no O(n³) analysis). Large full models
/// take theirs from a Ritz basis as well: the dense gyroscopic analysis is O(n³), 3 s at
/// 780 DOF, 24 s at 1,548.
struct Frequencies {
    /// The reduction basis and TᵀGT, with a reduction.
    basis: Option<(ReductionBasis, Vec<f64>)>,
    rest: Vec<f64>,
    at_speed: Vec<f64>,
}

impl Frequencies {
    fn new(
        model: &RotorModel,
        options: &SimulationOptions,
        speed: f64,
        (m0_dense, m0, k0, g): (&faer::Mat<f64>, &BlockBand, &BlockBand, &BlockBand),
        mesh_idx: &[usize; 12],
        iperm: &[usize],
    ) -> Result<Self, AnalysisError> {
        let n = model.dof_count();
        let spec = &model.spec;
        let ritz_modes = if options.reduction > 0 {
            options.reduction
        } else if n > DENSE_MODAL_DOF {
            RITZ_FREQUENCY_MODES
        } else {
            0
        };
        if ritz_modes > 0 {
            let v: Vec<f64> = model
                .mesh
                .as_ref()
                .map_or(vec![], |m| m.v.iter().copied().collect());
            let structure = Structure {
                n,
                m0,
                k0,
                mesh: model
                    .mesh
                    .as_ref()
                    .map(|m| (&mesh_idx[..], &v[..], m.mean_normal_stiffness())),
            };
            let attach = attachment_dofs(spec, iperm);
            let basis = reduction_basis(&structure, ritz_modes, &attach)?;
            let g_r = reduced_model::project(g, &basis);
            let (rest, at_speed) = reduced_model::frequencies(&basis, &g_r, speed)?;
            let basis = (options.reduction > 0).then_some((basis, g_r));
            Ok(Frequencies {
                basis,
                rest,
                at_speed,
            })
        } else {
            let k_coupled = &model.stiffness + model.mean_mesh_stiffness();
            let modes = undamped_modes(m0_dense.as_ref(), k_coupled.as_ref())?;
            let spin = |d: usize| {
                let r = spec.speed_ratio(model.shaft_of_dof(d)) * speed.signum();
                if r < 0.0 { -1.0 } else { 1.0 }
            };
            let gyro = &model.gyroscopic * faer::Scale(speed);
            let at_speed =
                complex_modes(m0_dense.as_ref(), k_coupled.as_ref(), gyro.as_ref(), spin)?
                    .iter()
                    .map(|m| m.frequency_hz)
                    .collect();
            Ok(Frequencies {
                basis: None,
                rest: modes.frequencies_hz(),
                at_speed,
            })
        }
    }
}

/// Rayleigh coefficients over the band (f_i, f_j): the options' values, or automatic — the
/// first natural frequency at rest, and the mesh frequency `mesh_hz` at the start speed
/// (20 f_i at standstill).
fn rayleigh_band(
    options: &SimulationOptions,
    rest: &[f64],
    mesh_hz: f64,
) -> Result<Rayleigh, AnalysisError> {
    Rayleigh::automatic(
        options.damping_ratio,
        options.damping_f_i,
        options.damping_f_j,
        rest.first().copied(),
        mesh_hz,
    )
}
