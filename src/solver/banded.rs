//! Banded matrices: storage, matrix–vector products and LU with partial pivoting
//! (LAPACK `dgbtrf`/`dgbtrs` algorithm, Golub & Van Loan §4.3). faer has dense and general
//! sparse factorizations but no banded one; the node-major numbering of each shaft makes
//! the effective Newmark matrix a narrow band, so this is the fast path's solver.
//!
//! [`BandMatrix`] storage, for the products: rows in chunks of `CHUNK` (4), each chunk
//! diagonal by diagonal; entry (i, j) with d = j + kl − i in 0..=kl + ku lives at
//! `(i / CHUNK)·w·CHUNK + d·CHUNK + i % CHUNK` (w = kl + ku + 1; out-of-range entries are
//! zero), so a chunk's output rows are sums of contiguous slices of x.
//!
//! LU factors: column-major, `ld = 2·kl + ku + 1` entries per column; entry (i, j) lives
//! at `j·ld + kl + ku + i − j` (the first kl rows hold the fill-in of partial pivoting).
//! Unpivoted factors of a block-tridiagonal band (the shaft chains: 4 × 4 node blocks for
//! the lateral DOFs, 1 × 1 for axial and torsion) are also regrouped per block
//! (`BlockTri`) so that the solve's dependency chain advances a block at a time.

use faer::MatRef;

/// Rows per chunk of the product storage.
const CHUNK: usize = 4;

/// o −= a·x over a fixed window.
#[inline(always)]
fn axpy<const W: usize>(o: &mut [f64], a: &[f64], x: f64) {
    let o: &mut [f64; W] = o.try_into().expect("window");
    let a: &[f64; W] = a.try_into().expect("window");
    for k in 0..W {
        o[k] -= a[k] * x;
    }
}

/// o −= a·x, with fixed-length kernels for the half-bandwidths of the shaft chains.
#[inline(always)]
fn axpy_dispatch(o: &mut [f64], a: &[f64], x: f64) {
    match o.len() {
        0 => {}
        1 => o[0] -= a[0] * x,
        7 => axpy::<7>(o, a, x),
        14 => axpy::<14>(o, a, x),
        _ => {
            for (o, a) in o.iter_mut().zip(a) {
                *o -= a * x;
            }
        }
    }
}

/// out[r] −= Σ_d a[d·CHUNK + r]·x[d + r] + b[d·CHUNK + r]·y[d + r] over one interior chunk
/// of rows of width W (x, y start at the chunk's first column).
#[inline(always)]
fn chunk_sub_mul2<const W: usize>(a: &[f64], b: &[f64], x: &[f64], y: &[f64], out: &mut [f64]) {
    let a = &a[..W * CHUNK];
    let b = &b[..W * CHUNK];
    let x = &x[..W + CHUNK - 1];
    let y = &y[..W + CHUNK - 1];
    let out: &mut [f64; CHUNK] = out.try_into().expect("chunk");
    let mut acc = [0.0; CHUNK];
    for d in 0..W {
        for r in 0..CHUNK {
            acc[r] += a[d * CHUNK + r] * x[d + r] + b[d * CHUNK + r] * y[d + r];
        }
    }
    for r in 0..CHUNK {
        out[r] -= acc[r];
    }
}

/// A square band matrix with kl sub- and ku super-diagonals.
#[derive(Debug, Clone, PartialEq)]
pub struct BandMatrix {
    n: usize,
    kl: usize,
    ku: usize,
    data: Vec<f64>,
}

impl BandMatrix {
    /// Zero band matrix.
    pub fn zeros(n: usize, kl: usize, ku: usize) -> Self {
        let w = kl + ku + 1;
        BandMatrix {
            n,
            kl,
            ku,
            data: vec![0.0; n.div_ceil(CHUNK) * w * CHUNK],
        }
    }

    /// Index of entry (i, j) inside the band.
    fn at(&self, i: usize, j: usize) -> usize {
        let w = self.kl + self.ku + 1;
        (i / CHUNK) * w * CHUNK + (j + self.kl - i) * CHUNK + i % CHUNK
    }

    /// Copy the band of a dense matrix; entries outside the band must be zero.
    pub fn from_dense(a: MatRef<f64>, kl: usize, ku: usize) -> Self {
        let n = a.nrows();
        let mut b = BandMatrix::zeros(n, kl, ku);
        for j in 0..n {
            for i in j.saturating_sub(ku)..(j + kl + 1).min(n) {
                let k = b.at(i, j);
                b.data[k] = a[(i, j)];
            }
        }
        b
    }

