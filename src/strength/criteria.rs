//! Principal stresses and strength (yield/failure) criteria.
//!
//! # Stress tensor representation
//! A Cauchy stress tensor is a `nalgebra::Matrix3<f64>` in Pa, expected to be
//! symmetric; only its symmetric part `(A + Aᵀ)/2` is used. [`stress_tensor`]
//! builds one from the six engineering components. Tension is positive.
//!
//! # Principal stresses
//! [`principal_stresses`] starts from the invariants / characteristic equation
//! `σ³ − I1·σ² + I2·σ − I3 = 0` in deviatoric trigonometric form (mean stress
//! `p = I1/3`, `J2`, `J3`, Lode angle `θ` with `cos 3θ = (3√3/2)·J3/J2^{3/2}`
//! clamped to `[−1, 1]`). Near a repeated root the cubic is ill-conditioned
//! (coefficient rounding `ε` moves a double root by `O(√ε)`, ~1e-8), so a
//! Newton step on the cubic cannot recover 1e-10 accuracy. Instead the trig
//! form is used only to pick the *most distinct* root (always separated from
//! the other two by at least `√3·sqrt(J2/3)`), its eigenvector is obtained from
//! a cross product of two rows of `S − λI`, and the remaining two roots are the
//! eigenvalues of the deviator projected onto the orthogonal plane (stable 2×2
//! formula `m ± hypot((a−d)/2, b)`). All three are Rayleigh quotients, so the
//! absolute error is a few ulp of the tensor's largest entry, also for double
//! and triple roots (after Scherzinger & Dohrmann, CMAME 197 (2008) 4007–4015).
//! The tensor is scaled by its largest entry and the deviator again by its
//! largest entry, so no intermediate overflows or underflows.
//!
//! # Criteria
//! All criteria return an equivalent stress in Pa, normalised so that uniaxial
//! tension `σ` gives `σ` (comparable with the uniaxial tensile strength `σt`).
//! Source: M.-H. Yu, *Unified Strength Theory and Its Applications*, 2nd ed.,
//! Springer 2018, ch. 4–5; with the corrections of docs/model.md#unified-strength-theory: the branch condition
//! is `τ12 + β·σ12 ≥ τ23 + β·σ23` and the constant is `C = (1+b)·σt/(1+α)`
//! (the printed `C = 2σt/(1+α)` holds only for `b = 1`).
//!
//! Ordering (proved in the test-suite docs and tested on random states): for
//! every stress state `twin_shear ≤ von_mises ≤ tresca`, with
//! `tresca ≤ (2/√3)·von_mises`, `von_mises ≤ (2/√3)·twin_shear` and
//! `tresca ≤ (4/3)·twin_shear`; equality for uniaxial states.

use nalgebra::{Matrix3, Vector3};
use serde::{Deserialize, Serialize};

/// Errors of the strength module.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StrengthError {
    /// A parameter is outside its admissible range or not finite.
    #[error("invalid parameter `{field}` = {value}: must be {requirement}")]
    InvalidParameter {
        /// Name of the offending field.
        field: &'static str,
        /// Offending value.
        value: f64,
        /// Admissible range, human readable.
        requirement: &'static str,
    },
}

/// Build a symmetric stress tensor \[Pa\] from σxx, σyy, σzz, τxy, τyz, τzx \[Pa\].
pub fn stress_tensor(sxx: f64, syy: f64, szz: f64, sxy: f64, syz: f64, szx: f64) -> Matrix3<f64> {
    Matrix3::new(sxx, sxy, szx, sxy, syy, syz, szx, syz, szz)
}

/// Stress invariants (I1 \[Pa\], I2 \[Pa²\], I3 \[Pa³\]) of the symmetric part of `t`.
pub fn invariants(t: &Matrix3<f64>) -> [f64; 3] {
    let [xx, yy, zz, xy, yz, zx] = sym_components(t);
    let i1 = xx + yy + zz;
    let i2 = xx * yy + yy * zz + zz * xx - xy * xy - yz * yz - zx * zx;
    let i3 = xx * (yy * zz - yz * yz) - xy * (xy * zz - yz * zx) + zx * (xy * yz - yy * zx);
    [i1, i2, i3]
}

/// Symmetric components \[xx, yy, zz, xy, yz, zx\] of `t` (off-diagonals averaged).
fn sym_components(t: &Matrix3<f64>) -> [f64; 6] {
    [
        t[(0, 0)],
        t[(1, 1)],
        t[(2, 2)],
        0.5 * t[(0, 1)] + 0.5 * t[(1, 0)],
        0.5 * t[(1, 2)] + 0.5 * t[(2, 1)],
        0.5 * t[(0, 2)] + 0.5 * t[(2, 0)],
    ]
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0_f64, |m, x| m.max(x.abs()))
}

