//! Modal reduction of the constant structure: modal truncation plus residual flexibility
//! (a Ritz basis of the lowest modes augmented by static attachment vectors; Craig &
//! Kurdila, *Fundamentals of Structural Dynamics*, §17.3; Dickens, Nakagawa & Wittbrodt,
//! "A critique of mode acceleration and modal truncation augmentation methods", JSV 1997).
//!
//! q ≈ T η with T (n × r) orthonormal in M0 and orthogonal in K_ref = K0 + k̄_n v vᵀ
//! (the constant structure with the mean mesh): TᵀM0T = I, TᵀK_refT = diag(ω̃²). T spans
//! - the lowest `modes` eigenvectors of K_ref φ = ω² M0 φ (subspace iteration with
//!   shift-invert on the block-banded factorization, Bathe, *Finite Element Procedures*,
//!   §11.6), and
//! - the static responses K_ref⁻¹ e_j to unit loads at the attachment DOFs (where the
//!   model applies loads or reads forces), M0-orthogonalized against the modes.
//!
//! Why not Craig–Bampton: its interface DOFs stay physical coordinates (6 per interface
//! node), the reduced mass is full and larger for the same accuracy, while here every
//! load the model applies (drive torque, mesh force along v, eccentric forces at the
//! gears) lies in the span of the attachment vectors: the static response is exact and
//! the reduced mass is the identity.
//!
//! Everything is in the solver's DOF order (that of the block bands, `solver/banded/`).

use nalgebra::{DMatrix, SymmetricEigen};

#[cfg(test)]
mod tests;

use crate::error::AnalysisError;
use crate::solver::banded::{BlockBand, BlockBandLu};
use crate::solver::kernels::{axpy, dot};

/// Shift σ of the factorized operator K_ref − σ M0 [rad²/s²]: −(2π · 1 Hz)², so that rigid
/// modes (e.g. a free torsion) do not make it singular.
const SHIFT: f64 = -4.0 * std::f64::consts::PI * std::f64::consts::PI;

/// Subspace iterations at most before the modes count as not converged.
const MAX_ITERATIONS: usize = 300;

/// An attachment vector whose M0-norm drops below this fraction on orthogonalization is
/// already in the span and is dropped.
const DEPENDENT: f64 = 1e-8;

/// In the iteration, (K − σM)⁻¹ scales high-mode content by ω²_low/ω²_high ≈ 1e-9 or less:
/// only a column below this fraction is replaced by a fresh random one.
const ITERATION_DEPENDENT: f64 = 1e-14;

/// Largest relative residual ‖K_ref φ − ω² M0 φ‖ / ‖K_ref φ‖ of the wanted modes at
/// which the iteration stops.
const TOLERANCE: f64 = 1e-9;

/// The constant structure of the rotor, block-banded in solver order.
pub struct Structure<'a> {
    /// Number of DOFs n.
    pub n: usize,
    /// Mass (with the constant eccentric masses).
    pub m0: &'a BlockBand,
    /// Stiffness without the mesh.
    pub k0: &'a BlockBand,
    /// Mesh: (solver indices, projection vector v, mean normal stiffness k̄_n [N/m]).
    pub mesh: Option<(&'a [usize], &'a [f64], f64)>,
}

/// The reduction basis and its Ritz values.
#[derive(Debug, Clone)]
pub struct ReductionBasis {
    /// T, n × r column-major (solver order).
    pub t: Vec<f64>,
    pub n: usize,
    pub r: usize,
    /// TᵀK_refT = diag(omega2) [rad²/s²], ascending.
    pub omega2: Vec<f64>,
    /// Modes requested and attachment vectors kept.
    pub modes: usize,
    pub attachments: usize,
    /// Largest relative residual ‖K_ref φ − ω² M0 φ‖ / ‖K_ref φ‖ of the wanted modes.
    pub residual: f64,
    /// Subspace iterations used.
    pub iterations: usize,
}

impl ReductionBasis {
    /// Column j of T.
    pub fn column(&self, j: usize) -> &[f64] {
        &self.t[j * self.n..(j + 1) * self.n]
    }

    /// Row i of T (the reduced vector Tᵀ e_i).
    pub fn row(&self, i: usize) -> Vec<f64> {
        (0..self.r).map(|j| self.t[j * self.n + i]).collect()
    }
}

impl Structure<'_> {
    fn size(&self) -> usize {
        self.n
    }

    /// y = K_ref x.
    fn k_ref(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        self.k0.mul_add(1.0, x, y);
        if let Some((idx, v, k)) = self.mesh {
            let d: f64 = idx.iter().zip(v).map(|(&i, &vi)| vi * x[i]).sum();
            for (&i, &vi) in idx.iter().zip(v) {
                y[i] += k * d * vi;
            }
        }
    }

    /// y = M0 x.
    fn mass(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        self.m0.mul_add(1.0, x, y);
    }
}

