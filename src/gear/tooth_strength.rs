//! Tooth strength of the helical pair after ISO 6336, method B: the contact (pitting)
//! stress of ISO 6336-2:2019 from the instantaneous dynamic tooth force, and the load
//! factors both it and the root stress ([`super::root_stress`]) use.
//!
//! # The contact stress (ISO 6336-2:2019, method B, §5)
//! ```text
//! σH0 = Z_H Z_E Z_ε Z_β √( F_t/(d1 b) · (u + 1)/u )        nominal contact stress
//! σH  = Z_B σH0 √(K_A K_v K_Hβ K_Hα)  (pinion),  Z_D … (wheel)
//! Z_H = √( 2 cos β_b cos α_wt / (cos² α_t sin α_wt) )                   zone factor
//! Z_E = √( 1 / (π [(1 − ν1²)/E1 + (1 − ν2²)/E2]) )                    elasticity factor
//! Z_ε = √( (4 − ε_α)/3 (1 − ε_β) + ε_β/ε_α )  (ε_β < 1),  √(1/ε_α)  (ε_β ≥ 1)
//! Z_β = 1/√(cos β)                                                      helix angle factor
//! ```
//! The 2006 edition had Z_β = √(cos β); the 2019 edition followed here has its inverse
//! (for the paper's β = 20°: 1.0316 against 0.9694, a 6.4 % difference in σH).
//! Z_B, Z_D (single pair tooth contact) from M1, M2 of §6.2, interpolated with ε_β for
//! ε_β < 1 and 1 for ε_β ≥ 1 (the paper's pair: ε_β = 1.09).
//!
//! # The dynamic force
//! The simulation gives the normal tooth force F_n(t) (`mesh.force`). ISO 6336's F_t is
//! the transverse tangential force at the reference cylinder, F_t = T1/r1; with
//! T1 = F_n cos β_b · r_b1 and r_b1 = r1 cos α_t it is F_t = |F_n| cos α_t cos β_b. The
//! dynamic factor of the standard is therefore the simulation's own, K_v = 1 in the
//! formula; K_A, K_Hβ, K_Hα are the user's.
//!
//! # The safety factor
//! S_H = σ_Hlim / σH with the life, lubricant, velocity, roughness, work-hardening and
//! size factors Z_NT, Z_L, Z_v, Z_R, Z_W, Z_X all 1 (§4.1.1 with every influence factor
//! of the permissible stress at its reference value).

use serde::{Deserialize, Serialize};

use crate::spec::gear_geometry::GearGeometry;

/// Elastic constants of the two gears' materials: (E \[Pa\], ν \[-\]), pinion first.
pub type GearMaterials = [(f64, f64); 2];

/// The load factors of ISO 6336-1 the user supplies \[-\] (each ≥ 1; 1 = none; the FMU takes
/// them in [1, 1000]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct LoadFactors {
    /// Application factor K_A.
    pub application: f64,
    /// Face load factor for the contact stress K_Hβ.
    pub face: f64,
    /// Transverse load factor for the contact stress K_Hα.
    pub transverse: f64,
}

impl Default for LoadFactors {
    fn default() -> Self {
        LoadFactors {
            application: 1.0,
            face: 1.0,
            transverse: 1.0,
        }
    }
}

/// The contact-stress factors of the pair (module docs) \[-\], Z_E in √Pa.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactFactors {
    pub zone: f64,
    /// Z_E \[√Pa\].
    pub elasticity: f64,
    pub contact_ratio: f64,
    pub helix: f64,
    /// Z_B (pinion) and Z_D (wheel).
    pub single_pair: [f64; 2],
}

impl ContactFactors {
    /// The factors of a pair of geometry `g` and materials `materials` (ISO 6336-2:2019).
    pub fn new(g: &GearGeometry, materials: &GearMaterials) -> ContactFactors {
        let (at, awt, bb) = (
            g.transverse_pressure_angle,
            g.working_pressure_angle,
            g.base_helix_angle,
        );
        let zone = (2.0 * bb.cos() * awt.cos() / (at.cos().powi(2) * awt.sin())).sqrt();
        let compliance: f64 = materials.iter().map(|&(e, nu)| (1.0 - nu * nu) / e).sum();
        let elasticity = (1.0 / (std::f64::consts::PI * compliance)).sqrt();
        let (ea, eb) = (g.transverse_contact_ratio, g.overlap_ratio);
        let contact_ratio = if eb < 1.0 {
            ((4.0 - ea) / 3.0 * (1.0 - eb) + eb / ea).sqrt()
        } else {
            (1.0 / ea).sqrt()
        };
        let helix = 1.0 / g.params.helix_angle.cos().sqrt();
        ContactFactors {
            zone,
            elasticity,
            contact_ratio,
            helix,
            single_pair: single_pair_factors(g),
        }
    }
}

/// Z_B, Z_D of ISO 6336-2:2019 §6.2: M1 = tan α_wt / √([√(ρ_a1) − 2π/z1][√(ρ_a2) −
/// (ε_α − 1)2π/z2]), M2 with the gears exchanged, ρ_ai = d_ai²/d_bi² − 1; for a spur pair
/// Z_B = max(M1, 1), for ε_β ≥ 1 both are 1, in between Z_B = M1 − ε_β(M1 − 1) (≥ 1).
fn single_pair_factors(g: &GearGeometry) -> [f64; 2] {
    let eb = g.overlap_ratio;
    if eb >= 1.0 {
        return [1.0, 1.0];
    }
    let ea = g.transverse_contact_ratio;
    let z = g.params.teeth.map(f64::from);
    let tip = |i: usize| ((g.tip_radius[i] / g.base_radius[i]).powi(2) - 1.0).sqrt();
    let tau = std::f64::consts::TAU;
    let m = |i: usize, j: usize| {
        g.working_pressure_angle.tan()
            / ((tip(i) - tau / z[i]) * (tip(j) - (ea - 1.0) * tau / z[j])).sqrt()
    };
    [m(0, 1), m(1, 0)].map(|mi| (mi - eb * (mi - 1.0)).max(1.0))
}

/// Contact stresses of pinion and wheel \[Pa\].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct ContactStress {
    /// Nominal contact stress σH0 \[Pa\].
    pub nominal: f64,
    /// σH of the pinion (Z_B) and of the wheel (Z_D) \[Pa\].
    pub stress: [f64; 2],
}

impl ContactStress {
    /// The larger of the two \[Pa\].
    pub fn max(&self) -> f64 {
        self.stress[0].max(self.stress[1])
    }
}

/// The contact stresses for the normal tooth force `normal_force` \[N\] (its magnitude)
/// on a pair of geometry `g` (module docs; K_v = 1: the force is the dynamic one).
pub fn contact_stress(
    normal_force: f64,
    g: &GearGeometry,
    factors: &ContactFactors,
    load: &LoadFactors,
) -> ContactStress {
    let ft = normal_force.abs() * g.transverse_pressure_angle.cos() * g.base_helix_angle.cos();
    let d1 = 2.0 * g.pitch_radius[0];
    let u = g.gear_ratio;
    let nominal = factors.zone
        * factors.elasticity
        * factors.contact_ratio
        * factors.helix
        * (ft / (d1 * g.params.face_width) * (u + 1.0) / u).sqrt();
    let k = (load.application * load.face * load.transverse).sqrt();
    ContactStress {
        nominal,
        stress: factors.single_pair.map(|z| z * nominal * k),
    }
}
