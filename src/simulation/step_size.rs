//! The internal step (docs/model.md#time-step-and-inputs): the automatic levels Δt0 / 2^k
//! that keep 20 steps per mesh period at the speed a communication step reaches, and the
//! warning for an explicit `solver.dt` that aliases the mesh.

use super::Simulation;

/// Internal steps per mesh period of the automatic `solver.dt` at the current speed.
const AUTO_STEPS_PER_MESH_PERIOD: f64 = 20.0;
/// Fewer steps per mesh period than this with an explicit `solver.dt` get a warning.
const MIN_STEPS_PER_MESH_PERIOD: f64 = 10.0;
/// Finest automatic level Δt0 / 2^k.
const MAX_STEP_LEVEL: f64 = 16.0;

impl Simulation {
    /// The largest internal step for the coming `span` (s): `solver.dt`, or in automatic
    /// mode the level Δt0 / 2^k (k ≥ 0) that keeps 20 steps per mesh period at the largest
    /// speed the span reaches at the current rate, |Ω| + |Ω̇| span. Each level is a factored
    /// matrix of its own; at constant speed the level stays Δt0.
    pub fn step_limit(&self, span: f64) -> f64 {
        if self.sys.options.dt > 0.0 {
            return self.dt;
        }
        let inputs = &self.scalars.inputs;
        let speed = inputs
            .speed
            .abs()
            .max((inputs.speed + inputs.speed_rate * span).abs());
        let needed = 1.0 / (AUTO_STEPS_PER_MESH_PERIOD * self.mesh_frequency(speed));
        if needed.is_nan() || self.dt <= needed {
            return self.dt;
        }
        let k = (self.dt / needed).log2().ceil().min(MAX_STEP_LEVEL);
        self.dt / 2f64.powi(k as i32)
    }

    /// Mesh frequency z1 |Ω| / 2π at driver speed Ω [rad/s] \[Hz\] (0 without a gear pair).
    fn mesh_frequency(&self, speed: f64) -> f64 {
        self.sys
            .model
            .mesh
            .as_ref()
            .map_or(0.0, |m| m.z1 * speed.abs() / std::f64::consts::TAU)
    }

    /// An explicit `solver.dt` with fewer than [`MIN_STEPS_PER_MESH_PERIOD`] steps per mesh
    /// period at the current speed aliases the mesh stiffness: warn once.
    pub(super) fn check_explicit_step(&mut self) {
        if self.sys.options.dt == 0.0 || self.dt_warned {
            return;
        }
        let f = self.mesh_frequency(self.scalars.inputs.speed);
        let per_period = 1.0 / (f * self.dt);
        if f > 0.0 && per_period < MIN_STEPS_PER_MESH_PERIOD {
            self.dt_warned = true;
            self.warnings.push(format!(
                "solver.dt = {:e} s gives {per_period:.2} internal steps per mesh period at \
                 {:.1} rpm (mesh frequency {f:.1} Hz), fewer than {MIN_STEPS_PER_MESH_PERIOD}: \
                 the time-varying mesh stiffness is aliased; use solver.dt = 0 (automatic) or \
                 at most {:e} s",
                self.dt,
                self.scalars.inputs.speed.abs() * 30.0 / std::f64::consts::PI,
                1.0 / (MIN_STEPS_PER_MESH_PERIOD * f)
            ));
        }
    }
}
