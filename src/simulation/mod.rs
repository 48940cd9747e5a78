//! Time simulation of the geared rotor: Newmark-β on
//!   (M + M_u(t)) q̈ + (C + ΩG + c_m v vᵀ + C_u(t)) q̇ + (K + k(t) v vᵀ + K_u(t)) q = F(t) + F_u(t)
//! (paper eq. 32 with the mesh coupling of Section 3 and the eccentric element of 2.2).
//!
//! Fast path, in Newmark's acceleration form (Hughes, *The Finite Element Method*, §9.1):
//! with the predictors q̃ = q + Δt q̇ + Δt²(½ − β) q̈ and ṽ = q̇ + Δt(1 − γ) q̈,
//!   (M + γΔt C + βΔt² K) q̈_{n+1} = F − C ṽ − K q̃   (all at t_{n+1}).
//! The constant part M*0 = M + γΔt (C + ΩG) + βΔt² K splits, in the solver's DOF order (per
//! shaft: lateral y, z, θy, θz node by node; then axial; then torsion), into independent
//! bands (half-widths 7, 1, 1) factored once per (Δt, Ω_c); the state is kept in that
//! order. Everything that varies in time lives on a fixed basis
//! B = [v, e_y, e_z, e_θx of each unbalanced gear]: M*(t) = M*0 + B S(t) Bᵀ,
//! S = βΔt²·diag(k_n(t) + a1 c_n, 3×3 eccentric blocks). With Z = M*0⁻¹ B and BᵀZ
//! precomputed at factorization, each step is one banded solve y0 = M*0⁻¹ f and the
//! Woodbury correction q̈ = y0 − Z (I + S BᵀZ)⁻¹ S Bᵀ y0 (r ≤ 7): two banded products, no
//! allocation, no re-assembly. A speed Ω within 2 % of the factorization's Ω_c keeps it:
//! the gyroscopic difference (Ω − Ω_c) G q̇_{n+1} is iterated out to round-off.
//!
//! Reduced path (`options.reduction` = m > 0, `simulation/reduced.rs`): the same step on
//! q = T η with the basis of [`crate::solver::modal_reduction`]; its cost per step does not depend
//! on n.
//!
//! Dense reference: re-forms M, C, K and F of the whole system every step from the dense
//! global matrices and the full eccentric terms, and LU-factors K̄ (faer, the paper's
//! algorithm). It shares no solver code with the fast path and is its oracle.

use std::cell::OnceCell;

use faer::Mat;
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::dof::{self, global_dof};
use crate::error::{AnalysisError, SpecError};
use crate::gear::eccentric_mass::{DOF_THETA_X, EccentricMass, NODE_DOFS, UnbalanceModel};
use crate::gear::mesh::GearMesh;
use crate::solver::banded::{BlockBand, BlockBandLu, BlockLayout};
use crate::solver::modal_reduction::{Structure, reduction_basis};
use crate::solver::newmark::{NewmarkConstants, NewmarkParams};
use crate::spec::RotorSpec;
use crate::structure::RotorModel;
use crate::structure::load_coupling::coupling_torque;
use crate::structure::modal::{complex_modes, undamped_modes};
use crate::structure::rayleigh::Rayleigh;

mod reduced;
use reduced::Reduced;

/// Which linear solver advances the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum SolverKind {
    /// Banded LU of the constant part + Woodbury update of the time-varying part.
    Fast,
    /// Dense LU of the full effective matrix every step (reference, slow).
    DenseReference,
}

/// Where the simulation starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum InitialCondition {
    /// q = q̇ = 0.
    Rest,
    /// Static equilibrium under the initial torque with the mean mesh stiffness, q̇ = 0.
    Static,
}

/// Modelling and solver choices (the FMU's parameters besides the rotor specification).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimulationOptions {
    /// Largest internal step [s]; 0 = automatic: 1/20 of the mesh period at the start speed
    /// (at least 1,000 rpm).
    pub dt: f64,
    pub newmark: NewmarkParams,
    /// Rayleigh damping ratio λ [-].
    pub damping_ratio: f64,
    /// Rayleigh band f_i, f_j [Hz]; 0 = automatic (first natural frequency of the coupled
    /// system; mesh frequency at the start speed, or 20 f_i at standstill).
    pub damping_f_i: f64,
    pub damping_f_j: f64,
    pub unbalance_model: UnbalanceModel,
    /// Keep the paper's spurious K_u(θx, θx) = m_u e² Θ̇² term.
    pub paper_faithful: bool,
    pub solver: SolverKind,
    pub initial: InitialCondition,
    /// A displacement or rotation beyond this [m or rad] counts as divergence.
    pub divergence_limit: f64,
    /// Modal reduction: 0 = the full finite-element model; m ≥ 1 = the lowest m modes of
    /// the constant structure plus static attachment vectors at the gear, drive, bearing
    /// and load-coupling DOFs ([`crate::solver::modal_reduction`]), the time-varying mesh and
    /// eccentric terms applied exactly in the reduced coordinates.
    #[serde(default)]
    pub reduction: usize,
}

impl Default for SimulationOptions {
    fn default() -> Self {
        SimulationOptions {
            dt: 0.0,
            newmark: NewmarkParams::default(),
            damping_ratio: 0.02,
            damping_f_i: 0.0,
            damping_f_j: 0.0,
            unbalance_model: UnbalanceModel::Dynamic,
            paper_faithful: false,
            solver: SolverKind::Fast,
            initial: InitialCondition::Static,
            divergence_limit: 1e3,
            reduction: 0,
        }
    }
}

/// Inputs at the state's time, with their rates for ramping within a step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Drive torque at the drive node [N·m].
    pub torque: f64,
    /// Driver speed Ω [rad/s].
    pub speed: f64,
    /// dT/dt [N·m/s].
    pub torque_rate: f64,
    /// dΩ/dt [rad/s²] (also the nominal angular acceleration of the eccentric element).
    pub speed_rate: f64,
}

/// The complete dynamic state (serializable for FMU state save/restore).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SimState {
    /// Time [s].
    pub time: f64,
    /// Displacements q, velocities q̇, accelerations q̈ (n each).
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
    /// Driver rotation angle φ1 = ∫Ω dt [rad].
    pub driver_angle: f64,
    pub inputs: Inputs,
    /// Internal steps taken.
    pub steps: u64,
    /// Internal step size of the last `advance_to` [s] (reused when a master's rounding
    /// makes the next communication step differ from it by < 1e-9).
    pub last_step: f64,
    /// With a modal reduction: the reduced coordinates η, η̇, η̈ (r each; q = T η is
    /// derived from them); empty for the full model.
    #[serde(default)]
    pub modal: Vec<f64>,
    /// Speed Ω_c [rad/s] at which the fast path's effective matrix is factorized; it is
    /// kept while the speed stays within 2 % of it (the difference is iterated out), and
    /// is part of the state so that a restored state continues bit-identically.
    #[serde(default)]
    pub gyro_speed: f64,
}

/// A failed step: the state before it is kept.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StepError {
    #[error("diverged at t = {time} s (step {step}): {reason}")]
    Diverged {
        time: f64,
        step: u64,
        reason: String,
    },
    #[error("singular effective matrix at t = {time} s")]
    Singular { time: f64 },
    #[error("invalid step: {0}")]
    InvalidStep(String),
}

/// A failure to set the simulation up.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SetupError {
    #[error(transparent)]
    Spec(#[from] SpecError),
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    #[error("{field} = {value}: {reason}")]
    Invalid {
        field: &'static str,
        value: f64,
        reason: &'static str,
    },
}