/// Principal stresses \[Pa\] of the symmetric part of `t`, sorted σ1 ≥ σ2 ≥ σ3.
///
/// Absolute error ≈ a few ulp of the largest entry (see module docs); a
/// non-finite entry gives `[NaN; 3]`.
pub fn principal_stresses(t: &Matrix3<f64>) -> [f64; 3] {
    let c = sym_components(t);
    if c.iter().any(|x| !x.is_finite()) {
        return [f64::NAN; 3];
    }
    let s = max_abs(&c);
    if s == 0.0 {
        return [0.0; 3];
    }
    let x = c.map(|v| v / s);
    let p = (x[0] + x[1] + x[2]) / 3.0;
    let d = [x[0] - p, x[1] - p, x[2] - p, x[3], x[4], x[5]];
    let ds = max_abs(&d);
    if ds == 0.0 {
        // J2 = 0: hydrostatic state, triple root.
        let h = s * p;
        return [h, h, h];
    }
    let e = d.map(|v| v / ds);
    let m = Matrix3::new(e[0], e[3], e[5], e[3], e[1], e[4], e[5], e[4], e[2]);

    // Deviatoric invariants and Lode angle θ ∈ [0, π/3].
    let j2 =
        0.5 * (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]) + e[3] * e[3] + e[4] * e[4] + e[5] * e[5];
    let j3 = m.determinant();
    let cos3t = (1.5 * 3.0_f64.sqrt() * j3 / j2.powf(1.5)).clamp(-1.0, 1.0);
    let theta = cos3t.acos() / 3.0;
    let rr = 2.0 * (j2 / 3.0).sqrt();
    // Most distinct root: s1 for θ ≤ π/6, else s3.
    let lam = if theta <= std::f64::consts::FRAC_PI_6 {
        rr * theta.cos()
    } else {
        rr * (theta + 2.0 * std::f64::consts::FRAC_PI_3).cos()
    };

    // Eigenvector of the distinct root: largest cross product of rows of S − λI.
    let sh = m - Matrix3::identity() * lam;
    let r0 = Vector3::new(sh[(0, 0)], sh[(0, 1)], sh[(0, 2)]);
    let r1 = Vector3::new(sh[(1, 0)], sh[(1, 1)], sh[(1, 2)]);
    let r2 = Vector3::new(sh[(2, 0)], sh[(2, 1)], sh[(2, 2)]);
    let cands = [r0.cross(&r1), r0.cross(&r2), r1.cross(&r2)];
    let best = cands
        .iter()
        .max_by(|a, b| a.norm_squared().total_cmp(&b.norm_squared()))
        .copied()
        .unwrap_or_else(Vector3::x);
    let v = if best.norm_squared() > 0.0 {
        best.normalize()
    } else {
        Vector3::x()
    };
    // Orthonormal basis (u, w) of the plane ⟂ v.
    let u = if v.x.abs() > v.y.abs() {
        Vector3::new(-v.z, 0.0, v.x).normalize()
    } else {
        Vector3::new(0.0, v.z, -v.y).normalize()
    };
    let w = v.cross(&u);
    let l1 = v.dot(&(m * v));
    let a = u.dot(&(m * u));
    let dd = w.dot(&(m * w));
    let b = u.dot(&(m * w));
    let mid = 0.5 * (a + dd);
    let h = (0.5 * (a - dd)).hypot(b);
    let mut out = [l1, mid + h, mid - h].map(|l| s * (p + ds * l));
    out.sort_by(|a, b| b.total_cmp(a));
    out
}

/// von Mises equivalent stress \[Pa\] from sorted principal stresses \[Pa\].
pub fn von_mises(p: &[f64; 3]) -> f64 {
    let [s1, s2, s3] = *p;
    (0.5 * ((s1 - s2).powi(2) + (s2 - s3).powi(2) + (s3 - s1).powi(2))).sqrt()
}

/// Tresca equivalent stress σ1 − σ3 \[Pa\] (Yu 2018, single-shear theory).
pub fn tresca(p: &[f64; 3]) -> f64 {
    p[0] - p[2]
}

/// Twin-shear (Yu 1961) equivalent stress \[Pa\]: σ1 − (σ2+σ3)/2 if τ12 ≥ τ23, else (σ1+σ2)/2 − σ3.
pub fn twin_shear(p: &[f64; 3]) -> f64 {
    let [s1, s2, s3] = *p;
    if s1 - s2 >= s2 - s3 {
        s1 - 0.5 * (s2 + s3)
    } else {
        0.5 * (s1 + s2) - s3
    }
}

/// Mohr–Coulomb equivalent stress σ1 − α·σ3 \[Pa\], α = σt/σc \[-\].
pub fn mohr_coulomb(p: &[f64; 3], alpha: f64) -> f64 {
    p[0] - alpha * p[2]
}

