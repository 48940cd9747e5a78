//! Unpivoted band LU factors regrouped as a block-tridiagonal LU, so that the solve's
//! dependency chain advances a block at a time (the shaft chains: 4 × 4 node blocks for the
//! lateral DOFs, 1 × 1 for axial and torsion).

/// Largest block size of the block-tridiagonal kernels.
const MAX_BLOCK: usize = 8;

/// A no-pivot band LU regrouped as a block-tridiagonal LU with B × B blocks, A = L′U′ with
/// L′ unit block lower bidiagonal and U′ block upper bidiagonal (Golub & Van Loan §4.5.1):
/// the solve is y_k = b_k − L_k y_{k−1}, x_k = S_k⁻¹ y_k − W_k x_{k+1} with
/// L_k = L′_{k,k−1}, S_k = U′_kk, W_k = S_k⁻¹ U′_{k,k+1}. The dependency chain is one
/// B × B product per block instead of one row per row, and B = 1 is the Thomas algorithm.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct BlockTri {
    /// Block size B.
    pub(super) b: usize,
    /// Number of blocks.
    pub(super) nb: usize,
    /// Per block k: L_k, S_k⁻¹, W_k, each B × B column-major (L_0 = W_{nb−1} = 0).
    data: Vec<f64>,
}

/// Inverse of a triangular B × B matrix (column-major, `lower` with a unit diagonal).
fn tri_inverse(t: &[f64], b: usize, lower: bool) -> Vec<f64> {
    let mut inv = vec![0.0; b * b];
    for c in 0..b {
        // Solve T x = e_c by substitution.
        let mut x = vec![0.0; b];
        x[c] = 1.0;
        let rows: Vec<usize> = if lower {
            (0..b).collect()
        } else {
            (0..b).rev().collect()
        };
        for &i in &rows {
            let mut s = x[i];
            for j in 0..b {
                let inside = if lower { j < i } else { j > i };
                if inside {
                    s -= t[j * b + i] * x[j];
                }
            }
            x[i] = if lower { s } else { s / t[i * b + i] };
        }
        inv[c * b..(c + 1) * b].copy_from_slice(&x);
    }
    inv
}

/// Product of two B × B column-major matrices.
fn mat_mul(p: &[f64], q: &[f64], b: usize) -> Vec<f64> {
    let mut r = vec![0.0; b * b];
    for j in 0..b {
        for k in 0..b {
            for i in 0..b {
                r[j * b + i] += p[k * b + i] * q[j * b + k];
            }
        }
    }
    r
}

impl BlockTri {
    /// The block form of a no-pivot band LU of size n with (kl, ku) bands, given as its
    /// column-major factors (`ld` entries per column, the layout of the parent module's
    /// docs), with the smallest block size for which L and U are block bidiagonal and which
    /// divides n; `None` if none up to [`MAX_BLOCK`] does.
    pub(super) fn from_lu(
        (n, kl, ku): (usize, usize, usize),
        ld: usize,
        factors: &[f64],
    ) -> Option<Self> {
        let kv = kl + ku;
        let l = |i: usize, j: usize| {
            if i == j {
                1.0
            } else if i > j && i - j <= kl {
                factors[j * ld + kv + i - j]
            } else {
                0.0
            }
        };
        let u = |i: usize, j: usize| {
            if j >= i && j - i <= ku {
                factors[j * ld + kv + i - j]
            } else {
                0.0
            }
        };
        let fits = |b: usize| {
            n % b == 0
                && (0..n).all(|j| {
                    (j + 1..=(j + kl).min(n - 1)).all(|i| i / b <= j / b + 1 || l(i, j) == 0.0)
                        && (j.saturating_sub(ku)..j).all(|i| j / b <= i / b + 1 || u(i, j) == 0.0)
                })
        };
        let b = (1..=MAX_BLOCK.min(n.max(1))).find(|&b| fits(b))?;
        let nb = n / b;
        let block = |g: &dyn Fn(usize, usize) -> f64, r0: usize, c0: usize| -> Vec<f64> {
            (0..b * b).map(|e| g(r0 + e % b, c0 + e / b)).collect()
        };
        let mut data = Vec::with_capacity(3 * b * b * nb);
        let mut linv_prev = Vec::new();
        for k in 0..nb {
            let r0 = k * b;
            let linv = tri_inverse(&block(&l, r0, r0), b, true);
            let uinv = tri_inverse(&block(&u, r0, r0), b, false);
            if k == 0 {
                data.extend(std::iter::repeat_n(0.0, b * b));
            } else {
                data.extend(mat_mul(&block(&l, r0, r0 - b), &linv_prev, b));
            }
            data.extend(mat_mul(&uinv, &linv, b));
            if k + 1 == nb {
                data.extend(std::iter::repeat_n(0.0, b * b));
            } else {
                data.extend(mat_mul(&uinv, &block(&u, r0, r0 + b), b));
            }
            linv_prev = linv;
        }
        Some(BlockTri { b, nb, data })
    }