/// Full models up to this many DOF (64 elements per shaft) report the natural frequencies
/// of the dense gyroscopic analysis; larger ones those of a Ritz basis of
/// [`RITZ_FREQUENCY_MODES`] modes plus the attachment vectors (the lowest ten agree with
/// the dense analysis to its own round-off, ≈ 1e-8 at the lowest mode).
const DENSE_MODAL_DOF: usize = 780;
const RITZ_FREQUENCY_MODES: usize = 60;

/// A factorization made at speed Ω_c serves speeds within this fraction of max(|Ω_c|,
/// [`GYRO_FLOOR`]); the difference (Ω − Ω_c)·G q̇_{n+1} is then iterated out exactly
/// (see `fast_increment`), so a speed ramp does not refactor every step.
const GYRO_BAND: f64 = 0.02;
const GYRO_FLOOR: f64 = 100.0;
/// Fixed-point iterations allowed before the step is redone with a factorization at Ω.
const GYRO_ITERATIONS: usize = 8;

/// Fixed-point iteration x ← g(x) of the gyroscopic correction: `g(x, out)` writes the
/// next iterate into `out`; stops when two iterates agree to 1e-14 of their largest entry,
/// after at most [`GYRO_ITERATIONS`] rounds. `x` ends as the last iterate; `Ok(false)` if
/// it did not settle.
fn gyro_fixed_point(
    x: &mut Vec<f64>,
    scratch: &mut Vec<f64>,
    mut g: impl FnMut(&[f64], &mut [f64]) -> Result<(), StepError>,
) -> Result<bool, StepError> {
    for _ in 0..GYRO_ITERATIONS {
        g(x, scratch)?;
        let (mut diff, mut size) = (0.0f64, 0.0f64);
        for (a, b) in x.iter().zip(scratch.iter()) {
            diff = diff.max((a - b).abs());
            size = size.max(b.abs());
        }
        std::mem::swap(x, scratch);
        if diff <= 1e-14 * size {
            return Ok(true);
        }
    }
    Ok(false)
}

/// The factorization speed for a step at Ω: the state's Ω_c while Ω stays within
/// [`GYRO_BAND`] of it, else Ω itself.
fn gyro_reference(omega_c: f64, omega: f64) -> f64 {
    if (omega - omega_c).abs() <= GYRO_BAND * omega_c.abs().max(GYRO_FLOOR) {
        omega_c
    } else {
        omega
    }
}

/// An unbalance on a gear node.
#[derive(Debug, Clone, Copy)]
struct Unbalance {
    mass: EccentricMass,
    node: usize,
    /// Spin of its shaft per unit driver speed.
    ratio: f64,
}

impl Unbalance {
    /// The torsion angle θx of the gear in the state `q`, about which the dynamic element
    /// is linearized (0 for the other models). The paper linearizes about θx = 0; its
    /// slender shafts twist the driver ≈ 1.1 rad under the static tooth load, far outside
    /// small angles, while a twist only turns the mass: linearizing about the current twist
    /// keeps |F_u| = m e Θ̇² whatever the static deflection.
    fn reference_twist(&self, model: UnbalanceModel, q: &[f64]) -> f64 {
        if model == UnbalanceModel::Dynamic {
            q[global_dof(self.node, dof::THETA_X)]
        } else {
            0.0
        }
    }

    /// The eccentric mass with its phase advanced by the reference twist.
    fn linearized(&self, twist: f64) -> EccentricMass {
        EccentricMass {
            phase: self.mass.phase + twist,
            ..self.mass
        }
    }
}

/// The factorization of M*0 for one (Δt, Ω) with its Woodbury precomputations.
#[derive(Debug, Clone)]
struct FastCache {
    dt: f64,
    omega: f64,
    lu: BlockBandLu,
    /// C0 + ΩG (solver order) for the load.
    c_eff: BlockBand,
    /// Z = M*0⁻¹ B, column-major n × r (solver order).
    z: Vec<f64>,
    /// Rows [lo, hi) outside which column j of Z is exactly zero: an eccentric column only
    /// reaches its own shaft's lateral or torsional chain (the chains are solved apart).
    z_rows: Vec<(usize, usize)>,
    /// BᵀZ, r × r column-major.
    btz: Vec<f64>,
}

/// Preallocated work vectors of the fast step.
#[derive(Debug, Clone)]
struct Work {
    /// Predictors q̃, ṽ in solver order (the next q, q̇ at the end of a fast step).
    qt: Vec<f64>,
    vt: Vec<f64>,
    q: Vec<f64>,
    rhs: Vec<f64>,
    qd: Vec<f64>,
    qdd: Vec<f64>,
    s: Vec<f64>,
    cap: Vec<f64>,
    bty: Vec<f64>,
    x: Vec<f64>,
    /// Per unbalance: (θ̃x, ṽθx, θx now) in, the load on (x, y, z, θx) out.
    ecc_state: Vec<[f64; 3]>,
    ecc_loads: Vec<[f64; 4]>,
    /// The load at the factorization's speed and the next iterate of the gyroscopic
    /// correction (solver order).
    f0: Vec<f64>,
    next: Vec<f64>,
    /// The factorization speed Ω_c the last step used.
    gyro_speed: f64,
}

/// Outputs at the current state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub time: f64,
    /// Displacements (x, y, z, θx, θy, θz) of the gear nodes [m, rad].
    pub gear1: [f64; 6],
    pub gear2: [f64; 6],
    /// Their velocities [m/s, rad/s].
    pub gear1_velocity: [f64; 6],
    pub gear2_velocity: [f64; 6],
    /// Force each bearing carries (K_b q + C_b q̇) on (y, z) [N], in spec order.
    pub bearing_forces: Vec<[f64; 2]>,
    /// Mesh stiffness k_t(t), transverse plane [N/m].
    pub mesh_stiffness: f64,
    /// Dynamic normal tooth force k_n δ_n + c_n δ̇_n [N].
    pub mesh_force: f64,
    /// Dynamic transmission error δ_t [m].
    pub dte: f64,
    /// Torque through the load coupling, positive in the sense of the shaft's rotation [N·m].
    pub output_torque: f64,
    /// Driver rotation angle [rad] and speed [rad/s].
    pub driver_angle: f64,
    pub speed: f64,
}

/// The geared-rotor simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    model: RotorModel,
    options: SimulationOptions,
    dt: f64,
    rayleigh: Rayleigh,
    /// Natural frequencies of the coupled system at rest (mean mesh) [Hz].
    natural_frequencies: Vec<f64>,
    /// Solver order: `perm[k]` is the model DOF at solver index k; `iperm` the inverse.
    perm: Vec<usize>,
    iperm: Vec<usize>,
    layout: BlockLayout,
    m0: BlockBand,
    c0: BlockBand,
    g: BlockBand,
    k0: BlockBand,
    /// Dense M0 (with the constant eccentric masses), for diagnostics.
    m0_dense: Mat<f64>,
    /// Solver indices of the mesh DOFs and of each unbalance's (x, y, z, θx).
    mesh_idx: [usize; 12],
    ecc_idx: Vec<[usize; 4]>,
    /// Dense C0 (Rayleigh + discrete dampers) for the reference path.
    c0_dense: Mat<f64>,
    unbalances: Vec<Unbalance>,
    drive_dof: usize,
    /// Basis size r and the global DOFs of the eccentric columns.
    rank: usize,
    state: SimState,
    caches: Vec<FastCache>,
    factorizations: u64,
    work: Work,
    /// The reduced-coordinate solver (options.reduction > 0).
    reduced: Option<Box<Reduced>>,
    /// With a reduction, the physical state q = T η, derived on demand.
    physical: OnceCell<SimState>,
}

