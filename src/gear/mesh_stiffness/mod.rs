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
//! The mesh phase is `p = z1 φ1` [rad] (φ1 = driver rotation); one mesh period
//! is `2π` in `p` (the driver turns one transverse base pitch). `p = 0` is the
//! instant at which a contact line enters the plane of action at the start of
//! active contact A (where the driven gear's tip circle cuts the line of
//! action) at the face end `y = 0`. For a helical pair the contact line is
//! `x = s − y tan βb` on the plane of action (x along the path of contact from
//! A, 0 ≤ x ≤ gα; y axial, 0 ≤ y ≤ b), with `s_k(p) = pbt (p/2π + k)`.

use crate::gear::geometry::GearGeometry;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;
use thiserror::Error;

const TWO_PI: f64 = 2.0 * PI;

/// 1 N/(mm·µm) expressed in SI (N/m per m of face width = N/m²).
pub const N_PER_MM_UM: f64 = 1.0e9;

/// Errors of this module.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MeshError {
    /// Unknown integer code for [`MeshModel`].
    #[error("unknown mesh model code {code} ({codes})", codes = MeshModel::CODES)]
    UnknownModelCode {
        /// Offending code.
        code: i64,
    },
    /// An ISO option is invalid.
    #[error("invalid ISO stiffness option {field} = {value}")]
    InvalidOption {
        /// Name of the option.
        field: &'static str,
        /// Offending value.
        value: f64,
    },
    /// With the low-load correction on, the line load must be positive.
    #[error("line load Ft·KA/b = {line_load} N/mm must be > 0 when the low-load correction is on")]
    NonPositiveLineLoad {
        /// Line load [N/mm].
        line_load: f64,
    },
    /// Table has fewer than two points.
    #[error("stiffness table needs at least 2 points, got {count}")]
    TooFewPoints {
        /// Number of points given.
        count: usize,
    },
    /// Table angle outside [0, 2π) or not finite.
    #[error("table point {index}: angle {angle} rad is not in [0, 2π)")]
    AngleOutOfRange {
        /// Zero-based point index.
        index: usize,
        /// Offending angle.
        angle: f64,
    },
    /// Table angles not strictly increasing.
    #[error(
        "table point {index}: angle {angle} rad is not greater than the previous angle {previous} rad"
    )]
    NotIncreasing {
        /// Zero-based point index.
        index: usize,
        /// Offending angle.
        angle: f64,
        /// Previous angle.
        previous: f64,
    },
    /// Table stiffness not finite or not positive.
    #[error("table point {index}: stiffness {stiffness} N/m must be finite and > 0")]
    InvalidStiffness {
        /// Zero-based point index.
        index: usize,
        /// Offending stiffness.
        stiffness: f64,
    },
    /// CSV parse error.
    #[error("CSV line {line}: {message}")]
    Csv {
        /// One-based line number.
        line: usize,
        /// Description.
        message: String,
    },
    /// JSON parse or shape error.
    #[error("JSON: {message}")]
    Json {
        /// Description (names the field or element).
        message: String,
    },
}

/// Direction in which a stiffness is expressed (see module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Plane {
    /// Along the transverse line of action (ISO 6336 convention).
    Transverse,
    /// Along the normal to the flank (normal line of action): `k_t / cos²βb`.
    Normal,
}

/// Options for ISO 6336-1 method B.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct IsoStiffnessOptions {
    /// Nominal torque on gear 1 [N·m], used for the line load of the low-load correction.
    pub nominal_torque: f64,
    /// Application factor KA [-].
    pub application_factor: f64,
    /// Apply the low-load correction `c′ *= (Ft KA / b)/100` when `Ft KA / b < 100 N/mm`.
    pub low_load_correction: bool,
    /// Correction factor CM [-] (0.8 for solid disk gears).
    pub c_m: f64,
    /// Gear blank factor CR [-] (1 for solid disk gears).
    pub c_r: f64,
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
///   reference circle): `c′ *= (Ft KA / b) / 100`.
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
            low_load_factor = line_load / 100.0;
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

/// Stiffness model selector. Integer codes: 0 = ConstantMean, 1 = TimeVarying
/// (default), 2 = Table.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeshModel {
    /// Constant ISO mean stiffness k_mean.
    ConstantMean,
    /// Contact-line-length TVMS normalised to the ISO mean.
    #[default]
    TimeVarying,
    /// User table of (mesh phase in [0, 2π) [rad], stiffness [N/m]),
    /// periodic, linearly interpolated.
    Table(Vec<(f64, f64)>),
}

