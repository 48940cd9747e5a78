//! Going back to a state: a [`Checkpoint`] of the solver's own state and its rollback,
//! bit for bit and without forming anything (a failed step, a step split at a flank
//! crossing, the FMU's rollback), and the restore of a public [`SimState`] (the FMU's state
//! restore), projected onto the reduced coordinates when it carries none.

use super::state::{Kinematics, Scalars, SimState};
use super::{Simulation, StepError};

/// The solver's own state (in the path's own coordinates: the solver's DOF order, the
/// model's for the dense reference, or the reduced coordinates alone) kept for a rollback: [`Simulation::checkpoint`] copies it in O(n) or
/// O(r), with nothing formed and, once sized, nothing allocated;
/// [`Simulation::rollback`] puts it back.
#[derive(Debug, Clone, Default)]
pub struct Checkpoint {
    scalars: Scalars,
    solver: Kinematics,
    /// DOF of the model and the path it came from.
    dof: usize,
    path: &'static str,
}

impl Checkpoint {
    /// Copies `src` into `self`, reusing `self`'s vectors.
    pub(super) fn copy_from(&mut self, src: &Checkpoint) {
        self.scalars = src.scalars;
        self.solver.copy_from(&src.solver);
        self.dof = src.dof;
        self.path = src.path;
    }
}

impl Simulation {
    /// Copy the solver's state into `into` (see [`Checkpoint`]).
    pub fn checkpoint(&self, into: &mut Checkpoint) {
        into.scalars = self.scalars;
        self.integrator.checkpoint(&mut into.solver);
        into.dof = self.sys.model.dof_count();
        into.path = self.integrator.name();
    }

    /// Return to a state copied by [`Simulation::checkpoint`] of this simulation, bit for
    /// bit; a checkpoint whose sizes do not fit is refused and nothing changes.
    pub fn rollback(&mut self, from: &Checkpoint) -> Result<(), StepError> {
        let fits = from.dof == self.sys.model.dof_count()
            && from.path == self.integrator.name()
            && self.integrator.rollback(&from.solver);
        if !fits {
            return Err(StepError::InvalidStep(
                "the checkpoint is not of this simulation (its sizes differ)".into(),
            ));
        }
        *self.scalars_mut() = from.scalars;
        Ok(())
    }

    /// Replace the state (e.g. an FMU state restore). The vectors must have n entries;
    /// with a reduction, a state carrying its 3r reduced coordinates is taken as is (exact
    /// round trip), one with only q, q̇, q̈ is projected: η = TᵀM0 q.
    pub fn restore(&mut self, state: SimState) -> Result<(), StepError> {
        let finite = state.time.is_finite()
            && state.driver_angle.is_finite()
            && state.gyro_speed.is_finite()
            && state.mesh_force_peak.is_finite()
            && state.flank_time.is_finite()
            && state.flank_span.is_finite()
            && state
                .q
                .iter()
                .chain(&state.qd)
                .chain(&state.qdd)
                .chain(&state.modal)
                .all(|v| v.is_finite());
        if !finite || !self.integrator.restore(&self.sys.constant, &state) {
            let n = self.sys.model.dof_count();
            let r = self.integrator.reduced().map_or(0, |red| red.basis.r);
            return Err(StepError::InvalidStep(format!(
                "state does not fit this model ({n} DOF, {r} reduced coordinates, finite values)"
            )));
        }
        *self.scalars_mut() = Scalars::of(&state);
        Ok(())
    }
}
