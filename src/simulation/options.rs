//! The simulation's options: the linear solver, the start, the internal step, damping,
//! the unbalance model and the modal reduction (the FMU's parameters besides the rotor
//! specification).

use serde::{Deserialize, Serialize};

use crate::gear::eccentric_mass::UnbalanceModel;
use crate::solver::newmark::NewmarkParams;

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
    /// Largest internal step \[s\]; 0 = automatic: 1/20 of the mesh period at the start speed
    /// (at least 1,000 rpm).
    pub dt: f64,
    pub newmark: NewmarkParams,
    /// Rayleigh damping ratio λ [-].
    pub damping_ratio: f64,
    /// Rayleigh band f_i, f_j \[Hz\]; 0 = automatic (first natural frequency of the coupled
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
    /// the constant structure plus static attachment vectors at the gear, unbalance, drive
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
