//! What a running simulation reports besides its state, formed once per state on the first
//! read: the outputs ([`Outputs`]), the stress maxima along the shafts with the lowest
//! fatigue safety ([`ShaftStress`], stations formed once), the tooth contact stress of
//! ISO 6336-2:2019 and the tooth-root stress of ISO 6336-3:2019 of the current dynamic tooth
//! force with their safeties, the dynamic factor, and the damping ratios at the start speed.
//! A [`Monitor`] owns its [`Simulation`]: every change goes through
//! [`Monitor::simulation_mut`], which drops what was formed for the old state. The FMU
//! adapter maps its variable names to these quantities and nothing more.

use crate::dof::global_dof;
use crate::gear::root_stress::{BendingFactors, bending_safety, root_stress};
use crate::gear::tooth_strength::{ContactFactors, LoadFactors, contact_stress};
use crate::simulation::{Outputs, Simulation};
use crate::strength::shaft::{ShaftStress, StressError, StressMaxima, StressOptions};

/// The pair's tooth-strength data the geometry does not give: the load factors of
/// ISO 6336-1 and the two strength limits of ISO 6336-5.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToothRating {
    pub load: LoadFactors,
    /// σ_Hlim, the allowable contact stress \[Pa\].
    pub contact_limit: f64,
    /// σ_Flim, the allowable tooth-root stress \[Pa\].
    pub bending_limit: f64,
}

impl Default for ToothRating {
    /// No load factors (each 1) and the limits the FMU starts from: σ_Hlim 1500 MPa and
    /// σ_Flim 500 MPa of case-hardened wrought steel (docs/model.md#tooth-contact-stress-iso-6336-2).
    fn default() -> Self {
        ToothRating {
            load: LoadFactors::default(),
            contact_limit: 1500e6,
            bending_limit: 500e6,
        }
    }
}

/// The shaft stress of one state: the maxima of every criterion and the lowest fatigue
/// safety (Goodman, von Mises equivalents) over the stations \[-\].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShaftStressState {
    pub maxima: StressMaxima,
    pub fatigue_safety: f64,
}

/// A simulation with the reports formed from its current state (module docs).
#[derive(Debug, Clone)]
pub struct Monitor {
    sim: Simulation,
    /// The stress stations of the shafts, formed once.
    shaft_stress: ShaftStress,
    /// The lowest yield strength of the shafts' materials \[Pa\].
    yield_strength: f64,
    /// The pair's ISO 6336-2 and ISO 6336-3 factors (none without a gear pair).
    contact: Option<ContactFactors>,
    root: Option<BendingFactors>,
    rating: ToothRating,
    /// The driver speed at construction [rad/s], where the damping ratios are analysed.
    start_speed: f64,
    // Formed on the first read after a change of the state.
    outputs: Option<Outputs>,
    stress: Option<ShaftStressState>,
    /// The damped modes' ratios at the start speed (a complex eigen-analysis: formed only
    /// when read, and kept: they do not depend on the state).
    damping: Option<Vec<f64>>,
}

