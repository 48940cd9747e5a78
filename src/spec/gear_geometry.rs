//! Geometry of an external, parallel-axis involute helical gear pair.
//!
//! Formulas follow ISO 21771:2007 (cylindrical involute gears and gear pairs,
//! concepts and geometry). All quantities are SI (m, rad, N, N·m) unless a
//! doc comment says otherwise. Gear 1 is the driver, gear 2 the driven gear.
//!
//! Conventions and simplifications (documented so a user can check them):
//! * The centre distance is the zero-backlash working distance that follows
//!   from the profile shifts: `inv αwt = inv αt + 2 (x1 + x2) tan αn / (z1 + z2)`,
//!   `a = (r1 + r2) cos αt / cos αwt`.
//! * Tip radius `ra = r + mn (ha* + x)` (no tip shortening `k`), root radius
//!   `rf = r − mn (ha* + c* − x)`.
//! * Transverse contact ratio (ISO 21771):
//!   `εα = [√(ra1² − rb1²) + √(ra2² − rb2²) − a sin αwt] / pbt`.

use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

use thiserror::Error;

/// Hand of a helical gear.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Hand {
    /// Right-hand helix.
    Right,
    /// Left-hand helix.
    Left,
}

impl Hand {
    /// The opposite hand (the hand of the mating gear of an external parallel pair).
    pub fn opposite(self) -> Hand {
        match self {
            Hand::Right => Hand::Left,
            Hand::Left => Hand::Right,
        }
    }
}

/// Input parameters of the gear pair (SI units). Only the hand of gear 1 is
/// stored: for external parallel-axis helical gears gear 2 is always of the
/// opposite hand (see [`GearParams::hand2`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearParams {
    /// Normal module mn \[m\].
    pub normal_module: f64,
    /// Numbers of teeth [z1 (driver), z2 (driven)] [-].
    pub teeth: [u32; 2],
    /// Reference helix angle β \[rad\], 0 for spur gears, in [0, 45°).
    pub helix_angle: f64,
    /// Hand of gear 1 (gear 2 is the opposite hand) [-].
    pub hand1: Hand,
    /// Normal pressure angle αn of the basic rack \[rad\], in (0, 35°).
    pub normal_pressure_angle: f64,
    /// Addendum coefficient ha* = haP/mn of the basic rack [-].
    pub addendum_coefficient: f64,
    /// Bottom clearance coefficient c* = cP/mn of the basic rack [-].
    pub clearance_coefficient: f64,
    /// Profile shift coefficients [x1, x2] [-].
    pub profile_shift: [f64; 2],
    /// Common face width b \[m\].
    pub face_width: f64,
}

impl GearParams {
    /// The paper case: mn = 3 mm, z = 17/60, β = 20°, gear 1 right hand,
    /// αn = 20°, ha* = 1, c* = 0.25, no shift, b = 30 mm.
    pub fn paper() -> Self {
        GearParams {
            normal_module: 3.0e-3,
            teeth: [17, 60],
            helix_angle: 20.0_f64.to_radians(),
            hand1: Hand::Right,
            normal_pressure_angle: 20.0_f64.to_radians(),
            addendum_coefficient: 1.0,
            clearance_coefficient: 0.25,
            profile_shift: [0.0, 0.0],
            face_width: 30.0e-3,
        }
    }

    /// Hand of gear 2 (opposite of gear 1).
    pub fn hand2(&self) -> Hand {
        self.hand1.opposite()
    }
}