/// (K_ref − σ M0)⁻¹: the banded LU of K0 − σ M0 and a Sherman–Morrison update for the
/// rank-one mesh term.
struct ShiftedSolver<'a> {
    lu: BlockBandLu,
    mesh: Option<MeshUpdate<'a>>,
}

/// Sherman–Morrison data of the mesh term k̄_n v vᵀ.
struct MeshUpdate<'a> {
    idx: &'a [usize],
    v: &'a [f64],
    k: f64,
    /// z = (K0 − σM0)⁻¹ v and 1 + k̄_n vᵀz.
    z: Vec<f64>,
    denom: f64,
}

impl<'a> ShiftedSolver<'a> {
    fn new(s: &Structure<'a>) -> Result<Self, AnalysisError> {
        let n = s.size();
        let mut a = s.k0.clone();
        a.add_scaled(-SHIFT, s.m0);
        let lu = a.lu().ok_or_else(|| {
            AnalysisError::EigenSolver("modal reduction: K − σM is singular".into())
        })?;
        let mesh = match s.mesh {
            Some((idx, v, k)) => {
                let mut z = vec![0.0; n];
                for (&i, &vi) in idx.iter().zip(v) {
                    z[i] = vi;
                }
                lu.solve_in_place(&mut z);
                let vz: f64 = idx.iter().zip(v).map(|(&i, &vi)| vi * z[i]).sum();
                Some(MeshUpdate {
                    idx,
                    v,
                    k,
                    z,
                    denom: 1.0 + k * vz,
                })
            }
            None => None,
        };
        Ok(ShiftedSolver { lu, mesh })
    }

    fn solve(&self, x: &mut [f64]) {
        self.lu.solve_in_place(x);
        if let Some(m) = &self.mesh {
            let vy: f64 = m.idx.iter().zip(m.v).map(|(&i, &vi)| vi * x[i]).sum();
            let c = m.k * vy / m.denom;
            for (xi, zi) in x.iter_mut().zip(&m.z) {
                *xi -= c * zi;
            }
        }
    }
}

/// Build the basis: the lowest `modes` modes plus the static responses to unit loads at
/// `attachments` (solver indices). With `modes + attachments ≥ n` the basis spans the
/// whole space (the reduction is then exact).
pub fn reduction_basis(
    s: &Structure<'_>,
    modes: usize,
    attachments: &[usize],
) -> Result<ReductionBasis, AnalysisError> {
    let n = s.size();
    if modes == 0 {
        return Err(AnalysisError::Invalid {
            field: "solver.reduction",
            value: 0.0,
            reason: "needs at least one mode",
        });
    }
    let solver = ShiftedSolver::new(s)?;
    let modes = modes.min(n);
    let p = (2 * modes + 10).min(n);
    let mut random = SplitMix64(0x9E37_79B9_7F4A_7C15);
    let mut x: Vec<f64> = (0..n * p).map(|_| random.next()).collect();
    let mut y = vec![0.0; n * p];
    let mut iterations = 0;
    let (mut kx, mut mx) = (vec![0.0; n], vec![0.0; n]);
    let residual = loop {
        iterations += 1;
        // Y = (K_ref − σM0)⁻¹ M0 X, then Rayleigh–Ritz on span(Y).
        for j in 0..p {
            s.mass(&x[j * n..(j + 1) * n], &mut y[j * n..(j + 1) * n]);
            solver.solve(&mut y[j * n..(j + 1) * n]);
        }
        let mut kept = m_orthonormalize(s, &mut y, n, p, &[], ITERATION_DEPENDENT)?;
        while kept < p {
            let (head, tail) = y.split_at_mut(kept * n);
            tail.iter_mut().for_each(|v| *v = random.next());
            kept += m_orthonormalize(s, tail, n, p - kept, head, ITERATION_DEPENDENT)?;
        }
        let (w2, rotated) = rayleigh_ritz(s, &y, n, p)?;
        x = rotated;
        let mut residual = 0.0f64;
        for (j, &l) in w2.iter().enumerate().take(modes) {
            let col = &x[j * n..(j + 1) * n];
            s.k_ref(col, &mut kx);
            s.mass(col, &mut mx);
            // ‖(K − λM)x‖ / ‖(K − σM)x‖: relative to the factorized operator, which a rigid
            // mode (K x = 0) does not make vanish.
            let (mut num, mut den) = (0.0, 0.0);
            for (a, b) in kx.iter().zip(&mx) {
                num += (a - l * b).powi(2);
                den += (a - SHIFT * b).powi(2);
            }
            residual = residual.max((num / den.max(f64::MIN_POSITIVE)).sqrt());
        }
        if residual <= TOLERANCE || p == n {
            break residual;
        }
        if iterations == MAX_ITERATIONS {
            return Err(AnalysisError::EigenSolver(format!(
                "modal reduction: the lowest {modes} modes did not converge in \
                 {MAX_ITERATIONS} subspace iterations (residual {residual:e})"
            )));
        }
    };
    // Basis = [modes, attachment responses], M0-orthonormalized, then diagonalized.
    let mut basis = x[..modes * n].to_vec();
    let mut extra = vec![0.0; attachments.len() * n];
    for (k, &i) in attachments.iter().enumerate() {
        let col = &mut extra[k * n..(k + 1) * n];
        col[i] = 1.0;
        solver.solve(col);
    }
    let kept = if modes < n {
        m_orthonormalize(s, &mut extra, n, attachments.len(), &basis, DEPENDENT)?
    } else {
        0
    };
    basis.extend_from_slice(&extra[..kept * n]);
    let r = modes + kept;
    let (omega2, t) = rayleigh_ritz(s, &basis, n, r)?;
    Ok(ReductionBasis {
        t,
        n,
        r,
        omega2,
        modes,
        attachments: kept,
        residual,
        iterations,
    })
}