impl Monitor {
    /// The reports of `sim` with the stress evaluation of `stress` and the tooth rating
    /// `rating`; each gear's material is its shaft's.
    pub fn new(
        sim: Simulation,
        stress: &StressOptions,
        rating: ToothRating,
    ) -> Result<Monitor, StressError> {
        let shaft_stress = ShaftStress::new(sim.model(), stress)?;
        let spec = &sim.model().spec;
        let yield_strength = spec
            .shafts
            .iter()
            .map(|s| s.material.yield_strength)
            .fold(f64::INFINITY, f64::min);
        let contact = sim.mesh().map(|m| {
            let gp = spec.gear_pair.as_ref().expect("a mesh has a gear pair");
            let of = |node| {
                let s = &spec.shafts[sim.model().shaft_of_dof(global_dof(node, 0))].material;
                (s.youngs_modulus, s.nu)
            };
            ContactFactors::new(&m.geometry, &[of(gp.gear1_node), of(gp.gear2_node)])
        });
        let root = sim.mesh().map(|m| BendingFactors::new(&m.geometry));
        let start_speed = sim.inputs().speed;
        Ok(Monitor {
            sim,
            shaft_stress,
            yield_strength,
            contact,
            root,
            rating,
            start_speed,
            outputs: None,
            stress: None,
            damping: None,
        })
    }

    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }

    /// The simulation for a change (a step, new inputs, a restore, a rollback): what was
    /// formed for the current state is dropped.
    pub fn simulation_mut(&mut self) -> &mut Simulation {
        self.outputs = None;
        self.stress = None;
        &mut self.sim
    }

    /// The simulation's warnings since the last call (the state is not changed).
    pub fn take_warnings(&mut self) -> Vec<String> {
        self.sim.take_warnings()
    }

    /// The lowest yield strength of the shafts' materials \[Pa\].
    pub fn yield_strength(&self) -> f64 {
        self.yield_strength
    }

    /// The outputs of the current state.
    pub fn outputs(&mut self) -> &Outputs {
        self.outputs.get_or_insert_with(|| self.sim.outputs())
    }

    /// The stress maxima and the lowest fatigue safety of the current state, from one pass
    /// over the stations on the first read of either.
    pub fn shaft_stress(&mut self) -> ShaftStressState {
        if let Some(s) = self.stress {
            return s;
        }
        let (maxima, fatigue) = self
            .shaft_stress
            .evaluate(&self.sim.displacements())
            .unwrap_or_else(|e| panic!("monitor: the stations match the model: {e}"));
        let s = ShaftStressState {
            maxima,
            fatigue_safety: fatigue.state.safety,
        };
        self.stress = Some(s);
        s
    }

    /// Yield safety of the current state's unified-strength maximum \[-\] (+∞ unloaded).
    pub fn safety_factor(&mut self) -> f64 {
        let yield_strength = self.yield_strength;
        self.shaft_stress().maxima.safety_factor(yield_strength)
    }

    /// σH of the current state's tooth force \[Pa\], the larger of pinion and wheel (0
    /// without a gear pair).
    pub fn contact_stress(&mut self) -> f64 {
        let force = self.outputs().mesh_force;
        match (&self.contact, self.sim.mesh()) {
            (Some(c), Some(m)) => contact_stress(force, &m.geometry, c, &self.rating.load).max(),
            _ => 0.0,
        }
    }

    /// σ_Hlim / σH \[-\] (+∞ without a gear pair or unloaded).
    pub fn contact_safety(&mut self) -> f64 {
        match self.contact {
            Some(_) => self.rating.contact_limit / self.contact_stress(),
            None => f64::INFINITY,
        }
    }

    /// σF of pinion and wheel for the current state's tooth force \[Pa\] (0 without a gear
    /// pair).
    pub fn root_stress(&mut self) -> [f64; 2] {
        let force = self.outputs().mesh_force;
        match (&self.root, self.sim.mesh()) {
            (Some(r), Some(m)) => root_stress(force, &m.geometry, r, &self.rating.load),
            _ => [0.0; 2],
        }
    }

    /// The bending safety of `gear` (0 pinion, 1 wheel) \[-\] (+∞ without a gear pair or
    /// unloaded).
    pub fn bending_safety(&mut self, gear: usize) -> f64 {
        match self.root {
            Some(_) => bending_safety(self.rating.bending_limit, self.root_stress()[gear]),
            None => f64::INFINITY,
        }
    }

    /// The largest dynamic tooth force of the last communication step over the static one
    /// of the drive torque \[-\] (0 without a gear pair or without torque).
    pub fn dynamic_factor(&self) -> f64 {
        let torque = self.sim.inputs().torque;
        match self.sim.mesh() {
            Some(m) if torque != 0.0 => {
                self.sim.mesh_force_peak() / m.geometry.tooth_forces(torque).normal
            }
            _ => 0.0,
        }
    }

    /// The damping ratios of the damped modes at the start speed \[-\], in the order of their
    /// damped frequencies (empty where the damped analysis refuses the model).
    pub fn start_damping_ratios(&mut self) -> &[f64] {
        let (sim, speed) = (&self.sim, self.start_speed);
        self.damping
            .get_or_insert_with(|| sim.damping_ratios(speed))
    }
}
