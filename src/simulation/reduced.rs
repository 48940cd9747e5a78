//! The reduced-coordinate solver of [`Simulation`](super::Simulation): the full fast path's step
//! (acceleration-form Newmark, Woodbury update of the time-varying mesh and eccentric
//! terms) on q = T η, T from [`crate::solver::modal_reduction`] (TᵀM0T = I).
//!
//! The constant reduced matrices K̃ = TᵀK0T, C̃ = Tᵀ(C0 + ΩG)T are dense r × r. Per
//! (Δt, Ω), P = (I + γΔt C̃ + βΔt² K̃)⁻¹ is formed once with A = P K̃, B = P C̃ and P times
//! the reduced load vectors Tᵀe (drive, mesh v, eccentric DOFs). A step is then
//!   η̈ = P g − A η̃ − B ṽ,  corrected by Woodbury for S(t) on the reduced basis Tᵀ[v, e…],
//! two r × r products and O(r) for the rest, independent of n. The time-varying terms are
//! those of the full model projected exactly: the mesh's k_n(t)·(Tᵀv)(Tᵀv)ᵀ and the
//! eccentric blocks on the rows of T at the unbalanced DOFs.

use faer::Mat;
use nalgebra::DMatrix;

use super::cache::FactorCache;
use super::dense::{DenseSystem, newmark_dense};
use super::drive::{Drive, Loads};
use super::driver::{FastStep, fast_step, gyro_fixed_point};
use super::varying::{Varying, VaryingContext};
use super::{Inputs, SimState, SolverKind, StepContext, StepError, System};
use crate::dof::{self, global_dof};
use crate::error::AnalysisError;
use crate::gear::backlash::ContactState;
use crate::gear::eccentric_mass::{NODE_DOFS, UnbalanceModel};
use crate::solver::banded::BlockBand;
use crate::solver::kernels::{SubMatVec, axpy, dot};
use crate::solver::modal_reduction::ReductionBasis;
use crate::solver::newmark::Predictor;
use crate::spec::{DriveMode, RotorSpec};
use crate::structure::modal::{RIGID_REL, complex_modes};

/// The reduced model and its per-(Δt, Ω) factorizations.
#[derive(Debug, Clone)]
pub(super) struct ReducedPath {
    basis: ReductionBasis,
    r: usize,
    /// TᵀK0T (no mesh), Tᵀ C0 T, TᵀGT: r × r column-major.
    k: Vec<f64>,
    c0: Vec<f64>,
    g: Vec<f64>,
    /// Reduced load vectors Tᵀe, r each: the drive's θx, the mesh's v (if any), x, y, z,
    /// θx of each unbalance, the load node's θx (if any), then Tᵀ M_s u, the frame
    /// acceleration's inertial load per unit Ω̇ (docs/model.md#drive-modes).
    loads: Vec<f64>,
    n_loads: usize,
    mesh_col: Option<usize>,
    ecc_col: usize,
    load_col: Option<usize>,
    inertial_col: usize,
    /// ũ = TᵀM0 u, the rigid rotation's reduced coordinates (u lies in the span of T: it
    /// is the lowest mode of a free train, and the attachments reach it otherwise).
    rigid: Vec<f64>,
    /// Columns of `loads` forming the Woodbury basis (mesh, then y, z, θx per dynamic
    /// unbalance), in the order of [`varying_terms`]' S.
    wb: Vec<usize>,
    /// Largest 2-norm of a row of T: |q_i| ≤ tmax ‖η‖.
    tmax: f64,
    cache: FactorCache<Factors>,
    work: Work,
}

/// The reduced effective matrix of one (Δt, Ω_c), inverted, with its products.
#[derive(Debug, Clone)]
struct Factors {
    /// [A | B | P·loads], r × (2r + n_loads) column-major.
    abz: Vec<f64>,
    /// P times the Woodbury basis (Z), r × rank.
    zw: Vec<f64>,
    /// P G̃ (r × r), for speeds other than `omega`.
    pg: Vec<f64>,
    /// BᵀZ of the Woodbury basis, column-major.
    btz: Vec<f64>,
}

