//! Newmark-β time integration constants and update formulas (Bathe, *Finite Element
//! Procedures*, 1996, Table 9.3; the paper's Section 4 procedure).
//!
//! Naming: γ weights the acceleration in the velocity update, β in the displacement update
//! (q_{n+1} = q_n + Δt q̇_n + Δt²[(½ − β) q̈_n + β q̈_{n+1}]). The paper's constants swap the
//! two names; with the usual ones the average-acceleration rule is γ = ½, β = ¼.
//!
//! Step, in increment form (Bathe's Table 9.3 rewritten for Δq = q_{n+1} − q_n, which keeps
//! the large a0·M·q terms out of the right-hand side and so loses no digits to
//! cancellation): K̄ Δq = F_{n+1} − K q_n + M(a2 q̇ + a3 q̈) + C(a4 q̇ + a5 q̈) with
//! K̄ = K + a0 M + a1 C, then q̈_{n+1} = a0 Δq − a2 q̇ − a3 q̈ and
//! q̇_{n+1} = q̇ + a6 q̈ + a7 q̈_{n+1} ([`NewmarkConstants`], the dense reference's step).
//!
//! The fast paths take the acceleration form instead ([`Predictor`]): the predictors q̃, ṽ
//! from the state at t_n, one solve for q̈_{n+1}, then the correctors.

use serde::{Deserialize, Serialize};

use crate::error::AnalysisError;

/// Newmark parameters (γ, β) [-].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct NewmarkParams {
    pub gamma: f64,
    pub beta: f64,
}

impl Default for NewmarkParams {
    /// Average acceleration (trapezoidal rule): unconditionally stable, no numerical damping.
    fn default() -> Self {
        NewmarkParams {
            gamma: 0.5,
            beta: 0.25,
        }
    }
}

impl NewmarkParams {
    /// γ ≥ ½ and β ≥ ¼(γ + ½)² make the scheme unconditionally stable; anything else
    /// is refused (an FMU must not blow up because dt was chosen badly).
    pub fn validate(&self) -> Result<(), AnalysisError> {
        let (g, b) = (self.gamma, self.beta);
        if !(g.is_finite() && g >= 0.5) {
            return Err(AnalysisError::Invalid {
                field: "newmark.gamma",
                value: g,
                reason: "must be >= 0.5 (unconditional stability)",
            });
        }
        if !(b.is_finite() && b >= 0.25 * (g + 0.5).powi(2) - 1e-15) {
            return Err(AnalysisError::Invalid {
                field: "newmark.beta",
                value: b,
                reason: "must be >= (gamma + 0.5)^2 / 4 (unconditional stability)",
            });
        }
        Ok(())
    }
}

/// Integration constants a0…a7 for a step Δt.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NewmarkConstants {
    pub dt: f64,
    pub a: [f64; 8],
}

impl NewmarkConstants {
    pub fn new(dt: f64, p: NewmarkParams) -> Self {
        let (g, b) = (p.gamma, p.beta);
        NewmarkConstants {
            dt,
            a: [
                1.0 / (b * dt * dt),
                g / (b * dt),
                1.0 / (b * dt),
                1.0 / (2.0 * b) - 1.0,
                g / b - 1.0,
                dt / 2.0 * (g / b - 2.0),
                dt * (1.0 - g),
                g * dt,
            ],
        }
    }

    /// The vectors multiplying M and C in the incremental load:
    /// w_m = a2 q̇ + a3 q̈, w_c = a4 q̇ + a5 q̈.
    pub fn load_vectors(&self, qd: &[f64], qdd: &[f64], wm: &mut [f64], wc: &mut [f64]) {
        let a = &self.a;
        for i in 0..qd.len() {
            wm[i] = a[2] * qd[i] + a[3] * qdd[i];
            wc[i] = a[4] * qd[i] + a[5] * qdd[i];
        }
    }

    /// Displacement, velocity and acceleration at the end of the step from the increment Δq.
    pub fn update(&self, q: &mut [f64], qd: &mut [f64], qdd: &mut [f64], dq: &[f64]) {
        let a = &self.a;
        for i in 0..q.len() {
            let acc = a[0] * dq[i] - a[2] * qd[i] - a[3] * qdd[i];
            q[i] += dq[i];
            qd[i] += a[6] * qdd[i] + a[7] * acc;
            qdd[i] = acc;
        }
    }
}

/// The acceleration form's predictors and correctors (Hughes, *The Finite Element Method*,
/// §9.1), the one home of the fast paths' Newmark arithmetic: from q, q̇, q̈ at t_n,
///   q̃ = q + Δt q̇ + Δt²(½ − β) q̈,  ṽ = q̇ + Δt(1 − γ) q̈;
/// after the solve for q̈_{n+1}, q_{n+1} = q̃ + βΔt² q̈_{n+1} and q̇_{n+1} = ṽ + γΔt q̈_{n+1}.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Predictor {
    /// Δt \[s\].
    pub dt: f64,
    /// Δt²(½ − β) \[s²\] and Δt(1 − γ) \[s\]: the weights of q̈_n in q̃ and ṽ.
    pub c_q: f64,
    pub c_v: f64,
    /// βΔt² \[s²\] and γΔt \[s\]: the weights of q̈_{n+1} in q_{n+1} and q̇_{n+1}.
    pub bdt2: f64,
    pub gdt: f64,
}

impl Predictor {
    pub fn new(dt: f64, p: NewmarkParams) -> Self {
        let (gamma, beta) = (p.gamma, p.beta);
        Predictor {
            dt,
            c_q: dt * dt * (0.5 - beta),
            c_v: dt * (1.0 - gamma),
            bdt2: beta * dt * dt,
            gdt: gamma * dt,
        }
    }

    /// (q̃, ṽ) of one coordinate with q, q̇, q̈ at t_n.
    #[inline]
    pub fn predict(&self, q: f64, qd: f64, qdd: f64) -> (f64, f64) {
        (q + self.dt * qd + self.c_q * qdd, qd + self.c_v * qdd)
    }

    /// q̃ and ṽ of whole vectors into `qt` and `vt`.
    pub fn predict_into(&self, q: &[f64], qd: &[f64], qdd: &[f64], qt: &mut [f64], vt: &mut [f64]) {
        for ((((qt, vt), &q), &qd), &qdd) in
            qt.iter_mut().zip(vt.iter_mut()).zip(q).zip(qd).zip(qdd)
        {
            (*qt, *vt) = self.predict(q, qd, qdd);
        }
    }

    /// q_{n+1} = q̃ + βΔt² q̈_{n+1} and q̇_{n+1} = ṽ + γΔt q̈_{n+1}, in place of the
    /// predictors.
    pub fn correct(&self, qt: &mut [f64], vt: &mut [f64], acc: &[f64]) {
        for ((q, v), &a) in qt.iter_mut().zip(vt.iter_mut()).zip(acc) {
            *q += self.bdt2 * a;
            *v += self.gdt * a;
        }
    }

    /// The increment Δq = Δt q̇ + Δt²(½ − β) q̈ + βΔt² q̈_{n+1} of one coordinate (q_{n+1} − q_n
    /// without forming q̃, whose q_n would cancel).
    #[inline]
    pub fn increment(&self, qd: f64, qdd: f64, acc: f64) -> f64 {
        self.dt * qd + self.c_q * qdd + self.bdt2 * acc
    }
}
