//! Linear supports at a node, 6×6 in the node order (x, y, z, θx, θy, θz): the bearing of
//! the paper's Section 2.3 (full 2×2 lateral k and c, eq. 31) with optional axial and
//! torsional terms, and the axial stop (docs/model.md#bearings-and-axial-stops). Force on the shaft F = −K q − C q̇.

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

/// Force the bearing carries on (y, z) \[N\]: the (y, z) rows of K q + C q̇ of
/// [`bearing_matrices`] for the node's displacements `(y, z)` \[m\] and velocities
/// `(vy, vz)` [m/s] (the force on the shaft is its negative).
pub fn bearing_force(b: &BearingSpec, (y, z): (f64, f64), (vy, vz): (f64, f64)) -> [f64; 2] {
    [
        b.kyy * y + b.kyz * z + b.cyy * vy + b.cyz * vz,
        b.kzy * y + b.kzz * z + b.czy * vy + b.czz * vz,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector6;

    #[test]
    fn bearing_force_is_the_lateral_rows_of_the_matrices() {
        let b = BearingSpec {
            node: 1,
            kyy: 2.0e8,
            kyz: -3.0e7,
            kzy: 5.0e7,
            kzz: 4.0e8,
            cyy: 1.0e3,
            cyz: 2.0e2,
            czy: -3.0e2,
            czz: 4.0e3,
            kxx: 9.0e9,
            ktt: 7.0e5,
            ..BearingSpec::default()
        };
        let q = Vector6::new(1e-3, 2e-5, -3e-5, 0.1, 4e-4, -5e-4);
        let v = Vector6::new(0.5, -0.02, 0.03, 3.0, 0.7, 0.9);
        let (k, c) = bearing_matrices(&b);
        let f = k * q + c * v;
        let got = bearing_force(&b, (q[1], q[2]), (v[1], v[2]));
        for i in 0..2 {
            assert!(
                (got[i] - f[i + 1]).abs() <= 1e-12 * f[i + 1].abs(),
                "{got:?} {f}"
            );
        }
    }
}
