//! Static analysis (docs/model.md#static-analysis): the static solution under the drive
//! torque with the mean mesh, the simulation's start ([`RotorModel::static_displacement`]),
//! and from it the diagrams along both shafts, the support reactions and the tooth forces.
//!
//! Conventions (SI, model frame, `crate::dof` order x, y, z, θx, θy, θz):
//! * deflections y, z \[m\] and section rotations θy, θz \[rad\] at every node; the slopes are
//!   dy/dx = θz and dz/dx = −θy (up to the Timoshenko shear strain);
//! * internal forces from the element end forces f_e = K_e q_e (K_e the element's own
//!   matrix, `timoshenko.rs`): on the +x face of the cut, as [`Resultants`] of
//!   `strength/section.rs` (N, Vy, Vz \[N\], T, My, Mz \[N·m\]). At the element's first end
//!   (ξ = 0) the cut's +x face belongs to the element's left neighbour, so the resultants
//!   are −f_e\[0..6\]; at its second end (ξ = 1) they are +f_e\[6..12\]. With nodal loads only
//!   (no gravity) shear is constant and moment linear in each element, and these equal
//!   the strain recovery of `strength::shaft::section_resultants` (`tests/physics/statics.rs`);
//! * reactions: the generalized force \[N, N·m\] each support puts on the shaft at its node,
//!   −K_s q (q̇ = 0): bearings, axial stops, the load coupling (dynamometer mode) and the
//!   drive coupling (speed-driven mode);
//! * tooth forces: the generalized force of the mean mesh on each gear at its centre,
//!   −k̄_n δ_n v (δ_n = vᵀq, `gear/mesh.rs`): force \[N\] and moment about the centre \[N·m\].

use nalgebra::{SVector, Vector6};

use crate::dof::{NODE_DOF, global_dof};
use crate::error::AnalysisError;
use crate::strength::section::Resultants;
use crate::structure::bearing::{axial_stop_matrices, bearing_matrices};
use crate::structure::load_coupling::load_coupling_matrices;
use crate::structure::{RotorModel, drive_coupling, dynamometer_coupling};

/// A static external load at a node: (Fx, Fy, Fz) \[N\] and (Mx, My, Mz) \[N·m\], model frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodalForce {
    /// 1-based global node.
    pub node: usize,
    pub load: [f64; 6],
}

/// The static load case: the drive torque on θx of the drive node (as the simulation's
/// start) plus any nodal forces.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct StaticLoads {
    /// Drive torque T \[N·m\] about +x at `spec.drive_node`.
    pub torque: f64,
    pub nodal: Vec<NodalForce>,
}

/// The state of one node.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NodeState {
    /// 0-based shaft.
    pub shaft: usize,
    /// 1-based global node.
    pub node: usize,
    /// Axial position from the shaft's first node \[m\].
    pub x: f64,
    /// The node's six displacements \[m, rad\].
    pub q: [f64; 6],
}

impl NodeState {
    /// Slope dy/dx = θz \[rad\].
    pub fn slope_y(&self) -> f64 {
        self.q[5]
    }
    /// Slope dz/dx = −θy \[rad\].
    pub fn slope_z(&self) -> f64 {
        -self.q[4]
    }
}

/// The internal forces at one end of one element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementEnd {
    /// 0-based shaft and 0-based element along it.
    pub shaft: usize,
    pub element: usize,
    /// 1-based global node at this end.
    pub node: usize,
    /// Station ξ: 0 (first end) or 1 (second end).
    pub station: f64,
    /// Axial position from the shaft's first node \[m\].
    pub x: f64,
    /// Section resultants on the +x face \[N, N·m\].
    pub resultants: Resultants,
}

/// What a reaction comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Support {
    /// Index into `spec.bearings`.
    Bearing(usize),
    /// Index into `spec.axial_stops`.
    AxialStop(usize),
    LoadCoupling,
    DriveCoupling,
}

/// A support's generalized force on the shaft at its node \[N, N·m\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reaction {
    pub support: Support,
    pub node: usize,
    pub force: [f64; 6],
}

/// The mean mesh's generalized force on one gear, at its centre \[N, N·m\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToothForce {
    /// 1 or 2.
    pub gear: usize,
    pub node: usize,
    pub force: [f64; 6],
}

/// The static solution and what follows from it.
#[derive(Debug, Clone)]
pub struct StaticAnalysis {
    /// Displacements, model order \[m, rad\].
    pub q: Vec<f64>,
    pub nodes: Vec<NodeState>,
    /// Both ends of every element, shaft by shaft, along each shaft.
    pub ends: Vec<ElementEnd>,
    pub reactions: Vec<Reaction>,
    pub tooth_forces: Vec<ToothForce>,
    /// The applied loads as nodal forces (the drive torque included).
    pub applied: Vec<NodalForce>,
    /// Normal tooth force k̄_n δ_n \[N\] (positive when the flanks press; 0 without a mesh).
    pub mesh_force: f64,
}

