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
//! `tests/physics/shaft_stress.rs` proves the signs: a cantilever bent toward +y (+z) is in tension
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

use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::dof::{NODE_DOF, global_dof};
use crate::strength::circumference::{CircleBounds, CircleStress, CriteriaPieces};
use crate::strength::criteria::{self as criteria, Criteria, StrengthError, UstParams};
use crate::strength::fatigue::{FatigueState, FatigueStrength, goodman};
use crate::strength::section::{Resultants, stress_at};
use crate::structure::timoshenko::TimoshenkoElement;
use crate::structure::{PlacedElement, RotorModel};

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
    for (shaft, element, x0, placed) in along_shafts(model) {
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
                            element,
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
    }
    Ok(())
}

/// The model's elements with their 0-based shaft, their 0-based index along it and the
/// position of their first node from the shaft's first node \[m\] (elements are stored
/// shaft by shaft, along each shaft, on consecutive nodes).
fn along_shafts(model: &RotorModel) -> impl Iterator<Item = (usize, usize, f64, &PlacedElement)> {
    let (mut shaft, mut first_node, mut x0) = (usize::MAX, 0, 0.0);
    model.elements.iter().map(move |placed| {
        if placed.shaft != shaft {
            (shaft, first_node, x0) = (placed.shaft, placed.node, 0.0);
        }
        let start = x0;
        x0 += placed.element.length;
        (shaft, placed.node - first_node, start, placed)
    })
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

/// The maxima of every criterion over the **continuous** circumference of every station
/// (elements × `options.stations` × outer and inner surface), with their locations:
/// [`ShaftStress::new`] then [`ShaftStress::maxima`]. Each value is at least the largest of
/// [`stress_field`]'s sampled points; `options.angles` plays no part.
pub fn stress_maxima(
    model: &RotorModel,
    q: &[f64],
    options: &StressOptions,
) -> Result<StressMaxima, StressError> {
    ShaftStress::new(model, options)?.maxima(q)
}

/// One station of one element: the stress on its outer circle as a linear map of the
/// element's 12 displacements.
#[derive(Debug, Clone)]
struct Station {
    /// First global DOF of the element's 12.
    first_dof: usize,
    /// [s0, s1, s2, t0, t1, t2] of the outer circle ([`CircleStress`]) = `map` · q_e \[Pa\].
    map: SMatrix<f64, 6, 12>,
    /// r_i / r_o \[-\] (0: solid).
    inner_ratio: f64,
    /// The shaft material's fatigue strengths.
    strength: FatigueStrength,
    /// The site with the angle still 0 and the radius r_o.
    site: StressSite,
}

impl Station {
    /// σ(φ), τ(φ) on the outer circle and (hollow) on the bore, with their radii \[m\].
    fn circles(&self, q: &[f64]) -> impl Iterator<Item = (CircleStress, f64)> {
        let local = SVector::<f64, 12>::from_column_slice(&q[self.first_dof..self.first_dof + 12]);
        let c = self.map * local;
        let outer = CircleStress {
            sigma: [c[0], c[1], c[2]],
            tau: [c[3], c[4], c[5]],
        };
        // On the bore the bending and torsion stresses scale with r; N/A and the
        // Jourawski wall average do not.
        let k = self.inner_ratio;
        let inner = (k > 0.0).then_some(CircleStress {
            sigma: [c[0], k * c[1], k * c[2]],
            tau: [k * c[3], c[4], c[5]],
        });
        let r_outer = self.site.radius;
        std::iter::once((outer, r_outer)).chain(inner.map(move |s| (s, k * r_outer)))
    }
}

/// The lowest fatigue safety over the stations and where it occurs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FatigueLocation {
    /// The circle's equivalent stresses and safety factor (+∞ for an unloaded rotor, NaN
    /// if a stress is not finite).
    pub state: FatigueState,
    /// The circle (angle 0: the amplitude and mean do not depend on it).
    pub site: StressSite,
}

impl FatigueLocation {
    /// Keep the lower safety: the first circle wins ties; a NaN, once met, is kept.
    fn update(&mut self, state: FatigueState, station: &Station, radius: f64) {
        if (state.safety < self.state.safety || state.safety.is_nan())
            && !self.state.safety.is_nan()
        {
            *self = FatigueLocation {
                state,
                site: StressSite {
                    radius,
                    ..station.site
                },
            };
        }
    }
}

