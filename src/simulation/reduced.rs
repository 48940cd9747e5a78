//! The reduced-coordinate solver of [`Simulation`](super::Simulation): the full fast path's step
//! (acceleration-form Newmark, Woodbury update of the time-varying mesh and eccentric
//! terms) on q = T η, T from [`crate::solver::modal_reduction`] (TᵀM0T = I), the reduced
//! model `reduced_model.rs`'s.
//!
//! The constant reduced matrices K̃ = TᵀK0T, C̃ = Tᵀ(C0 + ΩG)T are dense r × r. Per
//! (Δt, Ω), P = (I + γΔt C̃ + βΔt² K̃)⁻¹ is formed once with A = P K̃, B = P C̃ and P times
//! the reduced load vectors Tᵀe (drive, mesh v, eccentric DOFs). A step is then
//!   η̈ = P g − A η̃ − B ṽ,  corrected by Woodbury for S(t) on the reduced basis Tᵀ[v, e…],
//! two r × r products and O(r) for the rest, independent of n. The time-varying terms are
//! those of the full model projected exactly: the mesh's k_n(t)·(Tᵀv)(Tᵀv)ᵀ and the
//! eccentric blocks on the rows of T at the unbalanced DOFs. With
//! [`SolverKind::DenseReference`] the step is instead the increment form on the reduced
//! system re-formed every step (its oracle, tests/physics/modal_reduction.rs).

use nalgebra::DMatrix;

use super::cache::FactorCache;
use super::constant::Constant;
use super::dense::{acceleration, newmark_dense};
use super::drive::Drive;
use super::driver::{FastStep, fast_step, gyro_fixed_point};
use super::integrator::{Integrator, ReducedSystem};
use super::reduced_model::ReducedModel;
use super::state::{Inputs, Kinematics, Scalars, SimState};
use super::varying::{Varying, VaryingContext};
use super::{SolverKind, StepContext, StepError, System};
use crate::dof;
use crate::error::AnalysisError;
use crate::gear::mesh::GearMesh;
use crate::solver::kernels::{SubMatVec, axpy, dot};
use crate::solver::newmark::Predictor;

/// The reduced model, its state and its per-(Δt, Ω) factorizations.
#[derive(Debug, Clone)]
pub(super) struct ReducedPath {
    model: ReducedModel,
    cache: FactorCache<Factors>,
    /// η, η̇, η̈ (r each).
    state: Kinematics,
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
    next: Kinematics,
    /// Coefficients [η̃, ṽ, −g] of [A | B | P·loads] (g: scalar load on each load vector).
    coef: Vec<f64>,
    /// Gyroscopic correction: scaled coefficients, the uncorrected η̈ and an iterate.
    scaled: Vec<f64>,
    acc0: Vec<f64>,
    trial: Vec<f64>,
    /// The time-varying terms and their Woodbury update.
    varying: Varying,
}

impl ReducedPath {
    /// The solver of a reduced model with `unbalances` eccentric masses, at rest.
    pub(super) fn new(model: ReducedModel, unbalances: usize) -> Self {
        let r = model.r;
        let rank = model.wb.len();
        let mesh_cols = usize::from(model.mesh_col.is_some());
        ReducedPath {
            work: Work {
                qt: vec![0.0; r],
                vt: vec![0.0; r],
                y: vec![0.0; r],
                dq: vec![0.0; r],
                next: Kinematics::zeros(r),
                coef: vec![0.0; 2 * r + model.n_loads],
                scaled: vec![0.0; r],
                acc0: vec![0.0; r],
                trial: vec![0.0; r],
                varying: Varying::new(rank, mesh_cols, unbalances),
            },
            state: Kinematics::zeros(r),
            model,
            cache: FactorCache::new(),
        }
    }

