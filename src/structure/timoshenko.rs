//! 6-DOF Timoshenko beam element of a spinning circular shaft (12×12).
//!
//! Node DOF order (x axial, y, z lateral, θx torsion, θy, θz bending), element order
//! (node a, node b). The shaft lies along +x; in the x–y plane the bending slope is
//! dy/dx = θz, in the x–z plane dz/dx = −θy (right-handed rotations).
//!
//! Derivation: the interdependent (shear-locking-free) cubic/quadratic interpolation of
//! Friswell, Penny, Garvey & Lees, *Dynamics of Rotating Machines* (CUP 2010), §5.4.2 (also
//! Nelson, J. Mech. Des. 102, 1980; the paper's eq. 3 with D1 = 6ξ(ξ−1)/(L(1+φ))),
//! φ = 12EI/(κGAL²). The matrices are the energy integrals of the paper's eq. 8–9,
//!   M = ∫ ρA(NxᵀNx + NyᵀNy + NzᵀNz) + ρJ NθxᵀNθx + ρI(NθyᵀNθy + NθzᵀNθz) ds,
//!   G = ∫ ρJ (NθyᵀNθz − NθzᵀNθy) ds            (per unit spin; Lagrangian term ρJΩ θ̇y θz),
//!   K = ∫ EA Nx′ᵀNx′ + GJ Nθx′ᵀNθx′ + EI(Nθy′ᵀNθy′ + Nθz′ᵀNθz′)
//!       + κGA(γyᵀγy + γzᵀγz) ds,  γy = Ny′ − Nθz, γz = Nz′ + Nθy,
//! evaluated exactly by 5-point Gauss–Legendre quadrature (the integrands are polynomials
//! of degree ≤ 6 in ξ). `tests/physics/timoshenko.rs` checks them against the closed forms.

use nalgebra::{SMatrix, SVector};

use super::cross_section::Section;
use crate::spec::{ElementSpec, Material};

/// 12×12 element matrix.
pub type Mat12 = SMatrix<f64, 12, 12>;
/// 6×12 interpolation matrix: rows (ux, uy, uz, θx, θy, θz), columns the element DOFs.
pub type Shape = SMatrix<f64, 6, 12>;

/// A Timoshenko shaft element with its section and material constants (SI).
#[derive(Debug, Clone, PartialEq)]
pub struct TimoshenkoElement {
    /// Length L \[m\].
    pub length: f64,
    pub section: Section,
    /// Young's modulus E \[Pa\].
    pub e: f64,
    /// Shear modulus G \[Pa\].
    pub g: f64,
    /// Density ρ [kg/m³].
    pub rho: f64,
    /// Shear coefficient κ [-].
    pub kappa: f64,
}

/// Gauss–Legendre nodes and weights on [0, 1] (5 points, exact to degree 9).
const GAUSS5: [(f64, f64); 5] = [
    (0.046_910_077_030_668_004, 0.118_463_442_528_094_54),
    (0.230_765_344_947_158_45, 0.239_314_335_249_683_23),
    (0.5, 0.284_444_444_444_444_45),
    (0.769_234_655_052_841_6, 0.239_314_335_249_683_23),
    (0.953_089_922_969_332, 0.118_463_442_528_094_54),
];

/// Planar bending interpolation on (w_a, s_a, w_b, s_b), s = dw/dx in the slender limit:
/// displacement w(ξ) = Hw·a, section rotation s(ξ) = Hθ·a, and their ξ-derivatives.
struct Planar {
    hw: [f64; 4],
    hw_d: [f64; 4],
    ht: [f64; 4],
    ht_d: [f64; 4],
}

fn planar(xi: f64, l: f64, phi: f64) -> Planar {
    let d = 1.0 + phi;
    let (x, x2, x3) = (xi, xi * xi, xi * xi * xi);
    Planar {
        hw: [
            (2.0 * x3 - 3.0 * x2 - phi * x + 1.0 + phi) / d,
            l * (x3 - (2.0 + phi / 2.0) * x2 + (1.0 + phi / 2.0) * x) / d,
            (-2.0 * x3 + 3.0 * x2 + phi * x) / d,
            l * (x3 - (1.0 - phi / 2.0) * x2 - phi / 2.0 * x) / d,
        ],
        hw_d: [
            (6.0 * x2 - 6.0 * x - phi) / d,
            l * (3.0 * x2 - (4.0 + phi) * x + 1.0 + phi / 2.0) / d,
            (-6.0 * x2 + 6.0 * x + phi) / d,
            l * (3.0 * x2 - (2.0 - phi) * x - phi / 2.0) / d,
        ],
        ht: [
            6.0 * (x2 - x) / (l * d),
            (3.0 * x2 - (4.0 + phi) * x + 1.0 + phi) / d,
            -6.0 * (x2 - x) / (l * d),
            (3.0 * x2 - (2.0 - phi) * x) / d,
        ],
        ht_d: [
            6.0 * (2.0 * x - 1.0) / (l * d),
            (6.0 * x - 4.0 - phi) / d,
            -6.0 * (2.0 * x - 1.0) / (l * d),
            (6.0 * x - 2.0 + phi) / d,
        ],
    }
}