    /// Dimension n.
    pub fn size(&self) -> usize {
        self.n
    }

    /// Entry (i, j) (zero outside the band).
    pub fn get(&self, i: usize, j: usize) -> f64 {
        if i + self.ku < j || i > j + self.kl {
            0.0
        } else {
            self.data[self.at(i, j)]
        }
    }

    /// y += alpha·A·x.
    pub fn mul_add(&self, alpha: f64, x: &[f64], y: &mut [f64]) {
        let (n, kl) = (self.n, self.kl);
        for (i, yi) in y.iter_mut().enumerate().take(n) {
            let lo = i.saturating_sub(kl);
            let hi = (i + self.ku + 1).min(n);
            let s: f64 = (lo..hi).map(|j| self.data[self.at(i, j)] * x[j]).sum();
            *yi += alpha * s;
        }
    }

    /// out −= A·x + B·y for two band matrices of the same widths (one pass over both).
    pub fn sub_mul2(a: &BandMatrix, b: &BandMatrix, x: &[f64], y: &[f64], out: &mut [f64]) {
        debug_assert_eq!((a.n, a.kl, a.ku), (b.n, b.kl, b.ku));
        let n = a.n;
        let (x, y, out) = (&x[..n], &y[..n], &mut out[..n]);
        match a.kl + a.ku + 1 {
            15 => Self::sub_mul2_fixed::<15>(a, b, x, y, out),
            3 => Self::sub_mul2_fixed::<3>(a, b, x, y, out),
            _ => Self::sub_mul2_any(a, b, x, y, out),
        }
    }

    /// [`Self::sub_mul2`] for band width W: edge chunks run the same kernel on copies of
    /// x and y padded with zeros (their matrix entries outside the matrix are zero).
    fn sub_mul2_fixed<const W: usize>(
        a: &BandMatrix,
        b: &BandMatrix,
        x: &[f64],
        y: &[f64],
        out: &mut [f64],
    ) {
        const PAD: usize = 32;
        assert!(W + CHUNK - 1 <= PAD);
        let (n, kl, ku) = (a.n, a.kl, a.ku);
        let chunks = a
            .data
            .chunks_exact(W * CHUNK)
            .zip(b.data.chunks_exact(W * CHUNK));
        for (c, (ca, cb)) in chunks.enumerate() {
            let i0 = c * CHUNK;
            if i0 >= kl && i0 + CHUNK + ku <= n {
                // All columns i0 − kl .. i0 + CHUNK + ku exist.
                let (xs, ys) = (&x[i0 - kl..], &y[i0 - kl..]);
                chunk_sub_mul2::<W>(ca, cb, xs, ys, &mut out[i0..i0 + CHUNK]);
            } else {
                let (mut xs, mut ys) = ([0.0; PAD], [0.0; PAD]);
                for t in 0..W + CHUNK - 1 {
                    if let Some(j) = (i0 + t).checked_sub(kl).filter(|&j| j < n) {
                        xs[t] = x[j];
                        ys[t] = y[j];
                    }
                }
                let rows = i0..(i0 + CHUNK).min(n);
                let mut o = [0.0; CHUNK];
                o[..rows.len()].copy_from_slice(&out[rows.clone()]);
                chunk_sub_mul2::<W>(ca, cb, &xs, &ys, &mut o);
                out[rows.clone()].copy_from_slice(&o[..rows.len()]);
            }
        }
    }

    /// [`Self::sub_mul2`] for any band width.
    fn sub_mul2_any(a: &BandMatrix, b: &BandMatrix, x: &[f64], y: &[f64], out: &mut [f64]) {
        let (n, kl, ku) = (a.n, a.kl, a.ku);
        let w = kl + ku + 1;
        let chunks = a
            .data
            .chunks_exact(w * CHUNK)
            .zip(b.data.chunks_exact(w * CHUNK));
        for (c, (ca, cb)) in chunks.enumerate() {
            let i0 = c * CHUNK;
            let rows = i0..(i0 + CHUNK).min(n);
            for (r, (i, o)) in rows.clone().zip(&mut out[rows]).enumerate() {
                let lo = i.saturating_sub(kl);
                let hi = (i + ku + 1).min(n);
                let s: f64 = (lo..hi)
                    .map(|j| {
                        let d = j + kl - i;
                        ca[d * CHUNK + r] * x[j] + cb[d * CHUNK + r] * y[j]
                    })
                    .sum();
                *o -= s;
            }
        }
    }