impl Simulation {
    /// Assemble, resolve the automatic options, and place the state at t = 0 with the
    /// given initial inputs (torque [N·m], speed [rad/s]).
    pub fn new(
        spec: &RotorSpec,
        options: SimulationOptions,
        torque: f64,
        speed: f64,
    ) -> Result<Self, SetupError> {
        options.newmark.validate()?;
        for (field, v) in [
            ("input_torque", torque),
            ("input_speed", speed),
            ("solver.dt", options.dt),
            ("damping.ratio", options.damping_ratio),
            ("damping.f_i", options.damping_f_i),
            ("damping.f_j", options.damping_f_j),
            ("divergence_limit", options.divergence_limit),
        ] {
            if !v.is_finite() {
                return Err(SetupError::Invalid {
                    field,
                    value: v,
                    reason: "must be finite",
                });
            }
        }
        for (field, v) in [
            ("solver.dt", options.dt),
            ("damping.ratio", options.damping_ratio),
            ("damping.f_i", options.damping_f_i),
            ("damping.f_j", options.damping_f_j),
        ] {
            if v < 0.0 {
                return Err(SetupError::Invalid {
                    field,
                    value: v,
                    reason: "must not be negative",
                });
            }
        }
        if options.divergence_limit <= 0.0 {
            return Err(SetupError::Invalid {
                field: "divergence_limit",
                value: options.divergence_limit,
                reason: "must be positive",
            });
        }
        let model = RotorModel::new(spec)?;
        let n = model.dof_count();
        let unbalances: Vec<Unbalance> = match options.unbalance_model {
            UnbalanceModel::None => vec![],
            _ => spec
                .unbalances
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
                .collect(),
        };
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
                    .map(|s| 6 * (spec.shafts[s].elements.len() + 1))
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
        let band = |a: &Mat<f64>| BlockBand::from_dense(a.as_ref(), &perm, &layout);
        let mesh_idx = model
            .mesh
            .as_ref()
            .map_or([0; 12], |m| m.dofs.map(|d| iperm[d]));
        let ecc_idx: Vec<[usize; 4]> = unbalances
            .iter()
            .map(|u| NODE_DOFS.map(|a| iperm[global_dof(u.node, a)]))
            .collect();
        let drive_dof = global_dof(spec.drive_node, dof::THETA_X);
        let m0 = band(&m0_dense);
        let k0 = band(&model.stiffness);
        let g = band(&model.gyroscopic);
        // Natural frequencies of the coupled system (mean mesh): at rest for the Rayleigh
        // band, and with the gyroscopic terms at the start speed (MODEL.md's modal.f*);
        // with a reduction, those of the reduced system (no O(n³) analysis).
        // Large full models take their frequencies from a Ritz basis as well (the dense
        // gyroscopic analysis is O(n³): 3 s at 780 DOF, 24 s at 1,548).
        let ritz_modes = if options.reduction > 0 {
            options.reduction
        } else if n > DENSE_MODAL_DOF {
            RITZ_FREQUENCY_MODES
        } else {
            0
        };
        let (basis, rest_frequencies, natural_frequencies) = if ritz_modes > 0 {
            let v: Vec<f64> = model
                .mesh
                .as_ref()
                .map_or(vec![], |m| m.v.iter().copied().collect());
            let structure = Structure {
                n,
                m0: &m0,
                k0: &k0,
                mesh: model
                    .mesh
                    .as_ref()
                    .map(|m| (&mesh_idx[..], &v[..], m.mean_normal_stiffness())),
            };
            let attach = attachment_dofs(spec, &iperm);
            let basis = reduction_basis(&structure, ritz_modes, &attach)?;
            let g_r = reduced::project(&g, &basis);
            let (rest, at_speed) = reduced::frequencies(&basis, &g_r, speed)?;
            let kept = (options.reduction > 0).then_some((basis, g_r));
            (kept, rest, at_speed)
        } else {
            let k_coupled = &model.stiffness + model.mean_mesh_stiffness();
            let modes = undamped_modes(m0_dense.as_ref(), k_coupled.as_ref())?;
            let spin = |d: usize| {
                let r = spec.speed_ratio(model.shaft_of_dof(d)) * speed.signum();
                if r < 0.0 { -1.0 } else { 1.0 }
            };
            let gyro = &model.gyroscopic * faer::Scale(speed);
            let at_speed: Vec<f64> =
                complex_modes(m0_dense.as_ref(), k_coupled.as_ref(), gyro.as_ref(), spin)?
                    .iter()
                    .map(|m| m.frequency_hz)
                    .collect();
            (None, modes.frequencies_hz(), at_speed)
        };
        let two_pi = 2.0 * std::f64::consts::PI;
        let mesh_freq = |omega: f64| {
            model
                .mesh
                .as_ref()
                .map_or(0.0, |m| m.z1 * omega.abs() / two_pi)
        };
        let f_i = if options.damping_f_i > 0.0 {
            options.damping_f_i
        } else {
            rest_frequencies.first().copied().unwrap_or(1.0)
        };
        let f_j = if options.damping_f_j > 0.0 {
            options.damping_f_j
        } else if mesh_freq(speed) > 0.0 {
            mesh_freq(speed)
        } else {
            20.0 * f_i
        };
        let rayleigh = Rayleigh::from_band(options.damping_ratio, two_pi * f_i, two_pi * f_j)?;
        let dt = if options.dt > 0.0 {
            options.dt
        } else {
            let f = mesh_freq(speed.abs().max(1000.0 * two_pi / 60.0));
            if f > 0.0 { 1.0 / (20.0 * f) } else { 1e-4 }
        };
        let c0_dense =
            rayleigh.matrix(model.mass.as_ref(), model.stiffness.as_ref()) + &model.damping;
        let c0 = band(&c0_dense);
        let rank =
            usize::from(model.mesh.is_some()) + if dynamic { 3 * unbalances.len() } else { 0 };
        let reduced = basis.map(|(basis, g_r)| {
            let v: Vec<f64> = model
                .mesh
                .as_ref()
                .map_or(vec![], |m| m.v.iter().copied().collect());
            Box::new(Reduced::new(
                basis,
                g_r,
                &k0,
                &c0,
                iperm[drive_dof],
                model.mesh.as_ref().map(|_| (&mesh_idx[..], &v[..])),
                &ecc_idx,
                dynamic,
            ))
        });
        let inputs = Inputs {
            torque,
            speed,
            torque_rate: 0.0,
            speed_rate: 0.0,
        };
        let (full_n, modal_n) = match &reduced {
            Some(red) => (0, 3 * red.size()),
            None => (n, 0),
        };
        let mut sim = Simulation {
            m0,
            c0,
            g,
            k0,
            m0_dense,
            c0_dense,
            perm,
            iperm,
            layout,
            mesh_idx,
            ecc_idx,
            model,
            options,
            dt,
            rayleigh,
            natural_frequencies,
            drive_dof,
            rank,
            state: SimState {
                time: 0.0,
                q: vec![0.0; full_n],
                qd: vec![0.0; full_n],
                qdd: vec![0.0; full_n],
                driver_angle: 0.0,
                inputs,
                steps: 0,
                last_step: 0.0,
                modal: vec![0.0; modal_n],
                gyro_speed: speed,
            },
            caches: Vec::new(),
            factorizations: 0,
            work: Work {
                qt: vec![0.0; n],
                vt: vec![0.0; n],
                q: vec![0.0; n],
                rhs: vec![0.0; n],
                qd: vec![0.0; n],
                qdd: vec![0.0; n],
                s: vec![0.0; rank * rank],
                cap: vec![0.0; rank * rank],
                bty: vec![0.0; rank],
                x: vec![0.0; rank],
                ecc_state: vec![[0.0; 3]; unbalances.len()],
                ecc_loads: vec![[0.0; 4]; unbalances.len()],
                f0: vec![0.0; n],
                next: vec![0.0; n],
                gyro_speed: speed,
            },
            unbalances,
            reduced,
            physical: OnceCell::new(),
        };
        if sim.options.initial == InitialCondition::Static {
            match &sim.reduced {
                None => sim.state.q = permute(&sim.static_solution(torque)?, &sim.perm),
                Some(red) => {
                    let eta = red.static_coordinates(torque)?;
                    sim.state.modal[..eta.len()].copy_from_slice(&eta);
                }
            }
        }
        sim.physical.take();
        let acc = sim.consistent_acceleration()?;
        match &sim.reduced {
            None => sim.state.qdd = permute(&acc, &sim.perm),
            Some(red) => {
                let r = red.size();
                sim.state.modal[2 * r..].copy_from_slice(&acc);
            }
        }
        sim.physical.take();
        Ok(sim)
    }

