//! The full model's fast step, in Newmark's acceleration form (Hughes, *The Finite Element
//! Method*, §9.1): with the predictors q̃ = q + Δt q̇ + Δt²(½ − β) q̈ and
//! ṽ = q̇ + Δt(1 − γ) q̈ ([`Predictor`], the reduced path's as well),
//!   (M + γΔt C + βΔt² K) q̈_{n+1} = F − C ṽ − K q̃   (all at t_{n+1}).
//! The constant part M*0 = M0 + γΔt (C0 + Ω_c G) + βΔt² K0 (`constant.rs`) is factored per
//! (Δt, Ω_c) with Z = M*0⁻¹ B and BᵀZ (`cache.rs`); each step is one banded solve
//! y0 = M*0⁻¹ f and the Woodbury correction q̈ = y0 − Z (I + S BᵀZ)⁻¹ S Bᵀ y0 for the
//! time-varying S(t) (`varying.rs`): two banded products, no allocation, no re-assembly.
//! The state stays in solver order and the next one is written in place.

use super::cache::FactorCache;
use super::constant::{Constant, permute};
use super::divergence::check_divergence;
use super::drive::Drive;
use super::driver::{FastStep, fast_step, gyro_fixed_point};
use super::integrator::Integrator;
use super::state::{Inputs, Kinematics, Scalars, SimState};
use super::varying::{Varying, VaryingContext};
use super::{StepContext, StepError, System};
use crate::error::AnalysisError;
use crate::gear::eccentric_mass::UnbalanceModel;
use crate::gear::mesh::GearMesh;
use crate::solver::banded::{BlockBand, BlockBandLu};
use crate::solver::newmark::Predictor;

/// The full finite-element model's solver: its state, factorizations and work vectors.
#[derive(Debug, Clone)]
pub(super) struct FullPath {
    /// Basis size r of the Woodbury update.
    rank: usize,
    cache: FactorCache<Factorization>,
    /// q, q̇, q̈ in solver order.
    state: Kinematics,
    work: Work,
}

/// The factorization of M*0 for one (Δt, Ω_c) with its Woodbury precomputations.
#[derive(Debug, Clone)]
struct Factorization {
    lu: BlockBandLu,
    /// C0 + Ω_c G (solver order) for the load.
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
    /// The load, then the next q̈.
    rhs: Vec<f64>,
    /// The time-varying terms and their Woodbury update.
    varying: Varying,
    /// The load at the factorization's speed and the next iterate of the gyroscopic
    /// correction (solver order).
    f0: Vec<f64>,
    next: Vec<f64>,
}

impl FullPath {
    /// A solver for `n` DOF with a Woodbury basis of `rank` columns and `unbalances`
    /// eccentric masses.
    pub(super) fn new(n: usize, rank: usize, col0: usize, unbalances: usize) -> Self {
        FullPath {
            rank,
            cache: FactorCache::new(),
            state: Kinematics::zeros(n),
            work: Work {
                qt: vec![0.0; n],
                vt: vec![0.0; n],
                rhs: vec![0.0; n],
                varying: Varying::new(rank, col0, unbalances),
                f0: vec![0.0; n],
                next: vec![0.0; n],
            },
        }
    }

    /// acc ← q̈_{n+1} from the load f in `acc` (and `work.f0` when ΔΩ ≠ 0): M*(t)⁻¹ f,
    /// then the gyroscopic fixed point with `g_dt_d_omega` = γΔtΔΩ. `Ok(false)` if it
    /// did not settle.
    fn accelerations(
        &mut self,
        sys: &System,
        ci: usize,
        acc: &mut Vec<f64>,
        g_dt_d_omega: f64,
        time: f64,
    ) -> Result<bool, StepError> {
        self.apply_inverse(sys, ci, acc, time)?;
        if g_dt_d_omega == 0.0 {
            return Ok(true);
        }
        let mut trial = std::mem::take(&mut self.work.next);
        let f0 = std::mem::take(&mut self.work.f0);
        let settled = gyro_fixed_point(acc, &mut trial, |a, out| {
            out.copy_from_slice(&f0);
            sys.constant.g.mul_add(-g_dt_d_omega, a, out);
            self.apply_inverse(sys, ci, out, time)
        });
        self.work.f0 = f0;
        self.work.next = trial;
        settled
    }

    /// v ← M*(t)⁻¹ v: the banded solve with factorization `ci`, then the Woodbury
    /// correction q̈ = y0 − Z (I + S BᵀZ)⁻¹ S Bᵀ y0 with the step's S (in `work.s`).
    fn apply_inverse(
        &mut self,
        sys: &System,
        ci: usize,
        v: &mut [f64],
        time: f64,
    ) -> Result<(), StepError> {
        let f = self.cache.get(ci);
        f.lu.solve_in_place(v);
        let r = self.rank;
        if r == 0 {
            return Ok(());
        }
        let w = &mut self.work.varying;
        basis_transpose_times(sys, v, &mut w.bty);
        if !w.coefficients(&f.btz) {
            return Err(StepError::Singular { time });
        }
        let n = v.len();
        for ((j, &(lo, hi)), &xj) in f.z_rows.iter().enumerate().zip(&w.x) {
            let zj = &f.z[j * n + lo..j * n + hi];
            for (q, z) in v[lo..hi].iter_mut().zip(zj) {
                *q -= z * xj;
            }
        }
        Ok(())
    }
}

