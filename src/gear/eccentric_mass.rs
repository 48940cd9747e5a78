//! Eccentric (unbalance) mass element of a gear node.
//!
//! Source: paper Section 2.2 ("Eccentric Mass Element", Eqs. (11)–(30)), **re-derived**
//! here because the printed equations are garbled, plus the corrections recorded in
//! docs/model.md#the-papers-printing-errors-and-what-the-code-does-instead:
//! the unbalance force acts on the lateral (y, z) DOFs, and the paper's torsional
//! diagonal K_u(θx, θx) = m_u e² Θ̇² is spurious (omitted unless `paper_faithful`).
//!
//! # Symbols (SI units)
//! - m_u — eccentric point mass \[kg\] ([`EccentricMass::mass`]; paper `m_u`).
//! - e — radius of the point mass from the gear centre \[m\] ([`EccentricMass::eccentricity`]; paper `e`).
//! - γ — initial phase of the point mass, from +y toward +z \[rad\] ([`EccentricMass::phase`]; paper `γ_u`).
//! - Θ(t) — nominal rotation of the gear, signed about +x \[rad\] (paper `θ_u = Ωt`);
//!   driver Θ = ∫Ω dt, driven gear Θ = −∫Ω·z1/z2 dt.
//! - Θ̇, Θ̈ — nominal angular speed \[rad/s\] and acceleration \[rad/s²\] of that gear.
//! - x, y, z — displacements of the gear node \[m\]; θx — vibratory torsion angle of the
//!   node relative to Θ \[rad\] (paper `ψ_u`).
//! - ψ = Θ + θx + γ — angle of the point mass from +y toward +z \[rad\]; ψ0 = Θ + γ its
//!   nominal value; s = sin ψ0, c = cos ψ0.
//!
//! The element acts on the local DOFs q = (x, y, z, θx), which are the first four of the
//! node's six DOFs (x, y, z, θx, θy, θz); see [`NODE_DOFS`]. Disk tilt is
//! neglected (as in the paper), so θy, θz do not appear.
//!
//! # Exact equations
//! Position of the point mass: R = (x, y + e cos ψ, z + e sin ψ), so
//! Ṙ = (ẋ, ẏ − e ψ̇ sin ψ, ż + e ψ̇ cos ψ) with ψ̇ = Θ̇ + θ̇x, and
//!
//! T = ½ m_u \[ẋ² + ẏ² + ż² + e² ψ̇² − 2 e ψ̇ ẏ sin ψ + 2 e ψ̇ ż cos ψ\].
//!
//! Lagrange's operator Q_j = d/dt(∂T/∂q̇_j) − ∂T/∂q_j (with ψ̈ = Θ̈ + θ̈x) gives, exactly
//! (the velocity terms of the θx equation cancel between d/dt ∂T/∂θ̇x and ∂T/∂θx):
//!
//! ```text
//! Q_x  = m_u ẍ
//! Q_y  = m_u [ ÿ − e (ψ̈ sin ψ + ψ̇² cos ψ) ]
//! Q_z  = m_u [ z̈ + e (ψ̈ cos ψ − ψ̇² sin ψ) ]
//! Q_θx = m_u e [ e ψ̈ − ÿ sin ψ + z̈ cos ψ ]
//! ```
//!
//! (Q = m_u R̈·∂R/∂q: Q_y, Q_z are the mass's inertia force, Q_θx its inertia moment about
//! the node.) The element sits on the left-hand side of the node's equations:
//! (rest of the rotor) + Q = external forces. It is evaluated by
//! [`EccentricMass::exact_generalized_inertia_force`] (generic over [`TrigScalar`] so that
//! tests can use complex-step differentiation).
//!
//! # Linearized element
//! For small vibratory y, z, θx and their rates about the prescribed nominal motion,
//! sin ψ ≈ s + c θx, cos ψ ≈ c − s θx, ψ̇² ≈ Θ̇² + 2 Θ̇ θ̇x, and products of vibratory
//! quantities (e.g. θx ÿ) are dropped. The result is
//! M_u(t) q̈ + C_u(t) q̇ + K_u(t) q = F_u(t) on q = (x, y, z, θx):
//!
//! ```text
//!          x     y     z       θx
//! M_u = [ m     0     0       0        ]     C_u = [ 0 0 0  0            ]
//!       [ 0     m     0      −m e s    ]           [ 0 0 0 −2 m e Θ̇ c    ]
//!       [ 0     0     m       m e c    ]           [ 0 0 0 −2 m e Θ̇ s    ]
//!       [ 0    −m e s m e c   m e²     ]           [ 0 0 0  0            ]
//!
//! K_u = [ 0 0 0  0                    ]     F_u = [ 0                      ]
//!       [ 0 0 0  m e (Θ̇² s − Θ̈ c)     ]           [ m e (Θ̇² c + Θ̈ s)       ]
//!       [ 0 0 0 −m e (Θ̇² c + Θ̈ s)     ]           [ m e (Θ̇² s − Θ̈ c)       ]
//!       [ 0 0 0  κ                    ]           [ −m e² Θ̈               ]
//! ```
//!
//! with m = m_u, κ = 0 by default and κ = m_u e² Θ̇² with `paper_faithful` (the paper's
//! spurious term, positive as printed). M_u is symmetric positive semi-definite and
//! singular: M_u = m_u JᵀJ with J = ∂R/∂q (3×4), because a point mass has only three
//! translational DOFs; the gear's own mass and polar inertia make the assembled mass
//! matrix definite. C_u and K_u are asymmetric: non-zero only in the θx column of the
//! y and z rows. F_u = −Q(q = q̇ = q̈ = 0): the rotating unbalance force of magnitude
//! m_u e Θ̇² along the radius (c, s), plus the tangential term −m_u e Θ̈ along the
//! direction of motion t̂ = (−s, c) (the reaction to accelerating the mass), plus the
//! torque −m_u e² Θ̈ needed to spin the mass up.
//!
//! # Constant + time-varying split, low rank
//! [`EccentricMass::constant_mass`] = diag(m_u, m_u, m_u, m_u e²) never changes;
//! [`EccentricMass::varying`] holds the rest, so `constant_mass() + varying() == terms()`
//! for the dynamic model. Every varying matrix is supported on the θx row and column:
//!
//! ```text
//! ΔM = u_m e_θᵀ + e_θ u_mᵀ,  u_m = m e (0, −s, c, 0)
//! ΔC = u_c e_θᵀ,             u_c = −2 m e Θ̇ (0, c, s, 0)
//! ΔK = u_k e_θᵀ,             u_k = (0, m e (Θ̇² s − Θ̈ c), −m e (Θ̇² c + Θ̈ s), κ)
//! ```
//!
//! so the integrator's effective matrix a0·ΔM + a1·ΔC + ΔK = p e_θᵀ + e_θ rᵀ with
//! p = a0 u_m + a1 u_c + u_k, r = a0 u_m ([`VaryingLowRank::effective`]). A matrix whose
//! non-zeros lie in one row and one column equals U Vᵀ with U = \[p, e_θ\], V = \[e_θ, r\]
//! (4×2), hence has rank ≤ 2 — whatever the speed or angle — and a factored constant
//! matrix can be updated with a 2×2 Sherman–Morrison–Woodbury capacitance system
//! ([`ThetaCross::factors`]). ΔM alone has rank exactly 2 when m_u e ≠ 0 (eigenvalues
//! ±m_u e, since u_m ⟂ e_θ); the only DOFs involved are (y, z, θx).
//!
//! # Models
//! [`UnbalanceModel::None`]: nothing. [`UnbalanceModel::ConstantForce`]: the classic
//! prescribed rotating force on (y, z) only, no matrices; **we include the tangential
//! m_u e Θ̈ term** (it is still a prescribed force and vanishes at constant speed, so the
//! classic F = m e Ω² is recovered) but not the θx torque −m_u e² Θ̈, because in the classic
//! model the unbalance mass is not part of the rotor's inertia. [`UnbalanceModel::Dynamic`]:
//! the full linearized element above.

