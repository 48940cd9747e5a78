//! The dense reference path: every step re-forms M, C, K and F of the whole system and
//! LU-factors K̄ (`dense.rs`; the paper's algorithm, Section 4), in the model's DOF order.
//! It shares no solver code with the fast paths and is their oracle (tests/physics/simulation.rs,
//! tests/physics/backlash.rs).

use super::constant::Constant;
use super::dense::newmark_dense;
use super::divergence::check_divergence;
use super::drive::Drive;
use super::integrator::Integrator;
use super::state::{Inputs, Kinematics, Scalars, SimState};
use super::{StepContext, StepError, System};
use crate::error::AnalysisError;
use crate::gear::mesh::GearMesh;

/// The dense reference's state and the step it advanced to.
#[derive(Debug, Clone)]
pub(super) struct DensePath {
    /// q, q̇, q̈ in model order.
    state: Kinematics,
    /// The next q, q̇, q̈ (taken by [`Integrator::commit`]).
    next: Kinematics,
}

impl DensePath {
    /// The reference for `n` DOF, at rest.
    pub(super) fn new(n: usize) -> Self {
        DensePath {
            state: Kinematics::zeros(n),
            next: Kinematics::zeros(n),
        }
    }
}

impl Integrator for DensePath {
    fn name(&self) -> &'static str {
        "dense"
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

    /// The increment-form step K̄ Δq = … of the re-formed system (`dense.rs`), the
    /// eccentric elements linearized about the state's twist; Ω_c stays the state's.
    fn advance(&mut self, ctx: &StepContext<'_>) -> Result<f64, StepError> {
        let (sys, sc, step) = (ctx.sys, ctx.scalars, ctx.step);
        let st = &self.state;
        let dense = sys.dense_system(step.angle, &step.next, &st.q, sc.contact);
        let dq = newmark_dense(&dense, &step.nc, &st.q, &st.qd, &st.qdd)
            .map_err(|_| StepError::Singular { time: sc.time })?;
        self.next.copy_from(st);
        let [q, qd, qdd] = self.next.parts_mut();
        step.nc.update(q, qd, qdd, &dq);
        let (perm, limit) = (&sys.constant.perm, sys.options.divergence_limit);
        let at = |k: usize| perm[k];
        check_divergence(self.next.parts(), at, perm, limit, step.time, step.number)?;
        Ok(sc.gyro_speed)
    }

    fn commit(&mut self) {
        std::mem::swap(&mut self.state, &mut self.next);
    }

    fn take_rigid(&mut self, drive: &Drive) -> [f64; 3] {
        let rigid = drive.rigid_part(&drive.model, self.state.parts());
        drive.remove_rigid(&drive.model, rigid, self.state.parts_mut());
        rigid
    }

    fn physical(&self, _k: &Constant) -> ([Vec<f64>; 3], Vec<f64>) {
        (self.state.parts().map(<[f64]>::to_vec), vec![])
    }

    fn displacements(&self, _k: &Constant) -> Vec<f64> {
        self.state.q.clone()
    }

    fn mesh_deflection(&self, mesh: &GearMesh, _k: &Constant) -> (f64, f64) {
        (
            mesh.deflection(&self.state.q),
            mesh.deflection(&self.state.qd),
        )
    }

    fn restore(&mut self, k: &Constant, state: &SimState) -> bool {
        let n = k.perm.len();
        let fits = [&state.q, &state.qd, &state.qdd]
            .iter()
            .all(|v| v.len() == n)
            && state.modal.is_empty();
        if fits {
            self.state = Kinematics {
                q: state.q.clone(),
                qd: state.qd.clone(),
                qdd: state.qdd.clone(),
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
            self.state.q.clone_from(&q);
        }
        Ok(q)
    }

    fn start_acceleration(&mut self, sys: &System, scalars: &Scalars) -> Result<(), AnalysisError> {
        let st = &self.state;
        self.state.qdd = sys.consistent_acceleration(scalars, &st.q, &st.qd)?;
        Ok(())
    }
}
