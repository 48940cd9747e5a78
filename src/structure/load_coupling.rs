//! Torsional load coupling (docs/model.md#torsional-load-coupling): a spring–damper between a shaft node and a load
//! whose far end turns at the shaft's nominal speed. In the vibratory coordinates (θx
//! measured from the nominal rotation) it is a torsional spring–damper to ground.

use nalgebra::Matrix6;

use crate::spec::LoadCouplingSpec;

/// Stiffness [N·m/rad] and damping [N·m·s/rad] on θx of the coupled node.
pub fn load_coupling_matrices(l: &LoadCouplingSpec) -> (Matrix6<f64>, Matrix6<f64>) {
    let mut k = Matrix6::zeros();
    let mut c = Matrix6::zeros();
    k[(3, 3)] = l.stiffness;
    c[(3, 3)] = l.damping;
    (k, c)
}

/// Torque carried by the coupling [N·m] for the node's vibratory angle θx \[rad\] and rate
/// θ̇x [rad/s]: T = k θx + c θ̇x (positive when it resists positive θx).
pub fn coupling_torque(l: &LoadCouplingSpec, theta_x: f64, theta_x_rate: f64) -> f64 {
    l.stiffness * theta_x + l.damping * theta_x_rate
}
