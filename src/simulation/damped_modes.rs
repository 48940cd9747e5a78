//! Damped complex modes of the coupled system at a speed (docs/model.md#damped-modes): the
//! mean mesh k̄_n v vᵀ in K, and in D the damping the time step uses — Rayleigh α M + β K,
//! bearings and stops, the mesh's c_n v vᵀ — plus Ω G. Full models up to 780 DOF are
//! analysed densely; with a modal reduction, the reduced system (TᵀM0T = I,
//! TᵀK_refT = diag ω², TᵀDT), its shapes expanded to the model's DOFs.

use faer::{Mat, c64};

use super::Simulation;
use super::integrator::ReducedSystem;
use super::setup::DENSE_MODAL_DOF;
use crate::error::AnalysisError;
use crate::gear::mesh::GearMesh;
use crate::structure::modal::{SpeedMode, classify, complex_modes};

impl Simulation {
    /// The damped modes at driver speed `speed` [rad/s], sorted by damped frequency, rigid
    /// and overdamped roots dropped: frequency, damping ratio, log decrement, kind, whirl
    /// and shape ([`SpeedMode`]). A full model beyond 780 DOF without `reduction` is
    /// refused (the dense analysis is O(n³)).
    pub fn damped_modes(&self, speed: f64) -> Result<Vec<SpeedMode>, AnalysisError> {
        if !speed.is_finite() {
            return Err(AnalysisError::Invalid {
                field: "speed",
                value: speed,
                reason: "must be finite",
            });
        }
        let model = &self.sys.model;
        let k = &self.sys.constant;
        let spin = |d: usize| {
            let r = model.spec.speed_ratio(model.shaft_of_dof(d)) * speed.signum();
            if r < 0.0 { -1.0 } else { 1.0 }
        };
        let n = model.dof_count();
        match self.integrator.reduced() {
            Some(red) => {
                let mdiag: Vec<f64> = (0..n).map(|i| k.m0_dense[(i, i)]).collect();
                reduced_modes(&red, model.mesh.as_ref(), speed, &k.perm, &mdiag, spin)
            }
            None if n <= DENSE_MODAL_DOF => {
                let stiffness = &model.stiffness + model.mean_mesh_stiffness();
                let mut d = &k.c0_dense + &model.gyroscopic * faer::Scale(speed);
                if let Some(m) = &model.mesh {
                    m.add_scaled_to(&mut d, m.damping);
                }
                complex_modes(k.m0_dense.as_ref(), stiffness.as_ref(), d.as_ref(), spin)
            }
            None => Err(AnalysisError::Invalid {
                field: "damped modes: DOF",
                value: n as f64,
                reason: "a full model beyond 780 DOF needs solver.reduction",
            }),
        }
    }

    /// Damping ratios [-] of the modes at driver speed `speed` [rad/s], in the order of
    /// their damped frequencies (at the start speed, the order of
    /// [`Simulation::natural_frequencies`] for light damping); empty where
    /// [`Simulation::damped_modes`] refuses the model.
    pub fn damping_ratios(&self, speed: f64) -> Vec<f64> {
        self.damped_modes(speed)
            .map(|modes| modes.iter().map(|m| m.damping_ratio).collect())
            .unwrap_or_default()
    }
}

/// The damped modes of the reduced system, shapes expanded q = T η to model order
/// (`perm[k]` the model DOF of solver index k) and classified on them.
fn reduced_modes(
    red: &ReducedSystem<'_>,
    mesh: Option<&GearMesh>,
    speed: f64,
    perm: &[usize],
    mdiag: &[f64],
    spin: impl Fn(usize) -> f64,
) -> Result<Vec<SpeedMode>, AnalysisError> {
    let basis = red.basis;
    let (n, r) = (basis.n, basis.r);
    let (c0, g, mesh_b) = (red.c0, red.g, red.mesh);
    let m = Mat::<f64>::identity(r, r);
    let k = Mat::from_fn(r, r, |i, j| if i == j { basis.omega2[i] } else { 0.0 });
    let mut d = Mat::from_fn(r, r, |i, j| c0[j * r + i] + speed * g[j * r + i]);
    if let (Some(mesh), Some(b)) = (mesh, mesh_b) {
        for j in 0..r {
            for i in 0..r {
                d[(i, j)] += mesh.damping * b[i] * b[j];
            }
        }
    }
    let modes = complex_modes(m.as_ref(), k.as_ref(), d.as_ref(), |_| 1.0)?;
    Ok(modes
        .into_iter()
        .map(|mode| {
            let mut shape = vec![c64::new(0.0, 0.0); n];
            for (j, eta) in mode.shape.iter().enumerate() {
                for (i, t) in basis.column(j).iter().enumerate() {
                    shape[perm[i]] += eta * *t;
                }
            }
            // s from the damped frequency and the damping ratio: Im s = 2πf, Re s = −ζ|s|.
            let im = std::f64::consts::TAU * mode.frequency_hz;
            let zeta = mode.damping_ratio;
            let s = c64::new(-zeta * im / (1.0 - zeta * zeta).sqrt(), im);
            classify(s, shape, mdiag, &spin)
        })
        .collect())
}
