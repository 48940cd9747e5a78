//! Gear mesh stiffness: ISO 6336-1 method B mean values, a time-varying mesh
//! stiffness (TVMS) from the contact-line length on the plane of action, and
//! user tables.
//!
//! # Plane / direction convention
//! ISO 6336-1 gives c′ and cγα per unit face width for a force along the line
//! of action in the **transverse** plane (the resonance speed of ISO 6336-1,
//! `nE1 = 30000/(π z1) √(cγα / mred)`, combines cγα with the reduced mass per
//! face width `mred = J/(rb²)` taken on the transverse base circles). All
//! stiffnesses returned here are therefore **transverse**: force `Fbt` along
//! the transverse line of action, deflection `δt = rb1 φ1 + rb2 φ2` (sum of
//! base-circle arc displacements). In the flank-normal direction
//! (`Fn = Fbt / cos βb`, `δn = δt cos βb`) the stiffness is
//! `k_normal = k_transverse / cos²βb`; see [`Plane`] and
//! [`MeshStiffness::mean_stiffness_along`].
//!
//! # Mesh phase convention
//! The mesh phase is `p = z1 φ1` \[rad\] (φ1 = driver rotation); one mesh period
//! is `2π` in `p` (the driver turns one transverse base pitch). `p = 0` is the
//! instant at which a contact line enters the plane of action at the start of
//! active contact A (where the driven gear's tip circle cuts the line of
//! action) at the face end `y = 0`. For a helical pair the contact line is
//! `x = s − y tan βb` on the plane of action (x along the path of contact from
//! A, 0 ≤ x ≤ gα; y axial, 0 ≤ y ≤ b), with `s_k(p) = pbt (p/2π + k)`.

mod contact_lines;
mod iso6336;
mod periodic;

pub use iso6336::{
    ISO_Q_COEFFS, IsoStiffness, IsoStiffnessOptions, N_PER_MM_UM, iso6336_stiffness,
};

use contact_lines::PlaneOfAction;
use periodic::Periodic;

use crate::spec::gear_geometry::GearGeometry;
use crate::spec::mesh_model::{MeshError, MeshModel};
use crate::spec::mesh_table::validate_table;
use serde::{Deserialize, Serialize};

/// Direction in which a stiffness is expressed (see module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Plane {
    /// Along the transverse line of action (ISO 6336 convention).
    Transverse,
    /// Along the normal to the flank (normal line of action): `k_t / cos²βb`.
    Normal,
}

/// Mesh stiffness as a function of the mesh phase `p = z1 φ1` (transverse
/// direction, N/m; see module docs for the conventions).
#[derive(Debug, Clone, PartialEq)]
pub struct MeshStiffness {
    model: MeshModel,
    iso: IsoStiffness,
    cos_bb: f64,
    /// stiffness per unit contact-line length k_line [N/m²] (TVMS normalisation)
    k_line: f64,
    stiffness: Periodic,
    length: Periodic,
    plane: PlaneOfAction,
}

impl MeshStiffness {
    /// Build the stiffness model. The ISO mean is always computed (it is the
    /// value of `ConstantMean` and the normalisation of `TimeVarying`).
    ///
    /// TVMS normalisation: the mean contact-line length over a period is
    /// exactly `L̄ = b εα / cos βb`, so `k_line = k_mean / L̄` and
    /// `k(p) = k_line L(p)` has mean `k_mean`.
    pub fn new(
        geometry: &GearGeometry,
        model: MeshModel,
        iso_options: &IsoStiffnessOptions,
    ) -> Result<MeshStiffness, MeshError> {
        let iso = iso6336_stiffness(geometry, iso_options)?;
        let plane = PlaneOfAction::new(geometry);
        let length = Periodic::from_linear_pieces(plane.breakpoints(), |p| plane.length(p));
        let mean_length = geometry.params.face_width * geometry.transverse_contact_ratio
            / geometry.base_helix_angle.cos();
        let k_line = iso.k_mean / mean_length;
        let stiffness = match &model {
            MeshModel::ConstantMean => Periodic::constant(iso.k_mean),
            MeshModel::TimeVarying => length.scaled(k_line),
            MeshModel::Table(points) => {
                validate_table(points)?;
                Periodic::from_nodes(points)
            }
        };
        Ok(MeshStiffness {
            model,
            iso,
            cos_bb: geometry.base_helix_angle.cos(),
            k_line,
            stiffness,
            length,
            plane,
        })
    }

