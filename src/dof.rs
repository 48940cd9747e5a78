//! Degrees of freedom: the one home of their order (docs/model.md#coordinates-and-degrees-of-freedom).
//!
//! Every node has six DOF in the order (x axial, y, z lateral, θx torsion, θy, θz bending),
//! right-handed, shafts along +x. Nodes are 1-based and global (shaft 1, then shaft 2); the
//! global DOF of a node's local DOF is 6·(node − 1) + local.

/// Number of DOF per node.
pub const NODE_DOF: usize = 6;

/// Axial displacement \[m\].
pub const X: usize = 0;
/// Lateral displacement along y \[m\].
pub const Y: usize = 1;
/// Lateral displacement along z \[m\].
pub const Z: usize = 2;
/// Torsion θx \[rad\], the vibratory angle from the nominal rotation.
pub const THETA_X: usize = 3;
/// Rotation about y \[rad\] (dz/dx = −θy).
pub const THETA_Y: usize = 4;
/// Rotation about z \[rad\] (dy/dx = θz).
pub const THETA_Z: usize = 5;

/// The lateral DOFs of a node (bending planes x–y and x–z).
pub const LATERAL: [usize; 4] = [Y, Z, THETA_Y, THETA_Z];

/// Global DOF index of a 1-based node's local DOF.
pub fn global_dof(node: usize, local: usize) -> usize {
    NODE_DOF * (node - 1) + local
}

/// 1-based node of a global DOF.
pub fn node_of(dof: usize) -> usize {
    dof / NODE_DOF + 1
}

/// "DOF 27 (node 5, local 3)": a global DOF for messages.
pub fn describe(dof: usize) -> String {
    format!(
        "DOF {dof} (node {}, local {})",
        node_of(dof),
        dof % NODE_DOF
    )
}