#[derive(Debug, Clone)]
struct Work {
    qt: Vec<f64>,
    vt: Vec<f64>,
    y: Vec<f64>,
    dq: Vec<f64>,
    /// The next (η, η̇, η̈).
    next: Vec<f64>,
    /// Coefficients [η̃, ṽ, −g] of [A | B | P·loads] (g: scalar load on each load vector).
    coef: Vec<f64>,
    /// Gyroscopic correction: scaled coefficients, the uncorrected η̈ and an iterate.
    scaled: Vec<f64>,
    acc0: Vec<f64>,
    trial: Vec<f64>,
    /// The time-varying terms and their Woodbury update.
    varying: Varying,
}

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

impl ReducedPath {
    /// The reduced model from its basis, TᵀGT and the constant bands (solver order);
    /// `drive`, the mesh's and the unbalances' DOFs are solver indices.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn new(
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
        let rank = wb.len();
        let nu = ecc_idx.len();
        ReducedPath {
            work: Work {
                qt: vec![0.0; r],
                vt: vec![0.0; r],
                y: vec![0.0; r],
                dq: vec![0.0; r],
                next: vec![0.0; 3 * r],
                coef: vec![0.0; 2 * r + n_loads],
                scaled: vec![0.0; r],
                acc0: vec![0.0; r],
                trial: vec![0.0; r],
                varying: Varying::new(rank, usize::from(mesh_col.is_some()), nu),
            },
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
            cache: FactorCache::new(),
        }
    }

    /// Number of reduced coordinates r.
    pub(super) fn size(&self) -> usize {
        self.r
    }

    pub(super) fn basis(&self) -> &ReductionBasis {
        &self.basis
    }

    /// TᵀC0T and TᵀGT (r × r column-major) and the mesh's Tᵀv (if any), for the damped
    /// modes.
    pub(super) fn damping_terms(&self) -> (&[f64], &[f64], Option<&[f64]>) {
        (&self.c0, &self.g, self.mesh_col.map(|l| self.load(l)))
    }

    pub(super) fn factorizations(&self) -> u64 {
        self.cache.built()
    }

    /// (v·q, v·q̇) \[m, m/s\] of the mesh from the reduced state (η, η̇, η̈): (Tᵀv)·η,
    /// (Tᵀv)·η̇; (0, 0) without a mesh.
    pub(super) fn mesh_deflection(&self, modal: &[f64]) -> (f64, f64) {
        let r = self.r;
        self.mesh_col.map_or((0.0, 0.0), |l| {
            let w = self.load(l);
            (dot(w, &modal[..r]), dot(w, &modal[r..2 * r]))
        })
    }

    fn load(&self, l: usize) -> &[f64] {
        &self.loads[l * self.r..(l + 1) * self.r]
    }

    /// The reduced external load at `inputs`: drive and load torques and the frame's
    /// inertial load (TᵀM0T = I holds the rest).
    fn external_load(&self, drive: &Drive, inputs: &Inputs) -> Vec<f64> {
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
    pub(super) fn static_coordinates(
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

    /// The rigid part (δ, δ̇, δ̈) of reduced coordinates (η, η̇, η̈): ũᵀη / J0, … (= uᵀM0 q / J0).
    pub(super) fn rigid_part(&self, drive: &Drive, modal: &[f64]) -> [f64; 3] {
        let r = self.r;
        std::array::from_fn(|k| dot(&self.rigid, &modal[k * r..(k + 1) * r]) / drive.inertia)
    }

    /// Removes the rigid part (δ, δ̇, δ̈) from (η, η̇, η̈) (q −= u δ: η −= ũ δ, u in the span).
    pub(super) fn remove_rigid(&self, rigid: [f64; 3], modal: &mut [f64]) {
        for (part, d) in modal.chunks_exact_mut(self.r).zip(rigid) {
            axpy(part, &self.rigid, -d);
        }
    }

    /// The physical state q = T η (and rates) of a reduced state; `perm` maps solver
    /// indices to model DOFs.
    pub(super) fn physical(&self, st: &SimState, perm: &[usize]) -> SimState {
        let r = self.r;
        SimState {
            q: self.expand(&st.modal[..r], perm),
            qd: self.expand(&st.modal[r..2 * r], perm),
            qdd: self.expand(&st.modal[2 * r..], perm),
            modal: st.modal.clone(),
            ..*st
        }
    }

    /// Model-order q = T η alone.
    pub(super) fn displacements(&self, st: &SimState, perm: &[usize]) -> Vec<f64> {
        self.expand(&st.modal[..self.r], perm)
    }

    /// T·eta in model order (`perm` maps solver to model order).
    fn expand(&self, eta: &[f64], perm: &[usize]) -> Vec<f64> {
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
    pub(super) fn physical_at(
        &self,
        st: &SimState,
        iperm: &[usize],
        dofs: &[usize],
    ) -> [Vec<f64>; 3] {
        let (n, r) = (self.basis.n, self.r);
        let mut out = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        for &d in dofs {
            let k = iperm[d];
            for (v, part) in out.iter_mut().zip(st.modal.chunks_exact(r)) {
                v[d] = (0..r).map(|j| self.basis.t[j * n + k] * part[j]).sum();
            }
        }
        out
    }

    /// η = TᵀM0 q of a physical state (and rates), 3r entries.
    pub(super) fn project(&self, st: &SimState, m0: &BlockBand, iperm: &[usize]) -> Vec<f64> {
        let n = self.basis.n;
        let mut out = Vec::with_capacity(3 * self.r);
        for v in [&st.q, &st.qd, &st.qdd] {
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
    pub(super) fn system(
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

    /// Index of the factorization for (Δt, Ω), computing it if needed.
    fn cache_index(&mut self, p: &Predictor, omega: f64, time: f64) -> Result<usize, StepError> {
        if let Some(i) = self.cache.find(p.dt, omega) {
            return Ok(i);
        }
        let factors = self.factorize(p, omega, time)?;
        Ok(self.cache.insert(p.dt, omega, factors))
    }

    /// P = (I + γΔt C̃ + βΔt² K̃)⁻¹ at (Δt, Ω) with its products.
    fn factorize(&self, pred: &Predictor, omega: f64, time: f64) -> Result<Factors, StepError> {
        let r = self.r;
        let ceff = DMatrix::from_fn(r, r, |i, j| self.c0[j * r + i] + omega * self.g[j * r + i]);
        let kr = DMatrix::from_fn(r, r, |i, j| self.k[j * r + i]);
        let mstar = DMatrix::identity(r, r) + &ceff * pred.gdt + &kr * pred.bdt2;
        let p = mstar
            .lu()
            .try_inverse()
            .filter(|p| p.iter().all(|v| v.is_finite()))
            .ok_or(StepError::Singular { time })?;
        let a = &p * kr;
        let b = &p * ceff;
        let pg: Vec<f64> = (&p * DMatrix::from_column_slice(r, r, &self.g))
            .iter()
            .copied()
            .collect();
        let loads = DMatrix::from_column_slice(r, self.n_loads, &self.loads);
        let zl = &p * loads;
        let mut abz = Vec::with_capacity(r * (2 * r + self.n_loads));
        abz.extend(a.iter());
        abz.extend(b.iter());
        abz.extend(zl.iter());
        let rank = self.wb.len();
        let mut zw = Vec::with_capacity(r * rank);
        let mut btz = vec![0.0; rank * rank];
        for (j, &cj) in self.wb.iter().enumerate() {
            let z = &zl.as_slice()[cj * r..(cj + 1) * r];
            zw.extend_from_slice(z);
            for (k, &ck) in self.wb.iter().enumerate() {
                btz[j * rank + k] = dot(self.load(ck), z);
            }
        }
        Ok(Factors { abz, zw, pg, btz })
    }

    /// One step into the work's next (η, η̇, η̈) (taken by [`ReducedPath::commit`]),
    /// checked for divergence; the Ω_c the state keeps. On error nothing changes.
    pub(super) fn advance(&mut self, ctx: &StepContext<'_>) -> Result<f64, StepError> {
        let (sys, st, step) = (ctx.sys, ctx.state, ctx.step);
        let r = self.r;
        let modal = &st.modal;
        let gyro_speed = match sys.options.solver {
            SolverKind::Fast => fast_step(self, ctx)?,
            SolverKind::DenseReference => {
                let dense = self.system(sys, step.angle, &step.next, &modal[..r], st.contact);
                let (eta, etad, etadd) = (&modal[..r], &modal[r..2 * r], &modal[2 * r..]);
                let dq = newmark_dense(&dense, &step.nc, eta, etad, etadd)
                    .map_err(|_| StepError::Singular { time: st.time })?;
                self.work.dq.copy_from_slice(&dq);
                st.gyro_speed
            }
        };
        let (time, number) = (step.time, step.number);
        let w = &mut self.work;
        w.next.copy_from_slice(modal);
        let (q, rest) = w.next.split_at_mut(r);
        let (qd, qdd) = rest.split_at_mut(r);
        step.nc.update(q, qd, qdd, &w.dq);
        if w.next.iter().any(|v| !v.is_finite()) {
            return Err(StepError::Diverged {
                time,
                step: number,
                reason: "non-finite modal coordinate".into(),
            });
        }
        // |q_i| ≤ tmax ‖η‖: form q = T η only when the bound reaches the limit.
        let limit = sys.options.divergence_limit;
        let norm = w.next[..r].iter().map(|v| v * v).sum::<f64>().sqrt();
        if norm * self.tmax > limit {
            let n = self.basis.n;
            let mut x = vec![0.0; n];
            for (j, &e) in w.next[..r].iter().enumerate() {
                axpy(&mut x, self.basis.column(j), e);
            }
            if let Some((k, v)) = x.iter().enumerate().find(|(_, v)| v.abs() > limit) {
                return Err(StepError::Diverged {
                    time,
                    step: number,
                    reason: format!(
                        "{} = {v:e} beyond the limit {limit}",
                        dof::describe(sys.constant.perm[k])
                    ),
                });
            }
        }
        Ok(gyro_speed)
    }

    /// Swap the accepted step's (η, η̇, η̈) into `modal`.
    pub(super) fn commit(&mut self, modal: &mut Vec<f64>) {
        std::mem::swap(modal, &mut self.work.next);
    }

    /// y ← η̈_{n+1} from y0 (ΔΩ PG̃ ṽ already subtracted): W(y0), then the gyroscopic
    /// fixed point η̈ ← W(y0) − W(PG̃ γΔtΔΩ η̈) (W is linear) with `g_dt_d_omega` =
    /// γΔtΔΩ. `Ok(false)` if it did not settle.
    fn accelerations(
        &mut self,
        ci: usize,
        y: &mut Vec<f64>,
        g_dt_d_omega: f64,
        time: f64,
    ) -> Result<bool, StepError> {
        self.woodbury(ci, y, time)?;
        if g_dt_d_omega == 0.0 {
            return Ok(true);
        }
        let mut trial = std::mem::take(&mut self.work.trial);
        let mut scaled = std::mem::take(&mut self.work.scaled);
        let mut acc0 = std::mem::take(&mut self.work.acc0);
        acc0.copy_from_slice(y);
        let settled = gyro_fixed_point(y, &mut trial, |a, out| {
            for (c, x) in scaled.iter_mut().zip(a) {
                *c = g_dt_d_omega * x;
            }
            out.iter_mut().for_each(|v| *v = 0.0);
            pulp::Arch::new().dispatch(SubMatVec {
                y: out,
                m: &self.cache.get(ci).pg,
                c: &scaled,
            });
            self.woodbury(ci, out, time)?;
            for (o, a0) in out.iter_mut().zip(&acc0) {
                *o += a0;
            }
            Ok(())
        });
        self.work.trial = trial;
        self.work.scaled = scaled;
        self.work.acc0 = acc0;
        settled
    }

    /// y ← W(y) = y − Z (I + S BᵀZ)⁻¹ S Bᵀ y with the step's S (in `work.s`).
    fn woodbury(&mut self, ci: usize, y: &mut [f64], time: f64) -> Result<(), StepError> {
        let rank = self.wb.len();
        if rank == 0 {
            return Ok(());
        }
        let r = self.r;
        let w = &mut self.work.varying;
        for (k, &ck) in self.wb.iter().enumerate() {
            w.bty[k] = dot(&self.loads[ck * r..(ck + 1) * r], y);
        }
        let cache = self.cache.get(ci);
        if !w.coefficients(&cache.btz) {
            return Err(StepError::Singular { time });
        }
        pulp::Arch::new().dispatch(SubMatVec {
            y,
            m: &cache.zw,
            c: &w.x,
        });
        Ok(())
    }
}

impl FastStep for ReducedPath {
    /// The reduced fast step's increment Δη into `work.dq`. A speed Ω other than the
    /// factorization's Ω_c is handled as in the full path (`driver.rs`):
    /// η̈ = W(y0 − ΔΩ PG̃ (ṽ + γΔt η̈)) by fixed-point iteration, W the Woodbury correction.
    fn attempt(&mut self, ctx: &StepContext<'_>, omega_c: f64) -> Result<bool, StepError> {
        let (sys, st, step) = (ctx.sys, ctx.state, ctx.step);
        let (p, next) = (&step.predictor, &step.next);
        let ci = self.cache_index(p, omega_c, st.time)?;
        let r = self.r;
        let modal = &st.modal;
        let (eta, etad, etadd) = (&modal[..r], &modal[r..2 * r], &modal[2 * r..]);
        let w = &mut self.work;
        p.predict_into(eta, etad, etadd, &mut w.qt, &mut w.vt);
        let loads = &self.loads;
        let load = |l: usize| &loads[l * r..(l + 1) * r];
        let mesh_pred = self
            .mesh_col
            .map_or((0.0, 0.0), |l| (dot(load(l), &w.qt), dot(load(l), &w.vt)));
        for (u, e) in w.varying.ecc_state.iter_mut().enumerate() {
            let row = load(self.ecc_col + 4 * u + 3);
            *e = [dot(row, &w.qt), dot(row, &w.vt), dot(row, eta)];
        }
        let vctx = VaryingContext::of(ctx, p.bdt2, p.gdt);
        let mesh_load = w.varying.fill(&vctx, mesh_pred);
        // y0 = P g − A η̃ − B ṽ = −[A | B | P·loads]·[η̃, ṽ, −g].
        let (cq, cg) = w.coef.split_at_mut(2 * r);
        cq[..r].copy_from_slice(&w.qt);
        cq[r..].copy_from_slice(&w.vt);
        cg.iter_mut().for_each(|v| *v = 0.0);
        let drive = &sys.drive;
        cg[0] = -drive.drive_torque(next);
        if let Some(l) = self.load_col {
            cg[l] = -drive.load_torque(next);
        }
        cg[self.inertial_col] = next.speed_rate;
        if let Some(l) = self.mesh_col {
            cg[l] = mesh_load;
        }
        for (u, l) in w.varying.ecc_loads.iter().enumerate() {
            for (c, v) in cg[self.ecc_col + 4 * u..self.ecc_col + 4 * u + 4]
                .iter_mut()
                .zip(l)
            {
                *c = -v;
            }
        }
        let cache = self.cache.get(ci);
        w.y.iter_mut().for_each(|v| *v = 0.0);
        let arch = pulp::Arch::new();
        arch.dispatch(SubMatVec {
            y: &mut w.y,
            m: &cache.abz,
            c: &w.coef,
        });
        let d_omega = next.speed - self.cache.omega(ci);
        if d_omega != 0.0 {
            for (c, v) in w.scaled.iter_mut().zip(&w.vt) {
                *c = d_omega * v;
            }
            arch.dispatch(SubMatVec {
                y: &mut w.y,
                m: &cache.pg,
                c: &w.scaled,
            });
        }
        // The work vectors are taken out for the solve and always put back.
        let mut y = std::mem::take(&mut self.work.y);
        let settled = self.accelerations(ci, &mut y, p.gdt * d_omega, st.time);
        self.work.y = y;
        if !settled? {
            return Ok(false);
        }
        let w = &mut self.work;
        for i in 0..r {
            w.dq[i] = p.increment(etad[i], etadd[i], w.y[i]);
        }
        Ok(true)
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
