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
//! - `integrator.rs`: the one interface of the three paths that advance the state, each
//!   with its own solver state: `fast.rs`, the full model's step; `reduced.rs`, the same
//!   step on q = T η (`reduced_model.rs`, [`crate::solver::modal_reduction`]), whose cost
//!   does not depend on n — both driven by `driver.rs` (a speed within 2 % of the
//!   factorization's Ω_c keeps it, the gyroscopic difference iterated out), their Newmark
//!   predictor [`crate::solver::newmark::Predictor`]; `reference.rs`, the dense reference,
//!   re-forming and LU-factoring the whole system every step (`dense.rs`, the paper's
//!   algorithm), sharing no solver code with the fast paths: their oracle;
//! - `state.rs`: the public state [`SimState`] and the simulation's part of it;
//!   `restore.rs`: checkpoint, rollback and restore; `flank_crossings.rs`: a step split
//!   where the teeth change flanks (backlash); `divergence.rs`: a step's divergence check;
//! - `options.rs`: the options; `setup.rs`: assembly, natural frequencies, Rayleigh band,
//!   automatic Δt, the start; `step_size.rs`: the automatic step levels that follow the
//!   speed; `validity.rs`: the start's checks against the model's assumptions; `drive.rs`:
//!   the drive modes' loads and the torque-driven frame; `outputs.rs`: the quantities the
//!   FMU reports; `damped_modes.rs`: the damped complex modes at a speed.

use std::cell::OnceCell;

use thiserror::Error;

use crate::error::AnalysisError;
use crate::gear::backlash::ContactState;
use crate::gear::mesh::GearMesh;
use crate::solver::banded::BlockLayout;
use crate::solver::modal_reduction::ReductionBasis;
use crate::solver::newmark::{NewmarkConstants, Predictor};
use crate::spec::DriveMode;
use crate::spec::error::SpecError;
use crate::structure::RotorModel;
use crate::structure::rayleigh::Rayleigh;

mod cache;
mod constant;
mod damped_modes;
mod dense;
mod divergence;
mod drive;
mod driver;
mod fast;
mod flank_crossings;
mod integrator;
mod options;
mod outputs;
mod reduced;
mod reduced_model;
mod reference;
mod restore;
mod setup;
mod state;
mod step_size;
mod validity;
mod varying;

use constant::Constant;
use drive::Drive;
use flank_crossings::ContactWork;
use integrator::Integrator;
pub use options::{InitialCondition, SimulationOptions, SolverKind};
pub use outputs::Outputs;
pub use restore::Checkpoint;
use state::Scalars;
pub use state::{Inputs, SimState};
pub use validity::{SMALL_ANGLE, Validity};
use varying::Unbalance;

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
    /// The path that advances the state, holding the solver state in its own coordinates.
    integrator: Box<dyn Integrator>,
    /// The rest of the state: time, driver angle, inputs, the steps' bookkeeping.
    scalars: Scalars,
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
    /// The model DOFs the outputs read (`outputs.rs`).
    output_dofs: Vec<usize>,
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