    /// Static displacement under a drive torque with the mean mesh stiffness, no unbalance:
    /// (K + k̄_n v vᵀ) q = F.
    pub fn static_solution(&self, torque: f64) -> Result<Vec<f64>, AnalysisError> {
        let n = self.model.dof_count();
        let k = &self.model.stiffness + self.model.mean_mesh_stiffness();
        let mut f = Mat::<f64>::zeros(n, 1);
        f[(self.drive_dof, 0)] = torque;
        solve_dense(k, f)
    }

    /// q̈(0) (η̈(0) with a reduction) from M q̈ = F − C q̇ − K q at the current state.
    fn consistent_acceleration(&self) -> Result<Vec<f64>, AnalysisError> {
        let st = &self.state;
        let physical = self.state();
        let (sys, q, qd) = match &self.reduced {
            None => (
                self.dense_system(st.driver_angle, &st.inputs, &physical.q),
                col(&physical.q),
                col(&physical.qd),
            ),
            Some(red) => {
                let r = red.size();
                (
                    red.system(self, st.driver_angle, &st.inputs, &st.modal[..r]),
                    col(&st.modal[..r]),
                    col(&st.modal[r..2 * r]),
                )
            }
        };
        let rhs = col(&sys.f) - &sys.c * &qd - &sys.k * &q;
        solve_dense(sys.m, rhs)
    }

    pub fn model(&self) -> &RotorModel {
        &self.model
    }

    pub fn options(&self) -> &SimulationOptions {
        &self.options
    }