/// Element DOFs of the x–y bending plane (y_a, θz_a, y_b, θz_b), slope = +θz.
const PLANE_XY: [usize; 4] = [1, 5, 7, 11];
/// Element DOFs of the x–z bending plane (z_a, θy_a, z_b, θy_b), slope = −θy.
const PLANE_XZ: [usize; 4] = [2, 4, 8, 10];
const PLANE_XZ_SIGN: [f64; 4] = [1.0, -1.0, 1.0, -1.0];

impl TimoshenkoElement {
    pub fn new(spec: &ElementSpec, material: &Material) -> Self {
        let section = Section {
            outer_radius: spec.outer_radius,
            inner_radius: spec.inner_radius,
        };
        TimoshenkoElement {
            length: spec.length,
            section,
            e: material.youngs_modulus,
            g: material.shear_modulus(),
            rho: material.rho,
            kappa: section.timoshenko_shear_coefficient(material.nu),
        }
    }

    /// Shear deformation parameter φ = 12EI/(κGAL²) [-].
    pub fn phi(&self) -> f64 {
        12.0 * self.e * self.section.second_moment()
            / (self.kappa * self.g * self.section.area() * self.length.powi(2))
    }

    /// Interpolation N(ξ) (6×12) and its derivative dN/ds (6×12) at ξ = s/L ∈ [0, 1].
    pub fn shape(&self, xi: f64) -> (Shape, Shape) {
        let l = self.length;
        let p = planar(xi, l, self.phi());
        let mut n = Shape::zeros();
        let mut dn = Shape::zeros();
        // Axial (row 0) and torsion (row 3): linear.
        for (row, dofs) in [(0usize, [0usize, 6usize]), (3, [3, 9])] {
            n[(row, dofs[0])] = 1.0 - xi;
            n[(row, dofs[1])] = xi;
            dn[(row, dofs[0])] = -1.0 / l;
            dn[(row, dofs[1])] = 1.0 / l;
        }
        for k in 0..4 {
            // x–y plane: uy = Hw·a, θz = Hθ·a.
            let c = PLANE_XY[k];
            n[(1, c)] = p.hw[k];
            dn[(1, c)] = p.hw_d[k] / l;
            n[(5, c)] = p.ht[k];
            dn[(5, c)] = p.ht_d[k] / l;
            // x–z plane: a = (z_a, −θy_a, z_b, −θy_b); uz = Hw·a, θy = −Hθ·a.
            let c = PLANE_XZ[k];
            let s = PLANE_XZ_SIGN[k];
            n[(2, c)] = s * p.hw[k];
            dn[(2, c)] = s * p.hw_d[k] / l;
            n[(4, c)] = -s * p.ht[k];
            dn[(4, c)] = -s * p.ht_d[k] / l;
        }
        (n, dn)
    }

    fn integrate(&self, f: impl Fn(&Shape, &Shape) -> Mat12) -> Mat12 {
        GAUSS5.iter().fold(Mat12::zeros(), |acc, &(xi, w)| {
            let (n, dn) = self.shape(xi);
            acc + f(&n, &dn) * (w * self.length)
        })
    }

    /// Consistent mass matrix [kg, kg·m, kg·m²]: translation, rotary inertia, torsion, axial.
    pub fn mass(&self) -> Mat12 {
        let ra = self.rho * self.section.area();
        let ri = self.rho * self.section.second_moment();
        let rj = self.rho * self.section.polar_moment();
        self.integrate(|n, _| {
            let mut m = Mat12::zeros();
            for (row, c) in [(0, ra), (1, ra), (2, ra), (3, rj), (4, ri), (5, ri)] {
                let r = n.row(row);
                m += r.transpose() * r * c;
            }
            m
        })
    }

    /// Gyroscopic matrix per unit spin speed [kg·m²] (skew): the element's term is Ω·G·q̇.
    pub fn gyroscopic(&self) -> Mat12 {
        let rj = self.rho * self.section.polar_moment();
        self.integrate(|n, _| {
            let ty = n.row(4);
            let tz = n.row(5);
            (ty.transpose() * tz - tz.transpose() * ty) * rj
        })
    }

    /// Stiffness matrix [N/m, N, N·m]: axial EA, torsion GJ, bending EI, shear κGA.
    pub fn stiffness(&self) -> Mat12 {
        let a = self.section.area();
        let i = self.section.second_moment();
        let j = self.section.polar_moment();
        let (ea, gj, ei, kga) = (self.e * a, self.g * j, self.e * i, self.kappa * self.g * a);
        self.integrate(|n, dn| {
            let mut k = Mat12::zeros();
            for (row, c) in [(0, ea), (3, gj), (4, ei), (5, ei)] {
                let r = dn.row(row);
                k += r.transpose() * r * c;
            }
            let gy = dn.row(1) - n.row(5);
            let gz = dn.row(2) + n.row(4);
            k += (gy.transpose() * gy + gz.transpose() * gz) * kga;
            k
        })
    }

    /// Generalized strains at ξ from the element displacements q (12):
    /// (axial strain u′, shear γy, shear γz, twist rate θx′, curvature θy′, curvature θz′).
    pub fn strains(&self, xi: f64, q: &SVector<f64, 12>) -> [f64; 6] {
        let (n, dn) = self.shape(xi);
        let d = dn * q;
        let u = n * q;
        [d[0], d[1] - u[5], d[2] + u[4], d[3], d[4], d[5]]
    }
}
