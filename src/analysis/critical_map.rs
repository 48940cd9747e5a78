//! Undamped critical speed map (docs/model.md#undamped-critical-speed-map): the
//! synchronous critical speeds against an isotropic bearing stiffness, as ROSS's
//! `run_ucs`, but with the gyroscopic terms.
//!
//! Synchronous critical speeds (order 1, the driver's unbalance): the undamped motion
//! q = Re(φ e^{iωt}) of M q̈ + Ω G q̇ + K q = 0 at Ω = ω satisfies
//!   K φ = ω² (M − i G) φ,
//! G skew, so M − iG is Hermitian: with K = L Lᵀ (Cholesky, K positive definite) this is
//! the Hermitian standard problem H u = μ u, H = L⁻¹ (M − iG) L⁻ᵀ, μ = 1/ω², φ = L⁻ᵀ u.
//! Each μ > 0 is one critical speed, forward and backward whirl alike; μ ≤ 0 has none (the
//! forward mode of a disk whose I_p exceeds I_d). These are the crossings of the 1X line
//! that `modal::critical_speeds` brackets and bisects, from one eigen-solve instead of a
//! speed sweep (`tests/physics/statics.rs` compares the two). The inverse formulation gives the
//! lowest modes to relative round-off even when K spans many decades (soft bearings).

use faer::{Mat, MatRef, c64};
use nalgebra::{Complex, DMatrix};

use super::modal::{ModeKind, RIGID_REL, Whirl, classify};
use crate::error::AnalysisError;
use crate::spec::RotorSpec;
use crate::spec::error::SpecError;
use crate::structure::RotorModel;

/// One synchronous critical speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SyncCritical {
    /// Driver speed = natural frequency \[rpm\].
    pub speed_rpm: f64,
    pub kind: ModeKind,
    pub whirl: Option<Whirl>,
    /// 1-based node that moves most laterally.
    pub node: usize,
}

/// The synchronous (order 1) undamped critical speeds of `model` (`extra_stiffness`: e.g.
/// the mean mesh), all kinds, ascending. Needs K (+ extra) positive definite.
pub fn synchronous_critical_speeds(
    model: &RotorModel,
    extra_stiffness: Option<MatRef<f64>>,
) -> Result<Vec<SyncCritical>, AnalysisError> {
    let n = model.dof_count();
    let k = match extra_stiffness {
        Some(e) => &model.stiffness + e,
        None => model.stiffness.clone(),
    };
    // Scale by D = diag(K)^−½ (μ is invariant) so that the Cholesky factor sees unit
    // diagonals whatever the units of translations and rotations.
    let d: Vec<f64> = (0..n)
        .map(|i| {
            if k[(i, i)] > 0.0 {
                1.0 / k[(i, i)].sqrt()
            } else {
                1.0
            }
        })
        .collect();
    let scaled = |a: &Mat<f64>| DMatrix::from_fn(n, n, |i, j| d[i] * a[(i, j)] * d[j]);
    let ks = scaled(&k);
    if ks.iter().any(|v| !v.is_finite()) {
        return Err(AnalysisError::EigenSolver("non-finite stiffness".into()));
    }
    let l = nalgebra::Cholesky::new(ks)
        .ok_or(AnalysisError::Invalid {
            field: "stiffness",
            value: 0.0,
            reason: "critical speeds need K positive definite (every rigid motion supported)",
        })?
        .l()
        .map(|v| Complex::new(v, 0.0));
    let (ms, gs) = (scaled(&model.mass), scaled(&model.gyroscopic));
    let b = DMatrix::from_fn(n, n, |i, j| Complex::new(ms[(i, j)], -gs[(i, j)]));
    // H = L⁻¹ B L⁻ᵀ = L⁻¹ (L⁻¹ B)ᴴ, B Hermitian; then symmetrized.
    let x = l
        .solve_lower_triangular(&b)
        .ok_or(AnalysisError::EigenSolver("triangular solve".into()))?;
    let h = l
        .solve_lower_triangular(&x.adjoint())
        .ok_or(AnalysisError::EigenSolver("triangular solve".into()))?;
    let h = (&h + h.adjoint()) * Complex::new(0.5, 0.0);
    let eig = nalgebra::SymmetricEigen::new(h);
    let mu_max = eig.eigenvalues.iter().fold(0.0_f64, |a, &m| a.max(m.abs()));
    let lt = l.transpose();
    let mdiag: Vec<f64> = (0..n).map(|i| model.mass[(i, i)]).collect();
    let spin = |dof: usize| {
        if model.spec.speed_ratio(model.shaft_of_dof(dof)) < 0.0 {
            -1.0
        } else {
            1.0
        }
    };
    let mut out = Vec::new();
    for (j, &mu) in eig.eigenvalues.iter().enumerate() {
        // μ = 1/ω²: μ ≤ 0 has no real critical speed; a μ at round-off is no mode.
        if mu <= RIGID_REL * mu_max {
            continue;
        }
        let omega = 1.0 / mu.sqrt();
        let phi = lt
            .solve_upper_triangular(&eig.eigenvectors.column(j).into_owned())
            .ok_or(AnalysisError::EigenSolver("triangular solve".into()))?;
        let shape: Vec<c64> = (0..n).map(|i| phi[i] * d[i]).collect();
        let m = classify(c64::new(0.0, omega), shape, &mdiag, &spin);
        out.push(SyncCritical {
            speed_rpm: omega * 30.0 / std::f64::consts::PI,
            kind: m.kind,
            whirl: m.whirl,
            node: m.node,
        });
    }
    out.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    Ok(out)
}

