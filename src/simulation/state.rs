//! The state of a simulation: the public, physical [`SimState`] (model order, what the FMU
//! saves and restores) and the parts the simulation keeps of it while it steps — the
//! scalars ([`Scalars`]: time, driver angle, inputs, the step's bookkeeping and the mesh's
//! contact) here, the vectors in each integrator's own coordinates ([`Kinematics`], owned
//! by the integrator, `integrator.rs`).

use serde::{Deserialize, Serialize};

use crate::gear::backlash::ContactState;

/// Inputs at the state's time, with their rates for ramping within a step
/// (docs/model.md#drive-modes).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Inputs {
    /// Drive torque at the drive node \[N·m\] (dynamometer and torque-driven modes).
    pub torque: f64,
    /// Speed Ω of the rotating frame, the driver's nominal speed \[rad/s\]: the speed input
    /// in the dynamometer and speed-driven modes; a state of the torque-driven mode (its
    /// start value is the initial speed, later values set are ignored).
    pub speed: f64,
    /// dT/dt \[N·m/s\].
    pub torque_rate: f64,
    /// dΩ/dt \[rad/s²\]: the frame's angular acceleration, whose inertial loads act on the
    /// whole train; a state of the torque-driven mode (the train's rigid acceleration at
    /// the last step, values set are ignored).
    pub speed_rate: f64,
    /// Resisting torque of the driven machine at the load node, positive against forward
    /// rotation \[N·m\] (torque- and speed-driven modes).
    #[serde(default)]
    pub load_torque: f64,
    /// Its rate \[N·m/s\].
    #[serde(default)]
    pub load_torque_rate: f64,
}

/// The complete dynamic state (serializable for FMU state save/restore).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SimState {
    /// Time \[s\].
    pub time: f64,
    /// Displacements q, velocities q̇, accelerations q̈ (n each).
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
    /// Driver rotation angle φ1 = ∫Ω dt \[rad\].
    pub driver_angle: f64,
    pub inputs: Inputs,
    /// Internal steps taken.
    pub steps: u64,
    /// Internal step size of the last `advance_to` \[s\] (reused when a master's rounding
    /// makes the next communication step differ from it by < 1e-9).
    pub last_step: f64,
    /// With a modal reduction: the reduced coordinates η, η̇, η̈ (r each; q = T η is
    /// derived from them); empty for the full model.
    #[serde(default)]
    pub modal: Vec<f64>,
    /// Speed Ω_c [rad/s] at which the fast path's effective matrix is factorized; it is
    /// kept while the speed stays within 2 % of it (the difference is iterated out), and
    /// is part of the state so that a restored state continues bit-identically.
    #[serde(default)]
    pub gyro_speed: f64,
    /// Largest |F_n| \[N\], the dynamic normal tooth force, over the internal steps of the
    /// last `advance_to` (over none: the current one); 0 without a gear pair.
    #[serde(default)]
    pub mesh_force_peak: f64,
    /// Which flanks are in contact (always the drive flanks without backlash).
    #[serde(default)]
    pub contact: ContactState,
    /// ∫ s dt over the internal steps of the last `advance_to` \[s\], s = +1 in drive-flank
    /// contact, 0 separated, −1 in back-flank contact, and the time they span \[s\]
    /// (`mesh.contact` = their ratio).
    #[serde(default)]
    pub flank_time: f64,
    #[serde(default)]
    pub flank_span: f64,
}

impl SimState {
    /// Copies `src` into `self`, reusing `self`'s vectors: no allocation once they have the
    /// sizes.
    pub fn copy_from(&mut self, src: &SimState) {
        // Exhaustive destructuring: a new field does not compile until it is copied.
        let SimState {
            time,
            q,
            qd,
            qdd,
            driver_angle,
            inputs,
            steps,
            last_step,
            modal,
            gyro_speed,
            mesh_force_peak,
            contact,
            flank_time,
            flank_span,
        } = src;
        self.mesh_force_peak = *mesh_force_peak;
        self.contact = *contact;
        self.flank_time = *flank_time;
        self.flank_span = *flank_span;
        self.time = *time;
        self.driver_angle = *driver_angle;
        self.inputs = *inputs;
        self.steps = *steps;
        self.last_step = *last_step;
        self.gyro_speed = *gyro_speed;
        for (d, s) in [
            (&mut self.q, q),
            (&mut self.qd, qd),
            (&mut self.qdd, qdd),
            (&mut self.modal, modal),
        ] {
            d.clone_from(s);
        }
    }
}

