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
use super::dense::newmark_dense;
use super::driver::{FastStep, fast_step, gyro_fixed_point};
use super::varying::{Varying, VaryingContext};
use super::{SimState, SolverKind, StepContext, StepError, System};
use crate::dof;
use crate::gear::eccentric_mass::UnbalanceModel;
use crate::solver::banded::{BlockBand, BlockBandLu};
use crate::solver::newmark::Predictor;

/// The full finite-element model's solver: its factorizations and work vectors.
#[derive(Debug, Clone)]
pub(super) struct FullPath {
    /// Basis size r of the Woodbury update.
    rank: usize,
    cache: FactorCache<Factorization>,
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

    /// Factorizations of M*0 so far.
    pub(super) fn factorizations(&self) -> u64 {
        self.cache.built()
    }

    /// One step into the work vectors (fast path or dense reference), checked for
    /// divergence; the Ω_c the state keeps. On error nothing of the state changed.
    pub(super) fn advance(&mut self, ctx: &StepContext<'_>) -> Result<f64, StepError> {
        let (sys, st, step) = (ctx.sys, ctx.state, ctx.step);
        let gyro_speed = match sys.options.solver {
            // The new state lands in (work.qt, work.vt, work.rhs).
            SolverKind::Fast => fast_step(self, ctx)?,
            SolverKind::DenseReference => {
                self.dense_step(sys, st, step)?;
                st.gyro_speed
            }
        };
        let w = &self.work;
        let limit = sys.options.divergence_limit;
        let perm = &sys.constant.perm;
        check_divergence(&w.qt, &w.vt, &w.rhs, perm, limit, step.time, step.number)?;
        Ok(gyro_speed)
    }

    /// Swap the accepted step's q, q̇, q̈ into `state` (solver order).
    pub(super) fn commit(&mut self, state: &mut SimState) {
        let w = &mut self.work;
        std::mem::swap(&mut state.q, &mut w.qt);
        std::mem::swap(&mut state.qd, &mut w.vt);
        std::mem::swap(&mut state.qdd, &mut w.rhs);
    }

    /// The dense reference's step, in model order, into the work vectors (solver order).
    fn dense_step(
        &mut self,
        sys: &System,
        st: &SimState,
        step: &super::Step,
    ) -> Result<(), StepError> {
        let k = &sys.constant;
        let (mut q, mut qd, mut qdd) = (k.to_model(&st.q), k.to_model(&st.qd), k.to_model(&st.qdd));
        let dense = sys.dense_system(step.angle, &step.next, &q, st.contact);
        let dq = newmark_dense(&dense, &step.nc, &q, &qd, &qdd)
            .map_err(|_| StepError::Singular { time: st.time })?;
        step.nc.update(&mut q, &mut qd, &mut qdd, &dq);
        let w = &mut self.work;
        for (k, &m) in k.perm.iter().enumerate() {
            w.qt[k] = q[m];
            w.vt[k] = qd[m];
            w.rhs[k] = qdd[m];
        }
        Ok(())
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

    /// Index of the factorization for (Δt, Ω_c), computing it if needed.
    fn cache_index(
        &mut self,
        sys: &System,
        p: &Predictor,
        omega: f64,
        time: f64,
    ) -> Result<usize, StepError> {
        if let Some(i) = self.cache.find(p.dt, omega) {
            return Ok(i);
        }
        let factors = factorize(sys, p, omega, self.rank, time)?;
        Ok(self.cache.insert(p.dt, omega, factors))
    }
}

impl FastStep for FullPath {
    fn attempt(&mut self, ctx: &StepContext<'_>, omega_c: f64) -> Result<bool, StepError> {
        let (sys, st, step) = (ctx.sys, ctx.state, ctx.step);
        let (p, next) = (&step.predictor, &step.next);
        let ci = self.cache_index(sys, p, omega_c, st.time)?;
        let k = &sys.constant;
        let w = &mut self.work;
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
        let settled = self.accelerations(sys, ci, &mut acc, p.gdt * d_omega, st.time);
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
    // One branch-free pass on the common path: v·0 is NaN exactly for a non-finite v, so
    // `nan` stays 0 iff every value is finite; `over` counts |q| > limit.
    let (mut nan, mut over) = (0.0f64, 0usize);
    for &v in q {
        nan += v * 0.0;
        over += usize::from(v.abs() > limit);
    }
    for &v in qd.iter().chain(qdd) {
        nan += v * 0.0;
    }
    let ok = nan == 0.0 && over == 0;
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
                "{} = {v:e} beyond the limit {limit} or not finite",
                dof::describe(i)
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