/// Errors from [`GearGeometry::new`], an
/// impossible tooth geometry (ISO 21771). Each names the offending field and value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum GearError {
    /// `normal_module` is not a finite positive number.
    #[error("normal_module must be finite and > 0, got {value} m")]
    InvalidModule {
        /// Offending value \[m\].
        value: f64,
    },
    /// `face_width` is not a finite positive number.
    #[error("face_width must be finite and > 0, got {value} m")]
    InvalidFaceWidth {
        /// Offending value \[m\].
        value: f64,
    },
    /// `teeth[gear-1]` is zero.
    #[error("teeth[{index}] (gear {}) must be > 0, got {value}", index + 1)]
    InvalidTeeth {
        /// Index into `teeth` (0 = gear 1).
        index: usize,
        /// Offending value.
        value: u32,
    },
    /// `helix_angle` outside [0, 45°).
    #[error("helix_angle must be in [0, 45°), got {value} rad")]
    HelixAngleOutOfRange {
        /// Offending value \[rad\].
        value: f64,
    },
    /// `normal_pressure_angle` outside (0, 35°).
    #[error("normal_pressure_angle must be in (0, 35°), got {value} rad")]
    PressureAngleOutOfRange {
        /// Offending value \[rad\].
        value: f64,
    },
    /// `addendum_coefficient` not finite and > 0.
    #[error("addendum_coefficient must be finite and > 0, got {value}")]
    InvalidAddendum {
        /// Offending value.
        value: f64,
    },
    /// `clearance_coefficient` not finite and >= 0.
    #[error("clearance_coefficient must be finite and >= 0, got {value}")]
    InvalidClearance {
        /// Offending value.
        value: f64,
    },
    /// `profile_shift[index]` not finite.
    #[error("profile_shift[{index}] must be finite, got {value}")]
    InvalidProfileShift {
        /// Index into `profile_shift`.
        index: usize,
        /// Offending value.
        value: f64,
    },
    /// Transverse contact ratio below 1: the pair cannot transmit motion continuously.
    #[error(
        "transverse contact ratio εα = {contact_ratio} < 1: the gears cannot mesh continuously"
    )]
    CannotMesh {
        /// Computed εα.
        contact_ratio: f64,
    },
    /// The tip circle of gear `gear` reaches beyond the interference point
    /// (base-circle tangent point T) of the mating gear on the line of action.
    #[error(
        "tip interference: tip of gear {gear} reaches {path} m along the line of action, beyond the interference point at {limit} m"
    )]
    TipInterference {
        /// Gear (1 or 2) whose tip intrudes.
        gear: usize,
        /// √(ra² − rb²) of that gear \[m\].
        path: f64,
        /// Limit a·sin αwt \[m\].
        limit: f64,
    },
    /// Generation with the basic-rack cutter undercuts gear `gear`.
    #[error("undercut of gear {gear}: profile_shift[{}] = {shift} < minimum {min_shift}", gear - 1)]
    Undercut {
        /// Gear (1 or 2).
        gear: usize,
        /// Its profile shift coefficient.
        shift: f64,
        /// Minimum shift that avoids undercut.
        min_shift: f64,
    },
}

/// Tooth forces on gear 1 from a torque on gear 1 (magnitudes, N).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToothForces {
    /// Tangential force at the working pitch circle Ft = T / rw1 \[N\].
    pub tangential: f64,
    /// Radial force Fr = Ft tan αwt \[N\].
    pub radial: f64,
    /// Axial force Fa = Ft tan βw (= Ft tan β without shift) \[N\].
    pub axial: f64,
    /// Normal force on the flank Fn = T / (rb1 cos βb) \[N\].
    pub normal: f64,
}

/// Involute function inv α = tan α − α.
pub fn involute(alpha: f64) -> f64 {
    alpha.tan() - alpha
}

/// Inverse of the involute function by Newton iteration (for 0 <= inv < ~1).
pub fn inverse_involute(inv: f64) -> f64 {
    if inv <= 0.0 {
        return 0.0;
    }
    // Starting guess (cube-root approximation inv α ≈ α³/3 for small α).
    let mut a = (3.0 * inv).cbrt().min(1.4);
    for _ in 0..60 {
        let f = involute(a) - inv;
        let t = a.tan();
        let df = t * t; // d(inv)/dα = tan²α
        let step = f / df;
        a -= step;
        if step.abs() < 1e-16 {
            break;
        }
    }
    a
}

/// Computed geometry of the pair. Index 0 of each array is gear 1 (driver).
#[derive(Debug, Clone, PartialEq)]
pub struct GearGeometry {
    /// The validated input parameters.
    pub params: GearParams,
    /// Transverse module mt = mn / cos β \[m\].
    pub transverse_module: f64,
    /// Transverse pressure angle αt = atan(tan αn / cos β) \[rad\].
    pub transverse_pressure_angle: f64,
    /// Working transverse pressure angle αwt \[rad\].
    pub working_pressure_angle: f64,
    /// Base helix angle βb, sin βb = sin β cos αn \[rad\].
    pub base_helix_angle: f64,
    /// Helix angle at the working pitch cylinder, tan βw = tan βb / cos αwt \[rad\].
    pub working_helix_angle: f64,
    /// Reference (pitch) radii r = z mt / 2 \[m\].
    pub pitch_radius: [f64; 2],
    /// Working pitch radii rw = rb / cos αwt \[m\].
    pub working_pitch_radius: [f64; 2],
    /// Base radii rb = r cos αt \[m\].
    pub base_radius: [f64; 2],
    /// Tip radii ra = r + mn (ha* + x) \[m\].
    pub tip_radius: [f64; 2],
    /// Root radii rf = r − mn (ha* + c* − x) \[m\].
    pub root_radius: [f64; 2],
    /// Working centre distance a \[m\].
    pub centre_distance: f64,
    /// Transverse base pitch pbt = π mt cos αt \[m\].
    pub transverse_base_pitch: f64,
    /// Normal base pitch pbn = π mn cos αn \[m\].
    pub normal_base_pitch: f64,
    /// Length of path of contact gα \[m\] (transverse plane).
    pub path_of_contact: f64,
    /// Length of path of approach (from the driven tip to the pitch point) \[m\].
    pub path_of_approach: f64,
    /// Length of path of recess (from the pitch point to the driver tip) \[m\].
    pub path_of_recess: f64,
    /// Transverse contact ratio εα = gα / pbt [-].
    pub transverse_contact_ratio: f64,
    /// Overlap ratio εβ = b sin β / (π mn) [-].
    pub overlap_ratio: f64,
    /// Total contact ratio εγ = εα + εβ [-].
    pub total_contact_ratio: f64,
    /// Gear ratio u = z2 / z1 [-].
    pub gear_ratio: f64,
}

