//! The quantities the FMU reports at the current state: the gear nodes' displacements and
//! velocities, the bearing forces, the mesh stiffness, tooth force and transmission error,
//! the load coupling's torque. With a modal reduction only the DOFs these read are formed
//! from their rows of T (O(r) each), so reading outputs does not form q = T η.

use serde::{Deserialize, Serialize};

use super::dense::col;
use super::{Path, Simulation};
use crate::dof::{self, global_dof};
use crate::structure::bearing::bearing_force;
use crate::structure::load_coupling::coupling_torque;

/// Outputs at the current state.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Outputs {
    pub time: f64,
    /// Displacements (x, y, z, θx, θy, θz) of the gear nodes [m, rad].
    pub gear1: [f64; 6],
    pub gear2: [f64; 6],
    /// Their velocities [m/s, rad/s].
    pub gear1_velocity: [f64; 6],
    pub gear2_velocity: [f64; 6],
    /// Force each bearing carries (K_b q + C_b q̇) on (y, z) \[N\], in spec order.
    pub bearing_forces: Vec<[f64; 2]>,
    /// Mesh stiffness k_t(t), transverse plane [N/m].
    pub mesh_stiffness: f64,
    /// Dynamic normal tooth force k_n δ_n + c_n δ̇_n \[N\].
    pub mesh_force: f64,
    /// Dynamic transmission error δ_t \[m\].
    pub dte: f64,
    /// Torque through the load coupling, positive in the sense of the shaft's rotation [N·m].
    pub output_torque: f64,
    /// Driver rotation angle \[rad\] and speed [rad/s].
    pub driver_angle: f64,
    pub speed: f64,
}

impl Simulation {
    /// Outputs at the current state.
    pub fn outputs(&self) -> Outputs {
        match &self.path {
            Path::Full(_) => {
                let st = self.state();
                self.outputs_of(&st.q, &st.qd)
            }
            Path::Reduced(red) => {
                let iperm = &self.sys.constant.iperm;
                let (q, qd) = red.physical_at(&self.state, iperm, &self.output_dofs());
                self.outputs_of(&q, &qd)
            }
        }
    }

    /// Total energy ½q̇ᵀM0q̇ + ½qᵀ(K + k̄_n v vᵀ)q of the constant structure \[J\].
    pub fn structural_energy(&self) -> f64 {
        let st = self.state();
        let model = &self.sys.model;
        let (q, qd) = (col(&st.q), col(&st.qd));
        let k = &model.stiffness + model.mean_mesh_stiffness();
        let m0 = &self.sys.constant.m0_dense;
        let e = (qd.transpose() * m0 * &qd)[(0, 0)] + (q.transpose() * &k * &q)[(0, 0)];
        0.5 * e
    }

    /// The gear nodes (node 1 and the last node without a gear pair).
    fn gear_nodes(&self) -> (usize, usize) {
        let spec = &self.sys.model.spec;
        spec.gear_pair
            .as_ref()
            .map_or((1, spec.node_count()), |g| (g.gear1_node, g.gear2_node))
    }

    /// The model DOFs [`Self::outputs`] reads: both gear nodes, the bearings' y and z, the
    /// load coupling's θx (the mesh DOFs are those of the gear nodes).
    fn output_dofs(&self) -> Vec<usize> {
        let spec = &self.sys.model.spec;
        let (n1, n2) = self.gear_nodes();
        let mut dofs: Vec<usize> = (0..dof::NODE_DOF)
            .flat_map(|a| [global_dof(n1, a), global_dof(n2, a)])
            .collect();
        for b in &spec.bearings {
            dofs.extend([global_dof(b.node, dof::Y), global_dof(b.node, dof::Z)]);
        }
        if let Some(l) = &spec.load_coupling {
            dofs.push(global_dof(l.node, dof::THETA_X));
        }
        dofs
    }

    /// Outputs from model-order q and q̇ (only the output DOFs are read).
    fn outputs_of(&self, q: &[f64], qd: &[f64]) -> Outputs {
        let st = &self.state;
        let node6 = |v: &[f64], node: usize| -> [f64; 6] {
            std::array::from_fn(|a| v[global_dof(node, a)])
        };
        let model = &self.sys.model;
        let spec = &model.spec;
        let (n1, n2) = self.gear_nodes();
        let bearing_forces = spec
            .bearings
            .iter()
            .map(|b| {
                let (y, z) = (global_dof(b.node, dof::Y), global_dof(b.node, dof::Z));
                bearing_force(b, (q[y], q[z]), (qd[y], qd[z]))
            })
            .collect();
        let (mesh_stiffness, mesh_force, dte) = match &model.mesh {
            Some(m) => {
                let p = m.mesh_phase(st.driver_angle);
                (
                    m.stiffness.stiffness(p),
                    m.tooth_force(q, qd, p),
                    m.transmission_error(q),
                )
            }
            None => (0.0, 0.0, 0.0),
        };
        // In the sense of the coupled shaft's rotation: positive when it drives the load.
        let output_torque = spec.load_coupling.as_ref().map_or(0.0, |l| {
            let d = global_dof(l.node, dof::THETA_X);
            let spin = spec.speed_ratio(spec.shaft_of_node(l.node).unwrap_or(0));
            spin.signum() * coupling_torque(l, q[d], qd[d])
        });
        Outputs {
            time: st.time,
            gear1: node6(q, n1),
            gear2: node6(q, n2),
            gear1_velocity: node6(qd, n1),
            gear2_velocity: node6(qd, n2),
            bearing_forces,
            mesh_stiffness,
            mesh_force,
            dte,
            output_torque,
            driver_angle: st.driver_angle,
            speed: st.inputs.speed,
        }
    }
}