    /// The internal step actually used [s] (resolved from `options.dt`).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    pub fn rayleigh(&self) -> Rayleigh {
        self.rayleigh
    }

    /// Undamped natural frequencies of the coupled system (mean mesh) at the start speed,
    /// gyroscopic terms included [Hz], ascending, rigid modes excluded: of the dense
    /// analysis for full models up to 780 DOF, otherwise of the reduced system (the
    /// reduction's, or a 60-mode Ritz basis) — the higher ones then approximate.
    pub fn natural_frequencies(&self) -> &[f64] {
        &self.natural_frequencies
    }

    /// The state in model order. The solver keeps it in its own order (full model) or in
    /// reduced coordinates, q = T η (with a reduction): the model-order q, q̇, q̈ are formed
    /// on the first call after a change (O(n), O(n r)); the steps never permute.
    pub fn state(&self) -> &SimState {
        self.physical.get_or_init(|| match &self.reduced {
            None => {
                let st = &self.state;
                let model = |v: &[f64]| {
                    let mut out = vec![0.0; v.len()];
                    for (&m, &x) in self.perm.iter().zip(v) {
                        out[m] = x;
                    }
                    out
                };
                SimState {
                    q: model(&st.q),
                    qd: model(&st.qd),
                    qdd: model(&st.qdd),
                    modal: vec![],
                    ..*st
                }
            }
            Some(red) => red.physical(&self.state, &self.perm),
        })
    }

    /// The state for a change (drops the derived physical state).
    fn state_mut(&mut self) -> &mut SimState {
        self.physical.take();
        &mut self.state
    }

    /// The modal reduction's basis (None for the full model).
    pub fn reduction(&self) -> Option<&crate::solver::modal_reduction::ReductionBasis> {
        self.reduced.as_ref().map(|r| r.basis())
    }

    /// Number of factorizations of K̄0 so far (fast path).
    pub fn factorizations(&self) -> u64 {
        self.reduced
            .as_ref()
            .map_or(self.factorizations, |r| r.factorizations())
    }

    /// Replace the state (e.g. an FMU state restore). The vectors must have n entries;
    /// with a reduction, a state carrying its 3r reduced coordinates is taken as is (exact
    /// round trip), one with only q, q̇, q̈ is projected: η = TᵀM0 q.
    pub fn restore(&mut self, mut state: SimState) -> Result<(), StepError> {
        let n = self.model.dof_count();
        let finite = state.time.is_finite()
            && state.driver_angle.is_finite()
            && state.gyro_speed.is_finite()
            && state
                .q
                .iter()
                .chain(&state.qd)
                .chain(&state.qdd)
                .chain(&state.modal)
                .all(|v| v.is_finite());
        let full = state.q.len() == n && state.qd.len() == n && state.qdd.len() == n;
        let ok = match &self.reduced {
            None => full && state.modal.is_empty(),
            Some(red) => {
                let r = red.size();
                if state.modal.len() == 3 * r {
                    true
                } else if full && state.modal.is_empty() {
                    state.modal = red.project(&state, &self.m0, &self.iperm);
                    true
                } else {
                    false
                }
            }
        };
        if !ok || !finite {
            let r = self.reduced.as_ref().map_or(0, |red| red.size());
            return Err(StepError::InvalidStep(format!(
                "state does not fit this model ({n} DOF, {r} reduced coordinates, finite values)"
            )));
        }
        if self.reduced.is_some() {
            state.q.clear();
            state.qd.clear();
            state.qdd.clear();
        } else {
            state.q = permute(&state.q, &self.perm);
            state.qd = permute(&state.qd, &self.perm);
            state.qdd = permute(&state.qdd, &self.perm);
        }
        *self.state_mut() = state;
        Ok(())
    }

    /// Set the inputs at the current time; the rates ramp them within the coming steps.
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), StepError> {
        let all = [
            inputs.torque,
            inputs.speed,
            inputs.torque_rate,
            inputs.speed_rate,
        ];
        if all.iter().any(|v| !v.is_finite()) {
            return Err(StepError::InvalidStep(format!(
                "inputs must be finite: {inputs:?}"
            )));
        }
        self.state_mut().inputs = inputs;
        Ok(())
    }

    /// Advance to `t_end` with equal internal steps ≤ dt that land exactly on it. On error
    /// the state is the one before the failing internal step.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), StepError> {
        let span = t_end - self.state.time;
        if !span.is_finite() || span < 0.0 {
            return Err(StepError::InvalidStep(format!(
                "cannot advance from t = {} to {t_end}",
                self.state.time
            )));
        }
        if span == 0.0 {
            return Ok(());
        }
        let steps = (span / self.dt * (1.0 - 1e-12)).ceil().max(1.0) as u64;
        let mut h = span / steps as f64;
        // Communication points t + H computed by a master differ from H by rounding; reuse
        // the previous internal step (and its factorization) when it matches to 1e-9.
        if (h - self.state.last_step).abs() <= 1e-9 * self.state.last_step {
            h = self.state.last_step;
        }
        self.state_mut().last_step = h;
        for k in 0..steps {
            self.step(h)?;
            if k + 1 == steps {
                self.state_mut().time = t_end;
            }
        }
        Ok(())
    }

    /// One Newmark step of size h [s].
    pub fn step(&mut self, h: f64) -> Result<(), StepError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(StepError::InvalidStep(format!("step size {h}")));
        }
        self.physical.take();
        let st = &self.state;
        let inp = st.inputs;
        let next = Inputs {
            torque: inp.torque + inp.torque_rate * h,
            speed: inp.speed + inp.speed_rate * h,
            ..inp
        };
        let angle = st.driver_angle + inp.speed * h + 0.5 * inp.speed_rate * h * h;
        let nc = NewmarkConstants::new(h, self.options.newmark);
        let time = st.time + h;
        let step_no = st.steps + 1;
        let gyro_speed = if let Some(mut red) = self.reduced.take() {
            let result = red.advance(self, &nc, angle, &next, time, step_no);
            if result.is_ok() {
                red.swap_state(&mut self.state.modal);
            }
            let used = red.gyro_speed();
            self.reduced = Some(red);
            result?;
            used
        } else {
            let result = self.full_step(&nc, angle, &next, time, step_no);
            // The dense reference reads the model-order state: drop what it derived.
            self.physical.take();
            result?;
            self.work.gyro_speed
        };
        let st = self.state_mut();
        st.gyro_speed = gyro_speed;
        st.time = time;
        st.driver_angle = angle;
        st.inputs = next;
        st.steps = step_no;
        Ok(())
    }

    /// One step of the full model (state in solver order): q, q̇, q̈ updated or, on
    /// failure, left as they were.
    fn full_step(
        &mut self,
        nc: &NewmarkConstants,
        angle: f64,
        next: &Inputs,
        time: f64,
        step_no: u64,
    ) -> Result<(), StepError> {
        match self.options.solver {
            // The new state lands in (work.qt, work.vt, work.rhs).
            SolverKind::Fast => self.fast_increment(nc, angle, next)?,
            SolverKind::DenseReference => {
                let dq = self.dense_increment(nc, angle, next)?;
                let st = self.state().clone();
                let w = &mut self.work;
                w.q.copy_from_slice(&st.q);
                w.qd.copy_from_slice(&st.qd);
                w.qdd.copy_from_slice(&st.qdd);
                nc.update(&mut w.q, &mut w.qd, &mut w.qdd, &dq);
                for (k, &m) in self.perm.iter().enumerate() {
                    w.qt[k] = w.q[m];
                    w.vt[k] = w.qd[m];
                    w.rhs[k] = w.qdd[m];
                }
            }
        }
        let w = &mut self.work;
        let limit = self.options.divergence_limit;
        check_divergence(&w.qt, &w.vt, &w.rhs, &self.perm, limit, time, step_no)?;
        let st = &mut self.state;
        std::mem::swap(&mut st.q, &mut w.qt);
        std::mem::swap(&mut st.qd, &mut w.vt);
        std::mem::swap(&mut st.qdd, &mut w.rhs);
        Ok(())
    }

    /// Nominal rotation, speed and acceleration of an unbalance's gear.
    fn nominal(u: &Unbalance, angle: f64, inputs: &Inputs) -> (f64, f64, f64) {
        (
            u.ratio * angle,
            u.ratio * inputs.speed,
            u.ratio * inputs.speed_rate,
        )
    }

    fn mesh_phase(&self, angle: f64) -> f64 {
        self.model
            .mesh
            .as_ref()
            .map_or(0.0, |m| m.mesh_phase(angle))
    }

    /// Fast path: the next q, q̇, q̈ (solver order) into `work.qt`, `work.vt`, `work.rhs`.
    ///
    /// With a factorization at Ω_c ≠ Ω (a speed ramp), the step solves
    /// M*(t) q̈ = f(Ω_c) − ΔΩ·G (ṽ + γΔt q̈), ΔΩ = Ω − Ω_c, by the fixed point
    /// q̈_{k+1} = M*(t)⁻¹ (f(Ω_c) − ΔΩ G ṽ − γΔt ΔΩ G q̈_k), contracting by
    /// ≈ γΔt|ΔΩ|·‖M⁻¹G‖ ≪ 1, until the iterates agree to 1e-14; if they do not within
    /// [`GYRO_ITERATIONS`], the step is redone with a factorization at Ω.
    fn fast_increment(
        &mut self,
        nc: &NewmarkConstants,
        angle: f64,
        next: &Inputs,
    ) -> Result<(), StepError> {
        let omega_c = gyro_reference(self.state.gyro_speed, next.speed);
        self.fast_increment_at(nc, angle, next, omega_c)
    }

    fn fast_increment_at(
        &mut self,
        nc: &NewmarkConstants,
        angle: f64,
        next: &Inputs,
        omega_c: f64,
    ) -> Result<(), StepError> {
        self.work.gyro_speed = omega_c;
        let exact = omega_c == next.speed;
        let ci = self.cache_index(nc, omega_c, self.state.time)?;
        let r = self.rank;
        let (dt, gamma, beta) = (nc.dt, self.options.newmark.gamma, self.options.newmark.beta);
        let (c_q, c_v) = (dt * dt * (0.5 - beta), dt * (1.0 - gamma));
        let (bdt2, gdt) = (beta * dt * dt, gamma * dt);
        let st = &self.state;
        let w = &mut self.work;
        let rhs = &mut w.rhs;
        for ((((qt, vt), f), (&q, &qd)), &qdd) in
            w.qt.iter_mut()
                .zip(w.vt.iter_mut())
                .zip(rhs.iter_mut())
                .zip(st.q.iter().zip(&st.qd))
                .zip(&st.qdd)
        {
            *qt = q + dt * qd + c_q * qdd;
            *vt = qd + c_v * qdd;
            *f = 0.0;
        }
        rhs[self.iperm[self.drive_dof]] += next.torque;
        let cache = &self.caches[ci];
        BlockBand::sub_mul2(&self.k0, &cache.c_eff, &w.qt, &w.vt, rhs);
        // S(t) and the time-varying parts of K and C in the load.
        let mesh = self.model.mesh.as_ref();
        let mesh_pred = mesh.map_or((0.0, 0.0), |m| {
            let (mut d, mut dv) = (0.0, 0.0);
            for (&k, &v) in self.mesh_idx.iter().zip(m.v.iter()) {
                d += v * w.qt[k];
                dv += v * w.vt[k];
            }
            (d, dv)
        });
        for (e, idx) in w.ecc_state.iter_mut().zip(&self.ecc_idx) {
            *e = [w.qt[idx[3]], w.vt[idx[3]], st.q[idx[3]]];
        }
        let ctx = VaryingContext {
            mesh,
            unbalances: &self.unbalances,
            options: &self.options,
            angle,
            next,
            bdt2,
            gdt,
        };
        let load = varying_terms(&ctx, mesh_pred, &w.ecc_state, r, &mut w.s, &mut w.ecc_loads);
        if let Some(m) = mesh {
            for (&k, &v) in self.mesh_idx.iter().zip(m.v.iter()) {
                rhs[k] -= v * load;
            }
        }
        for (l, idx) in w.ecc_loads.iter().zip(&self.ecc_idx) {
            for i in 0..4 {
                rhs[idx[i]] += l[i];
            }
        }
        let d_omega = next.speed - cache.omega;
        if d_omega != 0.0 {
            self.g.mul_add(-d_omega, &w.vt, rhs);
            w.f0.copy_from_slice(rhs);
        }
        // The work vectors are taken out for the solve and always put back.
        let mut acc = std::mem::take(&mut self.work.rhs);
        let settled = self.accelerations(ci, &mut acc, gdt * d_omega);
        self.work.rhs = acc;
        if !settled? {
            return if exact {
                Err(StepError::Singular {
                    time: self.state.time,
                })
            } else {
                self.fast_increment_at(nc, angle, next, next.speed)
            };
        }
        // q_{n+1} = q̃ + βΔt² q̈_{n+1}, q̇_{n+1} = ṽ + γΔt q̈_{n+1}, in place.
        let w = &mut self.work;
        for ((q, v), &acc) in w.qt.iter_mut().zip(w.vt.iter_mut()).zip(&w.rhs) {
            *q += bdt2 * acc;
            *v += gdt * acc;
        }
        Ok(())
    }

    /// acc ← q̈_{n+1} from the load f in `acc` (and `work.f0` when ΔΩ ≠ 0): M*(t)⁻¹ f,
    /// then the gyroscopic fixed point with `g_dt_d_omega` = γΔtΔΩ. `Ok(false)` if it
    /// did not settle.
    fn accelerations(
        &mut self,
        ci: usize,
        acc: &mut Vec<f64>,
        g_dt_d_omega: f64,
    ) -> Result<bool, StepError> {
        self.apply_inverse(ci, acc)?;
        if g_dt_d_omega == 0.0 {
            return Ok(true);
        }
        let mut trial = std::mem::take(&mut self.work.next);
        let f0 = std::mem::take(&mut self.work.f0);
        let settled = gyro_fixed_point(acc, &mut trial, |a, out| {
            out.copy_from_slice(&f0);
            self.g.mul_add(-g_dt_d_omega, a, out);
            self.apply_inverse(ci, out)
        });
        self.work.f0 = f0;
        self.work.next = trial;
        settled
    }

    /// v ← M*(t)⁻¹ v: the banded solve with factorization `ci`, then the Woodbury
    /// correction q̈ = y0 − Z (I + S BᵀZ)⁻¹ S Bᵀ y0 with the step's S (in `work.s`).
    fn apply_inverse(&mut self, ci: usize, v: &mut [f64]) -> Result<(), StepError> {
        self.caches[ci].lu.solve_in_place(v);
        let r = self.rank;
        if r == 0 {
            return Ok(());
        }
        self.basis_transpose_times(v);
        let w = &mut self.work;
        let cache = &self.caches[ci];
        let col0 = usize::from(self.model.mesh.is_some());
        let pair = (&mut w.cap[..], &mut w.x[..]);
        if !woodbury_coefficients(&w.s, &cache.btz, &w.bty, pair, r, col0) {
            return Err(StepError::Singular {
                time: self.state.time,
            });
        }
        let n = v.len();
        for ((j, &(lo, hi)), &xj) in cache.z_rows.iter().enumerate().zip(&w.x) {
            let zj = &cache.z[j * n + lo..j * n + hi];
            for (q, z) in v[lo..hi].iter_mut().zip(zj) {
                *q -= z * xj;
            }
        }
        Ok(())
    }

    /// bty = Bᵀ y (solver order; B = [v, e_y, e_z, e_θx of each dynamic unbalance]).
    fn basis_transpose_times(&mut self, y: &[f64]) {
        let mut k = 0;
        if let Some(mesh) = &self.model.mesh {
            self.work.bty[0] = self
                .mesh_idx
                .iter()
                .zip(mesh.v.iter())
                .map(|(&i, &v)| v * y[i])
                .sum();
            k = 1;
        }
        if self.options.unbalance_model == UnbalanceModel::Dynamic {
            for idx in &self.ecc_idx {
                for &i in &idx[1..4] {
                    self.work.bty[k] = y[i];
                    k += 1;
                }
            }
        }
    }

    /// The basis B as dense columns (n × r, solver order), for the factorization step.
    fn basis(&self) -> Vec<f64> {
        let n = self.model.dof_count();
        let mut b = vec![0.0; n * self.rank];
        let mut k = 0;
        if let Some(mesh) = &self.model.mesh {
            for (&i, &v) in self.mesh_idx.iter().zip(mesh.v.iter()) {
                b[i] += v;
            }
            k = 1;
        }
        if self.options.unbalance_model == UnbalanceModel::Dynamic {
            for idx in &self.ecc_idx {
                for &i in &idx[1..4] {
                    b[k * n + i] = 1.0;
                    k += 1;
                }
            }
        }
        b
    }

    /// Index of the factorization for (Δt, Ω_c), computing it if needed (keeps two).
    fn cache_index(
        &mut self,
        nc: &NewmarkConstants,
        omega: f64,
        time: f64,
    ) -> Result<usize, StepError> {
        if let Some(i) = self
            .caches
            .iter()
            .position(|c| c.dt == nc.dt && c.omega == omega)
        {
            return Ok(i);
        }
        let (dt, gamma, beta) = (nc.dt, self.options.newmark.gamma, self.options.newmark.beta);
        let mut c_eff = self.c0.clone();
        c_eff.add_scaled(omega, &self.g);
        let mut mstar = self.m0.clone();
        mstar.add_scaled(gamma * dt, &c_eff);
        mstar.add_scaled(beta * dt * dt, &self.k0);
        let lu = mstar.lu().ok_or(StepError::Singular { time })?;
        let n = self.model.dof_count();
        let r = self.rank;
        let mut z = self.basis();
        for j in 0..r {
            lu.solve_in_place(&mut z[j * n..(j + 1) * n]);
        }
        let mut btz = vec![0.0; r * r];
        for j in 0..r {
            self.basis_transpose_times(&z[j * n..(j + 1) * n]);
            btz[j * r..(j + 1) * r].copy_from_slice(&self.work.bty);
        }
        let z_rows = (0..r)
            .map(|j| {
                let col = &z[j * n..(j + 1) * n];
                let lo = col.iter().position(|&v| v != 0.0).unwrap_or(0);
                let hi = col.iter().rposition(|&v| v != 0.0).map_or(0, |i| i + 1);
                (lo, hi.max(lo))
            })
            .collect();
        self.factorizations += 1;
        if self.caches.len() == 2 {
            self.caches.remove(0);
        }
        self.caches.push(FastCache {
            dt,
            omega,
            lu,
            c_eff,
            z_rows,
            z,
            btz,
        });
        Ok(self.caches.len() - 1)
    }

    /// Dense M, C, K and F of the whole system at a driver angle and inputs (reference),
    /// the eccentric elements linearized about the current twist.
    fn dense_system(&self, angle: f64, inputs: &Inputs, q: &[f64]) -> DenseSystem {
        let n = self.model.dof_count();
        let mut m = self.model.mass.clone();
        let mut c = &self.c0_dense + &self.model.gyroscopic * faer::Scale(inputs.speed);
        let mut k = self.model.stiffness.clone();
        let mut f = vec![0.0; n];
        f[self.drive_dof] += inputs.torque;
        if let Some(mesh) = &self.model.mesh {
            mesh.add_scaled_to(&mut k, mesh.normal_stiffness(self.mesh_phase(angle)));
            mesh.add_scaled_to(&mut c, mesh.damping);
        }
        for u in &self.unbalances {
            let (th, thd, thdd) = Self::nominal(u, angle, inputs);
            let twist = u.reference_twist(self.options.unbalance_model, q);
            let t = u.linearized(twist).terms(
                self.options.unbalance_model,
                th,
                thd,
                thdd,
                self.options.paper_faithful,
            );
            let d = NODE_DOFS.map(|a| global_dof(u.node, a));
            for i in 0..4 {
                // K_u acts on θx − twist (the linearization point).
                f[d[i]] += t.f[i] + t.k[(i, DOF_THETA_X)] * twist;
                for j in 0..4 {
                    m[(d[i], d[j])] += t.m[(i, j)];
                    c[(d[i], d[j])] += t.c[(i, j)];
                    k[(d[i], d[j])] += t.k[(i, j)];
                }
            }
        }
        DenseSystem { m, c, k, f }
    }

    /// Dense reference: K̄ = K + a0 M + a1 C re-formed and LU-factored every step; Δq.
    fn dense_increment(
        &self,
        nc: &NewmarkConstants,
        angle: f64,
        next: &Inputs,
    ) -> Result<Vec<f64>, StepError> {
        let st = self.state();
        let sys = self.dense_system(angle, next, &st.q);
        newmark_dense(&sys, nc, &st.q, &st.qd, &st.qdd)
            .map_err(|_| StepError::Singular { time: st.time })
    }

    /// Outputs at the current state.
    pub fn outputs(&self) -> Outputs {
        match &self.reduced {
            None => {
                let st = self.state();
                self.outputs_of(&st.q, &st.qd)
            }
            // Only the DOFs the outputs read, from their rows of T (O(r) each), so reading
            // outputs does not form q = T η.
            Some(red) => {
                let (q, qd) = red.physical_at(&self.state, &self.iperm, &self.output_dofs());
                self.outputs_of(&q, &qd)
            }
        }
    }

    /// The model DOFs [`Self::outputs`] reads: both gear nodes, the bearings' y and z, the
    /// load coupling's θx (the mesh DOFs are those of the gear nodes).
    fn output_dofs(&self) -> Vec<usize> {
        let spec = &self.model.spec;
        let (n1, n2) = spec
            .gear_pair
            .as_ref()
            .map_or((1, spec.node_count()), |g| (g.gear1_node, g.gear2_node));
        let mut dofs: Vec<usize> = (0..6)
            .flat_map(|a| [global_dof(n1, a), global_dof(n2, a)])
            .collect();
        for b in &spec.bearings {
            dofs.extend([global_dof(b.node, dof::Y), global_dof(b.node, dof::Z)]);
        }
        if let Some(l) = &spec.load_coupling {
            dofs.push(global_dof(l.node, dof::THETA_X));
        }
        dofs
    }

    /// Outputs from model-order q and q̇ (only the output DOFs are read).
    fn outputs_of(&self, q: &[f64], qd: &[f64]) -> Outputs {
        let st = &self.state;
        let node6 = |v: &[f64], node: usize| -> [f64; 6] {
            let b = global_dof(node, 0);
            [v[b], v[b + 1], v[b + 2], v[b + 3], v[b + 4], v[b + 5]]
        };
        let spec = &self.model.spec;
        let (n1, n2) = spec
            .gear_pair
            .as_ref()
            .map_or((1, spec.node_count()), |g| (g.gear1_node, g.gear2_node));
        let bearing_forces = spec
            .bearings
            .iter()
            .map(|b| {
                let d = global_dof(b.node, dof::Y);
                let (y, z, vy, vz) = (q[d], q[d + 1], qd[d], qd[d + 1]);
                [
                    b.kyy * y + b.kyz * z + b.cyy * vy + b.cyz * vz,
                    b.kzy * y + b.kzz * z + b.czy * vy + b.czz * vz,
                ]
            })
            .collect();
        let (mesh_stiffness, mesh_force, dte) = match &self.model.mesh {
            Some(m) => {
                let p = m.mesh_phase(st.driver_angle);
                (
                    m.stiffness.stiffness(p),
                    m.tooth_force(q, qd, p),
                    m.transmission_error(q),
                )
            }
            None => (0.0, 0.0, 0.0),
        };
        // In the sense of the coupled shaft's rotation: positive when it drives the load.
        let output_torque = spec.load_coupling.as_ref().map_or(0.0, |l| {
            let d = global_dof(l.node, dof::THETA_X);
            let spin = spec.speed_ratio(spec.shaft_of_node(l.node).unwrap_or(0));
            spin.signum() * coupling_torque(l, q[d], qd[d])
        });
        Outputs {
            time: st.time,
            gear1: node6(q, n1),
            gear2: node6(q, n2),
            gear1_velocity: node6(qd, n1),
            gear2_velocity: node6(qd, n2),
            bearing_forces,
            mesh_stiffness,
            mesh_force,
            dte,
            output_torque,
            driver_angle: st.driver_angle,
            speed: st.inputs.speed,
        }
    }

    /// The gear mesh, if any.
    pub fn mesh(&self) -> Option<&GearMesh> {
        self.model.mesh.as_ref()
    }

    /// (start, size, half-bandwidth) of each independent band of the solver order.
    pub fn band_layout(&self) -> &BlockLayout {
        &self.layout
    }

    /// Total energy ½q̇ᵀM0q̇ + ½qᵀ(K + k̄_n v vᵀ)q of the constant structure [J].
    pub fn structural_energy(&self) -> f64 {
        let st = self.state();
        let (q, qd) = (col(&st.q), col(&st.qd));
        let k = &self.model.stiffness + self.model.mean_mesh_stiffness();
        let e = (qd.transpose() * &self.m0_dense * &qd)[(0, 0)] + (q.transpose() * &k * &q)[(0, 0)];
        0.5 * e
    }
}