use std::ops::{Add, Mul, Neg, Sub};

use nalgebra::{Matrix4, Matrix4x2, Vector4};
use serde::{Deserialize, Serialize};
use thiserror::Error;

use crate::dof;

/// The node DOFs the element acts on, in the element's local order (x, y, z, θx).
pub const NODE_DOFS: [usize; 4] = [dof::X, dof::Y, dof::Z, dof::THETA_X];
/// Local index (position in [`NODE_DOFS`]) of the axial DOF x.
pub const DOF_X: usize = 0;
/// Local index of the lateral DOF y.
pub const DOF_Y: usize = 1;
/// Local index of the lateral DOF z.
pub const DOF_Z: usize = 2;
/// Local index of the torsion DOF θx.
pub const DOF_THETA_X: usize = 3;

/// Errors of the eccentric mass element.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum EccentricMassError {
    /// A parameter is out of range (field name, offending value, requirement).
    #[error("eccentric mass: `{field}` = {value} is invalid ({requirement})")]
    InvalidParameter {
        /// Name of the field.
        field: &'static str,
        /// Offending value.
        value: f64,
        /// What the value must satisfy.
        requirement: &'static str,
    },
    /// An integer model code (`unbalance.model`) that is not one of [`UnbalanceModel::CODES`].
    #[error("unbalance model: unknown code {0} ({codes})", codes = UnbalanceModel::CODES)]
    UnknownModelCode(i64),
}

