//! The reduced model of [`Simulation`](super::Simulation)'s modal reduction: q = T η, T
//! from [`crate::solver::modal_reduction`] (TᵀM0T = I), with the constant reduced matrices
//! K̃ = TᵀK0T, C̃ = Tᵀ(C0 + ΩG)T (dense r × r) and the reduced load vectors Tᵀe (drive, mesh
//! v, eccentric DOFs, load node, the frame's inertial load); its static start, its dense
//! system (reference step and initial acceleration) and the expansion q = T η. The step on
//! it is `reduced.rs`'s.

use faer::Mat;

use super::System;
use super::dense::DenseSystem;
use super::drive::{Drive, Loads};
use super::state::Inputs;
use crate::analysis::modal::{RIGID_REL, complex_modes};
use crate::dof::{self, global_dof};
use crate::error::AnalysisError;
use crate::gear::backlash::ContactState;
use crate::gear::eccentric_mass::{NODE_DOFS, UnbalanceModel};
use crate::solver::banded::BlockBand;
use crate::solver::kernels::{axpy, dot};
use crate::solver::modal_reduction::ReductionBasis;
use crate::spec::{DriveMode, RotorSpec};

/// TᵀAT (r × r column-major) of a band matrix in solver order.
pub(super) fn project(a: &BlockBand, basis: &ReductionBasis) -> Vec<f64> {
    let (n, r) = (basis.n, basis.r);
    let mut out = vec![0.0; r * r];
    let mut y = vec![0.0; n];
    for j in 0..r {
        y.iter_mut().for_each(|v| *v = 0.0);
        a.mul_add(1.0, basis.column(j), &mut y);
        for i in 0..r {
            out[j * r + i] = dot(basis.column(i), &y);
        }
    }
    out
}

/// Natural frequencies \[Hz\] of the reduced system: at rest (its Ritz values, rigid modes
/// dropped) and at driver speed `speed` [rad/s] with the gyroscopic terms.
pub(super) fn frequencies(
    basis: &ReductionBasis,
    g: &[f64],
    speed: f64,
) -> Result<(Vec<f64>, Vec<f64>), AnalysisError> {
    let r = basis.r;
    let max = basis.omega2.iter().fold(0.0_f64, |a, &b| a.max(b.abs()));
    let two_pi = 2.0 * std::f64::consts::PI;
    let rest = basis
        .omega2
        .iter()
        .filter(|&&w2| w2 > RIGID_REL * max)
        .map(|w2| w2.sqrt() / two_pi)
        .collect();
    let m = Mat::<f64>::identity(r, r);
    let k = Mat::from_fn(r, r, |i, j| if i == j { basis.omega2[i] } else { 0.0 });
    let d = Mat::from_fn(r, r, |i, j| speed * g[j * r + i]);
    let at_speed = complex_modes(m.as_ref(), k.as_ref(), d.as_ref(), |_| 1.0)?
        .iter()
        .map(|m| m.frequency_hz)
        .collect();
    Ok((rest, at_speed))
}

/// The reduced model: its basis, constant matrices and load vectors.
#[derive(Debug, Clone)]
pub(super) struct ReducedModel {
    pub basis: ReductionBasis,
    pub r: usize,
    /// TᵀK0T (no mesh), Tᵀ C0 T, TᵀGT: r × r column-major.
    pub k: Vec<f64>,
    pub c0: Vec<f64>,
    pub g: Vec<f64>,
    /// Reduced load vectors Tᵀe, r each: the drive's θx, the mesh's v (if any), x, y, z,
    /// θx of each unbalance, the load node's θx (if any), then Tᵀ M_s u, the frame
    /// acceleration's inertial load per unit Ω̇ (docs/model.md#drive-modes).
    pub loads: Vec<f64>,
    pub n_loads: usize,
    pub mesh_col: Option<usize>,
    pub ecc_col: usize,
    pub load_col: Option<usize>,
    pub inertial_col: usize,
    /// ũ = TᵀM0 u, the rigid rotation's reduced coordinates (u lies in the span of T: it
    /// is the lowest mode of a free train, and the attachments reach it otherwise).
    pub rigid: Vec<f64>,
    /// Columns of `loads` forming the Woodbury basis (mesh, then y, z, θx per dynamic
    /// unbalance), in the order of the Woodbury S (`varying.rs`).
    pub wb: Vec<usize>,
    /// Largest 2-norm of a row of T: |q_i| ≤ tmax ‖η‖.
    pub tmax: f64,
}