/// Parameters of Yu's unified strength theory (Yu 2018, ch. 4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct UstParams {
    /// Intermediate-principal-stress weight b ∈ \[0, 1\] \[-\] (0: Mohr–Coulomb, 1: twin-shear).
    pub b: f64,
    /// Tension/compression strength ratio α = σt/σc ∈ (0, 1] \[-\].
    pub alpha: f64,
}

impl UstParams {
    /// Validated constructor.
    pub fn new(b: f64, alpha: f64) -> Result<Self, StrengthError> {
        let p = Self { b, alpha };
        p.validate()?;
        Ok(p)
    }

    /// Check `b ∈ [0, 1]`, `α ∈ (0, 1]`, both finite.
    pub fn validate(&self) -> Result<(), StrengthError> {
        if !(self.b.is_finite() && (0.0..=1.0).contains(&self.b)) {
            return Err(StrengthError::InvalidParameter {
                field: "b",
                value: self.b,
                requirement: "finite and in [0, 1]",
            });
        }
        if !(self.alpha.is_finite() && self.alpha > 0.0 && self.alpha <= 1.0) {
            return Err(StrengthError::InvalidParameter {
                field: "alpha",
                value: self.alpha,
                requirement: "finite and in (0, 1]",
            });
        }
        Ok(())
    }

    /// β = (1 − α)/(1 + α) \[-\] (Yu 2018, ch. 4, unified strength theory).
    pub fn beta(&self) -> f64 {
        (1.0 - self.alpha) / (1.0 + self.alpha)
    }
}

/// `true` if the first UST branch applies: τ12 + βσ12 ≥ τ23 + βσ23 (docs/model.md#unified-strength-theory).
pub fn unified_first_branch(p: &[f64; 3], params: &UstParams) -> bool {
    let [s1, s2, s3] = *p;
    let beta = params.beta();
    let lhs = 0.5 * (s1 - s2) + beta * 0.5 * (s1 + s2);
    let rhs = 0.5 * (s2 - s3) + beta * 0.5 * (s2 + s3);
    lhs >= rhs
}

/// UST function in Yu's shear form \[Pa\]: F = τ13 + bτ12 + β(σ13 + bσ12) or F' = τ13 + bτ23 + β(σ13 + bσ23); yield when F = C = (1+b)σt/(1+α).
pub fn unified_function(p: &[f64; 3], params: &UstParams) -> f64 {
    let [s1, s2, s3] = *p;
    let (b, beta) = (params.b, params.beta());
    let t13 = 0.5 * (s1 - s3);
    let s13 = 0.5 * (s1 + s3);
    if unified_first_branch(p, params) {
        t13 + b * 0.5 * (s1 - s2) + beta * (s13 + b * 0.5 * (s1 + s2))
    } else {
        t13 + b * 0.5 * (s2 - s3) + beta * (s13 + b * 0.5 * (s2 + s3))
    }
}

/// UST branch-1 equivalent stress σ1 − α(bσ2 + σ3)/(1+b) \[Pa\] (valid when [`unified_first_branch`]).
pub fn unified_branch1(p: &[f64; 3], params: &UstParams) -> f64 {
    p[0] - params.alpha * (params.b * p[1] + p[2]) / (1.0 + params.b)
}

/// UST branch-2 equivalent stress (σ1 + bσ2)/(1+b) − ασ3 \[Pa\] (valid otherwise).
pub fn unified_branch2(p: &[f64; 3], params: &UstParams) -> f64 {
    (p[0] + params.b * p[1]) / (1.0 + params.b) - params.alpha * p[2]
}

/// UST equivalent stress \[Pa\] comparable with σt: F·(1+α)/(1+b) (Yu 2018; C corrected, docs/model.md#unified-strength-theory).
pub fn unified(p: &[f64; 3], params: &UstParams) -> f64 {
    if unified_first_branch(p, params) {
        unified_branch1(p, params)
    } else {
        unified_branch2(p, params)
    }
}

/// All equivalent stresses of one stress state \[Pa\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Criteria {
    /// Principal stresses σ1 ≥ σ2 ≥ σ3 \[Pa\].
    pub principal: [f64; 3],
    /// von Mises equivalent stress \[Pa\].
    pub von_mises: f64,
    /// Tresca equivalent stress σ1 − σ3 \[Pa\].
    pub tresca: f64,
    /// Twin-shear (Yu) equivalent stress \[Pa\].
    pub twin_shear: f64,
    /// Unified-strength-theory equivalent stress \[Pa\], comparable with σt.
    pub unified: f64,
}

/// Evaluate all criteria for tensor `t` \[Pa\] (principal stresses computed once); `params` should be validated.
pub fn evaluate(t: &Matrix3<f64>, params: &UstParams) -> Criteria {
    let p = principal_stresses(t);
    Criteria {
        principal: p,
        von_mises: von_mises(&p),
        tresca: tresca(&p),
        twin_shear: twin_shear(&p),
        unified: unified(&p, params),
    }
}