/// One circle (a station's outer or inner surface) of the last evaluation.
#[derive(Debug, Clone, Copy)]
struct Circle {
    station: usize,
    radius: f64,
    stress: CircleStress,
    bounds: CircleBounds,
}

/// The continuous stress maxima of a model for repeated evaluation: every station's stress
/// map is formed once, and [`maxima`](Self::maxima) allocates nothing.
///
/// Per call: σ(φ), τ(φ) of every circle (a 6 × 12 product per station; the bore's follow by
/// scaling), exact upper bounds of every criterion on each circle
/// ([`CircleStress::upper_bounds`]); the circle with the largest bound is maximised first,
/// then every circle whose bound exceeds the best value so far, for the criteria it can
/// still raise ([`CircleStress::maxima_above`]). The result is the maximum over all
/// circles: a skipped circle cannot exceed it. Ties go to the earlier station (shaft,
/// element, station, outer before inner).
#[derive(Debug, Clone)]
pub struct ShaftStress {
    stations: Vec<Station>,
    circles: Vec<Circle>,
    pieces: CriteriaPieces,
    dof: usize,
}

impl ShaftStress {
    /// Form the stations of `model` for `options` (validated here).
    pub fn new(model: &RotorModel, options: &StressOptions) -> Result<ShaftStress, StressError> {
        options.validate()?;
        let mut stations = Vec::new();
        for (shaft, element, x0, placed) in along_shafts(model) {
            let el = &placed.element;
            let section = el.section;
            let material = &model.spec.shafts[placed.shaft].material;
            let strength = FatigueStrength {
                endurance_limit: material.endurance_limit,
                tensile_strength: material.tensile_strength,
            };
            for &station in &options.stations {
                // Linear in q: column j is the outer circle's stress of the unit vector e_j.
                let mut map = SMatrix::<f64, 6, 12>::zeros();
                for j in 0..12 {
                    let r = section_resultants(el, station, &SVector::<f64, 12>::ith(j, 1.0));
                    let c = CircleStress::new(&section, &r, section.outer_radius);
                    let [s0, s1, s2] = c.sigma;
                    let [t0, t1, t2] = c.tau;
                    map.set_column(j, &SVector::from([s0, s1, s2, t0, t1, t2]));
                }
                stations.push(Station {
                    first_dof: global_dof(placed.node, 0),
                    map,
                    inner_ratio: section.inner_radius / section.outer_radius,
                    strength,
                    site: StressSite {
                        shaft,
                        element,
                        node: placed.node,
                        station,
                        position: x0 + station * el.length,
                        angle: 0.0,
                        radius: section.outer_radius,
                    },
                });
            }
        }
        let circles = stations
            .iter()
            .map(|s| 1 + usize::from(s.inner_ratio > 0.0))
            .sum();
        Ok(ShaftStress {
            stations,
            circles: Vec::with_capacity(circles),
            pieces: CriteriaPieces::new(&options.ust),
            dof: model.dof_count(),
        })
    }

    /// The lowest modified-Goodman fatigue safety over every circle for the global
    /// displacements `q` \[m, rad\] ([`fatigue`](crate::strength::fatigue)); the first
    /// circle wins ties, and a non-finite stress gives NaN at its circle. With the stress
    /// maxima as well, [`evaluate`](Self::evaluate) forms the circles once for both.
    pub fn fatigue(&self, q: &[f64]) -> Result<FatigueLocation, StressError> {
        self.check_dof(q)?;
        let mut worst = self.no_fatigue();
        for st in &self.stations {
            for (stress, radius) in st.circles(q) {
                worst.update(goodman(&stress, &st.strength), st, radius);
            }
        }
        Ok(worst)
    }

    /// The stress maxima and the fatigue minimum of `q` from one pass over the circles.
    pub fn evaluate(&mut self, q: &[f64]) -> Result<(StressMaxima, FatigueLocation), StressError> {
        self.check_dof(q)?;
        let fatigue = self.fill(q);
        Ok((self.refine(), fatigue))
    }

