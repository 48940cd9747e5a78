//! Time simulation of the geared rotor: Newmark-β on
//!   (M + M_u(t)) q̈ + (C + ΩG + c_m v vᵀ + C_u(t)) q̇ + (K + k(t) v vᵀ + K_u(t)) q = F(t) + F_u(t)
//! (paper eq. 32 with the mesh coupling of Section 3 and the eccentric element of 2.2;
//! docs/model.md#time-integration).
//!
//! The solver's central split, a file each:
//! - `constant.rs`: the constant structure M0, C0 + ΩG, K0 in the solver's DOF order,
//!   narrow bands factored once per (Δt, Ω_c) and kept in `cache.rs`;
//! - `varying.rs`: the terms that turn with the gears (mesh k(t)·v vᵀ, the eccentric
//!   blocks) on a fixed basis B, a rank ≤ 7 Woodbury update each step;
//! - `fast.rs`: the full model's step; `reduced.rs`: the same step on q = T η
//!   ([`crate::solver::modal_reduction`]), whose cost does not depend on n; both driven by
//!   `driver.rs` (a speed within 2 % of the factorization's Ω_c keeps it, the gyroscopic
//!   difference iterated out);
//! - `dense.rs`: the reference, re-forming and LU-factoring the whole system every step
//!   (the paper's algorithm), sharing no solver code with the fast paths: their oracle;
//! - `options.rs`: the options; `flank_crossings.rs`: a step split where the teeth change
//!   flanks (backlash);
//! - `setup.rs`: assembly, natural frequencies, Rayleigh band, automatic Δt, the start;
//!   `step_size.rs`: the automatic step levels that follow the speed;
//!   `validity.rs`: the start's checks against the model's assumptions;
//!   `drive.rs`: the drive modes' loads and the torque-driven frame;
//!   `outputs.rs`: the quantities the FMU reports.

use std::cell::OnceCell;

use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::error::{AnalysisError, SpecError};
use crate::gear::backlash::ContactState;
use crate::gear::mesh::GearMesh;
use crate::solver::banded::BlockLayout;
use crate::solver::modal_reduction::ReductionBasis;
use crate::solver::newmark::{NewmarkConstants, Predictor};
use crate::spec::DriveMode;
use crate::structure::RotorModel;
use crate::structure::rayleigh::Rayleigh;

mod cache;
mod constant;
mod damped_modes;
mod dense;
mod drive;
mod driver;
mod fast;
mod flank_crossings;
mod options;
mod outputs;
mod reduced;
mod setup;
mod step_size;
mod validity;
mod varying;

use constant::{Constant, permute};
use drive::Drive;
use fast::FullPath;
use flank_crossings::ContactWork;
pub use options::{InitialCondition, SimulationOptions, SolverKind};
pub use outputs::Outputs;
use reduced::ReducedPath;
pub use validity::{SMALL_ANGLE, Validity};
use varying::Unbalance;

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

/// The solver's own state (solver order, or the reduced coordinates alone) kept for a
/// rollback: [`Simulation::checkpoint`] copies it in O(n) or O(r), with nothing formed and,
/// once sized, nothing allocated; [`Simulation::rollback`] puts it back.
#[derive(Debug, Clone, Default)]
pub struct Checkpoint {
    state: SimState,
    /// DOF of the model it came from.
    dof: usize,
}

/// A failed step: the state before it is kept.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StepError {
    #[error("diverged at t = {time} s (step {step}): {reason}")]
    Diverged {
        time: f64,
        step: u64,
        reason: String,
    },
    #[error("singular effective matrix at t = {time} s")]
    Singular { time: f64 },
    #[error("invalid step: {0}")]
    InvalidStep(String),
}

/// A failure to set the simulation up.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SetupError {
    #[error(transparent)]
    Spec(#[from] SpecError),
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    #[error("{field} = {value}: {reason}")]
    Invalid {
        field: &'static str,
        value: f64,
        reason: &'static str,
    },
}

