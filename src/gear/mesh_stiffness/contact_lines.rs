//! The contact lines of a helical pair on its plane of action: lines x = s − y tan βb
//! (x along the path of contact from its start A, 0 ≤ x ≤ gα; y axial, 0 ≤ y ≤ b), one per
//! tooth pair, offset by the transverse base pitch (see the parent module for the phase
//! convention). Their total length drives the time-varying mesh stiffness.

use std::f64::consts::TAU as TWO_PI;

use crate::spec::gear_geometry::GearGeometry;

/// Contact-line geometry on the plane of action (see module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct PlaneOfAction {
    /// gα \[m\]
    g: f64,
    /// b tan βb \[m\]
    w: f64,
    /// b \[m\]
    b: f64,
    /// pbt \[m\]
    pbt: f64,
    cos_bb: f64,
    /// highest line index that can touch the plane
    k_max: usize,
}

impl PlaneOfAction {
    pub(super) fn new(geometry: &GearGeometry) -> PlaneOfAction {
        let g = geometry.path_of_contact;
        let b = geometry.params.face_width;
        let w = b * geometry.base_helix_angle.tan();
        let pbt = geometry.transverse_base_pitch;
        PlaneOfAction {
            g,
            w,
            b,
            pbt,
            cos_bb: geometry.base_helix_angle.cos(),
            k_max: ((g + w) / pbt).ceil() as usize + 1,
        }
    }

    /// Axial extent \[m\] inside the rectangle of the line with offset s.
    #[inline]
    pub(super) fn axial_extent(&self, s: f64) -> f64 {
        if self.w <= 0.0 {
            if (0.0..=self.g).contains(&s) {
                self.b
            } else {
                0.0
            }
        } else {
            let overlap = (s.min(self.w) - (s - self.g).max(0.0)).max(0.0);
            overlap * self.b / self.w
        }
    }

    /// Total contact-line length \[m\] at phase p (p taken modulo 2π).
    pub(super) fn length(&self, p: f64) -> f64 {
        let f = p.rem_euclid(TWO_PI) / TWO_PI;
        let mut total = 0.0;
        for k in 0..=self.k_max {
            total += self.axial_extent(self.pbt * (f + k as f64));
        }
        total / self.cos_bb
    }

    /// Number of contact lines with non-zero length at phase p.
    pub(super) fn count(&self, p: f64) -> usize {
        let f = p.rem_euclid(TWO_PI) / TWO_PI;
        (0..=self.k_max)
            .filter(|&k| self.axial_extent(self.pbt * (f + k as f64)) > 0.0)
            .count()
    }

    /// Breakpoints of length(p) in [0, 2π], sorted and deduplicated.
    pub(super) fn breakpoints(&self) -> Vec<f64> {
        let mut x = vec![0.0, TWO_PI];
        for c in [0.0, self.g, self.w, self.g + self.w] {
            let frac = (c / self.pbt).rem_euclid(1.0);
            x.push(frac * TWO_PI);
        }
        x.sort_by(f64::total_cmp);
        let tol = 1e-12 * TWO_PI;
        let mut out: Vec<f64> = Vec::with_capacity(x.len());
        for v in x {
            if out.last().is_none_or(|&last| v - last > tol) {
                out.push(v);
            }
        }
        // make sure the last breakpoint is exactly 2π
        if let Some(last) = out.last_mut() {
            *last = TWO_PI;
        }
        out
    }
}