    fn check_dof(&self, q: &[f64]) -> Result<(), StressError> {
        if q.len() == self.dof {
            Ok(())
        } else {
            Err(StressError::DofMismatch {
                expected: self.dof,
                got: q.len(),
            })
        }
    }

    /// +∞ at the first station: the start of the fatigue minimum.
    fn no_fatigue(&self) -> FatigueLocation {
        FatigueLocation {
            state: FatigueState {
                amplitude: 0.0,
                mean: 0.0,
                safety: f64::INFINITY,
            },
            site: self
                .stations
                .first()
                .map_or(StressSite::default(), |s| s.site),
        }
    }

    /// Number of circles evaluated per call \[-\] (stations × surfaces).
    pub fn circle_count(&self) -> usize {
        self.stations
            .iter()
            .map(|s| 1 + usize::from(s.inner_ratio > 0.0))
            .sum()
    }

    /// The maxima for the global displacements `q` \[m, rad\] (`model.dof_count()` entries);
    /// NaN (at the first non-finite circle) if a stress is not finite.
    pub fn maxima(&mut self, q: &[f64]) -> Result<StressMaxima, StressError> {
        self.evaluate(q).map(|(maxima, _)| maxima)
    }

    /// Form every circle of `q` with its bounds (into `self.circles`) and return the fatigue
    /// minimum over them.
    fn fill(&mut self, q: &[f64]) -> FatigueLocation {
        self.circles.clear();
        let mut fatigue = self.no_fatigue();
        for (index, st) in self.stations.iter().enumerate() {
            for (stress, radius) in st.circles(q) {
                fatigue.update(goodman(&stress, &st.strength), st, radius);
                self.circles.push(Circle {
                    station: index,
                    radius,
                    stress,
                    bounds: stress.upper_bounds(&self.pieces),
                });
            }
        }
        fatigue
    }

    /// The maxima over the circles of the last [`fill`](Self::fill).
    fn refine(&self) -> StressMaxima {
        // Per criterion: the circle of the largest bound (NaN first).
        let mut lead = [(f64::NEG_INFINITY, 0usize); 4];
        for (i, circle) in self.circles.iter().enumerate() {
            for (l, &b) in lead.iter_mut().zip(&circle.bounds) {
                if b > l.0 || (b.is_nan() && !l.0.is_nan()) {
                    *l = (b, i);
                }
            }
        }
        let mut best = [(f64::NEG_INFINITY, usize::MAX, 0.0); 4];
        if lead[0].0.is_nan() {
            best = [(f64::NAN, lead[0].1, 0.0); 4];
        } else {
            // The circles of the largest bounds first, once each; then the rest in order.
            let first = lead.map(|l| l.1);
            let leaders = |i: usize| first.iter().position(|&f| f == i);
            let order = (0..4)
                .filter(|&k| leaders(first[k]) == Some(k))
                .map(|k| first[k])
                .chain((0..self.circles.len()).filter(|&i| leaders(i).is_none()));
            for i in order {
                let circle = &self.circles[i];
                // A circle can raise criterion c only if its bound exceeds the best so far
                // (or equals it at an earlier circle, for the tie rule).
                let floor: [f64; 4] = std::array::from_fn(|c| {
                    let (b, at, _) = best[c];
                    if circle.bounds[c] > b || (circle.bounds[c] == b && i < at) {
                        b
                    } else {
                        f64::INFINITY
                    }
                });
                if floor.iter().all(|f| f.is_infinite() && *f > 0.0) {
                    continue;
                }
                let found = circle.stress.maxima_above(&self.pieces, floor);
                for ((b, m), f) in best.iter_mut().zip(found).zip(floor) {
                    let considered = f.is_finite() || f < 0.0;
                    if considered && (m.value > b.0 || (m.value == b.0 && i < b.1)) {
                        *b = (m.value, i, m.angle);
                    }
                }
            }
        }
        let location = |(value, i, angle): (f64, usize, f64)| match self.circles.get(i) {
            Some(c) => StressLocation {
                value,
                site: StressSite {
                    angle,
                    radius: c.radius,
                    ..self.stations[c.station].site
                },
            },
            None => StressLocation::EMPTY,
        };
        StressMaxima {
            von_mises: location(best[0]),
            tresca: location(best[1]),
            twin_shear: location(best[2]),
            unified: location(best[3]),
        }
    }
}
