//! Modal analysis: undamped modes at rest, complex (gyroscopic, damped) modes at speed,
//! whirl classification and Campbell data.
//!
//! At rest: K φ = ω² M φ, reduced to a standard symmetric problem with the Cholesky factor
//! M = L Lᵀ (K̃ = L⁻¹ K L⁻ᵀ). At speed: M q̈ + (C + ΩG) q̇ + K q = 0 is written in the
//! mass-normalised modal coordinates η of the at-rest problem (q = Φ η, ΦᵀKΦ = Λ) with the
//! state (Λ^½ η, η̇), whose matrix [[0, Λ^½], [−Λ^½, −Φᵀ(C + ΩG)Φ]] is real skew-symmetric
//! when C = 0: the undamped gyroscopic eigenvalues come out purely imaginary to round-off.
//!
//! Rigid-body modes (free motions that the supports allow) are those with
//! ω² ≤ 1e-12 · ω²_max (ω ≤ 1e-6 ω_max; round-off puts them near 1e-8 ω_max).

use faer::{Mat, MatRef, Side, c64};

use crate::dof::{self, NODE_DOF};
use crate::error::AnalysisError;
use crate::structure::RotorModel;

/// The largest full model the dense modal analyses take (they are O(n³)): 780 DOF, 64
/// elements per shaft. Larger models are analysed in a reduced basis.
pub const DENSE_MODAL_DOF: usize = 780;

/// Relative threshold on ω² below which a mode counts as a rigid-body mode.
pub const RIGID_REL: f64 = 1e-12;

/// Undamped modes of (M, K): ascending ω² and mass-normalised shapes (columns of Φ).
#[derive(Debug, Clone)]
pub struct UndampedModes {
    /// Eigenvalues ω² [rad²/s²], ascending, rigid-body ones included.
    pub omega2: Vec<f64>,
    /// Mass-normalised mode shapes Φ (n × n), ΦᵀMΦ = I.
    pub shapes: Mat<f64>,
    /// Number of leading rigid-body modes.
    pub rigid: usize,
}

impl UndampedModes {
    /// Natural frequencies \[Hz\] of the elastic modes (rigid-body modes excluded).
    pub fn frequencies_hz(&self) -> Vec<f64> {
        self.omega2[self.rigid..]
            .iter()
            .map(|w2| w2.sqrt() / (2.0 * std::f64::consts::PI))
            .collect()
    }
}

/// Solve K φ = ω² M φ for symmetric K and symmetric positive definite M.
///
/// Both matrices are first scaled by D = diag(M)^-½ (so that translations and rotations,
/// whose masses differ by r²/4, enter the Cholesky factor with unit diagonals), which keeps
/// the factor well conditioned for short, stubby elements.
pub fn undamped_modes(m: MatRef<f64>, k: MatRef<f64>) -> Result<UndampedModes, AnalysisError> {
    let n = m.nrows();
    let d: Vec<f64> = (0..n)
        .map(|i| {
            let mii = m[(i, i)];
            if mii > 0.0 { 1.0 / mii.sqrt() } else { 1.0 }
        })
        .collect();
    let ms = Mat::from_fn(n, n, |i, j| d[i] * m[(i, j)] * d[j]);
    let ks = Mat::from_fn(n, n, |i, j| d[i] * k[(i, j)] * d[j]);
    let llt = ms
        .llt(Side::Lower)
        .map_err(|_| AnalysisError::MassNotPositiveDefinite)?;
    let l = llt.L();
    // K̃ = L⁻¹ K̂ L⁻ᵀ, formed as L⁻¹ (L⁻¹ K̂)ᵀ using the symmetry of K̂.
    let mut x = ks;
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut kt = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(kt.as_mut());
    for j in 0..n {
        for i in 0..j {
            let s = 0.5 * (kt[(i, j)] + kt[(j, i)]);
            kt[(i, j)] = s;
            kt[(j, i)] = s;
        }
    }
    let (omega2, mut shapes) = symmetric_eigen(&kt)?;
    // Φ = D L⁻ᵀ U.
    l.transpose()
        .solve_upper_triangular_in_place(shapes.as_mut());
    for j in 0..n {
        for (i, di) in d.iter().enumerate() {
            shapes[(i, j)] *= di;
        }
    }
    let max = omega2.iter().fold(0.0_f64, |a, &b| a.max(b.abs()));
    let rigid = omega2
        .iter()
        .take_while(|&&w2| w2 <= RIGID_REL * max)
        .count();
    Ok(UndampedModes {
        omega2,
        shapes,
        rigid,
    })
}

