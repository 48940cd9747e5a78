//! Steady-state harmonic response of the linear rotor at a constant driver speed Ω
//! (docs/model.md#harmonic-response): the system the simulation integrates with the mesh at
//! its mean stiffness and the unbalances as prescribed rotating forces
//! (`UnbalanceModel::ConstantForce`), solved in the frequency domain with no transient:
//!
//!   M q̈ + (C + Ω G) q̇ + K q = F,   K = K_s + k̄_n v vᵀ,   C = α1 M + α2 K_s + C_d + c_n v vᵀ
//!   q(t) = Re(X e^{iωt}):   (K − ω² M + iω (C + Ω G)) X = F          (faer complex dense LU)
//!
//! K_s, C_d: the assembled structure (shafts, bearings, stops, the coupling of the drive
//! mode; [`RotorModel`]); α1, α2 the Rayleigh coefficients the simulation would compute
//! starting at Ω ([`Rayleigh::automatic`]) or given ones. Phases are those of Re(X e^{iωt})
//! with t = 0 where the driver angle φ1 = 0 (the simulation's start), in radians; a lag is a
//! negative phase. Units: X in m or rad per unit of the load's unit (N, N·m, or m of
//! transmission error).

use faer::linalg::solvers::Solve;
use faer::{Mat, c64};
use thiserror::Error;

use crate::analysis::modal::undamped_modes;
use crate::dof::{self, NODE_DOF, global_dof};
use crate::error::AnalysisError;
use crate::spec::error::SpecError;
use crate::spec::{DriveMode, RotorSpec};
use crate::structure::RotorModel;
use crate::structure::rayleigh::Rayleigh;

/// Which Rayleigh damping the harmonic system carries (the discrete dampers and the mesh
/// damping are always in).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum HarmonicDamping {
    /// What `Simulation::new` computes when it starts at the driver speed Ω: ratio λ [-] and
    /// band f_i, f_j \[Hz\], 0 = automatic (the first elastic frequency at rest with the mean
    /// mesh; the mesh frequency z1|Ω|/2π, 20 f_i at standstill). `SimulationOptions`'
    /// `damping_ratio`, `damping_f_i`, `damping_f_j`.
    Simulation { ratio: f64, f_i: f64, f_j: f64 },
    /// Fixed coefficients at every speed, e.g. `Simulation::rayleigh()`; zero for none.
    Fixed(Rayleigh),
}

impl Default for HarmonicDamping {
    /// The simulation's defaults: λ = 0.02, automatic band.
    fn default() -> Self {
        HarmonicDamping::Simulation {
            ratio: 0.02,
            f_i: 0.0,
            f_j: 0.0,
        }
    }
}

/// Why a harmonic solution cannot be formed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum HarmonicError {
    #[error(transparent)]
    Spec(#[from] SpecError),
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
    #[error(
        "the torque-driven mode (drive.mode = 1) has no steady state at a fixed speed: its train \
         is free, the rigid rotation is in the null space of K (singular), and its speed is a \
         state; use the dynamometer (0) or speed-driven (2) mode"
    )]
    FreeTrain,
    #[error(
        "singular dynamic stiffness at Ω = {speed} rad/s, ω = {omega} rad/s (a free rigid \
         motion at ω = 0, or an undamped resonance)"
    )]
    Singular { speed: f64, omega: f64 },
    #[error("{what} = {value}: {reason}")]
    Invalid {
        what: &'static str,
        value: f64,
        reason: &'static str,
    },
}

/// The linear system of a rotor, ready for harmonic solves.
#[derive(Debug, Clone)]
pub struct HarmonicModel {
    model: RotorModel,
    /// K_s + k̄_n v vᵀ [N/m, N·m/rad].
    stiffness: Mat<f64>,
    damping: HarmonicDamping,
    /// First elastic natural frequency at rest with the mean mesh \[Hz\] (automatic band).
    first_rest_hz: Option<f64>,
}