impl Integrator for FullPath {
    fn name(&self) -> &'static str {
        "full"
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

    /// The new state lands in (work.qt, work.vt, work.rhs).
    fn advance(&mut self, ctx: &StepContext<'_>) -> Result<f64, StepError> {
        let gyro_speed = fast_step(self, ctx)?;
        let (sys, step, w) = (ctx.sys, ctx.step, &self.work);
        let (perm, limit) = (&sys.constant.perm, sys.options.divergence_limit);
        let next = [&w.qt[..], &w.vt, &w.rhs];
        check_divergence(next, |k| k, perm, limit, step.time, step.number)?;
        Ok(gyro_speed)
    }

    /// Swaps the accepted step's q, q̇, q̈ into the state.
    fn commit(&mut self) {
        let (st, w) = (&mut self.state, &mut self.work);
        std::mem::swap(&mut st.q, &mut w.qt);
        std::mem::swap(&mut st.qd, &mut w.vt);
        std::mem::swap(&mut st.qdd, &mut w.rhs);
    }

    fn take_rigid(&mut self, drive: &Drive) -> [f64; 3] {
        let rigid = drive.rigid_part(&drive.solver, self.state.parts());
        drive.remove_rigid(&drive.solver, rigid, self.state.parts_mut());
        rigid
    }

    fn physical(&self, k: &Constant) -> ([Vec<f64>; 3], Vec<f64>) {
        (self.state.parts().map(|v| k.to_model(v)), vec![])
    }

    fn displacements(&self, k: &Constant) -> Vec<f64> {
        k.to_model(&self.state.q)
    }

    fn mesh_deflection(&self, mesh: &GearMesh, k: &Constant) -> (f64, f64) {
        let at = |v: &[f64]| -> f64 {
            mesh.dofs
                .iter()
                .zip(mesh.v.iter())
                .map(|(&d, &c)| c * v[k.iperm[d]])
                .sum()
        };
        (at(&self.state.q), at(&self.state.qd))
    }

    fn restore(&mut self, k: &Constant, state: &SimState) -> bool {
        let n = k.perm.len();
        let fits = [&state.q, &state.qd, &state.qdd]
            .iter()
            .all(|v| v.len() == n)
            && state.modal.is_empty();
        if fits {
            self.state = Kinematics {
                q: permute(&state.q, &k.perm),
                qd: permute(&state.qd, &k.perm),
                qdd: permute(&state.qdd, &k.perm),
            };
        }
        fits
    }

    fn start(
        &mut self,
        sys: &System,
        inputs: &Inputs,
        place: bool,
    ) -> Result<Vec<f64>, AnalysisError> {
        let q = sys.start_solution(inputs)?;
        if place {
            self.state.q = permute(&q, &sys.constant.perm);
        }
        Ok(q)
    }

    fn start_acceleration(&mut self, sys: &System, scalars: &Scalars) -> Result<(), AnalysisError> {
        let k = &sys.constant;
        let (q, qd) = (k.to_model(&self.state.q), k.to_model(&self.state.qd));
        let acc = sys.consistent_acceleration(scalars, &q, &qd)?;
        self.state.qdd = permute(&acc, &k.perm);
        Ok(())
    }

    fn factorizations(&self) -> u64 {
        self.cache.built()
    }
}