/// The geared-rotor simulation.
#[derive(Debug, Clone)]
pub struct Simulation {
    sys: System,
    /// `solver.dt`, or the automatic Δt0 of the start speed: the largest internal step.
    dt: f64,
    rayleigh: Rayleigh,
    /// Natural frequencies of the coupled system at the start speed (mean mesh) \[Hz\].
    natural_frequencies: Vec<f64>,
    path: Path,
    /// The state: solver order (full model) or reduced coordinates.
    state: SimState,
    /// The physical state in model order, derived on demand.
    physical: OnceCell<SimState>,
    /// The static state's checks against the model's assumptions.
    validity: Validity,
    /// Warnings not yet taken, and whether the explicit-step warning was given.
    warnings: Vec<String>,
    dt_warned: bool,
    /// The checkpoints of a step split at flank crossings (reused, not state).
    contact_work: ContactWork,
}

/// What stays fixed while the state advances.
#[derive(Debug, Clone)]
struct System {
    model: RotorModel,
    options: SimulationOptions,
    constant: Constant,
    unbalances: Vec<Unbalance>,
    drive: Drive,
}

/// The solver that advances the state.
#[derive(Debug, Clone)]
enum Path {
    Full(Box<FullPath>),
    Reduced(Box<ReducedPath>),
}

/// One internal step from the state at t_n: Newmark constants (increment form, dense
/// reference) and predictor (acceleration form, fast paths), and the driver angle, inputs,
/// time and number at t_{n+1}.
struct Step {
    nc: NewmarkConstants,
    predictor: Predictor,
    angle: f64,
    next: Inputs,
    time: f64,
    number: u64,
}

/// What a solver reads to take a step.
struct StepContext<'a> {
    sys: &'a System,
    state: &'a SimState,
    step: &'a Step,
}

impl Simulation {
    pub fn model(&self) -> &RotorModel {
        &self.sys.model
    }

    pub fn options(&self) -> &SimulationOptions {
        &self.sys.options
    }

    /// The largest internal step \[s\]: `options.dt`, or the automatic Δt0 of the start speed
    /// (finer levels follow the speed, [`Simulation::step_limit`]).
    pub fn dt(&self) -> f64 {
        self.dt
    }

    pub fn rayleigh(&self) -> Rayleigh {
        self.rayleigh
    }

    /// Undamped natural frequencies of the coupled system (mean mesh) at the start speed,
    /// gyroscopic terms included \[Hz\], ascending, rigid modes excluded: of the dense
    /// analysis for full models up to 780 DOF, otherwise of the reduced system (the
    /// reduction's, or a 60-mode Ritz basis) — the higher ones then approximate.
    pub fn natural_frequencies(&self) -> &[f64] {
        &self.natural_frequencies
    }

    /// The gear mesh, if any.
    pub fn mesh(&self) -> Option<&GearMesh> {
        self.sys.model.mesh.as_ref()
    }

    /// (start, size, half-bandwidth) of each independent band of the solver order.
    pub fn band_layout(&self) -> &BlockLayout {
        &self.sys.constant.layout
    }

    /// The modal reduction's basis (None for the full model).
    pub fn reduction(&self) -> Option<&ReductionBasis> {
        match &self.path {
            Path::Full(_) => None,
            Path::Reduced(r) => Some(r.basis()),
        }
    }

    /// Number of factorizations of the effective matrix so far (fast path).
    pub fn factorizations(&self) -> u64 {
        match &self.path {
            Path::Full(f) => f.factorizations(),
            Path::Reduced(r) => r.factorizations(),
        }
    }

    /// The state in model order. The solver keeps it in its own order (full model) or in
    /// reduced coordinates, q = T η (with a reduction): the model-order q, q̇, q̈ are formed
    /// on the first call after a change (O(n), O(n r)); the steps never permute.
    pub fn state(&self) -> &SimState {
        self.physical.get_or_init(|| match &self.path {
            Path::Full(_) => {
                let (st, k) = (&self.state, &self.sys.constant);
                SimState {
                    q: k.to_model(&st.q),
                    qd: k.to_model(&st.qd),
                    qdd: k.to_model(&st.qdd),
                    modal: vec![],
                    ..*st
                }
            }
            Path::Reduced(red) => red.physical(&self.state, &self.sys.constant.perm),
        })
    }