/// Solver indices of the attachment DOFs of a modal reduction: all six DOFs of both gear
/// nodes (mesh force along v, eccentric forces), x, y, z, θx of unbalanced nodes, the
/// drive's θx and the load coupling's θx. Attachments at the bearings' y, z were measured
/// (paper case, m = 40): they change the bearing forces by < 3e-4 relative but add 8
/// coordinates (+30 % per step), so they are left out — no load acts there.
fn attachment_dofs(spec: &RotorSpec, iperm: &[usize]) -> Vec<usize> {
    let mut dofs = Vec::new();
    if let Some(g) = &spec.gear_pair {
        for node in [g.gear1_node, g.gear2_node] {
            dofs.extend((0..6).map(|a| global_dof(node, a)));
        }
    }
    for u in &spec.unbalances {
        dofs.extend(NODE_DOFS.map(|a| global_dof(u.node, a)));
    }
    dofs.push(global_dof(spec.drive_node, dof::THETA_X));
    if let Some(l) = &spec.load_coupling {
        dofs.push(global_dof(l.node, dof::THETA_X));
    }
    let mut seen = std::collections::BTreeSet::new();
    dofs.into_iter()
        .filter(|d| seen.insert(*d))
        .map(|d| iperm[d])
        .collect()
}

/// The solver's DOF order and block sizes: per shaft, the lateral DOFs (y, z, θy, θz) node
/// by node, then the axial DOFs, then the torsional ones.
fn solver_order(spec: &RotorSpec) -> (Vec<usize>, Vec<usize>) {
    let mut perm = Vec::new();
    let mut sizes = Vec::new();
    for s in 0..spec.shafts.len() {
        let nodes: Vec<usize> = spec.shaft_nodes(s).collect();
        for group in [
            &[dof::Y, dof::Z, dof::THETA_Y, dof::THETA_Z][..],
            &[dof::X],
            &[dof::THETA_X],
        ] {
            for &node in &nodes {
                perm.extend(group.iter().map(|&d| global_dof(node, d)));
            }
            sizes.push(group.len() * nodes.len());
        }
    }
    (perm, sizes)
}