    /// self += alpha·other (same band widths).
    pub fn add_scaled(&mut self, alpha: f64, other: &BandMatrix) {
        assert_eq!((self.n, self.kl, self.ku), (other.n, other.kl, other.ku));
        for (a, b) in self.data.iter_mut().zip(&other.data) {
            *a += alpha * b;
        }
    }

    /// LU factorization; `None` if a pivot is zero or not finite. Without pivoting (for
    /// the dominantly positive definite Newmark matrices) U keeps ku super-diagonals and
    /// the solve is cheaper; if a multiplier exceeds 1e3 in magnitude the factorization is
    /// redone with partial pivoting (LAPACK dgbtrf's algorithm), whose U has kl + ku.
    pub fn lu(self) -> Option<BandLu> {
        match Factors::new(&self).factor(false) {
            Some(lu) if lu.growth <= 1e3 => Some(lu),
            _ => Factors::new(&self).factor(true),
        }
    }
}

/// Column-major band storage with room for the fill-in of pivoting (module docs).
#[derive(Debug, Clone, PartialEq)]
struct Factors {
    n: usize,
    kl: usize,
    ku: usize,
    ld: usize,
    data: Vec<f64>,
}

impl Factors {
    fn new(a: &BandMatrix) -> Self {
        let (n, kl, ku) = (a.n, a.kl, a.ku);
        let ld = 2 * kl + ku + 1;
        let mut data = vec![0.0; ld * n];
        for j in 0..n {
            for i in j.saturating_sub(ku)..(j + kl + 1).min(n) {
                data[j * ld + kl + ku + i - j] = a.data[a.at(i, j)];
            }
        }
        Factors {
            n,
            kl,
            ku,
            ld,
            data,
        }
    }

    fn factor(mut self, pivot: bool) -> Option<BandLu> {
        let (n, kl, ku, ld) = (self.n, self.kl, self.ku, self.ld);
        let kv = kl + ku;
        let at = |i: usize, j: usize| j * ld + kv + i - j;
        let mut piv = vec![0usize; n];
        let mut growth = 0.0f64;
        for (j, pj) in piv.iter_mut().enumerate() {
            let last = (j + kl).min(n - 1);
            let mut p = j;
            if pivot {
                let mut best = self.data[at(j, j)].abs();
                for i in j + 1..=last {
                    let v = self.data[at(i, j)].abs();
                    if v > best {
                        best = v;
                        p = i;
                    }
                }
            }
            let d = self.data[at(p, j)];
            if d == 0.0 || !d.is_finite() {
                return None;
            }
            *pj = p;
            // Columns j..=j+kv can be touched by the swap and the update.
            let col_end = (j + if pivot { kv } else { ku }).min(n - 1);
            if p != j {
                for c in j..=col_end {
                    self.data.swap(at(j, c), at(p, c));
                }
            }
            for i in j + 1..=last {
                self.data[at(i, j)] /= d;
                growth = growth.max(self.data[at(i, j)].abs());
            }
            for c in j + 1..=col_end {
                let u = self.data[at(j, c)];
                if u != 0.0 {
                    for i in j + 1..=last {
                        let l = self.data[at(i, j)];
                        self.data[at(i, c)] -= l * u;
                    }
                }
            }
        }
        let upper = if pivot { kv } else { ku };
        let inv_diag = (0..n).map(|j| 1.0 / self.data[at(j, j)]).collect();
        let tri = if pivot {
            None
        } else {
            BlockTri::from_lu(&self)
        };
        Some(BandLu {
            a: self,
            piv,
            upper,
            growth,
            inv_diag,
            tri,
        })
    }
}

/// The LU factors of a band matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct BandLu {
    a: Factors,
    piv: Vec<usize>,
    /// Super-diagonals of U (ku without pivoting, kl + ku with).
    upper: usize,
    /// Largest |multiplier| of L.
    growth: f64,
    /// 1/U_jj (a multiplication per row instead of a division in every solve).
    inv_diag: Vec<f64>,
    /// The same factors as a block-tridiagonal LU, when there is one (no pivoting).
    tri: Option<BlockTri>,
}

