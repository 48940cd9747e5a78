//! Stress along the shafts: recovery of the section resultants from the element
//! displacements, the stress tensor at points of each section, and the strength criteria.
//!
//! # Method (docs/model.md#stress-recovery: not σ = D·B·q as printed in the paper's Section 4)
//! For an element with nodal displacements q_e (12), the generalized strains at the station
//! ξ = s/L come from its own interpolation ([`TimoshenkoElement::strains`], Friswell et al.
//! 2010 §5.4, the paper's eq. 3) and the resultants from the section constitutive law:
//!   N = EA·u′,  Vy = κGA·γy,  Vz = κGA·γz,  T = GJ·θx′,  My = EI·θy′,  Mz = EI·θz′,
//! with γy = v′ − θz, γz = w′ + θy. All signs are `+`: the element's axial displacement
//! field is u(x, y, z) = u0 − y·θz + z·θy (dy/dx = θz, dz/dx = −θy), so
//! εx = u0′ − y·θz′ + z·θy′ and E·εx equals [`section`](crate::strength::section)'s
//! σx = N/A − Mz·y/I + My·z/I term by term; γxy = v′ − θz, γxz = w′ + θy are the section's
//! mean shear strains (κ: Cowper), and twist u_y = −zθx, u_z = yθx gives T = GJθx′. The
//! resultants act on the +x face of the cut, as [`section`](crate::strength::section) expects.
//! `tests/shaft_stress.rs` proves the signs: a cantilever bent toward +y (+z) is in tension
//! on its convex −y (−z) fibre at the root.
//!
//! The stress tensor at a point is [`section::stress_at`](crate::strength::section::stress_at): exact axial, bending and
//! torsion terms; transverse shear by Jourawski's engineering theory (radial cut, uniform
//! across the wall, tangent to the boundary: 4V/3A at the neutral axis of a solid circle),
//! not the Saint-Venant elasticity distribution. The criteria (principal stresses, von
//! Mises, Tresca, twin-shear, Yu's unified strength theory with the corrected branch
//! condition and C) are `strength`'s, with the principal stresses of this plane state in
//! closed form ([`shaft_criteria`]).
//!
//! # Where the stress is evaluated
//! Every element of every shaft, at each station ξ of [`StressOptions::stations`] and at
//! [`StressOptions::angles`] equally spaced angles φ_k = 2πk/n on the outer surface r = r_o
//! (and on the bore r = r_i of hollow elements). The angles are **fixed in the inertial
//! frame** (φ from +y toward +z, as the displacements): the shaft turns through them, so a
//! material point at φ0 on the rotor is at φ = φ0 + Ω·t (driver) and under a steady
//! (non-rotating) bending moment its bending stress alternates at 1X (rotating bending);
//! the maxima over the circumference are the envelope over all material points at that
//! instant. With a station at ξ = 1 of one element and ξ = 0 of the next, both faces of a
//! node are evaluated (a gear node carries concentrated forces and moments, so the
//! resultants jump there).

use nalgebra::SVector;
use serde::{Deserialize, Serialize};

use crate::dof::{NODE_DOF, global_dof};
use crate::strength::criteria::{self as criteria, Criteria, StrengthError, UstParams};
use crate::strength::section::{Resultants, stress_at};
use crate::structure::RotorModel;
use crate::structure::timoshenko::TimoshenkoElement;

/// Errors of the shaft-stress evaluation; each names the offending field and value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StressError {
    /// An option is outside its admissible range.
    #[error("invalid stress option `{field}` = {value}: must be {requirement}")]
    InvalidOption {
        /// Path of the offending field, e.g. `stations[2]`, `angles`, `ust.b`.
        field: String,
        /// Offending value (a count for `stations` and `angles`).
        value: f64,
        /// Admissible range, human readable.
        requirement: &'static str,
    },
    /// The displacement vector does not match the model.
    #[error("displacement vector `q` has {got} entries, the model has {expected} DOF")]
    DofMismatch {
        /// DOF of the model.
        expected: usize,
        /// Length of the given vector.
        got: usize,
    },
}