/// The steady response to one harmonic excitation: X over all DOF (model order).
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// Driver speed Ω \[rad/s\].
    pub speed: f64,
    /// Excitation frequency ω \[rad/s\] (≥ 0).
    pub frequency: f64,
    /// Complex amplitudes X [m, rad per unit load], node-major (`crate::dof`).
    pub q: Vec<c64>,
}

/// The response to the unbalance of one entry of `RotorSpec::unbalances`.
#[derive(Debug, Clone, PartialEq)]
pub struct UnbalanceResponse {
    /// Index in `RotorSpec::unbalances`.
    pub index: usize,
    /// Its node (1-based).
    pub node: usize,
    /// ω = |r_s Ω| \[rad/s\] and the response \[m, rad\].
    pub response: Response,
}

/// The response to a unit transmission error e(t) = cos(z1 Ω t) \[m, along the mesh normal\].
#[derive(Debug, Clone, PartialEq)]
pub struct MeshResponse {
    /// ω = z1 |Ω| and the response [m/m, rad/m].
    pub response: Response,
    /// Dynamic normal tooth force k̄_n (v·X − 1) + iω c_n v·X [N per m of TE].
    pub force: c64,
}

/// The orbit of one node at one frequency: y = Re(Y e^{iωt}), z = Re(Z e^{iωt}).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orbit {
    pub y: c64,
    pub z: c64,
    /// Sense of the node's shaft spin about +x (+1 or −1), for forward and backward.
    pub spin: f64,
}

impl Orbit {
    /// |Y| \[m\].
    pub fn amplitude_y(&self) -> f64 {
        self.y.norm()
    }
    /// arg Y \[rad\].
    pub fn phase_y(&self) -> f64 {
        self.y.arg()
    }
    /// |Z| \[m\].
    pub fn amplitude_z(&self) -> f64 {
        self.z.norm()
    }
    /// arg Z \[rad\].
    pub fn phase_z(&self) -> f64 {
        self.z.arg()
    }
    /// y + iz = R₊ e^{iωt} + R₋ e^{−iωt}, R₊ = (Y + iZ)/2, |R₋| = |Y − iZ|/2: the circles
    /// turning +y → +z and −y → … against it \[m\].
    fn circles(&self) -> (f64, f64) {
        let i = c64::new(0.0, 1.0);
        (
            (self.y + i * self.z).norm() / 2.0,
            (self.y - i * self.z).norm() / 2.0,
        )
    }
    /// Radius of the circle whirling in the sense of the spin \[m\].
    pub fn forward(&self) -> f64 {
        let (p, n) = self.circles();
        if self.spin >= 0.0 { p } else { n }
    }
    /// Radius of the circle whirling against the spin \[m\].
    pub fn backward(&self) -> f64 {
        let (p, n) = self.circles();
        if self.spin >= 0.0 { n } else { p }
    }
    /// Major semi-axis of the elliptic orbit, forward + backward \[m\].
    pub fn major(&self) -> f64 {
        self.forward() + self.backward()
    }
    /// Minor semi-axis |forward − backward| \[m\].
    pub fn minor(&self) -> f64 {
        (self.forward() - self.backward()).abs()
    }
}

impl Response {
    /// The orbit of a node (1-based) of `model`.
    pub fn orbit(&self, model: &HarmonicModel, node: usize) -> Orbit {
        let s = model.model.spec.shaft_of_node(node).unwrap_or(0);
        let spin = model.model.spec.speed_ratio(s) * self.speed;
        Orbit {
            y: self.q[global_dof(node, dof::Y)],
            z: self.q[global_dof(node, dof::Z)],
            spin: if spin < 0.0 { -1.0 } else { 1.0 },
        }
    }

    /// The deflected shape: (node, Y, Z) at every node of both shafts.
    pub fn shape(&self) -> Vec<(usize, c64, c64)> {
        (0..self.q.len() / NODE_DOF)
            .map(|k| {
                let node = k + 1;
                (
                    node,
                    self.q[global_dof(node, dof::Y)],
                    self.q[global_dof(node, dof::Z)],
                )
            })
            .collect()
    }
}