/// v in solver order from v in model order: out[k] = v[perm[k]].
fn permute(v: &[f64], perm: &[usize]) -> Vec<f64> {
    perm.iter().map(|&m| v[m]).collect()
}

struct DenseSystem {
    m: Mat<f64>,
    c: Mat<f64>,
    k: Mat<f64>,
    f: Vec<f64>,
}

/// Newmark increment Δq of a dense system: K̄ Δq = F − K q + M(a2 q̇ + a3 q̈) + C(a4 q̇ + a5 q̈)
/// with K̄ = K + a0 M + a1 C (the paper's algorithm).
fn newmark_dense(
    sys: &DenseSystem,
    nc: &NewmarkConstants,
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
) -> Result<Vec<f64>, AnalysisError> {
    let a = nc.a;
    let (q, qd, qdd) = (col(q), col(qd), col(qdd));
    let wm = &qd * faer::Scale(a[2]) + &qdd * faer::Scale(a[3]);
    let wc = &qd * faer::Scale(a[4]) + &qdd * faer::Scale(a[5]);
    let rhs = col(&sys.f) - &sys.k * &q + &sys.m * &wm + &sys.c * &wc;
    let kbar = &sys.k + &sys.m * faer::Scale(a[0]) + &sys.c * faer::Scale(a[1]);
    solve_dense(kbar, rhs)
}

