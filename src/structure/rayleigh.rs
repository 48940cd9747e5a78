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

    /// The simulation's band (docs/model.md#rayleigh-damping): `f_i`, `f_j` \[Hz\] as given,
    /// each 0 = automatic: f_i the first elastic natural frequency at rest `first_rest_hz`
    /// (1 Hz if there is none), f_j the mesh frequency `mesh_hz` at the start speed, or
    /// 20 f_i at standstill or without a gear pair.
    pub fn automatic(
        ratio: f64,
        f_i: f64,
        f_j: f64,
        first_rest_hz: Option<f64>,
        mesh_hz: f64,
    ) -> Result<Self, AnalysisError> {
        let f_i = if f_i > 0.0 {
            f_i
        } else {
            first_rest_hz.unwrap_or(1.0)
        };
        let f_j = if f_j > 0.0 {
            f_j
        } else if mesh_hz > 0.0 {
            mesh_hz
        } else {
            20.0 * f_i
        };
        let two_pi = std::f64::consts::TAU;
        Self::from_band(ratio, two_pi * f_i, two_pi * f_j)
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