/// Eccentric point mass on a gear (paper Section 2.2; default case 0.2 kg at 0.02 m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EccentricMass {
    /// m_u — unbalance mass \[kg\], finite, ≥ 0 (paper `m_u`).
    pub mass: f64,
    /// e — radius of the mass from the gear centre \[m\], finite, ≥ 0 (paper `e`).
    pub eccentricity: f64,
    /// γ — initial phase from +y toward +z \[rad\], finite (paper `γ_u`).
    pub phase: f64,
}

/// Which unbalance model to use (FMU Integer parameter `unbalance.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum UnbalanceModel {
    /// Code 0: no unbalance.
    None = 0,
    /// Code 1: classic prescribed rotating force m_u e (Θ̇² r̂ − Θ̈ t̂) on (y, z), no matrices.
    ConstantForce = 1,
    /// Code 2: dynamic eccentric element M_u(t), C_u(t), K_u(t), F_u(t) (paper Section 2.2).
    Dynamic = 2,
}

impl UnbalanceModel {
    /// The integer codes in words (the FMU's `unbalance.model` description quotes them).
    pub const CODES: &'static str =
        "0 none, 1 constant rotating force, 2 dynamic eccentric element";

    /// Model from its integer code ([`Self::CODES`]).
    pub fn from_code(code: i64) -> Result<Self, EccentricMassError> {
        match code {
            0 => Ok(Self::None),
            1 => Ok(Self::ConstantForce),
            2 => Ok(Self::Dynamic),
            other => Err(EccentricMassError::UnknownModelCode(other)),
        }
    }

    /// Integer code of the model (inverse of [`UnbalanceModel::from_code`]).
    pub fn code(self) -> i64 {
        self as i64
    }
}

/// Element contribution on the local DOFs (x, y, z, θx): M q̈ + C q̇ + K q = F.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EccentricTerms {
    /// M_u — mass matrix \[kg, kg·m, kg·m²\].
    pub m: Matrix4<f64>,
    /// C_u — velocity (Coriolis) matrix \[kg/s, kg·m/s\].
    pub c: Matrix4<f64>,
    /// K_u — stiffness-like matrix \[kg/s², kg·m/s²\].
    pub k: Matrix4<f64>,
    /// F_u — generalized force \[N, N·m\] (right-hand side).
    pub f: Vector4<f64>,
}

