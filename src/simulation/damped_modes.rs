//! The simulation's damped modes: its own damping (the Rayleigh band, bearings, stops and
//! mesh of the time step, full or reduced) handed to [`crate::analysis::damped_modes`].

use super::Simulation;
use crate::analysis::damped_modes::{Damping, damped_modes};
use crate::analysis::modal::SpeedMode;
use crate::error::AnalysisError;

impl Simulation {
    /// The damped modes at driver speed `speed` [rad/s] with the damping the time step uses
    /// ([`damped_modes`]): sorted by damped frequency, rigid and overdamped roots dropped. A
    /// full model beyond 780 DOF without `reduction` is refused (the dense analysis is
    /// O(n³)).
    pub fn damped_modes(&self, speed: f64) -> Result<Vec<SpeedMode>, AnalysisError> {
        let model = &self.sys.model;
        let k = &self.sys.constant;
        let damping = match self.integrator.reduced() {
            Some(red) => Damping::Reduced {
                basis: red.basis,
                c0: red.c0,
                g: red.g,
                mesh: red.mesh,
                perm: &k.perm,
                mass_diagonal: (0..model.dof_count()).map(|i| k.m0_dense[(i, i)]).collect(),
            },
            None => Damping::Full {
                mass: k.m0_dense.as_ref(),
                damping: k.c0_dense.as_ref(),
            },
        };
        damped_modes(model, damping, speed)
    }

    /// Damping ratios [-] of the modes at driver speed `speed` [rad/s], in the order of
    /// their damped frequencies (at the start speed, the order of
    /// [`Simulation::natural_frequencies`] for light damping); empty where
    /// [`Simulation::damped_modes`] refuses the model.
    pub fn damping_ratios(&self, speed: f64) -> Vec<f64> {
        self.damped_modes(speed)
            .map(|modes| modes.iter().map(|m| m.damping_ratio).collect())
            .unwrap_or_default()
    }
}