impl MeshModel {
    /// The integer codes in words (the FMU's `mesh.model` description quotes them).
    pub const CODES: &'static str = "0 constant mean, 1 time-varying, 2 table";

    /// Integer code of the model (0, 1, 2).
    pub fn code(&self) -> i64 {
        match self {
            MeshModel::ConstantMean => 0,
            MeshModel::TimeVarying => 1,
            MeshModel::Table(_) => 2,
        }
    }

    /// Model from its integer code; `table` is used for code 2 (`None` gives an
    /// empty table, which [`MeshStiffness::new`] rejects).
    pub fn from_code(code: i64, table: Option<Vec<(f64, f64)>>) -> Result<MeshModel, MeshError> {
        match code {
            0 => Ok(MeshModel::ConstantMean),
            1 => Ok(MeshModel::TimeVarying),
            2 => Ok(MeshModel::Table(table.unwrap_or_default())),
            _ => Err(MeshError::UnknownModelCode { code }),
        }
    }
}

/// Validate a stiffness table (see [`MeshModel::Table`]).
pub fn validate_table(points: &[(f64, f64)]) -> Result<(), MeshError> {
    if points.len() < 2 {
        return Err(MeshError::TooFewPoints {
            count: points.len(),
        });
    }
    for (index, &(angle, stiffness)) in points.iter().enumerate() {
        if !(angle.is_finite() && (0.0..TWO_PI).contains(&angle)) {
            return Err(MeshError::AngleOutOfRange { index, angle });
        }
        if index > 0 {
            let previous = points[index - 1].0;
            if angle <= previous {
                return Err(MeshError::NotIncreasing {
                    index,
                    angle,
                    previous,
                });
            }
        }
        if !(stiffness.is_finite() && stiffness > 0.0) {
            return Err(MeshError::InvalidStiffness { index, stiffness });
        }
    }
    Ok(())
}

/// Parse a two-column CSV table `angle_rad, stiffness_N_per_m`. Separators:
/// comma, semicolon or whitespace. The first non-empty line may be a header
/// (it is skipped if its first field is not a number). Empty lines and lines
/// starting with `#` are ignored. The result is validated.
pub fn table_from_csv_str(text: &str) -> Result<Vec<(f64, f64)>, MeshError> {
    let mut out = Vec::new();
    let mut first_content = true;
    for (i, raw) in text.lines().enumerate() {
        let line = raw.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let fields: Vec<&str> = line
            .split(|c: char| c == ',' || c == ';' || c.is_whitespace())
            .filter(|f| !f.is_empty())
            .collect();
        let is_header = first_content && fields.first().is_some_and(|f| f.parse::<f64>().is_err());
        first_content = false;
        if is_header {
            continue;
        }
        if fields.len() != 2 {
            return Err(MeshError::Csv {
                line: i + 1,
                message: format!("expected 2 columns, found {}", fields.len()),
            });
        }
        let parse = |s: &str, what: &str| {
            s.parse::<f64>().map_err(|_| MeshError::Csv {
                line: i + 1,
                message: format!("{what} {s:?} is not a number"),
            })
        };
        out.push((parse(fields[0], "angle")?, parse(fields[1], "stiffness")?));
    }
    validate_table(&out)?;
    Ok(out)
}