impl FastStep for FullPath {
    fn attempt(&mut self, ctx: &StepContext<'_>, omega_c: f64) -> Result<bool, StepError> {
        let (sys, sc, step) = (ctx.sys, ctx.scalars, ctx.step);
        let (p, next) = (&step.predictor, &step.next);
        let rank = self.rank;
        let ci = self
            .cache
            .index(p.dt, omega_c, || factorize(sys, p, omega_c, rank, sc.time))?;
        let k = &sys.constant;
        let (st, w) = (&self.state, &mut self.work);
        let rhs = &mut w.rhs;
        for ((((qt, vt), f), (&q, &qd)), &qdd) in
            w.qt.iter_mut()
                .zip(w.vt.iter_mut())
                .zip(rhs.iter_mut())
                .zip(st.q.iter().zip(&st.qd))
                .zip(&st.qdd)
        {
            (*qt, *vt) = p.predict(q, qd, qdd);
            *f = 0.0;
        }
        sys.drive.add_loads(&sys.drive.solver, next, rhs);
        let f = self.cache.get(ci);
        BlockBand::sub_mul2(&k.k0, &f.c_eff, &w.qt, &w.vt, rhs);
        // S(t) and the time-varying parts of K and C in the load.
        let mesh = sys.model.mesh.as_ref();
        let mesh_pred = mesh.map_or((0.0, 0.0), |m| {
            let (mut d, mut dv) = (0.0, 0.0);
            for (&i, &v) in k.mesh_idx.iter().zip(m.v.iter()) {
                d += v * w.qt[i];
                dv += v * w.vt[i];
            }
            (d, dv)
        });
        for (e, idx) in w.varying.ecc_state.iter_mut().zip(&k.ecc_idx) {
            *e = [w.qt[idx[3]], w.vt[idx[3]], st.q[idx[3]]];
        }
        let vctx = VaryingContext::of(ctx, p.bdt2, p.gdt);
        let load = w.varying.fill(&vctx, mesh_pred);
        if let Some(m) = mesh {
            for (&i, &v) in k.mesh_idx.iter().zip(m.v.iter()) {
                rhs[i] -= v * load;
            }
        }
        for (l, idx) in w.varying.ecc_loads.iter().zip(&k.ecc_idx) {
            for i in 0..4 {
                rhs[idx[i]] += l[i];
            }
        }
        let d_omega = next.speed - self.cache.omega(ci);
        if d_omega != 0.0 {
            k.g.mul_add(-d_omega, &w.vt, rhs);
            w.f0.copy_from_slice(rhs);
        }
        // The work vectors are taken out for the solve and always put back.
        let mut acc = std::mem::take(&mut self.work.rhs);
        let settled = self.accelerations(sys, ci, &mut acc, p.gdt * d_omega, sc.time);
        self.work.rhs = acc;
        if !settled? {
            return Ok(false);
        }
        // q_{n+1} = q̃ + βΔt² q̈_{n+1}, q̇_{n+1} = ṽ + γΔt q̈_{n+1}, in place.
        let w = &mut self.work;
        p.correct(&mut w.qt, &mut w.vt, &w.rhs);
        Ok(true)
    }
}

/// The factorization of M*0 at (Δt, Ω) with Z = M*0⁻¹ B, its row ranges and BᵀZ.
fn factorize(
    sys: &System,
    p: &Predictor,
    omega: f64,
    r: usize,
    time: f64,
) -> Result<Factorization, StepError> {
    let k = &sys.constant;
    let mut c_eff = k.c0.clone();
    c_eff.add_scaled(omega, &k.g);
    let mut mstar = k.m0.clone();
    mstar.add_scaled(p.gdt, &c_eff);
    mstar.add_scaled(p.bdt2, &k.k0);
    let lu = mstar.lu().ok_or(StepError::Singular { time })?;
    let n = k.perm.len();
    let mut z = basis(sys, r);
    for j in 0..r {
        lu.solve_in_place(&mut z[j * n..(j + 1) * n]);
    }
    let mut btz = vec![0.0; r * r];
    for j in 0..r {
        basis_transpose_times(sys, &z[j * n..(j + 1) * n], &mut btz[j * r..(j + 1) * r]);
    }
    let z_rows = (0..r)
        .map(|j| {
            let col = &z[j * n..(j + 1) * n];
            let lo = col.iter().position(|&v| v != 0.0).unwrap_or(0);
            let hi = col.iter().rposition(|&v| v != 0.0).map_or(0, |i| i + 1);
            (lo, hi.max(lo))
        })
        .collect();
    Ok(Factorization {
        lu,
        c_eff,
        z_rows,
        z,
        btz,
    })
}

/// bty = Bᵀ y (solver order; B = [v, e_y, e_z, e_θx of each dynamic unbalance]).
fn basis_transpose_times(sys: &System, y: &[f64], bty: &mut [f64]) {
    let k = &sys.constant;
    let mut col = 0;
    if let Some(mesh) = &sys.model.mesh {
        bty[0] = k
            .mesh_idx
            .iter()
            .zip(mesh.v.iter())
            .map(|(&i, &v)| v * y[i])
            .sum();
        col = 1;
    }
    if sys.options.unbalance_model == UnbalanceModel::Dynamic {
        for idx in &k.ecc_idx {
            for &i in &idx[1..4] {
                bty[col] = y[i];
                col += 1;
            }
        }
    }
}

/// The basis B as dense columns (n × r, solver order), for the factorization.
fn basis(sys: &System, r: usize) -> Vec<f64> {
    let k = &sys.constant;
    let n = k.perm.len();
    let mut b = vec![0.0; n * r];
    let mut col = 0;
    if let Some(mesh) = &sys.model.mesh {
        for (&i, &v) in k.mesh_idx.iter().zip(mesh.v.iter()) {
            b[i] += v;
        }
        col = 1;
    }
    if sys.options.unbalance_model == UnbalanceModel::Dynamic {
        for idx in &k.ecc_idx {
            for &i in &idx[1..4] {
                b[col * n + i] = 1.0;
                col += 1;
            }
        }
    }
    b
}