/// M0-orthonormalize the `p` columns of `y` (n × p) against the M0-orthonormal columns
/// of `against` and among themselves (modified Gram–Schmidt, twice); columns that become
/// dependent are dropped and the kept ones packed to the front. Returns how many remain.
fn m_orthonormalize(
    s: &Structure<'_>,
    y: &mut [f64],
    n: usize,
    p: usize,
    against: &[f64],
    dependent: f64,
) -> Result<usize, AnalysisError> {
    let q = against.len() / n;
    // M0 times every column projected out (`against`, then the kept ones).
    let mut mb = vec![0.0; (q + p) * n];
    for k in 0..q {
        s.mass(&against[k * n..(k + 1) * n], &mut mb[k * n..(k + 1) * n]);
    }
    let mut mx = vec![0.0; n];
    let mut kept = 0;
    for j in 0..p {
        let mut col = y[j * n..(j + 1) * n].to_vec();
        s.mass(&col, &mut mx);
        let norm0 = dot(&col, &mx).max(0.0).sqrt();
        if !norm0.is_finite() {
            return Err(AnalysisError::EigenSolver(
                "modal reduction: non-finite basis vector".into(),
            ));
        }
        for _ in 0..2 {
            for k in 0..q + kept {
                let b = if k < q {
                    &against[k * n..(k + 1) * n]
                } else {
                    &y[(k - q) * n..(k - q + 1) * n]
                };
                let c = dot(&col, &mb[k * n..(k + 1) * n]);
                axpy(&mut col, b, -c);
            }
        }
        s.mass(&col, &mut mx);
        let norm = dot(&col, &mx).max(0.0).sqrt();
        if norm0 == 0.0 || norm <= dependent * norm0 {
            continue;
        }
        col.iter_mut().for_each(|v| *v /= norm);
        mx.iter_mut().for_each(|v| *v /= norm);
        y[kept * n..(kept + 1) * n].copy_from_slice(&col);
        mb[(q + kept) * n..(q + kept + 1) * n].copy_from_slice(&mx);
        kept += 1;
    }
    Ok(kept)
}

/// Rayleigh–Ritz on the M0-orthonormal columns of `y` (n × p): the Ritz values of K_ref,
/// ascending, and the rotated columns Y U.
fn rayleigh_ritz(
    s: &Structure<'_>,
    y: &[f64],
    n: usize,
    p: usize,
) -> Result<(Vec<f64>, Vec<f64>), AnalysisError> {
    let mut ky = vec![0.0; n * p];
    for j in 0..p {
        s.k_ref(&y[j * n..(j + 1) * n], &mut ky[j * n..(j + 1) * n]);
    }
    let kh = DMatrix::from_fn(p, p, |i, j| {
        0.5 * (dot(&y[i * n..(i + 1) * n], &ky[j * n..(j + 1) * n])
            + dot(&y[j * n..(j + 1) * n], &ky[i * n..(i + 1) * n]))
    });
    if kh.iter().any(|v| !v.is_finite()) {
        return Err(AnalysisError::EigenSolver(
            "modal reduction: non-finite reduced stiffness".into(),
        ));
    }
    let eig = SymmetricEigen::new(kh);
    let mut order: Vec<usize> = (0..p).collect();
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let values = order.iter().map(|&k| eig.eigenvalues[k]).collect();
    let mut out = vec![0.0; n * p];
    for (jo, &k) in order.iter().enumerate() {
        let col = &mut out[jo * n..(jo + 1) * n];
        for i in 0..p {
            axpy(col, &y[i * n..(i + 1) * n], eig.eigenvectors[(i, k)]);
        }
    }
    Ok((values, out))
}

/// SplitMix64 (Steele, Lea & Flood 2014): a deterministic start, uniform in [−½, ½).
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    }
}