impl ReducedModel {
    /// The reduced model from its basis, TᵀGT and the constant bands (solver order);
    /// `drive`, the mesh's and the unbalances' DOFs are solver indices.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        basis: ReductionBasis,
        g: Vec<f64>,
        k0: &BlockBand,
        c0: &BlockBand,
        drive: &Loads,
        mesh: Option<(&[usize], &[f64])>,
        ecc_idx: &[[usize; 4]],
        dynamic: bool,
    ) -> Self {
        let r = basis.r;
        let k = project(k0, &basis);
        let c0 = project(c0, &basis);
        // Tᵀw of a sparse vector w.
        let reduce = |w: &mut dyn Iterator<Item = (usize, f64)>| {
            let mut b = vec![0.0; r];
            for (i, wi) in w {
                for (bj, tj) in b.iter_mut().zip(basis.row(i)) {
                    *bj += wi * tj;
                }
            }
            b
        };
        let mut loads = basis.row(drive.drive);
        let mut mesh_col = None;
        if let Some((idx, v)) = mesh {
            mesh_col = Some(1);
            loads.extend(reduce(&mut idx.iter().copied().zip(v.iter().copied())));
        }
        let ecc_col = loads.len() / r;
        for idx in ecc_idx {
            for &i in idx {
                loads.extend(basis.row(i));
            }
        }
        let load_col = drive.load.map(|i| {
            loads.extend(basis.row(i));
            loads.len() / r - 1
        });
        let inertial_col = loads.len() / r;
        loads.extend(reduce(&mut drive.ms_u.iter().copied()));
        let rigid = reduce(&mut drive.m0_u.iter().copied());
        let n_loads = loads.len() / r;
        let mut wb: Vec<usize> = mesh_col.into_iter().collect();
        if dynamic {
            for u in 0..ecc_idx.len() {
                wb.extend([1, 2, 3].map(|a| ecc_col + 4 * u + a));
            }
        }
        let tmax = (0..basis.n)
            .map(|i| {
                (0..r)
                    .map(|j| basis.t[j * basis.n + i].powi(2))
                    .sum::<f64>()
            })
            .fold(0.0, f64::max)
            .sqrt();
        ReducedModel {
            basis,
            r,
            k,
            c0,
            g,
            loads,
            n_loads,
            mesh_col,
            ecc_col,
            load_col,
            inertial_col,
            rigid,
            wb,
            tmax,
        }
    }

    /// Load vector `l` of `loads` (r entries).
    pub fn load(&self, l: usize) -> &[f64] {
        &self.loads[l * self.r..(l + 1) * self.r]
    }

    /// The reduced external load at `inputs`: drive and load torques and the frame's
    /// inertial load (TᵀM0T = I holds the rest).
    pub fn external_load(&self, drive: &Drive, inputs: &Inputs) -> Vec<f64> {
        let mut f: Vec<f64> = self
            .load(0)
            .iter()
            .map(|x| x * drive.drive_torque(inputs))
            .collect();
        if let Some(l) = self.load_col {
            axpy(&mut f, self.load(l), drive.load_torque(inputs));
        }
        if inputs.speed_rate != 0.0 {
            axpy(&mut f, self.load(self.inertial_col), -inputs.speed_rate);
        }
        f
    }

    /// The start's coordinates with the mean mesh (TᵀK_refT = diag(ω̃²)): the static
    /// solution η = F̃ / ω̃², or in the torque-driven mode the quasi-static state of the
    /// accelerating train, F̃ − a ũ on the elastic coordinates and none on the rigid one.
    pub fn static_coordinates(
        &self,
        sys: &System,
        inputs: &Inputs,
    ) -> Result<Vec<f64>, AnalysisError> {
        let drive = &sys.drive;
        let free = drive.mode == DriveMode::Torque;
        let inputs = &Inputs {
            speed_rate: if free { 0.0 } else { inputs.speed_rate },
            ..*inputs
        };
        let mut f = self.external_load(drive, inputs);
        let max = self
            .basis
            .omega2
            .iter()
            .fold(0.0_f64, |a, &b| a.max(b.abs()));
        if drive.mode == DriveMode::Torque {
            axpy(
                &mut f,
                &self.rigid,
                -drive.rigid_load(inputs) / drive.inertia,
            );
        }
        let eta: Vec<f64> = f
            .iter()
            .zip(&self.basis.omega2)
            .map(|(f, &w2)| {
                if drive.mode == DriveMode::Torque && w2.abs() <= RIGID_REL * max {
                    0.0
                } else {
                    f / w2
                }
            })
            .collect();
        if eta.iter().all(|v| v.is_finite()) {
            Ok(eta)
        } else {
            Err(AnalysisError::EigenSolver(
                "singular reduced stiffness in the static solution".into(),
            ))
        }
    }

    /// (v·q, v·q̇) \[m, m/s\] of the mesh from η, η̇: (Tᵀv)·η, (Tᵀv)·η̇; (0, 0) without a
    /// mesh.
    pub fn mesh_deflection(&self, eta: &[f64], etad: &[f64]) -> (f64, f64) {
        self.mesh_col.map_or((0.0, 0.0), |l| {
            let w = self.load(l);
            (dot(w, eta), dot(w, etad))
        })
    }

    /// The rigid part (δ, δ̇, δ̈) of reduced coordinates [η, η̇, η̈]: ũᵀη / J0, … (= uᵀM0 q / J0).
    pub fn rigid_part(&self, drive: &Drive, state: [&[f64]; 3]) -> [f64; 3] {
        state.map(|v| dot(&self.rigid, v) / drive.inertia)
    }

    /// Removes the rigid part (δ, δ̇, δ̈) from [η, η̇, η̈] (q −= u δ: η −= ũ δ, u in the span).
    pub fn remove_rigid(&self, rigid: [f64; 3], state: [&mut [f64]; 3]) {
        for (part, d) in state.into_iter().zip(rigid) {
            axpy(part, &self.rigid, -d);
        }
    }

    /// T·eta in model order (`perm` maps solver to model order).
    pub fn expand(&self, eta: &[f64], perm: &[usize]) -> Vec<f64> {
        let n = self.basis.n;
        let mut x = vec![0.0; n];
        for (j, &e) in eta.iter().enumerate() {
            axpy(&mut x, self.basis.column(j), e);
        }
        let mut q = vec![0.0; n];
        for (k, &m) in perm.iter().enumerate() {
            q[m] = x[k];
        }
        q
    }

    /// Model-order q, q̇ and q̈ with only `dofs` filled (rows of T times η, η̇, η̈), the
    /// rest 0.
    pub fn physical_at(
        &self,
        state: [&[f64]; 3],
        iperm: &[usize],
        dofs: &[usize],
    ) -> [Vec<f64>; 3] {
        let (n, r) = (self.basis.n, self.r);
        let mut out = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        for &d in dofs {
            let k = iperm[d];
            for (v, part) in out.iter_mut().zip(state) {
                // r entries: the bounds of `part[j]` are checked once, not in the sum.
                let part = &part[..r];
                v[d] = (0..r).map(|j| self.basis.t[j * n + k] * part[j]).sum();
            }
        }
        out
    }

    /// η = TᵀM0 q of model-order [q, q̇, q̈], 3r entries.
    pub fn project(&self, state: [&[f64]; 3], m0: &BlockBand, iperm: &[usize]) -> Vec<f64> {
        let n = self.basis.n;
        let mut out = Vec::with_capacity(3 * self.r);
        for v in state {
            let mut x = vec![0.0; n];
            for (m, &val) in v.iter().enumerate() {
                x[iperm[m]] = val;
            }
            let mut y = vec![0.0; n];
            m0.mul_add(1.0, &x, &mut y);
            out.extend((0..self.r).map(|j| dot(self.basis.column(j), &y)));
        }
        out
    }

    /// The reduced M, C, K and F at a driver angle and inputs, with the eccentric elements
    /// linearized about the twist of the reduced displacement `eta` (reference path and
    /// initial acceleration).
    pub fn system(
        &self,
        sys: &System,
        angle: f64,
        inputs: &Inputs,
        eta: &[f64],
        contact: ContactState,
    ) -> DenseSystem {
        let r = self.r;
        let at = |a: &[f64]| Mat::from_fn(r, r, |i, j| a[j * r + i]);
        let mut m = Mat::<f64>::identity(r, r);
        let mut c = at(&self.c0) + at(&self.g) * faer::Scale(inputs.speed);
        let mut k = at(&self.k);
        let mut f = self.external_load(&sys.drive, inputs);
        if let (Some(mesh), Some(l)) = (&sys.model.mesh, self.mesh_col) {
            let b = self.load(l);
            // F_n = a [k_n (δ + o) + c_n δ̇], δ = bᵀη (`gear/backlash.rs`).
            let (a, o) = mesh.backlash.law(contact);
            let kn = a * mesh.normal_stiffness(mesh.mesh_phase(angle));
            let cn = a * mesh.damping;
            for j in 0..r {
                for i in 0..r {
                    k[(i, j)] += kn * b[i] * b[j];
                    c[(i, j)] += cn * b[i] * b[j];
                }
            }
            if o != 0.0 {
                axpy(&mut f, b, -kn * o);
            }
        }
        let model = sys.options.unbalance_model;
        for (u_i, u) in sys.unbalances.iter().enumerate() {
            let rows: Vec<&[f64]> = (0..4)
                .map(|a| self.load(self.ecc_col + 4 * u_i + a))
                .collect();
            let twist = if model == UnbalanceModel::Dynamic {
                dot(rows[3], eta)
            } else {
                0.0
            };
            let (th, thd, thdd) = u.nominal(angle, inputs);
            let t = u
                .linearized(twist)
                .terms(model, th, thd, thdd, sys.options.paper_faithful);
            // TᵀM0T = I already holds the constant eccentric mass of the dynamic element.
            let mut dm = t.m;
            if model == UnbalanceModel::Dynamic {
                dm -= u.mass.constant_mass();
            }
            for a in 0..4 {
                // As in the full model: κ_u on θx is not compensated for the twist.
                let compensated = if a == 3 { 0.0 } else { t.k[(a, 3)] };
                for (fi, ri) in f.iter_mut().zip(rows[a]) {
                    *fi += ri * (t.f[a] + compensated * twist);
                }
                for b in 0..4 {
                    let (em, ec, ek) = (dm[(a, b)], t.c[(a, b)], t.k[(a, b)]);
                    if em == 0.0 && ec == 0.0 && ek == 0.0 {
                        continue;
                    }
                    for j in 0..r {
                        for i in 0..r {
                            let p = rows[a][i] * rows[b][j];
                            m[(i, j)] += em * p;
                            c[(i, j)] += ec * p;
                            k[(i, j)] += ek * p;
                        }
                    }
                }
            }
        }
        DenseSystem { m, c, k, f }
    }
}

/// Solver indices of the attachment DOFs of a modal reduction: all six DOFs of both gear
/// nodes (mesh force along v, eccentric forces), x, y, z, θx of unbalanced nodes, the
/// drive's θx and the load coupling's θx. Attachments at the bearings' y, z were measured
/// (paper case, m = 40): they change the bearing forces by < 3e-4 relative but add 8
/// coordinates (+30 % per step), so they are left out — no load acts there.
pub(super) fn attachment_dofs(spec: &RotorSpec, iperm: &[usize]) -> Vec<usize> {
    let mut dofs = Vec::new();
    if let Some(g) = &spec.gear_pair {
        for node in [g.gear1_node, g.gear2_node] {
            dofs.extend((0..dof::NODE_DOF).map(|a| global_dof(node, a)));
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