impl BandLu {
    /// Solve A x = b in place (no allocation).
    pub fn solve_in_place(&self, b: &mut [f64]) {
        match &self.tri {
            Some(t) => {
                for k in 1..t.nb {
                    t.forward(k, b);
                }
                for k in (0..t.nb).rev() {
                    t.backward(k, b);
                }
            }
            None => self.solve_band(b),
        }
    }

    /// The band substitutions (with the row interchanges if pivoted).
    fn solve_band(&self, b: &mut [f64]) {
        let Factors {
            n,
            kl,
            ku,
            ld,
            ref data,
        } = self.a;
        let kv = kl + ku;
        let pivoted = self.pivoted();
        for j in 0..n {
            if pivoted {
                let p = self.piv[j];
                if p != j {
                    b.swap(j, p);
                }
            }
            let m = kl.min(n - 1 - j);
            let (head, tail) = b.split_at_mut(j + 1);
            let bj = head[j];
            let col = &data[j * ld + kv + 1..j * ld + kv + 1 + m];
            axpy_dispatch(&mut tail[..m], col, bj);
        }
        for j in (0..n).rev() {
            let m = self.upper.min(j);
            let (head, tail) = b.split_at_mut(j);
            tail[0] *= self.inv_diag[j];
            let bj = tail[0];
            let col = &data[j * ld + kv - m..j * ld + kv];
            axpy_dispatch(&mut head[j - m..], col, bj);
        }
    }

    /// Dimension n.
    pub fn size(&self) -> usize {
        self.a.n
    }

    /// Whether partial pivoting was needed.
    pub fn pivoted(&self) -> bool {
        self.upper > self.a.ku
    }

    /// Block size of the block-tridiagonal solve, if it is used.
    pub fn block_size(&self) -> Option<usize> {
        self.tri.as_ref().map(|t| t.b)
    }
}

/// Largest block size of the block-tridiagonal kernels.
const MAX_BLOCK: usize = 8;