impl EccentricTerms {
    /// All matrices and the force zero.
    pub fn zero() -> Self {
        Self {
            m: Matrix4::zeros(),
            c: Matrix4::zeros(),
            k: Matrix4::zeros(),
            f: Vector4::zeros(),
        }
    }
}

/// A 4×4 matrix supported on the θx row and column: Δ = col·e_θᵀ + e_θ·rowᵀ.
///
/// Convention: `row[DOF_THETA_X] == 0`, so the diagonal (θx, θx) entry is held once, in `col`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThetaCross {
    /// The θx column of Δ (includes the diagonal entry).
    pub col: Vector4<f64>,
    /// The θx row of Δ without the diagonal entry.
    pub row: Vector4<f64>,
}

impl ThetaCross {
    /// The zero update.
    pub fn zero() -> Self {
        Self {
            col: Vector4::zeros(),
            row: Vector4::zeros(),
        }
    }

    /// Dense 4×4 matrix col·e_θᵀ + e_θ·rowᵀ.
    pub fn to_matrix(&self) -> Matrix4<f64> {
        let mut out = Matrix4::zeros();
        out.set_column(DOF_THETA_X, &self.col);
        for j in 0..4 {
            out[(DOF_THETA_X, j)] += self.row[j];
        }
        out
    }

    /// Factors (U, V) with Δ = U Vᵀ: U = \[col, e_θ\], V = \[e_θ, row\] (rank ≤ 2).
    pub fn factors(&self) -> (Matrix4x2<f64>, Matrix4x2<f64>) {
        let e_theta = Vector4::ith(DOF_THETA_X, 1.0);
        let u = Matrix4x2::from_columns(&[self.col, e_theta]);
        let v = Matrix4x2::from_columns(&[e_theta, self.row]);
        (u, v)
    }

    /// a·self + b·other (the set of such matrices is a linear space).
    pub fn combine(&self, a: f64, other: &ThetaCross, b: f64) -> ThetaCross {
        ThetaCross {
            col: self.col * a + other.col * b,
            row: self.row * a + other.row * b,
        }
    }
}

/// Time-varying part of the dynamic element in low-rank form (see module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VaryingLowRank {
    /// ΔM = u_m e_θᵀ + e_θ u_mᵀ \[kg·m\].
    pub m: ThetaCross,
    /// ΔC = u_c e_θᵀ \[kg·m/s\].
    pub c: ThetaCross,
    /// ΔK = u_k e_θᵀ \[kg·m/s², kg·m²/s² on (θx, θx)\].
    pub k: ThetaCross,
    /// F_u \[N, N·m\] (entirely time-varying).
    pub f: Vector4<f64>,
}

impl VaryingLowRank {
    /// a0·ΔM + a1·ΔC + ΔK as one rank ≤ 2 update (e.g. Newmark a0 = 1/(β h²), a1 = γ/(β h)).
    pub fn effective(&self, a0: f64, a1: f64) -> ThetaCross {
        ThetaCross {
            col: self.m.col * a0 + self.c.col * a1 + self.k.col,
            row: self.m.row * a0 + self.c.row * a1 + self.k.row,
        }
    }
}

/// Minimal scalar for [`EccentricMass::exact_generalized_inertia_force_generic`]:
/// ring operations plus sin and cos (implement it for a complex or dual type in tests).
pub trait TrigScalar:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    /// Embed a real constant.
    fn from_f64(value: f64) -> Self;
    /// Sine.
    fn sin(self) -> Self;
    /// Cosine.
    fn cos(self) -> Self;
}