/// Where and how the stress is evaluated.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StressOptions {
    /// Stations ξ = s/L ∈ \[0, 1\] \[-\] along every element (default 0, ½, 1: both node faces and mid-element).
    pub stations: Vec<f64>,
    /// Equally spaced circumferential points per surface \[-\], ≥ 1 (default 16, as `strength::section`).
    pub angles: usize,
    /// Unified-strength-theory parameters \[-\] (default b = ½, α = 1; Yu 2018; docs/model.md#unified-strength-theory).
    pub ust: UstParams,
}

impl Default for StressOptions {
    fn default() -> Self {
        StressOptions {
            stations: vec![0.0, 0.5, 1.0],
            angles: crate::strength::section::DEFAULT_SURFACE_POINTS,
            ust: UstParams { b: 0.5, alpha: 1.0 },
        }
    }
}

impl StressOptions {
    /// Check: at least one station, every station finite in \[0, 1\], `angles` ≥ 1, valid UST parameters.
    pub fn validate(&self) -> Result<(), StressError> {
        if self.stations.is_empty() {
            return Err(StressError::InvalidOption {
                field: "stations".into(),
                value: 0.0,
                requirement: "at least one station",
            });
        }
        if let Some((i, &xi)) = (self.stations.iter().enumerate())
            .find(|&(_, xi)| !(xi.is_finite() && (0.0..=1.0).contains(xi)))
        {
            return Err(StressError::InvalidOption {
                field: format!("stations[{i}]"),
                value: xi,
                requirement: "finite and in [0, 1]",
            });
        }
        if self.angles == 0 {
            return Err(StressError::InvalidOption {
                field: "angles".into(),
                value: 0.0,
                requirement: "at least 1",
            });
        }
        self.ust.validate().map_err(|e| match e {
            StrengthError::InvalidParameter {
                field,
                value,
                requirement,
            } => StressError::InvalidOption {
                field: format!("ust.{field}"),
                value,
                requirement,
            },
        })
    }
}

/// Section resultants \[N, N·m\] on the +x face at station ξ \[-\] of `element`, from its 12
/// nodal displacements `q` \[m, rad\] (node a then node b, DOF order x, y, z, θx, θy, θz):
/// N = EA·u′, Vy = κGA·γy, Vz = κGA·γz, T = GJ·θx′, My = EI·θy′, Mz = EI·θz′ (module docs).
pub fn section_resultants(
    element: &TimoshenkoElement,
    xi: f64,
    q: &SVector<f64, 12>,
) -> Resultants {
    let [du, gy, gz, dtx, dty, dtz] = element.strains(xi, q);
    let s = &element.section;
    let (a, i, j) = (s.area(), s.second_moment(), s.polar_moment());
    let kga = element.kappa * element.g * a;
    Resultants {
        n: element.e * a * du,
        vy: kga * gy,
        vz: kga * gz,
        t: element.g * j * dtx,
        my: element.e * i * dty,
        mz: element.e * i * dtz,
    }
}

/// The element's 12 local displacements \[m, rad\] from the global vector `q`: the DOFs
/// `global_dof(node, 0..6)` and `global_dof(node + 1, 0..6)` (`node` 1-based, first end).
pub fn element_displacements(q: &[f64], node: usize) -> SVector<f64, 12> {
    let first = global_dof(node, 0);
    SVector::<f64, 12>::from_column_slice(&q[first..first + 2 * NODE_DOF])
}

/// Where a stress point sits.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct StressSite {
    /// 0-based shaft index \[-\].
    pub shaft: usize,
    /// 0-based element index within the shaft \[-\].
    pub element: usize,
    /// 1-based global node of the element's first end \[-\] (`PlacedElement::node`).
    pub node: usize,
    /// Station ξ = s/L along the element \[-\].
    pub station: f64,
    /// Axial position from the shaft's first node \[m\].
    pub position: f64,
    /// Angle φ from +y toward +z, fixed in the inertial frame \[rad\].
    pub angle: f64,
    /// Radius of the point \[m\] (r_o, or r_i of a hollow element).
    pub radius: f64,
}