/// What a path reads to take a step besides its own state.
struct StepContext<'a> {
    sys: &'a System,
    scalars: &'a Scalars,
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
        self.integrator.reduced().map(|red| red.basis)
    }

    /// Number of factorizations of the effective matrix so far (fast path).
    pub fn factorizations(&self) -> u64 {
        self.integrator.factorizations()
    }

    /// The state in model order. Each path keeps it in its own coordinates — the solver's
    /// order (full model), the model's (dense reference) or reduced coordinates, q = T η
    /// (with a reduction): the model-order q, q̇, q̈ are formed on the first call after a
    /// change (O(n), O(n r)); the steps never permute.
    pub fn state(&self) -> &SimState {
        self.physical.get_or_init(|| {
            let (vectors, modal) = self.integrator.physical(&self.sys.constant);
            self.scalars.with(vectors, modal)
        })
    }

    /// The model-order displacements q \[m, rad\] alone: borrowed from [`Simulation::state`]
    /// when that is formed, else formed without q̇ and q̈ (a third of the work with a
    /// reduction, q = T η).
    pub fn displacements(&self) -> std::borrow::Cow<'_, [f64]> {
        if let Some(p) = self.physical.get() {
            return std::borrow::Cow::Borrowed(&p.q);
        }
        std::borrow::Cow::Owned(self.integrator.displacements(&self.sys.constant))
    }

    /// The state's scalars for a change (drops the derived physical state).
    fn scalars_mut(&mut self) -> &mut Scalars {
        self.physical.take();
        &mut self.scalars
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
        let st = &mut self.scalars;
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
        let span = t_end - self.scalars.time;
        if !span.is_finite() || span < 0.0 {
            return Err(StepError::InvalidStep(format!(
                "cannot advance from t = {} to {t_end}",
                self.scalars.time
            )));
        }
        if span == 0.0 {
            return Ok(());
        }
        self.check_explicit_step();
        let st = self.scalars_mut();
        st.mesh_force_peak = 0.0;
        st.flank_time = 0.0;
        st.flank_span = 0.0;
        let auto = self.sys.options.dt == 0.0;
        loop {
            let span = t_end - self.scalars.time;
            let limit = self.step_limit(span);
            let steps = (span / limit * (1.0 - 1e-12)).ceil().max(1.0) as u64;
            let mut h = span / steps as f64;
            // Communication points t + H computed by a master differ from H by rounding;
            // reuse the previous internal step (and its factorization) when it matches to
            // 1e-9.
            if (h - self.scalars.last_step).abs() <= 1e-9 * self.scalars.last_step {
                h = self.scalars.last_step;
            }
            self.scalars_mut().last_step = h;
            for k in 0..steps {
                self.step(h)?;
                if k + 1 == steps {
                    self.scalars_mut().time = t_end;
                    return Ok(());
                }
                if auto && self.step_limit(t_end - self.scalars.time) < limit {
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
        let st = &self.scalars;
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
            scalars: &self.scalars,
            step: &step,
        };
        let gyro_speed = self.integrator.advance(&ctx)?;
        self.integrator.commit();
        let drive = &self.sys.drive;
        let free = drive.mode == DriveMode::Torque;
        let rigid = free.then(|| self.integrator.take_rigid(drive));
        let st = self.scalars_mut();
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
        let st = &mut self.scalars;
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
            m.mesh_phase(self.scalars.driver_angle),
            self.scalars.contact,
            d,
            dv,
        )
    }

    /// The mesh deflection δ_n = v·q \[m\] and its rate \[m/s\] of the solver's state (0
    /// without a gear pair).
    fn mesh_deflection(&self) -> (f64, f64) {
        self.mesh().map_or((0.0, 0.0), |m| {
            self.integrator.mesh_deflection(m, &self.sys.constant)
        })
    }

    /// The fraction of the last [`Simulation::advance_to`] in drive-flank contact minus the
    /// fraction in back-flank contact \[-\] (1: always in drive-flank contact, 0: always
    /// separated, −1: always on the back flanks); over no step, the current state's sign.
    pub fn mesh_contact(&self) -> f64 {
        let st = &self.scalars;
        if st.flank_span > 0.0 {
            st.flank_time / st.flank_span
        } else {
            st.contact.flank_sign()
        }
    }

    /// The contact state of the mesh (always the drive flanks without backlash).
    pub fn contact_state(&self) -> ContactState {
        self.scalars.contact
    }

    /// The inputs at the current time (without forming the physical state).
    pub fn inputs(&self) -> Inputs {
        self.scalars.inputs
    }

    /// Largest |F_n| \[N\] over the internal steps of the last [`Simulation::advance_to`]
    /// ([`SimState::mesh_force_peak`]).
    pub fn mesh_force_peak(&self) -> f64 {
        self.scalars.mesh_force_peak
    }
}