/// Eigen-decomposition of a symmetric matrix, ascending. faer's divide-and-conquer result
/// is checked by its residual ‖A U − U Λ‖ (faer 0.24's `self_adjoint_eigen` returns wrong
/// pairs for some of our stiff, short-element matrices while its eigenvalue-only path is
/// right); a failed check falls back to nalgebra's implicit-QR `SymmetricEigen`.
fn symmetric_eigen(a: &Mat<f64>) -> Result<(Vec<f64>, Mat<f64>), AnalysisError> {
    finite(a)?;
    let n = a.nrows();
    let norm = (0..n)
        .map(|j| (0..n).map(|i| a[(i, j)].abs()).sum::<f64>())
        .fold(0.0, f64::max);
    if let Ok(evd) = a.self_adjoint_eigen(Side::Lower) {
        let u = evd.U();
        let values: Vec<f64> = (0..n).map(|i| evd.S()[i]).collect();
        let au = a * u;
        let residual = (0..n)
            .flat_map(|j| (0..n).map(move |i| (i, j)))
            .map(|(i, j)| (au[(i, j)] - u[(i, j)] * values[j]).abs())
            .fold(0.0, f64::max);
        if residual <= 1e3 * f64::EPSILON * norm * (n as f64).sqrt() {
            return Ok((values, u.to_owned()));
        }
    }
    let na = nalgebra::DMatrix::from_fn(n, n, |i, j| a[(i, j)]);
    let eig = nalgebra::SymmetricEigen::new(na);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let values = order.iter().map(|&i| eig.eigenvalues[i]).collect();
    let vectors = Mat::from_fn(n, n, |i, j| eig.eigenvectors[(i, order[j])]);
    Ok((values, vectors))
}

/// Refuse a matrix with a NaN, infinite or absurdly large entry (> 1e100, e.g. from an
/// absurd speed): faer's eigen-solvers panic on overflow instead of failing.
fn finite(a: &Mat<f64>) -> Result<(), AnalysisError> {
    let ok = (0..a.ncols()).all(|j| (0..a.nrows()).all(|i| a[(i, j)].abs() <= 1e100));
    if ok {
        Ok(())
    } else {
        Err(AnalysisError::EigenSolver(
            "the matrices have non-finite entries (absurd speed, stiffness or mass?)".into(),
        ))
    }
}

/// Direction of a lateral mode's orbit relative to the spin of its shaft.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Whirl {
    /// Orbit in the sense of the shaft's spin.
    Forward,
    /// Orbit against the spin.
    Backward,
    /// Straight-line orbit (e.g. anisotropic supports at rest).
    Planar,
}

/// What a mode mostly moves (by its kinetic-energy share on the diagonal of M).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeKind {
    Lateral,
    Torsional,
    Axial,
}

/// A complex mode at speed.
#[derive(Debug, Clone)]
pub struct SpeedMode {
    /// Damped natural frequency Im(s)/2π \[Hz\].
    pub frequency_hz: f64,
    /// Damping ratio −Re(s)/|s| [-].
    pub damping_ratio: f64,
    pub kind: ModeKind,
    /// Whirl of the node that moves most laterally (lateral modes only).
    pub whirl: Option<Whirl>,
    /// 1-based node that moves most laterally.
    pub node: usize,
    /// Complex displacement shape q (n entries).
    pub shape: Vec<c64>,
}

/// Complex modes of M q̈ + D q̇ + K q = 0 with D = C + ΩG, sorted by frequency; rigid-body
/// and overdamped roots are dropped. `spin_sign(dof)` gives the sign of the spin of the
/// shaft a DOF belongs to (for the whirl direction).
pub fn complex_modes(
    m: MatRef<f64>,
    k: MatRef<f64>,
    d: MatRef<f64>,
    spin_sign: impl Fn(usize) -> f64,
) -> Result<Vec<SpeedMode>, AnalysisError> {
    let base = undamped_modes(m, k)?;
    let n = m.nrows();
    let phi = base.shapes.as_ref();
    let dt = phi.transpose() * d * phi;
    let sqrt_l: Vec<f64> = base.omega2.iter().map(|w2| w2.max(0.0).sqrt()).collect();
    let mut a = Mat::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = sqrt_l[i];
        a[(n + i, i)] = -sqrt_l[i];
        for j in 0..n {
            a[(n + i, n + j)] = -dt[(i, j)];
        }
    }
    // faer's eigen-solver indexes out of bounds on non-finite input: refuse it here.
    finite(&a)?;
    let evd = a
        .eigen()
        .map_err(|e| AnalysisError::EigenSolver(format!("{e:?}")))?;
    let s_all: Vec<c64> = (0..2 * n).map(|i| evd.S()[i]).collect();
    let s_max = s_all.iter().fold(0.0_f64, |acc, s| acc.max(s.norm()));
    let mdiag: Vec<f64> = (0..n).map(|i| m[(i, i)]).collect();
    let mut modes = Vec::new();
    for (col, &s) in s_all.iter().enumerate() {
        if s.im <= 0.0 || s.norm() <= RIGID_REL.sqrt() * s_max {
            continue;
        }
        // η = b / s with b the velocity half of the state eigenvector; q = Φ η.
        let eta: Vec<c64> = (0..n).map(|i| evd.U()[(n + i, col)] / s).collect();
        let shape: Vec<c64> = (0..n)
            .map(|r| (0..n).fold(c64::new(0.0, 0.0), |acc, j| acc + eta[j] * phi[(r, j)]))
            .collect();
        modes.push(classify(s, shape, &mdiag, &spin_sign));
    }
    modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
    Ok(modes)
}

