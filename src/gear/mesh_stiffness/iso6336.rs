//! ISO 6336-1 method B mean mesh stiffness (ISO 6336-1:2019 §9–10): the single stiffness
//! c′ from the flexibility polynomial q′, the correction factors CM, CR, CB, cos β and the
//! low-load factor, and the mesh stiffness cγα = c′ (0.75 εα + 0.25), all per unit face
//! width along the transverse line of action (see the parent module).

use serde::{Deserialize, Serialize};

use crate::spec::GearPairSpec;
use crate::spec::gear_geometry::GearGeometry;
use crate::spec::mesh_model::MeshError;

/// 1 N/(mm·µm) expressed in SI (N/m per m of face width = N/m²).
pub const N_PER_MM_UM: f64 = 1.0e9;

/// Options for ISO 6336-1 method B.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IsoStiffnessOptions {
    /// Nominal torque on gear 1 [N·m], used for the line load of the low-load correction.
    pub nominal_torque: f64,
    /// Application factor KA [-].
    pub application_factor: f64,
    /// Apply the low-load correction `c′ *= ((Ft KA / b)/100)^0.25` when
    /// `Ft KA / b < 100 N/mm` (ISO 6336-1:2006 and later).
    pub low_load_correction: bool,
    /// Correction factor CM [-] (0.8 for solid disk gears).
    pub c_m: f64,
    /// Gear blank factor CR [-] (1 for solid disk gears).
    pub c_r: f64,
}

impl IsoStiffnessOptions {
    /// The options of `pair`: the low-load correction at its `nominal_torque`.
    pub fn of_pair(pair: &GearPairSpec) -> Self {
        IsoStiffnessOptions {
            nominal_torque: pair.nominal_torque,
            ..IsoStiffnessOptions::default()
        }
    }
}

impl Default for IsoStiffnessOptions {
    fn default() -> Self {
        IsoStiffnessOptions {
            nominal_torque: 0.0,
            application_factor: 1.0,
            low_load_correction: true,
            c_m: 0.8,
            c_r: 1.0,
        }
    }
}

/// Result of ISO 6336-1 method B. Stiffnesses per unit face width are in
/// ISO units N/(mm·µm) (multiply by [`N_PER_MM_UM`] for N/m²).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct IsoStiffness {
    /// Virtual numbers of teeth `zn = z / (cos²βb cos β)` [-].
    pub virtual_teeth: [f64; 2],
    /// Minimum flexibility of a tooth pair q′ [mm·µm/N].
    pub q_prime: f64,
    /// Theoretical single stiffness c′th = 1/q′ [N/(mm·µm)].
    pub c_th: f64,
    /// CM [-].
    pub c_m: f64,
    /// CR [-].
    pub c_r: f64,
    /// Basic rack factor CB [-].
    pub c_b: f64,
    /// Line load Ft KA / b at the reference circle [N/mm].
    pub line_load: f64,
    /// Low-load factor applied to c′ (1 if not applied) [-].
    pub low_load_factor: f64,
    /// Single stiffness c′ [N/(mm·µm)].
    pub c_prime: f64,
    /// Mean mesh stiffness cγα = c′ (0.75 εα + 0.25) [N/(mm·µm)].
    pub c_gamma_alpha: f64,
    /// cγβ = 0.85 cγα [N/(mm·µm)].
    pub c_gamma_beta: f64,
    /// Total mean mesh stiffness k_mean = cγα b [N/m] (transverse).
    pub k_mean: f64,
}

/// ISO 6336-1:2019 method B coefficients C1..C9 of q′ (Table 9 there).
pub const ISO_Q_COEFFS: [f64; 9] = [
    0.04723, 0.15551, 0.25791, -0.00635, -0.11654, -0.00193, -0.24188, 0.00529, 0.00182,
];

/// ISO 6336-1 method B mean stiffness for an external pair with solid or
/// rimmed blanks (via CR), steel/steel (ER = 1).
///
/// * `q′ = C1 + C2/zn1 + C3/zn2 + C4 x1 + C5 x1/zn1 + C6 x2 + C7 x2/zn2 + C8 x1² + C9 x2²`,
///   with `zn = z/(cos²βb cos β)` (this form reproduces ISO/TR 6336-30:2017
///   example 1 to all printed digits; `z/cos³β` does not).
/// * `c′th = 1/q′`, `c′ = c′th CM CR CB cos β`,
///   `CB = [1 + 0.5 (1.2 − hfP/mn)] [1 − 0.02 (20° − αn)]`, `hfP/mn = ha* + c*`.
/// * If `low_load_correction` and `Ft KA / b < 100 N/mm` (Ft = T/r1 at the
///   reference circle): `c′ *= ((Ft KA / b) / 100)^0.25` (ISO 6336-1:2006 §9; the 1996
///   edition's factor was the linear ratio).
/// * `cγα = c′ (0.75 εα + 0.25)`, `cγβ = 0.85 cγα`, `k_mean = cγα b`.
pub fn iso6336_stiffness(
    geometry: &GearGeometry,
    options: &IsoStiffnessOptions,
) -> Result<IsoStiffness, MeshError> {
    let o = options;
    for (field, value) in [
        ("c_m", o.c_m),
        ("c_r", o.c_r),
        ("application_factor", o.application_factor),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(MeshError::InvalidOption { field, value });
        }
    }
    if !o.nominal_torque.is_finite() {
        return Err(MeshError::InvalidOption {
            field: "nominal_torque",
            value: o.nominal_torque,
        });
    }
    let p = &geometry.params;
    let zn = geometry.virtual_teeth();
    let [x1, x2] = p.profile_shift;
    let c = ISO_Q_COEFFS;
    let q_prime = c[0]
        + c[1] / zn[0]
        + c[2] / zn[1]
        + c[3] * x1
        + c[4] * x1 / zn[0]
        + c[5] * x2
        + c[6] * x2 / zn[1]
        + c[7] * x1 * x1
        + c[8] * x2 * x2;
    let c_th = 1.0 / q_prime;
    let hfp = p.addendum_coefficient + p.clearance_coefficient;
    let alpha_n_deg = p.normal_pressure_angle.to_degrees();
    let c_b = (1.0 + 0.5 * (1.2 - hfp)) * (1.0 - 0.02 * (20.0 - alpha_n_deg));
    let b_mm = p.face_width * 1e3;
    let ft = o.nominal_torque.abs() / geometry.pitch_radius[0];
    let line_load = ft * o.application_factor / b_mm;
    let mut low_load_factor = 1.0;
    if o.low_load_correction {
        if line_load.is_nan() || line_load <= 0.0 {
            return Err(MeshError::NonPositiveLineLoad { line_load });
        }
        if line_load < 100.0 {
            low_load_factor = (line_load / 100.0).powf(0.25);
        }
    }
    let c_prime = c_th * o.c_m * o.c_r * c_b * p.helix_angle.cos() * low_load_factor;
    let c_gamma_alpha = c_prime * (0.75 * geometry.transverse_contact_ratio + 0.25);
    Ok(IsoStiffness {
        virtual_teeth: zn,
        q_prime,
        c_th,
        c_m: o.c_m,
        c_r: o.c_r,
        c_b,
        line_load,
        low_load_factor,
        c_prime,
        c_gamma_alpha,
        c_gamma_beta: 0.85 * c_gamma_alpha,
        k_mean: c_gamma_alpha * N_PER_MM_UM * p.face_width,
    })
}