/// `count` values from `lo` to `hi`, equally spaced in log10 (`count` ≥ 2).
pub fn log_range(lo: f64, hi: f64, count: usize) -> Vec<f64> {
    let (a, b) = (lo.log10(), hi.log10());
    (0..count)
        .map(|k| 10f64.powf(a + (b - a) * k as f64 / (count - 1).max(1) as f64))
        .collect()
}

/// `spec` with every bearing isotropic at `k_b` \[N/m\]: k_yy = k_zz = k_b, no cross terms,
/// no damping (axial and torsional bearing terms kept).
pub fn with_isotropic_bearings(spec: &RotorSpec, k_b: f64) -> RotorSpec {
    let mut s = spec.clone();
    for b in &mut s.bearings {
        (b.kyy, b.kzz, b.kyz, b.kzy) = (k_b, k_b, 0.0, 0.0);
        (b.cyy, b.czz, b.cyz, b.czy, b.cxx, b.ctt) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    }
    s
}

/// An error of the map: the specification at a stiffness, or the analysis.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MapError {
    #[error(transparent)]
    Spec(#[from] SpecError),
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
}

/// One stiffness of the map and its lowest lateral critical speeds.
#[derive(Debug, Clone, PartialEq)]
pub struct MapPoint {
    /// Bearing stiffness k_b \[N/m\].
    pub bearing_stiffness: f64,
    /// The lowest `count` lateral synchronous critical speeds, ascending.
    pub speeds: Vec<SyncCritical>,
}

/// The undamped critical speed map: at each bearing stiffness, every bearing isotropic
/// ([`with_isotropic_bearings`]), the mean mesh coupling of the gear pair, the lowest
/// `count` lateral synchronous critical speeds.
pub fn critical_speed_map(
    spec: &RotorSpec,
    stiffnesses: &[f64],
    count: usize,
) -> Result<Vec<MapPoint>, MapError> {
    stiffnesses
        .iter()
        .map(|&k_b| {
            let model = RotorModel::new(&with_isotropic_bearings(spec, k_b))?;
            let km = model.mean_mesh_stiffness();
            let speeds = synchronous_critical_speeds(&model, Some(km.as_ref()))?
                .into_iter()
                .filter(|c| c.kind == ModeKind::Lateral)
                .take(count)
                .collect();
            Ok(MapPoint {
                bearing_stiffness: k_b,
                speeds,
            })
        })
        .collect()
}