    /// y_k = b_k − L_k y_{k−1} for one block k ≥ 1 (b holds y up to block k − 1).
    #[inline(always)]
    pub(super) fn forward(&self, k: usize, b: &mut [f64]) {
        match self.b {
            1 => tri_forward::<1>(&self.data, k, b),
            2 => tri_forward::<2>(&self.data, k, b),
            3 => tri_forward::<3>(&self.data, k, b),
            4 => tri_forward::<4>(&self.data, k, b),
            5 => tri_forward::<5>(&self.data, k, b),
            6 => tri_forward::<6>(&self.data, k, b),
            7 => tri_forward::<7>(&self.data, k, b),
            _ => tri_forward::<MAX_BLOCK>(&self.data, k, b),
        }
    }

    /// x_k = S_k⁻¹ y_k − W_k x_{k+1} for one block (b holds x from block k + 1 on).
    #[inline(always)]
    pub(super) fn backward(&self, k: usize, b: &mut [f64]) {
        let last = k + 1 == self.nb;
        match self.b {
            1 => tri_backward::<1>(&self.data, k, last, b),
            2 => tri_backward::<2>(&self.data, k, last, b),
            3 => tri_backward::<3>(&self.data, k, last, b),
            4 => tri_backward::<4>(&self.data, k, last, b),
            5 => tri_backward::<5>(&self.data, k, last, b),
            6 => tri_backward::<6>(&self.data, k, last, b),
            7 => tri_backward::<7>(&self.data, k, last, b),
            _ => tri_backward::<MAX_BLOCK>(&self.data, k, last, b),
        }
    }
}

#[inline(always)]
fn tri_forward<const B: usize>(data: &[f64], k: usize, b: &mut [f64]) {
    let m = &data[3 * B * B * k..][..B * B];
    let (head, tail) = b.split_at_mut(B * k);
    let prev: &[f64; B] = head[B * (k - 1)..].try_into().expect("block");
    let cur: &mut [f64; B] = (&mut tail[..B]).try_into().expect("block");
    for j in 0..B {
        for i in 0..B {
            cur[i] -= m[j * B + i] * prev[j];
        }
    }
}

#[inline(always)]
fn tri_backward<const B: usize>(data: &[f64], k: usize, last: bool, b: &mut [f64]) {
    let d = &data[3 * B * B * k..][..3 * B * B];
    let (head, tail) = b.split_at_mut(B * (k + 1));
    let cur: &mut [f64; B] = (&mut head[B * k..]).try_into().expect("block");
    let mut acc = [0.0; B];
    for j in 0..B {
        for i in 0..B {
            acc[i] += d[B * B + j * B + i] * cur[j];
        }
    }
    if !last {
        let next: &[f64; B] = tail[..B].try_into().expect("block");
        for j in 0..B {
            for i in 0..B {
                acc[i] -= d[2 * B * B + j * B + i] * next[j];
            }
        }
    }
    *cur = acc;
}