fn six(v: &[f64]) -> [f64; 6] {
    std::array::from_fn(|i| v[i])
}

/// The static analysis of `model` under `loads`.
pub fn static_analysis(
    model: &RotorModel,
    loads: &StaticLoads,
) -> Result<StaticAnalysis, AnalysisError> {
    let spec = &model.spec;
    let n = model.dof_count();
    let mut applied = vec![NodalForce {
        node: spec.drive_node,
        load: [0.0, 0.0, 0.0, loads.torque, 0.0, 0.0],
    }];
    applied.extend(loads.nodal.iter().copied());
    let mut f = vec![0.0; n];
    for a in &applied {
        if a.node == 0 || a.node > spec.node_count() || a.load.iter().any(|v| !v.is_finite()) {
            return Err(AnalysisError::Invalid {
                field: "nodal force",
                value: a.node as f64,
                reason: "needs a node of the model and finite components",
            });
        }
        for (i, v) in a.load.iter().enumerate() {
            f[global_dof(a.node, i)] += v;
        }
    }
    let q = model.static_displacement(&f)?;
    let node_q = |node: usize| six(&q[global_dof(node, 0)..]);

    let mut nodes = Vec::with_capacity(spec.node_count());
    let mut ends = Vec::with_capacity(2 * model.elements.len());
    for s in 0..spec.shafts.len() {
        let first = *spec.shaft_nodes(s).start();
        let mut x = 0.0;
        nodes.push(NodeState {
            shaft: s,
            node: first,
            x,
            q: node_q(first),
        });
        for (e, placed) in model.elements.iter().filter(|p| p.shaft == s).enumerate() {
            let el = &placed.element;
            let at = global_dof(placed.node, 0);
            let qe = SVector::<f64, 12>::from_column_slice(&q[at..at + 2 * NODE_DOF]);
            let fe = el.stiffness() * qe;
            let face = |sign: f64, o: usize| Resultants {
                n: sign * fe[o],
                vy: sign * fe[o + 1],
                vz: sign * fe[o + 2],
                t: sign * fe[o + 3],
                my: sign * fe[o + 4],
                mz: sign * fe[o + 5],
            };
            ends.push(ElementEnd {
                shaft: s,
                element: e,
                node: placed.node,
                station: 0.0,
                x,
                resultants: face(-1.0, 0),
            });
            x += el.length;
            ends.push(ElementEnd {
                shaft: s,
                element: e,
                node: placed.node + 1,
                station: 1.0,
                x,
                resultants: face(1.0, NODE_DOF),
            });
            nodes.push(NodeState {
                shaft: s,
                node: placed.node + 1,
                x,
                q: node_q(placed.node + 1),
            });
        }
    }

    let on_shaft = |node: usize, k: &nalgebra::Matrix6<f64>| -> [f64; 6] {
        let r = -(k * Vector6::from_column_slice(&node_q(node)));
        six(r.as_slice())
    };
    let mut reactions = Vec::new();
    for (i, b) in spec.bearings.iter().enumerate() {
        reactions.push(Reaction {
            support: Support::Bearing(i),
            node: b.node,
            force: on_shaft(b.node, &bearing_matrices(b).0),
        });
    }
    for (i, a) in spec.axial_stops.iter().enumerate() {
        reactions.push(Reaction {
            support: Support::AxialStop(i),
            node: a.node,
            force: on_shaft(a.node, &axial_stop_matrices(a).0),
        });
    }
    for (support, coupling) in [
        (Support::LoadCoupling, dynamometer_coupling(spec)),
        (Support::DriveCoupling, drive_coupling(spec)),
    ] {
        if let Some(c) = coupling {
            reactions.push(Reaction {
                support,
                node: c.node,
                force: on_shaft(c.node, &load_coupling_matrices(&c).0),
            });
        }
    }

    let (mut tooth_forces, mut mesh_force) = (Vec::new(), 0.0);
    if let (Some(mesh), Some(gp)) = (&model.mesh, &spec.gear_pair) {
        mesh_force = mesh.mean_normal_stiffness() * mesh.deflection(&q);
        for (gear, node, o) in [(1, gp.gear1_node, 0), (2, gp.gear2_node, NODE_DOF)] {
            tooth_forces.push(ToothForce {
                gear,
                node,
                force: std::array::from_fn(|i| -mesh_force * mesh.v[o + i]),
            });
        }
    }
    Ok(StaticAnalysis {
        q,
        nodes,
        ends,
        reactions,
        tooth_forces,
        applied,
        mesh_force,
    })
}

impl StaticAnalysis {
    /// The end with the largest bending moment |M| = √(My² + Mz²) \[N·m\].
    pub fn largest_bending_moment(&self) -> Option<&ElementEnd> {
        let m = |e: &&ElementEnd| e.resultants.my.hypot(e.resultants.mz);
        self.ends.iter().max_by(|a, b| m(a).total_cmp(&m(b)))
    }
}