/// A displacement beyond `limit` or a non-finite value is divergence (vectors in solver
/// order, `perm` names the model DOF).
fn check_divergence(
    q: &[f64],
    qd: &[f64],
    qdd: &[f64],
    perm: &[usize],
    limit: f64,
    time: f64,
    step: u64,
) -> Result<(), StepError> {
    // One pass on the common path: |x| ≤ limit fails for NaN as well.
    let ok = q.iter().all(|v| v.abs() <= limit) && qd.iter().chain(qdd).all(|v| v.is_finite());
    if ok {
        return Ok(());
    }
    if let Some((i, v)) = q
        .iter()
        .enumerate()
        .map(|(k, &v)| (perm[k], v))
        .find(|(_, v)| !v.is_finite() || v.abs() > limit)
    {
        return Err(StepError::Diverged {
            time,
            step,
            reason: format!(
                "DOF {i} (node {}, local {}) = {v:e} beyond the limit {limit} or not finite",
                i / 6 + 1,
                i % 6
            ),
        });
    }
    if qd.iter().chain(qdd).any(|v| !v.is_finite()) {
        return Err(StepError::Diverged {
            time,
            step,
            reason: "non-finite velocity or acceleration".into(),
        });
    }
    Ok(())
}

/// What the time-varying terms of a step depend on besides the state.
struct VaryingContext<'a> {
    mesh: Option<&'a GearMesh>,
    unbalances: &'a [Unbalance],
    options: &'a SimulationOptions,
    angle: f64,
    next: &'a Inputs,
    /// βΔt², γΔt.
    bdt2: f64,
    gdt: f64,
}

/// The time-varying terms at t_{n+1}, shared by the full and the reduced fast paths: fills
/// S (r × r, column-major; basis [v, (e_y, e_z, e_θx) per dynamic unbalance]) and, from
/// `ecc_state[g]` = (θ̃x, ṽθx, θx now) of unbalance g, its load on (x, y, z, θx):
/// F_u − ΔC ṽ − ΔK (q̃ − twist). Returns the mesh load k_n d̃ + c_n ḋ̃ for
/// `mesh_pred` = (vᵀq̃, vᵀṽ), to be applied as −v·load.
fn varying_terms(
    ctx: &VaryingContext<'_>,
    mesh_pred: (f64, f64),
    ecc_state: &[[f64; 3]],
    r: usize,
    s: &mut [f64],
    ecc_loads: &mut [[f64; 4]],
) -> f64 {
    let (bdt2, gdt) = (ctx.bdt2, ctx.gdt);
    s.iter_mut().for_each(|v| *v = 0.0);
    let mut load = 0.0;
    let mut col0 = 0;
    if let Some(mesh) = ctx.mesh {
        let kn = mesh.normal_stiffness(mesh.mesh_phase(ctx.angle));
        s[0] = bdt2 * kn + gdt * mesh.damping;
        load = kn * mesh_pred.0 + mesh.damping * mesh_pred.1;
        col0 = 1;
    }
    let model = ctx.options.unbalance_model;
    let dynamic = model == UnbalanceModel::Dynamic;
    for (g, ((u, st), out)) in ctx
        .unbalances
        .iter()
        .zip(ecc_state)
        .zip(ecc_loads.iter_mut())
        .enumerate()
    {
        let (th, thd, thdd) = Simulation::nominal(u, ctx.angle, ctx.next);
        let twist = if dynamic { st[2] } else { 0.0 };
        let lr = u
            .linearized(twist)
            .varying_low_rank(th, thd, thdd, ctx.options.paper_faithful);
        if !dynamic {
            *out = [0.0, lr.f[1], lr.f[2], 0.0];
            continue;
        }
        // ΔC and ΔK live in the θx column only (their ThetaCross rows are zero).
        let (qx, vx) = (st[0] - twist, st[1]);
        for (i, o) in out.iter_mut().enumerate() {
            *o = lr.f[i] - lr.c.col[i] * vx - lr.k.col[i] * qx;
        }
        // S block on (y, z, θx): βΔt²·(a0 ΔM + a1 ΔC + ΔK) = ΔM + γΔt ΔC + βΔt² ΔK.
        let e = lr.effective(1.0 / bdt2, gdt / bdt2).to_matrix();
        let c0 = col0 + 3 * g;
        for j in 0..3 {
            for i in 0..3 {
                s[(c0 + j) * r + c0 + i] = bdt2 * e[(1 + i, 1 + j)];
            }
        }
    }
    load
}

fn col(v: &[f64]) -> Mat<f64> {
    Mat::from_fn(v.len(), 1, |i, _| v[i])
}

/// Dense LU solve A x = b (faer, partial pivoting); a non-finite result is an error.
fn solve_dense(a: Mat<f64>, b: Mat<f64>) -> Result<Vec<f64>, AnalysisError> {
    use faer::linalg::solvers::Solve;
    let x = a.partial_piv_lu().solve(&b);
    let out: Vec<f64> = (0..x.nrows()).map(|i| x[(i, 0)]).collect();
    if out.iter().all(|v| v.is_finite()) {
        Ok(out)
    } else {
        Err(AnalysisError::EigenSolver(
            "singular system in a dense solve".into(),
        ))
    }
}

/// x = (I + S BᵀZ)⁻¹ S (Bᵀy) of the Woodbury update, from S, BᵀZ (r × r column-major)
/// and Bᵀy; `false` if the capacitance matrix is singular. S is block diagonal as
/// [`varying_terms`] fills it: [0, col0) for the mesh, then 3 × 3 blocks.
fn woodbury_coefficients(
    s: &[f64],
    btz: &[f64],
    bty: &[f64],
    (cap, x): (&mut [f64], &mut [f64]),
    r: usize,
    col0: usize,
) -> bool {
    for i in 0..r {
        let (b0, b1) = if i < col0 {
            (0, col0)
        } else {
            let b = col0 + (i - col0) / 3 * 3;
            (b, b + 3)
        };
        x[i] = (b0..b1).map(|k| s[k * r + i] * bty[k]).sum();
        for j in 0..r {
            let sbz: f64 = (b0..b1).map(|k| s[k * r + i] * btz[j * r + k]).sum();
            cap[j * r + i] = sbz + if i == j { 1.0 } else { 0.0 };
        }
    }
    small_solve(cap, x, r)
}

/// Solve the small r×r system A x = b in place (column-major, partial pivoting).
fn small_solve(a: &mut [f64], b: &mut [f64], r: usize) -> bool {
    for k in 0..r {
        let p = (k..r)
            .max_by(|&i, &j| a[k * r + i].abs().total_cmp(&a[k * r + j].abs()))
            .unwrap_or(k);
        if a[k * r + p] == 0.0 || !a[k * r + p].is_finite() {
            return false;
        }
        if p != k {
            for j in 0..r {
                a.swap(j * r + k, j * r + p);
            }
            b.swap(k, p);
        }
        let d = a[k * r + k];
        for i in k + 1..r {
            let l = a[k * r + i] / d;
            if l != 0.0 {
                for j in k..r {
                    a[j * r + i] -= l * a[j * r + k];
                }
                b[i] -= l * b[k];
            }
        }
    }
    for k in (0..r).rev() {
        let mut s = b[k];
        for j in k + 1..r {
            s -= a[j * r + k] * b[j];
        }
        b[k] = s / a[k * r + k];
    }
    true
}
