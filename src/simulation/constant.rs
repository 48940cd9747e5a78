//! The constant structure of the step, in the solver's DOF order: M0 (with the constant
//! eccentric masses), C0 (Rayleigh + discrete dampers), G and K0 as block bands. Per shaft
//! the order is the lateral DOFs (y, z, θy, θz) node by node, then the axial DOFs, then
//! the torsional ones (docs/model.md#solver-dof-order): nothing constant couples these
//! chains, so each is a narrow band (half-widths 7, 1, 1) factored apart
//! (`solver/banded/`); the mesh, the only coupling of the shafts, is a time-varying term
//! (`varying.rs`). The state of the full model is kept in this order.

use faer::Mat;

use crate::dof::{self, global_dof};
use crate::solver::banded::{BlockBand, BlockLayout};
use crate::spec::RotorSpec;

/// The constant matrices in solver order and the solver indices the step needs.
#[derive(Debug, Clone)]
pub(super) struct Constant {
    /// Solver order: `perm[k]` is the model DOF at solver index k; `iperm` the inverse.
    pub perm: Vec<usize>,
    pub iperm: Vec<usize>,
    pub layout: BlockLayout,
    pub m0: BlockBand,
    pub c0: BlockBand,
    pub g: BlockBand,
    pub k0: BlockBand,
    /// Dense M0 and C0 (model order) for the reference path and diagnostics.
    pub m0_dense: Mat<f64>,
    pub c0_dense: Mat<f64>,
    /// Solver indices of the mesh DOFs and of each unbalance's (x, y, z, θx).
    pub mesh_idx: [usize; 12],
    pub ecc_idx: Vec<[usize; 4]>,
    /// Model DOF of the drive torque (θx of the drive node).
    pub drive_dof: usize,
}

impl Constant {
    /// A solver-order vector in model order.
    pub fn to_model(&self, v: &[f64]) -> Vec<f64> {
        let mut out = vec![0.0; v.len()];
        for (&m, &x) in self.perm.iter().zip(v) {
            out[m] = x;
        }
        out
    }
}

/// The solver's DOF order and block sizes: per shaft, the lateral DOFs (y, z, θy, θz) node
/// by node, then the axial DOFs, then the torsional ones.
pub(super) fn solver_order(spec: &RotorSpec) -> (Vec<usize>, Vec<usize>) {
    let mut perm = Vec::new();
    let mut sizes = Vec::new();
    for s in 0..spec.shafts.len() {
        let nodes: Vec<usize> = spec.shaft_nodes(s).collect();
        for group in [&dof::LATERAL[..], &[dof::X], &[dof::THETA_X]] {
            for &node in &nodes {
                perm.extend(group.iter().map(|&d| global_dof(node, d)));
            }
            sizes.push(group.len() * nodes.len());
        }
    }
    (perm, sizes)
}

/// v in solver order from v in model order: out[k] = v[perm[k]].
pub(super) fn permute(v: &[f64], perm: &[usize]) -> Vec<f64> {
    perm.iter().map(|&m| v[m]).collect()
}