/// Minimum profile shift coefficient that avoids undercut when the gear is
/// generated by the basic-rack cutter, `x_min = ha* − r sin²αt / mn`
/// = `ha* − z sin²αt / (2 cos β)`.
///
/// Derivation (transverse section; e.g. Niemann & Winter, Maschinenelemente
/// II, chapter on undercut ("Unterschnitt"), and the spur special case
/// `z_min = 2 ha*/sin²α`):
/// in the gear–rack mesh the line of action is tangent to the base circle at
/// the interference point T, at distance `r sin αt` from the pitch point C;
/// T lies `r sin²αt` below the rack pitch line. The straight (generating) part
/// of the cutter flank extends `(ha* − x) mn` below the pitch line (the cutter
/// addendum `ha*` above the form depth, the remaining `c*` being tip rounding,
/// which is conventionally ignored). No undercut iff `(ha* − x) mn <= r sin²αt`.
pub fn min_profile_shift_no_undercut(
    teeth: u32,
    normal_module: f64,
    helix_angle: f64,
    normal_pressure_angle: f64,
    addendum_coefficient: f64,
) -> f64 {
    let alpha_t = (normal_pressure_angle.tan() / helix_angle.cos()).atan();
    let r = teeth as f64 * normal_module / (2.0 * helix_angle.cos());
    addendum_coefficient - r * alpha_t.sin().powi(2) / normal_module
}