/// Parse a JSON table: either an array of `[angle, k]` pairs or an object
/// `{"angle": [...], "stiffness": [...]}`. The result is validated.
pub fn table_from_json_str(text: &str) -> Result<Vec<(f64, f64)>, MeshError> {
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| MeshError::Json {
        message: e.to_string(),
    })?;
    let num = |v: &serde_json::Value, what: String| {
        v.as_f64().ok_or(MeshError::Json {
            message: format!("{what} is not a number"),
        })
    };
    let out = match &value {
        serde_json::Value::Array(items) => {
            let mut out = Vec::with_capacity(items.len());
            for (i, item) in items.iter().enumerate() {
                let pair = item
                    .as_array()
                    .filter(|a| a.len() == 2)
                    .ok_or(MeshError::Json {
                        message: format!("element [{i}] is not an [angle, stiffness] pair"),
                    })?;
                out.push((
                    num(&pair[0], format!("element [{i}][0] (angle)"))?,
                    num(&pair[1], format!("element [{i}][1] (stiffness)"))?,
                ));
            }
            out
        }
        serde_json::Value::Object(map) => {
            for key in map.keys() {
                if key != "angle" && key != "stiffness" {
                    return Err(MeshError::Json {
                        message: format!(
                            "unknown field {key:?} (expected \"angle\", \"stiffness\")"
                        ),
                    });
                }
            }
            let get = |key: &str| {
                map.get(key)
                    .and_then(|v| v.as_array())
                    .ok_or(MeshError::Json {
                        message: format!("field {key:?} missing or not an array"),
                    })
            };
            let angles = get("angle")?;
            let ks = get("stiffness")?;
            if angles.len() != ks.len() {
                return Err(MeshError::Json {
                    message: format!(
                        "field \"angle\" has {} entries but \"stiffness\" has {}",
                        angles.len(),
                        ks.len()
                    ),
                });
            }
            let mut out = Vec::with_capacity(angles.len());
            for (i, (a, k)) in angles.iter().zip(ks).enumerate() {
                out.push((
                    num(a, format!("angle[{i}]"))?,
                    num(k, format!("stiffness[{i}]"))?,
                ));
            }
            out
        }
        _ => {
            return Err(MeshError::Json {
                message: "expected an array of pairs or an object {\"angle\", \"stiffness\"}"
                    .to_string(),
            });
        }
    };
    validate_table(&out)?;
    Ok(out)
}

/// Piecewise-linear periodic function on [0, 2π) that may jump at breakpoints.
/// Interval i is [x[i], x[i+1]) with values `start[i]` (right limit at x[i]) and
/// `end[i]` (left limit at x[i+1]).
#[derive(Debug, Clone, PartialEq)]
struct Periodic {
    x: Vec<f64>,
    start: Vec<f64>,
    end: Vec<f64>,
}

impl Periodic {
    fn constant(v: f64) -> Periodic {
        Periodic {
            x: vec![0.0, TWO_PI],
            start: vec![v],
            end: vec![v],
        }
    }

    /// Build from breakpoints (sorted, first 0, last 2π) and a function that is
    /// linear inside each interval (values at the ends are obtained by exact
    /// linear extrapolation from two interior points, which handles jumps).
    fn from_linear_pieces(x: Vec<f64>, f: impl Fn(f64) -> f64) -> Periodic {
        let n = x.len() - 1;
        let mut start = Vec::with_capacity(n);
        let mut end = Vec::with_capacity(n);
        for i in 0..n {
            let h = x[i + 1] - x[i];
            let f1 = f(x[i] + 0.25 * h);
            let f3 = f(x[i] + 0.75 * h);
            start.push(1.5 * f1 - 0.5 * f3);
            end.push(1.5 * f3 - 0.5 * f1);
        }
        Periodic { x, start, end }
    }

    /// Periodic linear interpolation through nodes (continuous).
    fn from_nodes(nodes: &[(f64, f64)]) -> Periodic {
        let n = nodes.len();
        let (a_last, k_last) = nodes[n - 1];
        let (a0, k0) = nodes[0];
        // value at 0 / 2π by wrap interpolation between last node (shifted by −2π) and first
        let gap = a0 + TWO_PI - a_last;
        let k_at_0 = k_last + (k0 - k_last) * (TWO_PI - a_last) / gap;
        let mut pts: Vec<(f64, f64)> = Vec::with_capacity(n + 2);
        if a0 > 0.0 {
            pts.push((0.0, k_at_0));
        }
        pts.extend_from_slice(nodes);
        pts.push((TWO_PI, if a0 > 0.0 { k_at_0 } else { k0 }));
        let x: Vec<f64> = pts.iter().map(|p| p.0).collect();
        let start: Vec<f64> = pts[..pts.len() - 1].iter().map(|p| p.1).collect();
        let end: Vec<f64> = pts[1..].iter().map(|p| p.1).collect();
        Periodic { x, start, end }
    }

