//! The quantities the FMU reports at the current state: the gear nodes' displacements and
//! velocities, the bearing forces, the mesh stiffness, tooth force and transmission error,
//! the torques and speeds of the drive and the load (docs/model.md#drive-modes). With a modal reduction only the DOFs these read are formed
//! from their rows of T (O(r) each), so reading outputs does not form q = T η.

use serde::{Deserialize, Serialize};

use super::Simulation;
use super::dense::col;
use crate::dof::{self, global_dof};
use crate::spec::{DriveMode, RotorSpec};
use crate::structure::bearing::bearing_force;
use crate::structure::drive_coupling;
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
    /// Torque the shaft delivers to the driven machine, positive in the sense of the
    /// shaft's rotation \[N·m\]: the load coupling's (dynamometer mode) or the load torque
    /// plus the load inertia's J_L·α_L (torque- and speed-driven modes).
    pub output_torque: f64,
    /// Driver rotation angle φ \[rad\] and speed Ω [rad/s] of the rotating frame.
    pub driver_angle: f64,
    pub speed: f64,
    /// Speed of the drive node and of the load node, nominal plus vibratory, each in the
    /// sense of its shaft's rotation [rad/s].
    pub drive_speed: f64,
    pub load_speed: f64,
    /// Torque delivered at the drive node \[N·m\]: the drive torque input (dynamometer and
    /// torque-driven modes) or the drive coupling's (speed-driven mode).
    pub drive_torque: f64,
}

impl Simulation {
    /// Outputs at the current state.
    pub fn outputs(&self) -> Outputs {
        let k = &self.sys.constant;
        match self.integrator.physical_at(k, &self.sys.output_dofs) {
            Some([q, qd, qdd]) => self.outputs_of(&q, &qd, &qdd),
            None => {
                let st = self.state();
                self.outputs_of(&st.q, &st.qd, &st.qdd)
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
        gear_nodes(&self.sys.model.spec)
    }

    /// Outputs from model-order q, q̇ and q̈ (only the output DOFs are read).
    fn outputs_of(&self, q: &[f64], qd: &[f64], qdd: &[f64]) -> Outputs {
        let st = &self.scalars;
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
                    m.tooth_force(q, qd, p, st.contact),
                    m.transmission_error(q),
                )
            }
            None => (0.0, 0.0, 0.0),
        };
        let inputs = &st.inputs;
        let ratio = |node| spec.speed_ratio(spec.shaft_of_node(node).unwrap_or(0));
        // Absolute speed of a node in the sense of its shaft's rotation: sgn(r)(rΩ + θ̇x).
        let speed_of = |node| {
            let r: f64 = ratio(node);
            r.signum() * (r * inputs.speed + qd[global_dof(node, dof::THETA_X)])
        };
        let drive = &self.sys.drive;
        // In the sense of the coupled shaft's rotation: positive when it drives the load.
        let output_torque = spec.load_coupling.as_ref().map_or(0.0, |l| {
            let d = global_dof(l.node, dof::THETA_X);
            let r = ratio(l.node);
            match drive.mode {
                DriveMode::Dynamometer => r.signum() * coupling_torque(l, q[d], qd[d]),
                DriveMode::Torque | DriveMode::Speed => {
                    let alpha = r.signum() * (r * inputs.speed_rate + qdd[d]);
                    inputs.load_torque + spec.drive.load_inertia * alpha
                }
            }
        });
        let d = global_dof(spec.drive_node, dof::THETA_X);
        let drive_torque = match drive_coupling(spec) {
            // The coupling resists θx: it delivers −(k θx + c θ̇x) to the drive node.
            Some(c) => -ratio(spec.drive_node).signum() * coupling_torque(&c, q[d], qd[d]),
            None => inputs.torque,
        };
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
            speed: inputs.speed,
            drive_speed: speed_of(spec.drive_node),
            load_speed: spec
                .load_coupling
                .as_ref()
                .map_or(0.0, |l| speed_of(l.node)),
            drive_torque,
        }
    }
}

/// The gear nodes of `spec` (node 1 and the last node without a gear pair).
fn gear_nodes(spec: &RotorSpec) -> (usize, usize) {
    spec.gear_pair
        .as_ref()
        .map_or((1, spec.node_count()), |g| (g.gear1_node, g.gear2_node))
}

/// The model DOFs [`Simulation::outputs`] reads: both gear nodes, the bearings' y and z,
/// the drive's and the load node's θx (the mesh DOFs are those of the gear nodes); formed
/// once at the set-up.
pub(super) fn output_dofs(spec: &RotorSpec) -> Vec<usize> {
    let (n1, n2) = gear_nodes(spec);
    let mut dofs: Vec<usize> = (0..dof::NODE_DOF)
        .flat_map(|a| [global_dof(n1, a), global_dof(n2, a)])
        .collect();
    for b in &spec.bearings {
        dofs.extend([global_dof(b.node, dof::Y), global_dof(b.node, dof::Z)]);
    }
    dofs.push(global_dof(spec.drive_node, dof::THETA_X));
    if let Some(l) = &spec.load_coupling {
        dofs.push(global_dof(l.node, dof::THETA_X));
    }
    dofs
}