/// What a mode shape mostly moves: the largest of its lateral, torsional and axial
/// kinetic-energy shares Σ |q_i|²·M_ii, from the squared amplitudes `amplitude2[i]` = |q_i|²
/// of each DOF (model order) and the mass diagonal `mdiag`.
pub fn mode_kind(amplitude2: &[f64], mdiag: &[f64]) -> ModeKind {
    let mut energy = [0.0; 3];
    for (i, (a2, m)) in amplitude2.iter().zip(mdiag).enumerate() {
        let e = a2 * m;
        match i % NODE_DOF {
            dof::X => energy[2] += e,
            dof::THETA_X => energy[1] += e,
            _ => energy[0] += e,
        }
    }
    if energy[0] >= energy[1] && energy[0] >= energy[2] {
        ModeKind::Lateral
    } else if energy[1] >= energy[2] {
        ModeKind::Torsional
    } else {
        ModeKind::Axial
    }
}

/// The mode of eigenvalue `s` with the model-order shape `shape`: its frequency, damping
/// ratio, kind and whirl (`mdiag` the mass diagonal, `spin_sign` as for [`complex_modes`]).
pub fn classify(
    s: c64,
    shape: Vec<c64>,
    mdiag: &[f64],
    spin_sign: &impl Fn(usize) -> f64,
) -> SpeedMode {
    let amplitude2: Vec<f64> = shape.iter().map(|q| q.norm_sqr()).collect();
    let kind = mode_kind(&amplitude2, mdiag);
    let nodes = shape.len() / NODE_DOF;
    let amp = |node0: usize| {
        shape[NODE_DOF * node0 + dof::Y].norm_sqr() + shape[NODE_DOF * node0 + dof::Z].norm_sqr()
    };
    let top = (0..nodes)
        .max_by(|&a, &b| amp(a).total_cmp(&amp(b)))
        .unwrap_or(0);
    let whirl = (kind == ModeKind::Lateral).then(|| {
        let y = shape[NODE_DOF * top + dof::Y];
        let z = shape[NODE_DOF * top + dof::Z];
        // Orbit y = Re(Y e^{iωt}), z = Re(Z e^{iωt}): y ż − z ẏ = −ω Im(Ȳ Z) (> 0: +x sense).
        let sense = -(y.conj() * z).im * spin_sign(NODE_DOF * top);
        if sense.abs() <= 1e-6 * amp(top) {
            Whirl::Planar
        } else if sense > 0.0 {
            Whirl::Forward
        } else {
            Whirl::Backward
        }
    });
    SpeedMode {
        frequency_hz: s.im / (2.0 * std::f64::consts::PI),
        damping_ratio: -s.re / s.norm(),
        kind,
        whirl,
        node: top + 1,
        shape,
    }
}

/// Logarithmic decrement δ = 2πζ/√(1 − ζ²) of a mode with damping ratio ζ < 1 [-]: the
/// logarithm of the ratio of two successive peaks of its free decay.
pub fn log_decrement(zeta: f64) -> f64 {
    2.0 * std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt()
}

impl SpeedMode {
    /// Logarithmic decrement of the mode [-] ([`log_decrement`]).
    pub fn log_decrement(&self) -> f64 {
        log_decrement(self.damping_ratio)
    }
}

/// Modes of a rotor at driver speed `omega` [rad/s] (undamped if `damping` is None).
/// `extra_stiffness` adds e.g. the mean mesh coupling to the constant structure.
pub fn rotor_modes_at_speed(
    model: &RotorModel,
    omega: f64,
    extra_stiffness: Option<MatRef<f64>>,
    damping: Option<MatRef<f64>>,
) -> Result<Vec<SpeedMode>, AnalysisError> {
    if !omega.is_finite() {
        return Err(AnalysisError::Invalid {
            field: "omega",
            value: omega,
            reason: "speed must be finite",
        });
    }
    let k = match extra_stiffness {
        Some(e) => &model.stiffness + e,
        None => model.stiffness.clone(),
    };
    let mut d = &model.gyroscopic * faer::Scale(omega);
    if let Some(c) = damping {
        d += c;
    }
    let sign = |dof: usize| {
        let r =
            model.spec.speed_ratio(model.shaft_of_dof(dof)) * if omega < 0.0 { -1.0 } else { 1.0 };
        if r < 0.0 { -1.0 } else { 1.0 }
    };
    complex_modes(model.mass.as_ref(), k.as_ref(), d.as_ref(), sign)
}