    /// Mesh stiffness [N/m] (transverse) at mesh phase `p` \[rad\], any real `p`
    /// (period 2π). No allocation, O(log n).
    #[inline]
    pub fn stiffness(&self, mesh_phase: f64) -> f64 {
        self.stiffness.eval(mesh_phase)
    }

    /// Stiffness at phase `p` expressed in `plane`.
    pub fn stiffness_along(&self, mesh_phase: f64, plane: Plane) -> f64 {
        self.to_plane(self.stiffness(mesh_phase), plane)
    }

    /// Exact mean over one mesh period [N/m] (integral of the breakpoint table).
    pub fn mean(&self) -> f64 {
        self.stiffness.mean()
    }

    /// Exact minimum over one period [N/m] (includes one-sided limits at jumps).
    pub fn min(&self) -> f64 {
        self.stiffness.min()
    }

    /// Exact maximum over one period [N/m] (includes one-sided limits at jumps).
    pub fn max(&self) -> f64 {
        self.stiffness.max()
    }

    /// Mean stiffness in the chosen plane: transverse value, or
    /// `k_t / cos²βb` along the flank normal.
    pub fn mean_stiffness_along(&self, plane: Plane) -> f64 {
        self.to_plane(self.mean(), plane)
    }

    fn to_plane(&self, k_t: f64, plane: Plane) -> f64 {
        match plane {
            Plane::Transverse => k_t,
            Plane::Normal => k_t / (self.cos_bb * self.cos_bb),
        }
    }

    /// ISO 6336-1 method B results.
    pub fn iso(&self) -> &IsoStiffness {
        &self.iso
    }

    /// The model in use.
    pub fn model(&self) -> &MeshModel {
        &self.model
    }

    /// TVMS stiffness per unit contact-line length k_line [N/m²].
    pub fn stiffness_per_line_length(&self) -> f64 {
        self.k_line
    }

    /// Total instantaneous contact-line length on the plane of action \[m\]
    /// (geometric, independent of the model). O(log n).
    pub fn contact_line_length(&self, mesh_phase: f64) -> f64 {
        self.length.eval(mesh_phase)
    }

    /// Number of contact lines (tooth pairs) in contact at `p`. O(εγ).
    pub fn contact_line_count(&self, mesh_phase: f64) -> usize {
        self.plane.count(mesh_phase)
    }

    /// Breakpoints of the stiffness function in [0, 2π] \[rad\].
    pub fn breakpoints(&self) -> &[f64] {
        &self.stiffness.x
    }
}

/// Equivalent (reduced) mass along the transverse line of action \[kg\]:
/// `m_e = 1 / (rb1²/Ip1 + rb2²/Ip2)` for polar moments Ip [kg·m²] and base
/// radii rb \[m\]. For the flank-normal convention use `m_e / cos²βb`
/// (kinetic energy with `δt = δn / cos βb`), which, with `k_n = k_t / cos²βb`,
/// leaves the natural frequency unchanged.
pub fn equivalent_mass(ip1: f64, ip2: f64, rb1: f64, rb2: f64) -> f64 {
    1.0 / (rb1 * rb1 / ip1 + rb2 * rb2 / ip2)
}

/// Mesh damping coefficient `c = 2 ζ √(k m_e)` [N·s/m] (same plane as k and m_e).
pub fn mesh_damping(k_mean: f64, zeta: f64, equivalent_mass: f64) -> f64 {
    2.0 * zeta * (k_mean * equivalent_mass).sqrt()
}
