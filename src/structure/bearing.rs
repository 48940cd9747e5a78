//! Linear supports at a node, 6×6 in the node order (x, y, z, θx, θy, θz): the bearing of
//! the paper's Section 2.3 (full 2×2 lateral k and c, eq. 31) with optional axial and
//! torsional terms, and the axial stop of MODEL.md. Force on the shaft F = −K q − C q̇.

use nalgebra::Matrix6;

use crate::spec::{AxialStopSpec, BearingSpec};

/// Stiffness [N/m, N·m/rad] and damping [N·s/m, N·m·s/rad] of a bearing.
pub fn bearing_matrices(b: &BearingSpec) -> (Matrix6<f64>, Matrix6<f64>) {
    let mut k = Matrix6::zeros();
    let mut c = Matrix6::zeros();
    k[(0, 0)] = b.kxx;
    k[(1, 1)] = b.kyy;
    k[(1, 2)] = b.kyz;
    k[(2, 1)] = b.kzy;
    k[(2, 2)] = b.kzz;
    k[(3, 3)] = b.ktt;
    c[(0, 0)] = b.cxx;
    c[(1, 1)] = b.cyy;
    c[(1, 2)] = b.cyz;
    c[(2, 1)] = b.czy;
    c[(2, 2)] = b.czz;
    c[(3, 3)] = b.ctt;
    (k, c)
}

/// Stiffness and damping of an axial stop (axial DOF only).
pub fn axial_stop_matrices(a: &AxialStopSpec) -> (Matrix6<f64>, Matrix6<f64>) {
    let mut k = Matrix6::zeros();
    let mut c = Matrix6::zeros();
    k[(0, 0)] = a.stiffness;
    c[(0, 0)] = a.damping;
    (k, c)
}
