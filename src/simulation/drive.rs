//! The drive and the load in the time step (docs/model.md#drive-modes): which torques act
//! where in each mode, the inertial load of the rotating frame's acceleration, and the
//! floating frame of the torque-driven mode.
//!
//! The state is measured from a frame that turns with the nominal rotation: θx of shaft s
//! is the vibratory angle from r_s φ, φ the frame angle (the driver's nominal angle),
//! Ω = φ̇. An accelerating frame (dynamometer and speed-driven modes, Ω̇ = the speed input's
//! rate) loads every torsional DOF with −Ω̇ M u, u the rigid rotation (θx = r_s on every
//! node of shaft s); the eccentric masses carry the same term for their own inertia
//! (−m e Θ̈ tangential, −m e² Θ̈). In the torque-driven mode the train is free: the frame
//! turns at a constant acceleration within each step and then takes over the rigid part of
//! the state (δ = uᵀM0 q / J0, δ̇ and δ̈ likewise: φ += δ, Ω += δ̇, Ω̇ += δ̈, q −= u δ,
//! q̇ −= u δ̇, q̈ −= u δ̈), an exact change of variables that keeps the vibratory angles
//! small, lets the gyroscopic terms, the mesh phase and the eccentric masses follow the
//! actual speed, and leaves the Rayleigh term αM no rigid velocity to damp.

use faer::Mat;

use super::state::Inputs;
use crate::dof::{self, global_dof};
use crate::spec::{DriveMode, RotorSpec};

/// A sparse vector: (index, value) pairs.
pub(super) type Sparse = Vec<(usize, f64)>;

/// Where the drive's loads act, in one DOF order (the solver's or the model's).
#[derive(Debug, Clone)]
pub(super) struct Loads {
    /// θx of the drive node.
    pub drive: usize,
    /// θx of the load node (the load coupling's node), if any.
    pub load: Option<usize>,
    /// M_s u: the structural mass times the rigid rotation (what the frame's acceleration
    /// loads; the eccentric masses are left out, their own terms carry their inertia).
    pub ms_u: Sparse,
    /// The rigid rotation u (θx = r_s on every node of shaft s) and M0 u, M0 with the
    /// constant eccentric masses.
    pub rigid: Sparse,
    pub m0_u: Sparse,
}

/// The drive of a simulation.
#[derive(Debug, Clone)]
pub(super) struct Drive {
    pub mode: DriveMode,
    /// The loads in solver order and in model order.
    pub solver: Loads,
    pub model: Loads,
    /// Torque about +x at the load node per unit load torque: −sgn(r) of its shaft, so that
    /// a positive load torque opposes forward rotation.
    pub load_sign: f64,
    /// Speed ratios r of the drive node's and the load node's shafts (u at their θx).
    pub drive_ratio: f64,
    pub load_ratio: f64,
    /// J0 = uᵀ M0 u, the train's inertia referred to the driver \[kg·m²\].
    pub inertia: f64,
}

impl Drive {
    /// The drive of `spec` with the structural mass `ms` and the constant mass `m0` (model
    /// order) and the solver order's inverse permutation `iperm`.
    pub fn new(spec: &RotorSpec, ms: &Mat<f64>, m0: &Mat<f64>, iperm: &[usize]) -> Self {
        let torsion = |node: usize| global_dof(node, dof::THETA_X);
        let rigid_model: Sparse = (0..spec.shafts.len())
            .flat_map(|s| {
                let r = spec.speed_ratio(s);
                spec.shaft_nodes(s).map(move |node| (torsion(node), r))
            })
            .collect();
        let times = |m: &Mat<f64>| -> Sparse {
            (0..m.nrows())
                .map(|i| (i, rigid_model.iter().map(|&(j, r)| m[(i, j)] * r).sum()))
                .filter(|&(_, w): &(usize, f64)| w != 0.0)
                .collect()
        };
        let (ms_u, m0_u) = (times(ms), times(m0));
        let inertia = m0_u
            .iter()
            .map(|&(i, w)| {
                w * rigid_model
                    .iter()
                    .find(|&&(j, _)| j == i)
                    .map_or(0.0, |p| p.1)
            })
            .sum();
        let load_node = spec.load_coupling.as_ref().map(|l| l.node);
        let model = Loads {
            drive: torsion(spec.drive_node),
            load: load_node.map(torsion),
            ms_u,
            rigid: rigid_model,
            m0_u,
        };
        let to_solver = |v: &Sparse| -> Sparse { v.iter().map(|&(i, x)| (iperm[i], x)).collect() };
        let solver = Loads {
            drive: iperm[model.drive],
            load: model.load.map(|i| iperm[i]),
            ms_u: to_solver(&model.ms_u),
            rigid: to_solver(&model.rigid),
            m0_u: to_solver(&model.m0_u),
        };
        let ratio = |node| spec.speed_ratio(spec.shaft_of_node(node).unwrap_or(0));
        let load_ratio = load_node.map_or(0.0, ratio);
        Drive {
            mode: spec.drive.mode,
            solver,
            model,
            load_sign: -load_ratio.signum(),
            drive_ratio: ratio(spec.drive_node),
            load_ratio,
            inertia,
        }
    }

    /// The torque at the drive node (dynamometer and torque-driven modes; the speed source
    /// of the speed-driven mode acts through the drive coupling instead) \[N·m\].
    pub fn drive_torque(&self, inputs: &Inputs) -> f64 {
        match self.mode {
            DriveMode::Dynamometer | DriveMode::Torque => inputs.torque,
            DriveMode::Speed => 0.0,
        }
    }

    /// The torque about +x at the load node (torque- and speed-driven modes) \[N·m\].
    pub fn load_torque(&self, inputs: &Inputs) -> f64 {
        match self.mode {
            DriveMode::Dynamometer => 0.0,
            DriveMode::Torque | DriveMode::Speed => self.load_sign * inputs.load_torque,
        }
    }

    /// Adds the external loads at `inputs` to `f` in the order of `at`: the drive and load
    /// torques and the frame's inertial load −Ω̇ M_s u.
    pub fn add_loads(&self, at: &Loads, inputs: &Inputs, f: &mut [f64]) {
        f[at.drive] += self.drive_torque(inputs);
        if let Some(l) = at.load {
            let t = self.load_torque(inputs);
            if t != 0.0 {
                f[l] += t;
            }
        }
        if inputs.speed_rate != 0.0 {
            for &(i, w) in &at.ms_u {
                f[i] -= inputs.speed_rate * w;
            }
        }
    }

    /// uᵀF of the external torques: the generalized force on the rigid rotation \[N·m\]
    /// (the frame's inertial load aside).
    pub fn rigid_load(&self, inputs: &Inputs) -> f64 {
        self.drive_ratio * self.drive_torque(inputs) + self.load_ratio * self.load_torque(inputs)
    }

    /// The rigid part (δ, δ̇, δ̈) of a state [q, q̇, q̈] in the order of `at`: uᵀM0 q / J0, …
    pub fn rigid_part(&self, at: &Loads, state: [&[f64]; 3]) -> [f64; 3] {
        state.map(|v| at.m0_u.iter().map(|&(i, w)| w * v[i]).sum::<f64>() / self.inertia)
    }

    /// Removes the rigid part (δ, δ̇, δ̈) from a state [q, q̇, q̈] in the order of `at`.
    pub fn remove_rigid(&self, at: &Loads, rigid: [f64; 3], state: [&mut [f64]; 3]) {
        for (v, d) in state.into_iter().zip(rigid) {
            for &(i, r) in &at.rigid {
                v[i] -= r * d;
            }
        }
    }
}
