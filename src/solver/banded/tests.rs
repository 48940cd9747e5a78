//! Banded LU against faer's dense LU (second method) on random band matrices: diagonally
//! dominant ones (no pivoting needed), ones with a zero diagonal (pivoting required), and
//! block-tridiagonal ones (the block kernels, B = 1 being the Thomas algorithm), alone and
//! as blocks of a `BlockBand` solved in lockstep.

use super::{BandMatrix, BlockBand};
use faer::Mat;
use faer::linalg::solvers::Solve;

/// Deterministic pseudo-random numbers in [-1, 1) (SplitMix64).
fn rng(seed: &mut u64) -> f64 {
    *seed = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    let mut z = *seed;
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 52) as f64 - 1.0
}

/// Random n × n matrix of half-bandwidth kl; with `block` > 0 only the block-tridiagonal
/// part of that block size is kept (kl = 2·block − 1 then).
fn random_band(n: usize, kl: usize, block: usize, dominant: bool, seed: &mut u64) -> Mat<f64> {
    Mat::from_fn(n, n, |i, j| {
        if i.abs_diff(j) > kl || (block > 0 && (i / block).abs_diff(j / block) > 1) {
            0.0
        } else if i == j {
            if dominant {
                10.0 + rng(seed)
            } else if i % 3 == 0 {
                0.0
            } else {
                rng(seed)
            }
        } else {
            rng(seed)
        }
    })
}

fn assert_close(x: &[f64], x_ref: &Mat<f64>, what: &str) {
    let scale = (0..x.len()).fold(0.0f64, |m, i| m.max(x_ref[(i, 0)].abs()));
    for (i, &xi) in x.iter().enumerate() {
        assert!(
            (xi - x_ref[(i, 0)]).abs() < 1e-9 * scale,
            "{what}: {xi} vs {}",
            x_ref[(i, 0)]
        );
    }
}

/// Solves one system; returns (pivoted, block size of the block-tridiagonal kernel).
fn check(a: &Mat<f64>, kl: usize, seed: &mut u64) -> (bool, Option<usize>) {
    let n = a.nrows();
    let b = Mat::from_fn(n, 1, |_, _| rng(seed));
    let x_ref = a.partial_piv_lu().solve(&b);
    let lu = BandMatrix::from_dense(a.as_ref(), kl, kl)
        .lu()
        .expect("non-singular");
    let mut x: Vec<f64> = (0..n).map(|i| b[(i, 0)]).collect();
    lu.solve_in_place(&mut x);
    assert_close(&x, &x_ref, &format!("n {n} kl {kl}"));
    // y = A x through the band product reproduces b.
    let mut y = vec![0.0; n];
    BandMatrix::from_dense(a.as_ref(), kl, kl).mul_add(1.0, &x, &mut y);
    for i in 0..n {
        assert!((y[i] - b[(i, 0)]).abs() < 1e-9);
    }
    (lu.pivoted(), lu.block_size())
}

#[test]
fn band_lu_matches_dense_lu() {
    let mut seed = 7;
    for &(n, kl) in &[(1, 0), (5, 1), (36, 7), (54, 10), (100, 3), (45, 5)] {
        let a = random_band(n, kl, 0, true, &mut seed);
        let (pivoted, _) = check(&a, kl, &mut seed);
        assert!(!pivoted, "dominant matrices need no pivoting");
        if n > 3 {
            let a = random_band(n, kl, 0, false, &mut seed);
            let (pivoted, block) = check(&a, kl, &mut seed);
            assert!(pivoted, "a zero diagonal forces pivoting");
            assert_eq!(block, None, "pivoted factors use the band solve");
        }
    }
}

#[test]
fn block_tridiagonal_kernels_match_dense_lu() {
    let mut seed = 11;
    // (n, block): the shaft chains (1: axial and torsion, 4: lateral) and other sizes.
    for &(n, block) in &[
        (2, 1),
        (65, 1),
        (8, 4),
        (260, 4),
        (36, 4),
        (21, 3),
        (30, 2),
        (40, 8),
    ] {
        let kl = (2 * block - 1).min(n - 1);
        let a = random_band(n, kl, block, true, &mut seed);
        assert_eq!(check(&a, kl, &mut seed), (false, Some(block)), "n {n}");
        if n > 3 {
            let a = random_band(n, kl, block, false, &mut seed);
            assert_eq!(check(&a, kl, &mut seed), (true, None), "n {n}");
        }
    }
    // A general band whose blocks of size kl divide n: B = kl.
    let a = random_band(42, 7, 0, true, &mut seed);
    assert_eq!(check(&a, 7, &mut seed), (false, Some(7)));
    // Neither a block size up to 8 nor a divisor: the band solve.
    let a = random_band(54, 10, 0, true, &mut seed);
    assert_eq!(check(&a, 10, &mut seed), (false, None));
}

