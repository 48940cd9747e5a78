//! Helical gear mesh coupling: the 12×12 stiffness k(t)·v·vᵀ and damping c_m·v·vᵀ between
//! the two gear nodes, built from the projection vector v.
//!
//! Geometry (docs/model.md#mesh-coupling): gear 1 at the origin of its node, gear 2's centre at distance a in
//! the direction (cos ψ, sin ψ) of the (y, z) plane; contact at the pitch point P, mid-face
//! (P − O1 = r_w1 e_ψ, P − O2 = −r_w2 e_ψ). With s = drive direction (+1: gear 1 transmits
//! positive torque about +x) and h1 = +1 for a right-hand gear 1, the unit normal of the
//! tooth force on gear 2 is, before the rotation by ψ about x,
//!   n = (−s·h1·sin βb, cos βb·sin α_wt, s·cos βb·cos α_wt)     in (x, y, z).
//! Its transverse part lies on the transverse line of action (tangent to both base circles:
//! |(P − O1) × n|_x = r_b1 cos βb); its axial part is the helical thrust (F_a = F_bt tan βb).
//!
//! The mesh deflection along n (positive when the flanks press) is δ_n = v·q with
//!   v = [n, (P−O1)×n, −n, −(P−O2)×n]       over (u1, θ1, u2, θ2) of the two gear nodes,
//! so any rigid motion of the pair, and θ2 = −θ1·r_b1/r_b2, gives δ_n = 0.
//!
//! Plane: ISO 6336's stiffness k_t acts along the transverse line of action (F_bt = k_t δ_t);
//! along n, F_n = F_bt/cos βb and δ_n = δ_t cos βb, so k_n = k_t/cos²βb is the coefficient
//! of v·vᵀ. The dynamic transmission error reported is δ_t = δ_n/cos βb.

use faer::Mat;
use nalgebra::{SVector, Vector3};

use crate::dof::global_dof;
use crate::gear::backlash::{Backlash, ContactState};
use crate::gear::mesh_stiffness::{
    IsoStiffnessOptions, MeshStiffness, equivalent_mass, mesh_damping,
};
use crate::spec::RotorSpec;
use crate::spec::error::{Field, SpecError};
use crate::spec::gear_geometry::{GearGeometry, Hand};

/// The assembled gear mesh of a rotor.
#[derive(Debug, Clone)]
pub struct GearMesh {
    pub geometry: GearGeometry,
    /// Transverse-plane stiffness k_t(mesh phase) [N/m].
    pub stiffness: MeshStiffness,
    /// Global DOF indices: gear 1's node (6), then gear 2's node (6).
    pub dofs: [usize; 12],
    /// Projection vector: δ_n = v·q over `dofs` [-, m].
    pub v: SVector<f64, 12>,
    /// Unit normal of the tooth force on gear 2, (x, y, z).
    pub normal: Vector3<f64>,
    /// Mesh damping along the normal c_n [N·s/m].
    pub damping: f64,
    /// Driver tooth count z1 (mesh phase = z1·φ1).
    pub z1: f64,
    /// The clearance and its force law (`gear/backlash.rs`).
    pub backlash: Backlash,
    cos_bb: f64,
}