    /// The reduced dense reference's increment Δη into `work.dq`: the increment form on the
    /// reduced system re-formed at t_{n+1}, the eccentric elements linearized about the
    /// twist of η.
    fn dense_increment(&mut self, ctx: &StepContext<'_>) -> Result<(), StepError> {
        let (sys, sc, step) = (ctx.sys, ctx.scalars, ctx.step);
        let st = &self.state;
        let dense = self
            .model
            .system(sys, step.angle, &step.next, &st.q, sc.contact);
        let dq = newmark_dense(&dense, &step.nc, &st.q, &st.qd, &st.qdd)
            .map_err(|_| StepError::Singular { time: sc.time })?;
        self.work.dq.copy_from_slice(&dq);
        Ok(())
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
        let m = &self.model;
        let rank = m.wb.len();
        if rank == 0 {
            return Ok(());
        }
        let r = m.r;
        let w = &mut self.work.varying;
        for (k, &ck) in m.wb.iter().enumerate() {
            w.bty[k] = dot(&m.loads[ck * r..(ck + 1) * r], y);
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
        let (sys, sc, step) = (ctx.sys, ctx.scalars, ctx.step);
        let (p, next) = (&step.predictor, &step.next);
        let m = &self.model;
        let ci = self
            .cache
            .index(p.dt, omega_c, || factorize(m, p, omega_c, sc.time))?;
        let r = m.r;
        let (st, w) = (&self.state, &mut self.work);
        p.predict_into(&st.q, &st.qd, &st.qdd, &mut w.qt, &mut w.vt);
        let loads = &m.loads;
        let load = |l: usize| &loads[l * r..(l + 1) * r];
        let mesh_pred = m
            .mesh_col
            .map_or((0.0, 0.0), |l| (dot(load(l), &w.qt), dot(load(l), &w.vt)));
        for (u, e) in w.varying.ecc_state.iter_mut().enumerate() {
            let row = load(m.ecc_col + 4 * u + 3);
            *e = [dot(row, &w.qt), dot(row, &w.vt), dot(row, &st.q)];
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
        if let Some(l) = m.load_col {
            cg[l] = -drive.load_torque(next);
        }
        cg[m.inertial_col] = next.speed_rate;
        if let Some(l) = m.mesh_col {
            cg[l] = mesh_load;
        }
        for (u, l) in w.varying.ecc_loads.iter().enumerate() {
            for (c, v) in cg[m.ecc_col + 4 * u..m.ecc_col + 4 * u + 4]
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
        let settled = self.accelerations(ci, &mut y, p.gdt * d_omega, sc.time);
        self.work.y = y;
        if !settled? {
            return Ok(false);
        }
        let (st, w) = (&self.state, &mut self.work);
        for i in 0..r {
            w.dq[i] = p.increment(st.qd[i], st.qdd[i], w.y[i]);
        }
        Ok(true)
    }
}

impl Integrator for ReducedPath {
    fn name(&self) -> &'static str {
        "reduced"
    }

    fn boxed_clone(&self) -> Box<dyn Integrator> {
        Box::new(self.clone())
    }

    fn kinematics(&self) -> &Kinematics {
        &self.state
    }

    fn kinematics_mut(&mut self) -> &mut Kinematics {
        &mut self.state
    }

    /// The increment Δη (fast step, or the reduced dense reference), then the next
    /// (η, η̇, η̈) into the work, checked for divergence.
    fn advance(&mut self, ctx: &StepContext<'_>) -> Result<f64, StepError> {
        let (sys, sc, step) = (ctx.sys, ctx.scalars, ctx.step);
        let gyro_speed = match sys.options.solver {
            SolverKind::Fast => fast_step(self, ctx)?,
            SolverKind::DenseReference => {
                self.dense_increment(ctx)?;
                sc.gyro_speed
            }
        };
        let (time, number) = (step.time, step.number);
        let (m, w) = (&self.model, &mut self.work);
        let r = m.r;
        w.next.copy_from(&self.state);
        let [q, qd, qdd] = w.next.parts_mut();
        step.nc.update(q, qd, qdd, &w.dq);
        if w.next
            .parts()
            .iter()
            .any(|v| v.iter().any(|v| !v.is_finite()))
        {
            return Err(StepError::Diverged {
                time,
                step: number,
                reason: "non-finite modal coordinate".into(),
            });
        }
        // |q_i| ≤ tmax ‖η‖: form q = T η only when the bound reaches the limit.
        let limit = sys.options.divergence_limit;
        let eta = &w.next.q;
        let norm = eta.iter().map(|v| v * v).sum::<f64>().sqrt();
        if norm * m.tmax > limit {
            let n = m.basis.n;
            let mut x = vec![0.0; n];
            for (j, &e) in eta[..r].iter().enumerate() {
                axpy(&mut x, m.basis.column(j), e);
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

    /// Swaps the accepted step's (η, η̇, η̈) into the state.
    fn commit(&mut self) {
        std::mem::swap(&mut self.state, &mut self.work.next);
    }

    fn take_rigid(&mut self, drive: &Drive) -> [f64; 3] {
        let rigid = self.model.rigid_part(drive, self.state.parts());
        self.model.remove_rigid(rigid, self.state.parts_mut());
        rigid
    }

    /// q = T η (and rates), with η, η̇, η̈ themselves.
    fn physical(&self, k: &Constant) -> ([Vec<f64>; 3], Vec<f64>) {
        let st = &self.state;
        let physical = st.parts().map(|v| self.model.expand(v, &k.perm));
        (physical, [&st.q[..], &st.qd, &st.qdd].concat())
    }

    fn displacements(&self, k: &Constant) -> Vec<f64> {
        self.model.expand(&self.state.q, &k.perm)
    }

    fn physical_at(&self, k: &Constant, dofs: &[usize]) -> Option<[Vec<f64>; 3]> {
        Some(self.model.physical_at(self.state.parts(), &k.iperm, dofs))
    }

    fn mesh_deflection(&self, _mesh: &GearMesh, _k: &Constant) -> (f64, f64) {
        self.model.mesh_deflection(&self.state.q, &self.state.qd)
    }

    fn restore(&mut self, k: &Constant, state: &SimState) -> bool {
        let (n, r) = (k.perm.len(), self.model.r);
        let full = [&state.q, &state.qd, &state.qdd]
            .iter()
            .all(|v| v.len() == n);
        let modal = if state.modal.len() == 3 * r {
            state.modal.clone()
        } else if full && state.modal.is_empty() {
            let physical = [&state.q[..], &state.qd, &state.qdd];
            self.model.project(physical, &k.m0, &k.iperm)
        } else {
            return false;
        };
        let (q, rest) = modal.split_at(r);
        let (qd, qdd) = rest.split_at(r);
        self.state = Kinematics {
            q: q.to_vec(),
            qd: qd.to_vec(),
            qdd: qdd.to_vec(),
        };
        true
    }

    fn start(
        &mut self,
        sys: &System,
        inputs: &Inputs,
        place: bool,
    ) -> Result<Vec<f64>, AnalysisError> {
        let eta = self.model.static_coordinates(sys, inputs)?;
        if place {
            self.state.q.copy_from_slice(&eta);
        }
        Ok(self.model.expand(&eta, &sys.constant.perm))
    }

    fn start_acceleration(&mut self, sys: &System, scalars: &Scalars) -> Result<(), AnalysisError> {
        let (sc, st) = (scalars, &self.state);
        let dense = self
            .model
            .system(sys, sc.driver_angle, &sc.inputs, &st.q, sc.contact);
        let acc = acceleration(dense, &st.q, &st.qd)?;
        self.state.qdd.copy_from_slice(&acc);
        Ok(())
    }

    fn factorizations(&self) -> u64 {
        self.cache.built()
    }

    fn reduced(&self) -> Option<ReducedSystem<'_>> {
        let m = &self.model;
        Some(ReducedSystem {
            basis: &m.basis,
            c0: &m.c0,
            g: &m.g,
            mesh: m.mesh_col.map(|l| m.load(l)),
        })
    }
}

/// P = (I + γΔt C̃ + βΔt² K̃)⁻¹ at (Δt, Ω) with its products.
fn factorize(
    m: &ReducedModel,
    pred: &Predictor,
    omega: f64,
    time: f64,
) -> Result<Factors, StepError> {
    let r = m.r;
    let ceff = DMatrix::from_fn(r, r, |i, j| m.c0[j * r + i] + omega * m.g[j * r + i]);
    let kr = DMatrix::from_fn(r, r, |i, j| m.k[j * r + i]);
    let mstar = DMatrix::identity(r, r) + &ceff * pred.gdt + &kr * pred.bdt2;
    let p = mstar
        .lu()
        .try_inverse()
        .filter(|p| p.iter().all(|v| v.is_finite()))
        .ok_or(StepError::Singular { time })?;
    let a = &p * kr;
    let b = &p * ceff;
    let pg: Vec<f64> = (&p * DMatrix::from_column_slice(r, r, &m.g))
        .iter()
        .copied()
        .collect();
    let loads = DMatrix::from_column_slice(r, m.n_loads, &m.loads);
    let zl = &p * loads;
    let mut abz = Vec::with_capacity(r * (2 * r + m.n_loads));
    abz.extend(a.iter());
    abz.extend(b.iter());
    abz.extend(zl.iter());
    let rank = m.wb.len();
    let mut zw = Vec::with_capacity(r * rank);
    let mut btz = vec![0.0; rank * rank];
    for (j, &cj) in m.wb.iter().enumerate() {
        let z = &zl.as_slice()[cj * r..(cj + 1) * r];
        zw.extend_from_slice(z);
        for (k, &ck) in m.wb.iter().enumerate() {
            btz[j * rank + k] = dot(m.load(ck), z);
        }
    }
    Ok(Factors { abz, zw, pg, btz })
}