#[test]
fn block_band_lockstep_solve_and_products_match_dense() {
    let mut seed = 3;
    // Chains of unequal length: lateral (B = 4), tridiagonal, a general band, a dominant and
    // a pivoted one, under a permutation.
    let parts = [
        (36, 7, 4, true),
        (9, 1, 1, true),
        (13, 1, 1, true),
        (40, 7, 4, false),
    ];
    let parts = [
        parts[0],
        parts[1],
        (30, 5, 0, true),
        parts[2],
        parts[3],
        (11, 2, 0, true),
    ];
    let sizes: Vec<usize> = parts.iter().map(|p| p.0).collect();
    let n: usize = sizes.iter().sum();
    let mut solver = Mat::<f64>::zeros(n, n);
    let mut other = Mat::<f64>::zeros(n, n);
    let mut at = 0;
    for &(size, kl, block, dominant) in &parts {
        let a = random_band(size, kl, block, dominant, &mut seed);
        let c = random_band(size, kl, block, true, &mut seed);
        for j in 0..size {
            for i in 0..size {
                solver[(at + i, at + j)] = a[(i, j)];
                other[(at + i, at + j)] = c[(i, j)];
            }
        }
        at += size;
    }
    // perm: solver index → model index (a fixed shuffle).
    let perm: Vec<usize> = (0..n).map(|k| (k * 37) % n).collect();
    let mut iperm = vec![0; n];
    for (k, &m) in perm.iter().enumerate() {
        iperm[m] = k;
    }
    let model = |s: &Mat<f64>| Mat::from_fn(n, n, |i, j| s[(iperm[i], iperm[j])]);
    let (a_model, c_model) = (model(&solver), model(&other));
    let layout = BlockBand::layout(&[a_model.as_ref(), c_model.as_ref()], &perm, &sizes)
        .expect("block diagonal");
    let expect_hb: Vec<usize> = parts.iter().map(|p| p.1).collect();
    let hb: Vec<usize> = layout.iter().map(|l| l.2).collect();
    assert_eq!(hb, expect_hb);
    let a = BlockBand::from_dense(a_model.as_ref(), &perm, &layout);
    let c = BlockBand::from_dense(c_model.as_ref(), &perm, &layout);

    let x: Vec<f64> = (0..n).map(|_| rng(&mut seed)).collect();
    let y: Vec<f64> = (0..n).map(|_| rng(&mut seed)).collect();
    // out −= A x + C y against the dense products.
    let mut out: Vec<f64> = (0..n).map(|_| rng(&mut seed)).collect();
    let expect: Vec<f64> = (0..n)
        .map(|i| {
            out[i]
                - (0..n)
                    .map(|j| solver[(i, j)] * x[j] + other[(i, j)] * y[j])
                    .sum::<f64>()
        })
        .collect();
    BlockBand::sub_mul2(&a, &c, &x, &y, &mut out);
    for i in 0..n {
        assert!((out[i] - expect[i]).abs() < 1e-12, "sub_mul2 row {i}");
    }
    // M = A + 10⁻⁶ C: lockstep solve against faer.
    let mut m = a.clone();
    m.add_scaled(1e-6, &c);
    let dense_m = Mat::from_fn(n, n, |i, j| solver[(i, j)] + 1e-6 * other[(i, j)]);
    let mut prod = vec![0.0; n];
    m.mul_add(1.0, &x, &mut prod);
    for i in 0..n {
        let e: f64 = (0..n).map(|j| dense_m[(i, j)] * x[j]).sum();
        assert!((prod[i] - e).abs() < 1e-12, "mul_add row {i}");
    }
    let lu = m.lu().expect("non-singular");
    assert!(lu.pivoted(), "the last lateral block needs pivoting");
    let rhs = Mat::from_fn(n, 1, |_, _| rng(&mut seed));
    let x_ref = dense_m.partial_piv_lu().solve(&rhs);
    let mut sol: Vec<f64> = (0..n).map(|i| rhs[(i, 0)]).collect();
    lu.solve_in_place(&mut sol);
    assert_close(&sol, &x_ref, "lockstep solve");
}

#[test]
fn singular_band_matrix_is_refused() {
    let a = Mat::<f64>::zeros(4, 4);
    assert!(BandMatrix::from_dense(a.as_ref(), 1, 1).lu().is_none());
}
