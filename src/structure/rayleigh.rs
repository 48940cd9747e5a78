//! Rayleigh structural damping C_s = α1 M + α2 K (paper eq. 33–34).
//!
//! With modal damping ratio ζ(ω) = α1/(2ω) + α2 ω/2 set to λ at ω_i and ω_j:
//! α1 = 2λ ω_i ω_j/(ω_i + ω_j), α2 = 2λ/(ω_i + ω_j).

use crate::error::AnalysisError;

/// Rayleigh coefficients: α1 [1/s] multiplies M, α2 \[s\] multiplies K.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rayleigh {
    pub alpha_mass: f64,
    pub alpha_stiffness: f64,
}

impl Rayleigh {
    /// Coefficients from the damping ratio λ and the band (ω_i, ω_j) [rad/s].
    pub fn from_band(ratio: f64, omega_i: f64, omega_j: f64) -> Result<Self, AnalysisError> {
        if !(ratio.is_finite() && ratio >= 0.0) {
            return Err(AnalysisError::Invalid {
                field: "damping.ratio",
                value: ratio,
                reason: "must be non-negative and finite",
            });
        }
        for (field, w) in [("damping.f_i", omega_i), ("damping.f_j", omega_j)] {
            if !(w.is_finite() && w > 0.0) {
                return Err(AnalysisError::Invalid {
                    field,
                    value: w,
                    reason: "band frequency must be positive and finite",
                });
            }
        }
        let sum = omega_i + omega_j;
        Ok(Rayleigh {
            alpha_mass: 2.0 * ratio * omega_i * omega_j / sum,
            alpha_stiffness: 2.0 * ratio / sum,
        })
    }

    /// Modal damping ratio this damping gives a mode of circular frequency ω [rad/s].
    pub fn ratio_at(&self, omega: f64) -> f64 {
        self.alpha_mass / (2.0 * omega) + self.alpha_stiffness * omega / 2.0
    }

    /// C_s = α1 M + α2 K.
    pub fn matrix(&self, m: faer::MatRef<f64>, k: faer::MatRef<f64>) -> faer::Mat<f64> {
        m * faer::Scale(self.alpha_mass) + k * faer::Scale(self.alpha_stiffness)
    }
}