impl HarmonicModel {
    /// Assemble the rotor of `spec` (the drive mode's couplings as the simulation does); the
    /// torque-driven mode is refused ([`HarmonicError::FreeTrain`]).
    pub fn new(spec: &RotorSpec, damping: HarmonicDamping) -> Result<Self, HarmonicError> {
        if spec.drive.mode == DriveMode::Torque {
            return Err(HarmonicError::FreeTrain);
        }
        let model = RotorModel::new(spec)?;
        let stiffness = &model.stiffness + model.mean_mesh_stiffness();
        let first_rest_hz = match damping {
            HarmonicDamping::Simulation { .. } => {
                undamped_modes(model.mass.as_ref(), stiffness.as_ref())?
                    .frequencies_hz()
                    .first()
                    .copied()
            }
            HarmonicDamping::Fixed(_) => None,
        };
        Ok(HarmonicModel {
            model,
            stiffness,
            damping,
            first_rest_hz,
        })
    }

    /// The assembled structure.
    pub fn model(&self) -> &RotorModel {
        &self.model
    }

    /// K_s + k̄_n v vᵀ.
    pub fn stiffness(&self) -> &Mat<f64> {
        &self.stiffness
    }

    /// The Rayleigh coefficients at driver speed Ω \[rad/s\].
    pub fn rayleigh(&self, speed: f64) -> Result<Rayleigh, HarmonicError> {
        Ok(match self.damping {
            HarmonicDamping::Simulation { ratio, f_i, f_j } => {
                let mesh_hz = self
                    .model
                    .mesh
                    .as_ref()
                    .map_or(0.0, |m| m.z1 * speed.abs() / std::f64::consts::TAU);
                Rayleigh::automatic(ratio, f_i, f_j, self.first_rest_hz, mesh_hz)?
            }
            HarmonicDamping::Fixed(r) => r,
        })
    }

    /// C = C0 (Rayleigh + discrete dampers, as the simulation) + c_n v vᵀ at speed Ω.
    pub fn damping_matrix(&self, speed: f64) -> Result<Mat<f64>, HarmonicError> {
        let mut c = self.model.constant_damping(&self.rayleigh(speed)?);
        if let Some(m) = &self.model.mesh {
            m.add_scaled_to(&mut c, m.damping);
        }
        Ok(c)
    }

    /// D(Ω, ω) = K − ω² M + iω (C + Ω G).
    pub fn dynamic_stiffness(&self, speed: f64, omega: f64) -> Result<Mat<c64>, HarmonicError> {
        for (what, value) in [("speed", speed), ("frequency", omega)] {
            if !value.is_finite() {
                return Err(HarmonicError::Invalid {
                    what,
                    value,
                    reason: "must be finite",
                });
            }
        }
        let c = self.damping_matrix(speed)?;
        let (m, k, g) = (&self.model.mass, &self.stiffness, &self.model.gyroscopic);
        let n = self.model.dof_count();
        Ok(Mat::from_fn(n, n, |i, j| {
            c64::new(
                k[(i, j)] - omega * omega * m[(i, j)],
                omega * (c[(i, j)] + speed * g[(i, j)]),
            )
        }))
    }

    /// X = D(Ω, ω)⁻¹ F for each column of `loads` (n × k).
    pub fn solve(
        &self,
        speed: f64,
        omega: f64,
        loads: &Mat<c64>,
    ) -> Result<Mat<c64>, HarmonicError> {
        let n = self.model.dof_count();
        if loads.nrows() != n {
            return Err(HarmonicError::Invalid {
                what: "load rows",
                value: loads.nrows() as f64,
                reason: "must equal the number of DOF",
            });
        }
        let x = self
            .dynamic_stiffness(speed, omega)?
            .partial_piv_lu()
            .solve(loads);
        let finite = (0..x.ncols())
            .all(|j| (0..n).all(|i| x[(i, j)].re.is_finite() && x[(i, j)].im.is_finite()));
        if finite {
            Ok(x)
        } else {
            Err(HarmonicError::Singular { speed, omega })
        }
    }