impl TrigScalar for f64 {
    fn from_f64(value: f64) -> Self {
        value
    }
    fn sin(self) -> Self {
        f64::sin(self)
    }
    fn cos(self) -> Self {
        f64::cos(self)
    }
}

impl EccentricMass {
    /// The paper's default unbalance (Section 4): 0.2 kg at 0.02 m, zero phase.
    pub const PAPER_DEFAULT: EccentricMass = EccentricMass {
        mass: 0.2,
        eccentricity: 0.02,
        phase: 0.0,
    };

    /// Check mass ≥ 0 finite, eccentricity ≥ 0 finite, phase finite.
    pub fn validate(&self) -> Result<(), EccentricMassError> {
        let nonneg = "must be finite and >= 0";
        if !(self.mass.is_finite() && self.mass >= 0.0) {
            return Err(EccentricMassError::InvalidParameter {
                field: "mass",
                value: self.mass,
                requirement: nonneg,
            });
        }
        if !(self.eccentricity.is_finite() && self.eccentricity >= 0.0) {
            return Err(EccentricMassError::InvalidParameter {
                field: "eccentricity",
                value: self.eccentricity,
                requirement: nonneg,
            });
        }
        if !self.phase.is_finite() {
            return Err(EccentricMassError::InvalidParameter {
                field: "phase",
                value: self.phase,
                requirement: "must be finite",
            });
        }
        Ok(())
    }

    /// Classic rotating-force magnitude m_u e Θ̇² \[N\] at speed `theta_dot` \[rad/s\].
    pub fn rotating_force_magnitude(&self, theta_dot: f64) -> f64 {
        self.mass * self.eccentricity * theta_dot * theta_dot
    }

    /// Element contribution for `model` at nominal Θ \[rad\], Θ̇ \[rad/s\], Θ̈ \[rad/s²\].
    ///
    /// `paper_faithful` (Dynamic only) adds the paper's spurious K_u(θx, θx) = m_u e² Θ̇².
    pub fn terms(
        &self,
        model: UnbalanceModel,
        theta: f64,
        theta_dot: f64,
        theta_ddot: f64,
        paper_faithful: bool,
    ) -> EccentricTerms {
        match model {
            UnbalanceModel::None => EccentricTerms::zero(),
            UnbalanceModel::ConstantForce => {
                let mut out = EccentricTerms::zero();
                let f = self.dynamic_force(theta, theta_dot, theta_ddot);
                out.f[DOF_Y] = f[DOF_Y];
                out.f[DOF_Z] = f[DOF_Z];
                out
            }
            UnbalanceModel::Dynamic => {
                let mut out = self.varying(theta, theta_dot, theta_ddot, paper_faithful);
                out.m += self.constant_mass();
                out
            }
        }
    }

    /// Constant part of M_u (dynamic model): diag(m_u, m_u, m_u, m_u e²).
    pub fn constant_mass(&self) -> Matrix4<f64> {
        let m = self.mass;
        Matrix4::from_diagonal(&Vector4::new(m, m, m, m * self.eccentricity.powi(2)))
    }

    /// Time-varying part of the dynamic element: `constant_mass() + varying() == terms(Dynamic)`.
    pub fn varying(
        &self,
        theta: f64,
        theta_dot: f64,
        theta_ddot: f64,
        paper_faithful: bool,
    ) -> EccentricTerms {
        let lr = self.varying_low_rank(theta, theta_dot, theta_ddot, paper_faithful);
        EccentricTerms {
            m: lr.m.to_matrix(),
            c: lr.c.to_matrix(),
            k: lr.k.to_matrix(),
            f: lr.f,
        }
    }

