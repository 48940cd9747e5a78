//! Circular (solid or hollow) cross-section of a shaft element: the one home of its area,
//! moments and shear coefficients, used by the beam element (`timoshenko.rs`) and the stress
//! recovery (`strength/section.rs`).

use serde::{Deserialize, Serialize};

/// An invalid section dimension.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("invalid section `{field}` = {value}: must be {requirement}")]
pub struct InvalidSection {
    /// Name of the offending field.
    pub field: &'static str,
    /// Offending value \[m\].
    pub value: f64,
    /// Admissible range, human readable.
    pub requirement: &'static str,
}

/// Circular shaft cross-section \[m\]; `inner_radius = 0` for a solid shaft.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Section {
    /// Outer radius ro \[m\], finite and > 0.
    pub outer_radius: f64,
    /// Inner (bore) radius ri \[m\], 0 ≤ ri < ro.
    pub inner_radius: f64,
}

impl Section {
    /// Validated constructor \[m\].
    pub fn new(outer_radius: f64, inner_radius: f64) -> Result<Self, InvalidSection> {
        let s = Self {
            outer_radius,
            inner_radius,
        };
        s.validate()?;
        Ok(s)
    }

    /// Validated solid section of radius `r` \[m\].
    pub fn solid(outer_radius: f64) -> Result<Self, InvalidSection> {
        Self::new(outer_radius, 0.0)
    }

    /// Check `ro` finite > 0 and `0 ≤ ri < ro`.
    pub fn validate(&self) -> Result<(), InvalidSection> {
        if !(self.outer_radius.is_finite() && self.outer_radius > 0.0) {
            return Err(InvalidSection {
                field: "outer_radius",
                value: self.outer_radius,
                requirement: "finite and > 0",
            });
        }
        if !(self.inner_radius.is_finite()
            && self.inner_radius >= 0.0
            && self.inner_radius < self.outer_radius)
        {
            return Err(InvalidSection {
                field: "inner_radius",
                value: self.inner_radius,
                requirement: "finite and in [0, outer_radius)",
            });
        }
        Ok(())
    }

    /// Area A = π(ro² − ri²) \[m²\].
    pub fn area(&self) -> f64 {
        std::f64::consts::PI * (self.outer_radius.powi(2) - self.inner_radius.powi(2))
    }

    /// Second moment of area about a diameter I = π(ro⁴ − ri⁴)/4 \[m⁴\].
    pub fn second_moment(&self) -> f64 {
        std::f64::consts::FRAC_PI_4 * (self.outer_radius.powi(4) - self.inner_radius.powi(4))
    }

    /// Polar moment J = π(ro⁴ − ri⁴)/2 = 2I \[m⁴\].
    pub fn polar_moment(&self) -> f64 {
        2.0 * self.second_moment()
    }

    /// Shear coefficient κ of Cowper (J. Appl. Mech. 33, 1966) for a hollow circle,
    /// m = r_i/r_o: κ = 6(1+ν)(1+m²)² / ((7+6ν)(1+m²)² + (20+12ν)m²); solid: 6(1+ν)/(7+6ν).
    pub fn timoshenko_shear_coefficient(&self, nu: f64) -> f64 {
        let m2 = (self.inner_radius / self.outer_radius).powi(2);
        let s = (1.0 + m2).powi(2);
        6.0 * (1.0 + nu) * s / ((7.0 + 6.0 * nu) * s + (20.0 + 12.0 * nu) * m2)
    }

    /// Transverse-shear stress coefficient k = (ro² + ro·ri + ri²)/(3I) \[1/m²\]: τ_V = k·(V·e_φ)
    /// (Jourawski, radial cut; `strength::section`).
    pub fn transverse_shear_coefficient(&self) -> f64 {
        let (ro, ri) = (self.outer_radius, self.inner_radius);
        (ro * ro + ro * ri + ri * ri) / (3.0 * self.second_moment())
    }
}