    /// Column j of the receptance H(Ω, ω) = D⁻¹: the response of every DOF to a unit force
    /// or torque cos(ωt) at global DOF `input` [m/N, rad/N, m/(N·m), rad/(N·m)].
    pub fn frf(&self, speed: f64, omega: f64, input: usize) -> Result<Response, HarmonicError> {
        let n = self.model.dof_count();
        if input >= n {
            return Err(HarmonicError::Invalid {
                what: "input DOF",
                value: input as f64,
                reason: "out of range",
            });
        }
        let mut f = Mat::zeros(n, 1);
        f[(input, 0)] = c64::new(1.0, 0.0);
        self.response(speed, omega, &f)
    }

    fn response(&self, speed: f64, omega: f64, f: &Mat<c64>) -> Result<Response, HarmonicError> {
        let x = self.solve(speed, omega, f)?;
        Ok(Response {
            speed,
            frequency: omega,
            q: (0..x.nrows()).map(|i| x[(i, 0)]).collect(),
        })
    }

    /// The steady response to each unbalance of the specification (m_u e > 0), at its own
    /// frequency ω = |r_s Ω|. Its force (`gear/eccentric_mass.rs`, ConstantForce model at
    /// constant speed) is m_u e Θ̇² (cos(Θ + γ), sin(Θ + γ)) on (y, z), Θ = r_s Ω t: with
    /// s = sgn(r_s Ω) the phasors are F_y = m_u e ω² e^{isγ}, F_z = −is F_y.
    pub fn unbalance_response(&self, speed: f64) -> Result<Vec<UnbalanceResponse>, HarmonicError> {
        let spec = &self.model.spec;
        let n = self.model.dof_count();
        let mut out = Vec::new();
        for (index, u) in spec.unbalances.iter().enumerate() {
            if u.mass * u.eccentricity == 0.0 {
                continue;
            }
            let r = spec.speed_ratio(spec.shaft_of_node(u.node).unwrap_or(0)) * speed;
            let (omega, s) = (r.abs(), if r < 0.0 { -1.0 } else { 1.0 });
            let fy = c64::from_polar(u.mass * u.eccentricity * omega * omega, s * u.phase);
            let mut f = Mat::zeros(n, 1);
            f[(global_dof(u.node, dof::Y), 0)] = fy;
            f[(global_dof(u.node, dof::Z), 0)] = c64::new(0.0, -s) * fy;
            out.push(UnbalanceResponse {
                index,
                node: u.node,
                response: self.response(speed, omega, &f)?,
            });
        }
        Ok(out)
    }

    /// The steady response to a unit transmission error e(t) = cos(z1 Ω t) along the mesh
    /// normal: the tooth force k̄_n (v·q − e) (`gear/mesh.rs`: δ_n = v·q, force −v F_n on
    /// q) puts F = k̄_n v e on the right-hand side at ω = z1 |Ω|. None without a gear pair.
    pub fn mesh_response(&self, speed: f64) -> Result<Option<MeshResponse>, HarmonicError> {
        let Some(mesh) = &self.model.mesh else {
            return Ok(None);
        };
        let kn = mesh.mean_normal_stiffness();
        let omega = mesh.z1 * speed.abs();
        let mut f = Mat::zeros(self.model.dof_count(), 1);
        for (&d, &v) in mesh.dofs.iter().zip(mesh.v.iter()) {
            f[(d, 0)] = c64::new(kn * v, 0.0);
        }
        let response = self.response(speed, omega, &f)?;
        let delta: c64 = mesh
            .dofs
            .iter()
            .zip(mesh.v.iter())
            .map(|(&d, &v)| response.q[d] * v)
            .sum();
        let force = (delta - c64::new(1.0, 0.0)) * kn + c64::new(0.0, omega * mesh.damping) * delta;
        Ok(Some(MeshResponse { response, force }))
    }
}