    /// Time-varying part of the dynamic element as θx-row/column vectors (rank ≤ 2 each).
    pub fn varying_low_rank(
        &self,
        theta: f64,
        theta_dot: f64,
        theta_ddot: f64,
        paper_faithful: bool,
    ) -> VaryingLowRank {
        let me = self.mass * self.eccentricity;
        let (s, c) = (theta + self.phase).sin_cos();
        let w2 = theta_dot * theta_dot;
        let u_m = Vector4::new(0.0, -me * s, me * c, 0.0);
        let u_c = Vector4::new(
            0.0,
            -2.0 * me * theta_dot * c,
            -2.0 * me * theta_dot * s,
            0.0,
        );
        let kappa = if paper_faithful {
            me * self.eccentricity * w2
        } else {
            0.0
        };
        let u_k = Vector4::new(
            0.0,
            me * (w2 * s - theta_ddot * c),
            -me * (w2 * c + theta_ddot * s),
            kappa,
        );
        VaryingLowRank {
            m: ThetaCross { col: u_m, row: u_m },
            c: ThetaCross {
                col: u_c,
                row: Vector4::zeros(),
            },
            k: ThetaCross {
                col: u_k,
                row: Vector4::zeros(),
            },
            f: self.dynamic_force(theta, theta_dot, theta_ddot),
        }
    }

    /// F_u of the dynamic element = −Q(q = q̇ = q̈ = 0) \[N, N·m\] on (x, y, z, θx).
    fn dynamic_force(&self, theta: f64, theta_dot: f64, theta_ddot: f64) -> Vector4<f64> {
        let me = self.mass * self.eccentricity;
        let (s, c) = (theta + self.phase).sin_cos();
        let w2 = theta_dot * theta_dot;
        Vector4::new(
            0.0,
            me * (w2 * c + theta_ddot * s),
            me * (w2 * s - theta_ddot * c),
            -me * self.eccentricity * theta_ddot,
        )
    }

    /// Exact Q = d/dt(∂T/∂q̇) − ∂T/∂q of the point mass on (x, y, z, θx) \[N, N·m\],
    /// with ψ = Θ + θx + γ kept nonlinear (see module doc). f64 wrapper.
    pub fn exact_generalized_inertia_force(
        &self,
        q: &Vector4<f64>,
        q_dot: &Vector4<f64>,
        q_ddot: &Vector4<f64>,
        theta: f64,
        theta_dot: f64,
        theta_ddot: f64,
    ) -> Vector4<f64> {
        let out = self.exact_generalized_inertia_force_generic(
            [q[0], q[1], q[2], q[3]],
            [q_dot[0], q_dot[1], q_dot[2], q_dot[3]],
            [q_ddot[0], q_ddot[1], q_ddot[2], q_ddot[3]],
            theta,
            theta_dot,
            theta_ddot,
        );
        Vector4::from(out)
    }

    /// Exact Q (as [`EccentricMass::exact_generalized_inertia_force`]) over any [`TrigScalar`].
    pub fn exact_generalized_inertia_force_generic<S: TrigScalar>(
        &self,
        q: [S; 4],
        q_dot: [S; 4],
        q_ddot: [S; 4],
        theta: S,
        theta_dot: S,
        theta_ddot: S,
    ) -> [S; 4] {
        let m = S::from_f64(self.mass);
        let e = S::from_f64(self.eccentricity);
        let psi = theta + q[DOF_THETA_X] + S::from_f64(self.phase);
        let psi_dot = theta_dot + q_dot[DOF_THETA_X];
        let psi_ddot = theta_ddot + q_ddot[DOF_THETA_X];
        let (s, c) = (psi.sin(), psi.cos());
        let w2 = psi_dot * psi_dot;
        let (x_dd, y_dd, z_dd) = (q_ddot[DOF_X], q_ddot[DOF_Y], q_ddot[DOF_Z]);
        [
            m * x_dd,
            m * (y_dd - e * (psi_ddot * s + w2 * c)),
            m * (z_dd + e * (psi_ddot * c - w2 * s)),
            m * e * (e * psi_ddot - y_dd * s + z_dd * c),
        ]
    }
}
