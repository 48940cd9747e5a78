//! Damped complex modes of the coupled system at a speed (docs/model.md#damped-modes): the
//! mean mesh k̄_n v vᵀ in K, and in D the damping the time step uses — Rayleigh α M + β K,
//! bearings and stops, the mesh's c_n v vᵀ — plus Ω G. Full models up to
//! [`DENSE_MODAL_DOF`] DOF are analysed densely; with a modal reduction, the reduced system
//! (TᵀM0T = I, TᵀK_refT = diag ω², TᵀDT), its shapes expanded to the model's DOFs. The
//! simulation hands its own damping in (`Simulation::damped_modes`).

use faer::{Mat, MatRef, c64};

use crate::analysis::modal::{DENSE_MODAL_DOF, SpeedMode, classify, complex_modes};
use crate::error::AnalysisError;
use crate::solver::modal_reduction::ReductionBasis;
use crate::structure::RotorModel;

/// The damping of the system whose modes are sought, as the time integration forms it.
pub enum Damping<'a> {
    /// The full model: M0 and C0 (Rayleigh, bearings, stops) dense, in model order.
    Full {
        mass: MatRef<'a, f64>,
        damping: MatRef<'a, f64>,
    },
    /// A modal reduction q = T η: the basis, TᵀC0T and TᵀGT (r × r, column-major), the
    /// mesh's Tᵀv (None without a mesh), the model DOF `perm[k]` of basis row k and the
    /// diagonal of M0 in model order (to classify the expanded shapes).
    Reduced {
        basis: &'a ReductionBasis,
        c0: &'a [f64],
        g: &'a [f64],
        mesh: Option<&'a [f64]>,
        perm: &'a [usize],
        mass_diagonal: Vec<f64>,
    },
}

/// The damped modes of `model` with `damping` at driver speed `speed` [rad/s], sorted by
/// damped frequency, rigid and overdamped roots dropped: frequency, damping ratio, log
/// decrement, kind, whirl and shape ([`SpeedMode`]). A full model beyond
/// [`DENSE_MODAL_DOF`] is refused.
pub fn damped_modes(
    model: &RotorModel,
    damping: Damping<'_>,
    speed: f64,
) -> Result<Vec<SpeedMode>, AnalysisError> {
    if !speed.is_finite() {
        return Err(AnalysisError::Invalid {
            field: "speed",
            value: speed,
            reason: "must be finite",
        });
    }
    // Forward or backward whirl is judged against each shaft's own sense of rotation.
    let spin = |d: usize| {
        let r = model.spec.speed_ratio(model.shaft_of_dof(d)) * speed.signum();
        if r < 0.0 { -1.0 } else { 1.0 }
    };
    let n = model.dof_count();
    match damping {
        Damping::Reduced {
            basis,
            c0,
            g,
            mesh,
            perm,
            mass_diagonal,
        } => {
            let mesh_damping = model.mesh.as_ref().map_or(0.0, |m| m.damping);
            reduced_modes(
                basis,
                [c0, g],
                mesh.map(|b| (b, mesh_damping)),
                speed,
                perm,
                &mass_diagonal,
                spin,
            )
        }
        Damping::Full { mass, damping } if n <= DENSE_MODAL_DOF => {
            let stiffness = &model.stiffness + model.mean_mesh_stiffness();
            let mut d = damping.to_owned() + &model.gyroscopic * faer::Scale(speed);
            if let Some(m) = &model.mesh {
                m.add_scaled_to(&mut d, m.damping);
            }
            complex_modes(mass, stiffness.as_ref(), d.as_ref(), spin)
        }
        Damping::Full { .. } => Err(AnalysisError::Invalid {
            field: "damped modes: DOF",
            value: n as f64,
            reason: "a full model beyond 780 DOF needs solver.reduction",
        }),
    }
}

/// The damped modes of the reduced system, shapes expanded q = T η to model order
/// (`perm[k]` the model DOF of basis row k) and classified on them. `[c0, g]` are TᵀC0T and
/// TᵀGT, `mesh` the mesh's Tᵀv with its damping c_n.
fn reduced_modes(
    basis: &ReductionBasis,
    [c0, g]: [&[f64]; 2],
    mesh: Option<(&[f64], f64)>,
    speed: f64,
    perm: &[usize],
    mdiag: &[f64],
    spin: impl Fn(usize) -> f64,
) -> Result<Vec<SpeedMode>, AnalysisError> {
    let (n, r) = (basis.n, basis.r);
    let m = Mat::<f64>::identity(r, r);
    let k = Mat::from_fn(r, r, |i, j| if i == j { basis.omega2[i] } else { 0.0 });
    let mut d = Mat::from_fn(r, r, |i, j| c0[j * r + i] + speed * g[j * r + i]);
    if let Some((b, c_n)) = mesh {
        for j in 0..r {
            for i in 0..r {
                d[(i, j)] += c_n * b[i] * b[j];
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