impl GearGeometry {
    /// Validate `params` and compute the geometry.
    pub fn new(params: &GearParams) -> Result<GearGeometry, GearError> {
        let p = params;
        let mn = p.normal_module;
        if !(mn.is_finite() && mn > 0.0) {
            return Err(GearError::InvalidModule { value: mn });
        }
        for (index, &z) in p.teeth.iter().enumerate() {
            if z == 0 {
                return Err(GearError::InvalidTeeth { index, value: z });
            }
        }
        let beta = p.helix_angle;
        if !(beta.is_finite() && (0.0..45.0_f64.to_radians()).contains(&beta)) {
            return Err(GearError::HelixAngleOutOfRange { value: beta });
        }
        let an = p.normal_pressure_angle;
        if !(an.is_finite() && an > 0.0 && an < 35.0_f64.to_radians()) {
            return Err(GearError::PressureAngleOutOfRange { value: an });
        }
        let ha = p.addendum_coefficient;
        if !(ha.is_finite() && ha > 0.0) {
            return Err(GearError::InvalidAddendum { value: ha });
        }
        let c = p.clearance_coefficient;
        if !(c.is_finite() && c >= 0.0) {
            return Err(GearError::InvalidClearance { value: c });
        }
        for (index, &x) in p.profile_shift.iter().enumerate() {
            if !x.is_finite() {
                return Err(GearError::InvalidProfileShift { index, value: x });
            }
        }
        let b = p.face_width;
        if !(b.is_finite() && b > 0.0) {
            return Err(GearError::InvalidFaceWidth { value: b });
        }

        // Undercut (generation by the basic-rack cutter).
        for i in 0..2 {
            let min_shift = min_profile_shift_no_undercut(p.teeth[i], mn, beta, an, ha);
            // small tolerance so that exactly-at-limit designs are accepted
            if p.profile_shift[i] < min_shift - 1e-12 {
                return Err(GearError::Undercut {
                    gear: i + 1,
                    shift: p.profile_shift[i],
                    min_shift,
                });
            }
        }

        let z = [p.teeth[0] as f64, p.teeth[1] as f64];
        let x = p.profile_shift;
        let mt = mn / beta.cos();
        let alpha_t = (an.tan() / beta.cos()).atan();
        let beta_b = (beta.sin() * an.cos()).asin();
        let inv_wt = involute(alpha_t) + 2.0 * (x[0] + x[1]) * an.tan() / (z[0] + z[1]);
        let alpha_wt = inverse_involute(inv_wt);
        let r = [z[0] * mt / 2.0, z[1] * mt / 2.0];
        let rb = [r[0] * alpha_t.cos(), r[1] * alpha_t.cos()];
        let rw = [rb[0] / alpha_wt.cos(), rb[1] / alpha_wt.cos()];
        let ra = [r[0] + mn * (ha + x[0]), r[1] + mn * (ha + x[1])];
        let rf = [r[0] - mn * (ha + c - x[0]), r[1] - mn * (ha + c - x[1])];
        let a = (r[0] + r[1]) * alpha_t.cos() / alpha_wt.cos();
        let pbt = PI * mt * alpha_t.cos();
        let pbn = PI * mn * an.cos();

        // Tip interference: the tip of gear i must not pass the interference
        // point T_j of the mating gear, i.e. √(ra_i² − rb_i²) <= a sin αwt.
        let limit = a * alpha_wt.sin();
        let tip_path = [
            (ra[0] * ra[0] - rb[0] * rb[0]).sqrt(),
            (ra[1] * ra[1] - rb[1] * rb[1]).sqrt(),
        ];
        for (i, &path) in tip_path.iter().enumerate() {
            if path > limit {
                return Err(GearError::TipInterference {
                    gear: i + 1,
                    path,
                    limit,
                });
            }
        }

        let g_alpha = tip_path[0] + tip_path[1] - limit;
        let eps_alpha = g_alpha / pbt;
        if eps_alpha.is_nan() || eps_alpha < 1.0 {
            return Err(GearError::CannotMesh {
                contact_ratio: eps_alpha,
            });
        }
        let eps_beta = b * beta.sin() / (PI * mn);
        let approach = tip_path[1] - rb[1] * alpha_wt.tan();
        let recess = tip_path[0] - rb[0] * alpha_wt.tan();
        let beta_w = (beta_b.tan() / alpha_wt.cos()).atan();

        Ok(GearGeometry {
            params: p.clone(),
            transverse_module: mt,
            transverse_pressure_angle: alpha_t,
            working_pressure_angle: alpha_wt,
            base_helix_angle: beta_b,
            working_helix_angle: beta_w,
            pitch_radius: r,
            working_pitch_radius: rw,
            base_radius: rb,
            tip_radius: ra,
            root_radius: rf,
            centre_distance: a,
            transverse_base_pitch: pbt,
            normal_base_pitch: pbn,
            path_of_contact: g_alpha,
            path_of_approach: approach,
            path_of_recess: recess,
            transverse_contact_ratio: eps_alpha,
            overlap_ratio: eps_beta,
            total_contact_ratio: eps_alpha + eps_beta,
            gear_ratio: z[1] / z[0],
        })
    }

    /// Mesh (tooth-passing) frequency f = z1 n1 / 60 \[Hz\] for a driver speed in rpm.
    pub fn mesh_frequency_hz(&self, driver_speed_rpm: f64) -> f64 {
        self.params.teeth[0] as f64 * driver_speed_rpm / 60.0
    }

    /// Tooth forces (magnitudes) for a torque on gear 1 [N·m]:
    /// `Ft = T / rw1`, `Fr = Ft tan αwt`, `Fa = Ft tan βw`, `Fn = T / (rb1 cos βb)`.
    /// Without profile shift rw = r and βw = β, so `Fa = Ft tan β` and
    /// `Fn = Ft / (cos αn cos β)`.
    pub fn tooth_forces(&self, torque_on_gear1: f64) -> ToothForces {
        let t = torque_on_gear1.abs();
        let ft = t / self.working_pitch_radius[0];
        ToothForces {
            tangential: ft,
            radial: ft * self.working_pressure_angle.tan(),
            axial: ft * self.working_helix_angle.tan(),
            normal: t / (self.base_radius[0] * self.base_helix_angle.cos()),
        }
    }

    /// Virtual numbers of teeth used by ISO 6336: `zn = z / (cos²βb cos β)` [-].
    pub fn virtual_teeth(&self) -> [f64; 2] {
        let f = self.base_helix_angle.cos().powi(2) * self.params.helix_angle.cos();
        [
            self.params.teeth[0] as f64 / f,
            self.params.teeth[1] as f64 / f,
        ]
    }
}