/// One evaluated stress point.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StressPoint {
    pub site: StressSite,
    /// Principal stresses σ1 ≥ σ2 ≥ σ3 and the four equivalent stresses \[Pa\].
    pub criteria: Criteria,
}

/// The maximum of one criterion and the point where it occurs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StressLocation {
    /// Maximum equivalent stress \[Pa\] (NaN if any evaluated value was NaN).
    pub value: f64,
    pub site: StressSite,
}

impl StressLocation {
    const EMPTY: StressLocation = StressLocation {
        value: f64::NEG_INFINITY,
        site: StressSite {
            shaft: 0,
            element: 0,
            node: 0,
            station: 0.0,
            position: 0.0,
            angle: 0.0,
            radius: 0.0,
        },
    };

    /// Keep the larger: first maximum wins ties; a NaN, once met, is kept.
    fn update(&mut self, value: f64, p: &StressPoint) {
        if (value > self.value || value.is_nan()) && !self.value.is_nan() {
            *self = StressLocation {
                value,
                site: p.site,
            };
        }
    }
}

/// Maxima of each criterion over the evaluated points, with their locations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StressMaxima {
    /// Maximum von Mises stress \[Pa\].
    pub von_mises: StressLocation,
    /// Maximum Tresca stress σ1 − σ3 \[Pa\].
    pub tresca: StressLocation,
    /// Maximum twin-shear (Yu) stress \[Pa\].
    pub twin_shear: StressLocation,
    /// Maximum unified-strength-theory stress \[Pa\], comparable with the yield strength.
    pub unified: StressLocation,
}

impl StressMaxima {
    fn empty() -> Self {
        StressMaxima {
            von_mises: StressLocation::EMPTY,
            tresca: StressLocation::EMPTY,
            twin_shear: StressLocation::EMPTY,
            unified: StressLocation::EMPTY,
        }
    }

    fn update(&mut self, p: &StressPoint) {
        let c = &p.criteria;
        self.von_mises.update(c.von_mises, p);
        self.tresca.update(c.tresca, p);
        self.twin_shear.update(c.twin_shear, p);
        self.unified.update(c.unified, p);
    }

    /// Safety factor yield / unified_max \[-\] (`yield_strength` \[Pa\]); +∞ for an unloaded rotor.
    pub fn safety_factor(&self, yield_strength: f64) -> f64 {
        yield_strength / self.unified.value
    }
}

/// Every evaluated point and the maxima over both shafts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StressField {
    /// Points in the order shaft, element, station, surface (outer, inner), angle.
    pub points: Vec<StressPoint>,
    /// Maxima over all points.
    pub maxima: StressMaxima,
}

impl StressField {
    /// Safety factor yield / unified_max \[-\] (`yield_strength` \[Pa\]).
    pub fn safety_factor(&self, yield_strength: f64) -> f64 {
        self.maxima.safety_factor(yield_strength)
    }

    /// Maxima over the points of one shaft (0-based); `None` if it has no points.
    pub fn shaft_maxima(&self, shaft: usize) -> Option<StressMaxima> {
        let mut m = StressMaxima::empty();
        let mut any = false;
        for p in self.points.iter().filter(|p| p.site.shaft == shaft) {
            m.update(p);
            any = true;
        }
        any.then_some(m)
    }
}