/// Everything of [`SimState`] but its vectors: what the simulation itself keeps of the state
/// (the vectors are the integrator's, in its own coordinates).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub(super) struct Scalars {
    /// Time \[s\].
    pub time: f64,
    /// Driver rotation angle φ1 = ∫Ω dt \[rad\].
    pub driver_angle: f64,
    pub inputs: Inputs,
    /// Internal steps taken.
    pub steps: u64,
    /// Internal step size of the last `advance_to` \[s\].
    pub last_step: f64,
    /// Speed Ω_c [rad/s] at which the fast path's effective matrix is factorized.
    pub gyro_speed: f64,
    /// Largest |F_n| \[N\] over the internal steps of the last `advance_to`.
    pub mesh_force_peak: f64,
    /// Which flanks are in contact.
    pub contact: ContactState,
    /// ∫ s dt over the internal steps of the last `advance_to` \[s\] and the time they span
    /// \[s\] ([`SimState::flank_time`]).
    pub flank_time: f64,
    pub flank_span: f64,
}

impl Scalars {
    /// The scalars of a public state.
    pub fn of(state: &SimState) -> Self {
        // Exhaustive destructuring: a new field does not compile until it is taken.
        let SimState {
            time,
            q: _,
            qd: _,
            qdd: _,
            driver_angle,
            inputs,
            steps,
            last_step,
            modal: _,
            gyro_speed,
            mesh_force_peak,
            contact,
            flank_time,
            flank_span,
        } = *state;
        Scalars {
            time,
            driver_angle,
            inputs,
            steps,
            last_step,
            gyro_speed,
            mesh_force_peak,
            contact,
            flank_time,
            flank_span,
        }
    }

    /// The public state of these scalars with the model-order q, q̇, q̈ and the reduced
    /// coordinates η, η̇, η̈ (empty without a reduction).
    pub fn with(self, [q, qd, qdd]: [Vec<f64>; 3], modal: Vec<f64>) -> SimState {
        let Scalars {
            time,
            driver_angle,
            inputs,
            steps,
            last_step,
            gyro_speed,
            mesh_force_peak,
            contact,
            flank_time,
            flank_span,
        } = self;
        SimState {
            time,
            q,
            qd,
            qdd,
            driver_angle,
            inputs,
            steps,
            last_step,
            modal,
            gyro_speed,
            mesh_force_peak,
            contact,
            flank_time,
            flank_span,
        }
    }
}

/// Displacements, velocities and accelerations in an integrator's own coordinates: the
/// solver's DOF order (full model), the model's (dense reference) or the reduced
/// coordinates η (modal reduction). Only the integrator that owns it reads it; a
/// [`Checkpoint`](super::Checkpoint) keeps a copy.
#[derive(Debug, Clone, Default, PartialEq)]
pub(super) struct Kinematics {
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qdd: Vec<f64>,
}

impl Kinematics {
    /// Zero vectors of `n` entries.
    pub fn zeros(n: usize) -> Self {
        Kinematics {
            q: vec![0.0; n],
            qd: vec![0.0; n],
            qdd: vec![0.0; n],
        }
    }

    /// Copies `src` into `self`, reusing `self`'s vectors: no allocation once they have the
    /// sizes.
    pub fn copy_from(&mut self, src: &Kinematics) {
        self.q.clone_from(&src.q);
        self.qd.clone_from(&src.qd);
        self.qdd.clone_from(&src.qdd);
    }

    /// Whether `other` has the sizes of `self`.
    pub fn fits(&self, other: &Kinematics) -> bool {
        self.q.len() == other.q.len()
            && self.qd.len() == other.qd.len()
            && self.qdd.len() == other.qdd.len()
    }

    /// The three vectors.
    pub fn parts(&self) -> [&[f64]; 3] {
        [&self.q, &self.qd, &self.qdd]
    }

    /// The three vectors, to change.
    pub fn parts_mut(&mut self) -> [&mut [f64]; 3] {
        [&mut self.q, &mut self.qd, &mut self.qdd]
    }
}
