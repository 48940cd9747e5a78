//! Dense vector kernels shared by the solvers. [`SubMatVec`] is compiled for the widest
//! SIMD the CPU offers (AVX2 + FMA) and chosen at run time by pulp's safe dispatch, so the
//! library still runs on baseline x86-64.

/// aᵀb.
pub fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// a += c·b.
pub fn axpy(a: &mut [f64], b: &[f64], c: f64) {
    for (x, y) in a.iter_mut().zip(b) {
        *x += c * y;
    }
}

/// y −= M c for a column-major M with y.len() rows and c.len() columns (zero coefficients
/// skipped). Run with `pulp::Arch::new().dispatch(SubMatVec { .. })`.
pub struct SubMatVec<'a> {
    pub y: &'a mut [f64],
    pub m: &'a [f64],
    pub c: &'a [f64],
}

impl pulp::WithSimd for SubMatVec<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) {
        let r = self.y.len();
        let (yh, yt) = S::as_mut_simd_f64s(self.y);
        for (col, &cj) in self.m.chunks_exact(r).zip(self.c) {
            if cj == 0.0 {
                continue;
            }
            let (mh, mt) = S::as_simd_f64s(col);
            let cs = simd.splat_f64s(-cj);
            for (y, m) in yh.iter_mut().zip(mh) {
                *y = simd.mul_add_f64s(*m, cs, *y);
            }
            for (y, m) in yt.iter_mut().zip(mt) {
                *y -= m * cj;
            }
        }
    }
}