impl GearMesh {
    /// Build the mesh of `spec.gear_pair`, if any (the spec must be valid).
    pub fn new(spec: &RotorSpec) -> Result<Option<GearMesh>, SpecError> {
        let Some(g) = &spec.gear_pair else {
            return Ok(None);
        };
        let geometry = GearGeometry::new(&g.gears)?;
        let stiffness = MeshStiffness::new(
            &geometry,
            g.stiffness_model()?,
            &IsoStiffnessOptions::of_pair(g),
        )?;
        let bb = geometry.base_helix_angle;
        let at = geometry.working_pressure_angle;
        let s = g.drive_direction;
        let h1 = match g.gears.hand1 {
            Hand::Right => 1.0,
            Hand::Left => -1.0,
        };
        let (c, sn) = (g.centre_line_angle.cos(), g.centre_line_angle.sin());
        let rotate = |v: Vector3<f64>| Vector3::new(v.x, c * v.y - sn * v.z, sn * v.y + c * v.z);
        let normal = rotate(Vector3::new(
            -s * h1 * bb.sin(),
            bb.cos() * at.sin(),
            s * bb.cos() * at.cos(),
        ));
        let p1 = rotate(Vector3::new(0.0, geometry.working_pitch_radius[0], 0.0));
        let p2 = rotate(Vector3::new(0.0, -geometry.working_pitch_radius[1], 0.0));
        let m1 = p1.cross(&normal);
        let m2 = p2.cross(&normal);
        let v = SVector::<f64, 12>::from_iterator(
            normal
                .iter()
                .chain(m1.iter())
                .copied()
                .chain(normal.iter().chain(m2.iter()).map(|x| -x)),
        );
        let mut dofs = [0; 12];
        for (i, d) in dofs.iter_mut().enumerate() {
            let node = if i < 6 { g.gear1_node } else { g.gear2_node };
            *d = global_dof(node, i % 6);
        }
        let ip = |node: usize| -> f64 {
            spec.disks
                .iter()
                .filter(|d| d.node == node)
                .map(|d| d.ip)
                .sum()
        };
        let (ip1, ip2) = (ip(g.gear1_node), ip(g.gear2_node));
        for (name, node, value) in [
            ("gear1_node", g.gear1_node, ip1),
            ("gear2_node", g.gear2_node, ip2),
        ] {
            if value <= 0.0 {
                return Err(SpecError::Invalid {
                    field: Field::GearPair { name },
                    value: node as f64,
                    reason: "a gear node needs a disk with polar inertia (mesh damping)",
                });
            }
        }
        let rb = geometry.base_radius;
        let me = equivalent_mass(ip1, ip2, rb[0], rb[1]);
        let cos2 = bb.cos().powi(2);
        let damping = mesh_damping(stiffness.mean(), g.mesh_damping_ratio, me) / cos2;
        Ok(Some(GearMesh {
            z1: g.gears.teeth[0] as f64,
            backlash: Backlash {
                clearance: g.backlash,
            },
            geometry,
            stiffness,
            dofs,
            v,
            normal,
            damping,
            cos_bb: bb.cos(),
        }))
    }

    /// Mesh phase p = z1·φ1 \[rad\] for the driver's rotation angle φ1 \[rad\].
    pub fn mesh_phase(&self, driver_angle: f64) -> f64 {
        self.z1 * driver_angle
    }

    /// Coefficient of v·vᵀ (normal-direction stiffness k_n = k_t/cos²βb) at a phase [N/m].
    pub fn normal_stiffness(&self, mesh_phase: f64) -> f64 {
        self.stiffness.stiffness(mesh_phase) / (self.cos_bb * self.cos_bb)
    }

    /// Mean normal-direction stiffness [N/m].
    pub fn mean_normal_stiffness(&self) -> f64 {
        self.stiffness.mean() / (self.cos_bb * self.cos_bb)
    }

    /// δ_n = v·q \[m\] from the global displacement vector.
    pub fn deflection(&self, q: &[f64]) -> f64 {
        self.dofs
            .iter()
            .zip(self.v.iter())
            .map(|(&d, &v)| v * q[d])
            .sum()
    }

    /// Dynamic tooth force along the normal F_n \[N\] in the contact state `state`: with the
    /// drive flanks in contact k_n δ_n + c_n δ̇_n (`gear/backlash.rs` for the others).
    pub fn tooth_force(
        &self,
        q: &[f64],
        qdot: &[f64],
        mesh_phase: f64,
        state: ContactState,
    ) -> f64 {
        self.contact_force(mesh_phase, state, self.deflection(q), self.deflection(qdot))
    }

    /// F_n \[N\] in `state` at a phase for δ_n \[m\] and δ̇_n [m/s].
    pub fn contact_force(&self, mesh_phase: f64, state: ContactState, d: f64, dv: f64) -> f64 {
        let k = self.normal_stiffness(mesh_phase);
        self.backlash.force(state, k, self.damping, d, dv)
    }

    /// Whether the mesh has backlash (j > 0): only then can its flanks separate.
    pub fn has_backlash(&self) -> bool {
        self.backlash.clearance > 0.0
    }

    /// Dynamic transmission error on the transverse line of action δ_t = δ_n/cos βb \[m\].
    pub fn transmission_error(&self, q: &[f64]) -> f64 {
        self.deflection(q) / self.cos_bb
    }

    /// cos βb of the pair.
    pub fn cos_base_helix(&self) -> f64 {
        self.cos_bb
    }

    /// Add coeff·v·vᵀ into a global n×n matrix.
    pub fn add_scaled_to(&self, target: &mut Mat<f64>, coeff: f64) {
        for (j, &dj) in self.dofs.iter().enumerate() {
            for (i, &di) in self.dofs.iter().enumerate() {
                target[(di, dj)] += coeff * self.v[i] * self.v[j];
            }
        }
    }

    /// The global matrix coeff·v·vᵀ (n × n).
    pub fn global_matrix(&self, n: usize, coeff: f64) -> Mat<f64> {
        let mut m = Mat::zeros(n, n);
        self.add_scaled_to(&mut m, coeff);
        m
    }
}