    #[inline]
    fn eval(&self, p: f64) -> f64 {
        let q = p.rem_euclid(TWO_PI);
        let n = self.start.len();
        // index of the interval containing q: last i with x[i] <= q
        let i = (self.x.partition_point(|&xi| xi <= q).max(1) - 1).min(n - 1);
        let h = self.x[i + 1] - self.x[i];
        let t = (q - self.x[i]) / h;
        self.start[i] + (self.end[i] - self.start[i]) * t
    }

    /// Exact mean over one period (trapezoid rule is exact for linear pieces).
    fn mean(&self) -> f64 {
        let mut s = 0.0;
        for i in 0..self.start.len() {
            s += 0.5 * (self.start[i] + self.end[i]) * (self.x[i + 1] - self.x[i]);
        }
        s / TWO_PI
    }

    fn min(&self) -> f64 {
        self.start
            .iter()
            .chain(&self.end)
            .copied()
            .fold(f64::INFINITY, f64::min)
    }

    fn max(&self) -> f64 {
        self.start
            .iter()
            .chain(&self.end)
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
    }

    fn scaled(&self, k: f64) -> Periodic {
        Periodic {
            x: self.x.clone(),
            start: self.start.iter().map(|v| v * k).collect(),
            end: self.end.iter().map(|v| v * k).collect(),
        }
    }
}

/// Contact-line geometry on the plane of action (see module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
struct PlaneOfAction {
    /// gα [m]
    g: f64,
    /// b tan βb [m]
    w: f64,
    /// b [m]
    b: f64,
    /// pbt [m]
    pbt: f64,
    cos_bb: f64,
    /// highest line index that can touch the plane
    k_max: usize,
}

impl PlaneOfAction {
    fn new(geometry: &GearGeometry) -> PlaneOfAction {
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

    /// Axial extent [m] inside the rectangle of the line with offset s.
    #[inline]
    fn axial_extent(&self, s: f64) -> f64 {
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

    /// Total contact-line length [m] at phase p (p taken modulo 2π).
    fn length(&self, p: f64) -> f64 {
        let f = p.rem_euclid(TWO_PI) / TWO_PI;
        let mut total = 0.0;
        for k in 0..=self.k_max {
            total += self.axial_extent(self.pbt * (f + k as f64));
        }
        total / self.cos_bb
    }

    /// Number of contact lines with non-zero length at phase p.
    fn count(&self, p: f64) -> usize {
        let f = p.rem_euclid(TWO_PI) / TWO_PI;
        (0..=self.k_max)
            .filter(|&k| self.axial_extent(self.pbt * (f + k as f64)) > 0.0)
            .count()
    }

    /// Breakpoints of length(p) in [0, 2π], sorted and deduplicated.
    fn breakpoints(&self) -> Vec<f64> {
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

    /// Mesh stiffness [N/m] (transverse) at mesh phase `p` [rad], any real `p`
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

    /// Total instantaneous contact-line length on the plane of action [m]
    /// (geometric, independent of the model). O(log n).
    pub fn contact_line_length(&self, mesh_phase: f64) -> f64 {
        self.length.eval(mesh_phase)
    }

    /// Number of contact lines (tooth pairs) in contact at `p`. O(εγ).
    pub fn contact_line_count(&self, mesh_phase: f64) -> usize {
        self.plane.count(mesh_phase)
    }

    /// Breakpoints of the stiffness function in [0, 2π] [rad].
    pub fn breakpoints(&self) -> &[f64] {
        &self.stiffness.x
    }
}

/// Equivalent (reduced) mass along the transverse line of action [kg]:
/// `m_e = 1 / (rb1²/Ip1 + rb2²/Ip2)` for polar moments Ip [kg·m²] and base
/// radii rb [m]. For the flank-normal convention use `m_e / cos²βb`
/// (kinetic energy with `δt = δn / cos βb`), which, with `k_n = k_t / cos²βb`,
/// leaves the natural frequency unchanged.
pub fn equivalent_mass(ip1: f64, ip2: f64, rb1: f64, rb2: f64) -> f64 {
    1.0 / (rb1 * rb1 / ip1 + rb2 * rb2 / ip2)
}

/// Mesh damping coefficient `c = 2 ζ √(k m_e)` [N·s/m] (same plane as k and m_e).
pub fn mesh_damping(k_mean: f64, zeta: f64, equivalent_mass: f64) -> f64 {
    2.0 * zeta * (k_mean * equivalent_mass).sqrt()
}
