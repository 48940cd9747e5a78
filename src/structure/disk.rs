//! Rigid disk (gear body) element at one node, 6×6 in the node order (x, y, z, θx, θy, θz).
//!
//! Kinetic energy ½m(ẋ²+ẏ²+ż²) + ½I_p(Ω+θ̇x)² + ½I_d(θ̇y²+θ̇z²) + I_pΩ θ̇y θz for small tilts
//! (the disk axis is (1, θz, −θy)); Euler's equations give I_d θ̈y + I_pΩ θ̇z = M_y and
//! I_d θ̈z − I_pΩ θ̇y = M_z (Friswell et al. 2010, eq. 5.8 in its axes).

use nalgebra::Matrix6;

use crate::spec::DiskSpec;

/// A rigid disk: mass m \[kg\], diametral I_d and polar I_p inertia [kg·m²].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Disk {
    pub mass: f64,
    pub id: f64,
    pub ip: f64,
}

impl From<&DiskSpec> for Disk {
    fn from(s: &DiskSpec) -> Self {
        Disk {
            mass: s.mass,
            id: s.id,
            ip: s.ip,
        }
    }
}

impl Disk {
    /// Mass matrix diag(m, m, m, I_p, I_d, I_d).
    pub fn mass_matrix(&self) -> Matrix6<f64> {
        Matrix6::from_diagonal(&nalgebra::Vector6::new(
            self.mass, self.mass, self.mass, self.ip, self.id, self.id,
        ))
    }

    /// Gyroscopic matrix per unit spin (skew): G(θy, θz) = +I_p, G(θz, θy) = −I_p.
    pub fn gyroscopic_matrix(&self) -> Matrix6<f64> {
        let mut g = Matrix6::zeros();
        g[(4, 5)] = self.ip;
        g[(5, 4)] = -self.ip;
        g
    }
}
