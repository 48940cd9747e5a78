//! The one interface of the paths that advance the state: the full model's fast step
//! (banded LU + Woodbury, `fast.rs`), the modal reduction's (`reduced.rs`) and the dense
//! reference (`reference.rs`). [`Simulation`](super::Simulation) holds one, chosen once at
//! the set-up (`setup.rs`), and never asks which it is.
//!
//! Each keeps its own solver state, a [`Kinematics`] in its own coordinates (the solver's
//! DOF order, the model's, or the reduced coordinates η), and forms the public, model-order
//! quantities from it on demand; the state's scalars ([`Scalars`]) are the simulation's.

use super::constant::Constant;
use super::drive::Drive;
use super::state::{Inputs, Kinematics, Scalars, SimState};
use super::{StepContext, StepError, System};
use crate::error::AnalysisError;
use crate::gear::mesh::GearMesh;
use crate::solver::modal_reduction::ReductionBasis;

/// A path that advances the state: its solver state, its step, and the physical state
/// formed from it.
pub(super) trait Integrator: std::fmt::Debug + Send {
    /// The path's name (`"full"`, `"reduced"`, `"dense"`): a checkpoint fits only its own.
    fn name(&self) -> &'static str;

    /// A copy behind a new box.
    fn boxed_clone(&self) -> Box<dyn Integrator>;

    /// The solver state, in the path's own coordinates.
    fn kinematics(&self) -> &Kinematics;
    fn kinematics_mut(&mut self) -> &mut Kinematics;

    /// One step of `ctx` from the solver state into the path's work, checked for
    /// divergence; the speed Ω_c [rad/s] of the factorization used, which the state keeps.
    /// On error nothing of the state changed.
    fn advance(&mut self, ctx: &StepContext<'_>) -> Result<f64, StepError>;

    /// Takes the step [`Integrator::advance`] computed as the solver state.
    fn commit(&mut self);

    /// Removes the rigid part (δ, δ̇, δ̈) = uᵀM0 (q, q̇, q̈) / J0 from the solver state
    /// (q −= u δ, …) and returns it \[rad, rad/s, rad/s²\]: the torque-driven frame takes it
    /// over (`drive.rs`).
    fn take_rigid(&mut self, drive: &Drive) -> [f64; 3];

    /// The model-order q, q̇, q̈ and the reduced coordinates η, η̇, η̈ (empty without a
    /// reduction) of the solver state.
    fn physical(&self, k: &Constant) -> ([Vec<f64>; 3], Vec<f64>);

    /// The model-order q alone.
    fn displacements(&self, k: &Constant) -> Vec<f64>;

    /// Model-order q, q̇, q̈ with only `dofs` filled (the rest 0), where that is cheaper than
    /// [`Integrator::physical`] (rows of T with a reduction); None where it is not.
    fn physical_at(&self, _k: &Constant, _dofs: &[usize]) -> Option<[Vec<f64>; 3]> {
        None
    }

    /// The mesh deflection δ_n = v·q \[m\] and its rate \[m/s\] of the solver state.
    fn mesh_deflection(&self, mesh: &GearMesh, k: &Constant) -> (f64, f64);

    /// The solver state from a public one (sizes checked by the caller to be finite):
    /// model-order q, q̇, q̈ of n entries each, or with a reduction its 3r reduced
    /// coordinates taken as they are (exact round trip), else projected from q, q̇, q̈.
    /// `false` if the state does not fit; nothing changes then.
    fn restore(&mut self, k: &Constant, state: &SimState) -> bool;

    /// The static (or quasi-static, torque-driven) state under `inputs` with the mean mesh,
    /// model order: what the start's validity is judged on, and with `place` the start's
    /// displacements.
    fn start(
        &mut self,
        sys: &System,
        inputs: &Inputs,
        place: bool,
    ) -> Result<Vec<f64>, AnalysisError>;

    /// The consistent acceleration M q̈ = F − C q̇ − K q of the solver state at `scalars`,
    /// set as its q̈ (η̈ with a reduction).
    fn start_acceleration(&mut self, sys: &System, scalars: &Scalars) -> Result<(), AnalysisError>;

    /// Factorizations of the effective matrix so far (0 for the dense reference).
    fn factorizations(&self) -> u64 {
        0
    }

    /// The reduced system, with a modal reduction.
    fn reduced(&self) -> Option<ReducedSystem<'_>> {
        None
    }

    /// Copies the solver state into `into` (no allocation once it has the sizes).
    fn checkpoint(&self, into: &mut Kinematics) {
        into.copy_from(self.kinematics());
    }

    /// Returns to a solver state copied by [`Integrator::checkpoint`]; `false` if its sizes
    /// differ (nothing changes then).
    fn rollback(&mut self, from: &Kinematics) -> bool {
        let fits = self.kinematics().fits(from);
        if fits {
            self.kinematics_mut().copy_from(from);
        }
        fits
    }
}

impl Clone for Box<dyn Integrator> {
    fn clone(&self) -> Self {
        self.boxed_clone()
    }
}

/// The constant parts of a reduced system, for the analyses beside the step (damped modes).
pub(super) struct ReducedSystem<'a> {
    pub basis: &'a ReductionBasis,
    /// TᵀC0T and TᵀGT, r × r column-major.
    pub c0: &'a [f64],
    pub g: &'a [f64],
    /// The mesh's Tᵀv (None without a mesh).
    pub mesh: Option<&'a [f64]>,
}