    /// Copy the solver's state into `into` (see [`Checkpoint`]).
    pub fn checkpoint(&self, into: &mut Checkpoint) {
        into.state.copy_from(&self.state);
        into.dof = self.sys.model.dof_count();
    }

    /// Return to a state copied by [`Simulation::checkpoint`] of this simulation, bit for
    /// bit; a checkpoint whose sizes do not fit is refused and nothing changes.
    pub fn rollback(&mut self, from: &Checkpoint) -> Result<(), StepError> {
        let (a, b) = (&from.state, &self.state);
        let fits = from.dof == self.sys.model.dof_count()
            && [
                (a.q.len(), b.q.len()),
                (a.qd.len(), b.qd.len()),
                (a.qdd.len(), b.qdd.len()),
                (a.modal.len(), b.modal.len()),
            ]
            .iter()
            .all(|(x, y)| x == y);
        if !fits {
            return Err(StepError::InvalidStep(
                "the checkpoint is not of this simulation (its sizes differ)".into(),
            ));
        }
        self.state_mut().copy_from(&from.state);
        Ok(())
    }

    /// The model-order displacements q \[m, rad\] alone: borrowed from [`Simulation::state`]
    /// when that is formed, else formed without q̇ and q̈ (a third of the work with a
    /// reduction, q = T η).
    pub fn displacements(&self) -> std::borrow::Cow<'_, [f64]> {
        if let Some(p) = self.physical.get() {
            return std::borrow::Cow::Borrowed(&p.q);
        }
        let k = &self.sys.constant;
        std::borrow::Cow::Owned(match &self.path {
            Path::Full(_) => k.to_model(&self.state.q),
            Path::Reduced(red) => red.displacements(&self.state, &k.perm),
        })
    }

    /// The state for a change (drops the derived physical state).
    fn state_mut(&mut self) -> &mut SimState {
        self.physical.take();
        &mut self.state
    }

    /// Replace the state (e.g. an FMU state restore). The vectors must have n entries;
    /// with a reduction, a state carrying its 3r reduced coordinates is taken as is (exact
    /// round trip), one with only q, q̇, q̈ is projected: η = TᵀM0 q.
    pub fn restore(&mut self, mut state: SimState) -> Result<(), StepError> {
        let n = self.sys.model.dof_count();
        let finite = state.time.is_finite()
            && state.driver_angle.is_finite()
            && state.gyro_speed.is_finite()
            && state.mesh_force_peak.is_finite()
            && state.flank_time.is_finite()
            && state.flank_span.is_finite()
            && state
                .q
                .iter()
                .chain(&state.qd)
                .chain(&state.qdd)
                .chain(&state.modal)
                .all(|v| v.is_finite());
        let full = state.q.len() == n && state.qd.len() == n && state.qdd.len() == n;
        let k = &self.sys.constant;
        let ok = match &self.path {
            Path::Full(_) => full && state.modal.is_empty(),
            Path::Reduced(red) => {
                let r = red.size();
                if state.modal.len() == 3 * r {
                    true
                } else if full && state.modal.is_empty() {
                    state.modal = red.project(&state, &k.m0, &k.iperm);
                    true
                } else {
                    false
                }
            }
        };
        if !ok || !finite {
            let r = match &self.path {
                Path::Full(_) => 0,
                Path::Reduced(red) => red.size(),
            };
            return Err(StepError::InvalidStep(format!(
                "state does not fit this model ({n} DOF, {r} reduced coordinates, finite values)"
            )));
        }
        match self.path {
            Path::Full(_) => {
                state.q = permute(&state.q, &k.perm);
                state.qd = permute(&state.qd, &k.perm);
                state.qdd = permute(&state.qdd, &k.perm);
            }
            Path::Reduced(_) => {
                state.q.clear();
                state.qd.clear();
                state.qdd.clear();
            }
        }
        *self.state_mut() = state;
        Ok(())
    }

    /// Set the inputs at the current time; the rates ramp them within the coming steps.
    pub fn set_inputs(&mut self, inputs: Inputs) -> Result<(), StepError> {
        let all = [
            inputs.torque,
            inputs.speed,
            inputs.torque_rate,
            inputs.speed_rate,
            inputs.load_torque,
            inputs.load_torque_rate,
        ];
        if all.iter().any(|v| !v.is_finite()) {
            return Err(StepError::InvalidStep(format!(
                "inputs must be finite: {inputs:?}"
            )));
        }
        let st = &mut self.state;
        st.inputs = match self.sys.drive.mode {
            // The torque-driven train's speed and acceleration are states: the speed input
            // is ignored.
            DriveMode::Torque => Inputs {
                speed: st.inputs.speed,
                speed_rate: st.inputs.speed_rate,
                ..inputs
            },
            DriveMode::Dynamometer | DriveMode::Speed => inputs,
        };
        // Only the inputs changed: the derived physical state keeps its vectors.
        if let Some(p) = self.physical.get_mut() {
            p.inputs = st.inputs;
        }
        Ok(())
    }

    /// Advance to `t_end` with equal internal steps that land exactly on it, each ≤ the
    /// step limit ([`Simulation::step_limit`]); when the speed outgrows the limit within the
    /// span (torque-driven run-up), the rest is re-planned at the finer level. On error the
    /// state is the one before the failing internal step.
    pub fn advance_to(&mut self, t_end: f64) -> Result<(), StepError> {
        let span = t_end - self.state.time;
        if !span.is_finite() || span < 0.0 {
            return Err(StepError::InvalidStep(format!(
                "cannot advance from t = {} to {t_end}",
                self.state.time
            )));
        }
        if span == 0.0 {
            return Ok(());
        }
        self.check_explicit_step();
        let st = self.state_mut();
        st.mesh_force_peak = 0.0;
        st.flank_time = 0.0;
        st.flank_span = 0.0;
        let auto = self.sys.options.dt == 0.0;
        loop {
            let span = t_end - self.state.time;
            let limit = self.step_limit(span);
            let steps = (span / limit * (1.0 - 1e-12)).ceil().max(1.0) as u64;
            let mut h = span / steps as f64;
            // Communication points t + H computed by a master differ from H by rounding;
            // reuse the previous internal step (and its factorization) when it matches to
            // 1e-9.
            if (h - self.state.last_step).abs() <= 1e-9 * self.state.last_step {
                h = self.state.last_step;
            }
            self.state_mut().last_step = h;
            for k in 0..steps {
                self.step(h)?;
                if k + 1 == steps {
                    self.state_mut().time = t_end;
                    return Ok(());
                }
                if auto && self.step_limit(t_end - self.state.time) < limit {
                    break;
                }
            }
        }
    }

    /// The static state's checks against the model's assumptions (at the start).
    pub fn validity(&self) -> &Validity {
        &self.validity
    }

    /// Warnings since the last call (validity of the configuration at the start, an
    /// aliasing `solver.dt`), each once.
    pub fn take_warnings(&mut self) -> Vec<String> {
        std::mem::take(&mut self.warnings)
    }

    /// One Newmark step of size h \[s\] in the current contact state.
    fn step_in_state(&mut self, h: f64) -> Result<(), StepError> {
        self.physical.take();
        let st = &self.state;
        let inp = st.inputs;
        let newmark = self.sys.options.newmark;
        let step = Step {
            nc: NewmarkConstants::new(h, newmark),
            predictor: Predictor::new(h, newmark),
            angle: st.driver_angle + inp.speed * h + 0.5 * inp.speed_rate * h * h,
            next: Inputs {
                torque: inp.torque + inp.torque_rate * h,
                speed: inp.speed + inp.speed_rate * h,
                load_torque: inp.load_torque + inp.load_torque_rate * h,
                ..inp
            },
            time: st.time + h,
            number: st.steps + 1,
        };
        let ctx = StepContext {
            sys: &self.sys,
            state: &self.state,
            step: &step,
        };
        let free = self.sys.drive.mode == DriveMode::Torque;
        let drive = &self.sys.drive;
        let (gyro_speed, rigid) = match &mut self.path {
            Path::Full(full) => {
                let used = full.advance(&ctx)?;
                full.commit(&mut self.state);
                let st = &mut self.state;
                let rigid = free.then(|| drive.rigid_part([&st.q, &st.qd, &st.qdd]));
                if let Some(r) = rigid {
                    drive.remove_rigid(r, [&mut st.q, &mut st.qd, &mut st.qdd]);
                }
                (used, rigid)
            }
            Path::Reduced(red) => {
                let used = red.advance(&ctx)?;
                red.commit(&mut self.state.modal);
                let rigid = free.then(|| red.rigid_part(drive, &self.state.modal));
                if let Some(r) = rigid {
                    red.remove_rigid(r, &mut self.state.modal);
                }
                (used, rigid)
            }
        };
        let st = self.state_mut();
        st.gyro_speed = gyro_speed;
        st.time = step.time;
        st.driver_angle = step.angle;
        st.inputs = step.next;
        st.steps = step.number;
        // The torque-driven frame takes over the rigid part of the step (drive.rs).
        if let Some([delta, rate, acceleration]) = rigid {
            st.driver_angle += delta;
            st.inputs.speed += rate;
            st.inputs.speed_rate += acceleration;
        }
        let force = self.mesh_force().abs();
        let st = &mut self.state;
        st.mesh_force_peak = st.mesh_force_peak.max(force);
        st.flank_time += h * st.contact.flank_sign();
        st.flank_span += h;
        Ok(())
    }

    /// The dynamic normal tooth force F_n \[N\] of the solver's state in its contact state
    /// (k_n(t) v·q + c_n v·q̇ in drive-flank contact, `gear/backlash.rs`), without forming
    /// the physical state (0 without a gear pair).
    pub(crate) fn mesh_force(&self) -> f64 {
        let Some(m) = &self.sys.model.mesh else {
            return 0.0;
        };
        let (d, dv) = self.mesh_deflection();
        m.contact_force(
            m.mesh_phase(self.state.driver_angle),
            self.state.contact,
            d,
            dv,
        )
    }

    /// The mesh deflection δ_n = v·q \[m\] and its rate \[m/s\] of the solver's state (0
    /// without a gear pair).
    fn mesh_deflection(&self) -> (f64, f64) {
        let Some(m) = &self.sys.model.mesh else {
            return (0.0, 0.0);
        };
        let st = &self.state;
        match &self.path {
            Path::Full(_) => {
                let iperm = &self.sys.constant.iperm;
                let at = |v: &[f64]| -> f64 {
                    m.dofs
                        .iter()
                        .zip(m.v.iter())
                        .map(|(&d, &c)| c * v[iperm[d]])
                        .sum()
                };
                (at(&st.q), at(&st.qd))
            }
            Path::Reduced(red) => red.mesh_deflection(&st.modal),
        }
    }

    /// The fraction of the last [`Simulation::advance_to`] in drive-flank contact minus the
    /// fraction in back-flank contact \[-\] (1: always in drive-flank contact, 0: always
    /// separated, −1: always on the back flanks); over no step, the current state's sign.
    pub fn mesh_contact(&self) -> f64 {
        let st = &self.state;
        if st.flank_span > 0.0 {
            st.flank_time / st.flank_span
        } else {
            st.contact.flank_sign()
        }
    }

    /// The contact state of the mesh (always the drive flanks without backlash).
    pub fn contact_state(&self) -> ContactState {
        self.state.contact
    }

    /// The inputs at the current time (without forming the physical state).
    pub fn inputs(&self) -> Inputs {
        self.state.inputs
    }

    /// Largest |F_n| \[N\] over the internal steps of the last [`Simulation::advance_to`]
    /// ([`SimState::mesh_force_peak`]).
    pub fn mesh_force_peak(&self) -> f64 {
        self.state.mesh_force_peak
    }
}
