//! The dense system: M, C, K and F of the whole system re-formed from the dense global
//! matrices and the full eccentric terms, and its Newmark increment by LU (faer; the
//! paper's algorithm, Section 4) — the dense reference's step (`reference.rs`). The start's
//! static solution and consistent acceleration are dense solves as well.

use faer::Mat;

use super::System;
use super::state::{Inputs, Scalars};
use crate::dof::global_dof;
use crate::error::AnalysisError;
use crate::gear::backlash::ContactState;
use crate::gear::eccentric_mass::{DOF_THETA_X, NODE_DOFS};
use crate::solver::dense_lu;
use crate::solver::newmark::NewmarkConstants;
use crate::spec::DriveMode;

/// A dense system M q̈ + C q̇ + K q = F.
pub(super) struct DenseSystem {
    pub m: Mat<f64>,
    pub c: Mat<f64>,
    pub k: Mat<f64>,
    pub f: Vec<f64>,
}

impl System {
    /// Dense M, C, K and F of the whole system (model order) at a driver angle and inputs,
    /// the eccentric elements linearized about the twist of the model-order `q`.
    pub(super) fn dense_system(
        &self,
        angle: f64,
        inputs: &Inputs,
        q: &[f64],
        contact: ContactState,
    ) -> DenseSystem {
        let n = self.model.dof_count();
        let mut m = self.model.mass.clone();
        let mut c = &self.constant.c0_dense + &self.model.gyroscopic * faer::Scale(inputs.speed);
        let mut k = self.model.stiffness.clone();
        let mut f = vec![0.0; n];
        self.drive.add_loads(&self.drive.model, inputs, &mut f);
        if let Some(mesh) = &self.model.mesh {
            // F_n = a [k_n (v·q + o) + c_n v·q̇] acts as −v F_n (`gear/backlash.rs`).
            let (a, o) = mesh.backlash.law(contact);
            let kn = a * mesh.normal_stiffness(mesh.mesh_phase(angle));
            mesh.add_scaled_to(&mut k, kn);
            mesh.add_scaled_to(&mut c, a * mesh.damping);
            if o != 0.0 {
                for (&d, &v) in mesh.dofs.iter().zip(mesh.v.iter()) {
                    f[d] -= v * kn * o;
                }
            }
        }
        for u in &self.unbalances {
            let (th, thd, thdd) = u.nominal(angle, inputs);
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
                // K_u acts on θx − twist (the linearization point), except the paper's
                // κ_u on the θx diagonal, which acts on θx as printed.
                let compensated = if i == DOF_THETA_X {
                    0.0
                } else {
                    t.k[(i, DOF_THETA_X)]
                };
                f[d[i]] += t.f[i] + compensated * twist;
                for j in 0..4 {
                    m[(d[i], d[j])] += t.m[(i, j)];
                    c[(d[i], d[j])] += t.c[(i, j)];
                    k[(d[i], d[j])] += t.k[(i, j)];
                }
            }
        }
        DenseSystem { m, c, k, f }
    }

    /// The consistent acceleration q̈ (model order) of the model-order q, q̇ at `scalars`:
    /// M q̈ = F − C q̇ − K q with the system at their driver angle, inputs and contact state.
    pub(super) fn consistent_acceleration(
        &self,
        scalars: &Scalars,
        q: &[f64],
        qd: &[f64],
    ) -> Result<Vec<f64>, AnalysisError> {
        let sc = scalars;
        let sys = self.dense_system(sc.driver_angle, &sc.inputs, q, sc.contact);
        acceleration(sys, q, qd)
    }

    /// Static displacement (model order) under a drive torque with the mean mesh
    /// stiffness, no unbalance: (K + k̄_n v vᵀ) q = F.
    pub(super) fn static_solution(&self, torque: f64) -> Result<Vec<f64>, AnalysisError> {
        let mut f = vec![0.0; self.model.dof_count()];
        f[self.constant.drive_dof] = torque;
        self.model.static_displacement(&f)
    }

    /// The start (model order) under the initial inputs, mean mesh, no unbalance: static
    /// equilibrium (K + k̄_n v vᵀ) q = F in the dynamometer and speed-driven modes (F with the
    /// inertial load of the frame's acceleration); in the
    /// torque-driven mode, whose train is free, the quasi-static state of its uniform
    /// acceleration a = uᵀF / J0, K q = F − a M0 u, with no rigid part (uᵀM0 q = 0).
    pub(super) fn start_solution(&self, inputs: &Inputs) -> Result<Vec<f64>, AnalysisError> {
        if self.drive.mode != DriveMode::Torque {
            let mut f = vec![0.0; self.model.dof_count()];
            self.drive.add_loads(&self.drive.model, inputs, &mut f);
            return self.model.static_displacement(&f);
        }
        let k = &self.model.stiffness + self.model.mean_mesh_stiffness();
        let n = k.nrows();
        let mut f = vec![0.0; n];
        let inputs = Inputs {
            speed_rate: 0.0,
            ..*inputs
        };
        self.drive.add_loads(&self.drive.model, &inputs, &mut f);
        let a = self.drive.rigid_load(&inputs) / self.drive.inertia;
        let mut bordered = Mat::<f64>::zeros(n + 1, n + 1);
        bordered.as_mut().submatrix_mut(0, 0, n, n).copy_from(&k);
        let mut rhs = Mat::<f64>::zeros(n + 1, 1);
        for (i, &fi) in f.iter().enumerate() {
            rhs[(i, 0)] = fi;
        }
        for &(i, w) in &self.drive.model.m0_u {
            bordered[(i, n)] = w;
            bordered[(n, i)] = w;
            rhs[(i, 0)] -= a * w;
        }
        let mut q = dense_lu::solve(bordered, rhs)?;
        q.truncate(n);
        Ok(q)
    }
}

/// q̈ from M q̈ = F − C q̇ − K q (the consistent acceleration of a state).
pub(super) fn acceleration(
    sys: DenseSystem,
    q: &[f64],
    qd: &[f64],
) -> Result<Vec<f64>, AnalysisError> {
    let rhs = col(&sys.f) - &sys.c * col(qd) - &sys.k * col(q);
    dense_lu::solve(sys.m, rhs)
}

/// Newmark increment Δq of a dense system: K̄ Δq = F − K q + M(a2 q̇ + a3 q̈) + C(a4 q̇ + a5 q̈)
/// with K̄ = K + a0 M + a1 C (the paper's algorithm).
pub(super) fn newmark_dense(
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
    dense_lu::solve(kbar, rhs)
}

/// A column vector.
pub(super) fn col(v: &[f64]) -> Mat<f64> {
    Mat::from_fn(v.len(), 1, |i, _| v[i])
}