/// A no-pivot band LU regrouped as a block-tridiagonal LU with B × B blocks, A = L′U′ with
/// L′ unit block lower bidiagonal and U′ block upper bidiagonal (Golub & Van Loan §4.5.1):
/// the solve is y_k = b_k − L_k y_{k−1}, x_k = S_k⁻¹ y_k − W_k x_{k+1} with
/// L_k = L′_{k,k−1}, S_k = U′_kk, W_k = S_k⁻¹ U′_{k,k+1}. The dependency chain is one
/// B × B product per block instead of one row per row, and B = 1 is the Thomas algorithm.
#[derive(Debug, Clone, PartialEq)]
struct BlockTri {
    /// Block size B.
    b: usize,
    /// Number of blocks.
    nb: usize,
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
    /// The block form of a no-pivot band LU, with the smallest block size for which L and U
    /// are block bidiagonal and which divides n; `None` if none up to [`MAX_BLOCK`] does.
    fn from_lu(f: &Factors) -> Option<Self> {
        let (n, kl, ku, ld) = (f.n, f.kl, f.ku, f.ld);
        let kv = kl + ku;
        let l = |i: usize, j: usize| {
            if i == j {
                1.0
            } else if i > j && i - j <= kl {
                f.data[j * ld + kv + i - j]
            } else {
                0.0
            }
        };
        let u = |i: usize, j: usize| {
            if j >= i && j - i <= ku {
                f.data[j * ld + kv + i - j]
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
    fn forward(&self, k: usize, b: &mut [f64]) {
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
    fn backward(&self, k: usize, b: &mut [f64]) {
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

/// Independent diagonal blocks of a permuted matrix P·A·Pᵀ, each stored as a band: the
/// constant Newmark matrix of a shaft splits into its lateral (y, z, θy, θz; half-band 7),
/// axial and torsional (tridiagonal) chains. Vectors are in the permuted (solver) order.
#[derive(Debug, Clone, PartialEq)]
pub struct BlockBand {
    blocks: Vec<(usize, BandMatrix)>,
}

/// Where each block starts, its size and its half-bandwidth.
pub type BlockLayout = Vec<(usize, usize, usize)>;

impl BlockBand {
    /// The common layout of several matrices (model order) under `perm` (solver index →
    /// model index) with the given block sizes; `None` if a non-zero couples two blocks.
    pub fn layout(mats: &[MatRef<f64>], perm: &[usize], sizes: &[usize]) -> Option<BlockLayout> {
        let n = perm.len();
        let mut block_of = vec![0usize; n];
        let mut starts = Vec::new();
        let mut at = 0;
        for (b, &sz) in sizes.iter().enumerate() {
            starts.push(at);
            block_of[at..at + sz].iter_mut().for_each(|x| *x = b);
            at += sz;
        }
        let mut hb = vec![0usize; sizes.len()];
        for a in mats {
            for j in 0..n {
                for i in 0..n {
                    if a[(perm[i], perm[j])] != 0.0 {
                        if block_of[i] != block_of[j] {
                            return None;
                        }
                        let b = block_of[i];
                        hb[b] = hb[b].max(i.abs_diff(j));
                    }
                }
            }
        }
        Some(
            sizes
                .iter()
                .enumerate()
                .map(|(b, &sz)| (starts[b], sz, hb[b]))
                .collect(),
        )
    }

    /// P·A·Pᵀ in the given layout (A in model order).
    pub fn from_dense(a: MatRef<f64>, perm: &[usize], layout: &BlockLayout) -> Self {
        let blocks = layout
            .iter()
            .map(|&(start, size, kl)| {
                let sub =
                    faer::Mat::from_fn(size, size, |i, j| a[(perm[start + i], perm[start + j])]);
                (start, BandMatrix::from_dense(sub.as_ref(), kl, kl))
            })
            .collect();
        BlockBand { blocks }
    }

    /// y += alpha·A·x (solver order).
    pub fn mul_add(&self, alpha: f64, x: &[f64], y: &mut [f64]) {
        for (start, b) in &self.blocks {
            let r = *start..*start + b.size();
            b.mul_add(alpha, &x[r.clone()], &mut y[r]);
        }
    }

    /// out −= A·x + B·y (same layout, solver order).
    pub fn sub_mul2(a: &BlockBand, b: &BlockBand, x: &[f64], y: &[f64], out: &mut [f64]) {
        for ((start, ba), (_, bb)) in a.blocks.iter().zip(&b.blocks) {
            let r = *start..*start + ba.size();
            BandMatrix::sub_mul2(ba, bb, &x[r.clone()], &y[r.clone()], &mut out[r]);
        }
    }

    /// self += alpha·other (same layout).
    pub fn add_scaled(&mut self, alpha: f64, other: &BlockBand) {
        for ((_, a), (_, b)) in self.blocks.iter_mut().zip(&other.blocks) {
            a.add_scaled(alpha, b);
        }
    }

    /// LU of every block; `None` if one is singular.
    pub fn lu(self) -> Option<BlockBandLu> {
        let mut blocks = Vec::new();
        let mut chains = Vec::new();
        for (s, b) in self.blocks {
            let mut lu = b.lu()?;
            match lu.tri.take() {
                Some(t) => chains.push((s, t)),
                None => blocks.push((s, lu)),
            }
        }
        let steps = chains.iter().map(|(_, t)| t.nb).max().unwrap_or(0);
        Some(BlockBandLu {
            blocks,
            chains,
            steps,
        })
    }
}

/// LU factors of a [`BlockBand`].
#[derive(Debug, Clone, PartialEq)]
pub struct BlockBandLu {
    /// Blocks solved by band substitution (start, factors).
    blocks: Vec<(usize, BandLu)>,
    /// Block-tridiagonal blocks (start, factors).
    chains: Vec<(usize, BlockTri)>,
    /// Most blocks of a chain.
    steps: usize,
}

impl BlockBandLu {
    /// Solve in place (solver order, no allocation). The block-tridiagonal chains advance
    /// in lockstep, one block of each per step, so that their independent dependency
    /// chains overlap in the CPU.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        for (start, lu) in &self.blocks {
            lu.solve_band(&mut b[*start..*start + lu.size()]);
        }
        for k in 1..self.steps {
            for (start, t) in &self.chains {
                if k < t.nb {
                    t.forward(k, &mut b[*start..]);
                }
            }
        }
        for s in 0..self.steps {
            for (start, t) in &self.chains {
                if s < t.nb {
                    t.backward(t.nb - 1 - s, &mut b[*start..]);
                }
            }
        }
    }

    /// Whether any block needed partial pivoting.
    pub fn pivoted(&self) -> bool {
        self.blocks.iter().any(|(_, lu)| lu.pivoted())
    }
}