/// All criteria \[Pa\] of the shaft-point state `[[σ, τxy, τxz], [τxy, 0, 0], [τxz, 0, 0]]`
/// (the form of [`stress_at`]; σ, τxy, τxz \[Pa\]): its eigenvalues are exactly σ/2 ± R and 0,
/// R = √(σ²/4 + τxy² + τxz²) (Mohr's circle; σ1 ≥ 0 = σ2 ≥ σ3), which spares the general
/// cubic of [`criteria::principal_stresses`] (a test compares the two; 4× faster). The
/// criteria are `strength`'s functions; a non-finite input gives NaN, as there.
pub fn shaft_criteria(sigma: f64, txy: f64, txz: f64, params: &UstParams) -> Criteria {
    let half = 0.5 * sigma;
    let tau = txy.hypot(txz);
    let r = half.hypot(tau);
    let p = if !r.is_finite() {
        [f64::NAN; 3]
    } else if r == 0.0 {
        [0.0; 3]
    } else if half >= 0.0 {
        // σ1·σ3 = −τ²: the smaller root without cancellation.
        let s1 = half + r;
        [s1, 0.0, -(tau / s1) * tau]
    } else {
        let s3 = half - r;
        [-(tau / s3) * tau, 0.0, s3]
    };
    Criteria {
        principal: p,
        von_mises: criteria::von_mises(&p),
        tresca: criteria::tresca(&p),
        twin_shear: criteria::twin_shear(&p),
        unified: criteria::unified(&p, params),
    }
}

/// Visit every stress point of the model without heap allocation.
fn for_each_point(
    model: &RotorModel,
    q: &[f64],
    options: &StressOptions,
    mut visit: impl FnMut(&StressPoint),
) -> Result<(), StressError> {
    options.validate()?;
    if q.len() != model.dof_count() {
        return Err(StressError::DofMismatch {
            expected: model.dof_count(),
            got: q.len(),
        });
    }
    let n = options.angles;
    // Elements are stored shaft by shaft, along each shaft, on consecutive nodes.
    let (mut shaft, mut first_node, mut x0) = (usize::MAX, 0, 0.0);
    for placed in &model.elements {
        if placed.shaft != shaft {
            (shaft, first_node, x0) = (placed.shaft, placed.node, 0.0);
        }
        let el = &placed.element;
        let section = el.section;
        let local = element_displacements(q, placed.node);
        let inner = (section.inner_radius > 0.0).then_some(section.inner_radius);
        for &station in &options.stations {
            let resultants = section_resultants(el, station, &local);
            for radius in std::iter::once(section.outer_radius).chain(inner) {
                for k in 0..n {
                    let angle = std::f64::consts::TAU * k as f64 / n as f64;
                    let tensor = stress_at(&section, &resultants, radius, angle);
                    visit(&StressPoint {
                        site: StressSite {
                            shaft,
                            element: placed.node - first_node,
                            node: placed.node,
                            station,
                            position: x0 + station * el.length,
                            angle,
                            radius,
                        },
                        criteria: shaft_criteria(
                            tensor[(0, 0)],
                            tensor[(0, 1)],
                            tensor[(0, 2)],
                            &options.ust,
                        ),
                    });
                }
            }
        }
        x0 += el.length;
    }
    Ok(())
}

/// The stress field of displacement `q` \[m, rad\] (global, `model.dof_count()` entries) at
/// every element, station and surface point of both shafts, with the maxima.
pub fn stress_field(
    model: &RotorModel,
    q: &[f64],
    options: &StressOptions,
) -> Result<StressField, StressError> {
    let per_station: usize = options.angles;
    let capacity = model
        .elements
        .iter()
        .map(|e| {
            let surfaces = 1 + usize::from(e.element.section.inner_radius > 0.0);
            surfaces * per_station * options.stations.len()
        })
        .sum();
    let mut points = Vec::with_capacity(capacity);
    let mut maxima = StressMaxima::empty();
    for_each_point(model, q, options, |p| {
        maxima.update(p);
        points.push(*p);
    })?;
    Ok(StressField { points, maxima })
}

/// The maxima of [`stress_field`] without keeping the field: no heap allocation, for a
/// call every communication step.
pub fn stress_maxima(
    model: &RotorModel,
    q: &[f64],
    options: &StressOptions,
) -> Result<StressMaxima, StressError> {
    let mut maxima = StressMaxima::empty();
    for_each_point(model, q, options, |p| maxima.update(p))?;
    Ok(maxima)
}
