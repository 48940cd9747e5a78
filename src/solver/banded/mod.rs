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

mod band;
mod block_tri;
#[cfg(test)]
mod tests;

pub use band::{BandLu, BandMatrix};
use block_tri::BlockTri;

use faer::MatRef;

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
