//! Stress tensor at a point of a circular (solid or hollow) shaft section from
//! the section resultants, and the station-wise maxima of the strength criteria.
//!
//! # Sign convention
//! Right-handed frame, shaft axis `+x`. The resultants act on the **positive
//! face** of the cut (outward normal `+x`):
//! `N = ∫σx dA`, `Vy = ∫τxy dA`, `Vz = ∫τxz dA`, `T = ∫(y·τxz − z·τxy) dA`,
//! `My = ∫z·σx dA`, `Mz = −∫y·σx dA` (moment vector `r × F` of the traction
//! `(σx, τxy, τxz)` at `(0, y, z)`). Hence
//! `σx = N/A − Mz·y/I + My·z/I`: positive `Mz` compresses the `+y` fibre,
//! positive `My` stretches the `+z` fibre.
//!
//! A point is located by the angle `φ` \[rad\], fixed in the inertial frame and
//! measured from `+y` toward `+z`: `y = r cos φ`, `z = r sin φ`. The unit
//! tangent (direction of increasing `φ`) is `e_φ = (−sin φ, cos φ)` in (y, z).
//!
//! # Shear stresses (both tangential, i.e. along `e_φ`)
//! * Torsion: `τ_T = T·r/J`, `J = π(ro⁴ − ri⁴)/2`; positive `T` gives
//!   `τxy = −τ_T sin φ`, `τxz = +τ_T cos φ` (right-hand rule about `+x`).
//! * Transverse shear: engineering (Jourawski) theory with a **radial cut**
//!   through the wall at `±ψ` from the load direction, shear assumed uniform
//!   across the wall thickness and tangent to the traction-free boundary:
//!   `τ_V = k·(V·e_φ)`, `V = (Vy, Vz)`, `k = (ro² + ro·ri + ri²)/(3I)`.
//!   For a load along `+y` this is `k·Vy·sin ψ` in magnitude, maximal at the
//!   neutral axis: `4V/(3A)` for a solid circle (coincides with the chord-cut
//!   Jourawski value `V·Q/(I·b)` plus the boundary-tangency condition),
//!   `(4V/3A)(ro²+ro·ri+ri²)/(ro²+ri²)` for a hollow circle (Gere & Goodno,
//!   *Mechanics of Materials*, §5.9) and `→ 2V/A` for a thin tube. The
//!   Saint-Venant elasticity solution (ν-dependent) is not used. The value is
//!   the wall average, intended for `r = ro` and `r = ri`; at interior radii it
//!   is an approximation (torsion, axial and bending terms are exact there).
//!
//! The returned tensor is `[[σx, τxy, τxz], [τxy, 0, 0], [τxz, 0, 0]]` \[Pa\].

use nalgebra::Matrix3;
use serde::{Deserialize, Serialize};

use crate::strength::criteria::{self as criteria, StrengthError, UstParams};
pub use crate::structure::cross_section::{InvalidSection, Section};

/// Default number of equally spaced circumferential evaluation points.
pub const DEFAULT_SURFACE_POINTS: usize = 16;

/// Errors of the section-stress module.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SectionError {
    /// A section dimension is invalid.
    #[error(transparent)]
    Section(#[from] InvalidSection),
    /// The number of circumferential points must be ≥ 1.
    #[error("number of circumferential points must be at least 1, got {0}")]
    NoPoints(usize),
    /// Invalid strength-criterion parameters.
    #[error(transparent)]
    Strength(#[from] StrengthError),
}

/// Section resultants on the positive (+x) face of the cut (SI units).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Resultants {
    /// Axial force N \[N\], tension positive.
    pub n: f64,
    /// Shear force Vy \[N\] along +y.
    pub vy: f64,
    /// Shear force Vz \[N\] along +z.
    pub vz: f64,
    /// Torque T \[N·m\] about +x.
    pub t: f64,
    /// Bending moment My \[N·m\] about +y (tension at +z).
    pub my: f64,
    /// Bending moment Mz \[N·m\] about +z (compression at +y).
    pub mz: f64,
}

/// Stress tensor \[Pa\] at radius `radius` \[m\] and angle `angle` \[rad\] (from +y toward +z); `section` should be validated.
pub fn stress_at(
    section: &Section,
    resultants: &Resultants,
    radius: f64,
    angle: f64,
) -> Matrix3<f64> {
    let (sin, cos) = angle.sin_cos();
    let (y, z) = (radius * cos, radius * sin);
    let i = section.second_moment();
    let sx = resultants.n / section.area() - resultants.mz * y / i + resultants.my * z / i;
    let tau_t = resultants.t * radius / section.polar_moment();
    let v_tangent = -resultants.vy * sin + resultants.vz * cos;
    let tau = tau_t + section.transverse_shear_coefficient() * v_tangent;
    let (txy, txz) = (-tau * sin, tau * cos);
    Matrix3::new(sx, txy, txz, txy, 0.0, 0.0, txz, 0.0, 0.0)
}

/// `n_angles` equally spaced angles 2πk/n \[rad\], k = 0..n (use [`DEFAULT_SURFACE_POINTS`]).
pub fn surface_points(n_angles: usize) -> Vec<f64> {
    (0..n_angles)
        .map(|k| std::f64::consts::TAU * k as f64 / n_angles as f64)
        .collect()
}

/// Maximum of one criterion over a station and where it occurred.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CriterionMax {
    /// Maximum equivalent stress \[Pa\].
    pub value: f64,
    /// Radius of the maximising point \[m\] (ro or ri).
    pub radius: f64,
    /// Angle of the maximising point \[rad\] (from +y toward +z).
    pub angle: f64,
}

/// Station-wise maxima of all criteria.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StationMaxima {
    /// Maximum von Mises stress \[Pa\].
    pub von_mises: CriterionMax,
    /// Maximum Tresca stress \[Pa\].
    pub tresca: CriterionMax,
    /// Maximum twin-shear stress \[Pa\].
    pub twin_shear: CriterionMax,
    /// Maximum unified-strength-theory stress \[Pa\].
    pub unified: CriterionMax,
}

/// Evaluate all criteria at `n_angles` points on r = ro (and on r = ri if ri > 0); first maximum wins ties, outer before inner; a NaN stress is reported as NaN.
pub fn station_maxima(
    section: &Section,
    resultants: &Resultants,
    n_angles: usize,
    params: &UstParams,
) -> Result<StationMaxima, SectionError> {
    section.validate()?;
    params.validate()?;
    if n_angles == 0 {
        return Err(SectionError::NoPoints(n_angles));
    }
    let init = CriterionMax {
        value: f64::NEG_INFINITY,
        radius: section.outer_radius,
        angle: 0.0,
    };
    let mut best = StationMaxima {
        von_mises: init,
        tresca: init,
        twin_shear: init,
        unified: init,
    };
    let mut radii = vec![section.outer_radius];
    if section.inner_radius > 0.0 {
        radii.push(section.inner_radius);
    }
    let angles = surface_points(n_angles);
    for &radius in &radii {
        for &angle in &angles {
            let c = criteria::evaluate(&stress_at(section, resultants, radius, angle), params);
            let update = |m: &mut CriterionMax, v: f64| {
                // NaN propagates: once stored, nothing replaces it.
                if (v > m.value || v.is_nan()) && !m.value.is_nan() {
                    *m = CriterionMax {
                        value: v,
                        radius,
                        angle,
                    };
                }
            };
            update(&mut best.von_mises, c.von_mises);
            update(&mut best.tresca, c.tresca);
            update(&mut best.twin_shear, c.twin_shear);
            update(&mut best.unified, c.unified);
        }
    }
    Ok(best)
}