/// One speed of a Campbell diagram: the first modes' frequencies, kinds and whirls.
#[derive(Debug, Clone)]
pub struct CampbellPoint {
    /// Driver speed \[rpm\].
    pub speed_rpm: f64,
    /// (frequency \[Hz\], kind, whirl) of the lowest modes, ascending.
    pub modes: Vec<(f64, ModeKind, Option<Whirl>)>,
}

/// Campbell data: the lowest `count` modes at each driver speed \[rpm\].
pub fn campbell(
    model: &RotorModel,
    speeds_rpm: &[f64],
    count: usize,
    extra_stiffness: Option<MatRef<f64>>,
) -> Result<Vec<CampbellPoint>, AnalysisError> {
    speeds_rpm
        .iter()
        .map(|&rpm| {
            let omega = rpm * std::f64::consts::PI / 30.0;
            let modes = rotor_modes_at_speed(model, omega, extra_stiffness, None)?;
            Ok(CampbellPoint {
                speed_rpm: rpm,
                modes: modes
                    .iter()
                    .take(count)
                    .map(|m| (m.frequency_hz, m.kind, m.whirl))
                    .collect(),
            })
        })
        .collect()
}

/// A speed at which an excitation of `order` × the driver speed meets a natural frequency.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CriticalSpeed {
    /// Driver speed \[rpm\].
    pub speed_rpm: f64,
    /// The natural frequency there \[Hz\] (= order·rpm/60).
    pub frequency_hz: f64,
    pub kind: ModeKind,
    pub whirl: Option<Whirl>,
}

/// Critical speeds in `[rpm_lo, rpm_hi]` for an excitation at `order` × the driver speed
/// (1 = unbalance, z1 = mesh), among the lowest `count` modes. Each sorted frequency curve
/// f_i(Ω) is continuous, so its crossings with the line order·Ω/60 are bracketed on a grid
/// of `grid` speeds and refined by bisection to 1e-6 relative.
pub fn critical_speeds(
    model: &RotorModel,
    extra_stiffness: Option<MatRef<f64>>,
    (rpm_lo, rpm_hi): (f64, f64),
    order: f64,
    count: usize,
    grid: usize,
) -> Result<Vec<CriticalSpeed>, AnalysisError> {
    if !(rpm_lo.is_finite() && rpm_hi > rpm_lo && order > 0.0 && grid >= 2) {
        return Err(AnalysisError::Invalid {
            field: "critical_speeds range",
            value: rpm_hi,
            reason: "needs finite rpm_lo < rpm_hi, order > 0 and grid >= 2",
        });
    }
    let freqs = |rpm: f64| -> Result<Vec<SpeedMode>, AnalysisError> {
        rotor_modes_at_speed(
            model,
            rpm * std::f64::consts::PI / 30.0,
            extra_stiffness,
            None,
        )
    };
    let gap = |modes: &[SpeedMode], i: usize, rpm: f64| {
        modes.get(i).map(|m| m.frequency_hz - order * rpm / 60.0)
    };
    let speeds: Vec<f64> = (0..grid)
        .map(|k| rpm_lo + (rpm_hi - rpm_lo) * k as f64 / (grid - 1) as f64)
        .collect();
    let at: Vec<Vec<SpeedMode>> = speeds.iter().map(|&r| freqs(r)).collect::<Result<_, _>>()?;
    let mut out = Vec::new();
    for i in 0..count {
        for k in 0..grid - 1 {
            let (Some(g0), Some(g1)) =
                (gap(&at[k], i, speeds[k]), gap(&at[k + 1], i, speeds[k + 1]))
            else {
                continue;
            };
            if g0 == 0.0 || g0.signum() == g1.signum() {
                continue;
            }
            let (mut a, mut b, mut ga) = (speeds[k], speeds[k + 1], g0);
            let mut modes = at[k].clone();
            while (b - a) > 1e-6 * b {
                let mid = 0.5 * (a + b);
                modes = freqs(mid)?;
                let Some(gm) = gap(&modes, i, mid) else { break };
                if gm.signum() == ga.signum() {
                    (a, ga) = (mid, gm);
                } else {
                    b = mid;
                }
            }
            let rpm = 0.5 * (a + b);
            let m = &modes[i];
            out.push(CriticalSpeed {
                speed_rpm: rpm,
                frequency_hz: order * rpm / 60.0,
                kind: m.kind,
                whirl: m.whirl,
            });
        }
    }
    out.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
    Ok(out)
}
